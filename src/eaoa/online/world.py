"""The true world of an online flight (SPEC §19).

- the scenario's obstacles (the planner's map), each moved by a horizontal offset drawn from
  N(0, σ²) per axis, σ = ``--map-error`` [m], seeded (raster blocks of a DSM or a lidar cloud are
  measured, not modelled, and stay where they are);
- ``--unknown FILE``: pop-up obstacles the plan never saw;
- ``--moving FILE``: solids that move rigidly in x, y — ``velocity: [vx, vy]`` [m/s] from t = 0,
  or ``track: [[t, x, y], ...]`` (seconds from lift-off; the solid's reference point — a box's
  footprint centroid, the x, y of the other solids — follows the polyline, held at its ends).

Both files are YAML/JSON ``{obstacles: [...]}`` in the scenario's obstacle syntax (SPEC §3; local
metres of the scenario's frame), read by the scenario loader's own builders; a source
(``source: dsm|lidar|osm``) cannot be a pop-up or a moving obstacle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import ValidationError

from eaoa.errors import ScenarioError, UserInputError
from eaoa.scenario.context import Fail, LoadContext
from eaoa.scenario.obstacles import OBSTACLE_ADAPTER
from eaoa.scenario.obstacles import solids as build_solids
from eaoa.scene.common import BatchedSolid, conforms
from eaoa.scene.solids import Box

__all__ = ["MovingObstacle", "World", "build_world", "obstacles_of", "read_obstacle_file", "shifted"]


# --------------------------------------------------------------------------- moving solids


def reference_xy(solid: Any) -> tuple[float, float]:
    """The point of a solid that a ``track`` moves: a box's footprint centroid, else (x, y)."""
    if isinstance(solid, Box):
        c = solid._polygon.centroid
        return float(c.x), float(c.y)
    return float(solid.x), float(solid.y)


def shifted(solid: Any, dx: float, dy: float) -> Any:
    """The same solid moved horizontally by (dx, dy) [m] (raster blocks are returned as they are)."""
    if (dx == 0.0 and dy == 0.0) or conforms(solid, BatchedSolid):
        return solid
    if isinstance(solid, Box):
        fp = tuple((float(x) + dx, float(y) + dy) for x, y in solid.footprint_xy)
        return replace(solid, footprint_xy=fp)
    return replace(solid, x=float(solid.x) + dx, y=float(solid.y) + dy)


@dataclass(frozen=True, eq=False)
class MovingObstacle:
    """A solid moving rigidly in x, y: ``velocity`` (2,) [m/s] or ``track`` (K, 3) rows
    (t [s], x, y [m]) of its reference point, held at the ends."""

    solid: Any
    velocity: tuple[float, float] | None = None
    track: np.ndarray | None = None

    def offset(self, t: Any) -> np.ndarray:
        """(…, 2) horizontal displacement from the solid as written at time(s) ``t`` [s]."""
        t = np.asarray(t, dtype=float)
        if self.velocity is not None:
            return t[..., None] * np.asarray(self.velocity, dtype=float)
        tr = self.track
        rx, ry = reference_xy(self.solid)
        x = np.interp(t, tr[:, 0], tr[:, 1]) - rx
        y = np.interp(t, tr[:, 0], tr[:, 2]) - ry
        return np.stack([x, y], axis=-1)

    def velocity_at(self, t: float) -> np.ndarray:
        """(2,) velocity at time t [m/s] (0 outside a track's time span)."""
        if self.velocity is not None:
            return np.asarray(self.velocity, dtype=float)
        tr = self.track
        k = np.searchsorted(tr[:, 0], t, side="right") - 1
        if k < 0 or k >= len(tr) - 1:
            return np.zeros(2)
        dt = tr[k + 1, 0] - tr[k, 0]
        return (tr[k + 1, 1:] - tr[k, 1:]) / dt if dt > 0 else np.zeros(2)

    def distance(self, points: Any, t: Any) -> np.ndarray:
        """Distance from each point (N, 3) to the solid where it is at time t[i] [m]: the
        solid's own distance, evaluated in its frame (points moved back by the offset)."""
        p = np.asarray(points, dtype=float).reshape(-1, 3).copy()
        off = self.offset(np.broadcast_to(np.asarray(t, dtype=float), (len(p),)))
        p[:, :2] -= off
        return self.solid.distance(p)


@dataclass(frozen=True, eq=False)
class World:
    """The true world: static solids (the displaced map and the pop-ups) and moving ones."""

    static: tuple[Any, ...]
    moving: tuple[MovingObstacle, ...] = ()
    map_offsets: np.ndarray | None = None  #: (M, 2) the offset given to each map obstacle [m]
    n_unknown: int = 0

    def placed(self, t: float) -> list[tuple[Any, tuple[float, float]]]:
        """(solid, (dx, dy)) pairs at time t, what the camera renders."""
        out = [(s, (0.0, 0.0)) for s in self.static]
        for m in self.moving:
            dx, dy = m.offset(t)
            out.append((m.solid, (float(dx), float(dy))))
        return out

    def clearance(self, samples: np.ndarray) -> np.ndarray:
        """(N,) least distance of each flown sample (t, x, y, z) to any true solid (moving ones
        where they are at the sample's time), each solid's own distance [m]; inf without any."""
        s = np.asarray(samples, dtype=float).reshape(-1, 4)
        out = np.full(len(s), np.inf)
        if self.static:
            from eaoa.scene.index import Scene

            out = np.minimum(out, Scene(self.static).point_clearance(s[:, 1:]))
        for m in self.moving:
            out = np.minimum(out, m.distance(s[:, 1:], s[:, 0]))
        return out


