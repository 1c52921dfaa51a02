# Section VIII: vertical trajectory, configuration A, thrust program Case I.
#
# Thrust varies with altitude (Section VI); drag from the thesis's build-up (Sections IV-V)
# of the vehicle file's Table I geometry, at zero wing incidence. Launch from rest at sea
# level, vertical to apogee and on to impact.
#
# The thesis states no summit for the vertical trajectories (Figs 22-23 did not survive); it
# gives maximum ballistic ranges as twice the summit (Section VIII, "Cf. Ref. 4"), so the
# summit it implies is half the range it states. Tolerances follow the suite's convention:
# 0.5 % on a stated number; one percentage point on a stated "approximately N percent".
name: vertical-a-case-i
description: "Thesis Section VIII: vertical trajectory, configuration A, Case I"
vehicle: ../vehicles/config-a.yaml
propulsion: ../propulsion/case-i.yaml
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
    reference: 800000 ft
    tolerance: 0.5 %
    source: "Section VIII: maximum ballistic range 1,600,000 ft, twice the vertical summit"
