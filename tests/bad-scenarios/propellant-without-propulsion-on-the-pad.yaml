# Bad: the vehicle carries propellant but the scenario has no `propulsion:`, and it starts at
# rest on the pad: nothing lifts it, so the run would stop at t = 0.
name: propellant-without-propulsion-on-the-pad
vehicle: includes/config-a.yaml
phases:
  - { name: up, guidance: vertical, until: [ apogee ] }
expect:
  - { id: y, quantity: altitude, at: apogee, reference: 100 km, tolerance: 1 %, source: s }
