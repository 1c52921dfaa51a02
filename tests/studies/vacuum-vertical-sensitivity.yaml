# Section II's vertical vacuum flight (constant g, from rest): the burnout velocity is
# V_b = V_e ln(m0 / m_s) - g m_p / mdot, m0 = m_s + m_p. Its elasticities:
#   to V_e:  V_e ln(m0/m_s) / V_b;
#   to m_p (dry mass m_s held): m_p (V_e / m0 - g / mdot) / V_b.
name: vacuum-vertical-sensitivity
vehicle:
  name: Section II vacuum rocket
  body: { length: 35 ft, diameter: 2.5 ft }
  mass: { payload: 500 lb, structure: 4000 lb, propellant: 10500 lb }
  aerodynamics: { reference_area: 6.25 ft^2 }
propulsion:
  segments:
    - name: boost
      burn_rate: 262.5 lb/s
      thrust: { exhaust_velocity: 6440 ft/s }
atmosphere: vacuum
solver: { rtol: 1.0e-13, atol: 1.0e-13 }
phases:
  - name: boost
    guidance: vertical
    until: [ burnout ]
study:
  results:
    - velocity@burnout [ft/s]
  sensitivity:
    fields:
      - set: propulsion.segments[0].thrust.exhaust_velocity
        name: V_e
      - set: vehicle.mass.propellant
        name: m_p
    step: 0.01
  expect:
    - id: elasticity-to-ve
      elasticity: { result: "velocity@burnout [ft/s]", field: V_e }
      reference: 1.1990160797460718
      tolerance: 1.0e-6
      source: "closed form: V_e ln(m0/m_s) / V_b"
    - id: elasticity-to-mp
      elasticity: { result: "velocity@burnout [ft/s]", field: m_p }
      reference: 0.4981020385424492
      tolerance: 1.0e-6
      source: "closed form: m_p (V_e / m0 - g / mdot) / V_b"
