#!/usr/bin/python3
"""Plots an ase-rlocus CSV table: one line per branch in the complex plane, the open-loop poles
(first parameter value) as crosses, the transmission zeros ('# zero,RE,IM' lines) as circles.

usage: /usr/bin/python3 plot_rlocus.py LOCUS.csv OUT.png [--hz]
  --hz  plot Re/2pi and Im/2pi (Hz) instead of rad/s
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_locus(path):
    zeros, rows = [], []
    with open(path, newline="") as f:
        lines = []
        for line in f:
            if line.startswith("# zero,"):
                _, re, im = line.strip().split(",")
                zeros.append(complex(float(re), float(im)))
            elif not line.startswith("#"):
                lines.append(line)
    for r in csv.DictReader(lines):
        rows.append(r)
    return zeros, rows


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    zeros, rows = read_locus(argv[1])
    scale = 1.0 / (2 * 3.141592653589793) if "--hz" in argv else 1.0
    branches = {}
    for r in rows:
        branches.setdefault(int(r["branch"]), []).append(
            (float(r["param"]), float(r["real"]) * scale, float(r["imag"]) * scale))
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
    p0, p1 = float(rows[0]["param"]), float(rows[-1]["param"])
    ax.set_title(f"root locus, parameter {p0:g} to {p1:g}")
    ax.grid(True, lw=0.3)
    if len(branches) <= 12:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
