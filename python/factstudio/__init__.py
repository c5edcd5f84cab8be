"""FACT Studio in Python: soft parallel robots whose legs are active constraints.

    import factstudio
    robot = factstudio.load("scenes/fig10-tca-robot.yaml")
    result = robot.analyze(model="large")
    result.stiffness            # 6x6 numpy array, K_TW in the scene's units
    result.motion("leg1 at 9.3 psi").large.legs[0].centre_line   # (25, 3) array

Units, the one rule: every number given to a Scene or returned by it is in the units it was
loaded with: the scene's own (the default), those its `units:` line declares and the command
line reports in, or SI (m, N, Pa) with load(..., units="si"); scene.units names them. Angles
are radians. The studies that take a file (tolerance, sweep, fit) speak its own units, as
their commands do. The results are the
command line's reports: each result's `.report` is the dict `factstudio analyze --json`
prints for the same scene and options, and every array is built from it.

Errors: a mistake in a scene raises SceneError (a ValueError) with `file`, `line`, `column`
and `field`, and the message the command line prints; a bad argument raises TypeError or
ValueError naming it. The computation runs with the GIL released; results are the same
on any number of threads.
"""
import json as _json
import math as _math
import numbers as _numbers

import os as _os

import numpy as _np

# The ray tracer and mesh importer are modules the core loads when first needed: beside the
# package in the build tree (build/lib/factstudio), or under the prefix it was installed in
# (<prefix>/lib/factstudio, from lib/python3/dist-packages or lib/python3.X/site-packages).
if not _os.environ.get("FACTSTUDIO_MODULE_DIR"):
    for _rel in ("../../lib/factstudio", "../../factstudio", "../../../factstudio"):
        _dir = _os.path.normpath(_os.path.join(_os.path.dirname(__file__), _rel))
        if _os.path.isfile(_os.path.join(_dir, "libfactstudio_assimp.so")):
            _os.environ["FACTSTUDIO_MODULE_DIR"] = _dir
            break

from . import _core
from ._core import SceneError

__all__ = ["Robot", "load", "loads", "tolerance", "Tolerance", "sweep", "fit", "Fit", "Workspace", "Scene", "SceneError", "Analysis", "Space", "Motion", "LargeMotion", "Leg", "Actuator", "Solution", "Image"]


def _sets(set_):
    """`set=` as the command line's --set values: a dict {PATH: VALUE} or a list of 'PATH=VALUE'."""
    if set_ is None:
        return []
    if isinstance(set_, dict):
        out = []
        for k, v in set_.items():
            if not isinstance(k, str):
                raise TypeError(f"set: a path is a string, such as 'constraints[0].diameter', not {type(k).__name__}")
            if isinstance(v, bool) or not isinstance(v, (str, _numbers.Real)):
                raise TypeError(f"set[{k!r}]: a value is a string ('70 kPa') or a number, not {type(v).__name__}")
            out.append(f"{k}={v}")
        return out
    if isinstance(set_, (list, tuple)):
        for s in set_:
            if not isinstance(s, str):
                raise TypeError(f"set: each entry is a 'PATH=VALUE' string, not {type(s).__name__}")
        return list(set_)
    raise TypeError(f"set: expected a dict {{PATH: VALUE}} or a list of 'PATH=VALUE' strings, not {type(set_).__name__}")


def _str(name, value, allow_none=True):
    if value is None and allow_none:
        return ""
    if not isinstance(value, str):
        raise TypeError(f"{name}: expected a string, not {type(value).__name__}")
    return value


def _si(units):
    if units not in ("scene", "si"):
        raise ValueError(f"units: expected 'scene' (the scene's own) or 'si', not {units!r}")
    return units == "si"


def load(path, set=None, units="scene"):
    """Reads the scene file at `path` as `factstudio analyze PATH` does; `set` replaces values
    before it is read, as --set does: {"constraints[0].diameter": 0.6} or ["materials.x.E=70 kPa"]
    (in the file's units). `units`: 'scene' (its own) or 'si', for every number the Scene
    takes and returns."""
    import os
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path: expected a file name, not {type(path).__name__}")
    return Scene(_core.load(os.fspath(path), _sets(set), _si(units)))


def loads(text, name="<string>", set=None, units="scene"):
    """A scene from YAML text; `name` stands for its file in error messages, and meshes are
    found relative to the current directory. `units` as load()'s."""
    return Scene(_core.loads(_str("text", text, False), _str("name", name, False), _sets(set), _si(units)))


