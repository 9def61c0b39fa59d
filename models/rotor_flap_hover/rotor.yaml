# Articulated rotor in hover, rigid flap only: a textbook helicopter main rotor (Johnson,
# Helicopter Theory, ch. 2 and 5 for the equations; parameters chosen as typical values).
# SI units, angles in rad.
asekit: 1
kind: rotor
name: rotor_flap_hover
description: 4-blade articulated rotor, rigid flap with a small hinge offset, hover, momentum inflow
rotor:
  num_blades: 4
  radius: 5.0              # m
  hinge_offset: 0.15       # m (3 % R)
  blade_mass_per_length: 8.0   # kg/m, uniform from hinge to tip
  chord: 0.35              # m
  lift_slope: 5.73         # 1/rad
  profile_drag: 0.01
  twist: 0.0
  aero: linear
operating_point:
  rotor_speed: 40.0        # rad/s (tip speed 200 m/s)
  advance_ratio: 0.0
  inflow: momentum
  air_density: 1.225
controls:
  theta0: 0.12
trim:
  variables: [theta0]
  targets: {CT: 0.005}
  steps_per_rev: 144
linearize:
  azimuths: 36
