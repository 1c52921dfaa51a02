# A pitch-over that ends at 50 deg before a climb that holds 45 deg.
name: pitch-over-off
vehicle: includes/winged.yaml
propulsion: includes/case-i.yaml
phases:
  - { name: boost, guidance: vertical, until: [ { elapsed: 5 s } ] }
  - name: climb
    pitch_over: { to: 50 deg, rate: 2 deg/s }
    guidance: { constant_flight_path_angle: 45 deg }
    until: [ burnout ]
