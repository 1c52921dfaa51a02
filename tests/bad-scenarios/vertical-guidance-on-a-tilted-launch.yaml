# Bad: the first phase is flown vertically but the launch path is tilted 60 deg at 100 m/s:
# vertical guidance flies only straight up or down, so the run would stop at t = 0.
name: vertical-guidance-on-a-tilted-launch
vehicle: includes/config-a.yaml
propulsion: includes/case-i.yaml
initial: { velocity: 100 m/s, flight_path_angle: 60 deg }
phases:
  - { name: boost, guidance: vertical, until: [ burnout ] }
  - { name: coast, guidance: vertical, until: [ apogee ] }
expect:
  - { id: y, quantity: altitude, at: apogee, reference: 100 km, tolerance: 1 %, source: s }
