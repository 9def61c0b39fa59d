"""Each bound analysis against SciPy on the same data and against the command-line tool on a
bundled model (models/two_dof_oscillator: its README gives the analytic frequencies and
damping ratios, checked here too)."""

import csv
import io
import math

import numpy as np
import pytest
import scipy.linalg
import scipy.signal

import asekit
from conftest import TWO_DOF, run_tool, run_tool_json


# ---- modes ---------------------------------------------------------------------------------

def test_modes_match_scipy_eig(two_dof):
    r = asekit.modes(two_dof, eigenvectors=True)
    lam = scipy.linalg.eigvals(two_dof.A)
    upper = np.sort_complex(lam[lam.imag >= 0])
    assert len(r) == len(upper)
    np.testing.assert_allclose(np.sort_complex(r.eigenvalues), upper, rtol=1e-12)
    np.testing.assert_allclose(r.frequency_hz, np.abs(r.eigenvalues) / (2 * np.pi), rtol=1e-14)
    # Analytic: omega^2 = 0.5, 2 and Rayleigh damping 0.077782, 0.049497 (models/README).
    np.testing.assert_allclose(r.frequency_hz, np.sqrt([0.5, 2.0]) / (2 * np.pi), rtol=1e-12)
    np.testing.assert_allclose(r.damping, [0.1 / (2 * np.sqrt(0.5)) + 0.01 * np.sqrt(0.5),
                                           0.1 / (2 * np.sqrt(2.0)) + 0.01 * np.sqrt(2.0)],
                               rtol=1e-12)
    for k in range(len(r)):
        v = r.right_vectors[:, k]
        np.testing.assert_allclose(two_dof.A @ v, r.eigenvalues[k] * v, atol=1e-12)
    np.testing.assert_allclose(r.participation.sum(axis=1), 1.0, rtol=1e-12)


def test_modes_identical_to_ase_modes(two_dof):
    r = asekit.modes(two_dof)
    rows = run_tool_json("ase-modes", TWO_DOF)["tables"]["modes"]["rows"]
    assert [m["real"] for m in rows] == list(r.eigenvalues.real)
    assert [m["imag"] for m in rows] == list(r.eigenvalues.imag)
    assert [m["freq_hz"] for m in rows] == list(r.frequency_hz)
    assert [m["damping"] for m in rows] == list(r.damping)
    # dominant_states is the text of analysis/modes.hpp: "name (48%); ..." (percent rounded).
    assert [m["dominant_states"] for m in rows] == [
        "; ".join(f"{name} ({math.floor(100 * share + 0.5)}%)" for name, share in d)
        for d in r.dominant]
    table = r.to_dict()
    assert list(table) == ["mode", "real", "imag", "freq_hz", "freq_damped_hz", "damping",
                           "dominant_states"]
    assert len({len(v) for v in table.values()}) == 1


def test_modes_of_a_plain_matrix():
    r = asekit.modes(np.array([[0.0, 1.0], [-4.0, -0.4]]))
    assert r.state_names == ["x1", "x2"]
    np.testing.assert_allclose(r.eigenvalues, [-0.2 + np.sqrt(4 - 0.04) * 1j], rtol=1e-14)


# ---- frequency response --------------------------------------------------------------------

# scipy.signal.freqresp goes through a transfer function and warns about its small leading
# numerator coefficients (exact zeros computed as round-off); the comparison still holds.
@pytest.mark.filterwarnings("ignore::scipy.signal.BadCoefficients")
def test_freqresp_matches_scipy(two_dof):
    w = np.logspace(-2, 1, 60)
    f = asekit.freqresp(two_dof, w)
    assert f.response.shape == (60, 3, 2)
    assert f.input_names == ["force2", "force1"] and f.output_names == ["disp1", "vel2", "acc2"]
    s = asekit.to_scipy(two_dof)
    for j in range(2):
        sj = scipy.signal.StateSpace(s.A, s.B[:, [j]], s.C, s.D[:, [j]])
        for i in range(3):
            _, h = scipy.signal.freqresp(
                scipy.signal.StateSpace(sj.A, sj.B, sj.C[[i], :], sj.D[[i], :]), w)
            np.testing.assert_allclose(f.response[:, i, j], h, rtol=1e-11, atol=1e-14)
    table = f.to_dict()
    assert len(table["freq_hz"]) == 60 * 6


