# Coleman ground resonance: 4-blade articulated rotor with lag hinges and lag dampers on a hub
# with isotropic in-plane springs (Coleman & Feingold, NACA R-1351). Aerodynamics are kept
# (small) but ground resonance is a mechanical instability: set lag_damper: 0 to see the
# undamped instability band in rotor speed.
asekit: 1
kind: rotor
name: ground_resonance
description: 4-blade articulated rotor with lag dampers on isotropic in-plane hub springs
rotor:
  num_blades: 4
  radius: 5.0
  hinge_offset: 0.3        # m (lag frequency about 0.3/rev)
  blade_mass_per_length: 8.0
  lag: true
  lag_damper: 3000.0       # N m s/rad
  chord: 0.35
  lift_slope: 5.73
  aero: linear
  hub:
    mass: 600.0            # kg
    spring_x: 1.5e6        # N/m (body mode about 50 rad/s)
    spring_y: 1.5e6
    damper_x: 2.0e4        # N s/m
    damper_y: 2.0e4
operating_point:
  rotor_speed: 30.0
  advance_ratio: 0.0
  inflow_ratio: 0.0
  air_density: 1.225
controls:
  theta0: 0.0
trim:
  steps_per_rev: 144
linearize:
  azimuths: 36
