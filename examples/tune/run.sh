#!/bin/bash
# Tunes the velocity/displacement feedback of examples/tune/tune.yaml and checks the result:
# solver success, every mode damped >= 15 % after (< 5 % before), a lower H2 cost, a history
# CSV, and an LQR reference design from --lqr. Usage: bash run.sh BIN_DIR OUT_DIR
set -euo pipefail
BIN=$1; OUT=$2
HERE=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$OUT"
sed "s|\.\./\.\./models|$HERE/../../models|; s|history: history.csv|history: $OUT/history.csv|" \
  "$HERE/tune.yaml" > "$OUT/tune.yaml"
"$BIN/ase-tune" "$OUT/tune.yaml" -o "$OUT/result.yaml" --quiet > "$OUT/report.txt"
cat "$OUT/report.txt"
/usr/bin/python3 - "$OUT" <<'PY'
import re, sys
out = sys.argv[1]
rep = open(out + "/report.txt").read()
res = open(out + "/result.yaml").read()
def field(label, key):
    m = re.search(label + r" plant nominal: J = ([-0-9.e]+).*?min zeta in band = ([-0-9.e]+)", rep)
    return float(m.group(1 if key == "J" else 2))
assert "success: true" in res, res
assert field("before", "z") < 0.05 and field("after", "z") >= 0.15 - 1e-9, rep
assert field("after", "J") < 0.7 * field("before", "J"), rep
assert re.search(r"K: \[\[[-0-9.e]+, [-0-9.e]+\]\]", res), res
rows = open(out + "/history.csv").read().splitlines()
assert rows[0] == "iteration,evaluations,objective,max_constraint" and len(rows) > 3
print("tune example OK")
PY
"$BIN/ase-tune" --lqr "$HERE/../../models/two_dof_oscillator/two_dof_oscillator.yaml" \
  --q 1,1,1,1 --r 0.1 -o "$OUT/lqr.yaml"
grep -q "status: ok" "$OUT/lqr.yaml"
echo "lqr reference OK"
# Errors: an unknown signal name exits 2 and lists the known names; an unstable start offers LQR.
sed "s/measured: \[disp1, vel2\]/measured: [disp1, velocity2]/" "$OUT/tune.yaml" > "$OUT/bad.yaml"
set +e
"$BIN/ase-tune" "$OUT/bad.yaml" -o "$OUT/bad_result.yaml" --quiet > /dev/null 2> "$OUT/bad.err"
rc=$?
set -e
[ "$rc" = 2 ] && grep -q "velocity2" "$OUT/bad.err" && grep -q "vel2" "$OUT/bad.err"
[ ! -e "$OUT/bad_result.yaml" ]
sed "s/start: \[\[0, 0\]\]/start: [[5, 0]]/" "$OUT/tune.yaml" > "$OUT/unstable.yaml"
set +e
"$BIN/ase-tune" "$OUT/unstable.yaml" --quiet > /dev/null 2> "$OUT/unstable.err"
rc=$?
set -e
[ "$rc" = 1 ] && grep -q "LQR" "$OUT/unstable.err"
echo "error cases OK"
