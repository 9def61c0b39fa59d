#!/usr/bin/python3
"""Plots an ase-rlocus CSV table: one line per branch in the complex plane, the open-loop poles
(first parameter value) as crosses, the transmission zeros (the sidecar table LOCUS.zeros.csv
that ase-rlocus writes beside LOCUS.csv for a gain locus) as circles.

usage: /usr/bin/python3 plot_rlocus.py LOCUS.csv OUT.png [--hz]
  --hz  plot Re/2pi and Im/2pi (Hz) instead of rad/s
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_locus(path):
    """(zeros, rows, parameter name): the branches table without its crossing rows."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        name = reader.fieldnames[0]
        rows = [r for r in reader if r["point"] != "crossing"]
    zeros = []
    zeros_path = os.path.splitext(path)[0] + ".zeros.csv"
    if os.path.exists(zeros_path):
        with open(zeros_path, newline="") as f:
            zeros = [complex(float(z["real"]), float(z["imag"])) for z in csv.DictReader(f)]
    return zeros, rows, name


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    zeros, rows, name = read_locus(argv[1])
    scale = 1.0 / (2 * 3.141592653589793) if "--hz" in argv else 1.0
    branches = {}
    for r in rows:
        branches.setdefault(int(r["branch"]), []).append(
            (float(r[name]), float(r["real"]) * scale, float(r["imag"]) * scale))
    fig, ax = plt.subplots(figsize=(7, 6))
    for b, pts in sorted(branches.items()):
        ax.plot([p[1] for p in pts], [p[2] for p in pts], "-", lw=1.2, label=f"branch {b}")
        ax.plot(pts[0][1], pts[0][2], "kx", ms=7)
    if zeros:
        ax.plot([z.real * scale for z in zeros], [z.imag * scale for z in zeros], "ko",
                mfc="none", ms=7, label="zeros")
    ax.axvline(0.0, color="0.5", lw=0.8)
    unit = "Hz" if scale != 1.0 else "rad/s"
    ax.set_xlabel(f"Re ({unit})")
    ax.set_ylabel(f"Im ({unit})")
    p0, p1 = float(rows[0][name]), float(rows[-1][name])
    ax.set_title(f"root locus, {name} {p0:g} to {p1:g}")
    ax.grid(True, lw=0.3)
    if len(branches) <= 12:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
