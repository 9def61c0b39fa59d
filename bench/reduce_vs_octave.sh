#!/bin/bash
# Side by side: balanced truncation to order 20 by asekit (ase-reduce --method balanced: SLICOT
# AB09MD's balancing-free square-root algorithm, TB01KD + SB03OU + SVD) and by GNU Octave
# control's btamodred (SLICOT AB09ID without weights, the same balancing-free square-root B&T)
# on the same matrices, for 1000 and 2000 states. Prints wall-clock and CPU times, the ratios
# Octave / asekit (> 1: asekit faster) and checks that the Hankel singular values agree.
# asekit's times are the whole ase-reduce process (reading the .mat model written beforehand by
# ase-export, writing the reduced one); Octave's are the btamodred call only. CPU times count
# every thread (OpenBLAS may use several); on a shared machine compare those.
# usage: bash bench/reduce_vs_octave.sh BIN_DIR [STATES...]   (default 1000 2000)
set -euo pipefail
BIN=${1:?usage: reduce_vs_octave.sh BIN_DIR [STATES...]}
shift
SIZES=${*:-1000 2000}
command -v octave > /dev/null || { echo "GNU Octave is not installed (apt-get install octave octave-control)"; exit 1; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)  ($(nproc) cores)"
printf '%8s %10s %10s %10s %10s %9s %9s %12s\n' states ase_wall ase_cpu oct_wall oct_cpu ratio_wall ratio_cpu hsv_rel_diff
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
  "$BIN/ase-export" "$WORK/plant.json" -o "$WORK/plant.mat" > /dev/null
  cat > "$WORK/bt.m" <<OCTAVE
pkg load control
A = load('$WORK/A.txt'); B = load('$WORK/B.txt'); C = load('$WORK/C.txt');
G = ss(A, B, C, zeros(3, 2));
c0 = cputime; tic; [Gr, info] = btamodred(G, 20); t = toc; c = cputime - c0;
printf('%.6f %.6f\n', t, c);
printf('%.17g\n', info.hsv(1:20));
OCTAVE
  octave --no-gui --quiet "$WORK/bt.m" 2>/dev/null > "$WORK/oct.txt"
  /usr/bin/time -f "%e %U %S" -o "$WORK/ase_time.txt" \
    "$BIN/ase-reduce" "$WORK/plant.mat" --method balanced --order 20 --no-error --quiet \
    --format json -o "$WORK/reduced.mat" > "$WORK/ase.json"
  /usr/bin/python3 - "$WORK" "$N" <<'PY'
import json, sys
work, n = sys.argv[1], sys.argv[2]
wall, user, sys_t = (float(x) for x in open(f"{work}/ase_time.txt").read().split()[-3:])
oct_lines = open(f"{work}/oct.txt").read().split("\n")
oct_wall, oct_cpu = (float(x) for x in oct_lines[0].split())
ase = [r["hsv"] for r in json.load(open(f"{work}/ase.json"))["tables"]["hsv"]["rows"]][:20]
octv = [float(x) for x in oct_lines[1:21]]
diff = max(abs(a - o) / abs(o) for a, o in zip(ase, octv))
cpu = user + sys_t
print(f"{n:>8} {wall:10.3f} {cpu:10.3f} {oct_wall:10.3f} {oct_cpu:10.3f} {oct_wall / wall:9.2f} {oct_cpu / cpu:9.2f} {diff:12.2e}")
if diff > 1e-6:
    sys.exit(f"Hankel singular values differ by {diff:.2e}")
PY
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
