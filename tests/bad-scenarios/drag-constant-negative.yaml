# Bad: a constant drag coefficient (the plain-number form of `drag`) that is negative.
name: drag-constant-negative
vehicle:
  name: ball
  body: { length: 1 m, diameter: 0.1 m }
  mass: { structure: 1 kg, propellant: 0 kg }
  aerodynamics: { reference_area: 0.01 m^2, drag: -0.15 }
initial: { velocity: 100 m/s, flight_path_angle: 90 deg }
phases:
  - { name: up, guidance: vertical, until: [ apogee ] }
expect:
  - { id: y, quantity: altitude, at: apogee, reference: 500 m, tolerance: 1 %, source: s }
