"""The ``obstacles:`` items of a scenario file (SPEC §3, §9, §16) as strict pydantic models: one
spec per solid kind and per source, tagged by ``type`` (or ``source``) in `OBSTACLE_KINDS`;
`eaoa.scenario.obstacles` builds their solids. Part of `eaoa.scenario.schema`, which re-exports
every name.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Annotated, Any, Literal, Union

import numpy as np
from pydantic import Discriminator, Field, Tag, model_validator

from eaoa.scenario.fields import Finite, NonNeg, Point2, Positive, Strict, key_error

__all__ = [
    "OBSTACLE_KINDS",
    "OBSTACLE_SOURCES",
    "OBSTACLE_TYPES",
    "PALM_CROWN_DEPTH",
    "PALM_CROWN_RADIUS",
    "PALM_TRUNK_RADIUS",
    "PLATE_THICKNESS",
    "TREE_FRACTIONS",
    "UNITS_DOC",
    "BoxSpec",
    "CylinderSpec",
    "DsmSourceSpec",
    "LidarSourceSpec",
    "MeshSpec",
    "ObstacleFileSpec",
    "ObstacleSpec",
    "ObstaclesField",
    "OsmSourceSpec",
    "PalmSpec",
    "PlateSpec",
    "TreeSpec",
    "Units",
    "obstacle_tag",
]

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





Move = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]


def _moved_point(move: Move, x: float, y: float, yaw_deg: float) -> tuple[float, float, float]:
    """(x, y, yaw) [m, m, deg] carried by ``move``: the yaw follows a point 1 m along it."""
    a = math.radians(yaw_deg)
    xs, ys = move(np.array([x, x + math.cos(a)]), np.array([y, y + math.sin(a)]))
    yaw = math.degrees(math.atan2(ys[1] - ys[0], xs[1] - xs[0]))
    return float(xs[0]), float(ys[0]), yaw


class _ObstacleBase(Strict):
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
                raise key_error(given[0], "give either 'footprint' or the centre form, not both")
            if len(self.footprint) < 3:
                raise key_error("footprint", f"needs at least 3 vertices, got {len(self.footprint)}")
        else:
            missing = [k for k, v in centre.items() if v is None]
            if missing:
                raise key_error(
                    missing[0] if len(missing) == 1 else "",
                    f"missing {', '.join(missing)}: give 'footprint' or all of x, y, length, "
                    "width (and yaw)",
                )
        if self.top <= self.base:
            raise key_error("top", f"top ({self.top:g}) must be > base ({self.base:g})")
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
            raise key_error("top", f"top ({self.top:g}) must be > base ({self.base:g})")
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
                raise key_error(k, f"the default {v:g} m for top {top:g} m is negative; give {k}")
        return {**data, **filled}

    @model_validator(mode="after")
    def _crown(self) -> TreeSpec:
        if self.crown_base >= self.top:
            raise key_error(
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
            raise key_error("top", f"top ({self.top:g}) must be > bottom ({self.bottom:g})")
        for i, p in enumerate(self.posts):
            if abs(p) > self.width / 2:
                raise key_error(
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
UNITS_DOC = (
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
    units: Units | None = Field(None, description=UNITS_DOC)  #: of file and dtm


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
    units: Units | None = Field(None, description=UNITS_DOC)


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
#: `eaoa.scenario.obstacles.OBSTACLE_BUILDERS`).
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


class ObstacleFileSpec(Strict):
    """``obstacles: {file: obstacles.geojson}`` — a GeoJSON FeatureCollection in lon/lat."""

    file: str


def _obstacles_form(v: Any) -> str:
    return "<file>" if isinstance(v, dict) else "<list>"


ObstaclesField = Annotated[
    Annotated[list[ObstacleSpec], Tag("<list>")] | Annotated[ObstacleFileSpec, Tag("<file>")],
    Discriminator(_obstacles_form),
]
