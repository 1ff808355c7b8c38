"""The case model: frozen dataclasses for a case file, and the loader that validates it.

A case file is YAML in SI units (docs/interfaces.md, "sphcore.case"). Every refusal is a
`CaseError` whose message is one line: "<dotted.key>: <reason>; <how to mend>".
"""

from __future__ import annotations

import hashlib
import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
import yaml

Point = tuple[float, float]
Box = tuple[Point, Point]  # ((xmin, zmin), (xmax, zmax))

from .registry import DENSITY_DIFFUSION, DENSITY_FILTER, KERNEL, PROBE_KIND, VISCOSITY

KERNELS = KERNEL.names
VISCOSITY_MODELS = VISCOSITY.names
FILTER_MODELS = DENSITY_FILTER.names
DIFFUSION_MODELS = DENSITY_DIFFUSION.names
PROBE_KINDS = PROBE_KIND.names
FIXED_FRAME = "fixed"
TOL = 1e-9  # slack for lattice and box comparisons, as a fraction of dx


class CaseError(ValueError):
    """A refused case: str(err) is one line, "<dotted.key>: <reason>; <how to mend>"."""

    def __init__(self, key: str, reason: str, mend: str):
        self.key = key
        super().__init__(" ".join(f"{key}: {reason}; {mend}".split()))


# ---------------------------------------------------------------- the case model


@dataclass(frozen=True)
class Eos:
    """Tait EOS (Eq. 14): c0 if given, else c0 = coef_sound * max(sqrt(g H), U_max); a background
    pressure (0 for free-surface flow) may be added for confined flows (Taylor-Green)."""

    gamma: float = 7.0
    coef_sound: float | None = 10.0
    c0: float | None = None
    background_pressure: float = 0.0

    def __post_init__(self):
        if self.c0 is not None:
            object.__setattr__(self, "coef_sound", None)


@dataclass(frozen=True)
class Viscosity:
    """Viscosity model: laminar_sps (Lo & Shao + Dalrymple & Rogers SPS), laminar, artificial."""

    model: str = "laminar_sps"
    nu: float = 1e-6
    cs: float = 0.12
    ci: float = 0.0066
    alpha: float = 0.01


@dataclass(frozen=True)
class DensityFilter:
    """Density re-initialisation every `every` steps: mls, shepard or none."""

    model: str = "mls"
    every: int = 30


@dataclass(frozen=True)
class DensityDiffusion:
    """Delta-SPH density diffusion: none, molteni or fourtakas, with coefficient delta."""

    model: str = "none"
    delta: float = 0.1


@dataclass(frozen=True, kw_only=True)
class TimeControl:
    """Run length, CFL number, output cadences [s]; dt_fixed replaces the variable dt."""

    end: float
    cfl: float = 0.2
    snapshot_every: float
    probe_every: float
    dt_fixed: float | None = None


@dataclass(frozen=True)
class Checkpoint:
    """Restart files every so many wall-clock minutes and/or steps (0 = off)."""

    every_minutes: float = 30.0
    every_steps: int = 0


@dataclass(frozen=True)
class Checks:
    """Blow-up checks: fluid density within rho0 (1 +- density_band), dt above dt_min_ratio times
    the first dt, wall time at most max_wall_time_s (0 = no limit)."""

    density_band: float = 0.3
    dt_min_ratio: float = 1e-3
    max_wall_time_s: float = 0.0


@dataclass(frozen=True)
class SurfaceWave:
    """A cosine free surface on a fluid box: z_top + amplitude cos(2 pi x / wavelength + phase)."""

    amplitude: float
    wavelength: float
    phase_deg: float = 0.0

    def elevation(self, x):
        return self.amplitude * np.cos(2.0 * np.pi * np.asarray(x) / self.wavelength
                                       + np.radians(self.phase_deg))


@dataclass(frozen=True)
class FluidBox:
    """A box of fluid filled on the dx lattice; its top is the still-water level, optionally
    displaced by a cosine wave (the fluid then fills up to that surface)."""

    box: Box
    wave: SurfaceWave | None = None

    def surface(self, x):
        """The initial free-surface height above each x."""
        top = np.full(np.shape(x), self.box[1][1], dtype=np.float64)
        return top if self.wave is None else top + self.wave.elevation(x)


