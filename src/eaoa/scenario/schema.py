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

The ``obstacles:`` item specs live in `eaoa.scenario.obstacle_specs`, the strict base, number
types and defaults in `eaoa.scenario.fields`; this module re-exports their names.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Discriminator,
    Field,
    Tag,
    field_validator,
    model_validator,
)

from eaoa.energy import MODELS as ENERGY_MODEL_CLASSES
from eaoa.scenario import types as T
from eaoa.scenario.fields import (
    Finite,
    NonNeg,
    Point2,
    Positive,
    Strict,
    default_of,
    key_error,
    suggest,
)
from eaoa.scenario.obstacle_specs import (
    OBSTACLE_KINDS,
    OBSTACLE_SOURCES,
    OBSTACLE_TYPES,
    PALM_CROWN_DEPTH,
    PALM_CROWN_RADIUS,
    PALM_TRUNK_RADIUS,
    PLATE_THICKNESS,
    TREE_FRACTIONS,
    UNITS_DOC,
    BoxSpec,
    CylinderSpec,
    DsmSourceSpec,
    LidarSourceSpec,
    MeshSpec,
    ObstacleFileSpec,
    ObstaclesField,
    ObstacleSpec,
    OsmSourceSpec,
    PalmSpec,
    PlateSpec,
    TreeSpec,
    Units,
    obstacle_tag,
)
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
    "DsmSourceSpec",
    "EnergySchema",
    "FrameSchema",
    "GridSchema",
    "LidarSourceSpec",
    "MeshSpec",
    "ObstacleFileSpec",
    "ObstacleSpec",
    "OriginSpec",
    "OsmSourceSpec",
    "PalmSpec",
    "PlateSpec",
    "ScenarioSpec",
    "SurveySchema",
    "TreeSpec",
    "UAVSpec",
    "obstacle_tag",
    "suggest",
]

#: Parameter names each energy model accepts under ``energy:`` (SPEC §7): its adjustable
#: defaults (`eaoa.energy.MODELS`). ``linear``: Eq. 12's λ [kJ/m] and γ [kJ/deg]; ``zeng``: the
#: rotary-wing model's constants (W [N], ρ [kg/m³], R [m], A [m²], Ω [rad/s], U_tip [m/s], s,
#: d0, k, δ); ``difranco``: the measured model's rotation energy [J/deg] and climb/descent power
#: [W] and speed [m/s]; ``flight`` (SPEC §13): vehicle NAME|FILE and payload [kg].
ENERGY_PARAMS: dict[str, tuple[str, ...]] = {
    name: tuple(cls.DEFAULTS) for name, cls in ENERGY_MODEL_CLASSES.items()}
#: parameters given as text, not numbers (the flight model's vehicle name or profile file)
ENERGY_TEXT_PARAMS: dict[str, tuple[str, ...]] = {
    name: keys for name, cls in ENERGY_MODEL_CLASSES.items()
    if (keys := tuple(k for k, v in cls.DEFAULTS.items() if isinstance(v, str)))}
ENERGY_MODELS: tuple[str, ...] = tuple(ENERGY_PARAMS)

#: Fixed start corners accepted by ``grid.start`` (None = chosen for least energy).
GRID_STARTS: tuple[str, ...] = ("sw", "se", "nw", "ne")


def _camera_names() -> list[str]:
    return list(CAMERAS)



# --------------------------------------------------------------------------- polygons, origin


class AreaSpec(Strict):
    """A polygon: inline ``polygon`` (local metres, or lon/lat with ``lonlat: true``) with
    optional ``holes``, or a ``file`` (.geojson/.json, .kml, .waypoints; lon/lat)."""

    polygon: list[Point2] | None = None
    holes: list[list[Point2]] = Field(default_factory=list)
    lonlat: bool = False  #: inline vertices are [lon, lat] [deg] instead of [x, y] [m]
    file: str | None = None

    @model_validator(mode="after")
    def _one_form(self) -> AreaSpec:
        if (self.polygon is None) == (self.file is None):
            raise key_error("", "give exactly one of 'polygon' (inline vertices) or 'file'")
        if self.file is not None and (self.holes or self.lonlat):
            raise key_error("holes" if self.holes else "lonlat", "only allowed with 'polygon'")
        return self


class OriginSpec(Strict):
    """Home / geographic origin: lat, lon [deg] and altitude above mean sea level [m]."""

    lat: Annotated[float, Field(ge=-90, le=90, allow_inf_nan=False)]
    lon: Annotated[float, Field(ge=-180, le=180, allow_inf_nan=False)]
    alt: Finite = default_of(T.Origin, "alt")

    @model_validator(mode="before")
    @classmethod
    def _swapped(cls, data: Any) -> Any:
        if isinstance(data, dict):
            lat, lon = data.get("lat"), data.get("lon")
            numbers = all(isinstance(v, int | float) and not isinstance(v, bool) for v in (lat, lon))
            if numbers and 90 < abs(lat) <= 180 and abs(lon) <= 90:
                raise key_error(
                    "lat", f"{lat:g} is outside [-90, 90]: lat and lon look swapped (lon {lon:g})"
                )
        return data


