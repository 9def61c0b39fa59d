#!/usr/bin/env bash
# The asekit demo (make demo): export a bundled model to MATLAB .mat and CSV, print its modes.
#   bash examples/demo/run.sh BIN_DIR OUT_DIR
# Each step is one tool call; the checks at the end make the script fail when a result is wrong.
# Later issues add steps here (keep it a flat list).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
bin="$(cd "${1:?usage: run.sh BIN_DIR OUT_DIR}" && pwd)"
mkdir -p "${2:?usage: run.sh BIN_DIR OUT_DIR}"
out="$(cd "$2" && pwd)"
turbine="$root/models/nrel5mw_parked/nrel5mw_parked.lin"
oscillator="$root/models/two_dof_oscillator/two_dof_oscillator.yaml"
fail() { echo "demo: FAILED: $*" >&2; exit 1; }

echo "== 1. NREL 5-MW parked turbine (OpenFAST .lin) -> MATLAB .mat and CSV"
"$bin/ase-export" "$turbine" -o "$out/nrel5mw_parked.mat"
"$bin/ase-export" "$turbine" -o "$out/nrel5mw_parked.csv"

echo "== 2. Its modes (natural frequency, damping ratio, dominant states)"
"$bin/ase-modes" "$turbine"
"$bin/ase-modes" "$turbine" -o "$out/nrel5mw_parked_modes.csv"

echo "== 3. The modes again, from the exported .mat and CSV files"
"$bin/ase-modes" "$out/nrel5mw_parked.mat" -o "$out/nrel5mw_parked_modes_from_mat.csv"
"$bin/ase-modes" "$out/nrel5mw_parked.csv" -o "$out/nrel5mw_parked_modes_from_csv.csv"

echo "== 4. Two-mass oscillator (YAML second-order model) -> .mat, modes as JSON"
"$bin/ase-export" "$oscillator" -o "$out/two_dof_oscillator.mat"
"$bin/ase-modes" "$oscillator" --format json -o "$out/two_dof_oscillator_modes.json"

echo "== 5. Rotor in forward flight: trim -> periodic linearization -> MBC -> Floquet"
rotor="$root/models/rotor_forward_flight/rotor.yaml"
"$bin/ase-trim" "$rotor" --format json -o "$out/rotor_trim.json"
"$bin/ase-linearize" "$rotor" --azimuths 36 -o "$out/rotor_forward_flight_periodic.mat"
"$bin/ase-periodic" "$out/rotor_forward_flight_periodic.mat" --mbc --floquet --quiet \
  --modes "$out/rotor_forward_flight_modes.csv"
cat "$out/rotor_forward_flight_modes.csv"

echo "== 6. Goland wing: strip-theory GAFs -> Roger fit -> plant.mat -> flutter speed"
goland="$root/models/goland_wing/aeroelastic.yaml"
"$bin/ase-linearize" "$goland" --at V=120,rho=1.225 -o "$out/goland_plant.mat"
"$bin/ase-flutter" "$goland" --sweep velocity=100:5:170 --method ss --format json -q \
  -o "$out/goland_flutter.json"
/usr/bin/python3 -c 'import json, sys
c = [x for x in json.load(open(sys.argv[1]))["tables"]["crossings"]["rows"] if x["kind"] == "flutter"][0]
print("Goland wing flutter: %.2f m/s at %.2f rad/s (Goland: 137.2 m/s, 70.7 rad/s)" % (c["value"], c["omega"]))' \
  "$out/goland_flutter.json"

echo "== checks"
for f in nrel5mw_parked.mat nrel5mw_parked.csv nrel5mw_parked_modes.csv two_dof_oscillator.mat \
         two_dof_oscillator_modes.json; do
  [ -s "$out/$f" ] || fail "$out/$f missing or empty"
done
# Lossless exchange: the exported files give the very same modes, digit for digit.
cmp -s "$out/nrel5mw_parked_modes.csv" "$out/nrel5mw_parked_modes_from_mat.csv" ||
  fail ".mat export changed the modes"
cmp -s "$out/nrel5mw_parked_modes.csv" "$out/nrel5mw_parked_modes_from_csv.csv" ||
  fail "CSV export changed the modes"
# 30 states: one real yaw pair plus 14 oscillatory modes = 16 rows; first tower fore-aft and
# side-side modes near 0.32 Hz (models/nrel5mw_parked/README.md).
/usr/bin/python3 - "$out/nrel5mw_parked_modes.csv" "$out/two_dof_oscillator_modes.json" <<'PY'
import csv, json, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 16, f"expected 16 modes, got {len(rows)}"
tower = [float(r["freq_hz"]) for r in rows if "ED_TFA1" in r["dominant_states"] or "ED_TSS1" in r["dominant_states"]]
assert any(abs(f - 0.324) < 0.01 for f in tower) and any(abs(f - 0.314) < 0.01 for f in tower), tower
modes = json.load(open(sys.argv[2]))["tables"]["modes"]["rows"]
w = [math.sqrt(0.5), math.sqrt(2.0)]
for m, wi in zip(modes, w):
    assert abs(m["freq_hz"] - wi / (2 * math.pi)) < 1e-12, m
    assert abs(m["damping"] - (0.1 / (2 * wi) + 0.02 * wi / 2)) < 1e-12, m
PY
/usr/bin/python3 - "$out/rotor_trim.json" "$out/rotor_forward_flight_modes.csv" <<'PY'
import csv, json, sys
trim = json.load(open(sys.argv[1]))
assert trim["metadata"]["converged"] == "true", trim["metadata"].get("message")
for t in trim["tables"]["targets"]["rows"]:
    assert abs(t["residual"]) <= 1e-6 * max(1.0, abs(t["target"])), t
rows = list(csv.DictReader(open(sys.argv[2])))
assert len(rows) == 8, f"expected 8 rotor modes (16 states), got {len(rows)}"
assert all(float(r["damping"]) > 0 for r in rows), "the trimmed rotor should be stable"
PY
/usr/bin/python3 - "$out/goland_flutter.json" <<'PY'
import json, sys
flutter = [c for c in json.load(open(sys.argv[1]))["tables"]["crossings"]["rows"] if c["kind"] == "flutter"]
assert flutter, "no flutter crossing found"
assert abs(flutter[0]["value"] - 137.2) < 0.02 * 137.2, flutter[0]
assert abs(flutter[0]["omega"] - 70.7) < 0.02 * 70.7, flutter[0]
PY
echo "demo: all results in $out"
