#!/bin/bash
# Gust study on a generated rigid typical section (make_plants.py) at three airspeeds:
# Dryden and von Karman turbulence over four scale lengths, run in parallel by
# `ase-gust --study`, one tidy CSV, A-bar plotted to PNG. Also a 1-cos discrete-gust run.
# Checks (plot_study.py): 96 rows, no failed case, A-bar = rms / sigma, finite N0, the Lyapunov
# and frequency paths agree (1e-6 Dryden, 2e-2 von Karman with the 6th-order fit), A-bar of
# the shear grows with V; the discrete run finds a critical H inside 9..107 m.
# usage: bash run.sh BIN_DIR OUT_DIR
set -euo pipefail
BIN=${1:?usage: run.sh BIN_DIR OUT_DIR}
OUT=${2:?usage: run.sh BIN_DIR OUT_DIR}
HERE=$(cd "$(dirname "$0")" && pwd)
QUIET=${ASE_QUIET:+--quiet}
mkdir -p "$OUT/plants"
/usr/bin/python3 "$HERE/make_plants.py" "$OUT/plants" 30 45 60
cp "$HERE/study.yaml" "$OUT/study.yaml"

"$BIN/ase-gust" --study "$OUT/study.yaml" -o "$OUT/study.csv" $QUIET
"$BIN/ase-gust" "$OUT/plants/section_v45.yaml" --discrete --outputs shear,torque \
  --format json -o "$OUT/discrete.json" --histories "$OUT/discrete_histories.csv" $QUIET
# Missing velocity must be a clear error (exit status 2).
sed '/parameters:/d' "$OUT/plants/section_v45.yaml" > "$OUT/no_v.yaml"
if "$BIN/ase-gust" "$OUT/no_v.yaml" --quiet 2>"$OUT/no_v.err"; then
  echo "FAIL: a plant without V was accepted"; exit 1
fi
grep -q "velocity" "$OUT/no_v.err" || { echo "FAIL: no velocity message"; exit 1; }

/usr/bin/python3 "$HERE/plot_study.py" "$OUT/study.csv" "$OUT/gust_study.png"
/usr/bin/python3 - "$OUT/discrete.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))["tables"]
peaks = d["peaks"]["rows"]
for p in peaks:
    assert 9 <= p["critical_H_m"] <= 107, p
    assert abs(p["peak"]) > 0, p
assert len(d["cases"]["rows"]) == 12 * len(peaks)  # one row per output and gradient length
print("discrete gust: critical H", {p["output"]: p["critical_H_m"] for p in peaks})
PY
echo "OK: $OUT/study.csv, $OUT/gust_study.png"
