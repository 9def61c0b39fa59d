#!/usr/bin/env bash
# Campbell diagram of Coleman's ground-resonance rotor (models/ground_resonance): ase-linearize
# trims and linearizes it at seven rotor speeds, ase-periodic --campbell --floquet applies MBC,
# averages, runs Floquet and tracks the modes by MAC. The check compares the collective flap and
# lag tracks with their closed forms, requires every Floquet row on the track of the averaged
# mode with the same eigenvalue (the rotor is isotropic, so the two must agree), and finds the
# ground-resonance instability on the regressive lag track near the body frequency.
# plot_campbell.py draws the diagram (skipped when matplotlib is missing).
# Usage: bash run.sh BIN_DIR OUT_DIR
set -euo pipefail
BIN=${1:?usage: run.sh BIN_DIR OUT_DIR}
OUT=${2:?usage: run.sh BIN_DIR OUT_DIR}
HERE=$(cd "$(dirname "$0")" && pwd)
MODEL="$HERE/../../models/ground_resonance/rotor.yaml"
SPEEDS="10 20 30 40 50 60 70"
mkdir -p "$OUT"
: > "$OUT/linearize.log"
{
  echo "parameter: rotor_speed"
  echo "points:"
  for om in $SPEEDS; do echo "  - {value: $om, files: [ground_resonance_$om.yaml]}"; done
} > "$OUT/campbell.yaml"
for om in $SPEEDS; do
  "$BIN/ase-linearize" "$MODEL" --azimuths 8 --at rotor_speed=$om -o "$OUT/ground_resonance_$om.yaml" >> "$OUT/linearize.log"
done
"$BIN/ase-periodic" --campbell "$OUT/campbell.yaml" --floquet --steps 72 --quiet -o "$OUT/campbell.csv"
/usr/bin/python3 - "$OUT/campbell.csv" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
cols = ["track", "rotor_speed", "method", "freq_hz", "damping", "mac", "low_confidence", "dominant_dofs", "real", "imag"]
assert rows and list(rows[0].keys()) == cols, list(rows[0].keys())
lam = lambda r: complex(float(r["real"]), float(r["imag"]))
# models/ground_resonance/rotor.yaml: R = 5, e = 0.3, m = 8 kg/m, lag damper 3000 N m s/rad,
# 4 blades, hub 600 kg on 1.5e6 N/m, no flap or lag springs, hover, zero collective and inflow.
R, e, m, c_lag, N = 5.0, 0.3, 8.0, 3000.0, 4
I = m * (R - e) ** 3 / 3                      # blade inertia about the hinge
nu_lag2 = 1.5 * e / (R - e)                   # centrifugal lag stiffness e S Omega^2 / I
nu_flap2 = 1 + nu_lag2
body = math.sqrt(1.5e6 / (600 + N * m * (R - e)))
fail = []
avg = [r for r in rows if r["method"] == "mbc-average"]
for om in sorted({float(r["rotor_speed"]) for r in rows}):
    here = [r for r in avg if float(r["rotor_speed"]) == om]
    # Collective (and differential) flap: |lambda| = nu_beta Omega (no aerodynamic stiffness in hover).
    flap = [r for r in here if r["dominant_dofs"].startswith(("beta.collective", "beta.diff"))]
    f_ref = math.sqrt(nu_flap2) * om / (2 * math.pi)
    if len(flap) != 2 or any(abs(float(r["freq_hz"]) / f_ref - 1) > 1e-9 for r in flap):
        fail.append(f"collective flap at {om}: {[r['freq_hz'] for r in flap]} vs {f_ref}")
    # Collective lag: I z'' + c z' + nu_z^2 Omega^2 I z = 0 where it oscillates.
    s = c_lag / (2 * I)
    if nu_lag2 * om * om > s * s:
        ref = complex(-s, math.sqrt(nu_lag2 * om * om - s * s))
        lag = [r for r in here if r["dominant_dofs"].startswith(("zeta.collective", "zeta.diff"))]
        if len(lag) != 2 or any(abs(lam(r) - ref) > 1e-9 * abs(ref) for r in lag):
            fail.append(f"collective lag at {om}: {[lam(r) for r in lag]} vs {ref}")
# Every Floquet row sits on the track of the averaged mode with its eigenvalue (isotropic rotor).
for f in (r for r in rows if r["method"] == "floquet-mbc"):
    mates = [a for a in avg if a["track"] == f["track"] and a["rotor_speed"] == f["rotor_speed"]]
    if len(mates) != 1 or abs(lam(f) - lam(mates[0])) > 1e-6 * abs(lam(f)) or f["low_confidence"] != "false":
        fail.append(f"Floquet row {f['dominant_dofs']} at {f['rotor_speed']} (track {f['track']}) not on its track")
# Ground resonance: the unstable rows are the regressive lag mode on one track, at the high rotor
# speeds, near the body frequency (Coleman: the regressive lag frequency (1 - nu_z) Omega meets it).
unstable = [r for r in avg if float(r["damping"]) < 0]
tracks = {r["track"] for r in unstable}
if len(tracks) != 1 or not all(r["dominant_dofs"].startswith("zeta.cyclic1 regressive") for r in unstable):
    fail.append(f"unstable rows: {[(r['rotor_speed'], r['dominant_dofs']) for r in unstable]}")
elif not all(float(r["rotor_speed"]) >= 60 and abs(abs(lam(r)) / body - 1) < 0.1 for r in unstable):
    fail.append(f"instability not near the body frequency {body}: {[(r['rotor_speed'], abs(lam(r))) for r in unstable]}")
if fail:
    sys.exit("campbell check failed:\n  " + "\n  ".join(fail))
print(f"campbell ok: {len(rows)} rows, {len({r['track'] for r in rows})} tracks, "
      f"ground resonance on track {tracks.pop()} from {min(float(r['rotor_speed']) for r in unstable)} rad/s")
PY
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$HERE/plot_campbell.py" "$OUT/campbell.csv" "$OUT/campbell.png"
else
  echo "matplotlib not installed: campbell.png not drawn (the table was checked)"
fi
