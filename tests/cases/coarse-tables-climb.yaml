# Configuration A's masses and wing with coarse two-dimensional drag and lift tables (Mach 0-8,
# incidence 0-16 deg, invented values with kinks in both), Case I and Fig. 24's climb at
# 61.11 deg on wing lift, to burnout. Used by tests/mach_pieces.rs (a leg flies one cell of
# the tables at a time) and tests/rhs_allocations.rs. Records only: it judges nothing.
name: coarse-tables-climb
vehicle:
  name: A from coarse tables
  body: { length: 35 ft, diameter: 2.5 ft }
  wing: { area: 20 ft^2, span: 3.3 ft, root_chord: 5 ft, leading_edge_sweep: 60 deg, thickness_ratio: 0.06, alpha_max: 14 deg }
  mass: { payload: 500 lb, structure: 4000 lb, propellant: 10500 lb }
  aerodynamics:
    reference_area: 0.580644 m^2
    drag:
      mach: [0, 1, 2, 4, 8]
      alpha: [0 deg, 2 deg, 4 deg, 8 deg, 16 deg]
      grid:
        - [0.22, 0.23, 0.26, 0.40, 0.95]
        - [0.60, 0.62, 0.68, 0.90, 1.80]
        - [0.45, 0.47, 0.52, 0.72, 1.50]
        - [0.30, 0.32, 0.36, 0.52, 1.10]
        - [0.20, 0.21, 0.25, 0.38, 0.85]
    lift:
      mach: [0, 1, 2, 4, 8]
      alpha: [0 deg, 2 deg, 4 deg, 8 deg, 16 deg]
      grid:
        - [0, 0.30, 0.57, 1.05, 1.80]
        - [0, 0.36, 0.68, 1.26, 2.16]
        - [0, 0.27, 0.51, 0.95, 1.62]
        - [0, 0.18, 0.34, 0.63, 1.08]
        - [0, 0.10, 0.19, 0.35, 0.60]
propulsion: ../../scenarios/propulsion/case-i.yaml
phases:
  - { name: boost, guidance: vertical, until: [ { elapsed: 10 s } ] }
  - { name: climb, turn_to: 61.11 deg, guidance: { constant_flight_path_angle: 61.11 deg }, until: [ burnout ] }
record:
  - { quantity: altitude, at: burnout, unit: m }
