#!/bin/bash
# The bundled helicopter in free flight (models/helicopter_free_flight, docs/free-flight.md):
# trimmed in hover, its flight-dynamics modes followed from hover to 60 m/s (ase-rlocus
# re-linearizes the free-flight kind at every speed), drawn as a PNG, and the 80 m/s model
# exported. Checks: the hover trim converges; the locus at speed 0 has exactly the eigenvalues of
# the model ase-linearize writes at hover (two routes, one model); every row's frequency and
# damping agree with its eigenvalue; the exported 80 m/s model carries its operating point.
# usage: bash run.sh BIN_DIR OUT_DIR   (about 5 minutes on two cores: every speed is a trim)
set -euo pipefail
BIN=${1:?usage: run.sh BIN_DIR OUT_DIR}
OUT=${2:?usage: run.sh BIN_DIR OUT_DIR}
HERE=$(cd "$(dirname "$0")" && pwd)
MODEL="$HERE/../../models/helicopter_free_flight/helicopter.yaml"
mkdir -p "$OUT"
QUIET=${ASE_QUIET:+--quiet}

"$BIN/ase-trim" "$MODEL" --format json -o "$OUT/hover_trim.json" $QUIET
"$BIN/ase-linearize" "$MODEL" -o "$OUT/hover.json" $QUIET
"$BIN/ase-rlocus" "$MODEL" --sweep speed=0:30:60 -o "$OUT/speed_locus.csv" $QUIET
"$BIN/ase-linearize" "$MODEL" --at speed=80 -o "$OUT/helicopter_80.mat" $QUIET
"$BIN/ase-linearize" "$MODEL" --at speed=80 -o "$OUT/helicopter_80.json" $QUIET
# A turn on the spot is not a steady turn: exit status 2.
if "$BIN/ase-trim" "$MODEL" --at turn_rate=0.1 -q 2>/dev/null; then
  echo "FAIL: a turn at zero speed was accepted"; exit 1
fi

/usr/bin/python3 - "$OUT" <<'PY'
import csv, json, sys
import numpy as np

out = sys.argv[1]
trim = json.load(open(f"{out}/hover_trim.json"))
assert trim["metadata"]["converged"] == "true", trim["metadata"]
A = np.array(json.load(open(f"{out}/hover.json"))["matrices"]["A"], float)
ref = np.linalg.eigvals(A)
rows = [r for r in csv.DictReader(open(f"{out}/speed_locus.csv")) if r["point"] != "crossing"]
hover = [complex(float(r["real"]), float(r["imag"])) for r in rows if float(r["speed"]) == 0.0]
assert len(hover) == len(ref) == 9, (len(hover), len(ref))
for z in ref:
    d = min(abs(z - g) for g in hover)
    assert d < 1e-9 * (1 + abs(z)), f"hover eigenvalue {z} missing from the locus ({d})"
for r in rows:
    z = complex(float(r["real"]), float(r["imag"]))
    assert abs(float(r["freq_hz"]) - abs(z) / (2 * np.pi)) < 1e-12
    assert abs(z) == 0 or abs(float(r["damping"]) + z.real / abs(z)) < 1e-12
speeds = sorted({float(r["speed"]) for r in rows})
assert speeds[0] == 0.0 and speeds[-1] == 60.0, speeds
op = {p["name"]: p["value"] for p in json.load(open(f"{out}/helicopter_80.json"))["operating_point"]["parameters"]}
assert op["speed"] == 80.0 and abs(np.hypot(op["u"], op["w"]) - 80.0) < 1e-9, op
print(f"helicopter free flight: {len(speeds)} speeds from 0 to 60 m/s, hover modes checked, "
      f"80 m/s model exported")
PY

if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$HERE/../rlocus/plot_rlocus.py" "$OUT/speed_locus.csv" "$OUT/speed_locus.png"
  test -s "$OUT/speed_locus.png"
else
  echo "matplotlib missing: plot skipped"
fi
test -s "$OUT/helicopter_80.mat"
echo "helicopter free-flight example: OK ($OUT)"
