#!/usr/bin/python3
"""Plot a Campbell diagram from the CSV of `ase-periodic --campbell` (docs/periodic.md).

Usage: /usr/bin/python3 plot_campbell.py campbell.csv campbell.png
Top: frequency (Hz) of each track against the operating parameter (second column), with the
1/rev .. 3/rev lines when the parameter is the rotor speed (rad/s); bottom: damping ratio.
Floquet rows are drawn as open circles over the MBC-average lines; low-confidence matches as x.
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

src, dst = sys.argv[1], sys.argv[2]
rows = list(csv.DictReader(open(src)))
param = list(rows[0].keys())[1]
tracks = {}
for r in rows:
    t = tracks.setdefault(int(r["track"]), {"avg": [], "floquet": [], "labels": []})
    key = "floquet" if r["method"].startswith("floquet") else "avg"
    t[key].append((float(r[param]), float(r["freq_hz"]), float(r["damping"]), r["low_confidence"] == "true"))
    if key == "avg":  # the track's label: its most frequent leading DOF, share dropped
        t["labels"].append(r["dominant_dofs"].split(";")[0].rsplit(" ", 1)[0])
for t in tracks.values():
    t["label"] = max(set(t["labels"]), key=t["labels"].count) if t["labels"] else ""
fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 8), sharex=True)
for n, t in sorted(tracks.items()):
    pts = sorted(t["avg"])
    if not pts:
        continue
    line, = top.plot([p[0] for p in pts], [p[1] for p in pts], "-", marker=".", label=f"{n}: {t['label']}")
    bottom.plot([p[0] for p in pts], [p[2] for p in pts], "-", marker=".", color=line.get_color())
    for p in pts:
        if p[3]:
            top.plot(p[0], p[1], "x", color=line.get_color())
    fl = sorted(t["floquet"])
    top.plot([p[0] for p in fl], [p[1] for p in fl], "o", mfc="none", color=line.get_color())
if param == "rotor_speed":
    xmax = max(float(r[param]) for r in rows)
    for k in (1, 2, 3):
        top.plot([0, xmax], [0, k * xmax / (2 * math.pi)], color="0.75", linewidth=0.8)
bottom.axhline(0.0, color="k", linewidth=0.8)
top.set_ylabel("frequency (Hz)")
bottom.set_ylabel("damping ratio")
bottom.set_xlabel(param.replace("_", " ") + (" (rad/s)" if param == "rotor_speed" else ""))
top.set_title("Campbell diagram (lines: MBC + average, circles: Floquet)")
top.legend(fontsize=7, ncol=2)
fig.tight_layout()
fig.savefig(dst, dpi=120)
print(f"wrote {dst}")
