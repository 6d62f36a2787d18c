"""Values of the frontal view: the frame F, its grid Γ, and a heatmap over Γ (SPEC §4)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["Frame", "Heatmap", "cell_means", "clamp"]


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
        r = math.floor((self.h_max - altitude) / self.cell_h)
        c = math.floor(lateral / self.cell_w)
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
    equal areas).

    The four are added in the order ``numpy.mean(axis=(1, 3))`` adds them, then divided by 4, so
    the result is numpy's mean bit for bit: each row's pair first, then the two pairs; with a
    single column numpy runs through the four in memory order instead. Strided adds of whole
    views: a multi-axis reduction is five times slower on frames this small.
    """
    top, bottom = sub[0::2], sub[1::2]
    if sub.shape[1] == 2:
        return (((top[:, 0::2] + top[:, 1::2]) + bottom[:, 0::2]) + bottom[:, 1::2]) / 4.0
    return ((top[:, 0::2] + top[:, 1::2]) + (bottom[:, 0::2] + bottom[:, 1::2])) / 4.0


def clamp(x, lo, hi, out: np.ndarray | None = None) -> np.ndarray:
    """``np.clip(x, lo, hi)`` for ``lo ≤ hi`` — the same numbers, NaN kept — as
    ``np.minimum(np.maximum(x, lo), hi)``: on the few hundred values of a frame np.clip's own
    per-call checks cost more than the clamp. ``out``: written in place."""
    return np.minimum(np.maximum(x, lo, out=out), hi, out=out)
