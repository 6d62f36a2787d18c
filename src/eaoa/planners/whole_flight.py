"""The whole flight round a coverage path (SPEC §14): home → take-off → transit → coverage →
return → landing, every leg as safe as the coverage path itself.

Home is the scenario's take-off point (``origin``, or the home row of a ``.waypoints`` area
file; ``home_xy`` in the local frame, on the ground z = 0). The flight:

- ``TAKEOFF`` — straight up from home to the mission altitude H;
- ``TRANSIT`` — from above home to the coverage path's first waypoint;
- the coverage path, unchanged (its own kinds);
- ``RETURN`` — from the coverage path's last waypoint back to above home at H;
- ``LANDING`` — straight down to home.

The transit and return legs pass the checks of every other segment (`PathChecker`: clearance
from every solid, outside the no-fly zones, within the altitude band) and are routed with the
planner's own machinery (`route_leg`): the straight leg when admissible, else the cheapest in
the scenario's energy model of: straight over the obstacles in the way (their top + clearance
+ 2·`MARGIN`, or the ceiling), `eaoa.planners.mend.mend` (a level route round the inflated
footprints at the leg's altitude, or a climb over the obstacles next to the leg), and level
routes above the obstacles or at the ceiling reached by vertical moves at both ends. The take-off and landing columns are
checked against the obstacle solids and the no-fly zones; they are the only legs below
``frame.h_min`` (they have to reach the ground).

A home that no admissible flight can leave — inside a no-fly zone, within clearance of an
obstacle (no vertical take-off there), or shut in — is the user's mistake: `ScenarioError`
naming the problem (the origin has to move). `eaoa.pipeline` checks it before planning
(`check_home`), so `eaoa plan` and `eaoa export` refuse such a scenario with one line, exit 2,
nothing written: a plan whose take-off or return cannot be flown is not a plan (SPEC §14).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from eaoa.errors import InfeasibleError, ScenarioError
from eaoa.path import Path, SegmentKind
from eaoa.planners.detour import MARGIN, level_route
from eaoa.planners.mend import mend
from eaoa.rules import PathChecker
from eaoa.scene.common import label

__all__ = ["Flight", "FlightFigures", "check_home", "flight_figures", "plan_flight", "route_leg"]


@dataclass(frozen=True, eq=False)
class Flight:
    """The whole flight, home to home.

    Attributes
    ----------
    path : the flight from home on the ground back to it [m]; segment kinds ``TAKEOFF``,
        ``TRANSIT``, the coverage path's own, ``RETURN``, ``LANDING``
    home : (3,) home on the ground (x, y, 0) [m]
    coverage_start, coverage_end : indices in ``path.points`` of the coverage path's first and
        last vertex (``path.points[coverage_start: coverage_end + 1]`` is the coverage path)
    """

    path: Path
    home: np.ndarray
    coverage_start: int
    coverage_end: int

    @property
    def airborne(self) -> Path:
        """The flight from above home (the take-off's top) to above home (before landing): the
        waypoints of an exported mission, whose take-off and land/RTL items are added by the
        format."""
        return Path(self.path.points[1:-1], self.path.kinds[1:-1])

    @property
    def coverage(self) -> Path:
        """The coverage path inside the flight."""
        i0, i1 = self.coverage_start, self.coverage_end
        return Path(self.path.points[i0: i1 + 1], self.path.kinds[i0: i1])


def _levels_above(checker: PathChecker, p: np.ndarray, q: np.ndarray) -> list[float]:
    """Flight levels [m] above the leg p → q: just above each obstacle in its way (top +
    clearance + 2·`MARGIN`, when under the ceiling), and the ceiling."""
    out = {checker.z_max}
    scene = checker.scene
    near = scene.near(p, q, checker.clearance + 2 * MARGIN) if len(scene) else []
    if near:
        tops = sorted({float(scene.obstacles[i].bounds()[5]) for i in near})
        for top in tops:
            z = top + checker.clearance + 2 * MARGIN
            if z < checker.z_max:
                out.add(z)
    lo = max(float(p[2]), float(q[2]))
    return sorted(z for z in out if z > lo + 1e-9)


#: A level route round the obstacles is tried for a leg only when at most this many stand
#: near it (its visibility graph grows with the square of their outlines' vertices); a long
#: leg over a dense scene climbs over instead.
LEVEL_ROUTE_MAX_OBSTACLES = 60


def route_leg(checker: PathChecker, p, q, kind: SegmentKind, cost=None) -> Path:
    """An admissible polyline from ``p`` to ``q`` (both (3,) [m]) whose segments all have
    ``kind``, with both ends.

    The straight leg when it is admissible; else the cheapest under ``cost`` (a function of an
    (M, 3) polyline, e.g. its energy [kJ]; default its length [m]) of: straight over the
    obstacles in the way at the first level above them that is clear (vertical moves at both
    ends), `eaoa.planners.mend.mend` of the straight leg (a level route at the leg's altitude,
    or a climb over the obstacles next to it) and level routes above the obstacles in the way or
    at the ceiling — the level routes only when at most `LEVEL_ROUTE_MAX_OBSTACLES` stand near
    the leg (a long wall is climbed over rather than flown round when that costs less).

    Raises
    ------
    InfeasibleError
        No admissible way exists from p to q.
    """
    checker = checker.unfenced  # a transit leg may leave the area (SPEC §14)
    p = np.asarray(p, dtype=float)
    q = np.asarray(q, dtype=float)
    straight = Path.from_points(np.vstack([p, q]), kind)
    if checker.polyline_ok(straight.points):
        return straight
    if cost is None:
        def cost(pts):
            return float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum())
    options: list[np.ndarray] = []
    levels = _levels_above(checker, p, q)
    for z in levels:  # straight over, at the first clear level
        poly = Path.from_points(np.vstack([p, [p[0], p[1], z], [q[0], q[1], z], q]),
                                kind).merged().points
        if checker.polyline_ok(poly):
            options.append(poly)
            break
    reach = float(np.linalg.norm(q - p)) + 10 * checker.clearance + 10.0
    scene = checker.scene
    few = len(scene) == 0 or len(scene.near(p, q, reach)) <= LEVEL_ROUTE_MAX_OBSTACLES
    if few:
        try:
            mended, _ = mend(straight, checker)
            if checker.polyline_ok(mended.points):
                options.append(mended.points)
        except InfeasibleError:
            pass
        if not options:
            for z in levels:
                route = level_route(checker, p, q, z, reach)
                if route is None:
                    continue
                poly = Path.from_points(np.vstack([p, route, q]), kind).merged().points
                if checker.polyline_ok(poly):
                    options.append(poly)
                    break
    if not options:
        raise InfeasibleError(
            f"no admissible way from ({p[0]:.1f}, {p[1]:.1f}, {p[2]:.1f}) to "
            f"({q[0]:.1f}, {q[1]:.1f}, {q[2]:.1f}) round or over the obstacles and no-fly zones "
            f"under uav.max_altitude ({checker.z_max:g} m)"
        )
    costs = [cost(o) for o in options]
    best = options[int(np.argmin(costs))]  # ties: the first
    return Path.from_points(best, kind)


def check_home(scenario, checker: PathChecker) -> None:
    """`ScenarioError` (one line naming the problem) unless the scenario's home is a take-off
    site: outside every no-fly zone, its vertical column from the ground to H clear of every
    obstacle by the clearance (SPEC §14: no plan whose take-off goes through a building)."""
    hx, hy = (float(v) for v in scenario.home_xy)
    _check_home(checker.unfenced, np.array([hx, hy, 0.0]),
                np.array([hx, hy, float(scenario.uav.altitude)]))


def _check_home(checker: PathChecker, home: np.ndarray, top: np.ndarray) -> None:
    """`ScenarioError` unless the vertical take-off column at home is admissible."""
    xy = f"({home[0]:.1f}, {home[1]:.1f})"
    if checker.router.active and checker.router.inside(home[None, :2])[0]:
        raise ScenarioError(f"origin: home {xy} lies inside a no-fly zone: move the origin")
    scene = checker.scene
    if len(scene):
        # exact up to the clearance, all the test needs (a farther column reports inf)
        d = scene.segment_clearance(home[None], top[None], max_distance=checker.clearance)[0]
        if d < checker.clearance - 1e-6:
            idx = scene.near(home, top, checker.clearance)
            names = ", ".join(label(scene.obstacles[i]) for i in idx) or "an obstacle"
            raise ScenarioError(
                f"origin: home {xy} is {max(d, 0.0):.2f} m from {names} between the ground and "
                f"{top[2]:g} m (uav.clearance {checker.clearance:g} m): no vertical take-off "
                "there; move the origin"
            )


def _energy_cost(scenario, model=None):
    """Energy [kJ] of a polyline (M, 3) under ``model`` (default: the scenario's), turns
    included."""
    if model is None:
        model = scenario.energy_model
    v, w = scenario.uav.speed, scenario.uav.rotation_rate

    def cost(pts: np.ndarray) -> float:
        return float(model.breakdown(Path.from_points(pts).merged(), v, w).total_kj)

    return cost


def plan_flight(scenario, coverage_path: Path, checker: PathChecker,
                cache: dict | None = None, *, model=None) -> Flight:
    """The whole flight from the scenario's home round ``coverage_path`` (module doc).

    Parameters
    ----------
    scenario : gives home (``home_xy``), the altitude H, clearance and band
    coverage_path : a method's planned coverage path [m]
    checker : the SPEC §8 checker of the scenario (`PlanContext.checker`; its fence is lifted:
        transit legs may leave the area)
    cache : a dict shared by the methods of one comparison: legs already routed (most methods
        start and end where phase 1 does)
    model : the energy model that prices the legs' options (default: the scenario's)

    Raises
    ------
    ScenarioError
        Home cannot be flown from: inside a no-fly zone, too close to an obstacle for a
        vertical take-off, or with no admissible way to or from the coverage path.
    """
    checker = checker.unfenced  # the legs to and from home may leave the area (SPEC §14)
    hx, hy = (float(v) for v in scenario.home_xy)
    H = float(scenario.uav.altitude)
    home = np.array([hx, hy, 0.0])
    top = np.array([hx, hy, H])
    _check_home(checker, home, top)
    cov = coverage_path.merged()
    if len(cov) == 0:
        raise ScenarioError("the coverage path is empty: nothing to fly")
    first, last = cov.points[0], cov.points[-1]
    cost = _energy_cost(scenario, model)
    cache = {} if cache is None else cache

    def leg(p, q, kind):
        key = (*np.round(p, 9), *np.round(q, 9), int(kind))
        if key not in cache:
            cache[key] = route_leg(checker, p, q, kind, cost)
        return cache[key]

    try:
        transit = leg(top, first, SegmentKind.TRANSIT)
        back = leg(last, top, SegmentKind.RETURN)
    except InfeasibleError as err:
        raise ScenarioError(f"origin: home ({hx:.1f}, {hy:.1f}) is shut in: {err}") from None
    pts = np.vstack([home, transit.points, cov.points[1:], back.points[1:], home])
    kinds = np.concatenate([
        [int(SegmentKind.TAKEOFF)], transit.kinds, cov.kinds, back.kinds,
        [int(SegmentKind.LANDING)],
    ]).astype(np.int8)
    start = len(transit.points)  # home + transit points (top..first): first is at this index
    end = start + len(cov.points) - 1
    return Flight(Path(pts, kinds), home, start, end)


@dataclass(frozen=True)
class FlightFigures:
    """The whole flight's figures (SPEC §14; the ``"flight"`` object of `eaoa plan --json`):
    ``length_m`` [m], ``time_s`` (Eq. 11) [s], ``energy_kj`` (the scenario's energy model)
    [kJ], ``min_clearance_m`` (None without obstacles) [m]."""

    length_m: float
    time_s: float
    energy_kj: float
    min_clearance_m: float | None

    def as_json(self) -> dict:
        """The ``"flight"`` object of `eaoa plan --json`."""
        return {"length_m": self.length_m, "time_s": self.time_s, "energy_kj": self.energy_kj,
                "min_clearance_m": self.min_clearance_m}


def flight_figures(flight: Flight, scenario, scene, model=None, *,
                   coverage_clearance: float | None = None) -> FlightFigures:
    """The figures of the whole flight ``flight`` (`FlightFigures`), flown along the real
    ground and priced by the scenario's energy model (``model``, when the caller has it).
    ``coverage_clearance``: the coverage path's least clearance when the caller has measured
    it; only the legs to and from home are then measured."""
    merged = flight.path.merged()
    air = scenario.air_figures(merged, model)  # along the real ground
    clearance = None
    if len(scene):
        if coverage_clearance is None:
            clearance = scene.path_clearance(merged.points)
        else:  # the legs only need measuring below the coverage path's
            pts, c = flight.path.points, float(coverage_clearance)
            clearance = min(c, scene.path_clearance(pts[: flight.coverage_start + 1], upto=c),
                            scene.path_clearance(pts[flight.coverage_end:], upto=c))
    return FlightFigures(
        length_m=air.length_m,
        time_s=float(air.time_s),
        energy_kj=float(air.energy.total_kj),
        min_clearance_m=None if clearance is None else float(clearance),
    )
