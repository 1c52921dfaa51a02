# The optimum climb angle of the vacuum shot (flat Earth, constant gravity) at each speed of
# vacuum-ballistic-checks.yaml's sweep that flies: R = v^2 sin(2 theta) / g is largest at
# theta = 45 deg, R_max = v^2 / g. Its optima are what the sweep's figure marks on its lines.
name: vacuum-ballistic-optima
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
      values: [500 m/s, 1000 m/s]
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
