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
    :func:`gust`, :func:`gust_study`, :func:`tune`): the same tables ``ase-rlocus``,
    ``ase-gust`` and ``ase-tune`` write (docs/tools.md, "Result tables").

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
        for k in ("success", "infeasible", "status"):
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


def tune(path):
    """Runs a tuning file as ``ase-tune TUNE`` does (control/tuning_spec.hpp) and returns its
    report tables (plants, signals, poles, parameters, constraints) with ``success``,
    ``infeasible`` and ``status``; the files the tuning file names (closed loops, history) are
    written as by the tool."""
    return Tables(_core._tune_file(str(path)))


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
