# Study checks on a sweep of the vacuum shot (flat Earth, constant gravity): the range is
# R = v^2 sin(2 theta) / g. Two checks are wrong on purpose, to pin the FAIL verdicts: a
# wrong reference, and a member that flies no range (0 m/s is refused by ballistic guidance).
name: vacuum-ballistic-checks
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
  sweep:
    - set: initial.velocity
      name: speed
      values: [500 m/s, 1000 m/s, 0 m/s]
    - set: initial.flight_path_angle
      name: theta
      values: 15 deg..75 deg step 15 deg
  results:
    - range@impact [m]
  expect:
    - id: best-range
      result: range@impact [m]
      best: max
      reference: 101971.62129779284 m
      tolerance: 1.0e-7 %
      source: "closed form: v^2 / g at 1000 m/s, theta = 45 deg (a grid point)"
    - id: best-range-at-500
      result: range@impact [m]
      member: { speed: 500 m/s }
      best: max
      reference: 25492.90532444821 m
      tolerance: 1.0e-7 %
      source: "closed form: v^2 / g at 500 m/s"
    - id: range-at-30-deg
      result: range@impact [m]
      member: { speed: 1000 m/s, theta: 30 deg }
      reference: 88310.0145089749 m
      tolerance: 1.0e-7 %
      source: "closed form: v^2 sin(60 deg) / g"
    - id: deliberately-wrong
      result: range@impact [m]
      member: { speed: 500 m/s, theta: 60 deg }
      reference: 1 m
      tolerance: 1 %
      source: "a wrong reference, on purpose"
    - id: no-value
      result: range@impact [m]
      member: { speed: 0 m/s, theta: 30 deg }
      reference: 0 m
      tolerance: 1 m
      source: "a member that does not fly, on purpose"
