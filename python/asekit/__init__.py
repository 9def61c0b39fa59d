"""asekit: aeroservoelastic, rotorcraft and wind-turbine linear models and their analysis.

A thin Python layer over the asekit C++ library (docs/python.md). Models hold NumPy matrices
and named signals; analyses return small result objects with NumPy fields and ``to_dict()``
(a table of equal-length columns, so ``pandas.DataFrame(result.to_dict())`` works).

Example::

    >>> import numpy as np, asekit
    >>> sys = asekit.StateSpace(np.array([[0.0, 1.0], [-4.0, -0.4]]), np.array([[0.0], [1.0]]),
    ...                         np.array([[1.0, 0.0]]), np.zeros((1, 1)),
    ...                         states=["q", "q_dot"], inputs=["force"], outputs=["q"])
    >>> round(asekit.modes(sys).frequency_hz[0], 4)
    0.3183

Errors are :class:`InputError` (a ``ValueError``: bad shapes, non-finite entries, unknown
signal names, bad files) and :class:`NumericalError` (an ``ArithmeticError``), both with the
library's message.
"""

import numpy as _np

from ._asekit import (  # noqa: F401
    Error,
    InputError,
    NumericalError,
    PeriodicStateSpace,
    SecondOrderModel,
    Signal,
    StateSpace,
)
from . import _asekit as _core

__all__ = [
    "Error", "InputError", "NumericalError", "Signal", "StateSpace", "SecondOrderModel",
    "PeriodicStateSpace", "load", "load_state_space", "save", "formats", "modes", "freqresp",
    "gust_rms", "lqr", "root_locus", "reduce", "to_abcd", "to_scipy",
    "Modes", "FrequencyResponse", "GustResult", "LqrResult", "RootLocus", "Reduction",
    "Tables", "root_locus_file", "root_locus_study", "gust", "gust_study", "tune", "linearize",
    "GafTable", "RationalFit", "PeriodicResult", "read_gaf", "fit_gaf", "flutter", "dlm",
    "periodic", "campbell", "trim", "simulate", "beam_modes", "set_progress",
]

# ---- docstrings of the compiled classes and functions ------------------------------------------

StateSpace.__doc__ = """Continuous LTI model  x' = A x + B u + G w,  y = C x + D u + H w.

StateSpace(A, B=None, C=None, D=None, *, G=None, H=None, states=None, inputs=None,
           disturbances=None, outputs=None, operating_point=None)

Matrices are 2-D array-likes (copied to float64); a missing B, C, G has no columns/rows and a
missing D, H is zero. Signals are lists of names, :class:`Signal` objects or dicts
(``{"name": "plunge", "unit": "m"}``); missing lists get the default names x1.., u1.., w1..,
y1... ``operating_point`` is a dict ``{"V": 120.0, "rho": (1.225, "kg/m^3"), "source": "text"}``
(numbers are parameters, (number, unit) pairs carry a unit, strings are info text).
The library checks sizes, finiteness and unique names and raises InputError naming the cause.

Matrices come back as NumPy copies (``sys.A``); ``sys.state_names``, ``sys.outputs`` (Signal
objects), ``sys.operating_point`` (dict of values), ``sys.operating_point_units``, ``sys.info``.

Example::

    >>> sys = asekit.StateSpace([[-1.0]], [[1.0]], [[2.0]], [[0.0]], inputs=["u"],
    ...                         outputs=[{"name": "y", "unit": "m"}], operating_point={"V": 50.0})
    >>> sys.output_names, sys.operating_point
    (['y'], {'V': 50.0})
    >>> sys.save("plant.yaml")
"""

SecondOrderModel.__doc__ = """Second-order model  M q'' + Cd q' + K q = F u + Fw w,
y = Cq q + Cv q' + Ca q'' + Du u + Dw w.

SecondOrderModel(M, K, *, Cd=None, F=None, Fw=None, Cq=None, Cv=None, Ca=None, Du=None,
                 Dw=None, dofs=None, inputs=None, disturbances=None, outputs=None,
                 first_order=None, operating_point=None)

Missing optional matrices are zero; ``to_state_space()`` gives the first-order form with states
[q; q'] (rate states named ``<dof>_dot``). Raises NumericalError for a singular M.

Example::

    >>> m = asekit.SecondOrderModel(np.eye(1), 4 * np.eye(1), Cd=0.4 * np.eye(1), dofs=["q"])
    >>> m.to_state_space().state_names
    ['q', 'q_dot']
"""

PeriodicStateSpace.__doc__ = """Periodic model sampled over one revolution.

PeriodicStateSpace(samples, azimuths, rotor_speed): ``samples[k]`` is the StateSpace at azimuth
``azimuths[k]`` (rad, increasing, in [0, 2 pi)); rotor_speed in rad/s.
"""

def set_progress(on):
    """set_progress(on)

    Progress of the long calls (sweeps, studies, DLM pairs, Campbell points, tuning iterations)
    on ``sys.stderr`` as one updated line (``asekit: study cases 12/40``): True shows it, False
    hides it, None (the default) shows it when ``sys.stderr`` is a terminal, as the tools do.

    Example::

        >>> asekit.set_progress(False)
    """
    _core.set_progress(on)


