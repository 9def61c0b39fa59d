#!/usr/bin/env python3
"""Gain-tuning loop with the asekit Python package (docs/python.md): the tuning specification
of examples/tune/tune.yaml as a dict, re-tuned while the damping requirement zeta_min grows.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/tune_loop.py [OUT_DIR]

For every zeta_min the H2 cost of the tuned loop and its gains go to tune_loop.csv, and
tune_loop.png plots the cost against zeta_min: a stiffer damping requirement costs more, and
past some zeta_min no gain within the bounds meets it (the row says which constraint failed).
"""

import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

import asekit  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
MODEL = HERE.parents[1] / "models" / "two_dof_oscillator" / "two_dof_oscillator.yaml"


def spec(zeta_min):
    """examples/tune/tune.yaml with the damping requirement zeta_min."""
    return {
        "plants": [{"name": "nominal", "file": str(MODEL)}],
        "measured": ["disp1", "vel2"],
        "inputs": ["force2"],
        "performance": {"disp1": 1.0},
        "effort": {"force2": 0.1},
        "gain": {"start": [[0.0, 0.0]], "lower": -20.0, "upper": 20.0},
        "constraints": {"damping": {"zeta_min": zeta_min, "omega_min": 0.01, "rho": 100}},
        "solver": {"method": "ipopt", "tolerance": 1e-10},
    }


def main(out_dir, zetas=(0.05, 0.1, 0.15, 0.2, 0.25)):
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = []
    for z in zetas:
        r = asekit.tune(spec(z), base_dir=out_dir)
        after = [i for i, s in enumerate(r.tables["plants"]["stage"]) if s == "after"][0]
        p = r.tables["parameters"]
        rows.append({"zeta_min": z, "success": r.success, "status": r.status,
                     "cost": float(r.tables["plants"]["cost"][after]),
                     "min_damping": float(r.tables["plants"]["min_damping"][after]),
                     **{"K%d%d" % (i + 1, j + 1): float(v)
                        for i, j, v in zip(p["row"].astype(int), p["column"].astype(int),
                                           p["value"])}})
    with open(out_dir / "tune_loop.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    fig, ax = plt.subplots()
    ok = [r for r in rows if r["success"]]
    ax.plot([r["zeta_min"] for r in ok], [r["cost"] for r in ok], "o-", label="tuned")
    bad = [r for r in rows if not r["success"]]
    ax.plot([r["zeta_min"] for r in bad], [r["cost"] for r in bad], "x", label="infeasible")
    ax.legend()
    ax.set_xlabel("required damping ratio zeta_min")
    ax.set_ylabel("H2 cost of the tuned loop")
    ax.grid(True)
    fig.savefig(out_dir / "tune_loop.png", dpi=100)
    plt.close(fig)
    return rows


if __name__ == "__main__":
    for row in main(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out/python")):
        print(row)
