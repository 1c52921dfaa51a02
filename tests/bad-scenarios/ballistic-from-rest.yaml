# Bad: the first phase is ballistic and the flight starts at rest (no `initial:`): a flight
# path is undefined at zero speed, so the run would stop at t = 0; `check` must say so.
name: ballistic-from-rest
vehicle: includes/config-a.yaml
propulsion: includes/case-i.yaml
phases:
  - { name: boost, guidance: ballistic, until: [ burnout ] }
  - { name: coast, guidance: ballistic, until: [ impact ] }
expect:
  - { id: r, quantity: range, at: impact, reference: 100 km, tolerance: 1 %, source: s }
