# A vacuum shot straight up at 100 m/s, with a check of its own: the base of
# `relative-whatif.yaml`'s relative check.
name: relative-base
vehicle:
  name: ball
  body: { length: 1 m, diameter: 0.1 m }
  mass: { structure: 1 kg, propellant: 0 kg }
  aerodynamics: { reference_area: 0.01 m^2 }
atmosphere: vacuum
initial: { velocity: 100 m/s, flight_path_angle: 90 deg }
phases:
  - { name: up, guidance: vertical, until: [ apogee ] }
expect:
  # V^2 / (2 g) = 509.858 m.
  - { id: base-apogee, quantity: altitude, at: apogee, reference: 509.858 m, tolerance: 0.01 m, source: "closed form" }