# --------------------------------------------------------------------------- the files


def _fail(path: Path, where: str, msg: str) -> ScenarioError:
    return ScenarioError(f"{path}: {where}: {msg}" if where else f"{path}: {msg}")


def _number_pair(v: Any) -> bool:
    return (isinstance(v, list | tuple) and len(v) == 2
            and all(isinstance(x, int | float) and not isinstance(x, bool) and math.isfinite(x)
                    for x in v))


def _track(path: Path, where: str, v: Any) -> np.ndarray:
    if not isinstance(v, list | tuple) or len(v) < 1:
        raise _fail(path, where, "track must be a list of [t, x, y] rows")
    rows = []
    for k, r in enumerate(v):
        if not (isinstance(r, list | tuple) and len(r) == 3 and all(
                isinstance(x, int | float) and not isinstance(x, bool) and math.isfinite(x)
                for x in r)):
            raise _fail(path, f"{where}[{k}]", f"a track row is [t, x, y] (finite numbers), got {r!r}")
        rows.append([float(x) for x in r])
    tr = np.array(rows)
    if np.any(np.diff(tr[:, 0]) <= 0):
        raise _fail(path, where, "track times must increase strictly")
    if tr[0, 0] < 0:
        raise _fail(path, where, f"track times are seconds from lift-off (>= 0), got {tr[0, 0]:g}")
    return tr


def read_obstacle_file(path: str | Path, *, moving: bool) -> list[Any]:
    """The obstacles of an ``--unknown`` (``moving`` False: solids) or ``--moving`` file
    (`MovingObstacle` each); `ScenarioError` naming the file and the key on any fault."""
    from eaoa.scenario.document import read_document

    p = Path(path)
    doc = read_document(p)
    extra = sorted(set(doc) - {"obstacles"})
    if extra:
        raise _fail(p, extra[0], "unknown key (the file holds obstacles: [...] only)")
    items = doc.get("obstacles")
    if not isinstance(items, list):
        raise _fail(p, "obstacles", "must be a list of obstacles")
    return obstacles_of(items, p, moving=moving)


def obstacles_of(items: list, where: Path, *, moving: bool) -> list[Any]:
    """The obstacles of a list of specs, as an ``--unknown`` or ``--moving`` file holds them
    (`read_obstacle_file`); errors name ``where`` (relative mesh files resolve against it)."""
    from eaoa.scenario.document import format_validation_error

    p = Path(where)
    ctx = LoadContext(p)
    out: list[Any] = []
    for k, raw in enumerate(items):
        key = f"obstacles[{k}]"
        if not isinstance(raw, dict):
            raise _fail(p, key, f"an obstacle is a mapping with a type, got {raw!r}")
        item = dict(raw)
        if "source" in item:
            raise _fail(p, f"{key}.source", "a source of obstacles cannot be a pop-up or a "
                        "moving obstacle: give solids (box, cylinder, tree, palm, plate, mesh)")
        vel, track = item.pop("velocity", None), item.pop("track", None)
        if not moving and (vel is not None or track is not None):
            raise _fail(p, f"{key}.{'velocity' if vel is not None else 'track'}",
                        "a pop-up does not move: put moving obstacles in --moving")
        if moving:
            if (vel is None) == (track is None):
                raise _fail(p, key, "a moving obstacle needs velocity: [vx, vy] or "
                            "track: [[t, x, y], ...] (one of them)")
            if vel is not None and not _number_pair(vel):
                raise _fail(p, f"{key}.velocity", f"must be [vx, vy] in m/s, got {vel!r}")
        try:
            spec = OBSTACLE_ADAPTER.validate_python(item)
        except ValidationError as e:
            raise ScenarioError(f"{p}: {format_validation_error(e, ['obstacles', k])}") from None
        try:
            solids = build_solids(spec, ctx, key)
        except Fail as f:
            raise _fail(p, f.key, f.msg) from None
        for s in solids:
            if not moving:
                out.append(s)
            elif vel is not None:
                out.append(MovingObstacle(s, velocity=(float(vel[0]), float(vel[1]))))
            else:
                out.append(MovingObstacle(s, track=_track(p, f"{key}.track", track)))
    return out


def build_world(scenario, *, map_error: float = 0.0, unknown: str | Path | list | None = None,
                moving: str | Path | list | None = None, seed: int = 0) -> World:
    """The true world of ``scenario`` (see the module docstring). ``unknown`` and ``moving``:
    a file (`read_obstacle_file`) or its list of obstacle specs (`obstacles_of`)."""
    if not (math.isfinite(map_error) and map_error >= 0):
        raise UserInputError(f"--map-error: must be a finite number >= 0 m, got {map_error!r}")
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), 19, 1]))
    known = list(scenario.obstacles)
    off = rng.normal(0.0, 1.0, size=(len(known), 2)) * float(map_error)
    static = [shifted(s, float(dx), float(dy)) for s, (dx, dy) in zip(known, off, strict=True)]
    pop = _given(unknown, "unknown", moving=False)
    mov = _given(moving, "moving", moving=True)
    return World(tuple(static + pop), tuple(mov), off, len(pop))


def _given(source: str | Path | list | None, name: str, *, moving: bool) -> list[Any]:
    if not source:
        return []
    if isinstance(source, list):
        return obstacles_of(source, Path(f"<{name}>"), moving=moving)
    return read_obstacle_file(source, moving=moving)