def _twist(t):
    a = _np.asarray(t, dtype=float) if not isinstance(t, (str, bytes)) else None
    if a is None or a.shape != (6,) or not _np.all(_np.isfinite(a)):
        raise ValueError(f"twist: expected six finite numbers [w1, w2, w3, v1, v2, v3], not {t!r}")
    return a.tolist()


def _points(p, name):
    a = _np.asarray(p, dtype=float) if not isinstance(p, (str, bytes)) else None
    if a is None or a.shape != (3, 3) or not _np.all(_np.isfinite(a)):
        raise ValueError(f"{name}: expected three points, a 3x3 array of finite numbers, not {p!r}")
    return a.tolist()


def _array(x, shape=None):
    a = _np.asarray(x, dtype=float)
    if shape is not None:
        a = a.reshape(shape)
    return a


def _vec(x):
    return None if x is None else _array(x, (3,))


def _pitch(p):
    if p is None:
        return None
    return _math.inf if p == "infinite" else float(p)


class Space:
    """A freedom, constraint or actuation space: its `type` (the paper's name), dimension and
    basis, one twist or wrench a row, [rotation; translation] or [force; moment]."""

    def __init__(self, report, dimension_key):
        self.report = report
        self.type = report.get("type")
        self.dimension = report.get(dimension_key)
        self.basis = _array(report["basis"]).reshape(-1, 6)
        self.description = report.get("description")

    def __repr__(self):
        return f"Space(type={self.type!r}, dimension={self.dimension})"


class _Screw:
    """Eq. (17)'s decomposition of a twist: kind, dtheta (rad), axis direction v, axis point c,
    pitch p (inf for a translation), and at the reference point X'Y'Z' its rotation and
    translation."""

    def _screw(self, j):
        self.twist = _array(j["twist"], (6,))
        self.kind = j["kind"]
        self.dtheta = float(j["dtheta"])
        self.v = _vec(j.get("v"))
        self.c = _vec(j.get("c"))
        self.p = _pitch(j.get("p"))
        at = j["at_reference"]
        self.reference_point = _vec(at["point"])
        self.rotation = _vec(at["rotation"])
        self.translation = _vec(at["translation"])


class Leg:
    """One leg as the large model solved it: its centre line (N, 3) from ground to stage, and
    the wrench the ground exerts on it [force; moment] (None for an ideal actuator)."""

    def __init__(self, j):
        self.name = j["name"]
        self.model = j["model"]
        self.centre_line = _array(j["centre_line"]).reshape(-1, 3)
        g = j.get("ground_reaction")
        self.ground_wrench = None if g is None else _array(g, (6,))

    def __repr__(self):
        return f"Leg({self.name!r}, {len(self.centre_line)} nodes)"


def _pose(rotation_vector, translation):
    """The 4x4 rigid transform of a rotation vector (rad) and a translation."""
    w = _np.asarray(rotation_vector, dtype=float)
    th = float(_np.linalg.norm(w))
    R = _np.eye(3)
    if th > 0:
        k = w / th
        K = _np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        R = _np.eye(3) + _math.sin(th) * K + (1 - _math.cos(th)) * (K @ K)
    X = _np.eye(4)
    X[:3, :3] = R
    X[:3, 3] = translation
    return X


class LargeMotion(_Screw):
    """The large-deflection solution of a motion: whether it converged, the stage pose (4x4,
    from rest), each leg, and the motion read by the paper's three-point script (the screw
    fields); `finite_screw` is the exact screw of the pose."""

    def __init__(self, j):
        self.report = j
        self.converged = bool(j["converged"])
        self.load_reached = float(j["load_reached"])
        self.limit_point = j.get("limit_point")
        self.stable = bool(j["stability"]["stable"])
        self.pose = _pose(j["pose"]["rotation_vector"], j["pose"]["translation"])
        self.legs = [Leg(l) for l in j["legs"]]
        self._screw(j["three_point"])
        self.finite_screw = j["finite_screw"]

    def __repr__(self):
        return f"LargeMotion(converged={self.converged}, dtheta={self.dtheta:.6g})"


