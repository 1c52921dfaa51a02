# Bad: a negative residual (unburnt) propellant mass.
name: negative-residual-propellant
vehicle:
  name: ball
  body: { length: 1 m, diameter: 0.1 m }
  mass: { structure: 1 kg, propellant: 0 kg, residual_propellant: -2 kg }
  aerodynamics: { reference_area: 0.01 m^2 }
initial: { velocity: 100 m/s, flight_path_angle: 90 deg }
phases:
  - { name: up, guidance: vertical, until: [ apogee ] }
expect:
  - { id: y, quantity: altitude, at: apogee, reference: 500 m, tolerance: 1 %, source: s }
