# Section VIII: vertical trajectory, configuration A, thrust program Case III.
#
# Thrust varies with altitude (Section VI); drag from the thesis's build-up (Sections IV-V)
# of the vehicle file's Table I geometry, at zero wing incidence. Launch from rest at sea
# level, vertical to apogee and on to impact.
#
# The thesis states no summit for the vertical trajectories (Figs 22-23 did not survive); it
# gives maximum ballistic ranges as twice the summit (Section VIII, "Cf. Ref. 4"), so the
# summit it implies is half the range it states. Tolerances follow the suite's convention:
# 0.5 % on a stated number; one percentage point on a stated "approximately N percent".
name: vertical-a-case-iii
description: "Thesis Section VIII: vertical trajectory, configuration A, Case III"
vehicle: ../vehicles/config-a.yaml
propulsion: ../propulsion/case-iii.yaml
atmosphere: us1976
earth: { shape: flat, gravity: constant }
phases:
  - name: powered
    guidance: vertical
    until: [ burnout ]
  - name: coast
    guidance: vertical
    until: [ apogee ]
  - name: fall
    guidance: vertical
    until: [ impact ]
expect:
  - id: implied-summit
    quantity: altitude
    at: apogee
    reference: 880000 ft
    tolerance: 0.5 %
    source: "Section VIII: maximum ballistic range 1,760,000 ft, twice the vertical summit"
  - id: summit-gain-over-case-i
    quantity: altitude
    at: apogee
    relative_to: vertical-a-case-i.yaml
    reference: 9 %
    tolerance: 0.01
    source: "Section VIII: summit increases of approximately 9 percent for each configuration"
  - id: impulse-gain-over-case-i
    quantity: total_impulse
    at: burnout
    relative_to: vertical-a-case-i.yaml
    reference: 15 %
    tolerance: 0.01
    source: "Section VIII: total impulse approximately 15 percent higher for Case III than Case I"
