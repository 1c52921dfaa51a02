# Bad: a nozzle given both its velocity thrust and its sea-level thrust (one of the two).
name: nozzle-both-thrusts
vehicle: includes/config-a.yaml
propulsion:
  segments:
    - name: boost
      burn_rate: 262.5 lb/s
      thrust:
        nozzle: { velocity_thrust: 58000 lbf, sea_level_thrust: 52120 lbf, exit_pressure: 6.3 psi, exit_area: 700 in^2 }
phases:
  - { name: up, guidance: vertical, until: [ apogee ] }
expect:
  - { id: y, quantity: altitude, at: apogee, reference: 100 km, tolerance: 1 %, source: s }
