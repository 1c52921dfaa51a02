# Configuration A with the Van Driest II skin friction (undefined at Mach 0), for `inspect table`.
name: Configuration A
source: "Thesis Table I (design characteristics of rocket configurations)"
body:
  length: 35 ft
  diameter: 2.5 ft
  nose_length: 10 ft
  nose_half_angle: 7.1 deg      # as stated; the build-up uses atan(1.25/10) = 7.125 deg
wing:               # two panels; span is one panel's
  area: 20 ft^2
  span: 3.3 ft
  root_chord: 5 ft
  leading_edge_sweep: 60 deg
  thickness_ratio: 0.06
  alpha_max: 14 deg
tail:               # Table I's tail area: the total of four fins at 45 deg to the wing plane
  area: 92 ft^2
  span: 4.3 ft
  root_chord: 6.5 ft
  leading_edge_sweep: 60 deg
  thickness_ratio: 0.06
mass:               # gross weight is the sum
  payload: 500 lb
  structure: 4000 lb
  propellant: 10500 lb
center_of_gravity: 14.7 ft    # from the base
aerodynamics:
  build_up: { skin_friction: van_driest_ii }
