"""Strategy `optimal` (beyond the paper; SPEC §5): every free UAV-sized window of the frame.

A candidate is any 2×2 block of sub-cells (one Γ cell in size) at half-cell stride anywhere in
the frame whose four sub-cells are all zero. The nearest to M is then the exact optimum over all
positions of the UAV on the half-cell lattice, which the paper's local search (`paper`) may miss.
The windows come from a summed-area table of the occupied sub-cells: no loop over cells.
"""

from __future__ import annotations

import numpy as np

from eaoa.avoidance.objective import Candidates
from eaoa.frontal.types import Heatmap

__all__ = ["free_windows", "optimal_candidates"]


def free_windows(free: np.ndarray, size: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """Top-left indices of every ``size × size`` window of ``free`` whose cells are all True.

    Parameters
    ----------
    free : ndarray of bool, shape (R, C)
        True where a sub-cell is free (and allowed).
    size : int
        Window side in sub-cells (2: one Γ cell, the UAV).

    Returns
    -------
    (rows, cols) : two int ndarrays of shape (K,)
        Row-major order. Counted with a summed-area table of the blocked sub-cells (exact,
        integer arithmetic).
    """
    blocked = ~np.asarray(free, dtype=bool)
    r, c = blocked.shape
    if r < size or c < size:
        empty = np.zeros(0, dtype=np.intp)
        return empty, empty
    sat = np.zeros((r + 1, c + 1), dtype=np.int32)
    np.cumsum(np.cumsum(blocked, axis=0, dtype=np.int32), axis=1, out=sat[1:, 1:])
    box = sat[size:, size:] - sat[:-size, size:] - sat[size:, :-size] + sat[:-size, :-size]
    rows, cols = np.nonzero(box == 0)
    return rows.astype(np.intp), cols.astype(np.intp)


def optimal_candidates(heatmap: Heatmap, m_cell: tuple[int, int]) -> Candidates:
    """All free UAV-sized windows of the frame (strategy `optimal`).

    Parameters
    ----------
    heatmap : Heatmap
        Its ``sub`` (2·rows, 2·cols) values in [0, 1]; a sub-cell is free when its value is 0.
    m_cell : (int, int)
        M, the drone's cell (row, col).

    Returns
    -------
    Candidates
        Every window whose four sub-cells are zero (S′, S_n, B_m are not computed).
    """
    rows, cols = free_windows(heatmap.sub == 0)
    return Candidates(frame=heatmap.frame, m_cell=m_cell, sub_rows=rows, sub_cols=cols)