# --------------------------------------------------------------------------- vehicle, sensors


class LatLonSpec(Strict):
    """A geographic point: lat, lon [deg]."""

    lat: Annotated[float, Field(ge=-90, le=90, allow_inf_nan=False)]
    lon: Annotated[float, Field(ge=-180, le=180, allow_inf_nan=False)]


class UAVSpec(Strict):
    altitude: Positive = default_of(T.UAV, "altitude")  #: [m]
    speed: Positive = default_of(T.UAV, "speed")  #: [m/s]
    rotation_rate: Positive = default_of(T.UAV, "rotation_rate")  #: [deg/s]
    width: Positive = default_of(T.UAV, "width")  #: [m]
    height: Positive = default_of(T.UAV, "height")  #: [m]
    clearance: NonNeg = default_of(T.UAV, "clearance")  #: [m]
    max_altitude: Positive = default_of(T.UAV, "max_altitude")  #: [m]

    @model_validator(mode="after")
    def _band(self) -> UAVSpec:
        if self.altitude > self.max_altitude:
            raise key_error(
                "altitude", f"{self.altitude:g} m is above max_altitude {self.max_altitude:g} m"
            )
        return self


FovDeg = Annotated[float, Field(gt=0, lt=180, allow_inf_nan=False)]


PositiveInt = Annotated[int, Field(gt=0)]


class CameraSpec(Strict):
    footprint_fov: FovDeg = default_of(T.Camera, "footprint_fov")  #: [deg]
    aspect: Positive = default_of(T.Camera, "aspect")  #: width / length
    front_fov: FovDeg = default_of(T.Camera, "front_fov")  #: φ [deg]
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
                raise key_error("model", f"{self.model!r} is not a known camera"
                            f"{suggest(self.model, [*names, *CAMERA_ALIASES])}; known: "
                            f"{', '.join(names)} (or give sensor_mm, focal_mm and image_px)")
            if given:
                raise key_error(given[0], "give camera.model or the camera's own sensor_mm, "
                            "focal_mm and image_px, not both")
        elif given and len(given) < 3:
            missing = [k for k in own if own[k] is None]
            raise key_error(missing[0], "sensor_mm, focal_mm and image_px go together (the camera's "
                        "sensor [mm], focal length [mm] and image size [px])")
        return self


Overlap = Annotated[float, Field(ge=0, lt=1, allow_inf_nan=False)]


class SurveySchema(Strict):
    """``survey:`` (SPEC §17): image overlaps of the survey camera (`eaoa.survey`)."""

    side_overlap: Overlap = default_of(T.Survey, "side_overlap")  #: S, in [0, 1)
    front_overlap: Overlap = default_of(T.Survey, "front_overlap")  #: F, in [0, 1)


class GridSchema(Strict):
    cell_width: Positive | None = default_of(T.GridSpec, "cell_width")  #: [m]
    cell_length: Positive | None = default_of(T.GridSpec, "cell_length")  #: [m]
    sweep_angle: Finite | Literal["auto"] | None = default_of(T.GridSpec, "sweep_angle")  #: [deg]
    min_coverage: Annotated[float, Field(gt=0, le=1, allow_inf_nan=False)] = default_of(
        T.GridSpec, "min_coverage"
    )
    start: str | None = default_of(T.GridSpec, "start")
    #: a cell centre: [x, y] in local metres, or {lat, lon} [deg]
    anchor: Point2 | LatLonSpec | None = None

    @field_validator("sweep_angle", mode="before")
    @classmethod
    def _angle(cls, v: Any) -> Any:
        if isinstance(v, str) and v != "auto":
            raise key_error("", f"{v!r} is not a number, 'auto' or null")
        return v

    @field_validator("start")
    @classmethod
    def _start(cls, v: str | None) -> str | None:
        if v is not None and v not in GRID_STARTS:
            raise key_error(
                "", f"{v!r} is not one of {', '.join(GRID_STARTS)}{suggest(v, GRID_STARTS)}"
            )
        return v

    @model_validator(mode="after")
    def _both(self) -> GridSchema:
        if (self.cell_width is None) != (self.cell_length is None):
            missing = "cell_length" if self.cell_length is None else "cell_width"
            raise key_error(missing, "give both cell_width and cell_length, or neither")
        return self


class FrameSchema(Strict):
    """``frame:``; ``h_max`` not given (or no ``frame:`` at all) follows the flight: the frame's
    top is ``uav.max_altitude`` (`ScenarioSpec.frame_top`, SPEC §14)."""

    h_min: NonNeg = default_of(T.FrameSpec, "h_min")  #: [m]
    h_max: Positive | None = None  #: [m]; None = uav.max_altitude
    width: Positive | None = default_of(T.FrameSpec, "width")  #: b override [m]
    max_growth: Annotated[int, Field(ge=0)] = default_of(T.FrameSpec, "max_growth")

    @model_validator(mode="after")
    def _order(self) -> FrameSchema:
        if self.h_max is not None and self.h_min >= self.h_max:
            raise key_error("h_max", f"h_min ({self.h_min:g}) must be < h_max ({self.h_max:g})")
        return self