def test_freqresp_identical_to_ase_response(two_dof):
    text = run_tool("ase-response", TWO_DOF, "--bode", "--from", "force1", "--to", "vel2",
                    "--freq", "0.01:2:40")
    rows = list(csv.DictReader(io.StringIO(text)))
    omega = np.array([float(r["omega"]) for r in rows])
    f = asekit.freqresp(two_dof, omega, inputs="force1", outputs=["vel2"])
    h = f.response[:, 0, 0]
    assert [float(r["real"]) for r in rows] == list(h.real)
    assert [float(r["imag"]) for r in rows] == list(h.imag)
    assert [float(r["phase_deg"]) for r in rows] == list(f.phase_deg[:, 0, 0])
    # Magnitudes are derived in NumPy (np.abs, np.log10), which may differ from libm by an ulp.
    np.testing.assert_allclose([float(r["magnitude_db"]) for r in rows], f.magnitude_db[:, 0, 0],
                               rtol=1e-14)


# ---- gust RMS ------------------------------------------------------------------------------

def dryden_rms_by_scipy(sys, V, L, sigma):
    """Plant driven through the Dryden shaping filter H(s) = sigma sqrt(L/V) (1 + sqrt3 T s) /
    (1 + T s)^2, T = L/V, by unit white noise of one-sided PSD 1/pi (docs/gust.md); output
    covariance from the Lyapunov equation."""
    T = L / V
    num = sigma * np.sqrt(L / V) * np.array([np.sqrt(3) * T, 1.0])
    den = np.array([T * T, 2 * T, 1.0])
    Af, Bf, Cf, Df = scipy.signal.tf2ss(num, den)
    assert np.all(Df == 0)
    n, nf = sys.num_states, Af.shape[0]
    g, d = sys.G[:, [0]], sys.H[:, [0]]
    Aa = np.block([[sys.A, g @ Cf], [np.zeros((nf, n)), Af]])
    Ba = np.vstack([np.zeros((n, 1)), Bf])
    Ca = np.hstack([sys.C, d @ Cf])
    P = scipy.linalg.solve_continuous_lyapunov(Aa, -Ba @ Ba.T)
    return np.sqrt(np.diag(Ca @ P @ Ca.T))


def test_gust_rms_matches_scipy_lyapunov(two_dof):
    V, L, sigma = 100.0, 50.0, 2.0
    r = asekit.gust_rms(two_dof, velocity=V, scale_length=L, sigma=sigma, spectrum="dryden")
    assert r.output_names == ["disp1", "vel2", "acc2"] and r.method == "lyapunov"
    np.testing.assert_allclose(r.rms, dryden_rms_by_scipy(two_dof, V, L, sigma), rtol=1e-10)
    np.testing.assert_allclose(r.abar, r.rms / sigma, rtol=1e-15)
    # The frequency path integrates the true spectrum independently.
    np.testing.assert_allclose(r.rms_frequency, r.rms_lyapunov, rtol=1e-7)
    assert set(r.to_dict()) >= {"output", "unit", "rms", "abar", "n0", "rms_rel_diff"}


def test_gust_rms_identical_to_ase_gust(two_dof):
    for spectrum in ("dryden", "vonkarman"):
        tool = run_tool_json("ase-gust", TWO_DOF, "--velocity", 100, "--scale-length", 50,
                             "--spectrum", spectrum, "--outputs", "disp1,acc2")
        r = asekit.gust_rms(two_dof, velocity=100.0, scale_length=50.0, spectrum=spectrum,
                            outputs="disp1,acc2")
        rows = tool["tables"]["rms"]["rows"]  # the common result document (docs/tools.md)
        assert [o["output"] for o in rows] == r.output_names
        for key, mine in (("rms", r.rms), ("abar", r.abar), ("rms_lyapunov", r.rms_lyapunov),
                          ("rms_frequency", r.rms_frequency)):
            assert [o[key] for o in rows] == list(mine), key
        assert [o["n0"] for o in rows] == [x if np.isfinite(x) else "inf" for x in r.n0]
        assert int(tool["metadata"]["frequency_evaluations"]) == r.frequency["evaluations"]


def test_gust_velocity_defaults_to_the_operating_point(two_dof):
    sys = asekit.StateSpace(two_dof.A, two_dof.B, two_dof.C, two_dof.D, G=two_dof.G,
                            H=two_dof.H, operating_point={"V": 80.0})
    a = asekit.gust_rms(sys, method="lyapunov")
    b = asekit.gust_rms(sys, velocity=80.0, method="lyapunov")
    assert a.turbulence["velocity"] == 80.0 and np.array_equal(a.rms, b.rms)
    assert a.rms_frequency is None


