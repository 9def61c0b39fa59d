#!/bin/bash
# Tunes the velocity/displacement feedback of examples/tune/tune.yaml and checks the result:
# solver success, every mode damped >= 15 % after (< 5 % before), a lower H2 cost, a history
# CSV, and an LQR reference design from --lqr. Usage: bash run.sh BIN_DIR OUT_DIR
set -euo pipefail
export OPENBLAS_NUM_THREADS=1  # small dense problems: a threaded BLAS only spins
BIN=$1; OUT=$2
HERE=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$OUT"
sed "s|\.\./\.\./models|$HERE/../../models|; s|history: history.csv|history: $OUT/history.csv|" \
  "$HERE/tune.yaml" > "$OUT/tune.yaml"
# The report tables (plants, signals, poles, parameters, constraints) as JSON; the tuned
# parameters as YAML for pasting into a tuning file.
"$BIN/ase-tune" "$OUT/tune.yaml" --parameters "$OUT/result.yaml" -o "$OUT/report.json" --quiet
"$BIN/ase-tune" "$OUT/tune.yaml" --quiet
/usr/bin/python3 - "$OUT" <<'PY'
import json, re, sys
out = sys.argv[1]
rep = json.load(open(out + "/report.json"))
res = open(out + "/result.yaml").read()
def field(stage, key):
    row = [r for r in rep["tables"]["plants"]["rows"] if r["stage"] == stage][0]
    return row["cost" if key == "J" else "min_damping"]
assert "success: true" in res, res
assert field("before", "z") < 0.05 and field("after", "z") >= 0.15 - 1e-9, rep
assert field("after", "J") < 0.7 * field("before", "J"), rep
assert "nominal: damping" in rep["metadata"]["infeasible_at_start"], rep["metadata"]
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
"$BIN/ase-tune" "$OUT/bad.yaml" --parameters "$OUT/bad_result.yaml" --quiet > /dev/null 2> "$OUT/bad.err"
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
# A misspelled key is an error naming it (it was ignored, and the run tuned another problem);
# counts are integers, not truncated.
sed "s/^performance:/performence:/" "$OUT/tune.yaml" > "$OUT/typo.yaml"
set +e
"$BIN/ase-tune" "$OUT/typo.yaml" --quiet > /dev/null 2> "$OUT/typo.err"
rc=$?
set -e
[ "$rc" = 2 ] && grep -q "key '/performence': found an unknown key, expected one of" "$OUT/typo.err"
sed "s/solver: {method: ipopt, tolerance: 1e-10}/solver: {method: ipopt, tolerance: 1e-10, max_iterations: 2.5}/" \
  "$OUT/tune.yaml" > "$OUT/frac.yaml"
set +e
"$BIN/ase-tune" "$OUT/frac.yaml" --quiet > /dev/null 2> "$OUT/frac.err"
rc=$?
set -e
[ "$rc" = 2 ] && grep -q "key '/solver/max_iterations': found 2.5, expected an integer" "$OUT/frac.err"
# An empty block (`constraints:` with nothing under it) is no block (it was an internal error).
awk '/^constraints:/ {print; skip=1; next} skip && /^ / {next} {skip=0; print}' "$OUT/tune.yaml" \
  > "$OUT/empty_block.yaml"
"$BIN/ase-tune" "$OUT/empty_block.yaml" --quiet --parameters "$OUT/empty_block_result.yaml" > /dev/null
grep -q "success: true" "$OUT/empty_block_result.yaml"
echo "error cases OK"
# Optimizer failure: status and best point written, exit 1, never silence.
sed "s/solver: {method: ipopt, tolerance: 1e-10}/solver: {method: ipopt, tolerance: 1e-10, max_iterations: 1}/" \
  "$OUT/tune.yaml" > "$OUT/short.yaml"
