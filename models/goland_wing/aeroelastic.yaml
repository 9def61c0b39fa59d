# Goland wing aeroelastic model (benchmarks.md "Flutter"): beam modes of goland_wing.yaml,
# Theodorsen strip theory, a Roger fit. SI units. docs/aeroelastic.md describes every key.
kind: aeroelastic
name: goland_wing
density: 1.225              # kg/m^3, sea level: default density of flutter sweeps
structure:
  file: goland_wing.yaml    # beam model (flap + torsion, 20 elements)
  modes: 4                  # lowest modes kept: bending 1, torsion 1, bending 2, torsion 2
  damping: {kind: viscous, values: [0.0]}
aero:
  strip_theory:
    semichord: 0.9144       # m, b = chord / 2 (k = omega b / V)
    axis: -0.34             # elastic axis at 33 % chord: (0.33 - 0.5) c = -0.34 b
    hinge: 0.6              # flap hinge at 80 % chord
    flap: [4.064, 6.096]    # outer third of the span (m)
    strips: 40
    gust: true
  k: [0, 0.02, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7, 0.8, 1.0,
      1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0]
fit:
  method: roger
  lags: [0.05, 0.2, 0.5, 1.0]   # chosen for the flutter range k ~ 0.2..1 (Roger rule k_max/i: 131 m/s)
