# Velocity and displacement feedback on the two-mass chain (models/two_dof_oscillator):
# minimize the RMS of mass 1's displacement under white force noise on mass 1 plus the force
# effort, with every mode damped at least 15 % (docs/control.md).
plants:
  - {name: nominal, file: ../../models/two_dof_oscillator/two_dof_oscillator.yaml}
measured: [disp1, vel2]
inputs: [force2]
performance: {disp1: 1}
effort: {force2: 0.1}
gain:
  start: [[0, 0]]
  lower: -20
  upper: 20
constraints:
  damping: {zeta_min: 0.15, omega_min: 0.01, rho: 100}
solver: {method: ipopt, tolerance: 1e-10}
history: history.csv
