# An equilibrium glide at a climbing angle: a glide descends.
name: glide-up
vehicle: includes/winged.yaml
propulsion: includes/case-i.yaml
phases:
  - { name: boost, guidance: vertical, until: [ burnout ] }
  - { name: glide, guidance: { equilibrium_glide: { angle: 5 deg } }, until: [ impact ] }
