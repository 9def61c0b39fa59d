# A light single-main-rotor helicopter in free flight (README.md: representative values, not a
# particular aircraft). Body axes x forward, y right, z down, origin at the c.g.; SI units,
# angles in rad (docs/free-flight.md).
kind: free_flight
name: helicopter_free_flight
gravity: 9.80665
airframe:
  mass: 2200.0             # kg, whole aircraft
  cg: [0.0, 0.0, 0.0]
  # Inertia tensor about the c.g. (kg m^2): the off-diagonal entries are minus the products of
  # inertia (I_xz = 600 kg m^2, nose-down principal axis).
  inertia: [[1800.0, 0.0, -600.0], [0.0, 6500.0, 0.0], [-600.0, 0.0, 5600.0]]
rotors:
  - name: main
    model: main_rotor.yaml
    hub: [0.0, 0.0, -1.6]
    shaft: [0.0872, 0.0, -0.9962]    # tilted 5 deg forward
    direction: 1                      # counter-clockwise seen from above
  - name: tail
    model: tail_rotor.yaml
    hub: [-6.5, 0.0, -0.8]
    shaft: [0.0, 1.0, 0.0]            # thrust to the right (anti-torque)
    azimuth_origin: [-1.0, 0.0, 0.0]
    direction: 1
mixing:
  # Rows: main theta0, theta1c, theta1s, tail theta0, theta1c, theta1s; columns: collective,
  # longitudinal_cyclic, lateral_cyclic, pedal (rad per rad).
  gains:
    - [1, 0, 0, 0]
    - [0, 0, 1, 0]
    - [0, 1, 0, 0]
    - [0, 0, 0, 1]
    - [0, 0, 0, 0]
    - [0, 0, 0, 0]
  offsets: [0, 0, 0, 0, 0, 0]
condition:
  speed: 0.0               # m/s
  flight_path_angle: 0.0   # rad
trim:
  start: {collective: 0.15, pedal: 0.1}