def load(path):
    """load(path) -> StateSpace | SecondOrderModel | PeriodicStateSpace

    Reads a model file in any format asekit knows, chosen by the extension
    (``asekit.formats()``: .yaml/.yml, .json, .mat, .csv, .op4, OpenFAST .lin). A list of
    OpenFAST .lin files of one operating point at several azimuths gives a PeriodicStateSpace
    (``ase-export``'s reader). The GIL is released while reading.

    Example::

        >>> som = asekit.load("models/two_dof_oscillator/two_dof_oscillator.yaml")
        >>> type(som).__name__
        'SecondOrderModel'
    """
    return _core.load(path)


def load_state_space(path):
    """load_state_space(path) -> StateSpace

    Reads a model file and converts it to first-order state space (second-order models
    converted, a one-sample periodic model gives that sample).

    Example::

        >>> sys = asekit.load_state_space("models/two_dof_oscillator/two_dof_oscillator.yaml")
        >>> sys.state_names
        ['q1', 'q2', 'q1_dot', 'q2_dot']
    """
    return _core.load_state_space(path)


def save(model, path):
    """save(model, path)

    Writes a model in the format of the extension, atomically (temporary file, then rename);
    the same writers as ``ase-export``. ``model.save(path)`` is the same call.

    Example::

        >>> asekit.save(sys, "plant.mat")
    """
    _core.save(model, path)


def formats():
    """formats() -> list of dict

    Every model file format: name, extensions, description, read/write support and what the
    file keeps (signals, second-order models, periodic models).

    Example::

        >>> [f["name"] for f in asekit.formats() if f["write"]]
        ['yaml', 'json', 'mat', 'csv', 'op4']
    """
    return _core.formats()


# ---- results -----------------------------------------------------------------------------------

class _Result:
    """Base of the result objects: fields as attributes, ``to_dict()`` as a table."""

    _fields = ()

    def __init__(self, data):
        for k, v in data.items():
            setattr(self, k, v)

    def fields(self):
        """All fields as a dict (NumPy arrays kept)."""
        return {k: getattr(self, k) for k in self._fields}

    def __repr__(self):
        return "<asekit.%s: %s>" % (type(self).__name__, ", ".join(self._fields))


class Modes(_Result):
    """Result of :func:`modes`: one entry per mode (complex pairs once, Im > 0), sorted by
    frequency.

    Fields: ``eigenvalues`` (complex), ``frequency_hz`` (|lambda|/2pi), ``damped_frequency_hz``,
    ``damping`` (-Re/|lambda|), ``participation`` (modes x states), ``dominant`` (per mode a
    list of (state name, share)), ``dominant_states`` (text as in ase-modes), ``state_names``,
    ``right_vectors`` (states x modes, with ``eigenvectors=True``).
    ``to_dict()`` has the columns of ``ase-modes --format csv`` (docs/tools.md) but the text
    ``eigenvalue``.
    """

    _fields = ("eigenvalues", "frequency_hz", "damped_frequency_hz", "damping", "participation",
               "dominant", "dominant_states", "state_names", "right_vectors")

    def __len__(self):
        return len(self.eigenvalues)

    def to_dict(self):
        n = len(self.eigenvalues)
        return {"mode": _np.arange(1, n + 1), "real": self.eigenvalues.real.copy(),
                "imag": self.eigenvalues.imag.copy(), "freq_hz": self.frequency_hz,
                "freq_damped_hz": self.damped_frequency_hz, "damping": self.damping,
                "dominant_states": list(self.dominant_states)}


class FrequencyResponse(_Result):
    """Result of :func:`freqresp`.

    Fields: ``omega`` (rad/s), ``freq_hz``, ``response`` (complex, frequencies x outputs x
    inputs), ``magnitude``, ``magnitude_db``, ``phase`` (rad, unwrapped along frequency),
    ``phase_deg``, ``input_names``, ``output_names``. ``to_dict()`` is the long table
    (one row per frequency, output and input).
    """

    _fields = ("omega", "freq_hz", "response", "magnitude", "magnitude_db", "phase", "phase_deg",
               "input_names", "output_names")

    def __init__(self, data):
        super().__init__(data)
        self.freq_hz = self.omega / (2 * _np.pi)
        self.magnitude = _np.abs(self.response)
        with _np.errstate(divide="ignore"):
            self.magnitude_db = 20 * _np.log10(self.magnitude)
        self.phase_deg = self.phase * 180 / _np.pi

    def to_dict(self):
        nf, ny, nu = self.response.shape
        k, i, j = _np.meshgrid(_np.arange(nf), _np.arange(ny), _np.arange(nu), indexing="ij")
        k, i, j = k.ravel(), i.ravel(), j.ravel()
        r = self.response[k, i, j]
        return {"freq_hz": self.freq_hz[k], "omega": self.omega[k],
                "output": [self.output_names[x] for x in i],
                "input": [self.input_names[x] for x in j],
                "magnitude": _np.abs(r), "magnitude_db": self.magnitude_db[k, i, j],
                "phase_deg": self.phase_deg[k, i, j], "real": r.real, "imag": r.imag}


