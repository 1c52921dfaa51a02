# a study check gives both a result and an optimum to read
name: expect-two-readings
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
    - { id: best, result: "range@impact [m]", optimum: theta, reference: 45 deg, tolerance: 1 deg, source: "test" }