set +e
"$BIN/ase-tune" "$OUT/short.yaml" --parameters "$OUT/short_result.yaml" --quiet > /dev/null 2> "$OUT/short.err"
rc=$?
set -e
[ "$rc" = 1 ] && grep -q "optimizer failed" "$OUT/short.err"
grep -q "success: false" "$OUT/short_result.yaml" && grep -q "K: \[\[" "$OUT/short_result.yaml"
# Inconsistent plants: a second plant without the tuned input is refused by name.
sed "s|^plants:|plants:\n  - {name: other, file: $HERE/../gust_load_alleviation/actuator.yaml}|" \
  "$OUT/tune.yaml" > "$OUT/two.yaml"
set +e
"$BIN/ase-tune" "$OUT/two.yaml" --quiet > /dev/null 2> "$OUT/two.err"
rc=$?
set -e
[ "$rc" = 2 ] && grep -q "other: no input named 'force2'" "$OUT/two.err"
# An element reading an unknown measurement, and an unknown element kind: exit 2, named.
printf 'elements:\n  - {name: f, kind: lead_lag, from: vel9, to: force2, parameters: {k: 1, T1: 1, T2: 2}}\n' \
  | cat "$OUT/tune.yaml" - > "$OUT/elem.yaml"
set +e
"$BIN/ase-tune" "$OUT/elem.yaml" --quiet > /dev/null 2> "$OUT/elem.err"
rc=$?
set -e
[ "$rc" = 2 ] && grep -q "'vel9' is not one of the measured outputs (disp1, vel2)" "$OUT/elem.err"
sed 's/kind: lead_lag/kind: pid/' "$OUT/elem.yaml" > "$OUT/kind.yaml"
set +e
"$BIN/ase-tune" "$OUT/kind.yaml" --quiet > /dev/null 2> "$OUT/kind.err"
rc=$?
set -e
[ "$rc" = 2 ] && grep -q "elements/0/kind.*'pid'" "$OUT/kind.err"
echo "more error cases OK"
# A dynamic element (lead-lag on the velocity) tuned with the static gain: still >= 15 % damping.
printf 'elements:\n  - {name: lead, kind: lead_lag, from: vel2, to: force2, parameters: {k: -0.5, T1: 0.5, T2: 0.1}, lower: {T2: 0.01}}\n' \
  | cat "$OUT/tune.yaml" - > "$OUT/dyn.yaml"
"$BIN/ase-tune" "$OUT/dyn.yaml" --parameters "$OUT/dyn_result.yaml" --quiet -o "$OUT/dyn_report.json"
grep -q "success: true" "$OUT/dyn_result.yaml" && grep -q '"lead": {kind: lead_lag' "$OUT/dyn_result.yaml"
/usr/bin/python3 - "$OUT/dyn_report.json" <<'PY'
import json, sys
rows = json.load(open(sys.argv[1]))["tables"]["plants"]["rows"]
z = [r["min_damping"] for r in rows if r["stage"] == "after" and r["plant"] == "nominal"][0]
assert z >= 0.15 - 1e-6, z
print("dynamic element OK")
PY
# LQG start (--lqg, SB02MD for the regulator and the Kalman filter): a state_space element that
# stabilizes the loop (the H2 cost before tuning is finite) and that the tuner improves.
"$BIN/ase-tune" --lqg "$HERE/../../models/two_dof_oscillator/two_dof_oscillator.yaml" \
  --measured disp1,vel2 --inputs force2 --q 1,1,1,1 --r 0.1 --qn 1 --rn 0.01,0.01 -o "$OUT/lqg.yaml"
grep -q "status: ok" "$OUT/lqg.yaml"
{ grep -v "^gain:\|^  start\|^  lower\|^  upper\|^solver" "$OUT/tune.yaml" |
    sed 's/^constraints:/gain: {start: [[0, 0]], free: [[0, 0]]}\nconstraints:/'
  echo "solver: {method: ipopt, max_iterations: 20}"
  grep -v "^#\|^status" "$OUT/lqg.yaml"; } > "$OUT/lqg_tune.yaml"