class GustResult(_Result):
    """Result of :func:`gust_rms`: statistics per output.

    Fields: ``output_names``, ``output_units``, ``rms``, ``abar`` (rms / sigma), ``n0`` (Hz),
    ``rate_rms``, ``method`` (the method reported), ``covariance``, ``correlation``,
    ``rms_lyapunov``, ``rms_frequency`` (None when that method did not run),
    ``rms_relative_difference``, ``evaluations``, ``error_estimate``, ``converged``,
    ``turbulence`` (dict), ``filter`` (dict of the Lyapunov shaping filter), ``gust_input``,
    ``warnings``, and ``lyapunov`` / ``frequency`` (dicts of each method's results).
    ``to_dict()`` has the columns of ``ase-gust --format csv``.
    """

    _fields = ("output_names", "output_units", "rms", "abar", "n0", "rate_rms", "method",
               "covariance", "correlation", "rms_lyapunov", "rms_frequency",
               "rms_relative_difference", "evaluations", "error_estimate", "converged",
               "turbulence", "filter", "gust_input", "warnings", "lyapunov", "frequency")

    def __init__(self, data):
        p = data.pop("primary")
        super().__init__(data)
        for k in ("rms", "abar", "n0", "rate_rms", "method", "covariance", "correlation",
                  "evaluations", "error_estimate", "converged"):
            setattr(self, k, p[k])
        self.rms_lyapunov = self.lyapunov["rms"] if self.lyapunov else None
        self.rms_frequency = self.frequency["rms"] if self.frequency else None

    def to_dict(self):
        n = len(self.output_names)
        nan = _np.full(n, _np.nan)
        rd = self.rms_relative_difference
        return {"output": list(self.output_names), "unit": list(self.output_units),
                "rms": self.rms, "abar": self.abar, "n0": self.n0, "rate_rms": self.rate_rms,
                "method": [self.method] * n,
                "rms_lyapunov": nan if self.rms_lyapunov is None else self.rms_lyapunov,
                "rms_frequency": nan if self.rms_frequency is None else self.rms_frequency,
                "rms_rel_diff": rd if len(rd) == n else nan}


class LqrResult(_Result):
    """Result of :func:`lqr`: ``K`` (u = -K x, inputs x states), ``X`` (Riccati solution),
    ``closed_loop_eigenvalues`` (of A - B K), ``rcond`` (SB02MD), ``residual`` (relative)."""

    _fields = ("K", "X", "closed_loop_eigenvalues", "rcond", "residual")

    def to_dict(self):
        return self.fields()


class RootLocus(_Result):
    """Result of :func:`root_locus`.

    Fields: ``gains`` (grid and inserted refinement points, sweep order), ``refined`` (1 for
    inserted points), ``eigenvalues`` (points x branches, tracked), ``crossings`` (dict of
    arrays: branch, gain, omega, frequency_hz, direction +1 = becomes unstable),
    ``evaluations``, ``outputs``, ``inputs``, ``K``.
    ``to_dict()`` is the long table (point, gain, branch, real, imag, refined);
    ``crossings_dict()`` the crossing table.
    """

    _fields = ("gains", "refined", "eigenvalues", "crossings", "evaluations", "outputs",
               "inputs", "K")

    def to_dict(self):
        npt, nb = self.eigenvalues.shape
        p, b = _np.meshgrid(_np.arange(npt), _np.arange(nb), indexing="ij")
        p, b = p.ravel(), b.ravel()
        ev = self.eigenvalues[p, b]
        return {"point": p + 1, "gain": self.gains[p], "branch": b + 1, "real": ev.real,
                "imag": ev.imag, "refined": self.refined[p].astype(bool)}

    def crossings_dict(self):
        return dict(self.crossings)


class Reduction(_Result):
    """Result of :func:`reduce`: ``model`` (reduced StateSpace, original inputs and outputs),
    ``method``, ``hsv`` (Hankel singular values of the stable part), ``num_unstable``,
    ``alpha``, ``bound`` (a-priori bound on the H-infinity error)."""

    _fields = ("model", "method", "hsv", "num_unstable", "alpha", "bound")

    def to_dict(self):
        return {"index": _np.arange(1, len(self.hsv) + 1), "hsv": self.hsv}


# ---- analyses ----------------------------------------------------------------------------------

def modes(model, *, max_dominant=3, dominant_fraction=0.1, eigenvectors=False):
    """Eigen-analysis (``ase-modes``): eigenvalues, natural frequency (Hz), damping ratio and
    dominant states (participation factors), sorted by frequency; complex pairs listed once.

    model: a StateSpace or a square matrix A. LAPACK dgeev, O(n^3); the GIL is released.
    Raises NumericalError when the QR algorithm does not converge.

    Example::

        >>> r = asekit.modes(asekit.load("models/two_dof_oscillator/two_dof_oscillator.yaml"))
        >>> r.frequency_hz, r.damping, r.dominant_states[0]
    """
    return Modes(_core._modes(model, max_dominant, dominant_fraction, eigenvectors))


