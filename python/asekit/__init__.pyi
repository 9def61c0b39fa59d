# Type stub of the asekit package (hand-written; keep in step with python/src/*.cpp and
# python/asekit/__init__.py).
from os import PathLike
from typing import Any, Mapping, Sequence, Union

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]
ComplexArray = npt.NDArray[np.complex128]
Path = Union[str, PathLike[str]]
SignalSpec = Union[str, "Signal", Mapping[str, Any]]
Selection = Union[str, Sequence[str], None]
OperatingPointSpec = Mapping[str, Union[float, tuple[float, str], str]]

class Error(Exception): ...
class InputError(Error, ValueError): ...
class NumericalError(Error, ArithmeticError): ...

class Signal:
    name: str
    unit: str
    description: str
    frame: str
    blade: int
    derivative_order: int
    kind: str
    def __init__(self, name: str, unit: str = ..., description: str = ..., frame: str = ...,
                 blade: int = ..., derivative_order: int = ..., kind: str = ...) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...

class StateSpace:
    def __init__(self, A: ArrayLike, B: ArrayLike | None = ..., C: ArrayLike | None = ...,
                 D: ArrayLike | None = ..., *, G: ArrayLike | None = ...,
                 H: ArrayLike | None = ..., states: Sequence[SignalSpec] | None = ...,
                 inputs: Sequence[SignalSpec] | None = ...,
                 disturbances: Sequence[SignalSpec] | None = ...,
                 outputs: Sequence[SignalSpec] | None = ...,
                 operating_point: OperatingPointSpec | None = ...) -> None: ...
    @property
    def A(self) -> FloatArray: ...
    @property
    def B(self) -> FloatArray: ...
    @property
    def G(self) -> FloatArray: ...
    @property
    def C(self) -> FloatArray: ...
    @property
    def D(self) -> FloatArray: ...
    @property
    def H(self) -> FloatArray: ...
    @property
    def num_states(self) -> int: ...
    @property
    def num_inputs(self) -> int: ...
    @property
    def num_disturbances(self) -> int: ...
    @property
    def num_outputs(self) -> int: ...
    states: list[Signal]
    inputs: list[Signal]
    disturbances: list[Signal]
    outputs: list[Signal]
    operating_point: dict[str, float]
    @property
    def state_names(self) -> list[str]: ...
    @property
    def input_names(self) -> list[str]: ...
    @property
    def disturbance_names(self) -> list[str]: ...
    @property
    def output_names(self) -> list[str]: ...
    @property
    def operating_point_units(self) -> dict[str, str]: ...
    @property
    def info(self) -> dict[str, str]: ...
    def frequency_response(self, omega: float) -> ComplexArray: ...
    def identical(self, other: StateSpace) -> bool: ...
    def save(self, path: Path) -> None: ...

class SecondOrderModel:
    def __init__(self, M: ArrayLike, K: ArrayLike, *, Cd: ArrayLike | None = ...,
                 F: ArrayLike | None = ..., Fw: ArrayLike | None = ...,
                 Cq: ArrayLike | None = ..., Cv: ArrayLike | None = ...,
                 Ca: ArrayLike | None = ..., Du: ArrayLike | None = ...,
                 Dw: ArrayLike | None = ..., dofs: Sequence[SignalSpec] | None = ...,
                 inputs: Sequence[SignalSpec] | None = ...,
                 disturbances: Sequence[SignalSpec] | None = ...,
                 outputs: Sequence[SignalSpec] | None = ...,
                 first_order: Sequence[bool] | None = ...,
                 operating_point: OperatingPointSpec | None = ...) -> None: ...
    M: FloatArray
    Cd: FloatArray
    K: FloatArray
    F: FloatArray
    Fw: FloatArray
    Cq: FloatArray
    Cv: FloatArray
    Ca: FloatArray
    Du: FloatArray
    Dw: FloatArray
    num_dofs: int
    dofs: list[Signal]
    inputs: list[Signal]
    disturbances: list[Signal]
    outputs: list[Signal]
    first_order: list[bool]
    operating_point: dict[str, float]
    operating_point_units: dict[str, str]
    info: dict[str, str]
    def to_state_space(self) -> StateSpace: ...
    def save(self, path: Path) -> None: ...

