# Tail rotor of the bundled free-flight helicopter (README.md): representative values.
asekit: 1
kind: rotor
name: helicopter_free_flight_tail_rotor
description: 2-blade teetering-like tail rotor (rigid flap, no hinge offset), untwisted
rotor:
  num_blades: 2
  radius: 1.0              # m
  blade_mass_per_length: 2.0   # kg/m
  chord: 0.18              # m
  lift_slope: 5.73         # 1/rad
  profile_drag: 0.01
  quadrature_points: 6
  aero: linear
operating_point:
  rotor_speed: 200.0       # rad/s (tip speed 200 m/s)
  inflow: momentum
  air_density: 1.225
controls:
  theta0: 0.1
