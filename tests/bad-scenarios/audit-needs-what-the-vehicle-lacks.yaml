# Bad: audits name what the scenario does not have: a thrust segment that does not exist, the
# tail of a tailless vehicle, the centre of gravity it does not give, and a nozzle ratio below
# 1. Each is refused when the file is loaded, at the audit's `model`, before any audit runs.
name: audit-needs-what-the-vehicle-lacks
vehicle: includes/config-a.yaml
propulsion: includes/case-i.yaml
audit:
  - { id: burn, model: { burn_time: { segment: sustainer } }, reference: 40 s, tolerance: 1 %, source: "Table II" }
  - { id: tail-tip, model: { tip_chord: tail }, reference: 1 ft, tolerance: 1 %, source: "Table I" }
  - { id: lcp, model: required_center_of_pressure, reference: 13.4 ft, tolerance: 1 %, source: "Section III" }
  - id: chamber
    model: { chamber_pressure_from_exit: { segment: boost, expansion_ratio: 0.5, gamma: 1.2 } }
    reference: 300 psi
    tolerance: 1 %
    source: "Table II"
