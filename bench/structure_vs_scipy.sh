#!/usr/bin/env bash
# 50 lowest modes of a 1e5-DOF beam: asekit (Spectra shift-invert Lanczos on CHOLMOD) against
# SciPy's eigsh in shift-invert mode (SuperLU) on the same Matrix Market files.
# Usage: bash bench/structure_vs_scipy.sh BUILD_DIR [DOFS] [NEV]   (needs -DASE_BUILD_BENCH=ON)
set -euo pipefail
BUILD=${1:?usage: structure_vs_scipy.sh BUILD_DIR [DOFS] [NEV]}
DOFS=${2:-100000}
NEV=${3:-50}
BIN="$BUILD/bin/ase_bench_structure"
[ -x "$BIN" ] || { echo "missing $BIN: configure with -DASE_BUILD_BENCH=ON" >&2; exit 2; }
DIR=$(mktemp -d)
trap 'rm -rf "$DIR"' EXIT
"$BIN" --export "$DIR" "$DOFS" >/dev/null
ASE=$("$BIN" --solve "$DIR" "$NEV")
SCI=$(/usr/bin/python3 - "$DIR" "$NEV" <<'PY'
import json, resource, sys, time
import numpy as np
import scipy.io, scipy.sparse.linalg as sla
d, nev = sys.argv[1], int(sys.argv[2])
M = scipy.io.mmread(d + "/M.mtx").tocsc()
K = scipy.io.mmread(d + "/K.mtx").tocsc()
shift = 0.0  # clamped beam, K positive definite (same shift as asekit)
t0 = time.perf_counter()
w, v = sla.eigsh(K, k=nev, M=M, sigma=shift, which="LM", tol=1e-12)
t = time.perf_counter() - t0
w = np.sort(w)
print(json.dumps({"tool": "scipy", "dofs": K.shape[0], "nev": nev, "seconds": t,
                  "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
                  "f_first_rad_s": float(np.sqrt(max(w[0], 0))),
                  "f_last_rad_s": float(np.sqrt(max(w[-1], 0)))}))
PY
)
echo "$ASE"
echo "$SCI"
/usr/bin/python3 - "$ASE" "$SCI" <<'PY'
import json, sys
a, s = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print(f"time ratio scipy/asekit   = {s['seconds'] / a['seconds']:.2f}  "
      f"({s['seconds']:.3f} s / {a['seconds']:.3f} s)")
print(f"peak RSS ratio scipy/asekit = {s['peak_rss_mb'] / a['peak_rss_mb']:.2f}  "
      f"({s['peak_rss_mb']:.0f} MB / {a['peak_rss_mb']:.0f} MB)")
rel = abs(a['f_last_rad_s'] - s['f_last_rad_s']) / s['f_last_rad_s']
print(f"highest of the {a['nev']} frequencies agrees to {rel:.1e} (relative)")
sys.exit(0 if rel < 1e-6 else 1)
PY
