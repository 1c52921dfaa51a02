# Sensitivity of Fig. 24's trajectory (configuration A, Case I, theta = 61.11 deg, the
# profile of horizontal-a-case-i.yaml) to its numeric inputs: elasticities
# (dR/R)/(dp/p) by central differences at 1 % and 0.5 %, Richardson-combined, ranked.
# Specific impulse: Case I's thrust is F = F_v + (P_e - P_0) A_e at a fixed burn rate, so the
# velocity thrust F_v = mdot V_e carries the exhaust velocity (and I_sp) of the nozzle.
# The skin-friction coefficient and the base-pressure correlation are model choices
# (`build_up: { skin_friction, base_pressure }`), not numbers in a file: they have no
# elasticity here (compare runs with `--set vehicle.aerodynamics.build_up.base_pressure=mccoy1981`).
name: sensitivity-fig24
description: "Sensitivity of the Fig. 24 range to thrust, structure, wing area and theta"
vehicle: ../../vehicles/config-a.yaml
propulsion: ../../propulsion/case-i.yaml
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
    guidance: { max_lift_drag: {} }
    until: [ impact ]
study:
  results:
    - range@impact [ft]
    - velocity@burnout [ft/s]
  sensitivity:
    fields:
      - set: propulsion.segments[0].thrust.nozzle.velocity_thrust
        name: velocity thrust F_v (I_sp)
      - set: propulsion.segments[0].burn_rate
        name: burn rate
      - set: vehicle.mass.structure
        name: structure weight
      - set: vehicle.mass.payload
        name: payload
      - set: vehicle.wing.area
        name: wing area
      - set: vehicle.body.diameter
        name: body diameter
      - set:
          - phases[1].turn_to
          - phases[1].guidance.constant_flight_path_angle
        name: theta
    step: 0.01
  # The base of the sensitivity is Fig. 24's trajectory: its numbers are checked as in
  # horizontal-a-case-i.yaml (the base row of study.csv).
  expect:
    - id: range-at-impact
      result: range@impact [ft]
      reference: 1384000 ft
      tolerance: 0.5 %
      source: "Section VIII: 'The range at impact is 1,384,000 ft. or approximately 262 miles'"
      note: "theta was chosen to give this range, so this check passes by construction"
    - id: burnout-velocity
      result: velocity@burnout [ft/s]
      reference: 6360 ft/s
      tolerance: 0.5 %
      source: "Section VIII: 'maximum velocity reached is 6360 feet per second at the end of burning'"
      note: "no climb angle gives both this and the stated range; the build-up's drag is about twice Fig. 11's"
