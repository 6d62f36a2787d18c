"""The mission as it is flown (SPEC §13, §14, §17): the one object that ``eaoa plan`` prices
(``fly [s]``, ``fly [kJ]``, ``batt`` and its sorties), ``eaoa fly SCENARIO`` flies, the sorties
split and every export writes.

`flown_mission` builds it, once, from a planned path (the whole flight's airborne part, from
above home to above home, `eaoa.planners.whole_flight.Flight.airborne`), the scenario and the
`FlyOptions` of the export:

1. the waypoints of straight runs merged (`eaoa.flight.merge`; a vehicle that stops at every
   waypoint, like the M100, would otherwise be priced for a stop at every grid cell);
2. over real ground (``terrain:``, SPEC §16) the legs cut where the ground bends, heights above
   home (`eaoa.terrain.ground.follow_ground`), unless the vehicle follows the ground itself;
3. per waypoint the speed of the leg leaving it (``uav.speed``, or per segment kind), the
   hold (``hover_s``), and for autopilots that cut corners the largest acceptance radius whose
   cut keeps SPEC §8, with a stop (a hold of `STOP_HOLD_S`) where none does — for ArduPilot also
   where the safe radius is below its 2 m WPNAV_RADIUS, which it flies whatever p2 says.

`FlownMission.mission` gives the MAVLink-like item table (take-off, speed, waypoints with their
hold and radius, speed changes, landing at home or RTL) that `eaoa.flight.fly.fly_mission` prices
and that the ``.plan``/``.waypoints`` writers write item for item (`eaoa.export.mavlink`), so
that `eaoa fly` on an exported file gives the figures ``eaoa plan`` printed. A mission flown in
sorties is one `FlownMission` per sortie (`FlownMission.sortie` says which).

Nothing here imports the exporters or the CLI: they import it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from types import MappingProxyType

import numpy as np

from eaoa.errors import UserInputError
from eaoa.flight.clearance import (
    DEFAULT_CORNER_RADIUS_M,
    MIN_CORNER_RADIUS_M,
    STOP_HOLD_S,
    safe_corner_radii,
)
from eaoa.flight.merge import merge_straight_runs
from eaoa.flight.mission import (
    DO_CHANGE_SPEED,
    NAV_LAND,
    NAV_RTL,
    NAV_TAKEOFF,
    NAV_WAYPOINT,
    Mission,
)
from eaoa.path import Path
from eaoa.rules import scenario_checker

__all__ = ["OVER_HOME_M", "FlownMission", "FlyOptions", "flown_mission"]

OVER_HOME_M = 0.5  #: a last waypoint this close to home (horizontally) ends over home [m]


@dataclass(frozen=True)
class FlyOptions:
    """What shapes the flown mission beyond the path (the flight-relevant part of
    `eaoa.export.MissionOptions`).

    merge : merge the waypoints of straight runs (False = one per path vertex).
    firmware : ``px4`` or ``ardupilot`` (ArduPilot copters ignore p2: see the module doc).
    hover_s : hold at every waypoint [s].
    speeds : speed per `eaoa.path.SegmentKind` value [m/s]; other kinds fly ``uav.speed``.
    corners : acceptance radii and stops that keep the flown path clear (autopilot missions);
        False = the autopilot's default radius, no stops added (apps that stop at every
        waypoint, or files without a flight).
    follow_ground : over a DTM, legs cut where the ground bends at heights above home; False
        = one waypoint per vertex, the vehicle follows the ground itself (terrain frame).
    """

    merge: bool = True
    firmware: str = "px4"
    hover_s: float = 0.0
    speeds: Mapping[int, float] = field(default_factory=lambda: MappingProxyType({}))
    corners: bool = True
    follow_ground: bool = True


@dataclass(frozen=True, eq=False)
class FlownMission:
    """The waypoints a vehicle flies, with everything a mission file holds about them.

    Attributes
    ----------
    xyz : (N, 3) waypoints, local frame of the scenario, z above the ground below (the planning
        frame; = height above home on flat ground) [m]
    alt_rel : (N,) height above home flown at each waypoint [m]
    kinds : (N − 1,) `eaoa.path.SegmentKind` of each leg
    speeds : (N,) speed of the leg leaving each waypoint (the last repeats the one before) [m/s]
    hold_s : (N,) hold written at each waypoint (NAV_WAYPOINT p1; stops included) [s]
    accept_m : (N,) acceptance radius written (p2; 0 = the autopilot's default) [m]
    stop : (N,) the vehicle must stop at the waypoint (no corner cut is safe there)
    home_xy : home, local frame [m]
    source : the name the mission goes by (scenario and method)
    first_index : index of the first waypoint in the whole mission (a part starts later)
    sortie : 1, 2, … when the mission is one sortie of a split one, else 0
    """

    xyz: np.ndarray
    alt_rel: np.ndarray
    kinds: np.ndarray
    speeds: np.ndarray
    hold_s: np.ndarray
    accept_m: np.ndarray
    stop: np.ndarray
    home_xy: tuple[float, float]
    source: str = ""
    first_index: int = 0
    sortie: int = 0

    def __len__(self) -> int:
        return len(self.xyz)

    @property
    def ends_over_home(self) -> bool:
        """The last waypoint is over home (within `OVER_HOME_M`): the mission lands straight
        down there (NAV_LAND) rather than RTL, which would first climb to the RTL altitude."""
        d = math.hypot(float(self.xyz[-1, 0]) - self.home_xy[0],
                       float(self.xyz[-1, 1]) - self.home_xy[1])
        return d <= OVER_HOME_M

    def part(self, start: int, stop: int) -> FlownMission:
        """Waypoints ``start`` to ``stop`` inclusive, as a mission of their own."""
        sl = slice(start, stop + 1)
        return replace(self, xyz=self.xyz[sl], alt_rel=self.alt_rel[sl],
                       kinds=self.kinds[start:stop], speeds=self.speeds[sl],
                       hold_s=self.hold_s[sl], accept_m=self.accept_m[sl], stop=self.stop[sl],
                       first_index=self.first_index + start)

    def mission(self) -> Mission:
        """The item table flown and written: NAV_TAKEOFF over home to the first waypoint's
        height, DO_CHANGE_SPEED, every NAV_WAYPOINT (p1 hold, p2 radius) with a DO_CHANGE_SPEED
        after each waypoint whose leg flies another speed, then NAV_LAND at home (the last
        waypoint over home) or NAV_RTL. Positions relative to home [m]."""
        hx, hy = self.home_xy
        n = len(self)
        rows: list[tuple] = [(NAV_TAKEOFF, 0.0, 0.0, math.nan, math.nan, float(self.alt_rel[0])),
                             (DO_CHANGE_SPEED, 1.0, float(self.speeds[0]), math.nan, math.nan,
                              math.nan)]
        current = float(self.speeds[0])
        for i in range(n):
            rows.append((NAV_WAYPOINT, float(self.hold_s[i]), float(self.accept_m[i]),
                         float(self.xyz[i, 0]) - hx, float(self.xyz[i, 1]) - hy,
                         float(self.alt_rel[i])))
            if i < n - 1 and not math.isclose(float(self.speeds[i]), current, abs_tol=1e-9):
                current = float(self.speeds[i])
                rows.append((DO_CHANGE_SPEED, 1.0, current, math.nan, math.nan, math.nan))
        if self.ends_over_home:
            rows.append((NAV_LAND, 0.0, 0.0, 0.0, 0.0, 0.0))
        else:
            rows.append((NAV_RTL, 0.0, 0.0, math.nan, math.nan, math.nan))
        table = np.array([(k + 1, *r) for k, r in enumerate(rows)], dtype=float)
        return Mission(table, source=self.source)


def flown_mission(scenario, path: Path, options: FlyOptions | None = None, *, source: str = "",
                  checker=None) -> FlownMission:
    """The mission flown for the planned `path` (local frame, z above the ground below [m]) of
    `scenario` under `options` (see the module doc). `checker` (a
    `eaoa.rules.PathChecker` of the scenario) saves building one for the radii.

    Raises
    ------
    UserInputError
        An empty path, or a hold or speed that is not a positive finite number.
    """
    options = options or FlyOptions()
    name = source or scenario.name
    if len(path) == 0:
        raise UserInputError(f"{name}: the path has no waypoints")
    hover = float(options.hover_s)
    if not (math.isfinite(hover) and hover >= 0):
        raise UserInputError(f"hold {options.hover_s!r}: must be a time >= 0 s")
    if options.merge:
        path = merge_straight_runs(path)
    ground = scenario.ground
    if options.follow_ground:
        path = Path(*ground.follow(path.points, path.kinds))
    xyz = np.asarray(path.points, dtype=float).reshape(-1, 3)
    kinds = np.asarray(path.kinds, dtype=np.int8)
    alt_rel = xyz[:, 2] + ground.height(xyz[:, 0], xyz[:, 1])
    cruise = float(scenario.uav.speed)
    seg = np.full(len(kinds), cruise)
    for kind, v in options.speeds.items():
        if v is None:
            continue
        if not (math.isfinite(float(v)) and float(v) > 0):
            raise UserInputError(f"speed {v!r}: must be > 0 m/s")
        seg[kinds == int(kind)] = float(v)
    speeds = np.append(seg, seg[-1]) if len(seg) else np.full(len(xyz), cruise)
    n = len(xyz)
    hold = np.full(n, hover)
    radius = np.zeros(n)
    stop = np.zeros(n, dtype=bool)
    if options.corners and n:
        if checker is None:
            checker = scenario_checker(scenario)
        r = safe_corner_radii(xyz, checker.segments_ok)
        stop = r <= 0.0
        radius = np.where(stop, MIN_CORNER_RADIUS_M, r)
        if str(options.firmware).strip().lower() == "ardupilot":  # it flies WPNAV_RADIUS
            stop = stop | ((radius > 0.0) & (radius < DEFAULT_CORNER_RADIUS_M - 1e-9))
        hold = np.where(stop, np.maximum(hold, STOP_HOLD_S), hold)
    home = tuple(float(c) for c in scenario.home_xy)
    return FlownMission(xyz, alt_rel, kinds, speeds, hold, radius, stop, home, name)
