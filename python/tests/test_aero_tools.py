"""Rational fits, flutter sweeps and doublet-lattice GAFs from Python (asekit.fit_gaf, flutter,
dlm, read_gaf): the same numbers and files as ase-fit, ase-flutter and ase-dlm, and the closed
forms the fits and sweeps must meet."""

import math

import numpy as np
import pytest

import asekit
from conftest import SOURCE_DIR, assert_same_tables, run_tool, run_tool_json
from test_tools_api import out_dir

TS_GAF = SOURCE_DIR / "models" / "typical_section" / "typical_section_gaf.yaml"
TS_MODEL = SOURCE_DIR / "models" / "typical_section" / "aeroelastic.yaml"


@pytest.mark.parametrize("method", ["roger", "minstate"])
def test_fit_writes_the_tool_file_and_is_exact_at_zero(method):
    d = out_dir("fit_" + method)
    f = asekit.fit_gaf(TS_GAF, method=method, lags=4, output=d / "py.yaml")
    run_tool("ase-fit", TS_GAF, "--method", method, "--lags", "4", "-o", d / "tool.yaml", "-q")
    assert (d / "py.yaml").read_bytes() == (d / "tool.yaml").read_bytes()
    table = f.table
    assert table.k[0] == 0.0
    # Exact at k = 0 (the fit's constraint, docs/aero.md): Q_fit(0) = A0 = Re Q(0).
    q0 = np.hstack([table.qhh[0], table.qhc[0], table.qhg[0]])
    np.testing.assert_allclose(f.at_k(0.0), q0.real, rtol=1e-12, atol=1e-12 * abs(q0).max())
    # Optimized lags start from the rule's and never fit worse (the report's J is the
    # optimizer's objective).
    opt = asekit.fit_gaf(TS_GAF, method=method, lags=4, optimize_lags=True)
    assert opt.optimization["initial_error"] == pytest.approx(f.report["weighted_error"])
    assert opt.report["weighted_error"] == pytest.approx(opt.optimization["final_error"])
    assert opt.report["weighted_error"] <= f.report["weighted_error"]
    assert f.R.shape == (f.num_aero_states, f.num_aero_states) and f.num_aero_states > 0
    # RationalFit.evaluate (the lag realization D, R, E) is the fit the report measured: no
    # element is further from the data at a tabulated k than the report's largest error.
    errs = f.to_dict()
    ncol = len(f.mode_names) + len(f.control_names) + len(f.gust_names)
    assert len(errs["row"]) == 2 * ncol
    data = np.concatenate([table.qhh, table.qhc, table.qhg], axis=2)
    worst = np.max([np.abs(f.at_k(k) - data[i]) for i, k in enumerate(table.k)], axis=0)
    np.testing.assert_allclose(worst.ravel(order="F"), errs["max_error"], rtol=1e-9,
                               atol=1e-12 * np.abs(data).max())


def test_fit_bad_lag_rule_is_an_input_error():
    with pytest.raises(asekit.InputError, match="lag_rule"):
        asekit.fit_gaf(TS_GAF, lag_rule="pade")


def test_flutter_is_the_tool_table_and_diverges_at_the_closed_form():
    r = asekit.flutter(TS_MODEL, "velocity=40:4:160")
    assert_same_tables(r, run_tool_json("ase-flutter", TS_MODEL, "--sweep", "velocity=40:4:160"))
    c = r.tables["crossings"]
    kinds = list(c["kind"])
    # Divergence of the typical section: U_D = b omega_alpha sqrt(mu r_alpha^2 / (1 + 2a))
    # = 50 sqrt(8) m/s (Hodges & Pierce, ch. 5); flutter before it (README: 109.2 m/s).
    v_d = 50.0 * math.sqrt(8.0)
    v_div = c["value"][kinds.index("divergence")]
    assert v_div == pytest.approx(v_d, rel=1e-3)  # p-k: the table's spline near k = 0
    v_flutter = c["value"][kinds.index("flutter")]
    assert 100.0 < v_flutter < v_div
    ss = asekit.flutter(TS_MODEL, "velocity=40:4:160", method="ss")
    assert_same_tables(ss, run_tool_json("ase-flutter", TS_MODEL, "--sweep", "velocity=40:4:160",
                                         "--method", "ss"))
    cs = ss.tables["crossings"]
    # The rational fit is exact at k = 0: the state-space divergence is the closed form.
    assert cs["value"][list(cs["kind"]).index("divergence")] == pytest.approx(v_d, rel=1e-6)
    with pytest.raises(asekit.InputError, match="interpolation applies"):
        asekit.flutter(TS_MODEL, "velocity=40:4:160", method="ss", interpolation="linear")


WING = """AERO,0,1.,1.,1.225,1
CAERO1,100,1,0,8,4,,,1,+C
+C,0.,0.,0.,1.,0.,4.,0.,1.
PAERO1,1
SPLINE1,200,100,100,131,7
GRID,1,,0.,0.,0.
GRID,2,,1.,0.,0.
GRID,3,,0.,4.,0.
GRID,4,,1.,4.,0.
GRID,5,,0.5,2.,0.
SET1,7,1,THRU,5
CORD2R,5,0,0.25,0.,0.,0.25,0.,1.,+R
+R,1.25,0.,0.
AESURF,1,flap,5,10
AELIST,10,100,THRU,131
GUST,1,1,1.,0.3,1.
MKAERO1,0.,0.5,,,,,,,+M
+M,0.,0.2,1.,,,,,
"""


def write_wing(d):
    """A rectangular wing of 8 x 4 boxes with a flap and a gust card; plunge and pitch (about
    the quarter chord) modes at five grids."""
    (d / "wing.bdf").write_text(WING)
    x = [0.0, 1.0, 0.0, 1.0, 0.5]
    lines = ["mode,freq_hz,generalized_mass,grid,t1,t2,t3,r1,r2,r3"]
    lines += ["1,1,1,%d,0,0,1,0,0,0" % (g + 1) for g in range(5)]
    lines += ["2,2,1,%d,0,0,%r,0,1,0" % (g + 1, -(x[g] - 0.25)) for g in range(5)]
    (d / "modes.csv").write_text("\n".join(lines) + "\n")
    return d / "wing.bdf", d / "modes.csv"


def test_dlm_writes_the_tool_file():
    d = out_dir("dlm")
    deck, modes = write_wing(d)
    g = asekit.dlm(deck, modes, threads=1, output=d / "py.yaml")
    run_tool("ase-dlm", deck, "--modes", modes, "--threads", "1", "-q", "-o", d / "tool.yaml")
    tool = asekit.read_gaf(d / "tool.yaml")
    assert [t.mach for t in g] == [t.mach for t in tool] == [0.0, 0.5]
    for a, b in zip(g, tool):
        np.testing.assert_array_equal(a.k, b.k)
        np.testing.assert_array_equal(a.qhh, b.qhh)
        np.testing.assert_array_equal(a.qhc, b.qhc)
        np.testing.assert_array_equal(a.qhg, b.qhg)
        assert a.control_names == ["flap"]
        # A steady plunge changes no angle of attack: no force at k = 0.
        assert a.k[0] == 0.0
        assert np.abs(a.qhh[0, :, 0]).max() <= 1e-12 * np.abs(a.qhh[0]).max()
    with pytest.raises(asekit.InputError, match="go together"):
        asekit.dlm(deck, modes, mach=[0.3])
