# Hingeless rotor (equivalent offset hinge and flap spring, nu_beta about 1.1) with flap and lag,
# in forward flight at advance ratio 0.3, trimmed to thrust and zero hub moments.
asekit: 1
kind: rotor
name: rotor_forward_flight
description: 4-blade hingeless rotor (equivalent hinge), flap-lag, mu = 0.3, trimmed to CT and zero hub moments
rotor:
  num_blades: 4
  radius: 5.0
  hinge_offset: 0.5        # m, equivalent hinge at 10 % R
  blade_mass_per_length: 8.0
  flap_spring: 60000.0     # N m/rad
  lag: true
  lag_spring: 300000.0     # N m/rad (stiff in-plane, nu_zeta about 1.5)
  lag_damper: 2000.0       # N m s/rad
  chord: 0.35
  lift_slope: 5.73
  profile_drag: 0.01
  twist: -0.14             # rad, tip minus root
  aero: linear
operating_point:
  rotor_speed: 40.0
  advance_ratio: 0.3
  shaft_angle: 0.05        # rad, tilted forward
  inflow: momentum
  air_density: 1.225
controls:
  theta0: 0.12
  theta1c: 0.0
  theta1s: -0.05
trim:
  variables: [theta0, theta1c, theta1s]
  targets: {CT: 0.005, hub_moment_x: 0.0, hub_moment_y: 0.0}
  steps_per_rev: 144
linearize:
  azimuths: 36
