#!/usr/bin/env bash
# Side by side: eigen-analysis of a 500-state model by ase-modes against GNU Octave's eig.
#   bash bench/modes_vs_octave.sh [BIN_DIR]      (default build/bin; not part of make test)
# The same state matrix goes to both through one .mat file written by ase-export. ase-modes is
# timed as a whole process (read .mat, dgeev with left and right eigenvectors, participation,
# write CSV); Octave is timed inside one session for [V, D, W] = eig(A) (the same work: right
# and left eigenvectors) and for eig(A) (eigenvalues only). One run each; prints the ratio.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$(cd "${1:-$root/build/bin}" && pwd)"
command -v octave >/dev/null || { echo "modes_vs_octave: octave not installed" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# 250 masses in a chain with uneven springs and Rayleigh damping: 500 states
# (the model of bench/modes_bench.cpp).
/usr/bin/python3 - "$tmp/chain.yaml" <<'PY'
import sys
n = 250
M = [1.0 + 0.5 * ((i * 3) % 5) / 4.0 for i in range(n)]
K = [[0.0] * n for _ in range(n)]
for i in range(n):
    k = 1000.0 * (1.0 + 0.3 * ((i * 7) % 11) / 10.0)
    K[i][i] += k
    if i > 0:
        K[i - 1][i - 1] += k; K[i - 1][i] -= k; K[i][i - 1] -= k
rows = lambda m: "[" + ", ".join("[" + ", ".join(repr(v) for v in r) + "]" for r in m) + "]"
Mm = [[M[i] if i == j else 0.0 for j in range(n)] for i in range(n)]
C = [[0.01 * Mm[i][j] + 1e-4 * K[i][j] for j in range(n)] for i in range(n)]
with open(sys.argv[1], "w") as f:
    f.write("kind: second_order\nmatrices:\n")
    f.write("  M: " + rows(Mm) + "\n  Cd: " + rows(C) + "\n  K: " + rows(K) + "\n")
PY
"$bin/ase-export" "$tmp/chain.yaml" --state-space -o "$tmp/chain.mat" --quiet

# Wall clock and CPU time (user + sys) of each: on a shared machine the CPU time is the steadier.
/usr/bin/time -f '%e %U %S' -o "$tmp/time" "$bin/ase-modes" "$tmp/chain.mat" -o "$tmp/modes.csv"
read -r ase_wall ase_user ase_sys < "$tmp/time"
ase_cpu=$(echo "$ase_user + $ase_sys" | bc -l)

read -r oct_wall oct_cpu oct_v_wall oct_v_cpu < <(octave --no-gui --quiet --eval "
  load('$tmp/chain.mat', 'A');
  c = cputime; tic; [V, D, W] = eig(A); t1 = toc; c1 = cputime - c;
  c = cputime; tic; e = eig(A); t2 = toc; c2 = cputime - c;
  printf('%.6f %.6f %.6f %.6f\\n', t1, c1, t2, c2);" 2>/dev/null)

modes=$(($(wc -l < "$tmp/modes.csv") - 1))
printf 'model: 500 states, %d modes reported by ase-modes\n' "$modes"
printf '%-55s %9s %9s\n' "" "wall (s)" "cpu (s)"
printf '%-55s %9.3f %9.3f\n' "ase-modes (whole process, vectors + participation)" "$ase_wall" "$ase_cpu"
printf '%-55s %9.3f %9.3f\n' "octave [V,D,W] = eig(A) (compute only)" "$oct_wall" "$oct_cpu"
printf '%-55s %9.3f %9.3f\n' "octave eig(A) (eigenvalues only)" "$oct_v_wall" "$oct_v_cpu"
printf 'ratio ase-modes / octave [V,D,W] = eig(A): wall %.2f, cpu %.2f\n' \
  "$(echo "$ase_wall / $oct_wall" | bc -l)" "$(echo "$ase_cpu / $oct_cpu" | bc -l)"
