# Type stubs of the factstudio package (python/factstudio/__init__.py), for editors.
from os import PathLike
from typing import Any, Mapping, Sequence

import numpy as np
import numpy.typing as npt

_Set = Mapping[str, str | float] | Sequence[str] | None
_Array = npt.NDArray[np.float64]

class SceneError(ValueError):
    file: str
    line: int
    column: int
    field: str
    message: str

def load(path: str | PathLike[str], set: _Set = ..., units: str = ...) -> Scene: ...
def loads(text: str, name: str = ..., set: _Set = ..., units: str = ...) -> Scene: ...

class Space:
    report: dict[str, Any]
    type: str | None
    dimension: int | None
    basis: _Array  # (k, 6)
    description: str | None

class _Screw:
    twist: _Array  # (6,)
    kind: str
    dtheta: float
    v: _Array | None  # (3,)
    c: _Array | None  # (3,)
    p: float | None
    reference_point: _Array
    rotation: _Array
    translation: _Array

class Leg:
    name: str
    model: str
    centre_line: _Array  # (N, 3)
    ground_wrench: _Array | None  # (6,)

class LargeMotion(_Screw):
    report: dict[str, Any]
    converged: bool
    load_reached: float
    limit_point: float | None
    stable: bool
    pose: _Array  # (4, 4)
    legs: list[Leg]
    finite_screw: dict[str, Any]

class Motion(_Screw):
    report: dict[str, Any]
    name: str
    source: str
    large: LargeMotion | None

class Analysis:
    report: dict[str, Any]
    stiffness: _Array  # (6, 6)
    freedom_space: Space
    constraint_space: Space
    afs: Space
    motions: list[Motion]
    units: dict[str, str]
    def motion(self, name: str) -> Motion: ...

class Actuator:
    name: str
    constraint: str
    chamber: int | None
    lo: float
    hi: float
    start: float
    unit: str

class Solution(_Screw):
    report: dict[str, Any]
    converged: bool
    kept: bool
    limit_point: float | None
    model: str
    scene_entry: str
    pose: _Array  # (4, 4), metres
    centre_lines: dict[str, _Array]  # (N, 3), metres

class Image(np.ndarray):
    def save(self, path: str | PathLike[str]) -> None: ...

class Scene:
    @property
    def name(self) -> str: ...
    @property
    def path(self) -> str: ...
    @property
    def views(self) -> list[str]: ...
    @property
    def constraints(self) -> list[str]: ...
    @property
    def units(self) -> dict[str, str]: ...
    @property
    def actuators(self) -> list[Actuator]: ...
    def analyze(self, model: str | None = ..., active_legs: str | None = ..., segments: int | None = ..., past_limit_points: str | None = ...) -> Analysis: ...
    def solve(self, pressures: Mapping[str, float | Sequence[float]] | None = ..., forces: Mapping[str, float] | None = ..., model: str = ...) -> Solution: ...
    def render(self, view: str | None = ..., size: str | tuple[int, int] | None = ..., spp: int = ..., noise: float | None = ..., threads: int = ...,
               seed: int = ..., renderer: str = ..., quiet: bool = ...) -> Image: ...
    def loads(self, twist: Sequence[float], model: str | None = ...) -> dict[str, Any]: ...
    def pressures_for(self, twist: Sequence[float], max_pressure: float | None = ..., model: str | None = ...) -> dict[str, Any]: ...
    def points_twist(self, before: Sequence[Sequence[float]], after: Sequence[Sequence[float]]) -> dict[str, Any]: ...
    def workspace(self, actuate: Sequence[str] | str | None = ..., samples: int | None = ..., grid: int | None = ..., corners: bool = ...,
                  point: Sequence[float] | None = ..., alpha: float | None = ..., model: str | None = ..., threads: int = ..., quiet: bool = ...) -> Workspace: ...
    def export_gltf(self, path: str | PathLike[str], view: str | None = ...) -> None: ...
    def model_description(self) -> dict[str, Any]: ...

class Tolerance:
    report: dict[str, Any]
    quantities: list[str]
    records: list[dict[str, Any]]

def tolerance(path: str | PathLike[str], tolerances: Sequence[str] | str, samples: int = ..., seed: int = ..., distribution: str = ..., threads: int = ...,
              set: _Set = ..., model: str | None = ..., active_legs: str | None = ..., segments: int | None = ..., past_limit_points: str | None = ...,
              quiet: bool = ...) -> Tolerance: ...

def sweep(path: str | PathLike[str], set: _Set, random: int = ..., seed: int = ..., threads: int = ..., model: str | None = ...,
          active_legs: str | None = ..., segments: int | None = ..., past_limit_points: str | None = ..., quiet: bool = ...) -> list[dict[str, Any]]: ...

class Workspace:
    summary: dict[str, Any]
    records: list[dict[str, Any]]

class Fit:
    report: dict[str, Any]
    values: dict[str, float]
    scene_text: str

def fit(path: str | PathLike[str], free: Sequence[str] | str, measured: Sequence[str] | str, noise: float | None = ..., threads: int = ...,
        set: _Set = ..., model: str | None = ..., active_legs: str | None = ..., segments: int | None = ..., past_limit_points: str | None = ...,
        quiet: bool = ...) -> Fit: ...

class Robot:
    def __init__(self, name: str, length: str = ..., force: str = ..., pressure: str | None = ..., model: str | None = ...) -> None: ...
    def material(self, name: str, **props: Any) -> Robot: ...
    def leg(self, name: str, start: Sequence[float], end: Sequence[float], kind: str = ..., **props: Any) -> Robot: ...
    def stage(self, **props: Any) -> Robot: ...
    def calibration(self, name: str, points: Sequence[Mapping[str, Any]], **props: Any) -> Robot: ...
    def actuate(self, name: str, constraint: str, **props: Any) -> Robot: ...
    def text(self) -> str: ...
    def scene(self, set: _Set = ..., units: str = ...) -> Scene: ...
