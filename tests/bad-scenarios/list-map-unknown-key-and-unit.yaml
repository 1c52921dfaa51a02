# Bad: three mistakes of three kinds in one file: `solver` is written as a list where a map
# belongs, a phase has a key no phase has, and the phase's time limit has an unknown unit.
# All three are reported together.
name: list-map-unknown-key-and-unit
vehicle: includes/config-a.yaml
propulsion: includes/case-i.yaml
solver:
  - rtol: 1e-8
  - atol: 1e-8
phases:
  - name: powered
    guidance: vertical
    until: [ burnout ]
    pad: 39A
    time_limit: 2 fortnight