@dataclass(frozen=True)
class Tank:
    """Fixed walls around an inner (wet) box; `layers` rows of particles lie outside it."""

    box: Box
    layers: int = 3
    open_top: bool = True

    def wall_boxes(self, dx: float, x_period: tuple[float, float] | None = None,
                   z_period: tuple[float, float] | None = None) -> tuple[Box, ...]:
        """Rectangles holding the wall layers (bottom, sides, top), corners split off.

        A periodic axis (its period given) has no walls normal to it, and the walls along it span
        exactly the period.
        """
        (x0, z0), (x1, z1) = self.box
        t = self.layers * dx
        along_x = [x_period] if x_period else [(x0 - t, x0), (x0, x1), (x1, x1 + t)]
        za, zb = z_period or (z0, z1)
        bottom = [] if z_period else [((xa, z0 - t), (xb, z0)) for xa, xb in along_x]
        sides = [] if x_period else [((x0 - t, za), (x0, zb)), ((x1, za), (x1 + t, zb))]
        top = [] if z_period or self.open_top else [((xa, z1), (xb, z1 + t)) for xa, xb in along_x]
        return tuple(bottom + sides + top)


@dataclass(frozen=True)
class Block:
    """A solid block of wall particles filling the box on the dx lattice."""

    box: Box


@dataclass(frozen=True)
class Motion:
    """Prescribed body motion: velocity [m/s] reached after a smooth start over `ramp` s."""

    velocity: Point = (0.0, 0.0)
    ramp: float = 0.0


@dataclass(frozen=True)
class Body:
    """A rigid boundary body: a hollow shell of `layers` inside its outer box, trimmed about pivot.

    The aft end is the x-max face when motion.velocity[0] <= 0, else the x-min face; positive
    trim_deg raises the bow (the other end). pivot defaults to the aft-bottom corner.
    """

    name: str
    box: Box
    layers: int = 3
    trim_deg: float = 0.0
    pivot: Point | None = None
    motion: Motion = field(default_factory=Motion)

    def __post_init__(self):
        if self.pivot is None:
            object.__setattr__(self, "pivot", (self.aft_x, self.box[0][1]))

    @property
    def travel_sign(self) -> float:
        """+1 when the body travels in +x, -1 when it travels in -x or rests."""
        return 1.0 if self.motion.velocity[0] > 0 else -1.0

    @property
    def aft_x(self) -> float:
        """x of the aft (transom) face of the untrimmed box."""
        return self.box[0][0] if self.travel_sign > 0 else self.box[1][0]

    @property
    def rotation_rad(self) -> float:
        """Counter-clockwise rotation that gives the bow-up trim (clockwise when towed in -x)."""
        return self.travel_sign * math.radians(self.trim_deg)

    def corners(self) -> np.ndarray:
        """The outer box's corners after trim, (4, 2), counter-clockwise from the min corner."""
        (x0, z0), (x1, z1) = self.box
        x, z = rotate_about(np.array([x0, x1, x1, x0]), np.array([z0, z0, z1, z1]),
                            self.pivot, self.rotation_rad)
        return np.column_stack([x, z])


def rotate_about(x, z, pivot: Point, angle_rad: float):
    """Rotate points (x, z) counter-clockwise by angle_rad about pivot; exact when angle is 0."""
    x, z = np.asarray(x, dtype=float), np.asarray(z, dtype=float)
    if angle_rad == 0.0:
        return x, z
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    rx, rz = x - pivot[0], z - pivot[1]
    return pivot[0] + c * rx - s * rz, pivot[1] + s * rx + c * rz


@dataclass(frozen=True, kw_only=True)
class SurfaceProbe:
    """Free-surface gauge: vertical lines at x (relative to frame) scanned from z[0] to z[1]."""

    kind: ClassVar[str] = "surface"
    name: str
    frame: str = FIXED_FRAME
    x: tuple[float, ...]
    z: Point


@dataclass(frozen=True, kw_only=True)
class PressureProbe:
    """Pressure sampled at points (relative to frame)."""

    kind: ClassVar[str] = "pressure"
    name: str
    frame: str = FIXED_FRAME
    points: tuple[Point, ...]


