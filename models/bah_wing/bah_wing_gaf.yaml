# BAH wing (Bisplinghoff, Ashley & Halfman jet-transport wing) GAFs from MSC Nastran SOL 145:
# QHH (10 x 10, mass-normalized modes) at Mach 0.0 and 0.2, 15 reduced frequencies each, in
# MKAERO1 order; k = omega REFC / (2 V) with REFC = 4.0 m (AERO card), i.e. b = 2.0 m.
asekit_gaf: 1
op4:
  file: bah_plane_qhh.op4
  matrix: QHH
  bdf: bah_plane_qhh.bdf
modes: [mode1, mode2, mode3, mode4, mode5, mode6, mode7, mode8, mode9, mode10]
