# Type stubs of the gwsweep package (the compiled _gwsweep module and the Python wrappers).
# docs/python.md documents every function; the docstrings say the same at the prompt.

import os
from typing import Callable, Literal, Mapping, Sequence, TypedDict, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

_Path = Union[str, os.PathLike[str]]
_Array = npt.ArrayLike
_Model = Literal["frictionless", "pcwf", "sfc"]
_Space = Literal["6d", "slice", "projection"]
_Coordinate = Literal["fx", "fy", "fz", "tx", "ty", "tz"]
# {name: wrenches (n, 6)} or {name: (kind, wrenches)}; each set adds the keys q_w_worst_<name>,
# resisted_fraction_<name> and tws_scale_<name> (q_w_worst_linf_<name>, ... with norm="linf")
# to the result, which the TypedDicts below cannot name.
_DisturbanceSets = Mapping[str, Union[_Array, tuple[Literal["list", "polytope"], _Array]]]

class InputError(ValueError):
    """Bad data in an input file; the message is the one `gwsweep` prints."""

class GraspResult(TypedDict):
    force_closure: bool
    q_eps: float
    q_eps_signed: float
    n_facets: int
    q_w: npt.NDArray[np.float64]

class GraspResultLinf(TypedDict):
    """evaluate(..., norm="linf"): eval --norm linf's names; no signed Q_eps, no facet count."""
    force_closure: bool
    q_eps_linf: float
    q_w_linf: npt.NDArray[np.float64]

class BatchResultLinf(TypedDict):
    force_closure: npt.NDArray[np.bool_]
    q_eps_linf: npt.NDArray[np.float64]
    q_w_linf: npt.NDArray[np.float64]

class BatchResult(TypedDict):
    force_closure: npt.NDArray[np.bool_]
    q_eps: npt.NDArray[np.float64]
    q_eps_signed: npt.NDArray[np.float64]
    n_facets: npt.NDArray[np.int64]
    q_w: npt.NDArray[np.float64]

class ObjectInfo(TypedDict):
    name: str
    surface: Literal["sphere", "mesh"]
    mass_g: float
    center_of_mass: npt.NDArray[np.float64]
    torque_reference: npt.NDArray[np.float64]
    torque_scale: float
    sites: dict[str, npt.NDArray[np.float64]]
    disturbances: dict[str, npt.NDArray[np.float64]]

class Projection(TypedDict):
    points: npt.NDArray[np.float64]
    normals: npt.NDArray[np.float64]
    marker_distance: npt.NDArray[np.float64]

class RunResult(TypedDict):
    out: str
    samples_written: int
    total_samples: int
    resumed_from: int
    already_complete: bool

@overload
def evaluate(
    points: _Array,
    normals: _Array,
    *,
    mu: _Array = 0.5,
    torque_scale: float,
    ref: _Array | None = None,
    model: _Model | None = None,
    edges: int | None = None,
    torsion_length: float | None = None,
    sampling: Literal["parametric", "graspit"] | None = None,
    space: _Space | None = None,
    free: str | Sequence[_Coordinate] | None = None,
    slice_at: _Array | None = None,
    disturbances: _Array | None = None,
    disturbance_sets: _DisturbanceSets | None = None,
    count_facets: bool | None = None,
    norm: Literal["l1"] | None = None,
    normalize: bool = True,
) -> GraspResult: ...
@overload
def evaluate(
    points: _Array,
    normals: _Array,
    *,
    mu: _Array = 0.5,
    torque_scale: float,
    ref: _Array | None = None,
    model: _Model | None = None,
    edges: int | None = None,
    torsion_length: float | None = None,
    sampling: Literal["parametric", "graspit"] | None = None,
    space: _Space | None = None,
    free: str | Sequence[_Coordinate] | None = None,
    slice_at: _Array | None = None,
    disturbances: _Array | None = None,
    disturbance_sets: _DisturbanceSets | None = None,
    norm: Literal["linf"],
    normalize: bool = True,
) -> GraspResultLinf: ...
@overload
def evaluate_batch(
    points: _Array,
    normals: _Array,
    *,
    mu: _Array = 0.5,
    torque_scale: float,
    ref: _Array | None = None,
    model: _Model | None = None,
    edges: int | None = None,
    torsion_length: float | None = None,
    sampling: Literal["parametric", "graspit"] | None = None,
    space: _Space | None = None,
    free: str | Sequence[_Coordinate] | None = None,
    slice_at: _Array | None = None,
    disturbances: _Array | None = None,
    disturbance_sets: _DisturbanceSets | None = None,
    count_facets: bool | None = None,
    norm: Literal["l1"] | None = None,
    normalize: bool = True,
    threads: int = 0,
) -> BatchResult: ...
@overload
def evaluate_batch(
    points: _Array,
    normals: _Array,
    *,
    mu: _Array = 0.5,
    torque_scale: float,
    ref: _Array | None = None,
    model: _Model | None = None,
    edges: int | None = None,
    torsion_length: float | None = None,
    sampling: Literal["parametric", "graspit"] | None = None,
    space: _Space | None = None,
    free: str | Sequence[_Coordinate] | None = None,
    slice_at: _Array | None = None,
    disturbances: _Array | None = None,
    disturbance_sets: _DisturbanceSets | None = None,
    norm: Literal["linf"],
    normalize: bool = True,
    threads: int = 0,
) -> BatchResultLinf: ...
def load_object(path: _Path) -> ObjectInfo: ...
def project_markers(object_file: _Path, markers: _Array) -> Projection: ...
@overload
def read_results(path: _Path, as_frame: Literal[False] = False) -> dict[str, np.ndarray]: ...
@overload
def read_results(path: _Path, as_frame: Literal[True]) -> "pandas.DataFrame": ...  # type: ignore[name-defined]
def run_study(
    study: _Path,
    out: _Path,
    progress: bool | Callable[[int, int], object] = False,
    threads: int = 0,
    resume: bool = False,
    row_group_rows: int = 16384,
) -> RunResult: ...