class Motion(_Screw):
    """One motion of the scene as `analyze` reports it (the linear model's twist, or a
    measurement's), with `large` the large-deflection solution when that model was asked for."""

    def __init__(self, j):
        self.report = j
        self.name = j["name"]
        self.source = j["source"]
        self._screw(j)
        self.large = LargeMotion(j["large"]) if isinstance(j.get("large"), dict) else None

    def __repr__(self):
        return f"Motion({self.name!r}, {self.kind}, dtheta={self.dtheta:.6g})"


class Analysis:
    """The FACT analysis of a scene: `stiffness` (K_TW, 6x6, W = K T), the freedom space (PFS),
    the constraint space, the actuation space (AFS) and every motion. `report` is the whole
    of `factstudio analyze --json`."""

    def __init__(self, report):
        self.report = report
        self.stiffness = _array(report["stiffness"]["K_TW"], (6, 6))
        self.freedom_space = Space(report["freedom_space"], "dof")
        self.constraint_space = Space(report["constraint_space"], "dimension")
        self.afs = Space(report["afs"], "dimension")
        self.motions = [Motion(m) for m in report["motions"]]
        self.units = report["units"]

    def motion(self, name):
        """The motion named `name` (KeyError listing the names when there is none)."""
        for m in self.motions:
            if m.name == name:
                return m
        raise KeyError(f"no motion {name!r}; the motions: {', '.join(m.name for m in self.motions)}")

    def __repr__(self):
        return f"Analysis(PFS {self.freedom_space.type!r}, AFS {self.afs.type!r}, {len(self.motions)} motions)"


class Actuator:
    """A slider of the live robot: a TCA chamber's pressure or a wire actuator's force, its
    range and its start (the operating point, else 0), in the scene's units."""

    def __init__(self, j):
        self.name, self.constraint, self.chamber = j["name"], j["constraint"], j["chamber"]
        self.lo, self.hi, self.start, self.unit = j["lo"], j["hi"], j["start"], j["unit"]

    def __repr__(self):
        return f"Actuator({self.name!r}, {self.lo:g} to {self.hi:g} {self.unit})"


class Solution(_Screw):
    """The robot at chosen pressures and forces (Scene.solve): converged or stopped at a limit
    point (then `kept`: the last equilibrium reached stands), the stage pose (4x4, from rest,
    in metres, as the glTF figures are), each leg's centre line (N, 3, metres), and the motion
    read by the three-point script (screw fields, scene units), as analyze reports a
    `pressures:` entry."""

    def __init__(self, j):
        self.report = j
        self.converged = bool(j["converged"])
        self.kept = bool(j["kept"])
        self.limit_point = j.get("limit_point")
        self.model = j.get("model")
        self.scene_entry = j.get("scene_entry", "")
        st = j["stage"]
        self.pose = _np.eye(4)
        self.pose[:3, :3] = _array(st["rotation"], (3, 3))
        self.pose[:3, 3] = st["translation"]
        self.centre_lines = {l["name"]: _array(l["centre_line"]).reshape(-1, 8)[:, 1:4] for l in j.get("legs", [])}
        if j.get("motion"):
            self._screw(j["motion"])

    def __repr__(self):
        return f"Solution(converged={self.converged}, model={self.model!r})"


class Image(_np.ndarray):
    """An (H, W, 3) uint8 sRGB picture; `save(path)` writes it as a PNG file, as the command
    line writes one: whole or not at all, and never through a link."""

    def save(self, path):
        import os
        path = os.fspath(path)
        if not path.endswith(".png"):
            raise ValueError(f"{path}: an image is saved as a .png file")
        _core._write_png(_np.ascontiguousarray(self, dtype=_np.uint8), path)


class Workspace:
    """A workspace (Scene.workspace): `summary`, the dict `factstudio workspace` writes as
    workspace.json (ranges, hull and alpha-shape volumes, the worst-conditioned place), and
    `records`, one dict a sample as its JSON lines hold them."""

    def __init__(self, summary, records):
        self.summary = summary
        self.records = records

    def __repr__(self):
        return f"Workspace({len(self.records)} samples)"


_MODELS = ("linear", "large")


