# a study check reads an elasticity of a field the sensitivity does not perturb
name: expect-elasticity-unknown-field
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
  sensitivity:
    fields:
      - set: initial.velocity
        name: speed
  expect:
    - id: e
      elasticity: { result: "range@impact [m]", field: sped }
      reference: 2
      tolerance: 1e-6
      source: "closed form: R = v^2 sin(2 theta) / g"
