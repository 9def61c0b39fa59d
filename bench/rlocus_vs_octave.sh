#!/bin/bash
# Side by side: ase-rlocus vs GNU Octave (control package) on the same plant for many gains.
# Octave: a loop of eig(A + k*B*C) (the eigenvalue loop rlocus performs, without branch tracking),
# asekit: ase-rlocus with tracking, refinement and crossings (--dominant 0: no participation).
# Prints both wall-clock times and the ratio Octave / asekit (> 1: asekit faster).
# usage: bash bench/rlocus_vs_octave.sh BIN_DIR [STATES=200] [GAINS=1000]
set -euo pipefail
BIN=${1:?usage: rlocus_vs_octave.sh BIN_DIR [STATES] [GAINS]}
N=${2:-200}
G=${3:-1000}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

/usr/bin/python3 - "$WORK" "$N" <<'PY'
import json, sys
import numpy as np
work, n = sys.argv[1], int(sys.argv[2])
rng = np.random.default_rng(1234)
A = np.zeros((n, n))
for k in range(0, n - 1, 2):
    w = 1.0 + 0.5 * k; s = -0.02 * w
    A[k:k + 2, k:k + 2] = [[s, w], [-w, s]]
if n % 2:
    A[-1, -1] = -1.0
T = rng.standard_normal((n, n)) + 3.0 * np.sqrt(n) * np.eye(n)
Ti = np.linalg.inv(T)
A = T @ A @ Ti
B = T @ rng.standard_normal((n, 1))
C = rng.standard_normal((1, n)) @ Ti
model = {"asekit": 1, "kind": "state_space",
         "matrices": {"A": A.tolist(), "B": B.tolist(), "C": C.tolist(), "D": [[0.0]]}}
json.dump(model, open(f"{work}/plant.json", "w"))
for name, m in (("A", A), ("B", B), ("C", C)):
    np.savetxt(f"{work}/{name}.txt", np.atleast_2d(m), fmt="%.17g")
PY

STEP=$(/usr/bin/python3 -c "print(-2.0/($G-1))")
t0=$(date +%s.%N)
# ase-rlocus parallelizes over gains: one BLAS thread per worker avoids oversubscription.
OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1} "$BIN/ase-rlocus" "$WORK/plant.json" --sweep "gain=0:$STEP:-2" --dominant 0 -q -o "$WORK/locus.csv"
t1=$(date +%s.%N)
ASE=$(/usr/bin/python3 -c "print($t1-$t0)")

cat > "$WORK/loop.m" <<OCTAVE
pkg load control
A = load('$WORK/A.txt'); B = load('$WORK/B.txt'); C = load('$WORK/C.txt');
if rows(B) == 1, B = B.'; end
gains = linspace(0, -2, $G);
tic;
E = zeros(rows(A), numel(gains));
for i = 1:numel(gains)
  E(:, i) = eig(A + gains(i) * B * C);
end
printf('%.6f\n', toc);
OCTAVE
OCT=$(octave --no-gui --quiet "$WORK/loop.m" 2>/dev/null | tail -1)

ROWS=$(($(grep -vc '^#' "$WORK/locus.csv") - 1))
echo "plant: $N states, $G gains ($ROWS table rows)"
echo "asekit ase-rlocus (tracking, refinement, crossings, all cores): ${ASE} s (includes start-up and writing)"
echo "octave eig loop (eigenvalues only, no tracking):               ${OCT} s"
/usr/bin/python3 -c "print('ratio octave / asekit: %.2f' % ($OCT / $ASE))"
