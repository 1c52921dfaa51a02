# a Monte Carlo study check names a member instead of a statistic
name: expect-monte-carlo-member
vehicle:
  name: shot
  body: { length: 1 m, diameter: 0.1 m }
  mass: { structure: 1 kg, propellant: 0 kg }
  aerodynamics: { reference_area: 0.01 m^2 }
atmosphere: vacuum
earth: { shape: flat, gravity: constant }
initial: { velocity: 1000 m/s, flight_path_angle: 30 deg }
phases:
  - name: flight
    guidance: ballistic
    until: [ impact ]
study:
  results:
    - range@impact [m]
  monte_carlo:
    samples: 10
    seed: 1
    dispersions:
      - set: initial.flight_path_angle
        name: theta
        normal: 1 deg
  expect:
    - { id: mean, result: "range@impact [m]", member: { theta: 30 deg }, reference: 1 m, tolerance: 1 %, source: "test" }
