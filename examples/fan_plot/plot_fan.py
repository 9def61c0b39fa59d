#!/usr/bin/python3
"""Plot a fan (Campbell) diagram from the CSV of `ase-beam ... --sweep rotor_speed=...`.

Usage: /usr/bin/python3 plot_fan.py fan.csv fan.png
Columns used: rotor_speed (rad/s), mode (branch), freq_rad_s, type (docs/structure.md).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = list(csv.DictReader(open(sys.argv[1])))
branches = {}
for r in rows:
    b = branches.setdefault(int(r["mode"]), {"x": [], "y": [], "type": r["type"]})
    b["x"].append(float(r["rotor_speed"]))
    b["y"].append(float(r["freq_rad_s"]))
style = {"flap": "-", "lag": "--", "torsion": ":", "axial": "-.", "coupled": "-"}
fig, ax = plt.subplots(figsize=(7, 5))
for n, b in sorted(branches.items()):
    ax.plot(b["x"], b["y"], style.get(b["type"], "-"), marker=".", label=f"{n}: {b['type']}")
xmax = max(float(r["rotor_speed"]) for r in rows)
for k in (1, 2, 3):  # per-rev lines
    ax.plot([0, xmax], [0, k * xmax], color="0.7", linewidth=0.8)
ax.set_xlabel("rotor speed (rad/s)")
ax.set_ylabel("frequency (rad/s)")
ax.set_title("Fan plot (modes tracked by MAC)")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
print(f"wrote {sys.argv[2]}")
