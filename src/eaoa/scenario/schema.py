"""The scenario file schema (SPEC §9) as strict pydantic v2 models.

These models check the *structure* of a scenario file: known keys only (a typo is refused, with the
closest valid key suggested), types, ranges and the cross-field rules (``h_min < h_max``,
``altitude ∈ [h_min, max_altitude]``...). Geometry (polygon validity, projections, files) is
resolved by `eaoa.scenario.load`, which turns a `ScenarioSpec` into a frozen
`eaoa.scenario.types.Scenario`.

Defaults are those of `eaoa.scenario.types` (one source of truth: they are read from the
dataclasses). All values are in the local frame: metres, seconds, degrees.

Validation errors are raised as pydantic ``ValidationError``; errors raised by this module's own
checks carry ``ctx["key"]`` (a dotted key path relative to the error's location) so that the loader
can name the exact key in its one-line message.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
from collections.abc import Callable
from typing import Annotated, Any, Literal, Union

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Discriminator,
    Field,
    Tag,
    field_validator,
    model_validator,
)
from pydantic_core import PydanticCustomError

from eaoa.scenario import types as T
from eaoa.survey import CAMERA_ALIASES, CAMERAS

__all__ = [
    "ENERGY_MODELS",
    "ENERGY_PARAMS",
    "GRID_STARTS",
    "OBSTACLE_KINDS",
    "OBSTACLE_SOURCES",
    "OBSTACLE_TYPES",
    "PALM_CROWN_DEPTH",
    "PALM_CROWN_RADIUS",
    "PALM_TRUNK_RADIUS",
    "PLATE_THICKNESS",
    "TREE_FRACTIONS",
    "AreaSpec",
    "BoxSpec",
    "CameraSpec",
    "CylinderSpec",
    "EnergySchema",
    "FrameSchema",
    "GridSchema",
    "MeshSpec",
    "ObstacleFileSpec",
    "OriginSpec",
    "PalmSpec",
    "PlateSpec",
    "ScenarioSpec",
    "SurveySchema",
    "TreeSpec",
    "UAVSpec",
    "suggest",
]

#: Parameter names each energy model accepts under ``energy:`` (SPEC §7), as `eaoa.energy` names
#: them. ``linear``: Eq. 12's λ [kJ/m] and γ [kJ/deg]; ``zeng``: the rotary-wing model's constants
#: (W [N], ρ [kg/m³], R [m], A [m²], Ω [rad/s], U_tip [m/s], s, d0, k, δ); ``difranco``: the
#: measured model's rotation energy [J/deg] and climb/descent power [W] and speed [m/s].
ENERGY_PARAMS: dict[str, tuple[str, ...]] = {
    "linear": ("lambda", "gamma"),
    "zeng": ("W", "rho", "R", "A", "Omega", "U_tip", "s", "d0", "k", "delta"),
    "difranco": (
        "rotation_j_per_deg",
        "climb_power",
        "climb_speed",
        "descent_power",
        "descent_speed",
    ),
    "flight": ("vehicle", "payload"),  # SPEC §13: vehicle NAME|FILE (text), payload [kg]
}
#: parameters given as text, not numbers (the flight model's vehicle name or profile file)
ENERGY_TEXT_PARAMS: dict[str, tuple[str, ...]] = {"flight": ("vehicle",)}
ENERGY_MODELS: tuple[str, ...] = tuple(ENERGY_PARAMS)

#: Fixed start corners accepted by ``grid.start`` (None = chosen for least energy).
GRID_STARTS: tuple[str, ...] = ("sw", "se", "nw", "ne")

#: Palm defaults (a thin trunk and a flat, wide crown): trunk radius [m], crown radius [m], and
#: the crown's depth [m] — ``crown_base`` defaults to ``top - PALM_CROWN_DEPTH``.
PALM_TRUNK_RADIUS = 0.25
PALM_CROWN_RADIUS = 3.0
PALM_CROWN_DEPTH = 2.5

#: Tree defaults as fractions of ``top`` (a generic broadleaf tree, the proportions of the demo's
#: 12 m oak rounded): ``trunk_radius`` 0.025·top, ``crown_radius`` 0.25·top, ``crown_base``
#: 0.4·top (so a 12 m tree has a 0.3 m trunk, a 3 m crown radius and its crown from 4.8 m up).
TREE_FRACTIONS: dict[str, float] = {"trunk_radius": 0.025, "crown_radius": 0.25, "crown_base": 0.4}

#: Default board thickness of a ``plate`` (a signboard with its frame) [m].
PLATE_THICKNESS = 0.2


def _camera_names() -> list[str]:
    return list(CAMERAS)


def _default(cls: type, name: str) -> Any:
    """The default of field ``name`` of dataclass ``cls`` (types.py is the source of truth)."""
    for f in dataclasses.fields(cls):
        if f.name == name:
            if f.default is not dataclasses.MISSING:
                return f.default
            if f.default_factory is not dataclasses.MISSING:
                return f.default_factory()
    raise KeyError(name)  # pragma: no cover - programming error


def suggest(word: str, choices) -> str:
    """``" (did you mean 'x'?)"`` for the closest of ``choices``, or ``""`` when none is close."""
    close = difflib.get_close_matches(str(word), [str(c) for c in choices], n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _fail(key: str, msg: str) -> PydanticCustomError:
    """An error at ``key`` (dotted, relative to the current model; "" = the model itself)."""
    return PydanticCustomError("eaoa", "{msg}", {"key": key, "msg": msg})


Finite = Annotated[float, Field(allow_inf_nan=False)]
Positive = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNeg = Annotated[float, Field(ge=0, allow_inf_nan=False)]
Point2 = Annotated[list[Finite], Field(min_length=2, max_length=2)]


class _Strict(BaseModel):
    """Base: strict types, frozen, unknown keys refused with a suggestion."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)

    @model_validator(mode="before")
    @classmethod
    def _known_keys(cls, data: Any) -> Any:
        if isinstance(data, dict):
            fields = {name: f for name, f in cls.model_fields.items()}
            known = set(fields) | {f.alias for f in fields.values() if f.alias}
            for key in data:
                if key not in known:
                    shown = sorted(k for k in known if not k.startswith("_"))
                    raise PydanticCustomError(
                        "eaoa",
                        "{msg}",
                        {
                            "key": str(key),
                            "msg": f"unknown key{suggest(key, shown)}; valid keys: "
                            + ", ".join(shown),
                        },
                    )
        return data


