"""Periodic analysis (MBC, averaging, Floquet, Campbell), rotor trim and simulation and beam
modes from Python: the tables of ase-periodic, ase-trim, ase-simulate and ase-beam, number for
number, and the closed forms they must meet."""

import math

import numpy as np
import pytest

import asekit
from conftest import SOURCE_DIR, assert_same_tables, run_tool, run_tool_json
from test_tools_api import out_dir

HOVER = SOURCE_DIR / "models" / "rotor_flap_hover" / "rotor.yaml"
FORWARD = SOURCE_DIR / "models" / "rotor_forward_flight" / "rotor.yaml"
BLADE = SOURCE_DIR / "models" / "uniform_blade" / "uniform_blade.yaml"


def test_periodic_mbc_average_floquet_is_the_tool_table():
    d = out_dir("periodic")
    asekit.save(asekit.linearize(HOVER, azimuths=16), d / "rotor.yaml")
    r = asekit.periodic(d / "rotor.yaml", mbc=True, average=True, floquet=True, steps=72)
    tool = run_tool_json("ase-periodic", d / "rotor.yaml", "--mbc", "--average", "--floquet",
                         "--steps", "72", "-o", d / "avg.yaml")
    assert_same_tables(r.modes, tool)
    np.testing.assert_array_equal(r.model.A, asekit.load(d / "avg.yaml").A)
    # In hover the rotor is isotropic: the MBC model is time-invariant, so the averaged model
    # and Floquet give the same modes (Johnson, Helicopter Theory, sec. 8.4).
    m = r.modes.tables["modes"]
    avg = np.sort(m["freq_hz"][np.array(m["method"]) == "mbc-average"])
    flo = np.sort(m["freq_hz"][np.array(m["method"]) == "floquet-mbc"])
    assert len(avg) == len(flo) > 0
    np.testing.assert_allclose(avg, flo, rtol=1e-6)
    with pytest.raises(asekit.InputError, match="nothing to do"):
        asekit.periodic(d / "rotor.yaml")


def test_campbell_is_the_tool_table():
    d = out_dir("campbell")
    lines = ["parameter: rotor_speed", "points:"]
    for om in (30.0, 40.0):
        name = "rotor%d.yaml" % om
        asekit.save(asekit.linearize(HOVER, at="rotor_speed=%g" % om, azimuths=8), d / name)
        lines += ["  - value: %g" % om, "    files: [%s]" % name]
    (d / "spec.yaml").write_text("\n".join(lines) + "\n")
    c = asekit.campbell(d / "spec.yaml")
    assert_same_tables(c, run_tool_json("ase-periodic", "--campbell", d / "spec.yaml", "-q"))
    assert sorted(set(c.tables["campbell"]["rotor_speed"])) == [30.0, 40.0]


def test_trim_is_the_tool_report():
    r = asekit.trim(FORWARD, harmonics=2)
    assert_same_tables(r, run_tool_json("ase-trim", FORWARD, "--harmonics", "2"))
    with pytest.raises(asekit.InputError, match="at"):
        asekit.trim(FORWARD, at={"rotor_speed": "fast"})


def test_simulate_is_the_tool_history():
    h = asekit.simulate(HOVER, 0.2, inputs={"theta0": 0.01})
    assert_same_tables(h, run_tool_json("ase-simulate", HOVER, "--time", "0.2", "--input",
                                        "theta0=0.01"))
    t = h.tables["history"]["time"]
    # Default output step: 1/72 revolution at the model's 40 rad/s.
    dt = 2 * math.pi / 40.0 / 72
    np.testing.assert_allclose(np.diff(t), dt, rtol=1e-9)
    assert t[0] == 0.0 and t[-1] <= 0.2 < t[-1] + dt
    assert h.steps_accepted > 0


def test_beam_modes_are_the_tool_table_and_the_cantilever_closed_form():
    r = asekit.beam_modes(BLADE, rotor_speed=0.0)
    assert_same_tables(r, run_tool_json("ase-beam", BLADE, "--rotor-speed", "0"))
    m = r.tables["modes"]
    types = list(m["type"])
    # Uniform clamped-free beam: omega_1 = 1.87510^2 sqrt(EI / (m L^4)) (Blevins, Formulas for
    # Natural Frequency and Mode Shape, table 8-1); EI = 1e8 N m^2, m = 100 kg/m, L^4 = 1e6 m^4.
    f1 = 1.8751040687**2 * math.sqrt(1e8 / (100.0 * 1e6)) / (2 * math.pi)
    assert m["freq_hz"][types.index("flap")] == pytest.approx(f1, rel=1e-4)
    fan = asekit.beam_modes(BLADE, sweep="rotor_speed=0:6:12", threads=1)
    assert_same_tables(fan, run_tool_json("ase-beam", BLADE, "--sweep", "rotor_speed=0:6:12",
                                          "--threads", "1"))
