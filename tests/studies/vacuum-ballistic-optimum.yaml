# A shot from the ground at 1000 m/s in vacuum over a flat Earth with constant gravity: the
# range is v^2 sin(2 theta) / g, largest at theta = 45 deg, v^2 / g = 101971.62129779283 m.
name: vacuum-ballistic-optimum
vehicle:
  name: shot
  body: { length: 1 m, diameter: 0.1 m }
  mass: { structure: 1 kg, propellant: 0 kg }
  aerodynamics: { reference_area: 0.01 m^2 }
atmosphere: vacuum
earth: { shape: flat, gravity: constant }
solver: { rtol: 1.0e-13, atol: 1.0e-13 }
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
    tolerance: 1.0e-8
  results:
    - range@impact [m]
    - altitude@max [m]
  expect:
    - id: optimum-theta
      optimum: theta
      reference: 45 deg
      tolerance: 1.0e-6 deg
      source: "closed form: R = v^2 sin(2 theta) / g is largest at theta = 45 deg"
    - id: maximum-range
      result: range@impact [m]
      reference: 101971.62129779283 m
      tolerance: 1.0e-7 %
      source: "closed form: R_max = v^2 / g, v = 1000 m/s, g = 9.80665 m/s^2"
