"""The values the planners hand on (SPEC §6): what was decided for each blocked run, and the plan.

Plain frozen types, as Fields2Cover's ``Swath``/``Route``/``Path``: a `PlanResult` holds the
mission path and one `RunOutcome` per blocked run, each naming its cells, the obstacles it is
about (`ObstacleRef`: index, kind, name; printed as its ``label`` in tables and its
``description`` on pages), the `BypassShape` flown,
the `Target` on the plane P, the frontal `Decision` and notes. Nothing is a free-form dict.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from eaoa.avoidance.types import Decision
from eaoa.path import Path

__all__ = [
    "BlockTest",
    "BypassShape",
    "ObstacleRef",
    "PlanResult",
    "RunOutcome",
    "SearchStats",
    "Target",
    "WayPast",
]


class BypassShape(StrEnum):
    """How a blocked run is passed (`eaoa.planners.detour`; the values are those reports print).

    In the walk's order of preference: the 3-D shapes ``direct``, ``held``, ``boxed`` towards a
    method's target; the 2-D fallback ``route-2d``; and, leaving the run's cells uncovered,
    ``ceiling`` (over or round it at some level of the altitude band) or ``none`` (the mission
    starts after, or ends before, a run at the path's very start or end).
    """

    DIRECT = "direct"  #: A → S → A″, S held across a run of several cells
    HELD = "held"  #: A → S_entry → S_exit → A″ over the obstacles' along-track extent
    BOXED = "boxed"  #: the move to S made at A itself and back at A″
    ROUTE_2D = "route-2d"  #: the level route round the footprints (the 2-D detour)
    CEILING = "ceiling"  #: past the run without covering it (a level pass or route)
    NONE = "none"  #: the run is cut off the path's start or end

    @property
    def covers(self) -> bool:
        """Whether the run's cells are seen (every shape but ``ceiling`` and ``none``)."""
        return self not in (BypassShape.CEILING, BypassShape.NONE)


class BlockTest(StrEnum):
    """Which cells a method sees as blocked (`eaoa.planners.runs.blocked_visits`)."""

    FRONTAL = "3d"  #: the straight track at H comes within clearance of a solid
    TOP_VIEW = "2d"  #: an inflated footprint meets the track (blind to the obstacle's height)


@dataclass(frozen=True)
class Target:
    """Where a method wants the UAV on P: lateral ``s`` (right of the track) and altitude ``z``."""

    label: str
    s: float  #: [m]
    z: float  #: [m]


@dataclass(frozen=True)
class ObstacleRef:
    """An obstacle a run is about: its index in ``scenario.obstacles``, kind and name."""

    index: int
    kind: str
    name: str = ""

    @property
    def label(self) -> str:
        """What tables call it: its name, else its kind (e.g. ``"palm"``, ``"tree A"``)."""
        return self.name or self.kind

    @property
    def description(self) -> str:
        """Kind and name, as pages show it (e.g. ``"tree 'oak'"``, or ``"box"`` unnamed)."""
        return f"{self.kind} {self.name!r}" if self.name else self.kind


@dataclass(frozen=True)
class WayPast:
    """One way past a blocked run that a choosing method (``eaoa-energy``, SPEC §18) priced.

    ``label`` names where it goes (``"eaoa"``, ``"window-2"``, ``"flyover"``, ``"basic-left"``,
    ``"edge-right"``, ``"route-2d"``, ``"leave"``…), ``shape`` how it is flown, ``price_kj`` its
    energy under the scenario's model (the legs and turns it changes, from the vertex before it
    to the one after) [kJ], ``unseen`` the run's cells it leaves unseen, ``taken`` whether it
    was chosen, ``admissible`` whether it passed the checks of SPEC §8 (None: not checked — it
    costs more than an admissible way of the same coverage, so it could not be taken).
    """

    label: str
    shape: BypassShape
    price_kj: float
    unseen: int
    taken: bool = False
    admissible: bool | None = True

    def as_json(self) -> dict:
        return {"label": self.label, "shape": str(self.shape), "price_kj": float(self.price_kj),
                "unseen_cells": int(self.unseen), "taken": bool(self.taken),
                "admissible": self.admissible}


@dataclass(frozen=True, eq=False)
class RunOutcome:
    """What the planner did with one blocked run (SPEC §4–6).

    Attributes
    ----------
    cells : the run's grid cells (row, col), in flight order
    obstacles : those within clearance of the straight track A → A″ (all those in the run's
        corridor when none is: a top-view method's run blocked by a footprint below the flight)
    shape : the bypass flown
    target : the position on P the bypass flies to (None for ``route-2d``, ``ceiling``, ``none``)
    decision : the frontal-view decision behind the target (frontal methods), else None
    notes : what else the method or the walk has to say (e.g. a cheaper 2-D detour was flown)
    choices : the ways past it a choosing method priced, the taken one marked (else empty)
    """

    cells: tuple[tuple[int, int], ...]
    obstacles: tuple[ObstacleRef, ...]
    shape: BypassShape
    target: Target | None = None
    decision: Decision | None = None
    notes: tuple[str, ...] = ()
    choices: tuple[WayPast, ...] = ()

    @property
    def label(self) -> str:
        """The obstacles' labels, e.g. ``"palm"`` or ``"tree A, tree B"`` (``"—"`` for none)."""
        return ", ".join(o.label for o in self.obstacles) or "—"

    @property
    def description(self) -> str:
        """The obstacles' descriptions, e.g. ``"tree 'oak', box"`` (``"—"`` for none)."""
        return ", ".join(o.description for o in self.obstacles) or "—"

    @property
    def covered(self) -> bool:
        """Whether the run's cells are seen."""
        return self.shape.covers

    @property
    def lateral_m(self) -> float | None:
        """The target's lateral offset s from the track (right positive) [m]."""
        return None if self.target is None else float(self.target.s)

    @property
    def altitude_m(self) -> float | None:
        """The target's altitude z [m]."""
        return None if self.target is None else float(self.target.z)


@dataclass(frozen=True)
class SearchStats:
    """What an anytime grid search (``egcpp``) spent and found.

    Attributes
    ----------
    nodes : search nodes expanded
    node_budget : the budget they were counted against
    start_cell : the start (row, col) of the best path
    start_cells : every start tried, in order
    cost_kj : the best path's linear energy λ·T + γ·ΣΦ (Eq. 12) [kJ]
    """

    nodes: int
    node_budget: int
    start_cell: tuple[int, int]
    start_cells: tuple[tuple[int, int], ...]
    cost_kj: float


@dataclass(frozen=True, eq=False)
class PlanResult:
    """A planned mission: the path and what the method has to say about it.

    Attributes
    ----------
    method : the method's name
    path : the mission [m]
    uncovered_cells : grid cells (row, col) left uncovered
    runs : one `RunOutcome` per blocked run, in path order (bypassing methods)
    warnings : one line each, for the user
    blocked_cells : path cells the method found blocked (bypassing methods: visits; grid
        methods: kept cells holding an inflated footprint)
    proven_optimal : an anytime search's word on its path (None: not a search)
    search : the search's figures (``egcpp``)
    """

    method: str
    path: Path
    uncovered_cells: tuple[tuple[int, int], ...] = ()
    runs: tuple[RunOutcome, ...] = ()
    warnings: tuple[str, ...] = ()
    blocked_cells: int = 0
    proven_optimal: bool | None = None
    search: SearchStats | None = None

    @property
    def decisions(self) -> tuple[Decision, ...]:
        """The frontal decisions, one per run that has one, in path order."""
        return tuple(r.decision for r in self.runs if r.decision is not None)

    @property
    def decision_runs(self) -> tuple[RunOutcome, ...]:
        """The runs behind `decisions`, index for index."""
        return tuple(r for r in self.runs if r.decision is not None)
