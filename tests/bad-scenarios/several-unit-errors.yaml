# Bad: three quantities in the vehicle cannot be read (an unknown unit, a missing unit, a unit
# of the wrong kind) and a segment's burn rate is a force: all four are reported together.
name: several-unit-errors
vehicle:
  name: Configuration A
  body: { length: 35 furlong, diameter: 2.5 }
  mass: { payload: 500 lb, structure: 4000 lbf, propellant: 10500 lb }
  aerodynamics: { reference_area: 6.25 ft^2 }
propulsion:
  name: p
  segments:
    - { name: boost, burn_rate: 262.5 lbf, thrust: { exhaust_velocity: 6440 ft/s } }
phases:
  - { name: up, guidance: vertical, until: [ apogee ] }
expect:
  - { id: y, quantity: altitude, at: apogee, reference: 100 km, tolerance: 1 %, source: s }
