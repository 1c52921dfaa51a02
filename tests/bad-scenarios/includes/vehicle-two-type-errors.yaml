# A vehicle file with two type errors: the wing is a list where a map belongs, and the
# tail's thickness ratio is a word where a number belongs.
name: Configuration A
body: { length: 35 ft, diameter: 2.5 ft, nose_length: 10 ft }
wing:
  - { area: 20 ft^2, span: 3.3 ft, root_chord: 5 ft, leading_edge_sweep: 60 deg, thickness_ratio: 0.06 }
tail: { area: 92 ft^2, span: 4.3 ft, root_chord: 6.5 ft, leading_edge_sweep: 60 deg, thickness_ratio: thin }
mass: { payload: 500 lb, structure: 4000 lb, propellant: 10500 lb }
aerodynamics: { reference_area: 6.25 ft^2, drag: 0.2 }
