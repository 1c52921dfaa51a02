# A vacuum shot straight up at 100 m/s with a trajectory row every second (and at each event).
name: output-interval
vehicle:
  name: ball
  body: { length: 1 m, diameter: 0.1 m }
  mass: { structure: 1 kg, propellant: 0 kg }
  aerodynamics: { reference_area: 0.01 m^2 }
atmosphere: vacuum
earth: { shape: flat, gravity: constant }
initial: { velocity: 100 m/s, flight_path_angle: 90 deg }
output: { interval: 1 s }
phases:
  - { name: up, guidance: vertical, until: [ apogee ] }
  - { name: down, guidance: vertical, until: [ impact ] }
record:
  - { quantity: time, at: impact }