class Scene:
    """A scene: a robot, its actuation and its views, read from a file (load) or text (loads)."""

    def __init__(self, core):
        self._core = core

    name = property(lambda self: self._core.name, doc="The scene's name.")
    path = property(lambda self: self._core.path, doc="The file it was read from.")
    views = property(lambda self: self._core.views, doc="The names of its views.")
    constraints = property(lambda self: self._core.constraints, doc="The names of its legs.")

    @property
    def units(self):
        """The units its numbers are in: {'length': 'in', 'force': 'lbf', 'pressure': 'psi', ...}."""
        return _json.loads(self._core._units())

    def __repr__(self):
        return f"Scene({self.name!r}, {len(self.constraints)} legs)"

    def analyze(self, model=None, active_legs=None, segments=None, past_limit_points=None):
        """The FACT analysis, as `factstudio analyze --json [--model MODEL] ...`: model
        'linear' or 'large' (default: the scene's), active_legs 'auto', 'rod' or 'actuator',
        segments the RK4 steps per rod, past_limit_points 'stop' or 'follow'."""
        if model is not None and model not in _MODELS:
            raise ValueError(f"model: expected 'linear' or 'large', not {model!r}")
        if segments is not None and (isinstance(segments, bool) or not isinstance(segments, int) or segments < 1):
            raise ValueError(f"segments: expected a whole number of RK4 steps per rod >= 1, not {segments!r}")
        text = self._core._analyze(_str("model", model), _str("active_legs", active_legs), segments or 0, _str("past_limit_points", past_limit_points))
        return Analysis(_json.loads(text))

    @property
    def actuators(self):
        """The robot's sliders: each TCA chamber with a calibration, each wire actuator."""
        if not hasattr(self, "_actuators"):
            self._actuators = [Actuator(a) for a in _json.loads(self._core._actuators())["actuators"]]
        return list(self._actuators)

    def solve(self, pressures=None, forces=None, model="large"):
        """The robot with TCA chambers at `pressures` ({'leg1': [p1, p2, p3]} or {'leg1': p}
        for its chambers alike) and wire actuators at `forces` ({'wire1': f}), the others at
        their start; solved on the large model (or 'linear'), warm-started from this scene's
        last solve, as the 3D view's Actuation panel does. Scene units."""
        if model not in _MODELS:
            raise ValueError(f"model: expected 'linear' or 'large', not {model!r}")
        acts = self.actuators
        values = [a.start for a in acts]
        index = {a.name: k for k, a in enumerate(acts)}
        for what, given in (("pressures", pressures), ("forces", forces)):
            if given is None:
                continue
            if not isinstance(given, dict):
                raise TypeError(f"{what}: expected a dict {{LEG: value}}, not {type(given).__name__}")
            for leg, v in given.items():
                chambers = [k for k, a in enumerate(acts) if a.constraint == leg and (a.chamber is not None) == (what == "pressures")]
                if not chambers:
                    names = sorted({a.constraint for a in acts if (a.chamber is not None) == (what == "pressures")})
                    raise ValueError(f"{what}: {leg!r} is not one of this robot's {'TCAs' if what == 'pressures' else 'wire actuators'} ({', '.join(names) or 'none'})")
                vs = list(v) if isinstance(v, (list, tuple, _np.ndarray)) else [v] * len(chambers)
                if len(vs) != len(chambers):
                    raise ValueError(f"{what}[{leg!r}]: expected {len(chambers)} values (one per chamber) or one, got {len(vs)}")
                for k, x in zip(chambers, vs):
                    if isinstance(x, bool) or not isinstance(x, _numbers.Real) or not _math.isfinite(x):
                        raise ValueError(f"{what}[{leg!r}]: {x!r} is not a finite number")
                    values[k] = float(x)
        for k, a in enumerate(acts):
            if not (a.lo - 1e-9 * max(abs(a.lo), abs(a.hi)) <= values[k] <= a.hi + 1e-9 * max(abs(a.lo), abs(a.hi))):
                raise ValueError(f"{a.name}: {values[k]:g} {a.unit} is outside its range, {a.lo:g} to {a.hi:g} {a.unit}")
        return Solution(self._core._solve(values, model))

    def render(self, view=None, size=None, spp=16, noise=None, threads=0, seed=1, renderer="ray", quiet=True):
        """The view (default: the first) drawn as `factstudio render` draws it with the same
        options: an (H, W, 3) uint8 Image; size 'WxH' or (W, H)."""
        if isinstance(size, (tuple, list)):
            if len(size) != 2:
                raise ValueError(f"size: expected (width, height), not {size!r}")
            size = f"{int(size[0])}x{int(size[1])}"
        for name, v in (("spp", spp), ("threads", threads), ("seed", seed)):
            if isinstance(v, bool) or not isinstance(v, int) or v < 0 or (name == "spp" and v < 1):
                raise ValueError(f"{name}: expected a whole number{' >= 1' if name == 'spp' else ' >= 0'}, not {v!r}")
        if renderer not in ("ray", "raster"):
            raise ValueError(f"renderer: expected 'ray' or 'raster', not {renderer!r}")
        if noise is None:
            noise = -1.0
        elif isinstance(noise, bool) or not isinstance(noise, _numbers.Real) or not noise >= 0:
            raise ValueError(f"noise: expected a number >= 0, not {noise!r}")
        a = self._core._render(_str("view", view), _str("size", size), spp, float(noise), threads, seed, renderer, bool(quiet))
        return a.view(Image)

    def loads(self, twist, model=None):
        """Eq. (16): the load magnitudes that drive the desired `twist` [w1 w2 w3 v1 v2 v3]
        (rad and the scene's length unit), as `factstudio loads SCENE --twist T --json` reports
        them (with `large`, corrected on the large model, when model='large')."""
        return _json.loads(self._core._loads(_twist(twist), False, -1.0, _str("model", model)))

    def pressures_for(self, twist, max_pressure=None, model=None):
        """The TCA chamber pressures (chambers push only, each up to `max_pressure` or the top
        of its calibration) that drive `twist`, as `factstudio loads ... --pressures --json`."""
        if max_pressure is not None and (isinstance(max_pressure, bool) or not isinstance(max_pressure, _numbers.Real) or not max_pressure > 0):
            raise ValueError(f"max_pressure: expected a positive pressure in {self.units['pressure']}, not {max_pressure!r}")
        return _json.loads(self._core._loads(_twist(twist), True, float(max_pressure or -1.0), _str("model", model)))

    def points_twist(self, before, after):
        """The paper's three-point script: the twist that moves three stage points `before`
        (3x3, a point a row, the scene's length unit) to `after`, at the scene's reference point,
        as `factstudio points-twist --json` reports it."""
        b, a = _points(before, "before"), _points(after, "after")
        return _json.loads(self._core._points_twist(b, a))

    def workspace(self, actuate=None, samples=None, grid=None, corners=True, point=None, alpha=None, model=None, threads=0, quiet=True):
        """The stage's reach over a box of actuation, as `factstudio workspace SCENE --format
        jsonl` computes it (docs/workspace.md): `actuate` ['leg1=0 psi:9.3 psi', ...] (default:
        every chamber over its calibration), `samples` (default 4,096) or a `grid` of levels per
        axis, the stage `point` followed (default: the reference point), `alpha` for the alpha
        shape (default: the smallest that keeps it whole). A Workspace: `summary` (the command's
        workspace.json) and `records`, one dict a sample."""
        if actuate is None:
            actuate = []
        if isinstance(actuate, str):
            actuate = [actuate]
        if not isinstance(actuate, (list, tuple)) or not all(isinstance(a, str) for a in actuate):
            raise TypeError("actuate: expected a list of 'NAME=a:b' strings")
        for name, v in (("samples", samples), ("grid", grid)):
            if v is not None and (isinstance(v, bool) or not isinstance(v, int) or v < 1):
                raise ValueError(f"{name}: expected a whole number >= 1, not {v!r}")
        if isinstance(threads, bool) or not isinstance(threads, int) or threads < 0:
            raise ValueError(f"threads: expected a whole number >= 0, not {threads!r}")
        if model is not None and model not in _MODELS:
            raise ValueError(f"model: expected 'linear' or 'large', not {model!r}")
        p = None if point is None else [float(x) for x in _np.asarray(point, dtype=float).reshape(3)]
        if alpha is not None and (isinstance(alpha, bool) or not isinstance(alpha, _numbers.Real) or not alpha > 0):
            raise ValueError(f"alpha: expected a positive length, not {alpha!r}")
        summary, rows = self._core._workspace(list(actuate), samples or 0, grid or 0, bool(corners), p, float(alpha or 0.0), _str("model", model), threads,
                                              bool(quiet))
        return Workspace(_json.loads(summary), [_json.loads(r) for r in rows])

    def export_gltf(self, path, view=None):
        """Writes the view's 3D figure as glTF (.glb or .gltf), as `factstudio export` does."""
        import os
        self._core._export_gltf(os.fspath(path), _str("view", view))

    def model_description(self):
        """The robot as `factstudio export SCENE -o robot.json` writes it (SI), as a dict."""
        return _json.loads(self._core._model_json())


