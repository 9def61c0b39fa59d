#!/bin/bash
# Root locus of the bundled two-mass oscillator with velocity feedback from vel2 to force2:
#   negative gains (a damper, stabilizing) and positive gains (destabilizing, with crossings).
# Checks: every eigenvalue in the table equals the direct closed-loop eigenvalue at its gain,
# branches are continuous, each reported crossing has Re = 0 at the reported gain and frequency,
# the zeros are zeros of the open loop, and the plot is written.
# usage: bash run.sh BIN_DIR OUT_DIR
set -euo pipefail
BIN=${1:?usage: run.sh BIN_DIR OUT_DIR}
OUT=${2:?usage: run.sh BIN_DIR OUT_DIR}
HERE=$(cd "$(dirname "$0")" && pwd)
MODEL="$HERE/../../models/two_dof_oscillator/two_dof_oscillator.yaml"
mkdir -p "$OUT"
QUIET=${ASE_QUIET:+--quiet}

"$BIN/ase-export" "$MODEL" -o "$OUT/plant.json" -q
"$BIN/ase-rlocus" "$MODEL" --sweep gain=0:-0.1:-6 --feedback 'vel2->force2' -o "$OUT/damper.csv" $QUIET
"$BIN/ase-rlocus" "$MODEL" --sweep gain=0:0.05:3 --feedback 'vel2->force2' --format json \
  -o "$OUT/destabilizing.json" $QUIET
"$BIN/ase-rlocus" "$MODEL" --sweep gain=0.01:1.2:100 --log --feedback 'vel2->force2' \
  -o "$OUT/log.csv" $QUIET
# Bad ranges must fail with exit status 2.
if "$BIN/ase-rlocus" "$MODEL" --sweep gain=0:0:1 --feedback 'vel2->force2' -q 2>/dev/null; then
  echo "FAIL: zero step accepted"; exit 1
fi

/usr/bin/python3 - "$OUT" <<'PY'
import csv, json, sys
import numpy as np

out = sys.argv[1]
m = json.load(open(f"{out}/plant.json"))["matrices"]
M, Cd, K, F = (np.array(m[k], float) for k in ("M", "Cd", "K", "F"))
n = M.shape[0]
Mi = np.linalg.inv(M)
A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ K, -Mi @ Cd]])
B = np.vstack([np.zeros((n, 1)), Mi @ F])
C = np.hstack([np.zeros((1, n)), np.array(m["Cv"], float)[1:2, :]])  # vel2 = q2'

def closed(k):
    return np.linalg.eigvals(A + k * B @ C)

def check_table(path):
    lines = open(path).readlines()
    assert not any(l.startswith("#") for l in lines), "comment lines in the CSV"
    assert lines[0].strip() == "gain,point,branch,real,imag,freq_hz,damping,dominant_states", lines[0]
    rows = [r for r in csv.DictReader(lines) if r["point"] != "crossing"]
    by_param = {}
    for r in rows:
        by_param.setdefault(float(r["gain"]), []).append(complex(float(r["real"]), float(r["imag"])))
    for k, got in by_param.items():
        ref = closed(k)
        assert len(got) == len(ref)
        for z in ref:
            d = min(abs(z - g) for g in got)
            assert d < 1e-9 * (1 + abs(z)), f"{path}: gain {k}: eigenvalue {z} missing ({d})"
    # Continuity: a branch never jumps across the plane between successive points.
    branches = {}
    for r in rows:
        branches.setdefault(int(r["branch"]), []).append(complex(float(r["real"]), float(r["imag"])))
    for b, zs in branches.items():
        # (relative to |z|: on a logarithmic sweep far poles move in proportion to the gain)
        jumps = max(abs(zs[i + 1] - zs[i]) / (0.5 + abs(zs[i])) for i in range(len(zs) - 1))
        assert jumps < 0.5, f"{path}: branch {b} jumps by {jumps} (relative)"
    # Damping: every row's damping and freq_hz agree with the eigenvalue.
    for r in rows:
        z = complex(float(r["real"]), float(r["imag"]))
        assert abs(float(r["freq_hz"]) - abs(z) / (2 * np.pi)) < 1e-12
        assert abs(z) == 0 or abs(float(r["damping"]) + z.real / abs(z)) < 1e-12
        assert r["dominant_states"], "dominant_states empty"
    return by_param

damper = check_table(f"{out}/damper.csv")
check_table(f"{out}/log.csv")
# Velocity feedback with a negative gain adds damping: every pole stays stable.
assert all(z.real < 0 for zs in damper.values() for z in zs)

doc = json.load(open(f"{out}/destabilizing.json"))["tables"]
crossings = doc["crossings"]["rows"]
assert crossings, "expected crossings for positive velocity feedback"
for c in crossings:
    assert c["parameter"] == "gain", c
    ev = closed(c["value"])
    i = np.argmin(abs(ev - 1j * c["omega"]))
    assert abs(ev[i].real) < 1e-7 and abs(ev[i].imag - c["omega"]) < 1e-6, (c, ev)
    assert c["direction"] in ("to_unstable", "to_stable")
# Zeros of the open loop vel2/force2: G(z) = 0 (or z = 0, where the velocity output vanishes).
zeros = [complex(z["real"], z["imag"]) for z in doc["zeros"]["rows"]]
assert zeros
for z in zeros:
    g = (C @ np.linalg.solve(z * np.eye(2 * n) - A, B))[0, 0] if abs(z) > 1e-9 else 0.0
    assert abs(g) < 1e-8, (z, g)
print(f"rlocus example: {len(damper)} gains checked, {len(crossings)} crossings, "
      f"{len(zeros)} zeros")
PY

# Operating-point study: Goland wing flutter speed at three altitudes (re-linearized model).
"$BIN/ase-rlocus" --study "$HERE/flutter_study.yaml" -o "$OUT/flutter_study.csv" $QUIET
/usr/bin/python3 - "$OUT" <<'PY'
import csv, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(f"{out}/flutter_study.csv")))
assert list(rows[0].keys()) == ["case", "model", "altitude", "parameter", "row", "branch", "value",
                                "real", "imag", "freq_hz", "damping", "direction", "error"], rows[0]
flutter = {float(r["altitude"]): float(r["value"]) for r in rows
           if r["row"] == "crossing" and r["direction"] == "to_unstable"}
assert sorted(flutter) == [0.0, 2000.0, 4000.0], flutter
# docs/aeroelastic.md: Roger state-space flutter speed 136.90 m/s at sea level (published 137.2)
assert abs(flutter[0.0] - 136.90) < 0.02, flutter
# thinner air: the true flutter speed rises with altitude
assert flutter[0.0] < flutter[2000.0] < flutter[4000.0], flutter
print("rlocus study: flutter speed (m/s) by altitude " +
      ", ".join(f"{h:g} m: {v:.2f}" for h, v in sorted(flutter.items())))
PY

/usr/bin/python3 "$HERE/plot_rlocus.py" "$OUT/damper.csv" "$OUT/damper.png"
/usr/bin/python3 "$HERE/plot_rlocus.py" "$OUT/log.csv" "$OUT/log.png" --hz
test -s "$OUT/damper.png" && test -s "$OUT/log.png"
echo "rlocus example: OK ($OUT)"