# --------------------------------------------------------------------------- polygons, origin


class AreaSpec(_Strict):
    """A polygon: inline ``polygon`` (local metres, or lon/lat with ``lonlat: true``) with
    optional ``holes``, or a ``file`` (.geojson/.json, .kml, .waypoints; lon/lat)."""

    polygon: list[Point2] | None = None
    holes: list[list[Point2]] = Field(default_factory=list)
    lonlat: bool = False  #: inline vertices are [lon, lat] [deg] instead of [x, y] [m]
    file: str | None = None

    @model_validator(mode="after")
    def _one_form(self) -> AreaSpec:
        if (self.polygon is None) == (self.file is None):
            raise _fail("", "give exactly one of 'polygon' (inline vertices) or 'file'")
        if self.file is not None and (self.holes or self.lonlat):
            raise _fail("holes" if self.holes else "lonlat", "only allowed with 'polygon'")
        return self


class OriginSpec(_Strict):
    """Home / geographic origin: lat, lon [deg] and altitude above mean sea level [m]."""

    lat: Annotated[float, Field(ge=-90, le=90, allow_inf_nan=False)]
    lon: Annotated[float, Field(ge=-180, le=180, allow_inf_nan=False)]
    alt: Finite = _default(T.Origin, "alt")

    @model_validator(mode="before")
    @classmethod
    def _swapped(cls, data: Any) -> Any:
        if isinstance(data, dict):
            lat, lon = data.get("lat"), data.get("lon")
            numbers = all(isinstance(v, int | float) and not isinstance(v, bool) for v in (lat, lon))
            if numbers and 90 < abs(lat) <= 180 and abs(lon) <= 90:
                raise _fail(
                    "lat", f"{lat:g} is outside [-90, 90]: lat and lon look swapped (lon {lon:g})"
                )
        return data


# --------------------------------------------------------------------------- vehicle, sensors