def freqresp(model, omega, *, inputs=None, outputs=None):
    """Frequency response G(j omega) = C (j omega I - A)^-1 B + D (``ase-response --bode``).

    omega: rad/s (1-D). inputs: control inputs and/or disturbances (names, globs or a
    comma-separated text; default all inputs then all disturbances); outputs: likewise (default
    all). Hessenberg method (Laub 1981), O(n^3) once plus O(n^2) per frequency and input.
    Raises NumericalError when j omega is an eigenvalue of A, InputError for unknown names.

    Example::

        >>> f = asekit.freqresp(sys, np.logspace(-1, 2, 200), inputs="force", outputs="q")
        >>> f.magnitude[:, 0, 0], f.phase_deg[:, 0, 0]
    """
    return FrequencyResponse(_core._frequency_response(model, omega, inputs, outputs))


def gust_rms(model, *, velocity=None, spectrum="vonkarman", scale_length=762.0, sigma=1.0,
             outputs=None, gust_input="", exclude_states=None, method="both", vk_order=6,
             rtol=1e-9, stability_margin=0.0):
    """Response to continuous turbulence (``ase-gust``): RMS, A-bar = rms/sigma, N0 (Rice, Hz),
    covariance and correlation of the outputs.

    Two methods (docs/gust.md): "lyapunov" (the plant with the rational shaping filter, SLICOT
    SB03MD; exact for Dryden, von Karman through a fit of order ``vk_order``) and "frequency"
    (adaptive quadrature of |H|^2 Phi with the true spectrum, tolerance ``rtol``); "both" runs
    both and compares them. spectrum: "dryden" or "vonkarman"; scale_length L in m (762 = 2500
    ft); sigma in m/s; velocity (true airspeed, m/s) defaults to the model's operating point V.
    gust_input: the disturbance or input carrying the gust velocity (default: the only
    disturbance); outputs and exclude_states: names or globs (rigid-body states to remove).
    Raises InputError for an unstable plant, unknown names or bad turbulence parameters.
    The GIL is released during the computation.

    Example::

        >>> r = asekit.gust_rms(plant, spectrum="vonkarman", velocity=200.0, outputs="root_*")
        >>> dict(zip(r.output_names, r.rms))
    """
    return GustResult(_core._gust_rms(model, velocity, spectrum, float(scale_length),
                                      float(sigma), outputs, gust_input, exclude_states, method,
                                      int(vk_order), float(rtol), float(stability_margin)))


def _weights(w, n):
    a = _np.asarray(w, dtype=float)
    if a.ndim == 0:
        return a * _np.eye(n)
    if a.ndim == 1:
        return _np.diag(a)
    return a


def lqr(A, B=None, Q=None, R=None):
    """Linear-quadratic regulator: K minimizing the integral of x'Qx + u'Ru for x' = Ax + Bu,
    u = -K x (SLICOT SB02MD, Schur method on the Hamiltonian).

    lqr(A, B, Q, R) with matrices, or lqr(model, Q=..., R=...) with a StateSpace (its A and B).
    Q and R may be given as 1-D diagonals or scalars. Note: ``ase-tune --lqr`` prints the gain
    in asekit's u = +K x convention, i.e. ``-result.K``.
    Raises InputError for bad sizes or an R that is not positive definite, NumericalError when
    the Riccati solve fails (not stabilizable or detectable).

    Example::

        >>> r = asekit.lqr(A, B, Q=[1.0, 1.0], R=[0.1])
        >>> r.K, r.closed_loop_eigenvalues
    """
    if isinstance(A, StateSpace):
        if Q is None and R is None and B is not None:
            raise InputError("lqr(model, Q, R): give Q and R as keywords")
        sys = A
        A, B = sys.A, sys.B
    if B is None or Q is None or R is None:
        raise InputError("lqr: A, B, Q and R are required")
    A = _np.asarray(A, dtype=float)
    B = _np.asarray(B, dtype=float)
    n = A.shape[0] if A.ndim == 2 else 0
    m = B.shape[1] if B.ndim == 2 else 0
    return LqrResult(_core._lqr(A, B, _weights(Q, n), _weights(R, m)))


def root_locus(model, gains, *, outputs=None, inputs=None, K=None, threads=0):
    """Root locus of the loop u_inputs += k K y_outputs (positive feedback, as ``ase-rlocus``)
    over the gains k, with tracked branches and crossings of the imaginary axis.

    outputs/inputs: plant outputs read and inputs driven (default: the first of each); K the
    gain matrix (inputs x outputs, default identity). gains: a monotonic 1-D grid. The sweep
    runs in parallel (threads, 0 = all cores) with the GIL released; branches are refined where
    they come close and crossings are located by a bracketing search.

    Example::

        >>> r = asekit.root_locus(plant, np.linspace(0, -5, 51), outputs="pitch_rate",
        ...                       inputs="elevator")
        >>> r.crossings["gain"], r.eigenvalues[-1]
    """
    return RootLocus(_core._root_locus(model, gains, outputs, inputs, K, int(threads)))


def reduce(model, *, order=None, tolerance=None, method="balanced", alpha=None):
    """Balanced model reduction (``ase-reduce --method balanced|spa``): balanced truncation
    (exact at infinity) or singular perturbation (exact at s = 0) of the stable part; poles with
    Re >= alpha (default just left of 0) are kept exactly. Give exactly one of ``order`` (total
    reduced order) and ``tolerance`` (keep Hankel singular values above it).
    Raises InputError for a bad order or tolerance, NumericalError when SLICOT fails.

    Example::

        >>> r = asekit.reduce(plant, order=8)
        >>> r.model, r.hsv, r.bound
    """
    return Reduction(_core._reduce(model, order, tolerance, method, alpha))