class PeriodicStateSpace:
    def __init__(self, samples: Sequence[StateSpace], azimuths: ArrayLike,
                 rotor_speed: float) -> None: ...
    samples: list[StateSpace]
    azimuths: FloatArray
    rotor_speed: float
    period: float
    num_samples: int
    def identical(self, other: PeriodicStateSpace) -> bool: ...
    def save(self, path: Path) -> None: ...

Model = Union[StateSpace, SecondOrderModel, PeriodicStateSpace]

def set_progress(on: bool | None) -> None: ...
def load(path: Path | Sequence[Path]) -> Model: ...
def load_state_space(path: Path) -> StateSpace: ...
def save(model: Model, path: Path) -> None: ...
def formats() -> list[dict[str, Any]]: ...

class _Result:
    def fields(self) -> dict[str, Any]: ...
    def to_dict(self) -> dict[str, Any]: ...

class Modes(_Result):
    eigenvalues: ComplexArray
    frequency_hz: FloatArray
    damped_frequency_hz: FloatArray
    damping: FloatArray
    participation: FloatArray
    dominant: list[list[tuple[str, float]]]
    dominant_states: list[str]
    state_names: list[str]
    right_vectors: ComplexArray | None
    def __len__(self) -> int: ...

class FrequencyResponse(_Result):
    omega: FloatArray
    freq_hz: FloatArray
    response: ComplexArray
    magnitude: FloatArray
    magnitude_db: FloatArray
    phase: FloatArray
    phase_deg: FloatArray
    input_names: list[str]
    output_names: list[str]

class GustResult(_Result):
    output_names: list[str]
    output_units: list[str]
    rms: FloatArray
    abar: FloatArray
    n0: FloatArray
    rate_rms: FloatArray
    method: str
    covariance: FloatArray
    correlation: FloatArray
    rms_lyapunov: FloatArray | None
    rms_frequency: FloatArray | None
    rms_relative_difference: FloatArray
    evaluations: int
    error_estimate: float
    converged: bool
    turbulence: dict[str, Any]
    filter: dict[str, Any] | None
    gust_input: str
    warnings: list[str]
    lyapunov: dict[str, Any] | None
    frequency: dict[str, Any] | None

class LqrResult(_Result):
    K: FloatArray
    X: FloatArray
    closed_loop_eigenvalues: ComplexArray
    rcond: float
    residual: float

class RootLocus(_Result):
    gains: FloatArray
    refined: FloatArray
    eigenvalues: ComplexArray
    crossings: dict[str, FloatArray]
    evaluations: int
    outputs: list[str]
    inputs: list[str]
    K: FloatArray
    def crossings_dict(self) -> dict[str, FloatArray]: ...

class Reduction(_Result):
    model: StateSpace
    method: str
    hsv: FloatArray
    num_unstable: int
    alpha: float
    bound: float

def modes(model: StateSpace | ArrayLike, *, max_dominant: int = ...,
          dominant_fraction: float = ..., eigenvectors: bool = ...) -> Modes: ...
def freqresp(model: StateSpace, omega: ArrayLike, *, inputs: Selection = ...,
             outputs: Selection = ...) -> FrequencyResponse: ...
def gust_rms(model: StateSpace, *, velocity: float | None = ..., spectrum: str = ...,
             scale_length: float = ..., sigma: float = ..., outputs: Selection = ...,
             gust_input: str = ..., exclude_states: Selection = ..., method: str = ...,
             vk_order: int = ..., rtol: float = ..., stability_margin: float = ...) -> GustResult: ...
def lqr(A: StateSpace | ArrayLike, B: ArrayLike | None = ..., Q: ArrayLike | None = ...,
        R: ArrayLike | None = ...) -> LqrResult: ...
def root_locus(model: StateSpace, gains: ArrayLike, *, outputs: str | Sequence[str] | None = ...,
               inputs: str | Sequence[str] | None = ..., K: ArrayLike | None = ...,
               threads: int = ...) -> RootLocus: ...
def reduce(model: StateSpace, *, order: int | None = ..., tolerance: float | None = ...,
           method: str = ..., alpha: float | None = ...) -> Reduction: ...
def to_abcd(model: StateSpace | SecondOrderModel) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]: ...
def to_scipy(model: StateSpace | SecondOrderModel, *, disturbances: bool = ...) -> Any: ...

# ---- the tools' library calls (tables of core/result_table.hpp) ----------------------------

Column = Union[FloatArray, list[Any]]