class Tolerance:
    """A Monte Carlo tolerance study (factstudio.tolerance): `report` is the dict
    `factstudio tolerance --json` prints; `records` has one dict a sample and motion, the
    parameters' values and the motion's quantities, as pandas.DataFrame(records) takes it."""

    def __init__(self, report, lines, quantities):
        self.report = _json.loads(report)
        self.quantities = list(quantities)
        params = [p["path"] for p in self.report["parameters"]]
        names = [m["name"] for m in self.report["motions"]]
        self.records = []
        for line in lines:
            row = _json.loads(line)
            index, values, outcome = row[0], row[1], row[2]
            base = {"sample": index, **dict(zip(params, values))}
            motions = outcome if isinstance(outcome, list) else [None] * len(names)
            for name, q in zip(names, motions):
                rec = dict(base, motion=name)
                rec.update({k: (None if q is None else v) for k, v in zip(self.quantities, q if isinstance(q, list) else [None] * len(self.quantities))})
                self.records.append(rec)

    def __repr__(self):
        return f"Tolerance({self.report['samples']} samples, {len(self.report['motions'])} motions)"


def tolerance(path, tolerances, samples=1000, seed=1, distribution="uniform", threads=0, set=None, model=None, active_legs=None, segments=None,
              past_limit_points=None, quiet=True):
    """`factstudio tolerance PATH --tolerance T ...` from Python: `tolerances` such as
    ['constraints[*].diameter=±0.01 in', 'materials.*.E=±5%'], sampled `samples` times from
    `seed` (uniform on ±X, or normal with X = 3 sigma), on `threads` threads (0: every core).
    The same report as the command line's, and its samples as records."""
    import os
    if isinstance(tolerances, str):
        tolerances = [tolerances]
    if not isinstance(tolerances, (list, tuple)) or not all(isinstance(t, str) for t in tolerances):
        raise TypeError("tolerances: expected a list of 'PATH=±X' strings")
    for name, v in (("samples", samples), ("seed", seed), ("threads", threads)):
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            raise ValueError(f"{name}: expected a whole number >= 0, not {v!r}")
    if model is not None and model not in _MODELS:
        raise ValueError(f"model: expected 'linear' or 'large', not {model!r}")
    report, lines, quantities = _core._tolerance(os.fspath(path), _sets(set), _str("model", model), _str("active_legs", active_legs), segments or 0,
                                                 _str("past_limit_points", past_limit_points), list(tolerances), samples, seed,
                                                 _str("distribution", distribution, False), threads, bool(quiet))
    return Tolerance(report, lines, quantities)