@dataclass(frozen=True, kw_only=True)
class ForceProbe:
    """Force of the fluid on a body [N per m width]."""

    kind: ClassVar[str] = "force"
    name: str
    body: str


Probe = SurfaceProbe | PressureProbe | ForceProbe


@dataclass(frozen=True, kw_only=True)
class Case:
    """A validated case. domain defaults to the single tank's inner box (else None)."""

    name: str
    dx: float
    h_over_dx: float = 1.3
    kernel: str = "cubic_spline"
    gravity: Point = (0.0, -9.81)
    rho0: float = 1000.0
    eos: Eos = field(default_factory=Eos)
    viscosity: Viscosity = field(default_factory=Viscosity)
    density_filter: DensityFilter = field(default_factory=DensityFilter)
    density_diffusion: DensityDiffusion = field(default_factory=DensityDiffusion)
    time: TimeControl
    fluid: tuple[FluidBox, ...]
    walls: tuple[Tank | Block, ...] = ()
    bodies: tuple[Body, ...] = ()
    probes: tuple[Probe, ...] = ()
    periodic_x: bool = False
    periodic_z: bool = False
    domain: Box | None = None
    checkpoint: Checkpoint = field(default_factory=Checkpoint)
    checks: Checks = field(default_factory=Checks)
    source_text: str = ""

    def __post_init__(self):
        if self.domain is None and len(self.tanks) == 1:
            object.__setattr__(self, "domain", self.tanks[0].box)

    @property
    def h(self) -> float:
        """Smoothing length h = h_over_dx * dx."""
        return self.h_over_dx * self.dx

    @property
    def tanks(self) -> tuple[Tank, ...]:
        """The walls that are tanks."""
        return tuple(w for w in self.walls if isinstance(w, Tank))

    @property
    def x_period(self) -> tuple[float, float] | None:
        """(xmin, xmax) of the domain when x is periodic, else None."""
        return (self.domain[0][0], self.domain[1][0]) if self.periodic_x else None

    @property
    def z_period(self) -> tuple[float, float] | None:
        """(zmin, zmax) of the domain when z is periodic, else None."""
        return (self.domain[0][1], self.domain[1][1]) if self.periodic_z else None


def case_sha256(case: Case) -> str:
    """Hex sha256 of the case YAML as read."""
    return hashlib.sha256(case.source_text.encode("utf-8")).hexdigest()


# ---------------------------------------------------------------- loading


class _CaseLoader(yaml.SafeLoader):
    """SafeLoader that reads 1e-6 as a number (YAML 1.2) and refuses duplicate keys."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            if isinstance(key_node, yaml.ScalarNode) and key_node.tag != "tag:yaml.org,2002:merge":
                if key_node.value in seen:
                    raise yaml.constructor.ConstructorError(
                        None, None, f"duplicate key '{key_node.value}'", key_node.start_mark)
                seen.add(key_node.value)
        return super().construct_mapping(node, deep)


_CaseLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def load_case(path) -> Case:
    """Read and validate a case file."""
    path = Path(path)
    if not path.is_file():
        raise CaseError(str(path), "no such case file", "check the path")
    return parse_case(path.read_text(encoding="utf-8"), origin=str(path))


def parse_case(text: str, origin: str = "<string>") -> Case:
    """Validate case YAML text; origin names it in errors about the file as a whole."""
    raw = _yaml_mapping(text, origin)
    case = Case(**_read(raw, "", _CASE_READERS, required=("name", "dx", "time", "fluid")),
                source_text=text)
    _check_names(case)
    _check_periodic(case)
    _check_fluid(case)
    _check_bodies_clear_of_walls(case)
    return case


def _yaml_mapping(text: str, origin: str) -> dict:
    """The YAML document as a mapping, or a CaseError naming origin."""
    try:
        data = yaml.load(text, Loader=_CaseLoader)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark else ""
        problem = getattr(err, "problem", None) or str(err)
        raise CaseError(origin, f"not valid YAML{where}: {problem}", "fix the YAML syntax") from None
    if data is None:
        raise CaseError(origin, "the case file is empty", "write the case keys (name, dx, time, fluid, ...)")
    if not isinstance(data, dict):
        raise CaseError(origin, f"the case file holds {_describe(data)}, not a mapping",
                        "write the case as key: value lines")
    return data


# ---------------------------------------------------------------- value readers
# A reader takes (value, dotted_key) and returns the checked value or raises CaseError.

Reader = Callable[[Any, str], Any]


def _join(key: str, name: str) -> str:
    return f"{key}.{name}" if key else str(name)


def _describe(value) -> str:
    """A short, one-line account of a value's type and content for error messages."""
    kinds = {bool: "a boolean", str: "text", list: "a list", dict: "a mapping", type(None): "null"}
    kind = kinds.get(type(value), type(value).__name__)
    shown = repr(value)
    return kind if value is None else f"{kind} {shown if len(shown) <= 40 else shown[:37] + '...'}"


