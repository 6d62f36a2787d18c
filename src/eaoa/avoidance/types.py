"""The result of one avoidance decision (SPEC §5)."""

from __future__ import annotations

from dataclasses import dataclass, field

from eaoa.frontal.types import Frame, Heatmap

__all__ = ["Decision"]


@dataclass(frozen=True, eq=False)
class Decision:
    """One decision on a frontal frame.

    ``position`` is the centre of S_position: (lateral from the frame's left edge, altitude) [m];
    ``solution_cell`` the Γ cell holding it; ``solution_sub`` the top-left sub-cell (row, col) of
    the chosen 2×2 block of zero sub-cells. When ``blocked`` is False the drone keeps its place.
    When ``found`` is False there is no free position (and ``position`` is None).
    """

    blocked: bool
    found: bool
    frame: Frame
    drone: tuple[float, float]  #: (lateral, altitude) of the drone [m]
    drone_cell: tuple[int, int]
    solution_cell: tuple[int, int] | None = None
    solution_sub: tuple[int, int] | None = None
    position: tuple[float, float] | None = None
    heatmap: Heatmap | None = None
    s_prime: tuple[int, int] | None = None  #: nearest zero cell (paper strategy)
    s_n: tuple[tuple[int, int], ...] = ()  #: zero cells at that least distance
    b_m: tuple[tuple[int, int], ...] = ()  #: non-zero 8-neighbours of S′
    growth: int = 0  #: how many times the frame was grown
    strategy: str = "paper"
    objective: str = "nearest"  #: name of the objective that picked S_position
    notes: tuple[str, ...] = field(default=())

    @property
    def offset(self) -> tuple[float, float] | None:
        """(lateral, vertical) move from the drone to S_position [m]."""
        if self.position is None:
            return None
        return self.position[0] - self.drone[0], self.position[1] - self.drone[1]

    def as_json(self) -> dict:
        """The `eaoa avoid --json` document (SPEC §10)."""
        pos, off = self.position, self.offset
        return {
            "blocked": bool(self.blocked),
            "grid": [int(self.frame.rows), int(self.frame.cols)],
            "drone_cell": [int(v) for v in self.drone_cell],
            "solution_cell": None if self.solution_cell is None else [int(v) for v in self.solution_cell],
            "position": None if pos is None else {"lateral": float(pos[0]), "altitude": float(pos[1])},
            "offset": None if off is None else {"lateral": float(off[0]), "vertical": float(off[1])},
            "found": bool(self.found),
        }

