# The cost of the thesis's assumption 1 (Section II: the turn from the vertical is
# instantaneous and costs no energy) on the Fig. 24 trajectory, against the load factor of a
# finite pitch-over: configuration A, Case I, 10 s vertical, a pitch-over by wing lift at
# n g (at alpha_max = 14 deg where the wing cannot pull n g), the climb at 61.11 deg, the
# maximum-L/D glide. The instantaneous turn gives 1,384,000 ft (horizontal-a-case-i.yaml).
#
# Measured (wingrange run on this file): 1,372,900 ft at 1 g (-0.8 %; the turn ends at 37.2 s,
# 2.8 s before burnout), 1,355,000 ft at 2 g (-2.1 %), 1,341,100 ft at 3 g, and 1,332,800 ft
# from 4 g up (-3.7 %: the wing is at alpha_max through the whole turn, so more g changes
# nothing). A harder turn costs more: it spends the low, dense part of the climb at high
# incidence, where the wing's drag is largest; the gentlest turn that still ends before
# burnout costs least. Assumption 1 thus hides 1 to 4 % of Fig. 24's range.
name: pitch-over-cost
description: "Fig. 24 range at impact against the load factor of a finite pitch-over (assumption 1's cost)"
vehicle: ../../vehicles/config-a.yaml
propulsion: ../../propulsion/case-i.yaml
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
study:
  sweep:
    - set: phases[1].pitch_over.load_factor
      name: load_factor
      values: [1, 1.5, 2, 3, 4, 6, 8, 12]
  results:
    - range@impact [ft]
    - time@climb.pitch_over_end [s]
    - velocity@burnout [ft/s]
