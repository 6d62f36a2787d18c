"""Strategy `optimal` (beyond the paper; SPEC §5): every free UAV-sized window of the frame.

A candidate is any 2×2 block of sub-cells (one Γ cell in size) at half-cell stride anywhere in
the frame whose four sub-cells are all zero. The nearest to M is then the exact optimum over all
positions of the UAV on the half-cell lattice, which the paper's local search (`paper`) may miss.
The windows come from shifted ANDs of the free sub-cells: no loop over cells.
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
        Row-major order. A window is free when the AND of its ``size`` rows, then of its
        ``size`` columns, holds: ``size − 1`` shifted ANDs of whole views each way (exact, no
        arithmetic; for the UAV's 2 × 2 windows one each way).
    """
    free = np.asarray(free, dtype=bool)
    r, c = free.shape
    if r < size or c < size:
        empty = np.zeros(0, dtype=np.intp)
        return empty, empty
    nr, nc = r - size + 1, c - size + 1
    down = free[:nr].copy()
    for k in range(1, size):
        down &= free[k : k + nr]
    box = down[:, :nc].copy()
    for k in range(1, size):
        box &= down[:, k : k + nc]
    rows, cols = np.nonzero(box)
    return rows.astype(np.intp, copy=False), cols.astype(np.intp, copy=False)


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
