#!/bin/bash
# Side by side, whole processes, one run: the O(n^2)-per-point paths of issue 20 against a peer's
# loop of dense solves on the same random plant (docs/benchmarks.md, "Fast paths").
#   root locus:  ase-rlocus --continuation            vs  a loop of eig(A0 + k B C)
#   speed-like sweep: ase-rlocus --track 6 on A(p) = A0 + p A1 (an operating-point family written
#                as a gain loop of width n is not low-rank, so it is swept as a gain loop with
#                B = I, C = A1: the tracked path never uses the low-rank form)
#                                                     vs  a loop of eig(A0 + p A1)
#   gust study:  ase-gust --study, 2 spectra x S scale lengths on one plant (modal variants)
#                                                     vs  one Lyapunov solve of the augmented plant
#                                                         per case (covar / solve_continuous_lyapunov)
# The peer is GNU Octave with the control package when `octave` is on PATH, else SciPy
# (/usr/bin/python3: numpy.linalg.eigvals, scipy.linalg.solve_continuous_lyapunov); the peer's
# gust cases use the Dryden filter (order 2) for both spectra, so its per-case cost is a lower
# bound of a von Karman fit's. Prints wall and CPU (user + sys) times, the ratios peer / asekit
# (> 1: asekit faster), the fallback counts and the accuracy of the fast path against asekit's
# dense path (ase-rlocus without --continuation/--track, ase-gust per case).
# OPENBLAS_NUM_THREADS=1 on both sides, --threads 1 for asekit.
# usage: bash bench/fast_paths_vs_peer.sh BIN_DIR [STATES=200] [GAINS=1000] [SPEEDS=200] [SCALES=50]
set -euo pipefail
BIN=${1:?usage: fast_paths_vs_peer.sh BIN_DIR [STATES] [GAINS] [SPEEDS] [SCALES]}
N=${2:-200}
G=${3:-1000}
P=${4:-200}
S=${5:-50}
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
PEER=scipy
command -v octave >/dev/null && PEER=octave

/usr/bin/python3 - "$WORK" "$N" "$S" <<'PY'
import json, sys
import numpy as np
work, n, nscale = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
rng = np.random.default_rng(1234)
J = np.zeros((n, n)); J1 = np.zeros((n, n))
for k in range(0, n - 1, 2):
    w = 1.0 + 0.5 * k; s = -0.02 * w
    J[k:k + 2, k:k + 2] = [[s, w], [-w, s]]
    loss = 0.03 * w if k < 4 else 0.002 * w  # two pairs destabilize with p
    J1[k:k + 2, k:k + 2] = [[loss, 0.05 * w], [-0.05 * w, loss]]
if n % 2:
    J[-1, -1] = -1.0
T = rng.standard_normal((n, n)) + 3.0 * np.sqrt(n) * np.eye(n)
Ti = np.linalg.inv(T)
A = T @ J @ Ti
A1 = T @ J1 @ Ti
B = T @ rng.standard_normal((n, 1))
C = rng.standard_normal((1, n)) @ Ti
g = rng.standard_normal((n, 1))
Cg = rng.standard_normal((5, n))
def ss(a, b, c, d, **extra):
    m = {"A": a.tolist(), "B": b.tolist(), "C": c.tolist(), "D": d.tolist()}
    m.update({k: v.tolist() for k, v in extra.items()})
    return {"asekit": 1, "kind": "state_space", "matrices": m}
json.dump(ss(A, B, C, np.zeros((1, 1))), open(f"{work}/locus.json", "w"))
# A(p) = A + p I A1: a gain loop of width n (B = I, C = A1).
ins = [f"u{i + 1}" for i in range(n)]; outs = [f"y{i + 1}" for i in range(n)]
json.dump(ss(A, np.eye(n), A1, np.zeros((n, n))), open(f"{work}/sweep.json", "w"))
gm = ss(A, np.zeros((n, 1)), Cg, np.zeros((5, 1)), G=g, H=np.zeros((5, 1)))
gm["operating_point"] = {"parameters": {"V": 200.0}}
json.dump(gm, open(f"{work}/gust.json", "w"))
scales = np.geomspace(30.0, 1500.0, nscale)
with open(f"{work}/study.yaml", "w") as f:
    f.write("plants: [gust.json]\nspectra: [dryden, vonkarman]\n")
    f.write("scale_lengths: [" + ", ".join("%.17g" % x for x in scales) + "]\n")
    f.write("sigmas: [1]\noutputs: \"y1,y2,y3,y4,y5\"\nmethod: lyapunov\n")
np.save(f"{work}/A.npy", A); np.save(f"{work}/A1.npy", A1); np.save(f"{work}/B.npy", B)
np.save(f"{work}/C.npy", C); np.save(f"{work}/g.npy", g); np.save(f"{work}/Cg.npy", Cg)
np.save(f"{work}/scales.npy", scales)
for name, m in (("A", A), ("A1", A1), ("B", B), ("C", C), ("g", g), ("Cg", Cg), ("scales", scales)):
    np.savetxt(f"{work}/{name}.txt", np.atleast_2d(m), fmt="%.17g")
