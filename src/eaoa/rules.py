"""The rules of SPEC §8 that every new segment of a plan keeps, as the planners check them
(`PathChecker`): clearance from every solid (through the `eaoa.scene.index.Scene` index), no
no-fly zone entered (`eaoa.topview.router.NoFlyRouter`), the altitude band, and the fence of
SPEC §14.

It sits below the planners: phase 2 (`eaoa.planners.detour`, `eaoa.planners.walk`), the whole
flight (`eaoa.planners.whole_flight`) and the flown corners (`eaoa.flight.clearance`, through
`eaoa.flown`) judge their segments with the same object. `eaoa.check` judges the finished
plans independently of it.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from shapely.geometry import Polygon

from eaoa.scene.index import Scene
from eaoa.topview.plan import scenario_keep_in
from eaoa.topview.router import NoFlyRouter

__all__ = ["TOL", "PathChecker", "scenario_checker"]

#: Tolerance of the clearance checks. [m]
TOL = 1e-6


class PathChecker:
    """Checks polylines against SPEC §8: clearance from every solid, no-fly zones, altitude band,
    and (with ``keep_in``) the fence of SPEC §14: a coverage segment never leaves the area plus
    half a cell (`eaoa.topview.fence`). `unfenced` checks the whole flight's transit legs."""

    def __init__(
        self,
        scene: Scene,
        no_fly_zones: Sequence[Polygon],
        clearance: float,
        z_min: float,
        z_max: float,
        keep_in: Polygon | None = None,
    ) -> None:
        self.scene = scene
        self.router = NoFlyRouter(no_fly_zones, keep_in=keep_in)
        self.clearance = float(clearance)
        self.z_min = float(z_min)
        self.z_max = float(z_max)
        self._free: PathChecker | None = None

    @property
    def fenced(self) -> bool:
        return self.router.keep_in is not None

    @property
    def unfenced(self) -> PathChecker:
        """The same checks without the fence (for the transit legs to and from home)."""
        if not self.fenced:
            return self
        if self._free is None:
            free = PathChecker.__new__(PathChecker)
            free.scene, free.router = self.scene, self.router.unfenced
            free.clearance, free.z_min, free.z_max = self.clearance, self.z_min, self.z_max
            free._free = None
            self._free = free
        return self._free

    def segments_ok(self, p0: np.ndarray, p1: np.ndarray) -> np.ndarray:
        """(K,) bool: each segment p0[i] → p1[i] (K, 3) keeps every rule."""
        p0 = np.atleast_2d(p0)
        p1 = np.atleast_2d(p1)
        ok = np.ones(len(p0), dtype=bool)
        if len(p0) == 0:
            return ok
        z = np.concatenate([p0[:, 2], p1[:, 2]])
        band = (z >= self.z_min - TOL) & (z <= self.z_max + TOL)
        ok &= band[: len(p0)] & band[len(p0):]
        if len(self.scene):
            ok &= self.scene.segments_clear(p0, p1, self.clearance, TOL)
        if self.router.active:
            ok &= ~self.router.enters(p0[:, :2], p1[:, :2])
        return ok

    def polyline_ok(self, pts: np.ndarray) -> bool:
        pts = np.asarray(pts, dtype=float)
        if len(pts) < 2:
            return True
        return bool(self.segments_ok(pts[:-1], pts[1:]).all())


def scenario_checker(scenario, scene: Scene | None = None) -> PathChecker:
    """The SPEC §8 checker of `scenario` (its fence included), over `scene` (its obstacles
    indexed; built when None): the one `eaoa.planners.context.PlanContext` holds."""
    scene = Scene(scenario.obstacles) if scene is None else scene
    uav = scenario.uav
    return PathChecker(scene, scenario.no_fly_zones, uav.clearance, scenario.frame.h_min,
                       uav.max_altitude, keep_in=scenario_keep_in(scenario))