class LatLonSpec(_Strict):
    """A geographic point: lat, lon [deg]."""

    lat: Annotated[float, Field(ge=-90, le=90, allow_inf_nan=False)]
    lon: Annotated[float, Field(ge=-180, le=180, allow_inf_nan=False)]


class UAVSpec(_Strict):
    altitude: Positive = _default(T.UAV, "altitude")  #: [m]
    speed: Positive = _default(T.UAV, "speed")  #: [m/s]
    rotation_rate: Positive = _default(T.UAV, "rotation_rate")  #: [deg/s]
    width: Positive = _default(T.UAV, "width")  #: [m]
    height: Positive = _default(T.UAV, "height")  #: [m]
    clearance: NonNeg = _default(T.UAV, "clearance")  #: [m]
    max_altitude: Positive = _default(T.UAV, "max_altitude")  #: [m]

    @model_validator(mode="after")
    def _band(self) -> UAVSpec:
        if self.altitude > self.max_altitude:
            raise _fail(
                "altitude", f"{self.altitude:g} m is above max_altitude {self.max_altitude:g} m"
            )
        return self


FovDeg = Annotated[float, Field(gt=0, lt=180, allow_inf_nan=False)]


PositiveInt = Annotated[int, Field(gt=0)]


class CameraSpec(_Strict):
    footprint_fov: FovDeg = _default(T.Camera, "footprint_fov")  #: [deg]
    aspect: Positive = _default(T.Camera, "aspect")  #: width / length
    front_fov: FovDeg = _default(T.Camera, "front_fov")  #: φ [deg]
    #: the survey camera (SPEC §17): a name of `eaoa.survey.CAMERAS`, or the three below
    model: str | None = None
    sensor_mm: Annotated[list[Positive], Field(min_length=2, max_length=2)] | None = None
    focal_mm: Positive | None = None
    image_px: Annotated[list[PositiveInt], Field(min_length=2, max_length=2)] | None = None

    @model_validator(mode="after")
    def _survey_camera(self) -> CameraSpec:
        own = {"sensor_mm": self.sensor_mm, "focal_mm": self.focal_mm, "image_px": self.image_px}
        given = [k for k, v in own.items() if v is not None]
        if self.model is not None:
            if self.model not in CAMERAS and self.model not in CAMERA_ALIASES:
                names = list(CAMERAS)
                raise _fail("model", f"{self.model!r} is not a known camera"
                            f"{suggest(self.model, [*names, *CAMERA_ALIASES])}; known: "
                            f"{', '.join(names)} (or give sensor_mm, focal_mm and image_px)")
            if given:
                raise _fail(given[0], "give camera.model or the camera's own sensor_mm, "
                            "focal_mm and image_px, not both")
        elif given and len(given) < 3:
            missing = [k for k in own if own[k] is None]
            raise _fail(missing[0], "sensor_mm, focal_mm and image_px go together (the camera's "
                        "sensor [mm], focal length [mm] and image size [px])")
        return self


Overlap = Annotated[float, Field(ge=0, lt=1, allow_inf_nan=False)]


class SurveySchema(_Strict):
    """``survey:`` (SPEC §17): image overlaps of the survey camera (`eaoa.survey`)."""

    side_overlap: Overlap = _default(T.Survey, "side_overlap")  #: S, in [0, 1)
    front_overlap: Overlap = _default(T.Survey, "front_overlap")  #: F, in [0, 1)


class GridSchema(_Strict):
    cell_width: Positive | None = _default(T.GridSpec, "cell_width")  #: [m]
    cell_length: Positive | None = _default(T.GridSpec, "cell_length")  #: [m]
    sweep_angle: Finite | Literal["auto"] | None = _default(T.GridSpec, "sweep_angle")  #: [deg]
    min_coverage: Annotated[float, Field(gt=0, le=1, allow_inf_nan=False)] = _default(
        T.GridSpec, "min_coverage"
    )
    start: str | None = _default(T.GridSpec, "start")
    #: a cell centre: [x, y] in local metres, or {lat, lon} [deg]
    anchor: Point2 | LatLonSpec | None = None

    @field_validator("sweep_angle", mode="before")
    @classmethod
    def _angle(cls, v: Any) -> Any:
        if isinstance(v, str) and v != "auto":
            raise _fail("", f"{v!r} is not a number, 'auto' or null")
        return v

    @field_validator("start")
    @classmethod
    def _start(cls, v: str | None) -> str | None:
        if v is not None and v not in GRID_STARTS:
            raise _fail(
                "", f"{v!r} is not one of {', '.join(GRID_STARTS)}{suggest(v, GRID_STARTS)}"
            )
        return v

    @model_validator(mode="after")
    def _both(self) -> GridSchema:
        if (self.cell_width is None) != (self.cell_length is None):
            missing = "cell_length" if self.cell_length is None else "cell_width"
            raise _fail(missing, "give both cell_width and cell_length, or neither")
        return self


