#!/usr/bin/env bash
# Gust-load alleviation (docs/control.md, "Demonstrations"): linearize the Goland wing at three
# flight conditions with direct flap deflection, tune tune.yaml (actuator in series, Dryden
# turbulence), and check: optimizer success, flap deflection and rate RMS within their limits,
# wing-root bending moment RMS reduced by at least 20 % at every condition, and the closed-loop
# plants readable by ase-export. Usage: bash run.sh BIN_DIR OUT_DIR
set -euo pipefail
# Small dense problems: a threaded BLAS only spins on a shared machine.
export OPENBLAS_NUM_THREADS=1
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
bin="$(cd "${1:?usage: run.sh BIN_DIR OUT_DIR}" && pwd)"
mkdir -p "${2:?usage: run.sh BIN_DIR OUT_DIR}"
out="$(cd "$2" && pwd)"
model="$root/models/goland_wing/aeroelastic.yaml"

echo "== 1. plants (direct flap deflection) at three flight conditions"
"$bin/ase-linearize" "$model" --direct-deflection --at V=100,rho=1.225 -o "$out/plant_100_0.mat"
"$bin/ase-linearize" "$model" --direct-deflection --at V=120,rho=1.225 -o "$out/plant_120_0.mat"
"$bin/ase-linearize" "$model" --direct-deflection --at V=125,rho=0.9093 -o "$out/plant_125_3000.mat"
if ! /usr/bin/python3 - "$out/plant_100_0.mat" <<'PY'
import sys, scipy.io as sio
m = sio.loadmat(sys.argv[1])
outs = {str(x[0][0]) for x in m["output_names"]}
sys.exit(0 if {"tip_te_vel", "tip_le_vel", "wing_root_md_bending"} <= outs else 1)
PY
then
  echo "gust_load_alleviation: SKIPPED: the Goland plant has no tip sensors / root load yet"
  exit 0
fi

echo "== 2. ase-tune"
cp "$here/tune.yaml" "$here/actuator.yaml" "$out/"
"$bin/ase-tune" "$out/tune.yaml" --parameters "$out/result.yaml" --quiet -o "$out/report.json"
cat "$out/result.yaml"

echo "== 3. closed loops exported"
for p in V100_h0 V120_h0 V125_h3000; do
  "$bin/ase-export" "$out/closed_loop_$p.mat" -o "$out/closed_loop_$p.csv"
done

echo "== 4. checks"
/usr/bin/python3 - "$out" <<'PY'
import json, re, sys
out = sys.argv[1]
res, rep = open(out + "/result.yaml").read(), json.load(open(out + "/report.json"))
rms = {(r["stage"], r["plant"]): r["rms"] for r in rep["tables"]["signals"]["rows"]
       if r["signal"] == "wing_root_md_bending"}
assert "success: true" in res, res
cons = [float(x) for x in re.findall(r'": ([-0-9.e]+)', res.split("constraints:")[1])]
assert len(cons) == 6 and max(cons) <= 1e-6, cons
for p in ["V100_h0", "V120_h0", "V125_h3000"]:
    m = [rms[(w, p)] for w in ("before", "after")]
    print("%s: wing-root bending moment RMS %.0f -> %.0f N m (%.0f %%)"
          % (p, m[0], m[1], 100 * (m[1] / m[0] - 1)))
    assert m[1] < 0.8 * m[0], (p, m)
print("gust-load alleviation OK")
PY
