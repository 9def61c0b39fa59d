"""Checks the gust study table and plots A-bar of each output against the scale length.
usage: /usr/bin/python3 plot_study.py TABLE.csv OUT.png"""
import csv
import math
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

rows = list(csv.DictReader(open(sys.argv[1])))
fail = []
if len(rows) != 3 * 2 * 4 * 4:
    fail.append(f"expected 96 rows, found {len(rows)}")
for r in rows:
    if r["error"]:
        fail.append(f"case {r['case']} failed: {r['error']}")
        continue
    rms, abar, sigma = float(r["rms"]), float(r["abar"]), float(r["sigma"])
    if not (rms > 0 and math.isclose(abar, rms / sigma, rel_tol=1e-12)):
        fail.append(f"case {r['case']} {r['output']}: rms {rms} abar {abar}")
    n0 = float(r["n0"])
    if not (0 < n0 < 100):
        fail.append(f"case {r['case']} {r['output']}: N0 {n0}")
    # Dryden is rational: both methods exact; von Karman: the Lyapunov path uses a 6th-order fit.
    tol = 1e-6 if r["spectrum"] == "dryden" else 2e-2
    if float(r["rms_rel_diff"]) > tol:
        fail.append(f"case {r['case']} {r['output']}: methods differ by {r['rms_rel_diff']}")
    if r["method"] != ("lyapunov" if r["spectrum"] == "dryden" else "frequency"):
        fail.append(f"case {r['case']}: method {r['method']}")
# A-bar of the plunge grows with airspeed at fixed L (gust lift ~ V).
by = {(r["plant"], r["spectrum"], r["scale_length"], r["output"]): float(r["abar"]) for r in rows if not r["error"]}
for sp in ("dryden", "vonkarman"):
    a = [by[(f"plants/section_v{v}.yaml", sp, "762", "shear")] for v in (30, 45, 60)]
    if not (a[0] < a[1] < a[2]):
        fail.append(f"{sp}: shear A-bar not increasing with V: {a}")

fig, axes = plt.subplots(1, 4, figsize=(16, 4))
for ax, out in zip(axes, ("h", "alpha", "shear", "torque")):
    for v in (30, 45, 60):
        for sp, style in (("dryden", "--"), ("vonkarman", "-")):
            sel = [r for r in rows if not r["error"] and r["output"] == out and r["spectrum"] == sp
                   and r["plant"] == f"plants/section_v{v}.yaml"]
            sel.sort(key=lambda r: float(r["scale_length"]))
            ax.semilogx([float(r["scale_length"]) for r in sel], [float(r["abar"]) for r in sel],
                        style, marker="o", label=f"V={v} {sp}")
    ax.set_xlabel("scale length L (m)")
    ax.set_ylabel(f"A-bar of {out} ({sel[0]['unit']} per m/s)" if sel else out)
    ax.grid(True, which="both", alpha=0.3)
axes[0].legend(fontsize=7)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=90)

if fail:
    print("FAIL:\n  " + "\n  ".join(fail[:20]))
    sys.exit(1)
print(f"gust study: {len(rows)} rows checked, plot {sys.argv[2]}")