class FrameSchema(_Strict):
    """``frame:``; ``h_max`` not given (or no ``frame:`` at all) follows the flight: the frame's
    top is ``uav.max_altitude`` (`ScenarioSpec.frame_top`, SPEC §14)."""

    h_min: NonNeg = _default(T.FrameSpec, "h_min")  #: [m]
    h_max: Positive | None = None  #: [m]; None = uav.max_altitude
    width: Positive | None = _default(T.FrameSpec, "width")  #: b override [m]
    max_growth: Annotated[int, Field(ge=0)] = _default(T.FrameSpec, "max_growth")

    @model_validator(mode="after")
    def _order(self) -> FrameSchema:
        if self.h_max is not None and self.h_min >= self.h_max:
            raise _fail("h_max", f"h_min ({self.h_min:g}) must be < h_max ({self.h_max:g})")
        return self


class EnergySchema(BaseModel):
    """``{model: name, <param>: value, ...}`` (or the parameters under ``params:``)."""

    model_config = ConfigDict(frozen=True)

    model: str = _default(T.EnergySpec, "model")
    params: dict[str, float | str] = Field(default_factory=dict)

    @model_validator(mode="before")
    @classmethod
    def _split(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            raise _fail("", f"must be a mapping, got {type(data).__name__}")
        data = dict(data)
        model = data.pop("model", _default(T.EnergySpec, "model"))
        if not isinstance(model, str) or model not in ENERGY_PARAMS:
            hint = suggest(model, ENERGY_MODELS) if isinstance(model, str) else ""
            raise _fail(
                "model", f"{model!r} is not a valid model{hint}; valid: " + ", ".join(ENERGY_MODELS)
            )
        nested = data.pop("params", {})
        if not isinstance(nested, dict):
            raise _fail("params", "must be a mapping of parameter names to numbers")
        allowed = ENERGY_PARAMS[model]
        params: dict[str, float | str] = {}
        for prefix, source in (("params.", nested), ("", data)):
            for key, value in source.items():
                if key not in allowed:
                    valid = ", ".join(allowed) if allowed else "none"
                    raise _fail(
                        prefix + str(key),
                        f"not a parameter of energy model {model!r}"
                        f"{suggest(key, allowed)}; valid: {valid}",
                    )
                if key in ENERGY_TEXT_PARAMS.get(model, ()):
                    if not isinstance(value, str) or not value.strip():
                        raise _fail(prefix + key, f"must be a name or a file, got {value!r}")
                    params[key] = value
                    continue
                if isinstance(value, bool) or not isinstance(value, int | float):
                    raise _fail(prefix + key, f"must be a number, got {value!r}")
                if not math.isfinite(value) or value < 0:
                    raise _fail(prefix + key, f"must be a finite number >= 0, got {value!r}")
                params[key] = float(value)
        return {"model": model, "params": params}


# --------------------------------------------------------------------------- obstacles (SPEC §3)


Move = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]


def _moved_point(move: Move, x: float, y: float, yaw_deg: float) -> tuple[float, float, float]:
    """(x, y, yaw) [m, m, deg] carried by ``move``: the yaw follows a point 1 m along it."""
    a = math.radians(yaw_deg)
    xs, ys = move(np.array([x, x + math.cos(a)]), np.array([y, y + math.sin(a)]))
    yaw = math.degrees(math.atan2(ys[1] - ys[0], xs[1] - xs[0]))
    return float(xs[0]), float(ys[0]), yaw


