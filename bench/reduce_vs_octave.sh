#!/bin/bash
# Side by side: balanced truncation to order 20 by asekit (ase-reduce --method balanced, SLICOT
# AB09MD, balancing-free square root) and by GNU Octave control's btamodred (SLICOT AB09ID
# without weights, the same balancing-free square-root B&T) on the same matrices, for 1000 and
# 2000 states. Prints both times and the ratio Octave / asekit (> 1: asekit faster) and checks
# that the Hankel singular values agree. asekit's time includes reading the JSON model and
# writing the reduced one; Octave's is the btamodred call only.
# usage: bash bench/reduce_vs_octave.sh BIN_DIR [STATES...]   (default 1000 2000)
set -euo pipefail
BIN=${1:?usage: reduce_vs_octave.sh BIN_DIR [STATES...]}
shift
SIZES=${*:-1000 2000}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

printf '%8s %12s %12s %8s %12s\n' states asekit_s octave_s ratio hsv_rel_diff
for N in $SIZES; do
/usr/bin/python3 - "$WORK" "$N" <<'PY'
import json, sys
import numpy as np
work, n = sys.argv[1], int(sys.argv[2])
rng = np.random.default_rng(1234)
J = np.zeros((n, n))
for k in range(0, n - 1, 2):
    w = 1.0 + 0.5 * k; s = -0.02 * w
    J[k:k + 2, k:k + 2] = [[s, w], [-w, s]]
if n % 2:
    J[-1, -1] = -1.0
T = rng.standard_normal((n, n)) + 3.0 * np.sqrt(n) * np.eye(n)
A = T @ J @ np.linalg.inv(T)
B = T @ rng.standard_normal((n, 2))
C = rng.standard_normal((3, n)) @ np.linalg.inv(T)
model = {"asekit": 1, "kind": "state_space",
         "matrices": {"A": A.tolist(), "B": B.tolist(), "C": C.tolist(), "D": np.zeros((3, 2)).tolist()}}
json.dump(model, open(f"{work}/plant.json", "w"))
for name, m in (("A", A), ("B", B), ("C", C)):
    np.savetxt(f"{work}/{name}.txt", m, fmt="%.17g")
PY
  cat > "$WORK/bt.m" <<OCTAVE
pkg load control
A = load('$WORK/A.txt'); B = load('$WORK/B.txt'); C = load('$WORK/C.txt');
G = ss(A, B, C, zeros(3, 2));
tic; [Gr, info] = btamodred(G, 20); t = toc;
printf('%.6f\n', t);
printf('%.17g\n', info.hsv(1:20));
OCTAVE
  octave --no-gui --quiet "$WORK/bt.m" 2>/dev/null > "$WORK/oct.txt"
  OCT_T=$(head -1 "$WORK/oct.txt")
  t0=$(date +%s.%N)
  "$BIN/ase-reduce" "$WORK/plant.json" --method balanced --order 20 --no-error --quiet \
    --format json -o "$WORK/reduced.json" > "$WORK/ase.json"
  t1=$(date +%s.%N)
  /usr/bin/python3 - "$WORK" "$t0" "$t1" "$OCT_T" "$N" <<'PY'
import json, sys
work, t0, t1, oct_t, n = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
ase = json.load(open(f"{work}/ase.json"))["hsv"][:20]
octv = [float(x) for x in open(f"{work}/oct.txt").read().split()[1:21]]
diff = max(abs(a - o) / abs(o) for a, o in zip(ase, octv))
t = t1 - t0
print(f"{n:>8} {t:12.3f} {oct_t:12.3f} {oct_t / t:8.2f} {diff:12.2e}")
if diff > 1e-6:
    sys.exit(f"Hankel singular values differ by {diff:.2e}")
PY
done
