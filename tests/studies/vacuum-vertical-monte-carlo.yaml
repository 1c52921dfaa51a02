# Section II's vertical vacuum flight with V_e dispersed normally (sigma 1 %): the burnout
# velocity V_b = V_e ln(m0 / m_s) - g m_p / mdot is linear in V_e, so it is normal with
# sigma = 0.01 V_e ln(m0 / m_s): mean 6466.62 ft/s, sigma 77.536 ft/s. The checks allow four
# standard errors of each estimate at N = 400: sigma / sqrt(N) = 3.88 ft/s for the mean,
# sigma / sqrt(2 N) = 2.74 ft/s for the standard deviation.
name: vacuum-vertical-monte-carlo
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
    - altitude@burnout [ft]
  monte_carlo:
    samples: 400
    seed: 1949
    dispersions:
      - set: propulsion.segments[0].thrust.exhaust_velocity
        name: V_e
        normal: 1 %
  expect:
    - id: mean-burnout-velocity
      result: velocity@burnout [ft/s]
      statistic: mean
      reference: 6466.6229176018105 ft/s
      tolerance: 15.5 ft/s
      source: "closed form: V_b = V_e ln(m0/m_s) - g m_p / mdot"
    - id: std-burnout-velocity
      result: velocity@burnout [ft/s]
      statistic: std
      reference: 77.53584859859028 ft/s
      tolerance: 11 ft/s
      source: "closed form: sigma = 0.01 V_e ln(m0/m_s), linear in V_e"