PY

timed() {  # name, command...: runs it, writes "wall cpu" to $WORK/name.time
  local name=$1; shift
  /usr/bin/time -f "%e %U %S" -o "$WORK/$name.raw" "$@" 2>"$WORK/$name.log" >/dev/null
  read -r w u s <"$WORK/$name.raw"
  /usr/bin/python3 -c "print($w, $u + $s)" >"$WORK/$name.time"
}
GSTEP=$(/usr/bin/python3 -c "print(-2.0/($G-1))")
PSTEP=$(/usr/bin/python3 -c "print(1.0/($P-1))")
RL="$BIN/ase-rlocus"
timed locus_fast "$RL" "$WORK/locus.json" --sweep "gain=0:$GSTEP:-2" --continuation --dominant 0 \
  --threads 1 --format json -o "$WORK/locus_fast.json"
timed locus_dense "$RL" "$WORK/locus.json" --sweep "gain=0:$GSTEP:-2" --dominant 0 --threads 1 \
  --refine-depth 0 --format json -o "$WORK/locus_dense.json"
FB=$(printf 'y%d,' $(seq 1 "$N")); FB=${FB%,}
FI=$(printf 'u%d,' $(seq 1 "$N")); FI=${FI%,}
timed sweep_fast "$RL" "$WORK/sweep.json" --sweep "gain=0:$PSTEP:1" --feedback "$FB->$FI" --track 6 \
  --dominant 0 --threads 1 --format json -o "$WORK/sweep_fast.json"
timed sweep_dense "$RL" "$WORK/sweep.json" --sweep "gain=0:$PSTEP:1" --feedback "$FB->$FI" \
  --dominant 0 --threads 1 --refine-depth 0 --format json -o "$WORK/sweep_dense.json"
cp "$WORK/study.yaml" "$WORK/study_single.yaml"
timed gust_fast "$BIN/ase-gust" --study "$WORK/study.yaml" --jobs 1 --quiet --format csv -o "$WORK/gust_fast.csv"

if [ "$PEER" = octave ]; then
  cat >"$WORK/peer.m" <<OCTAVE
pkg load control
A = load('$WORK/A.txt'); A1 = load('$WORK/A1.txt'); B = load('$WORK/B.txt'); C = load('$WORK/C.txt');
g = load('$WORK/g.txt'); Cg = load('$WORK/Cg.txt'); scales = load('$WORK/scales.txt');
if rows(B) == 1, B = B.'; end
if rows(g) == 1, g = g.'; end
n = rows(A);
t0 = tic; c0 = cputime; for k = linspace(0, -2, $G), e = eig(A + k * B * C); end
printf('locus %.6f %.6f\n', toc(t0), cputime - c0);
t0 = tic; c0 = cputime; for p = linspace(0, 1, $P), e = eig(A + p * A1); end
printf('sweep %.6f %.6f\n', toc(t0), cputime - c0);
t0 = tic; c0 = cputime;
for spectrum = 1:2, for L = scales(:).'
  tau = L / 200; p = 1 / tau; z = 1 / (sqrt(3) * tau);
  Af = [-p 0; p -p]; Bf = [1; 0]; Cf = sqrt(tau) * [(p / z) * p, (p / z) * (z - p)];
  S = covar(ss([A, g * Cf; zeros(2, n), Af], [zeros(n, 1); Bf], [Cg, zeros(5, 2)], 0), 1);
end, end
printf('gust %.6f %.6f\n', toc(t0), cputime - c0);
OCTAVE
  octave --no-gui --quiet "$WORK/peer.m" >"$WORK/peer.out" 2>/dev/null
else
  /usr/bin/python3 - "$WORK" "$G" "$P" >"$WORK/peer.out" <<'PY'
import math, sys, time
import numpy as np
from scipy.linalg import solve_continuous_lyapunov
work, G, P = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
L = {k: np.load(f"{work}/{k}.npy") for k in ("A", "A1", "B", "C", "g", "Cg", "scales")}
A, n = L["A"], L["A"].shape[0]
def clock(): return time.perf_counter(), time.process_time()
def report(name, t):
    w, c = clock(); print(name, w - t[0], c - t[1])
t = clock()
BC = L["B"] @ L["C"]
for k in np.linspace(0, -2, G): np.linalg.eigvals(A + k * BC)
report("locus", t)
t = clock()
for p in np.linspace(0, 1, P): np.linalg.eigvals(A + p * L["A1"])
report("sweep", t)
t = clock()
for spectrum in range(2):
    for Ls in L["scales"]:
        tau = Ls / 200.0; p = 1 / tau; z = 1 / (math.sqrt(3) * tau)
        Af = np.array([[-p, 0.0], [p, -p]]); Bf = np.array([[1.0], [0.0]])
        Cf = math.sqrt(tau) * np.array([[(p / z) * p, (p / z) * (z - p)]])
        Aa = np.block([[A, L["g"] @ Cf], [np.zeros((2, n)), Af]])
        Ba = np.vstack([np.zeros((n, 1)), Bf]); Ca = np.hstack([L["Cg"], np.zeros((5, 2))])
        X = solve_continuous_lyapunov(Aa, -Ba @ Ba.T)
        S = Ca @ X @ Ca.T
