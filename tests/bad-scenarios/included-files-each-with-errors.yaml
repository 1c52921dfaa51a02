# Bad: every file has problems: the scenario a key no scenario has and a phase with a
# negative time limit, its vehicle file two type errors, its propulsion file a syntax error.
# All are reported in one run, each file's in its own order; the scenario's time limit is
# judged too, since a key no file has means nothing.
name: included-files-each-with-errors
vehicle: includes/vehicle-two-type-errors.yaml
propulsion: includes/propulsion-unclosed-brace.yaml
launch_site: White Sands
phases:
  - name: powered
    guidance: vertical
    until: [ burnout ]
    time_limit: -5 s
