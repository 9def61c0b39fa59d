"""The tools' library calls from Python (root_locus_file, gust, tune): the same tables as the
tools write (docs/tools.md, "Result tables"), number for number."""

import os
import pathlib
import shutil

import numpy as np
import pytest

import asekit
from conftest import SOURCE_DIR, TWO_DOF, run_tool, run_tool_json

GOLAND = SOURCE_DIR / "models" / "goland_wing" / "aeroelastic.yaml"


def out_dir(name):
    d = pathlib.Path(os.environ.get("ASE_PYTHON_OUT", "python-out")) / name
    shutil.rmtree(d, ignore_errors=True)
    d.mkdir(parents=True)
    return d


def test_root_locus_file_is_the_tool_table():
    r = asekit.root_locus_file(GOLAND, "V=120:5:150", at="altitude=0", threads=1)
    tool = run_tool_json("ase-rlocus", GOLAND, "--sweep", "V=120:5:150", "--at", "altitude=0",
                         "--threads", "1")
    branches = r.tables["branches"]
    rows = tool["tables"]["branches"]["rows"]
    assert len(rows) == len(branches["V"]) > 0
    np.testing.assert_array_equal(branches["real"], [row["real"] for row in rows])
    np.testing.assert_array_equal(branches["V"], [row["V"] for row in rows])
    # The Goland wing flutters near 137 m/s (Goland 1945; docs/aeroelastic.md): one crossing.
    crossings = r.tables["crossings"]
    assert any(d == "to_unstable" for d in crossings["direction"])
    v = crossings["value"][list(crossings["direction"]).index("to_unstable")]
    assert 130.0 < v < 145.0
    assert r.units["branches"]["freq_hz"] == "Hz"


def test_gust_is_the_tool_table():
    g = asekit.gust(TWO_DOF, velocity=100.0, scale_length=762.0, spectrum="dryden")
    tool = run_tool_json("ase-gust", TWO_DOF, "--velocity", "100", "--scale-length", "762",
                         "--spectrum", "dryden")
    rms = g.to_dict()
    rows = tool["tables"]["rms"]["rows"]
    assert list(rms["output"]) == [row["output"] for row in rows]
    np.testing.assert_array_equal(rms["rms"], [row["rms"] for row in rows])
    assert np.all(rms["rms"] > 0)


def test_tune_reports_the_optimum_and_writes_its_files():
    d = out_dir("tune")
    text = (SOURCE_DIR / "examples" / "tune" / "tune.yaml").read_text()
    text = text.replace("../../models/two_dof_oscillator/two_dof_oscillator.yaml", str(TWO_DOF))
    (d / "tune.yaml").write_text(text)
    r = asekit.tune(d / "tune.yaml")
    assert r.success and not r.infeasible, r.status
    assert (d / "history.csv").exists()
    tool = run_tool_json("ase-tune", d / "tune.yaml")
    assert set(r.tables) == set(tool["tables"])
    for name, table in r.tables.items():
        for col, values in table.items():
            want = [row[col] for row in tool["tables"][name]["rows"]]
            if isinstance(values, np.ndarray):
                np.testing.assert_allclose(values, np.array(want, dtype=float), rtol=1e-12,
                                           err_msg="%s.%s" % (name, col))
            else:
                assert list(values) == want, "%s.%s" % (name, col)


def test_bad_input_is_an_input_error():
    with pytest.raises(asekit.InputError, match="sweep"):
        asekit.root_locus_file(GOLAND, "V=120:-5:150x")


def test_linearize_is_the_tool_plant():
    d = out_dir("linearize")
    plant = asekit.linearize(GOLAND, at="V=120,altitude=0")
    run_tool("ase-linearize", GOLAND, "--at", "V=120,altitude=0", "-o", d / "plant.yaml")
    tool = asekit.load(d / "plant.yaml")
    np.testing.assert_array_equal(plant.A, tool.A)
    assert plant.output_names == tool.output_names
    assert plant.operating_point["V"] == 120.0
    rotor = asekit.linearize(SOURCE_DIR / "models" / "rotor_flap_hover" / "rotor.yaml",
                             azimuths=8)
    assert isinstance(rotor, asekit.PeriodicStateSpace)
    with pytest.raises(asekit.InputError, match="apply to rotor models"):
        asekit.linearize(GOLAND, azimuths=8)


def test_tune_takes_the_specification_as_a_dict():
    import yaml
    d = out_dir("tune_dict")
    spec = yaml.safe_load((SOURCE_DIR / "examples" / "tune" / "tune.yaml").read_text())
    spec["plants"][0]["file"] = str(TWO_DOF)
    spec["history"] = "history.csv"
    from_dict = asekit.tune(spec, base_dir=d)
    assert from_dict.success, from_dict.status
    assert (d / "history.csv").exists()  # relative names resolve against base_dir
    (d / "file").mkdir()
    (d / "file" / "tune.json").write_text(__import__("json").dumps(spec))
    from_file = asekit.tune(d / "file" / "tune.json")
    for name, table in from_file.tables.items():
        for col, values in table.items():
            if isinstance(values, np.ndarray):
                np.testing.assert_array_equal(from_dict.tables[name][col], values)
            else:
                assert list(from_dict.tables[name][col]) == list(values)
    bad = dict(spec, performance={"nosuch": 1.0})
    with pytest.raises(asekit.InputError, match="nosuch"):
        asekit.tune(bad, base_dir=d)
    with pytest.raises(asekit.InputError, match="tuning dict"):
        asekit.tune(dict(spec, solver={"tolerance": float("nan")}), base_dir=d)
