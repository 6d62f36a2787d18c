"""The resolved scenario: everything in the local frame [m], validated, frozen.

The YAML/JSON schema (SPEC §9) lives in `eaoa.scenario.schema`; `eaoa.scenario.load` turns a
file into this value.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

from shapely.geometry import Polygon

from eaoa.energy import EnergyBreakdown, EnergyModel, get_model
from eaoa.kinematics import completion_time, turn_angles
from eaoa.scene.solids import Obstacle
from eaoa.terrain.ground import FLAT_GROUND, FlatGround, Ground

__all__ = ["UAV", "AirFigures", "Camera", "EnergySpec", "FrameSpec", "GridSpec", "Origin", "Scenario",
           "Survey"]


@dataclass(frozen=True)
class UAV:
    altitude: float = 10.5  #: nominal flight height H [m]
    speed: float = 8.0  #: v [m/s]
    rotation_rate: float = 30.0  #: ω [deg/s]
    width: float = 0.69  #: W, across [m]
    height: float = 0.375  #: L, up [m]
    clearance: float = 0.5  #: least distance kept from every obstacle [m]
    max_altitude: float = 30.0  #: top of the altitude band [m]


@dataclass(frozen=True)
class Camera:
    footprint_fov: float = 62.0  #: downward camera field of view [deg]
    aspect: float = 1.45  #: k = width / length of the inscribed cell
    front_fov: float = 62.0  #: φ, front camera angle (Eq. 1–2) [deg]
    #: a survey camera (SPEC §17, `eaoa.survey`): a name of `eaoa.survey.CAMERAS`, or the
    #: sensor (w, h) [mm], focal length [mm] and image (w, h) [px]; None = the footprint only
    model: str | None = None
    sensor_mm: tuple[float, float] | None = None
    focal_mm: float | None = None
    image_px: tuple[int, int] | None = None


@dataclass(frozen=True)
class Survey:
    """``survey:`` (SPEC §17): the overlaps of the survey camera's images (`eaoa.survey`)."""

    side_overlap: float = 0.7  #: S, between neighbouring lines' images, in [0, 1)
    front_overlap: float = 0.8  #: F, between consecutive photos, in [0, 1)


@dataclass(frozen=True)
class GridSpec:
    cell_width: float | None = None  #: across track [m]; None = from the camera (SPEC §2)
    cell_length: float | None = None  #: along track [m]
    sweep_angle: float | str | None = None  #: [deg] CCW from east; None = longest side; "auto"
    min_coverage: float = 0.1  #: least fraction of a cell inside the area to keep it
    start: str | None = None  #: optional fixed start corner, e.g. "sw" (None = least energy)
    #: a point that is a cell centre [m] (e.g. another planner's grid); None = the grid starts
    #: at the corner of the area's bounding rectangle
    anchor: tuple[float, float] | None = None


@dataclass(frozen=True)
class FrameSpec:
    h_min: float = 0.0  #: [m]
    h_max: float = 15.0  #: [m]
    width: float | None = None  #: b override [m]; None = Eq. 1–2
    max_growth: int = 3


@dataclass(frozen=True)
class EnergySpec:
    model: str = "linear"
    params: dict[str, float | str] = field(default_factory=dict)  #: e.g. {"lambda": .., "gamma": ..}


@dataclass(frozen=True)
class Origin:
    lat: float  #: [deg]
    lon: float  #: [deg]
    alt: float = 0.0  #: home altitude above mean sea level [m]


@dataclass(frozen=True)
class AirFigures:
    """A path as the vehicle flies it over the scenario's ground (`Scenario.air_figures`)."""

    length_m: float  #: T [m], along the ground over real terrain (its climbs count)
    turn_deg: float  #: ΣΦ [deg] (Eq. 9–10)
    time_s: float  #: τ = T/v + ΣΦ/ω [s] (Eq. 11)
    energy: EnergyBreakdown  #: under the energy model [kJ]


@dataclass(frozen=True, eq=False)
class Scenario:
    """A validated scenario in the local frame (x east, y north, z up) [m].

    ``projection_origin`` is the lon/lat of local (0, 0) (the azimuthal equidistant projection
    centre, SPEC §1); ``home`` is the take-off point used by exports. Both are None for a
    local-metre scenario without ``origin``. ``warnings`` are the loader's (SPEC §14: zones or
    obstacles wholly outside the area, local positions without a home...).
    """

    name: str
    area: Polygon
    no_fly_zones: tuple[Polygon, ...] = ()
    obstacles: tuple[Obstacle, ...] = ()
    uav: UAV = field(default_factory=UAV)
    camera: Camera = field(default_factory=Camera)
    grid: GridSpec = field(default_factory=GridSpec)
    frame: FrameSpec = field(default_factory=FrameSpec)
    energy: EnergySpec = field(default_factory=EnergySpec)
    projection_origin: Origin | None = None
    home: Origin | None = None
    home_xy: tuple[float, float] = (0.0, 0.0)  #: home in the local frame [m]
    description: str = ""
    extra: dict[str, Any] = field(default_factory=dict)  #: keys added beyond SPEC §9
    #: what the loader found worth a word but not a refusal (SPEC §14), one line each
    warnings: tuple[str, ...] = ()
    #: the real ground (`eaoa.terrain.ground.Ground`, SPEC §16 ``terrain:``): z is then the
    #: height above the ground below (x, y); None = flat ground at home (SPEC §1). Ask
    #: `ground` instead, which is flat ground too.
    terrain: Ground | None = None
    #: the survey (SPEC §17, `eaoa.survey`): cells, lines, trigger and coverage from the
    #: camera's images; None = the paper's footprint model (SPEC §2)
    survey: Survey | None = None
    #: per OSM source, how many buildings each height rule gave
    #: (`eaoa.terrain.osm.BuildingHeights`; ``plan`` prints them, ``plan --json`` lists them)
    building_heights: tuple[Any, ...] = ()

    @cached_property
    def energy_model(self) -> EnergyModel:
        """The energy model of ``energy`` (SPEC §9, `eaoa.energy.get_model`), built once."""
        return get_model(self.energy.model, self.energy.params)

    def air_figures(self, path: Any, model: EnergyModel | None = None) -> AirFigures:
        """The length, turns, completion time (Eq. 9–11) and energy of ``path`` (a
        `eaoa.path.Path`) flown along the ground (SPEC §16: over a DTM its climbs count) at
        ``uav.speed`` turning at ``uav.rotation_rate``, priced by ``model`` (default
        `energy_model`)."""
        air = self.ground.flown(path.merged()).merged()
        length = air.length_m
        turns = float(turn_angles(air.points).sum())
        u = self.uav
        return AirFigures(
            length_m=float(length), turn_deg=turns,
            time_s=completion_time(length, turns, u.speed, u.rotation_rate),
            energy=(model or self.energy_model).breakdown(air, u.speed, u.rotation_rate))

    @property
    def ground(self) -> Ground | FlatGround:
        """The ground the heights stand on: ``terrain``, else the flat ground at home
        (`eaoa.terrain.ground.FLAT_GROUND`, a null object with the same methods)."""
        return FLAT_GROUND if self.terrain is None else self.terrain
