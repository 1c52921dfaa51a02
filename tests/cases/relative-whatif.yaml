# The same shot at 200 m/s, compared with `relative-base.yaml`: the apogee is four times
# higher (V^2 / (2 g)), +300 %.
name: relative-whatif
vehicle:
  name: ball
  body: { length: 1 m, diameter: 0.1 m }
  mass: { structure: 1 kg, propellant: 0 kg }
  aerodynamics: { reference_area: 0.01 m^2 }
atmosphere: vacuum
initial: { velocity: 200 m/s, flight_path_angle: 90 deg }
phases:
  - { name: up, guidance: vertical, until: [ apogee ] }
expect:
  - { id: apogee-gain, quantity: altitude, at: apogee, relative_to: relative-base.yaml, reference: 300 %, tolerance: 0.001 %, source: "closed form" }
