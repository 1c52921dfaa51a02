# What-if: the cost of the thesis's assumption 1 (Section II: the turn from the vertical is
# instantaneous and without energy loss) on the Fig. 24 trajectory. Identical to
# `../thesis/horizontal-a-case-i.yaml` (configuration A, Case I, 10 s vertical, climb at
# 61.11 deg, glide at maximum L/D) except that the climb phase begins with a finite
# pitch-over: the wing turns the path from 90 deg down to 61.11 deg at a load factor of 2
# (lift = 2 x the surface weight), limited by the wing's alpha_max of 14 deg where the air is
# too thin or the speed too low for that; then the climb holds 61.11 deg as before.
name: whatif-fig24-finite-pitch-over
description: "What-if: Fig. 24 with a finite pitch-over at 2 g instead of the instantaneous turn (the cost of assumption 1)"
vehicle: ../vehicles/config-a.yaml
propulsion: ../propulsion/case-i.yaml
atmosphere: us1976
earth: { shape: flat, gravity: constant }
phases:
  - name: boost
    guidance: vertical
    until: [ { elapsed: 10 s } ]
  - name: climb
    pitch_over: { to: 61.11 deg, load_factor: 2 }
    guidance: { constant_flight_path_angle: 61.11 deg }
    until: [ burnout ]
  - name: glide
    guidance: { max_lift_drag: {} }
    until: [ impact ]
expect:
  - id: range-change
    quantity: range
    at: impact
    relative_to: ../thesis/horizontal-a-case-i.yaml
    reference: 0 %
    tolerance: 0.01
    source: "Section II, assumption 1: the turn is taken to cost no energy"
    note: "1 % is the band taken, before running, as 'no cost'"
record:
  - { quantity: time, at: climb.pitch_over_end, unit: s }
  - { quantity: velocity, at: climb.pitch_over_end, unit: ft/s }
  - { quantity: altitude, at: climb.pitch_over_end, unit: ft }
  - { quantity: range, at: impact, unit: ft }
