"""Sorties (SPEC §14): a mission longer than the battery's usable share, split into flights that
each start and end at home within it, with the resume point of each.

The splitter is written against a small interface so that any flight model plugs in:

- ``energy_kj(path) -> float``: the energy [kJ] of flying a whole sortie (a `Path` from home to
  home, take-off and landing included), e.g. the whole-flight energy of ``eaoa.flight``'s model
  for a vehicle profile, or a scenario energy model (`scenario_energy`);
- ``budget_kj``: the usable energy of one battery [kJ] (capacity × usable fraction − reserve);
- ``connect(a, b) -> Path``: the flight from point a to point b [m] (take-off, transit, return,
  landing). The default, `vertical_then_level`, climbs or descends vertically over the lower end
  and flies level to the other — what the exported missions fly: NAV_TAKEOFF over home to the
  first waypoint's height, then level to it. ``connect=None`` hands ``energy_kj`` the coverage
  part alone, for a model that flies take-off and return itself (a whole-mission model such as
  ``eaoa.flight``'s). A ``check`` (SPEC §8's checker on the scenario) refuses a sortie whose
  flight breaks the rules rather than fly it.

Greedy split, sortie after sortie: sortie k flies home → coverage vertex s_k → … → s_{k+1} →
home with s_{k+1} the furthest vertex whose sortie still fits the budget (found by doubling,
then bisection, then stepping back until it fits: the energy need not grow strictly with the
vertex because the return leg changes). Sortie k+1 resumes at s_{k+1}. Sorties end at vertices of
the coverage path (one per grid cell), so the split wastes at most one cell's flight.

Sorties priced by a vehicle's flight model over the very missions their files hold are
`eaoa.flown.sorties.vehicle_sorties`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from eaoa.errors import InfeasibleError, UserInputError
from eaoa.flight.fly import predict_path
from eaoa.flight.vehicle import load_vehicle
from eaoa.path import Path, SegmentKind
from eaoa.planners.context import PlanContext
from eaoa.planners.whole_flight import plan_flight

__all__ = [
    "EnergyFn",
    "Sortie",
    "scenario_energy",
    "split_sorties",
    "vehicle_energy",
    "vertical_then_level",
    "whole_flight_planner",
]

EnergyFn = Callable[[Path], float]  #: energy of flying a path, home to home [kJ]
ConnectFn = Callable[[np.ndarray, np.ndarray], Path]  #: the flight from a to b [m]


@dataclass(frozen=True)
class Sortie:
    """One flight from home back to home.

    Attributes
    ----------
    index : int
        1, 2, ... in flight order.
    path : Path
        The whole flight: home → (connect) → coverage vertices ``start``..``stop`` →
        (connect) → home. [m]
    start, stop : int
        The coverage path's vertices flown, inclusive; ``start`` is where it resumes (the
        ``stop`` of the sortie before).
    energy_kj : float
        ``energy_kj(path)``. [kJ]
    coverage : Path
        The coverage part alone (vertices ``start``..``stop``). [m]
    mission : Path
        What the sortie's mission file flies between its take-off and its landing / return: the
        coverage part, or with ``fly`` the flight's airborne part (above home to above home). [m]
    """

    index: int
    path: Path
    start: int
    stop: int
    energy_kj: float
    coverage: Path
    mission: Path

    @property
    def resume_xyz(self) -> np.ndarray:
        """Where this sortie takes over the coverage (its first coverage vertex). [m]"""
        return self.coverage.points[0]


def vertical_then_level(a: np.ndarray, b: np.ndarray) -> Path:
    """From a to b [m]: vertically over the lower end to the higher end's height, then level
    (a take-off climbs over home and then flies out; a return flies home and then lands)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a[2] <= b[2]:
        pts = [a, np.array([a[0], a[1], b[2]]), b]
    else:
        pts = [a, np.array([b[0], b[1], a[2]]), b]
    return Path.from_points(np.array(pts), SegmentKind.TRANSITION).merged()


def _sortie_path(
    coverage: Path, s: int, e: int, home: np.ndarray, connect: ConnectFn | None, fly=None
) -> Path:
    part = Path(coverage.points[s : e + 1], coverage.kinds[s:e])
    if fly is not None:
        return fly(part)
    if connect is None:
        return part
    out_leg = connect(home, part.points[0])
    back = connect(part.points[-1], home)
    return (
        out_leg.append(part, SegmentKind.TRANSITION).append(back, SegmentKind.TRANSITION).merged()
    )


