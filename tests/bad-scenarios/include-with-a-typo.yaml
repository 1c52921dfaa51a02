# Bad: the vehicle file's name has a typo (`config-aa.yaml`); the message names the file meant.
name: include-with-a-typo
vehicle: includes/config-aa.yaml
propulsion: includes/case-i.yaml
phases:
  - name: powered
    guidance: vertical
    until: [ burnout ]
