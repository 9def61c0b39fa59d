# Air resonance: 3-blade soft-inplane hingeless rotor (equivalent offset hinge with flap and lag
# springs, lag frequency 0.65/rev) on a body that pitches and rolls on gimbal springs about a
# pivot below the hub, in hover, trimmed to thrust. Representative values chosen for this model
# (not a published data set; see README.md). Stable at 40 rad/s, with the regressive lag mode
# coupled to body pitch the least damped (1.4 % critical); it becomes unstable above
# rotor_speed = 41.4 rad/s or below lag_damper = 150 N m s/rad.
asekit: 1
kind: rotor
name: air_resonance
description: 3-blade soft-inplane hingeless rotor on body pitch/roll gimbal springs, hover, trimmed to CT
rotor:
  num_blades: 3
  radius: 5.0
  hinge_offset: 0.5        # m, equivalent hinge at 10 % R
  blade_mass_per_length: 8.0
  flap_spring: 20000.0     # N m/rad (nu_beta = 1.10 at 40 rad/s)
  lag: true
  lag_spring: 100000.0     # N m/rad (soft in-plane: nu_zeta = 0.65 at 40 rad/s)
  lag_damper: 250.0        # N m s/rad (2.0 % of critical on the isolated blade's lag mode)
  chord: 0.35
  lift_slope: 5.73
  profile_drag: 0.01
  aero: linear
  shaft:
    pivot_distance: 1.0    # m, gimbal pivot below the hub
    inertia_roll: 300.0    # kg m^2 about the pivot, body alone
    inertia_pitch: 600.0
    spring_roll: 1.0e5     # N m/rad: body alone at 18.3 (roll) and 12.9 (pitch) rad/s, 0.46 and 0.32/rev
    spring_pitch: 1.0e5
    damper_roll: 500.0     # N m s/rad (4.6 % and 3.2 % of critical on the body alone)
    damper_pitch: 500.0
operating_point:
  rotor_speed: 40.0
  advance_ratio: 0.0
  inflow: momentum
  air_density: 1.225
controls:
  theta0: 0.15
trim:
  variables: [theta0]
  targets: {CT: 0.005}
  steps_per_rev: 144
linearize:
  azimuths: 36