def sweep(path, set, random=0, seed=1, threads=0, model=None, active_legs=None, segments=None, past_limit_points=None, quiet=True):
    """`factstudio sweep PATH --set ... --format jsonl` from Python: `set` as load()'s, where a
    value "a:b:n" (n values from a to b; with `random` designs, "a:b" drawn uniformly) is a
    factor and the others fixed values. A list of records, one a design, as the command
    line's JSON lines: pandas.DataFrame(records) takes it."""
    import os
    for name, v in (("random", random), ("seed", seed), ("threads", threads)):
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            raise ValueError(f"{name}: expected a whole number >= 0, not {v!r}")
    if model is not None and model not in _MODELS:
        raise ValueError(f"model: expected 'linear' or 'large', not {model!r}")
    rows = _core._sweep(os.fspath(path), _sets(set), _str("model", model), _str("active_legs", active_legs), segments or 0,
                        _str("past_limit_points", past_limit_points), random, seed, threads, bool(quiet))
    return [_json.loads(line) for line in rows.splitlines() if line]


class Fit:
    """A fit (factstudio.fit): `report`, the dict `factstudio fit --json` prints (each fitted
    value with its standard error, what the data cannot identify, every point's residual),
    `values` {path: fitted value}, and `scene_text`, the scene file with the fitted values
    written in place (what --write-scene writes)."""

    def __init__(self, report, scene_text):
        self.report = _json.loads(report)
        self.scene_text = scene_text
        self.values = {p["path"]: p["fitted"] for p in self.report["parameters"]}

    def __repr__(self):
        return f"Fit({len(self.values)} parameters)"


