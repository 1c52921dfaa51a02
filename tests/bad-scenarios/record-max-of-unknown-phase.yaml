# Bad: a record asks the maximum of a phase this scenario does not have (`coast.max`).
name: record-max-of-unknown-phase
vehicle: includes/config-a.yaml
propulsion: includes/case-i.yaml
phases:
  - name: powered
    guidance: vertical
    until: [ burnout ]
  - name: climb
    guidance: vertical
    until: [ apogee ]
record:
  - { quantity: velocity, at: coast.max }
