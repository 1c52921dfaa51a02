# A pitch-over given both a rate and a load factor: exactly one says how fast it turns.
name: pitch-over-both
vehicle: includes/winged.yaml
propulsion: includes/case-i.yaml
phases:
  - { name: boost, guidance: vertical, until: [ { elapsed: 5 s } ] }
  - name: climb
    pitch_over: { to: 45 deg, rate: 2 deg/s, load_factor: 2 }
    guidance: { constant_flight_path_angle: 45 deg }
    until: [ burnout ]