def to_abcd(model):
    """(A, B, C, D) NumPy arrays of a StateSpace (a SecondOrderModel is converted first).
    Disturbance columns G, H are not included; use ``model.G``, ``model.H``.

    Example::

        >>> A, B, C, D = asekit.to_abcd(sys)
    """
    if isinstance(model, SecondOrderModel):
        model = model.to_state_space()
    return model.A, model.B, model.C, model.D


def to_scipy(model, *, disturbances=True):
    """The model as ``scipy.signal.StateSpace`` (continuous); with ``disturbances`` the inputs
    are [u, w] (B|G, D|H), else u only. SciPy is imported here, not by asekit.

    Example::

        >>> s = asekit.to_scipy(sys); w, h = scipy.signal.freqresp(s)
    """
    import scipy.signal
    if isinstance(model, SecondOrderModel):
        model = model.to_state_space()
    B, D = model.B, model.D
    if disturbances:
        B = _np.hstack([B, model.G])
        D = _np.hstack([D, model.H])
    return scipy.signal.StateSpace(model.A, B, model.C, D)


# ---- the tools' library calls: results as tables (core/result_table.hpp) ----------------------

class Tables:
    """Result of the tools' library calls (:func:`root_locus_file`, :func:`root_locus_study`,
    :func:`gust`, :func:`gust_study`, :func:`tune`, :func:`flutter`, :func:`campbell`,
    :func:`trim`, :func:`simulate`, :func:`beam_modes`): the same tables the tools write
    (docs/tools.md, "Result tables"); ``warnings`` where the tool prints warnings.

    ``tables`` maps a table name to a dict of equal-length columns (NumPy float arrays for
    numeric columns, NaN for a missing value; lists for text), so
    ``pandas.DataFrame(result.tables["branches"])`` is the table; ``units`` maps the same names
    to the unit of each column; ``metadata`` holds the inputs and notes; ``to_dict()`` is the
    main (first) table.
    """

    def __init__(self, data):
        self.tool = data["tool"]
        self.metadata = dict(data["metadata"])
        self.tables = dict(data["tables"])
        self.units = dict(data["units"])
        for k in ("success", "infeasible", "status", "warnings", "steps_accepted"):
            if k in data:
                setattr(self, k, data[k])

    def to_dict(self):
        """The main table: a dict of equal-length columns."""
        return next(iter(self.tables.values())) if self.tables else {}

    def __getitem__(self, name):
        return self.tables[name]

    def __repr__(self):
        return "<asekit.Tables of %s: %s>" % (self.tool, ", ".join(self.tables))


def root_locus_file(model, sweep, *, feedback="", at="", logarithmic=False, continuation=False,
                    track=0, threads=0, zeros=True):
    """The locus ``ase-rlocus MODEL --sweep SWEEP`` computes (kinds/root_locus_study.hpp).

    model: a plant file (any readable format) for a gain sweep ``gain=START:STEP:STOP``, or a
    model file (``kind: aeroelastic`` or ``rotor``) for an operating-point sweep such as
    ``V=100:5:200`` with the fixed values in ``at`` (``"altitude=3000"``). feedback: the loop as
    ``ase-rlocus --feedback`` takes it (``"acc2->force2"``). Returns :class:`Tables` with
    ``branches``, ``crossings`` and (gain loci) ``zeros``.

    Example::

        >>> r = asekit.root_locus_file("models/goland_wing/aeroelastic.yaml", "V=100:10:180")
        >>> r.tables["crossings"]["value"]
    """
    return Tables(_core._root_locus_file(str(model), sweep, bool(logarithmic), feedback, at,
                                         bool(continuation), int(track), int(threads),
                                         bool(zeros)))


def root_locus_study(path, *, threads=0):
    """A root-locus study file (``ase-rlocus --study FILE``): table ``cases``."""
    return Tables(_core._root_locus_study(str(path), int(threads)))


def gust(plant, *, at="", outputs="", gust_input="", exclude_states="", spectrum="vonkarman",
         scale_length=762.0, sigma=1.0, velocity=0.0, covariance=False, discrete=False,
         gradients="", u_ref=0.0, altitude=0.0):
    """What ``ase-gust PLANT`` computes (kinds/gust_run.hpp): continuous turbulence (table
    ``rms``: rms, abar, n0 per output) or, with ``discrete=True``, 1-cos gusts (tables ``cases``
    and ``peaks``). A model file is linearized at ``at`` first. velocity 0 takes the plant's
    operating-point V; notes (a turbulence speed other than V, a gust roll-off) are in
    ``metadata``."""
    return Tables(_core._gust_file(str(plant), at, outputs, gust_input, exclude_states, spectrum,
                                   float(scale_length), float(sigma), float(velocity),
                                   bool(covariance), bool(discrete), gradients, float(u_ref),
                                   float(altitude)))


def gust_study(path, *, threads=0):
    """A gust study file (``ase-gust --study FILE``, docs/gust.md): table ``cases``."""
    return Tables(_core._gust_study(str(path), int(threads)))


