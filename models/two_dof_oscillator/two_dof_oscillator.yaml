# Two masses on springs (a wing section in plunge with a store, reduced to a textbook model):
#
#   ground --k1-- m1 --k2-- m2        M q'' + Cd q' + K q = F u + Fw w
#
# M = diag(2, 1) kg, K = [[3, -1], [-1, 1]] N/m: undamped natural frequencies
# omega^2 = 0.5 and 2 (rad/s)^2, i.e. 0.11254 Hz and 0.22508 Hz.
# Rayleigh damping Cd = 0.1 M + 0.02 K: zeta_i = 0.1 / (2 omega_i) + 0.02 omega_i / 2,
# i.e. 0.077782 (mode 1) and 0.049497 (mode 2).
# Input: force on m2 (N); disturbance: force on m1 (N); outputs: q1 (m), q2' (m/s), q2'' (m/s^2).
asekit: 1
kind: second_order
operating_point:
  info:
    description: two-mass spring chain with Rayleigh damping (models/two_dof_oscillator/README.md)
dofs:
  - {name: q1, unit: m, description: displacement of mass 1}
  - {name: q2, unit: m, description: displacement of mass 2}
inputs:
  - {name: force2, unit: N, description: force on mass 2}
disturbances:
  - {name: force1, unit: N, description: disturbance force on mass 1}
outputs:
  - {name: disp1, unit: m, description: displacement of mass 1}
  - {name: vel2, unit: m/s, description: velocity of mass 2}
  - {name: acc2, unit: m/s^2, description: acceleration of mass 2}
matrices:
  M: [[2, 0], [0, 1]]
  Cd: [[0.26, -0.02], [-0.02, 0.12]]
  K: [[3, -1], [-1, 1]]
  F: [[0], [1]]
  Fw: [[1], [0]]
  Cq: [[1, 0], [0, 0], [0, 0]]
  Cv: [[0, 0], [0, 1], [0, 0]]
  Ca: [[0, 0], [0, 0], [0, 1]]
