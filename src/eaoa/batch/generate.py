"""Real-field-like scenes for batch evaluation (SPEC §15): a real field polygon, seeded obstacles.

A scene is drawn from a field (a built-in scenario's area, or any GeoJSON / KML / QGC WPL
polygon file) and ONE integer seed (numpy's PCG64), so any scene is reproduced by
``(field, seed, options)`` alone and written as an ordinary scenario document (local metres,
``origin`` = the field's projection centre, so the scene exports like any other).

What is drawn, per scene (every range below is a `GenerateOptions` field):

- the field, rotated about its centroid by a uniform angle and scaled by a factor in ``scale``;
- the UAV: altitude H, clearance, ceiling (``max_altitude``) above H; cell sizes; the sweep
  angle (explicit 60 %, the longest side 35 %, ``auto`` 5 %);
- 0–2 rectangular no-fly zones inside the field (``no_fly``);
- ``obstacles.count`` obstacles of the kinds in ``obstacles.kinds`` (weights), placed where they
  matter — on sweep lines, at line ends (the virtual A/A″ of the walk), along the track over
  several cells (a long building), between two sweep lines (in a transition's way), beside a
  no-fly zone, in clusters, overlapping each other, on the field's edge — at heights below, at and
  above the flight level and above the ceiling (``obstacles.heights``, weights).

Obstacles are placed on phase 1's own cells, so generation runs phase 1 once per scene.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from shapely import affinity
from shapely.geometry import Polygon

from eaoa.errors import UserInputError
from eaoa.scenario.load import load_scenario, parse_scenario
from eaoa.scenario.types import Scenario
from eaoa.topview.plan import plan_coverage

__all__ = ["Field", "GenerateOptions", "ObstacleMix", "generate_scene", "load_field"]

#: where an obstacle is put (weights): on a sweep line, at a line end, a long building along
#: the track, between two sweep lines, beside a no-fly zone, a cluster, overlapping another,
#: on the field's edge
PLACES = ("line", "line_end", "along", "transition", "zone", "cluster", "overlap", "edge")


@dataclass(frozen=True)
class ObstacleMix:
    """What obstacles a scene gets."""

    count: tuple[int, int] = (0, 15)  #: least and most obstacles per scene
    kinds: dict[str, float] = field(default_factory=lambda: {
        "box": 1.0, "cylinder": 1.0, "tree": 1.0, "palm": 1.0, "plate": 1.0})
    #: weights of the height classes: well below H, around H, above H under the ceiling,
    #: above the ceiling
    heights: dict[str, float] = field(default_factory=lambda: {
        "below": 0.2, "at": 0.35, "above": 0.3, "over_ceiling": 0.15})
    places: dict[str, float] = field(default_factory=lambda: {
        "line": 0.3, "line_end": 0.13, "along": 0.1, "transition": 0.1, "zone": 0.08,
        "cluster": 0.1, "overlap": 0.09, "edge": 0.1})


@dataclass(frozen=True)
class GenerateOptions:
    """Ranges of the drawn parameters (uniform unless said otherwise)."""

    obstacles: ObstacleMix = field(default_factory=ObstacleMix)
    scale: tuple[float, float] = (0.6, 1.6)  #: factor on the field's size
    rotate: bool = True  #: rotate the field about its centroid by a uniform angle
    altitude: tuple[float, float] = (8.0, 15.0)  #: H [m]
    clearance: tuple[float, float] = (0.3, 1.0)  #: [m]
    ceiling_above: tuple[float, float] = (5.0, 25.0)  #: max_altitude − H [m]
    cell_width: tuple[float, float] = (10.0, 25.0)  #: [m]
    cell_length: tuple[float, float] = (8.0, 20.0)  #: [m]
    no_fly: tuple[float, float] = (0.5, 0.2)  #: P(no zone), P(two zones); else one


@dataclass(frozen=True, eq=False)
class Field:
    """A real field to draw scenes on: its polygon in local metres and where that is."""

    name: str
    polygon: Polygon  #: local metres, x east, y north [m]
    origin: dict[str, float] | None  #: {"lat", "lon", "alt"} of local (0, 0), or None


def load_field(source: str | Path) -> Field:
    """A field from a built-in scenario name, a scenario file, or a polygon file.

    Polygon files (``.geojson``/``.json``, ``.kml``, ``.waypoints``) are read by the scenario
    loader, so they are projected exactly as a scenario's ``area: {file: ...}`` is.
    """
    text = str(source)
    suffix = Path(text).suffix.lower()
    if suffix in (".geojson", ".json", ".kml", ".waypoints", ".txt", ".plan"):
        path = Path(text).resolve()
        if not path.exists():
            raise UserInputError(f"{text}: no such field file")
        sc = parse_scenario({"area": {"file": str(path)}}, path.with_suffix(".yaml"), name=path.stem)
    else:
        sc = load_scenario(text)
    return _field_of(sc)


def _field_of(sc: Scenario) -> Field:
    o = sc.projection_origin
    home_alt = sc.home.alt if sc.home is not None else (o.alt if o is not None else 0.0)
    origin = None if o is None else {"lat": o.lat, "lon": o.lon, "alt": float(home_alt)}
    return Field(sc.name, sc.area, origin)


def _ring(poly: Polygon) -> list[list[float]]:
    return [[round(float(x), 3), round(float(y), 3)] for x, y in list(poly.exterior.coords)[:-1]]


def _weighted(rng: np.random.Generator, weights: dict[str, float]) -> str:
    names = list(weights)
    p = np.array([float(weights[k]) for k in names])
    return str(names[int(rng.choice(len(names), p=p / p.sum()))])


def _rect(c, w: float, h: float, t: float) -> Polygon:
    box = np.array([[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2]])
    rot = np.array([[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]])
    return Polygon(box @ rot.T + np.asarray(c, dtype=float))


def _zones(rng: np.random.Generator, area: Polygon, n: int) -> list[Polygon]:
    out: list[Polygon] = []
    inner = area.buffer(-5.0)
    minx, miny, maxx, maxy = area.bounds
    size = math.sqrt(area.area)
    for _ in range(20 * n):
        if len(out) == n or inner.is_empty:
            break
        c = rng.uniform([minx, miny], [maxx, maxy])
        w, h = rng.uniform(0.05, 0.2, 2) * size
        zone = _rect(c, w, h, rng.uniform(0, math.pi))
        if inner.contains(zone) and not any(zone.intersects(z) for z in out):
            out.append(zone)
    return out


def _height(rng: np.random.Generator, mix: ObstacleMix, H: float, ceiling: float) -> float:
    kind = _weighted(rng, mix.heights)
    if kind == "below":
        return float(rng.uniform(1.5, max(H - 3.0, 2.0)))
    if kind == "at":
        return float(rng.uniform(H - 1.5, H + 2.5))
    if kind == "above":
        return float(rng.uniform(H + 2.5, max(ceiling - 1.0, H + 3.0)))
    return float(rng.uniform(ceiling + 0.5, ceiling + 20.0))


def _obstacle(rng, mix: ObstacleMix, xy, H: float, ceiling: float, name: str,
              along: tuple[np.ndarray, float] | None = None) -> dict[str, Any]:
    x, y = round(float(xy[0]), 3), round(float(xy[1]), 3)
    top = round(_height(rng, mix, H, ceiling), 3)
    kind = "box" if along is not None else _weighted(rng, mix.kinds)
    if kind == "box":
        if along is not None:
            u, length = along
            width, yaw = float(rng.uniform(3, 10)), math.degrees(math.atan2(u[1], u[0]))
        else:
            length, width = (float(v) for v in rng.uniform(2, 20, 2))
            yaw = float(rng.uniform(0, 180))
        return {"type": "box", "name": name, "x": x, "y": y, "length": round(float(length), 3),
                "width": round(width, 3), "yaw": round(yaw, 3), "base": 0.0, "top": top}
    if kind == "cylinder":
        return {"type": "cylinder", "name": name, "x": x, "y": y,
                "radius": round(float(rng.uniform(0.1, 2.0)), 3), "base": 0.0, "top": top}
    if kind in ("tree", "palm"):
        crown = float(rng.uniform(1.0, 5.0 if kind == "tree" else 4.0))
        return {"type": kind, "name": name, "x": x, "y": y, "top": top,
                "trunk_radius": round(float(rng.uniform(0.1, 0.5)), 3),
                "crown_radius": round(crown, 3),
                "crown_base": round(float(rng.uniform(0.2, 0.8)) * top, 3)}
    bottom = min(float(rng.uniform(0.5, max(top - 1.0, 0.6))), top - 0.5)
    doc = {"type": "plate", "name": name, "x": x, "y": y,
           "width": round(float(rng.uniform(2, 8)), 3),
           "thickness": round(float(rng.uniform(0.1, 0.4)), 3),
           "yaw": round(float(rng.uniform(0, 180)), 3), "bottom": round(bottom, 3), "top": top}
    if rng.random() < 0.6:
        half = round(0.4 * doc["width"], 3)
        doc.update(posts=[-half, half], post_radius=0.08)
    return doc


#: room kept round the take-off column at home, beyond the clearance [m]
HOME_ROOM = 0.5


def generate_scene(fld: Field, seed: int, options: GenerateOptions | None = None,
                   name: str | None = None) -> dict[str, Any]:
    """The scenario document of scene ``seed`` on field ``fld`` (module doc)."""
    opt = options or GenerateOptions()
    rng = np.random.default_rng(seed)
    area = fld.polygon
    if opt.rotate:
        area = affinity.rotate(area, float(rng.uniform(0, 360)), origin="centroid")
    s = float(rng.uniform(*opt.scale))
    area = affinity.scale(area, s, s, origin="centroid")
    area = shapely.set_precision(area, 1e-3)
    if not area.is_valid:  # pragma: no cover - rounding a valid field barely moves it
        area = area.buffer(0)
    H = float(rng.uniform(*opt.altitude))
    ceiling = H + float(rng.uniform(*opt.ceiling_above))
    r = rng.random()
    sweep = round(float(rng.uniform(0, 180)), 3) if r < 0.6 else (None if r < 0.95 else "auto")
    p0, p2 = opt.no_fly
    u = rng.random()
    zones = _zones(rng, area, 0 if u < p0 else (2 if u > 1.0 - p2 else 1))
    if fld.origin is not None:  # home (local (0, 0)) is never in a zone (SPEC §14 refuses it)
        room = shapely.Point(0.0, 0.0).buffer(opt.clearance[1] + HOME_ROOM)
        zones = [z for z in zones if not z.intersects(room)]
    doc: dict[str, Any] = {
        "name": name or f"{fld.name}-{seed}",
        "description": f"generated on {fld.name}, seed {seed}",
        "area": {"polygon": _ring(area)},
        "uav": {"altitude": round(H, 3), "clearance": round(float(rng.uniform(*opt.clearance)), 3),
                "max_altitude": round(ceiling, 3)},
        "grid": {"cell_width": round(float(rng.uniform(*opt.cell_width)), 3),
                 "cell_length": round(float(rng.uniform(*opt.cell_length)), 3),
                 "sweep_angle": sweep},
        "frame": {"h_min": 0.0, "h_max": round(min(max(15.0, H + 3.0), ceiling), 3)},
        "extra": {"generator": {"field": fld.name, "seed": int(seed)}},
    }
    if zones:
        doc["no_fly_zones"] = [{"polygon": _ring(z)} for z in zones]
    if fld.origin is not None:
        doc["origin"] = dict(fld.origin)
    doc["obstacles"] = _obstacles(rng, opt.obstacles, doc, area, zones, H, ceiling)
    if fld.origin is not None:
        _keep_home_free(doc)
    return doc


def _keep_home_free(doc: dict[str, Any]) -> None:
    """Drop the drawn obstacles that would leave home (local (0, 0), the field's origin) no
    vertical take-off (SPEC §14 refuses such a home; the zones round it are dropped as drawn):
    a scene is a flight a pilot could make. Done after every draw, so the other obstacles stay
    as seeded."""
    sc = parse_scenario(doc, Path("generated.yaml"))
    H, c = float(sc.uav.altitude), float(sc.uav.clearance)
    foot, top = np.zeros((1, 3)), np.array([[0.0, 0.0, H]])
    if len(sc.obstacles) == len(doc["obstacles"]):
        doc["obstacles"] = [d for d, ob in zip(doc["obstacles"], sc.obstacles, strict=True)
                            if float(ob.segment_distance(foot, top)[0]) >= c + HOME_ROOM]


def _obstacles(rng, mix: ObstacleMix, doc, area: Polygon, zones, H: float, ceiling: float):
    n = int(rng.integers(mix.count[0], mix.count[1] + 1))
    if n == 0:
        return []
    cov = plan_coverage(parse_scenario({**doc, "obstacles": []}, Path("generated.yaml")))
    if len(cov.cells) == 0:
        return []
    g = cov.grid
    centres = g.centres(cov.cells[:, 0], cov.cells[:, 1]).reshape(-1, 2)
    lines = cov.line.astype(int)
    u, w = np.asarray(g.u), np.asarray(g.w)
    line_ends = np.flatnonzero(np.diff(np.r_[-1, lines, -2]) != 0)
    line_ends = line_ends[line_ends < len(centres)]
    switches = np.flatnonzero(np.diff(lines) != 0)
    boundary = area.exterior
    out: list[dict[str, Any]] = []
    placed: list[np.ndarray] = []
    for k in range(n):
        place = _weighted(rng, mix.places)
        i = int(rng.integers(len(centres)))
        along = None
        jitter = rng.normal(0, 0.25 * g.cell_width) * w
        if place == "line":
            xy = centres[i] + rng.uniform(-0.5, 0.5) * g.cell_length * u
        elif place == "line_end":
            xy = centres[int(rng.choice(line_ends))]
        elif place == "along":
            cells = int(rng.integers(2, 5))
            xy = centres[i] + 0.5 * (cells - 1) * g.cell_length * u
            along, jitter = (u, cells * g.cell_length + float(rng.uniform(-2, 2))), 0 * jitter
        elif place == "transition" and len(switches):
            j = int(rng.choice(switches))
            xy, jitter = 0.5 * (centres[j] + centres[j + 1]), 0 * jitter
        elif place == "zone" and zones:
            ring = np.asarray(zones[int(rng.integers(len(zones)))].exterior.coords)[:-1]
            xy, jitter = ring[int(rng.integers(len(ring)))] + rng.normal(0, 3.0, 2), 0 * jitter
        elif place == "cluster" and placed:
            xy, jitter = placed[int(rng.integers(len(placed)))] + rng.normal(0, 6.0, 2), 0 * jitter
        elif place == "overlap" and placed:
            xy, jitter = placed[int(rng.integers(len(placed)))] + rng.normal(0, 2.0, 2), 0 * jitter
        elif place == "edge":
            p = boundary.interpolate(float(rng.uniform(0, boundary.length)))
            xy, jitter = np.array([p.x, p.y]), 0 * jitter
        else:
            xy = centres[i]
        xy = np.asarray(xy, dtype=float) + jitter
        placed.append(xy)
        out.append(_obstacle(rng, mix, xy, H, ceiling, f"ob{k}", along))
    return out
