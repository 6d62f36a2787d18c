"""Values of the frontal view: the frame F, its grid Γ, and a heatmap over Γ (SPEC §4)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Frame", "Heatmap", "cell_means"]


@dataclass(frozen=True)
class Frame:
    """The frame F on plane P and its grid Γ.

    F spans lateral [0, width] (from its left edge, as seen facing forward) and height
    [h_min, h_max]. Γ has ``rows × cols`` cells of ``cell_w × cell_h`` (stretched UAV cells,
    never smaller than the UAV); row 0 is at the top (h_max), column 0 at the left.
    """

    width: float  #: b [m]
    h_min: float  #: [m]
    h_max: float  #: [m]
    rows: int
    cols: int
    uav_w: float  #: W [m]
    uav_h: float  #: L [m]

    @property
    def height(self) -> float:
        """a = h_max − h_min [m]."""
        return self.h_max - self.h_min

    @property
    def cell_w(self) -> float:
        """W′ = b / cols [m]."""
        return self.width / self.cols

    @property
    def cell_h(self) -> float:
        """L′ = a / rows [m]."""
        return self.height / self.rows

    def cell_of(self, lateral: float, altitude: float) -> tuple[int, int]:
        """Γ cell (row, col) holding the point at ``lateral`` from the left edge and ``altitude``."""
        r = int(np.floor((self.h_max - altitude) / self.cell_h))
        c = int(np.floor(lateral / self.cell_w))
        return min(max(r, 0), self.rows - 1), min(max(c, 0), self.cols - 1)

    def centre_of(self, row: float, col: float) -> tuple[float, float]:
        """(lateral, altitude) of the centre of (possibly fractional) cell (row, col) [m]."""
        return (col + 0.5) * self.cell_w, self.h_max - (row + 0.5) * self.cell_h


@dataclass(frozen=True, eq=False)
class Heatmap:
    """Occupancy over Γ: ``values`` (rows, cols) and ``sub`` (2·rows, 2·cols), both in [0, 1].

    ``sub`` is computed from the source at twice the resolution (never copied from ``values``).
    """

    frame: Frame
    values: np.ndarray
    sub: np.ndarray


def cell_means(sub: np.ndarray) -> np.ndarray:
    """The cells' values (rows, cols) of sub-cell values ``sub`` (2·rows, 2·cols): each cell the
    mean of its 2×2 sub-cells, which is exactly its covered fraction (the four tile it with
    equal areas). The sum over the four, divided by 4: the arithmetic of ``numpy.mean``."""
    r, c = sub.shape[0] // 2, sub.shape[1] // 2
    return sub.reshape(r, 2, c, 2).sum(axis=(1, 3)) / 4.0