set +e
"$BIN/ase-tune" "$OUT/lqg_tune.yaml" --parameters "$OUT/lqg_result.yaml" --quiet -o "$OUT/lqg_report.json"
set -e
/usr/bin/python3 - "$OUT/lqg_report.json" <<'PY'
import json, sys
rep = json.load(open(sys.argv[1]))
j = [[r["cost"] for r in rep["tables"]["plants"]["rows"] if r["stage"] == w][0] for w in ("before", "after")]
assert j[1] < j[0], (j, rep)
print("LQG start OK: J %.4g -> %.4g" % tuple(j))
PY
# Gain margin 1.5 (3.5 dB) at the loop break point: loop-gain copies x1.5 and x1/1.5 must be
# stable and meet the damping requirement after tuning; a factor <= 1 is an input error.
sed "s/^constraints:/constraints:\n  gain_margin: 1.5/" "$OUT/tune.yaml" > "$OUT/margin.yaml"
"$BIN/ase-tune" "$OUT/margin.yaml" --parameters "$OUT/margin_result.yaml" --quiet -o "$OUT/margin_report.json"
grep -q "success: true" "$OUT/margin_result.yaml"
/usr/bin/python3 - "$OUT/margin_report.json" <<'PY'
import json, sys
rows = json.load(open(sys.argv[1]))["tables"]["plants"]["rows"]
for f in ("1.5", "0.6666666666666666"):
    m = [r for r in rows if r["stage"] == "after" and r["plant"] == "nominal (loop gain x%s at force2)" % f]
    assert m and m[0]["min_damping"] >= 0.15 - 1e-6, (f, rows)
print("gain margin OK")
PY
sed "s/^constraints:/constraints:\n  gain_margin: 0.5/" "$OUT/tune.yaml" > "$OUT/badmargin.yaml"
set +e
"$BIN/ase-tune" "$OUT/badmargin.yaml" --quiet > /dev/null 2> "$OUT/badmargin.err"
rc=$?
set -e
[ "$rc" = 2 ] && grep -q "gain_margin.*factor > 1" "$OUT/badmargin.err"
echo "margin errors OK"
# Plants re-linearized from a model file at a list of operating points (registered aeroelastic
# kind: the Goland plant with its actuator, flap command input, modal outputs); an unknown parameter is an
# input error that lists the model's parameters.
cat > "$OUT/points.yaml" <<YAML
plants:
  - {name: goland, model: $HERE/../../models/goland_wing/aeroelastic.yaml,
     operating_points: [{V: 100}, {V: 120, rho: 1.1}]}
measured: [mode1_dot, mode2_dot]
inputs: [flap_cmd]
performance: {mode1: 1}
effort: {flap_cmd: 1}
solver: {method: ipopt, max_iterations: 30}
YAML
# (white noise on all three gust columns is badly scaled: 30 Ipopt iterations may not converge;
# the point here is one plant per operating point, so exit 0 or 1 both pass)
set +e
"$BIN/ase-tune" "$OUT/points.yaml" --parameters "$OUT/points_result.yaml" --quiet --format csv > "$OUT/points_report.csv"
rc=$?
set -e
[ "$rc" = 0 ] || [ "$rc" = 1 ]
grep -q "K: \[\[" "$OUT/points_result.yaml"
grep -q "^after,goland@V=100," "$OUT/points_report.csv"
grep -q "^after,\"goland@V=120,rho=1.1\"," "$OUT/points_report.csv"
sed 's/{V: 100}/{W: 100}/' "$OUT/points.yaml" > "$OUT/badpoint.yaml"
set +e
"$BIN/ase-tune" "$OUT/badpoint.yaml" --quiet > /dev/null 2> "$OUT/badpoint.err"
rc=$?
set -e
[ "$rc" = 2 ] && grep -q "operating_points/0/W.*not a parameter of the model (has: " "$OUT/badpoint.err"
echo "operating points OK"
