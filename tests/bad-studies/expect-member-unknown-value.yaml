# a study check selects a member by an axis value the axis does not have, and by an axis the study does not have
name: expect-member-unknown-value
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
  sweep:
    - set: initial.velocity
      name: speed
      values: [500 m/s, 1000 m/s]
    - set: initial.flight_path_angle
      name: theta
      values: [30 deg, 45 deg]
  results:
    - range@impact [m]
  expect:
    - id: one
      result: range@impact [m]
      member: { speed: 750 m/s, thetta: 30 deg }
      reference: 1 m
      tolerance: 1 %
      source: "test"
