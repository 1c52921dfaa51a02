# Bad: the vehicle names a propulsion file. The error is in the included file, but it must
# name the file that includes it, the role it is included for, and the kind it really is.
name: include-of-the-wrong-kind
vehicle: includes/case-i.yaml
propulsion: includes/case-i.yaml
phases:
  - name: powered
    guidance: vertical
    until: [ burnout ]
expect:
  - { id: burnout, quantity: time, at: burnout, reference: 40 s, tolerance: 1 %, source: "Table II" }