report("gust", t)
PY
fi

# The gust study's single-case path: the same study with modal variants off is not a tool
# option, so the reference is one ase-gust run per case (its Lyapunov path, timed too).
/usr/bin/python3 - "$WORK" "$BIN" <<'PY'
import csv, subprocess, sys, time, resource
work, bin_ = sys.argv[1], sys.argv[2]
rows = list(csv.DictReader(open(f"{work}/gust_fast.csv")))
cases = sorted({(r["spectrum"], r["scale_length"]) for r in rows})
t0 = time.perf_counter(); c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
worst = 0.0
for spectrum, L in cases:
    out = subprocess.run([f"{bin_}/ase-gust", f"{work}/gust.json", "--spectrum", spectrum,
                          "--scale-length", L, "--method", "lyapunov", "--outputs", "y1,y2,y3,y4,y5",
                          "--format", "csv", "--quiet"], capture_output=True, text=True, check=True).stdout
    single = {r["output"]: float(r["rms"]) for r in csv.DictReader(out.splitlines())}
    for r in rows:
        if (r["spectrum"], r["scale_length"]) == (spectrum, L):
            worst = max(worst, abs(float(r["rms"]) - single[r["output"]]) / single[r["output"]])
c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
open(f"{work}/gust_dense.time", "w").write(
    f"{time.perf_counter() - t0} {c1.ru_utime + c1.ru_stime - c0.ru_utime - c0.ru_stime}\n")
open(f"{work}/gust_accuracy", "w").write(f"{worst} {len(cases)}\n")
PY

echo "plant: $N states; $G gains, $P sweep values, 2 x $S gust cases; peer $PEER;" \
  "OPENBLAS_NUM_THREADS=1; load average $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/python3 - "$WORK" <<'PY'
import json, sys
import numpy as np
work = sys.argv[1]
t = lambda name: tuple(map(float, open(f"{work}/{name}.time").read().split()))
peer = {l.split()[0]: tuple(map(float, l.split()[1:])) for l in open(f"{work}/peer.out") if l.strip()}
def eig_table(name):
    d = json.load(open(f"{work}/{name}.json"))  # ase-rlocus tables (docs/analysis-rlocus.md)
    b = d["tables"]["branches"]
    param = b["columns"][0]["name"]
    pts = {}
    for r in b["rows"]:
        if r["point"] == "grid":
            pts.setdefault(r[param], []).append(complex(r["real"], r["imag"]))
    return d, np.array(list(pts.values()))
def set_error(a, b):  # worst relative distance of each fast eigenvalue to the dense set
    return max(np.min(np.abs(b[k][None, :] - a[k][:, None]), axis=1).max() /
               max(1.0, np.abs(a[k]).max()) for k in range(len(a)))
rows = []
for work_item, peer_key in (("locus", "locus"), ("sweep", "sweep")):
    fast, dense = t(f"{work_item}_fast"), t(f"{work_item}_dense")
    df, ef = eig_table(f"{work_item}_fast"); dd, ed = eig_table(f"{work_item}_dense")
    m = df["metadata"]
    fallbacks = int(m["method.dense_intervals"] if m["method"] == "continuation" else m.get("method.dense_points", 0))
    followed = [int(x) for x in m.get("method.branches", "").split(",") if x]
    cross_f = sorted(c["value"] for c in df["tables"]["crossings"]["rows"])
    cross_d = sorted(c["value"] for c in dd["tables"]["crossings"]["rows"]
                     if m["method"] != "tracked" or c["branch"] in followed)
    cross = max((abs(a - b) for a, b in zip(cross_f, cross_d)), default=0.0) if len(cross_f) == len(cross_d) else float("nan")
    rows.append((work_item, peer[peer_key], fast, dense, fallbacks, set_error(ef, ed), cross, m.get("method_summary", "")))
gf, gd = t("gust_fast"), t("gust_dense")
gerr, ncases = open(f"{work}/gust_accuracy").read().split()
rows.append(("gust", peer["gust"], gf, gd, "-", float(gerr), 0.0, f"{ncases} cases"))
print("%-6s %18s %18s %18s %8s %8s %10s %10s" % ("work", "peer wall/CPU s", "fast wall/CPU s",
      "dense wall/CPU s", "peer/fast", "(CPU)", "max rel err", "crossings"))
for name, p, f, d, fb, err, cr, summ in rows:
    print("%-6s %8.2f / %7.2f %8.2f / %7.2f %8.2f / %7.2f %8.1f %8.1f %10.1e %10.1e" %
          (name, p[0], p[1], f[0], f[1], d[0], d[1], p[0] / f[0], p[1] / f[1], err, cr))
    print("       fallbacks: %s; %s" % (fb, summ))
PY