def fit(path, free, measured, noise=None, threads=0, set=None, model=None, active_legs=None, segments=None, past_limit_points=None, quiet=True):
    """`factstudio fit PATH --free P ... --measured M ...` from Python: the `free` scene values
    (paths, wildcards allowed; 'calibration' for every calibration's scale) adjusted until the
    model moves the stage points as the `measured` motions (their names) did; `noise` the
    points' measurement noise in the scene's length unit (default: estimated)."""
    import os
    free = [free] if isinstance(free, str) else free
    measured = [measured] if isinstance(measured, str) else measured
    for name, v in (("free", free), ("measured", measured)):
        if not isinstance(v, (list, tuple)) or not all(isinstance(x, str) for x in v):
            raise TypeError(f"{name}: expected a list of strings")
    if noise is not None and (isinstance(noise, bool) or not isinstance(noise, _numbers.Real) or not noise > 0):
        raise ValueError(f"noise: expected a positive length, not {noise!r}")
    if model is not None and model not in _MODELS:
        raise ValueError(f"model: expected 'linear' or 'large', not {model!r}")
    report, text = _core._fit(os.fspath(path), _sets(set), _str("model", model), _str("active_legs", active_legs), segments or 0,
                              _str("past_limit_points", past_limit_points), list(free), list(measured), float(noise or 0.0), threads, bool(quiet))
    return Fit(report, text)


def _plain(x):
    """Numbers, strings and arrays as the scene format writes them."""
    if isinstance(x, _np.ndarray):
        return x.tolist()
    if isinstance(x, dict):
        return {k: _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, _np.generic):
        return x.item()
    return x


class Robot:
    """A robot built in code, without a scene file: materials, legs, a stage, calibrations and
    actuation entries, each with the keys a scene file gives them (docs/scene-files.md), in the
    units named here (a number), or with their own (a string, '316 kPa'). Each method returns
    the robot, so calls chain; scene() reads it as the command line reads a scene file.

        r = factstudio.Robot("three wires", length="mm", force="N")
        r.material("wire", E="68 GPa", G="25 GPa").stage(reference_point=[0, 0, 50])
        for k in range(3):
            a = 2 * np.pi * k / 3
            r.leg(f"wire{k + 1}", [25 * np.cos(a), 25 * np.sin(a), 0], [25 * np.cos(a), 25 * np.sin(a), 50], diameter=1, material="wire")
        result = r.scene().analyze()
    """

    def __init__(self, name, length="m", force="N", pressure=None, model=None):
        units = {"length": length, "force": force}
        if pressure is not None:
            units["pressure"] = pressure
        self._s = {"name": _str("name", name, False), "units": units, "materials": {}, "constraints": [], "actuation": []}
        if model is not None:
            if model not in _MODELS:
                raise ValueError(f"model: expected 'linear' or 'large', not {model!r}")
            self._s["model"] = model

    def material(self, name, **props):
        """A material: E, G (moduli), density..."""
        self._s["materials"][_str("name", name, False)] = _plain(props)
        return self

    def leg(self, name, start, end, kind="wire", **props):
        """A leg from its ground end `start` to its stage end `end`: kind 'wire' or 'tca', and
        diameter, material, active, chambers, calibration..."""
        self._s["constraints"].append({"name": _str("name", name, False), "kind": kind, "from": _plain(start), "to": _plain(end), **_plain(props)})
        return self

    def stage(self, **props):
        """The stage: reference_point (X'Y'Z'), mass, centre_of_mass..."""
        self._s["stage"] = _plain(props)
        return self

    def calibration(self, name, points, **props):
        """A pressure-to-force table: points [{'pressure': '5 psi', 'force': 0.01}, ...]."""
        self._s.setdefault("calibrations", {})[_str("name", name, False)] = {"points": _plain(points), **_plain(props)}
        return self

    def actuate(self, name, constraint, **props):
        """An actuation entry: force=..., pressures=[...], match_rotation=..., load=..."""
        self._s["actuation"].append({"name": _str("name", name, False), "constraint": constraint, **_plain(props)})
        return self

    def text(self):
        """The robot as a scene file (JSON, which is YAML), one key a line."""
        s = {k: v for k, v in self._s.items() if v not in ({}, [])}
        return _json.dumps(s, indent=1) + "\n"

    def scene(self, set=None, units="scene"):
        """The Scene, as load() reads a file; a mistake raises SceneError naming the field (its
        line is text()'s)."""
        return loads(self.text(), name=f"<robot {self._s['name']}>", set=set, units=units)
