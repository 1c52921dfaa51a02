# Bad: a reference area written `m2`: the unit's power needs `^` (`m^2`), and the message says so.
name: unit-power-without-caret
vehicle:
  name: Configuration A
  body: { length: 35 ft, diameter: 2.5 ft }
  mass: { payload: 500 lb, structure: 4000 lb, propellant: 10500 lb }
  aerodynamics: { reference_area: 0.58 m2 }
propulsion: includes/case-i.yaml
phases:
  - name: powered
    guidance: vertical
    until: [ burnout ]