def tune(spec, *, base_dir=None):
    """Runs a tuning specification as ``ase-tune TUNE`` does (control/tuning_spec.hpp) and
    returns its report tables (plants, signals, poles, parameters, constraints) with
    ``success``, ``infeasible`` and ``status``; the files the specification names (closed loops,
    history) are written as by the tool.

    spec: a tuning file (YAML or JSON, docs/control.md "Tuning file"), or the same content as a
    dict; relative file names of a dict resolve against ``base_dir`` (default: the current
    directory) and its messages name ``<base_dir>/<tuning dict>``. Ctrl-C stops the optimizer
    (KeyboardInterrupt, no file written).

    Example::

        >>> spec = {"plants": [{"file": "plant.yaml"}], "measured": ["acc"],
        ...         "inputs": ["force"], "performance": {"acc": 1.0}, "effort": {"force": 0.1}}
        >>> r = asekit.tune(spec)
        >>> r.success, r.tables["parameters"]
    """
    import json as _json
    import os as _os
    if isinstance(spec, dict):
        base = _os.path.abspath(base_dir if base_dir is not None else _os.getcwd())
        try:
            text = _json.dumps(spec, indent=1, allow_nan=False)
        except (TypeError, ValueError) as e:
            raise InputError("tuning dict: %s" % e) from None
        return Tables(_core._tune_spec(_os.path.join(base, "<tuning dict>"), text))
    return Tables(_core._tune_spec(str(spec), ""))


def linearize(path, *, at="", azimuths=0, finite_differences=False, direct_deflection=False,
              open_loop=False):
    """The linear model ``ase-linearize PATH --at AT`` writes (kinds/model_linearization.hpp):
    a :class:`StateSpace` for an aeroelastic model file (the plant at the flight condition of
    ``at``, e.g. ``"V=137,altitude=3000"``), a :class:`PeriodicStateSpace` for a rotor model
    file (trimmed, sampled at ``azimuths`` stations). Warnings of the trim (airfoil tables left)
    are issued as Python warnings.

    Example::

        >>> plant = asekit.linearize("models/goland_wing/aeroelastic.yaml", at="V=120")
        >>> plant.operating_point["V"]
        120.0
    """
    import warnings as _warnings
    model, notes, _summary = _core._linearize_file(str(path), at, int(azimuths),
                                                   bool(finite_differences),
                                                   bool(direct_deflection), bool(open_loop))
    for n in notes:
        _warnings.warn(n)
    return model


# ---- aerodynamics: GAF tables, rational fits, flutter, doublet lattice ------------------------

class GafTable(_Result):
    """One Mach number of a GAF set (aero/gaf_table.hpp): ``mach``, ``k`` (reduced
    frequencies), ``qhh`` (k x modes x modes, complex), ``qhc`` (k x modes x controls),
    ``qhg`` (k x modes x gusts), ``mode_names``, ``control_names``, ``gust_names``,
    ``reference_length``, ``reference`` ("semichord": k = omega b / V, or "chord": k = omega
    c / 2V), ``semichord``, ``source``. ``to_dict()`` is the long table of Q_hh."""

    _fields = ("mach", "k", "qhh", "qhc", "qhg", "mode_names", "control_names", "gust_names",
               "reference_length", "reference", "semichord", "source")

    def to_dict(self):
        nk, n, _ = self.qhh.shape
        kk, i, j = (a.ravel() for a in _np.meshgrid(_np.arange(nk), _np.arange(n),
                                                    _np.arange(n), indexing="ij"))
        q = self.qhh[kk, i, j]
        return {"k": self.k[kk], "row": [self.mode_names[x] for x in i],
                "column": [self.mode_names[x] for x in j], "real": q.real, "imag": q.imag}


class RationalFit(_Result):
    """Result of :func:`fit_gaf` (aero/rational_fit.hpp):
    Q(p) ~ A0 + A1 p + A2 p^2 + D (pI - R)^-1 E p, p = s b / V.

    Fields: ``method`` ("roger" or "minstate"), ``mach``, ``semichord``, ``A0``, ``A1``,
    ``A2`` (modes x columns), ``lags``, ``lag_matrices`` (Roger: lags x modes x (modes +
    controls)), ``gust_lags``, ``gust_lag_matrices``, ``D``, ``R``, ``E`` (the lag
    realization, both methods), ``num_aero_states``, ``mode_names``, ``control_names``,
    ``gust_names``, ``report`` (weighted_error, max_normalized_error, rms_normalized_error,
    worst_element, elements: the per-element table of ``ase-fit --report``), ``table`` (the
    :class:`GafTable` fitted), ``optimization`` (None, or initial_error, final_error,
    evaluations, status of the lag optimization). ``to_dict()`` is the element table.
    """

    _fields = ("method", "mach", "semichord", "A0", "A1", "A2", "lags", "lag_matrices",
               "gust_lags", "gust_lag_matrices", "D", "R", "E", "num_aero_states",
               "mode_names", "control_names", "gust_names", "report", "table", "optimization")

    def __init__(self, data):
        super().__init__(data)
        self.table = GafTable(self.table)

    def evaluate(self, p):
        """Q at the complex nondimensional Laplace variable p (modes x columns)."""
        p = complex(p)
        n = self.R.shape[0]
        q = self.A0 + self.A1 * p + self.A2 * p * p
        if n:
            q = q + self.D @ _np.linalg.solve(p * _np.eye(n) - self.R, self.E) * p
        return q

    def at_k(self, k):
        """Q at reduced frequency k (p = i k)."""
        return self.evaluate(1j * float(k))

    def to_dict(self):
        return dict(self.report["elements"])


