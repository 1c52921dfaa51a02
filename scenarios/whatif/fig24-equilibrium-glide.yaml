# What-if: the Fig. 24 trajectory (configuration A, Case I, climb at 61.11 deg) glided by
# Walther's prescription (the thesis's Ref. 5, as Section II reports it: begin the glide where
# the aerodynamic forces are in equilibrium at a constant glide angle, so that the phugoid of
# a maximum-L/D glide begun too high is avoided) instead of the thesis's maximum-L/D glide,
# which on this vehicle balloons back to altitude and loops (see the thesis scenario's
# warning). wingrange's `equilibrium_glide`: zero lift until the path has steepened to the
# glide angle, then the angle held by the wing (at alpha_max where the air is too thin).
#
# The angle, -30 deg, is the maximum-L/D equilibrium angle -atan(1/(L/D)max) with
# (L/D)max = 1.72 at M 3.5 (`wingrange inspect max-ld`; the wing is at alpha_max = 14 deg
# there), the middle of the glide's Mach range. Measured (this file with `--set
# phases[2].guidance.equilibrium_glide.angle=...`): range at impact 1,266,000 ft at -30 deg
# against 1,384,000 ft for the maximum-L/D glide: -8.5 %. The wing regains the path only at
# 17,000 ft (M 4.5), so the "glide" is a dive: configuration A's wing loading puts its
# equilibrium low. Shallower angles fly further (1,320,000 ft at -10 deg, 1,390,000 ft at
# -5 deg, 1,942,000 ft at -1 deg), but those long shallow glides end subsonic, where the
# build-up has no induced drag (Section IV's supersonic-only formula), so their lift is free
# of drag and the gain is an artefact of the model, not a result.
name: whatif-fig24-equilibrium-glide
description: "What-if: Fig. 24 with Walther's equilibrium glide instead of the oscillating maximum-L/D glide"
vehicle: ../vehicles/config-a.yaml
propulsion: ../propulsion/case-i.yaml
atmosphere: us1976
earth: { shape: flat, gravity: constant }
phases:
  - name: boost
    guidance: vertical
    until: [ { elapsed: 10 s } ]
  - name: climb
    turn_to: 61.11 deg
    guidance: { constant_flight_path_angle: 61.11 deg }
    until: [ burnout ]
  - name: glide
    guidance: { equilibrium_glide: { angle: -30 deg } }
    until: [ impact ]
record:
  - { quantity: range, at: impact, unit: ft }
  - { quantity: time, at: glide.glide_entered, unit: s }
  - { quantity: altitude, at: glide.glide_entered, unit: ft }
  - { quantity: mach, at: glide.glide_entered }
