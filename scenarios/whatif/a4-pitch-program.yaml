# What-if: the German A-4 (V-2) range shot steered as a wingless rocket is: by turning its
# thrust. After a short vertical rise the attitude (the thrust direction) is tilted at a
# constant rate by a pitch program to a final attitude, then held to burnout; the fall is
# ballistic. The angle of attack is attitude - theta and the thrust's normal component turns
# the path (wingrange's `pitch_program`). Same vehicle, engine, atmosphere and flat Earth as
# `a4-range-shot.yaml`, whose instantaneous turn at 10 s (the thesis's assumption 1) this
# file replaces.
#
# ASSUMED (no source at hand for the A-4's programme): a 4 s vertical rise and a linear tilt
# from 90 deg to the final attitude over the next 50 s. The final attitude, 46 deg, is the
# one of maximum range found by running this file with `--set
# phases[1].guidance.pitch_program.attitude[1]="X deg"`: 243.1, 258.3, 264.4, 261.6, 250.2,
# 230.9 km at X = 35, 40, 45, 50, 55, 60 deg, then 263.0, 263.9, 264.4, 264.53, 264.3,
# 263.7 km at 43..48 deg. The instantaneous turn of `a4-range-shot.yaml` gives 264.9 km at
# its best angle: the two steering idealisations differ by 0.2 %; both fall 2 % short of
# Appendix I's 270 km, so the gap lies in the vehicle model (constant sea-level thrust, the
# approximated geometry), not in how the turn is flown.
name: whatif-a4-pitch-program
description: "What-if: the A-4 range shot on a pitch program (thrust turned off the flight path)"
vehicle: vehicles/a4.yaml
propulsion: propulsion/a4-engine.yaml
atmosphere: us1976
earth: { shape: flat, gravity: constant }
phases:
  - { name: boost, guidance: vertical, until: [ { elapsed: 4 s } ] }
  - name: powered
    guidance:
      pitch_program:
        elapsed: [0 s, 50 s]
        attitude: [90 deg, 46 deg]
    until: [ burnout ]
  - { name: coast, guidance: ballistic, until: [ impact ] }
expect:
  - id: range
    quantity: range
    at: impact
    reference: 270 km
    tolerance: 10 %
    source: "Appendix I: the A-4's range, 270 km"
    note: "a what-if: constant thrust, an assumed pitch program and an approximated geometry; 10 % is the band within which the approximation is taken to reproduce the claim"
record:
  - { quantity: velocity, at: burnout, unit: m/s }
  - { quantity: flight_path_angle, at: burnout, unit: deg }
  - { quantity: altitude, at: burnout, unit: km }
  - { quantity: altitude, at: max, unit: km }
