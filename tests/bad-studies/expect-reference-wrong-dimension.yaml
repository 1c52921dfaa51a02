# a study check on an angle has a reference and a tolerance that are lengths
name: expect-reference-wrong-dimension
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
  optimize:
    maximize: range@impact [m]
    over:
      - set: initial.flight_path_angle
        name: theta
        min: 10 deg
        max: 80 deg
  results:
    - range@impact [m]
  expect:
    - { id: best, optimum: theta, reference: 45 m, tolerance: 1 ft, source: "test" }