def read_gaf(path):
    """read_gaf(path) -> list of GafTable

    Reads a GAF source as ``ase-fit`` and ``ase-flutter`` do (aero/gaf_file.hpp: YAML data,
    strip theory, Nastran OUTPUT4 through a YAML wrapper), one :class:`GafTable` per Mach.

    Example::

        >>> t = asekit.read_gaf("models/typical_section/typical_section_gaf.yaml")[0]
        >>> t.k, t.qhh[0]
    """
    return [GafTable(t) for t in _core._read_gaf(str(path))]


def fit_gaf(source, *, method="roger", lags=4, lag_rule="roger", gust_lags=None,
            optimize_lags=False, lag_bounds=None, exact_at=None, use_a2=True,
            exact_at_zero=True, normalize=True, mach=None, output=None):
    """Rational function approximation of a GAF table (``ase-fit``, aero/fit_run.hpp):
    Roger's form (``method="roger"``) or Karpel's minimum state (``"minstate"``).

    lags: the number of lag roots placed by ``lag_rule`` ("roger": k_max/i, "karpel"), or the
    lag roots themselves (a list, > 0, in units of k). gust_lags: separate roots of the gust
    columns. optimize_lags: optimize the roots (NLopt BOBYQA) within ``lag_bounds`` = (lower,
    upper). The fit is exact at k = 0 unless ``exact_at_zero=False``; ``exact_at`` adds one
    tabulated k; ``use_a2=False`` drops the apparent-mass term; ``normalize`` weights elements by
    1/max|Q_ij|. mach: required when the source has several Mach numbers. output: also write the
    fit file (YAML) as ``ase-fit -o`` does. Raises InputError for bad options or sources.

    Example::

        >>> f = asekit.fit_gaf("models/typical_section/typical_section_gaf.yaml", lags=4)
        >>> f.report["weighted_error"], f.at_k(0.5)
    """
    if isinstance(lags, (int, _np.integer)):
        num, roots = int(lags), []
    else:
        num, roots = 4, [float(x) for x in lags]
    return RationalFit(_core._fit_gaf(
        str(source), method, num, roots, lag_rule,
        [] if gust_lags is None else [float(x) for x in gust_lags], bool(optimize_lags),
        [] if lag_bounds is None else [float(x) for x in lag_bounds],
        -1.0 if exact_at is None else float(exact_at), bool(use_a2), bool(exact_at_zero),
        bool(normalize), -1.0 if mach is None else float(mach),
        "" if output is None else str(output)))


def flutter(model, sweep, *, at="", method="pk", interpolation="", density=None):
    """Flutter sweep of an aeroelastic model file (``ase-flutter``, aeroelastic/flutter_run.hpp):
    p-k on the tabulated GAFs (``method="pk"``) or the eigenvalue sweep of the rational model
    (``"ss"``).

    sweep: ``"velocity=START:STEP:STOP"`` (m/s), ``density=...`` (kg/m^3) or ``altitude=...``
    (m, ISA); at: the fixed flight-condition values (``"altitude=3000"``, ``"V=150"``);
    interpolation (p-k): "spline" (default) or "linear"; density: as ``at="rho=..."``.
    Returns :class:`Tables` ``points`` (velocity, branch, freq_hz, freq_damped_hz, damping,
    real, imag) and ``crossings`` (flutter / divergence). Ctrl-C stops the sweep.

    Example::

        >>> r = asekit.flutter("models/goland_wing/aeroelastic.yaml", "velocity=60:5:200")
        >>> r.tables["crossings"]["value"]
    """
    return Tables(_core._flutter_file(str(model), sweep, at, method, interpolation,
                                      -1.0 if density is None else float(density)))


def dlm(deck, modes, *, mach=None, k=None, kernel="quartic", integrals="desmarais", threads=0,
        gust=True, output=None):
    """Generalized aerodynamic forces by the doublet-lattice method (``ase-dlm``,
    panel/dlm_gaf.hpp): Q(k, M) = Phi^T S D(k, M)^-1 (W1 + i k W2) Phi, k = omega REFC / (2V).

    deck: Nastran bulk data (CAERO1, PAERO1, SPLINE1/2, SET1, AESURF, AELIST, AERO, MKAERO1/2);
    modes: mode shapes (.f06, .pch or CSV). mach and k (lists, together) replace the deck's
    MKAERO pairs; kernel "quartic" or "parabolic"; integrals "desmarais" or "laschka";
    gust=False drops the gust column. output: also write the GAF file (YAML + CSV) as
    ``ase-dlm -o`` does. Returns a list of :class:`GafTable`, one per Mach. Ctrl-C stops it.

    Example::

        >>> g = asekit.dlm("wing.bdf", "wing.f06", mach=[0.0, 0.7], k=[0.001, 0.1, 0.5])
        >>> g[0].qhh.shape
    """
    return [GafTable(t) for t in _core._dlm_file(
        str(deck), str(modes), [] if mach is None else [float(x) for x in _np.atleast_1d(mach)],
        [] if k is None else [float(x) for x in _np.atleast_1d(k)], kernel, integrals,
        int(threads), bool(gust), "" if output is None else str(output))]


