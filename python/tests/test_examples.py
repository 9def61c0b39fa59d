"""The scripts of examples/python/ run end to end (plots written to files, Agg backend)."""

import csv
import importlib.util
import os
import pathlib

import numpy as np

from conftest import SOURCE_DIR

OUT = pathlib.Path(os.environ.get("ASE_PYTHON_OUT", SOURCE_DIR / "build" / "python-out"))


def load_example(name):
    path = SOURCE_DIR / "examples" / "python" / (name + ".py")
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_gust_study_example_writes_its_table_and_plots():
    mod = load_example("gust_study")
    out = OUT / "gust_study"
    rows, locus = mod.main(out)
    assert len(rows) == 2 * 9
    for name in ("gust_rms.csv", "gust_rms.png", "root_locus.png"):
        assert (out / name).stat().st_size > 0
    assert (out / "gust_rms.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # The modes (0.11 and 0.23 Hz) lie above the gust corner V/(2 pi L) <= 0.05 Hz, where the von
    # Karman PSD at a fixed frequency grows as V^(2/3): the RMS grows with speed.
    disp = np.array([r["rms"] for r in rows if r["output"] == "disp1"])
    assert np.all(np.isfinite(disp)) and np.all(np.diff(disp) > 0)
    with open(out / "gust_rms.csv") as f:
        table = list(csv.DictReader(f))
    assert [float(r["rms"]) for r in table] == [r["rms"] for r in rows]
    assert np.count_nonzero(locus.crossings["direction"] > 0) >= 1


def test_tune_loop_example_retunes_with_each_constraint():
    mod = load_example("tune_loop")
    out = OUT / "tune_loop"
    zetas = (0.05, 0.1, 0.15, 0.25)
    rows = mod.main(out, zetas)
    assert [r["zeta_min"] for r in rows] == list(zetas)
    for name in ("tune_loop.csv", "tune_loop.png"):
        assert (out / name).stat().st_size > 0
    # Every tuned loop meets its requirement (up to the smooth damping bound's slack, rho = 100)
    # and a stiffer requirement never lowers the optimal cost (the feasible set shrinks); a
    # requirement no gain in the bounds meets is reported with the constraint's name.
    ok = [r for r in rows if r["success"]]
    assert [r["zeta_min"] for r in ok] == list(zetas[:3])
    for r in ok:
        assert r["min_damping"] >= r["zeta_min"] - 1e-3
    assert "nominal: damping" in rows[-1]["status"]
    costs = [r["cost"] for r in ok]
    assert all(b >= a * (1 - 1e-6) for a, b in zip(costs, costs[1:]))
