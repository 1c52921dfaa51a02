# Bad: the scenario has a type error of its own (an atmosphere no one has) and includes a
# vehicle file with two type errors: all three are reported in the same run, each naming its
# file, the included ones naming the file that includes them.
name: included-vehicle-with-type-errors
vehicle: includes/vehicle-two-type-errors.yaml
propulsion: includes/case-i.yaml
atmosphere: standard
phases:
  - name: powered
    guidance: vertical
    until: [ burnout ]
