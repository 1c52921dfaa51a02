# Bad: three unknown keys in different places (a top-level key no scenario has, a misspelt
# phase key, a misspelt key of a check): all three are reported together, in file order, and
# the misspelt ones with the name they were probably meant as.
name: three-unknown-keys
vehicle: includes/config-a.yaml
propulsion: includes/case-i.yaml
colour: red
phases:
  - name: powered
    guidanse: vertical
    until: [ burnout ]
expect:
  - { id: top, quantity: altitude, at: apogee, reference: 100 km, tolerence: 1 %, source: s }