# ---- LQR -----------------------------------------------------------------------------------

def test_lqr_matches_scipy_care(two_dof):
    Q = np.diag([1.0, 2.0, 0.5, 0.1])
    R = np.array([[0.3]])
    r = asekit.lqr(two_dof, Q=Q, R=R)
    X = scipy.linalg.solve_continuous_are(two_dof.A, two_dof.B, Q, R)
    np.testing.assert_allclose(r.X, X, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(r.K, np.linalg.solve(R, two_dof.B.T @ X), rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(
        np.sort_complex(r.closed_loop_eigenvalues),
        np.sort_complex(np.linalg.eigvals(two_dof.A - two_dof.B @ r.K)), rtol=1e-10)
    assert r.residual < 1e-12
    # Diagonal weights as vectors give the same design.
    assert np.array_equal(asekit.lqr(two_dof.A, two_dof.B, [1.0, 2.0, 0.5, 0.1], [0.3]).K, r.K)


# ---- root locus ----------------------------------------------------------------------------

def test_root_locus_matches_closed_loop_eigenvalues_and_finds_the_crossing(two_dof):
    # Positive feedback of the velocity of mass 2 to the force on it removes damping:
    # the loop becomes unstable at a gain the bisection below finds independently.
    gains = np.linspace(0.0, 0.5, 26)
    r = asekit.root_locus(two_dof, gains, outputs="vel2", inputs="force2")
    b = two_dof.B[:, [0]]
    c = two_dof.C[[1], :]
    assert np.all(two_dof.D[1, 0] == 0)
    for p, k in enumerate(r.gains):
        ref = np.sort_complex(np.linalg.eigvals(two_dof.A + k * b @ c))
        np.testing.assert_allclose(np.sort_complex(r.eigenvalues[p]), ref, rtol=1e-10,
                                   atol=1e-12)

    def max_real(k):
        return np.max(np.linalg.eigvals(two_dof.A + k * b @ c).real)

    lo, hi = 0.0, 0.5
    assert max_real(lo) < 0 < max_real(hi)
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if max_real(mid) < 0 else (lo, mid)
    up = r.crossings["direction"] > 0
    assert np.count_nonzero(up) >= 1
    first = np.min(r.crossings["gain"][up])
    assert first == pytest.approx(lo, rel=1e-8)
    table = r.to_dict()
    assert len(table["gain"]) == r.eigenvalues.size


# ---- model reduction -----------------------------------------------------------------------

def test_balanced_reduction_hsv_match_scipy_gramians(two_dof):
    r = asekit.reduce(two_dof, order=2)
    B = np.hstack([two_dof.B, two_dof.G])
    P = scipy.linalg.solve_continuous_lyapunov(two_dof.A, -B @ B.T)
    Qo = scipy.linalg.solve_continuous_lyapunov(two_dof.A.T, -two_dof.C.T @ two_dof.C)
    hsv = np.sort(np.sqrt(np.abs(np.linalg.eigvals(P @ Qo))))[::-1]
    np.testing.assert_allclose(r.hsv, hsv, rtol=1e-8)
    assert r.model.num_states == 2
    assert r.model.input_names == two_dof.input_names
    assert r.bound == pytest.approx(2 * hsv[2:].sum(), rel=1e-8)
    # ||G - Gr||_inf on a grid lies between sigma_3 and the bound.
    w = np.logspace(-3, 2, 400)
    g = asekit.freqresp(two_dof, w).response
    gr = asekit.freqresp(r.model, w).response
    err = max(np.linalg.norm(g[k] - gr[k], 2) for k in range(len(w)))
    assert err <= r.bound * (1 + 1e-9)
    assert err >= 0.9 * hsv[2]


# ---- the GIL is released in long calls ----------------------------------------------------

def test_concurrent_calls_from_python_threads(two_dof):
    """Several Python threads run gust_rms at once (the GIL is released inside); every thread
    gets the single-threaded numbers."""
    from concurrent.futures import ThreadPoolExecutor
    speeds = [60.0, 90.0, 120.0, 150.0]
    serial = [asekit.gust_rms(two_dof, velocity=v, spectrum="vonkarman").rms for v in speeds]
    with ThreadPoolExecutor(max_workers=4) as pool:
        parallel = list(pool.map(
            lambda v: asekit.gust_rms(two_dof, velocity=v, spectrum="vonkarman").rms, speeds))
    for a, b in zip(serial, parallel):
        assert np.array_equal(a, b)
