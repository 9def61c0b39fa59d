# Typical section (pitch-plunge airfoil with a trailing-edge flap): GAFs by Theodorsen's theory.
# Geometry of Theodorsen & Garrick's classic case (NACA Report 685, 1940): semichord b = 1 m,
# elastic axis a = -0.4 (30 % chord), flap hinge c = 0.6 (80 % chord). Per unit span (weight 1 m).
# Columns: modes plunge (w, m, up) and pitch (theta, rad, nose up); control flap (beta, rad, TE
# down); gust: vertical gust per unit gust angle w_g/V, phase referenced at the midchord (x0 = 0).
# Q in the Nastran convention f = q Q u (docs/aero.md); k = omega b / V.
asekit_gaf: 1
strip_theory:
  reference_semichord: 1.0
  mach: 0.0
  gust_reference_x: 0.0
  k: [0.0, 0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.25, 1.5, 2.0]
  stations:
    - {y: 0.0, semichord: 1.0, axis: -0.4, hinge: 0.6, x_mid: 0.0, weight: 1.0}
  modes:
    - {name: plunge, w: [1.0]}
    - {name: pitch, theta: [1.0]}
  controls:
    - {name: flap, beta: [1.0]}
  gusts: [gust]