class EnergySchema(BaseModel):
    """``{model: name, <param>: value, ...}`` (or the parameters under ``params:``)."""

    model_config = ConfigDict(frozen=True)

    model: str = default_of(T.EnergySpec, "model")
    params: dict[str, float | str] = Field(default_factory=dict)

    @model_validator(mode="before")
    @classmethod
    def _split(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            raise key_error("", f"must be a mapping, got {type(data).__name__}")
        data = dict(data)
        model = data.pop("model", default_of(T.EnergySpec, "model"))
        if not isinstance(model, str) or model not in ENERGY_PARAMS:
            hint = suggest(model, ENERGY_MODELS) if isinstance(model, str) else ""
            raise key_error(
                "model", f"{model!r} is not a valid model{hint}; valid: " + ", ".join(ENERGY_MODELS)
            )
        nested = data.pop("params", {})
        if not isinstance(nested, dict):
            raise key_error("params", "must be a mapping of parameter names to numbers")
        allowed = ENERGY_PARAMS[model]
        params: dict[str, float | str] = {}
        for prefix, source in (("params.", nested), ("", data)):
            for key, value in source.items():
                if key not in allowed:
                    valid = ", ".join(allowed) if allowed else "none"
                    raise key_error(
                        prefix + str(key),
                        f"not a parameter of energy model {model!r}"
                        f"{suggest(key, allowed)}; valid: {valid}",
                    )
                if key in ENERGY_TEXT_PARAMS.get(model, ()):
                    if not isinstance(value, str) or not value.strip():
                        raise key_error(prefix + key, f"must be a name or a file, got {value!r}")
                    params[key] = value
                    continue
                if isinstance(value, bool) or not isinstance(value, int | float):
                    raise key_error(prefix + key, f"must be a number, got {value!r}")
                if not math.isfinite(value) or value < 0:
                    raise key_error(prefix + key, f"must be a finite number >= 0, got {value!r}")
                params[key] = float(value)
        return {"model": model, "params": params}


#: Loc parts that name a union branch, not a key (dropped from error key paths).
UNION_TAGS = frozenset({"<list>", "<file>", "<one>", "<many>", *OBSTACLE_KINDS})


def _nfz_form(v: Any) -> str:
    return "<one>" if isinstance(v, dict) else "<many>"


NoFlyField = Annotated[
    Annotated[list[AreaSpec], Tag("<many>")] | Annotated[AreaSpec, Tag("<one>")],
    Discriminator(_nfz_form),
]


class TerrainSpec(Strict):
    """``terrain: {dtm: FILE}`` (SPEC §16, `eaoa.terrain.ground`): the real ground; the altitude,
    the frames, the ceiling and every check become heights above the ground below."""

    dtm: str  #: a DTM GeoTIFF (any CRS), or a LAS/LAZ cloud (its ground class)
    margin: NonNeg = 30.0  #: how far round the area (and home) the ground is read [m]
    resolution: Positive | None = None  #: [m]; default: the file's own (1 m for a cloud)
    crs: str | None = None  #: overrides (or supplies) the file's CRS
    ground_window: Positive = 40.0  #: opening window of a cloud without ground class [m]
    units: Units | None = Field(None, description=UNITS_DOC)


# --------------------------------------------------------------------------- the whole file


class ScenarioSpec(Strict):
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
            raise key_error(
                "uav.altitude",
                f"{uav.altitude:g} m is below frame.h_min {frame.h_min:g} m "
                "(must be in [h_min, max_altitude])",
            )
        if frame.h_max is None and frame.h_min >= uav.max_altitude:
            raise key_error(
                "frame.h_min",
                f"{frame.h_min:g} m must be below uav.max_altitude {uav.max_altitude:g} m "
                "(the frame's top when frame.h_max is not given)",
            )
        if frame.h_max is not None and frame.h_max > uav.max_altitude:
            raise key_error(
                "frame.h_max",
                f"{frame.h_max:g} m is above uav.max_altitude {uav.max_altitude:g} m",
            )
        if self.survey is not None:
            cam = self.camera
            if cam.model is None and cam.sensor_mm is None:
                raise key_error("survey", "needs a survey camera: camera: {model: NAME} (one of "
                            + ", ".join(_camera_names()) + ") or camera: {sensor_mm: [w, h], "
                            "focal_mm: f, image_px: [w, h]}")
            for k in ("cell_width", "cell_length"):
                if getattr(self.grid, k) is not None:
                    raise key_error(f"grid.{k}", "the survey sets the cells ((1 - side_overlap)·W x "
                                "(1 - front_overlap)·L of the camera's images): give survey: or "
                                "grid cell sizes, not both")
        return self

    def no_fly_list(self) -> list[AreaSpec]:
        """The no-fly zones as a list (a single mapping is accepted for one zone)."""
        z = self.no_fly_zones
        return [z] if isinstance(z, AreaSpec) else list(z)