def _mapping(value, key: str) -> dict:
    if not isinstance(value, dict):
        raise CaseError(key, f"expected a mapping, got {_describe(value)}", "write it as {key: value, ...}")
    return value


def _read(value, key: str, readers: dict[str, Reader], required=()) -> dict:
    """Check a mapping's keys against readers and return {name: reader(value)} for those given."""
    mapping = _mapping(value, key)
    for name in mapping:
        if name not in readers:
            raise CaseError(_join(key, name), "unknown key",
                            f"allowed keys here: {', '.join(readers)}")
    for name in required:
        if name not in mapping:
            raise CaseError(_join(key, name), "required key missing", f"add {name}")
    return {name: reader(mapping[name], _join(key, name))
            for name, reader in readers.items() if name in mapping}


def _number(value, key: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise CaseError(key, f"expected a number, got {_describe(value)}", "write a plain number such as 0.5")
    if not math.isfinite(value):
        raise CaseError(key, f"must be finite, got {value}", "write a finite number")
    return float(value)


def _positive(value, key: str) -> float:
    number = _number(value, key)
    if number <= 0:
        raise CaseError(key, f"must be > 0, got {number:g}", "give a positive value")
    return number


def _non_negative(value, key: str) -> float:
    number = _number(value, key)
    if number < 0:
        raise CaseError(key, f"must be >= 0, got {number:g}", "give zero or a positive value")
    return number


def _cfl(value, key: str) -> float:
    number = _positive(value, key)
    if number > 1:
        raise CaseError(key, f"must be in (0, 1], got {number:g}", "use about 0.2")
    return number


def _integer_at_least(minimum: int) -> Reader:
    def read(value, key: str) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise CaseError(key, f"expected an integer, got {_describe(value)}", f"write a whole number >= {minimum}")
        if value < minimum:
            raise CaseError(key, f"must be an integer >= {minimum}, got {value}", f"give a whole number >= {minimum}")
        return value
    return read


def _boolean(value, key: str) -> bool:
    if not isinstance(value, bool):
        raise CaseError(key, f"expected true or false, got {_describe(value)}", "write true or false")
    return value


def _name(value, key: str) -> str:
    if not isinstance(value, str) or not value.strip():
        raise CaseError(key, f"expected a non-empty name, got {_describe(value)}", "write a short name such as hull")
    return value


def _one_of(choices: tuple[str, ...], what: str) -> Reader:
    def read(value, key: str) -> str:
        if not isinstance(value, str) or value not in choices:
            raise CaseError(key, f"unknown {what} {value!r}", f"use one of {', '.join(choices)}")
        return value
    return read


def _list(value, key: str) -> list:
    if not isinstance(value, list):
        raise CaseError(key, f"expected a list, got {_describe(value)}", "write a YAML list, [a, b] or '- ' items")
    return value


def _list_of(item: Reader, non_empty: bool = False) -> Reader:
    def read(value, key: str) -> tuple:
        items = _list(value, key)
        if non_empty and not items:
            raise CaseError(key, "empty list", "give at least one item")
        return tuple(item(v, f"{key}[{i}]") for i, v in enumerate(items))
    return read


def _pair(value, key: str, form: str) -> Point:
    items = _list(value, key)
    if len(items) != 2:
        raise CaseError(key, f"expected {form}, got {len(items)} values", f"write two numbers {form}")
    return (_number(items[0], f"{key}[0]"), _number(items[1], f"{key}[1]"))


def _point(value, key: str) -> Point:
    return _pair(value, key, "[x, z]")


def _box(value, key: str) -> Box:
    items = _list(value, key)
    if len(items) != 2:
        raise CaseError(key, f"expected [[xmin, zmin], [xmax, zmax]], got {len(items)} items",
                        "write two corners [[xmin, zmin], [xmax, zmax]]")
    (x0, z0), (x1, z1) = _point(items[0], f"{key}[0]"), _point(items[1], f"{key}[1]")
    if x1 <= x0 or z1 <= z0:
        raise CaseError(key, f"empty or inverted box {[[x0, z0], [x1, z1]]}",
                        "write [[xmin, zmin], [xmax, zmax]] with xmax > xmin and zmax > zmin")
    return ((x0, z0), (x1, z1))


def _interval(value, key: str) -> Point:
    lo, hi = _pair(value, key, "[zlo, zhi]")
    if hi <= lo:
        raise CaseError(key, f"expected [zlo, zhi] with zlo < zhi, got [{lo:g}, {hi:g}]", "put the lower end first")
    return (lo, hi)


def _numbers(value, key: str) -> tuple[float, ...]:
    items = _list(value, key)
    if not items:
        raise CaseError(key, "empty list", "give at least one x position")
    return tuple(_number(v, f"{key}[{i}]") for i, v in enumerate(items))


def _model_readers(value, key: str, choices: tuple[str, ...], default: str,
                   params: dict[str, dict[str, Reader]]) -> dict:
    """Read a {model: ..., params} section whose allowed parameters depend on the model."""
    read_model = _one_of(choices, "model")
    model = read_model(_mapping(value, key).get("model", default), _join(key, "model"))
    return _read(value, key, {"model": read_model, **params[model]})


# ---------------------------------------------------------------- section readers


def _eos(value, key: str) -> Eos:
    return Eos(**_read(value, key, {"gamma": _positive, "coef_sound": _positive, "c0": _positive,
                                    "background_pressure": _non_negative}))


_NU = {"nu": _positive}
_SPS = {"nu": _positive, "cs": _non_negative, "ci": _non_negative}


def _viscosity(value, key: str) -> Viscosity:
    params = {"laminar_sps": _SPS, "laminar": _NU, "artificial": {"alpha": _non_negative}}
    return Viscosity(**_model_readers(value, key, VISCOSITY_MODELS, "laminar_sps", params))


def _density_filter(value, key: str) -> DensityFilter:
    return DensityFilter(**_read(value, key, {"model": _one_of(FILTER_MODELS, "density filter model"),
                                              "every": _integer_at_least(1)}))


def _density_diffusion(value, key: str) -> DensityDiffusion:
    return DensityDiffusion(**_read(value, key, {"model": _one_of(DIFFUSION_MODELS, "density diffusion model"),
                                                 "delta": _non_negative}))


def _time(value, key: str) -> TimeControl:
    readers = {"end": _positive, "cfl": _cfl, "snapshot_every": _positive,
               "probe_every": _positive, "dt_fixed": _positive}
    return TimeControl(**_read(value, key, readers, required=("end", "snapshot_every", "probe_every")))


def _checkpoint(value, key: str) -> Checkpoint:
    return Checkpoint(**_read(value, key, {"every_minutes": _non_negative, "every_steps": _integer_at_least(0)}))


def _checks(value, key: str) -> Checks:
    readers = {"density_band": _positive, "dt_min_ratio": _positive, "max_wall_time_s": _non_negative}
    return Checks(**_read(value, key, readers))


def _surface_wave(value, key: str) -> SurfaceWave:
    readers = {"amplitude": _number, "wavelength": _positive, "phase_deg": _number}
    return SurfaceWave(**_read(value, key, readers, required=("amplitude", "wavelength")))


def _fluid_box(value, key: str) -> FluidBox:
    fluid = FluidBox(**_read(value, key, {"box": _box, "wave": _surface_wave}, required=("box",)))
    (_, z0), (_, z1) = fluid.box
    if fluid.wave is not None and abs(fluid.wave.amplitude) >= z1 - z0:
        raise CaseError(f"{key}.wave.amplitude", f"|amplitude| {abs(fluid.wave.amplitude):g} m is not "
                        f"below the box height {z1 - z0:g} m", "use a small amplitude (linear waves)")
    return fluid


def _tank(value, key: str) -> Tank:
    readers = {"box": _box, "layers": _integer_at_least(1), "open_top": _boolean}
    return Tank(**_read(value, key, readers, required=("box",)))


def _block(value, key: str) -> Block:
    return Block(**_read(value, key, {"box": _box}, required=("box",)))


def _wall(value, key: str) -> Tank | Block:
    item = _read(value, key, {"tank": _tank, "block": _block})
    if len(item) != 1:
        raise CaseError(key, "a wall item needs exactly one of tank, block",
                        "write - tank: {box: ...} or - block: {box: ...}")
    return next(iter(item.values()))


def _motion(value, key: str) -> Motion:
    return Motion(**_read(value, key, {"velocity": _point, "ramp": _non_negative}))


def _body(value, key: str) -> Body:
    readers = {"name": _name, "box": _box, "layers": _integer_at_least(1), "trim_deg": _number,
               "pivot": _point, "motion": _motion}
    return Body(**_read(value, key, readers, required=("name", "box")))


_PROBES = {
    "surface": (SurfaceProbe, {"frame": _name, "x": _numbers, "z": _interval}, ("x", "z")),
    "pressure": (PressureProbe, {"frame": _name, "points": _list_of(_point, non_empty=True)}, ("points",)),
    "force": (ForceProbe, {"body": _name}, ("body",)),
}


def _probe(value, key: str) -> Probe:
    item = _mapping(value, key)
    if "kind" not in item:
        raise CaseError(_join(key, "kind"), "required key missing", f"add kind: one of {', '.join(PROBE_KINDS)}")
    kind = _one_of(PROBE_KINDS, "probe kind")(item["kind"], _join(key, "kind"))
    cls, readers, required = _PROBES[kind]
    fields = _read(item, key, {"name": _name, "kind": _name, **readers}, required=("name", *required))
    del fields["kind"]
    return cls(**fields)


_CASE_READERS: dict[str, Reader] = {
    "name": _name,
    "dx": _positive,
    "h_over_dx": _positive,
    "kernel": _one_of(KERNELS, "kernel"),
    "gravity": _point,
    "rho0": _positive,
    "eos": _eos,
    "viscosity": _viscosity,
    "density_filter": _density_filter,
    "density_diffusion": _density_diffusion,
    "time": _time,
    "fluid": _list_of(_fluid_box, non_empty=True),
    "walls": _list_of(_wall),
    "bodies": _list_of(_body),
    "probes": _list_of(_probe),
    "periodic_x": _boolean,
    "periodic_z": _boolean,
    "domain": _box,
    "checkpoint": _checkpoint,
    "checks": _checks,
}


# ---------------------------------------------------------------- cross checks


def _check_unique(names: list[str], section: str) -> None:
    for i, name in enumerate(names):
        if name in names[:i]:
            raise CaseError(f"{section}[{i}].name", f"duplicate name {name!r} (also {section}[{names.index(name)}])",
                            f"give every entry of {section} its own name")


def _check_names(case: Case) -> None:
    """Body and probe names are unique; probe frames and bodies name existing bodies."""
    bodies = [b.name for b in case.bodies]
    _check_unique(bodies, "bodies")
    _check_unique([p.name for p in case.probes], "probes")
    if FIXED_FRAME in bodies:
        raise CaseError(f"bodies[{bodies.index(FIXED_FRAME)}].name", f"{FIXED_FRAME!r} is the name of the fixed frame",
                        "rename the body")
    for i, probe in enumerate(case.probes):
        attr = "body" if isinstance(probe, ForceProbe) else "frame"
        target = getattr(probe, attr)
        if target not in bodies and not (attr == "frame" and target == FIXED_FRAME):
            allowed = bodies if attr == "body" else [FIXED_FRAME, *bodies]
            raise CaseError(f"probes[{i}].{attr}", f"no body named {target!r}",
                            f"use one of: {', '.join(allowed) or '(no bodies defined)'}")


def _box_inside(inner: Box, outer: Box, slack: float) -> bool:
    (a0, b0), (a1, b1) = inner
    (c0, d0), (c1, d1) = outer
    return a0 >= c0 - slack and b0 >= d0 - slack and a1 <= c1 + slack and b1 <= d1 + slack


def _check_periodic(case: Case) -> None:
    """A periodic axis needs a domain whose period is whole dx, matched by each tank."""
    axes = [(axis, i) for axis, i, on in (("x", 0, case.periodic_x), ("z", 1, case.periodic_z)) if on]
    if axes and case.domain is None:
        raise CaseError("domain", f"required when periodic_{axes[0][0]} is true and there is not exactly one tank",
                        "give domain: [[xmin, zmin], [xmax, zmax]]")
    for axis, i in axes:
        lo, hi = case.domain[0][i], case.domain[1][i]
        cells = (hi - lo) / case.dx
        if abs(cells - round(cells)) > 1e-6:
            raise CaseError("domain", f"the {axis}-period {hi - lo:g} m is not a whole number of dx ({case.dx:g})",
                            f"make the domain's {axis}-extent a multiple of dx")
        for k, wall in enumerate(case.walls):
            if isinstance(wall, Tank) and max(abs(wall.box[0][i] - lo), abs(wall.box[1][i] - hi)) > TOL * case.dx:
                raise CaseError(f"walls[{k}].tank.box", f"its {axis}-extent differs from the periodic domain [{lo:g}, {hi:g}]",
                                f"make the tank span the domain in {axis}")
        for k, fluid in enumerate(case.fluid):
            if fluid.box[0][i] < lo - TOL * case.dx or fluid.box[1][i] > hi + TOL * case.dx:
                raise CaseError(f"fluid[{k}].box", f"reaches outside the periodic domain [{lo:g}, {hi:g}] in {axis}",
                                "keep fluid boxes inside the domain")


def _check_fluid(case: Case) -> None:
    """Each fluid box yields lattice points and lies inside some tank's inner box."""
    for k, fluid in enumerate(case.fluid):
        (x0, z0), (x1, z1) = fluid.box
        if min(x1 - x0, z1 - z0) <= (0.5 + TOL) * case.dx:
            raise CaseError(f"fluid[{k}].box", f"yields no particle at dx {case.dx:g} (narrower than dx/2)",
                            "make the box at least dx wide and high")
        if case.tanks and not any(_box_inside(fluid.box, t.box, TOL * case.dx) for t in case.tanks):
            raise CaseError(f"fluid[{k}].box", "lies outside every tank's inner box",
                            "move or shrink it inside a tank's box")


def _overlap(a: np.ndarray, b: np.ndarray, slack: float) -> bool:
    """Whether two convex polygons (corners in order) overlap by more than slack (separating axes)."""
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=0) - poly
        for normal in np.column_stack([-edges[:, 1], edges[:, 0]]):
            normal = normal / np.hypot(*normal)
            pa, pb = a @ normal, b @ normal
            if min(pa.max(), pb.max()) - max(pa.min(), pb.min()) <= slack:
                return False
    return True


def _box_corners(box: Box) -> np.ndarray:
    (x0, z0), (x1, z1) = box
    return np.array([[x0, z0], [x1, z0], [x1, z1], [x0, z1]])


def _check_bodies_clear_of_walls(case: Case) -> None:
    """No trimmed body box overlaps a tank's wall layers or a block (touching is fine)."""
    solids = []
    for k, wall in enumerate(case.walls):
        if isinstance(wall, Tank):
            boxes = wall.wall_boxes(case.dx, case.x_period, case.z_period)
            solids += [(f"the wall layers of walls[{k}].tank", b) for b in boxes]
        else:
            solids.append((f"walls[{k}].block", wall.box))
    for i, body in enumerate(case.bodies):
        corners = body.corners()
        for what, box in solids:
            if _overlap(corners, _box_corners(box), TOL * case.dx):
                raise CaseError(f"bodies[{i}].box", f"the body (trimmed {body.trim_deg:g} deg) overlaps {what}",
                                "move or shrink the body, or reduce its trim")
