#!/usr/bin/env bash
# Goland wing active flutter suppression (docs/control.md, "Demonstrations"):
#   1. ase-linearize the wing with its flap actuator at the three tuning speeds and on a grid;
#   2. ase-tune tune.yaml (washout + static velocity feedback to the flap command);
#   3. ase-rlocus before: the open-loop velocity sweep finds flutter at ~137 m/s;
#      ase-rlocus after: the gain locus of the tuned controller at 165 m/s (unstable at gain 0,
#      stable at the tuned gain 1);
#   4. checks: optimizer success, every RMS and damping constraint met at every tuning speed,
#      closed-loop flutter speed (first unstable grid speed) >= 1.15 x the open-loop one.
# Usage: bash run.sh BIN_DIR OUT_DIR
set -euo pipefail
# Small dense problems: a threaded BLAS only spins on a shared machine.
export OPENBLAS_NUM_THREADS=1
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
bin="$(cd "${1:?usage: run.sh BIN_DIR OUT_DIR}" && pwd)"
mkdir -p "${2:?usage: run.sh BIN_DIR OUT_DIR}"
out="$(cd "$2" && pwd)"
model="$root/models/goland_wing/aeroelastic.yaml"
fail() { echo "flutter_suppression: FAILED: $*" >&2; exit 1; }

echo "== 1. plants (actuator, tip sensors) at the tuning speeds and on a grid 100..220 m/s"
for v in 120 150 165 $(seq 100 4 220); do
  [ -e "$out/plant_$v.mat" ] ||
    "$bin/ase-linearize" "$model" --at "V=$v,rho=1.225" -o "$out/plant_$v.mat" >/dev/null
done
if ! /usr/bin/python3 - "$out/plant_120.mat" <<'PY'
import sys, scipy.io as sio
m = sio.loadmat(sys.argv[1])
names = lambda k: [str(x[0][0]) for x in m[k]]
need = {"flap_cmd"} - set(names("input_names")) | {"tip_te_vel", "tip_le_vel", "flap",
        "flap_rate", "wing_root_md_bending"} - set(names("output_names"))
sys.exit(1 if need else 0)
PY
then
  echo "flutter_suppression: SKIPPED: the Goland plant has no flap actuator / tip sensors yet"
  exit 0
fi

echo "== 2. ase-tune"
cp "$here/tune.yaml" "$out/tune.yaml"
"$bin/ase-tune" "$out/tune.yaml" --parameters "$out/result.yaml" --quiet
cat "$out/result.yaml"

echo "== 3. ase-rlocus before (velocity sweep, open loop) and after (gain locus at 165 m/s)"
"$bin/ase-rlocus" "$model" --sweep V=100:2:220 --at rho=1.225 --format json -q \
  -o "$out/rlocus_before.json"
"$bin/ase-rlocus" "$out/plant_165.mat" --sweep gain=0:0.02:1 \
  --feedback "controller:$out/controller.mat" --format json -q -o "$out/rlocus_after_165.json"

echo "== 4. checks"
/usr/bin/python3 - "$out" <<'PY'
import json, re, sys
import numpy as np, scipy.io as sio
out = sys.argv[1]
res = open(out + "/result.yaml").read()
assert "success: true" in res, res
cons = [float(x) for x in re.findall(r'"V\d+: [a-z_ ]+": ([-0-9.e]+)', res)]
# The tuned parameters in .mat agree with the YAML result digit for digit.
pm = sio.loadmat(out + "/parameters.mat")
k = [float(x) for x in re.search(r"K: \[\[([-0-9.e]+), ([-0-9.e]+)\]\]", res).groups()]
assert pm["K"].shape == (1, 2) and list(pm["K"][0]) == k, (pm["K"], k)
assert pm["washout_k"][0, 0] == float(re.search(r"washout.*? k: ([-0-9.e]+)", res).group(1))
assert pm["success"][0, 0] == 1
assert len(cons) == 9 and max(cons) <= 1e-6, cons
before = [c for c in json.load(open(out + "/rlocus_before.json"))["tables"]["crossings"]["rows"]
          if c["direction"] == "to_unstable"]
v_ol = min(c["value"] for c in before)
assert abs(v_ol - 137.2) < 0.03 * 137.2, v_ol  # Goland: 137.2 m/s (docs/aeroelastic.md)
after = json.load(open(out + "/rlocus_after_165.json"))["tables"]["crossings"]["rows"]
assert any(c["direction"] == "to_stable" for c in after), after

# Closed loop on the grid: plant + tuned controller (controller.mat written by ase-tune).
c = sio.loadmat(out + "/controller.mat")
cn = lambda m, k: [str(x[0][0]) for x in m[k]]
def max_real(v):
    p = sio.loadmat("%s/plant_%d.mat" % (out, v))
    yo = cn(p, "output_names")
    C = p["C"][[yo.index(n) for n in cn(c, "input_names")]]
    B = p["B"][:, [cn(p, "input_names").index(n) for n in cn(c, "output_names")]]
    Ac, Bc, Cc, Dc = (np.atleast_2d(c[k]) for k in "ABCD")
    A = np.block([[p["A"] + B @ Dc @ C, B @ Cc], [Bc @ C, Ac]])
    return np.linalg.eigvals(A).real.max()
grid = list(range(100, 221, 4))
unstable = [v for v in grid if max_real(v) >= 0]
v_cl = unstable[0] if unstable else float("inf")
print("open-loop flutter %.1f m/s, closed loop stable up to %s m/s (first unstable grid speed %s)"
      % (v_ol, max(v for v in grid if v < v_cl), v_cl))
assert v_cl >= 1.15 * v_ol, (v_ol, v_cl)
print("flutter suppression OK: stable to %+.0f %% of the open-loop flutter speed"
      % (100 * (max(v for v in grid if v < v_cl) / v_ol - 1)))
PY
