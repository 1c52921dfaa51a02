# An incidence schedule whose Mach numbers go down, and one incidence short.
name: schedule-bad
vehicle: includes/winged.yaml
propulsion: includes/case-i.yaml
phases:
  - { name: boost, guidance: vertical, until: [ { elapsed: 5 s } ] }
  - name: glide
    turn_to: 45 deg
    guidance: { incidence_schedule: { mach: [3, 2, 1], incidence: [2 deg, 4 deg] } }
    until: [ impact ]