class Tables:
    tool: str
    metadata: dict[str, str]
    tables: dict[str, dict[str, Column]]
    units: dict[str, dict[str, str]]
    success: bool          # tune
    infeasible: bool       # tune
    status: str            # tune
    warnings: list[str]    # trim, beam_modes
    steps_accepted: int    # simulate
    def to_dict(self) -> dict[str, Column]: ...
    def __getitem__(self, name: str) -> dict[str, Column]: ...

def root_locus_file(model: Path, sweep: str, *, feedback: str = ..., at: str = ...,
                    logarithmic: bool = ..., continuation: bool = ..., track: int = ...,
                    threads: int = ..., zeros: bool = ...) -> Tables: ...
def root_locus_study(path: Path, *, threads: int = ...) -> Tables: ...
def gust(plant: Path, *, at: str = ..., outputs: str = ..., gust_input: str = ...,
         exclude_states: str = ..., spectrum: str = ..., scale_length: float = ...,
         sigma: float = ..., velocity: float = ..., covariance: bool = ..., discrete: bool = ...,
         gradients: str = ..., u_ref: float = ..., altitude: float = ...) -> Tables: ...
def gust_study(path: Path, *, threads: int = ...) -> Tables: ...
def tune(spec: Path | Mapping[str, Any], *, base_dir: Path | None = ...) -> Tables: ...
def linearize(path: Path, *, at: str = ..., azimuths: int = ..., finite_differences: bool = ...,
              direct_deflection: bool = ..., open_loop: bool = ...) -> StateSpace | PeriodicStateSpace: ...

class GafTable(_Result):
    mach: float
    k: FloatArray
    qhh: ComplexArray       # k x modes x modes
    qhc: ComplexArray       # k x modes x controls
    qhg: ComplexArray       # k x modes x gusts
    mode_names: list[str]
    control_names: list[str]
    gust_names: list[str]
    reference_length: float
    reference: str
    semichord: float
    source: str

class RationalFit(_Result):
    method: str
    mach: float
    semichord: float
    A0: FloatArray
    A1: FloatArray
    A2: FloatArray
    lags: FloatArray
    lag_matrices: FloatArray
    gust_lags: FloatArray
    gust_lag_matrices: FloatArray
    D: FloatArray
    R: FloatArray
    E: FloatArray
    num_aero_states: int
    mode_names: list[str]
    control_names: list[str]
    gust_names: list[str]
    report: dict[str, Any]
    table: GafTable
    optimization: dict[str, Any] | None
    def evaluate(self, p: complex) -> ComplexArray: ...
    def at_k(self, k: float) -> ComplexArray: ...

class PeriodicResult(_Result):
    model: Model
    modes: Tables | None
    warnings: list[str]

def read_gaf(path: Path) -> list[GafTable]: ...
def fit_gaf(source: Path, *, method: str = ..., lags: int | Sequence[float] = ...,
            lag_rule: str = ..., gust_lags: Sequence[float] | None = ...,
            optimize_lags: bool = ..., lag_bounds: tuple[float, float] | None = ...,
            exact_at: float | None = ..., use_a2: bool = ..., exact_at_zero: bool = ...,
            normalize: bool = ..., mach: float | None = ...,
            output: Path | None = ...) -> RationalFit: ...
def flutter(model: Path, sweep: str, *, at: str = ..., method: str = ...,
            interpolation: str = ..., density: float | None = ...) -> Tables: ...
def dlm(deck: Path, modes: Path, *, mach: ArrayLike | None = ..., k: ArrayLike | None = ...,
        kernel: str = ..., integrals: str = ..., threads: int = ..., gust: bool = ...,
        output: Path | None = ...) -> list[GafTable]: ...
def periodic(files: Path | Sequence[Path], *, mbc: bool = ..., average: bool = ...,
             floquet: bool = ..., blades: int = ..., steps: int = ...) -> PeriodicResult: ...
def campbell(spec: Path, *, blades: int = ..., floquet: bool = ..., steps: int = ...) -> Tables: ...
def trim(model: Path, *, at: Mapping[str, float] | None = ..., harmonics: int = ...) -> Tables: ...
def simulate(model: Path, time: float, *, output_step: float = ...,
             inputs: Mapping[str, float] | None = ..., at: Mapping[str, float] | None = ...,
             from_trim: bool = ...) -> Tables: ...
def beam_modes(model: Path, *, sweep: str = ..., rotor_speed: float | None = ...,
               count: int | None = ..., method: str = ..., export: Path | None = ...,
               threads: int = ...) -> Tables: ...
