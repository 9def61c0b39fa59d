# Main rotor of the bundled free-flight helicopter (README.md): representative values of a
# light utility helicopter, not those of a particular aircraft. Only the `rotor` block is used by
# the free-flight model; the operating point here lets the file be trimmed alone in hover.
asekit: 1
kind: rotor
name: helicopter_free_flight_main_rotor
description: 4-blade articulated main rotor, small hinge offset, linear twist
rotor:
  num_blades: 4
  radius: 5.5              # m
  hinge_offset: 0.2        # m (3.6 % R)
  blade_mass_per_length: 9.0   # kg/m, uniform from hinge to tip
  chord: 0.3               # m
  lift_slope: 5.73         # 1/rad
  profile_drag: 0.01
  twist: -0.14             # rad, tip minus root
  quadrature_points: 6
  aero: linear
operating_point:
  rotor_speed: 38.0        # rad/s (tip speed 209 m/s)
  advance_ratio: 0.0
  inflow: momentum
  air_density: 1.225
controls:
  theta0: 0.15
trim:
  variables: [theta0]
  targets: {CT: 0.005}