class _ObstacleBase(_Strict):
    name: str = ""

    def placed(self, move: Move) -> _ObstacleBase:
        """The same obstacle with its position carried into another frame by ``move``
        ((x, y) arrays [m] → (x, y) arrays [m]); sizes are kept, yaws turn with the frame."""
        if "x" not in type(self).model_fields:  # not placed by x, y (e.g. a file source)
            return self
        x, y, yaw = _moved_point(move, self.x, self.y, getattr(self, "yaw", 0.0))
        update = {"x": x, "y": y}
        if "yaw" in type(self).model_fields:
            update["yaw"] = yaw
        return self.model_copy(update=update)


class BoxSpec(_ObstacleBase):
    """Vertical prism. Footprint form: ``footprint: [[x, y], ...]`` [m]. Centre form: ``x, y``
    (centre), ``length`` (along the ``yaw`` axis), ``width`` (across it), ``yaw`` [deg]
    counter-clockwise from east. z ∈ [base, top] [m]."""

    type: Literal["box"]
    footprint: list[Point2] | None = None
    x: Finite | None = None
    y: Finite | None = None
    length: Positive | None = None
    width: Positive | None = None
    yaw: Finite = 0.0
    base: NonNeg = 0.0
    top: Positive

    @model_validator(mode="after")
    def _form(self) -> BoxSpec:
        centre = {"x": self.x, "y": self.y, "length": self.length, "width": self.width}
        given = [k for k, v in centre.items() if v is not None]
        if self.footprint is not None:
            if given:
                raise _fail(given[0], "give either 'footprint' or the centre form, not both")
            if len(self.footprint) < 3:
                raise _fail("footprint", f"needs at least 3 vertices, got {len(self.footprint)}")
        else:
            missing = [k for k, v in centre.items() if v is None]
            if missing:
                raise _fail(
                    missing[0] if len(missing) == 1 else "",
                    f"missing {', '.join(missing)}: give 'footprint' or all of x, y, length, "
                    "width (and yaw)",
                )
        if self.top <= self.base:
            raise _fail("top", f"top ({self.top:g}) must be > base ({self.base:g})")
        return self

    def footprint_xy(self) -> tuple[tuple[float, float], ...]:
        """The footprint vertices [m] (centre form converted: length along yaw, width across)."""
        if self.footprint is not None:
            return tuple((float(p[0]), float(p[1])) for p in self.footprint)
        a = math.radians(self.yaw)
        u = (math.cos(a), math.sin(a))
        w = (-math.sin(a), math.cos(a))
        hl, hw = self.length / 2, self.width / 2
        return tuple(
            (self.x + su * hl * u[0] + sw * hw * w[0], self.y + su * hl * u[1] + sw * hw * w[1])
            for su, sw in ((-1, -1), (1, -1), (1, 1), (-1, 1))
        )

    def placed(self, move: Move) -> BoxSpec:
        """The box with its footprint carried by ``move`` (always in the footprint form)."""
        fp = np.asarray(self.footprint_xy())
        xs, ys = move(fp[:, 0], fp[:, 1])
        footprint = [[float(a), float(b)] for a, b in zip(xs, ys, strict=True)]
        return self.model_copy(
            update={"footprint": footprint, "x": None, "y": None, "length": None,
                    "width": None, "yaw": 0.0}
        )


class CylinderSpec(_ObstacleBase):
    type: Literal["cylinder"]
    x: Finite
    y: Finite
    radius: Positive
    base: NonNeg = 0.0
    top: Positive

    @model_validator(mode="after")
    def _z(self) -> CylinderSpec:
        if self.top <= self.base:
            raise _fail("top", f"top ({self.top:g}) must be > base ({self.base:g})")
        return self