def split_sorties(
    coverage: Path,
    home_xyz,
    energy_kj: EnergyFn,
    budget_kj: float,
    *,
    connect: ConnectFn | None = vertical_then_level,
    check: Callable[[Path], list[str]] | None = None,
    fly: Callable[[Path], Path] | None = None,
) -> list[Sortie]:
    """The coverage path as sorties from and back to ``home_xyz`` [m], each within ``budget_kj``.

    One sortie when the whole flight fits. ``fly(part)``, when given, replaces ``connect``: the
    whole flight (home on the ground → take-off → transit → ``part`` → return → landing) of a
    coverage part, e.g. ``eaoa``'s whole-flight planner (SPEC §14), so that each sortie is that
    flight; the mission of a sortie is then its airborne part (`Sortie.mission`). ``check(path)`` (e.g. SPEC §8's
    `eaoa.check.check_plan` on the scenario) returns the problems of a sortie's flight; any
    problem refuses the split.

    Raises
    ------
    UserInputError
        A budget that is not a positive number.
    InfeasibleError
        A sortie to the next coverage vertex and back does not fit the budget (the battery is too
        small for this field's distance from home), or a sortie's flight breaks ``check``.
    """
    budget = float(budget_kj)
    if not (np.isfinite(budget) and budget > 0):
        raise UserInputError(f"battery budget {budget_kj!r}: must be a positive energy [kJ]")
    home = np.asarray(home_xyz, dtype=float).reshape(3)
    n = len(coverage)
    if n < 2:
        raise UserInputError("nothing to split: the coverage path has fewer than 2 vertices")

    cache: dict[tuple[int, int], float] = {}

    def cost(s: int, e: int) -> float:
        if (s, e) not in cache:
            cache[(s, e)] = float(energy_kj(_sortie_path(coverage, s, e, home, connect, fly)))
        return cache[(s, e)]

    sorties: list[Sortie] = []
    s = 0
    while s < n - 1:
        if cost(s, s + 1) > budget:
            raise InfeasibleError(
                f"sortie {len(sorties) + 1}: flying from home to coverage vertex {s}, one leg on "
                f"and back takes {cost(s, s + 1):.1f} kJ, more than the battery's usable "
                f"{budget:.1f} kJ"
            )
        # doubling, then bisection on "fits", then step back until it does fit
        lo, step = s + 1, 1
        hi = None
        while hi is None:
            nxt = min(lo + step, n - 1)
            if cost(s, nxt) <= budget:
                lo = nxt
                if nxt == n - 1:
                    hi = n  # everything left fits
                step *= 2
            else:
                hi = nxt
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if cost(s, mid) <= budget:
                lo = mid
            else:
                hi = mid
        e = lo
        while cost(s, e) > budget:  # pragma: no cover - lo always fits by construction
            e -= 1
        path = _sortie_path(coverage, s, e, home, connect, fly)
        if check is not None:
            problems = check(path)
            if problems:
                raise InfeasibleError(
                    f"sortie {len(sorties) + 1} (coverage vertices {s}-{e}) breaks the flight "
                    f"rules: {problems[0]}"
                )
        sorties.append(
            Sortie(
                index=len(sorties) + 1,
                path=path,
                start=s,
                stop=e,
                energy_kj=cost(s, e),
                coverage=Path(coverage.points[s : e + 1], coverage.kinds[s:e]),
                mission=(
                    Path(path.points[1:-1], path.kinds[1:-1])
                    if fly is not None
                    else Path(coverage.points[s : e + 1], coverage.kinds[s:e])
                ),
            )
        )
        s = e
    return sorties


def scenario_energy(scenario) -> EnergyFn:
    """The scenario's own energy model (SPEC §9 ``energy:``, `eaoa.energy.get_model`) as an
    `EnergyFn`: the energy [kJ] of flying a path at ``uav.speed`` turning at
    ``uav.rotation_rate``."""
    model = scenario.energy_model
    speed, omega = float(scenario.uav.speed), float(scenario.uav.rotation_rate)
    ground = scenario.ground

    def energy(path: Path) -> float:  # over real ground: along the ground (SPEC §16)
        return float(model.breakdown(ground.flown(path), speed, omega).total_kj)

    return energy


def vehicle_energy(scenario, vehicle) -> tuple[EnergyFn, float]:
    """``eaoa.flight``'s model (SPEC §13) for a vehicle profile (built-in name, file or
    `eaoa.flight.vehicle.Vehicle`) as an `EnergyFn` for ``split_sorties(..., connect=None)``:
    the whole-flight energy [kJ] of the mission that flies a coverage part (take-off at home to
    the part's first height, the part at ``uav.speed``, return to launch — what the exported
    sortie missions fly), and the usable budget [kJ] = usable energy × (1 − reserve fraction)."""
    v = load_vehicle(vehicle)
    home = tuple(float(c) for c in scenario.home_xy)
    speed = float(scenario.uav.speed)

    ground = scenario.ground

    def energy(part: Path) -> float:  # over real ground: along the ground (SPEC §16)
        pts = ground.flown(part).points
        return float(predict_path(pts, vehicle=v, home_xy=home, speed=speed).energy_kj)

    return energy, float(v.usable_energy_kj) * (1.0 - float(v.reserve_fraction))


def whole_flight_planner(scenario, ctx=None) -> Callable[[Path], Path]:
    """``part -> Path``: the whole flight (SPEC §14: take-off, transit, ``part``, return,
    landing, every leg checked and routed) of a coverage part, by the pipeline's own planner
    (`eaoa.planners.whole_flight.plan_flight`); ``ctx`` a `PlanContext` of the scenario."""
    ctx = ctx or PlanContext.build(scenario)
    cache: dict = {}

    def fly(part: Path) -> Path:
        return plan_flight(scenario, part, ctx.checker, cache, model=ctx.energy).path

    return fly