# ---- periodic and rotor models -------------------------------------------------------------------

class PeriodicResult(_Result):
    """Result of :func:`periodic`: ``model`` (what ``ase-periodic -o`` writes: the averaged
    :class:`StateSpace` with ``average``, else the MBC periodic model), ``modes`` (a
    :class:`Tables` with the mode table ``modes``: mode, freq_hz, damping, method,
    dominant_dofs, real, imag; None without average or floquet), ``warnings``."""

    _fields = ("model", "modes", "warnings")

    def to_dict(self):
        return self.modes.to_dict() if self.modes is not None else {}


def periodic(files, *, mbc=False, average=False, floquet=False, blades=0, steps=360):
    """Multi-blade coordinates, azimuth averaging and Floquet analysis (``ase-periodic``,
    periodic/periodic_run.hpp).

    files: a periodic model file or the OpenFAST .lin files of one operating point (a list).
    mbc: the multi-blade coordinate transformation (rotating signals need blade tags; blades 0
    = the largest blade index); average: the constant-coefficient approximation (in the MBC
    frame with mbc); floquet: Floquet analysis with ``steps`` azimuth steps. Returns a
    :class:`PeriodicResult`.

    Example::

        >>> r = asekit.periodic(["ws.1.lin", "ws.2.lin", "ws.3.lin"], mbc=True, average=True)
        >>> r.model, r.modes.tables["modes"]["freq_hz"]
    """
    if isinstance(files, (str, bytes)) or not hasattr(files, "__iter__"):
        files = [files]
    model, modes, warnings = _core._periodic_files([str(f) for f in files], bool(mbc),
                                                   bool(average), bool(floquet), int(blades),
                                                   int(steps))
    if modes is not None:
        modes = Tables(modes)
    return PeriodicResult({"model": model, "modes": modes, "warnings": list(warnings)})


def campbell(spec, *, blades=0, floquet=False, steps=360):
    """Campbell table (``ase-periodic --campbell SPEC``, docs/periodic.md): the modes of every
    operating point of the spec (MBC and averaged, optionally Floquet), tracked by MAC. Returns
    :class:`Tables` ``campbell`` (track, the parameter, method, freq_hz, damping, mac,
    low_confidence, dominant_dofs, real, imag).

    Example::

        >>> c = asekit.campbell("campbell.yaml")
        >>> c.tables["campbell"]["freq_hz"]
    """
    return Tables(_core._campbell_file(str(spec), int(blades), bool(floquet), int(steps)))


def trim(model, *, at=None, harmonics=2):
    """Trims a rotor model file (``ase-trim``, rotor/trim_report.hpp): the periodic orbit and the
    trim variables meeting the model's period-averaged targets. at: operating-point overrides
    as a dict (``{"rotor_speed": 30.0, "advance_ratio": 0.2}``); harmonics: of each
    displacement state. Returns the report :class:`Tables` with ``warnings`` (airfoil tables
    left). Raises NumericalError when the trim does not converge.

    Example::

        >>> r = asekit.trim("models/rotor_forward_flight/rotor.yaml")
        >>> r.tables
    """
    return Tables(_core._trim_file(str(model), at, int(harmonics)))


def simulate(model, time, *, output_step=0.0, inputs=None, at=None, from_trim=True):
    """Nonlinear time simulation of a rotor model file from its trim (``ase-simulate``,
    rotor/rotor_simulation.hpp). time: simulated time (s); output_step: output interval (0: 1/72
    revolution); inputs: steps from t = 0 added to the trim controls and disturbances, a dict
    (``{"theta0": 0.01}``); at: operating-point overrides (dict); from_trim=False starts from
    zero states and the file's controls. Returns :class:`Tables` ``history`` (time, the states,
    the outputs) with ``steps_accepted``.

    Example::

        >>> h = asekit.simulate("models/rotor_flap_hover/rotor.yaml", 2.0, inputs={"theta0": 0.01})
        >>> h.tables["history"]["time"]
    """
    return Tables(_core._simulate_file(str(model), float(time), float(output_step), inputs, at,
                                       bool(from_trim)))


def beam_modes(model, *, sweep="", rotor_speed=None, count=None, method="auto", export=None,
               threads=0):
    """Natural modes and fan plots of a structure (beam) model file (``ase-beam``,
    structure/structural_report.hpp): frequencies, mode types (flap, lag, torsion, axial,
    coupled) and participation; ``sweep="rotor_speed=0:2:50"`` (rad/s) gives the fan plot
    with modes tracked by MAC. rotor_speed overrides the file's; count: modes (default: the
    file's); method "auto", "dense" or "sparse"; export: also write the modal model. Returns
    :class:`Tables` ``modes`` with ``warnings``.

    Example::

        >>> r = asekit.beam_modes("models/uniform_blade/uniform_blade.yaml")
        >>> r.tables["modes"]["freq_hz"]
    """
    return Tables(_core._beam_file(str(model), sweep,
                                   None if rotor_speed is None else float(rotor_speed),
                                   None if count is None else int(count), method,
                                   "" if export is None else str(export), int(threads)))