class TreeSpec(_ObstacleBase):
    """Trunk cylinder z ∈ [0, crown_base] ∪ crown ellipsoid over [crown_base, top] [m].

    Only ``x, y, top`` are required: ``trunk_radius``, ``crown_radius`` and ``crown_base``
    default to `TREE_FRACTIONS` of ``top`` (0.025, 0.25 and 0.4).
    """

    type: Literal["tree"]
    x: Finite
    y: Finite
    top: Positive
    trunk_radius: NonNeg  #: 0 = no trunk (a hedge or bush)
    crown_radius: Positive
    crown_base: NonNeg

    @classmethod
    def defaults(cls, top: float) -> dict[str, float]:
        """The values of the keys left out, for a tree of height ``top`` [m]."""
        return {k: f * top for k, f in TREE_FRACTIONS.items()}

    @model_validator(mode="before")
    @classmethod
    def _fill_defaults(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            return data
        missing = [k for k in TREE_FRACTIONS if k not in data]
        top = data.get("top")
        if isinstance(top, bool) or not isinstance(top, int | float) or not math.isfinite(top):
            # no usable top: its own error is the one to report, not the defaulted keys
            return {**{k: 1.0 for k in missing}, **data}
        filled = {k: v for k, v in cls.defaults(float(top)).items() if k in missing}
        for k, v in filled.items():
            if v < 0:
                raise _fail(k, f"the default {v:g} m for top {top:g} m is negative; give {k}")
        return {**data, **filled}

    @model_validator(mode="after")
    def _crown(self) -> TreeSpec:
        if self.crown_base >= self.top:
            raise _fail(
                "crown_base", f"crown_base ({self.crown_base:g}) must be < top ({self.top:g})"
            )
        return self


class PalmSpec(TreeSpec):
    """A tree with palm defaults: trunk_radius 0.25 m, crown_radius 3.0 m,
    crown_base = top - 2.5 m (a flat crown 2.5 m deep)."""

    type: Literal["palm"]

    @classmethod
    def defaults(cls, top: float) -> dict[str, float]:
        return {
            "trunk_radius": PALM_TRUNK_RADIUS,
            "crown_radius": PALM_CROWN_RADIUS,
            "crown_base": top - PALM_CROWN_DEPTH,
        }


class PlateSpec(_ObstacleBase):
    """Signboard: board ``width`` × ``thickness`` [m] centred at (x, y), its width axis at
    ``yaw`` [deg] CCW from east, z ∈ [bottom, top]; ``posts`` = lateral offsets [m] of posts
    (cylinders of ``post_radius`` from the ground to ``bottom``). ``thickness`` defaults to
    `PLATE_THICKNESS` (0.2 m)."""

    type: Literal["plate"]
    x: Finite
    y: Finite
    width: Positive
    thickness: Positive = PLATE_THICKNESS
    yaw: Finite = 0.0
    bottom: NonNeg
    top: Positive
    posts: list[Finite] = Field(default_factory=list)
    post_radius: Positive = 0.05

    @model_validator(mode="after")
    def _z(self) -> PlateSpec:
        if self.top <= self.bottom:
            raise _fail("top", f"top ({self.top:g}) must be > bottom ({self.bottom:g})")
        for i, p in enumerate(self.posts):
            if abs(p) > self.width / 2:
                raise _fail(
                    f"posts.{i}",
                    f"offset {p:g} m is beyond the board's half width {self.width / 2:g} m",
                )
        return self


class MeshSpec(_ObstacleBase):
    """A triangle mesh file (STL/OBJ/PLY), placed at (x, y, z) [m], scaled, rotated by yaw."""

    type: Literal["mesh"]
    file: str
    x: Finite = 0.0
    y: Finite = 0.0
    z: Finite = 0.0
    scale: Positive = 1.0
    yaw: Finite = 0.0


class _SourceBase(_ObstacleBase):
    """An obstacle source (SPEC §16, `eaoa.terrain`): a file read round the area."""

    file: str
    margin: NonNeg = 30.0  #: how far round the area the file is read [m]


#: A height file's vertical unit (`eaoa.terrain.units.VERTICAL_UNITS`).
Units = Literal["m", "ft", "us-ft"]
_UNITS_DOC = (
    "The vertical unit of the file's heights: m, ft (international foot, 0.3048 m) or us-ft "
    "(US survey foot); default: what the file says (its vertical CRS or band unit; a cloud: its "
    "CRS's unit), else metres."
)


class DsmSourceSpec(_SourceBase):
    """A DSM GeoTIFF (`eaoa.terrain.dsm`): cells ``min_height`` [m] above the ground (``dtm``,
    else derived) are raster prisms."""

    source: Literal["dsm"]
    dtm: str | None = None
    min_height: NonNeg = 2.0
    resolution: Positive | None = None  #: [m]; default: the file's own
    crs: str | None = None  #: overrides (or supplies) the file's CRS
    ground_window: Positive = 40.0  #: opening window of the derived DTM [m]
    #: a no-data cell: the nearest cell's surface (conservative) or the ground there
    nodata: Literal["nearest", "ground"] = "nearest"
    units: Units | None = Field(None, description=_UNITS_DOC)  #: of file and dtm


class LidarSourceSpec(_SourceBase):
    """A LAS/LAZ point cloud (`eaoa.terrain.lidar`), gridded to a surface."""

    source: Literal["lidar"]
    classes: list[Annotated[int, Field(ge=0, le=255)]] | None = None
    min_height: NonNeg = 2.0
    resolution: Positive = 1.0  #: [m]
    crs: str | None = None  #: a CRS, or "local" (file x, y minus offset are local metres)
    #: with crs: local, local (x, y) = the file's (x, y) − offset [m]
    offset: Point2 = Field(default_factory=lambda: [0.0, 0.0], description=(
        "With crs: local: the file's (x, y) of the scenario's local (0, 0) [m]; each point's local position is its file (x, y) minus offset (so a survey whose "
        "home lies at file (1000, 2000) takes offset: [1000, 2000])."))
    ground_window: Positive = 40.0  #: opening window of a derived DTM [m]
    units: Units | None = Field(None, description=_UNITS_DOC)


class OsmSourceSpec(_SourceBase):
    """An OpenStreetMap extract (`eaoa.terrain.osm`): buildings, trees, power as solids."""

    source: Literal["osm"]
    kinds: list[Literal["building", "tree", "power"]] = Field(
        default_factory=lambda: ["building", "tree", "power"]
    )
    storey_height: Positive = 3.0  #: [m] per building level
    heights: dict[Literal["building", "tree", "tower", "pole"], Positive] = Field(
        default_factory=dict
    )  #: default heights per kind [m]


#: Every kind of ``obstacles:`` item, by its tag: a solid's ``type`` (SPEC §3). An item may
#: instead name a ``source`` (SPEC §16: ``{source: dsm, ...}``); its tag is then
#: ``"source=<name>"``. A new kind joins the schema with one entry here (and its builder in
#: `eaoa.scenario.load.OBSTACLE_BUILDERS`).
OBSTACLE_KINDS: dict[str, type[_ObstacleBase]] = {
    "box": BoxSpec,
    "cylinder": CylinderSpec,
    "tree": TreeSpec,
    "palm": PalmSpec,
    "plate": PlateSpec,
    "mesh": MeshSpec,
    "source=dsm": DsmSourceSpec,
    "source=lidar": LidarSourceSpec,
    "source=osm": OsmSourceSpec,
}

#: Obstacle ``type`` values (SPEC §3).
OBSTACLE_TYPES: tuple[str, ...] = tuple(k for k in OBSTACLE_KINDS if not k.startswith("source="))

#: Obstacle ``source`` values (SPEC §16).
OBSTACLE_SOURCES: tuple[str, ...] = tuple(
    k.removeprefix("source=") for k in OBSTACLE_KINDS if k.startswith("source=")
)


def obstacle_tag(v: Any) -> str | None:
    """The union tag of an ``obstacles:`` item: its ``type``, or ``source=<source>``."""
    if isinstance(v, dict):
        if "type" in v or "source" not in v:
            t = v.get("type")
            return t if isinstance(t, str) else None
        src = v.get("source")
        return f"source={src}" if isinstance(src, str) else None
    if isinstance(v, _ObstacleBase):
        return obstacle_tag(v.model_dump())
    return None


ObstacleSpec = Annotated[
    Union[tuple(Annotated[cls, Tag(tag)] for tag, cls in OBSTACLE_KINDS.items())],  # noqa: UP007
    Discriminator(obstacle_tag),
]


class ObstacleFileSpec(_Strict):
    """``obstacles: {file: obstacles.geojson}`` — a GeoJSON FeatureCollection in lon/lat."""

    file: str


def _obstacles_form(v: Any) -> str:
    return "<file>" if isinstance(v, dict) else "<list>"


ObstaclesField = Annotated[
    Annotated[list[ObstacleSpec], Tag("<list>")] | Annotated[ObstacleFileSpec, Tag("<file>")],
    Discriminator(_obstacles_form),
]

#: Loc parts that name a union branch, not a key (dropped from error key paths).
UNION_TAGS = frozenset({"<list>", "<file>", "<one>", "<many>", *OBSTACLE_KINDS})


def _nfz_form(v: Any) -> str:
    return "<one>" if isinstance(v, dict) else "<many>"


NoFlyField = Annotated[
    Annotated[list[AreaSpec], Tag("<many>")] | Annotated[AreaSpec, Tag("<one>")],
    Discriminator(_nfz_form),
]


class TerrainSpec(_Strict):
    """``terrain: {dtm: FILE}`` (SPEC §16, `eaoa.terrain.ground`): the real ground; the altitude,
    the frames, the ceiling and every check become heights above the ground below."""

    dtm: str  #: a DTM GeoTIFF (any CRS), or a LAS/LAZ cloud (its ground class)
    margin: NonNeg = 30.0  #: how far round the area (and home) the ground is read [m]
    resolution: Positive | None = None  #: [m]; default: the file's own (1 m for a cloud)
    crs: str | None = None  #: overrides (or supplies) the file's CRS
    ground_window: Positive = 40.0  #: opening window of a cloud without ground class [m]
    units: Units | None = Field(None, description=_UNITS_DOC)


# --------------------------------------------------------------------------- the whole file


class ScenarioSpec(_Strict):
    """The scenario file (SPEC §9). ``extra`` is a free mapping kept in ``Scenario.extra``."""

    name: str | None = None
    description: str = ""
    area: AreaSpec
    no_fly_zones: NoFlyField = Field(default_factory=list)
    origin: OriginSpec | None = None
    uav: UAVSpec = Field(default_factory=UAVSpec)
    camera: CameraSpec = Field(default_factory=CameraSpec)
    grid: GridSchema = Field(default_factory=GridSchema)
    frame: FrameSchema = Field(default_factory=FrameSchema)
    energy: EnergySchema = Field(default_factory=EnergySchema)
    obstacles: ObstaclesField = Field(default_factory=list)
    terrain: TerrainSpec | None = None
    survey: SurveySchema | None = None
    extra: dict[str, Any] = Field(default_factory=dict)

    @property
    def frame_top(self) -> float:
        """The frame's top h_max [m]: ``frame.h_max``, else ``uav.max_altitude`` (SPEC §14: the
        frame defaults follow the flight, from the ground to the ceiling)."""
        h_max = self.frame.h_max
        return float(self.uav.max_altitude if h_max is None else h_max)

    @model_validator(mode="after")
    def _bands(self) -> ScenarioSpec:
        uav, frame = self.uav, self.frame
        if uav.altitude < frame.h_min:
            raise _fail(
                "uav.altitude",
                f"{uav.altitude:g} m is below frame.h_min {frame.h_min:g} m "
                "(must be in [h_min, max_altitude])",
            )
        if frame.h_max is None and frame.h_min >= uav.max_altitude:
            raise _fail(
                "frame.h_min",
                f"{frame.h_min:g} m must be below uav.max_altitude {uav.max_altitude:g} m "
                "(the frame's top when frame.h_max is not given)",
            )
        if frame.h_max is not None and frame.h_max > uav.max_altitude:
            raise _fail(
                "frame.h_max",
                f"{frame.h_max:g} m is above uav.max_altitude {uav.max_altitude:g} m",
            )
        if self.survey is not None:
            cam = self.camera
            if cam.model is None and cam.sensor_mm is None:
                raise _fail("survey", "needs a survey camera: camera: {model: NAME} (one of "
                            + ", ".join(_camera_names()) + ") or camera: {sensor_mm: [w, h], "
                            "focal_mm: f, image_px: [w, h]}")
            for k in ("cell_width", "cell_length"):
                if getattr(self.grid, k) is not None:
                    raise _fail(f"grid.{k}", "the survey sets the cells ((1 - side_overlap)·W x "
                                "(1 - front_overlap)·L of the camera's images): give survey: or "
                                "grid cell sizes, not both")
        return self

    def no_fly_list(self) -> list[AreaSpec]:
        """The no-fly zones as a list (a single mapping is accepted for one zone)."""
        z = self.no_fly_zones
        return [z] if isinstance(z, AreaSpec) else list(z)
