# Bad: a nozzle given by its sea-level thrust, 1000 lbf, with an exit pressure and area whose
# pressure term alone is larger: F_v = F_sl - (P_e - 101325 Pa) A_e would be negative.
name: nozzle-sea-level-thrust-below-the-pressure-term
vehicle: includes/config-a.yaml
propulsion:
  segments:
    - name: boost
      burn_rate: 262.5 lb/s
      thrust:
        nozzle: { sea_level_thrust: 1000 lbf, exit_pressure: 100 psi, exit_area: 700 in^2 }
phases:
  - { name: up, guidance: vertical, until: [ apogee ] }
expect:
  - { id: y, quantity: altitude, at: apogee, reference: 100 km, tolerance: 1 %, source: s }
