"""Strategy `paper`: the paper's Algorithms 1–4 (§3.4) as SPEC §5 resolves them.

1. M is the Γ cell of the drone's projection; if v(M) = 0 the path is unchanged (Alg. 1).
2. S′ = the zero cell nearest to M (Alg. 2 + 3). Distances are metric between cell centres,
   d = √((Δrow·L′)² + (Δcol·W′)²) (Alg. 3 writes W and L unsquared: a typo). The paper's
   "reverse spiral" is the ring search `ring_search`: ring k holds the cells at Chebyshev
   distance k from M; the search goes on while a later ring could hold a closer cell (ring k is
   at least k·min(W′, L′) away), so a zero cell found in an early ring does not end it. Alg. 2's
   test ``i ≠ M.I ∧ k ≠ M.K`` means ``∨`` (skip M alone) and Alg. 3's ``minIndex`` starts at 0.
   `vector_search` gives the same answer in one vectorised pass over all zero cells.
3. S_n = the zero cells at that least distance (ties within `TIE_TOL`); S′ is the first of S_n
   by the tie rule of `eaoa.avoidance.objective`. B_m = the non-zero cells of the
   8-neighbourhood of S′ (Alg. 4). G = B_m ∪ S_n.
4. Subdivision (Alg. 1, last steps): the candidates ("v′", the set (S_n)′) are the 2×2 blocks
   of zero sub-cells lying inside G's cells, at any half-cell offset. S′ itself is one when its
   four sub-cells are zero, so the nearest candidate is never farther than S′.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from eaoa.avoidance.objective import TIE_TOL, Candidates
from eaoa.avoidance.optimal import free_windows
from eaoa.errors import UserInputError
from eaoa.frontal.types import Frame, Heatmap

__all__ = [
    "SEARCHES",
    "boundary_cells",
    "nearest_zero_cells",
    "paper_candidates",
    "ring_search",
    "vector_search",
]

Cells = tuple[tuple[int, int], ...]


def _tie_ordered(rr: np.ndarray, cc: np.ndarray, m: tuple[int, int]) -> Cells:
    """Cells (rr, cc), all at the least distance, in the tie rule's order."""
    order = np.lexsort((cc, rr, np.abs(rr - m[0])))
    return tuple(zip(rr[order].tolist(), cc[order].tolist(), strict=True))


def _ordered(
    rr: np.ndarray, cc: np.ndarray, d: np.ndarray, m: tuple[int, int]
) -> tuple[float, Cells]:
    """S_n from zero cells (rr, cc) at distances d: those at the least distance, tie-ordered."""
    if d.size == 0:
        return float("inf"), ()
    best = float(d.min())
    keep = d <= best + TIE_TOL
    return best, _tie_ordered(rr[keep], cc[keep], m)


@lru_cache(maxsize=64)
def _cell_distances(frame: Frame, m: tuple[int, int]) -> np.ndarray:
    """Metric distance from M's centre to every cell centre of Γ (rows, cols) [m], read-only."""
    rr, cc = np.indices((frame.rows, frame.cols))
    d = np.hypot((rr - m[0]) * frame.cell_h, (cc - m[1]) * frame.cell_w)
    d.setflags(write=False)
    return d


def vector_search(values: np.ndarray, frame: Frame, m: tuple[int, int]) -> tuple[float, Cells]:
    """Nearest zero cells to M in one vectorised pass (masked distance over all zero cells).

    Parameters
    ----------
    values : ndarray, shape (rows, cols)
        Heatmap v over Γ, in [0, 1].
    frame : Frame
        Gives the cell sizes L′ (up) and W′ (across) [m].
    m : (int, int)
        M (row, col).

    Returns
    -------
    (float, tuple of (row, col))
        The least distance d(S′, M) [m] (inf when Γ has no zero cell) and S_n, ordered by the
        tie rule (S′ first).
    """
    d = np.where(values == 0, _cell_distances(frame, (int(m[0]), int(m[1]))), np.inf)
    best = float(d.min())
    if best == np.inf:
        return best, ()
    rr, cc = np.nonzero(d <= best + TIE_TOL)
    return best, _tie_ordered(rr, cc, m)


def ring_search(values: np.ndarray, frame: Frame, m: tuple[int, int]) -> tuple[float, Cells]:
    """Nearest zero cells to M by the paper's ring ("reverse spiral") search (Alg. 2, 3).

    Same parameters and result as `vector_search`. Rings k = 0, 1, 2, … (cells at Chebyshev
    distance k from M, clipped to Γ) are scanned, each ring vectorised; the search stops once
    k·min(W′, L′) exceeds the best distance found (no later ring can hold a closer or tied cell)
    or the rings leave Γ.
    """
    rows, cols = values.shape
    mr, mc = m
    step = min(frame.cell_w, frame.cell_h)
    kmax = max(mr, rows - 1 - mr, mc, cols - 1 - mc)
    best = np.inf
    found_r: list[np.ndarray] = []
    found_c: list[np.ndarray] = []
    for k in range(kmax + 1):
        if k * step > best + TIE_TOL:
            break
        if k == 0:
            rr, cc = np.array([mr]), np.array([mc])
        else:
            span = np.arange(mc - k, mc + k + 1)
            side = np.arange(mr - k + 1, mr + k)
            rr = np.concatenate(
                (np.full(span.size, mr - k), np.full(span.size, mr + k), side, side)
            )
            cc = np.concatenate(
                (span, span, np.full(side.size, mc - k), np.full(side.size, mc + k))
            )
            inside = (rr >= 0) & (rr < rows) & (cc >= 0) & (cc < cols)
            rr, cc = rr[inside], cc[inside]
        zero = values[rr, cc] == 0
        if not zero.any():
            continue
        rr, cc = rr[zero], cc[zero]
        d = np.hypot((rr - mr) * frame.cell_h, (cc - mc) * frame.cell_w)
        best = min(best, float(d.min()))
        found_r.append(rr)
        found_c.append(cc)
    if not found_r:
        return float("inf"), ()
    rr, cc = np.concatenate(found_r), np.concatenate(found_c)
    d = np.hypot((rr - mr) * frame.cell_h, (cc - mc) * frame.cell_w)
    return _ordered(rr, cc, d, m)


#: The two implementations of the S′ / S_n search (they give the same answer).
SEARCHES = {"vector": vector_search, "ring": ring_search}


def nearest_zero_cells(
    values: np.ndarray, frame: Frame, m: tuple[int, int], search: str = "vector"
) -> tuple[float, Cells]:
    """d(S′, M) [m] and S_n (S′ first), by ``search`` ("vector" or "ring"; same answer)."""
    try:
        fn = SEARCHES[search]
    except KeyError:
        raise UserInputError(
            f"unknown search {search!r}; valid choices: {', '.join(SEARCHES)}"
        ) from None
    return fn(values, frame, m)


def boundary_cells(values: np.ndarray, s_prime: tuple[int, int]) -> Cells:
    """B_m: the non-zero cells in the 8-neighbourhood of S′ (Alg. 4, ``∧`` read as ``∨``).

    Row-major order; cells outside Γ are skipped.
    """
    rows, cols = values.shape
    r, c = s_prime
    r0, r1, c0, c1 = max(r - 1, 0), min(r + 2, rows), max(c - 1, 0), min(c + 2, cols)
    rr, cc = np.nonzero(values[r0:r1, c0:c1] > 0)
    return tuple(
        (a + r0, b + c0)
        for a, b in zip(rr.tolist(), cc.tolist(), strict=True)
        if (a + r0, b + c0) != (r, c)
    )


def paper_candidates(
    heatmap: Heatmap, m_cell: tuple[int, int], search: str = "vector"
) -> Candidates:
    """The candidate windows of the paper's strategy: free 2×2 sub-blocks inside G = B_m ∪ S_n.

    Parameters
    ----------
    heatmap : Heatmap
        ``values`` (rows, cols) and ``sub`` (2·rows, 2·cols) in [0, 1].
    m_cell : (int, int)
        M (row, col).
    search : {"vector", "ring"}
        Implementation of the S′ search (same result).

    Returns
    -------
    Candidates
        With ``s_prime``, ``s_n`` and ``b_m`` filled; no window when Γ has no zero cell (S_n = ∅).
    """
    frame, values = heatmap.frame, heatmap.values
    _, s_n = nearest_zero_cells(values, frame, m_cell, search)
    if not s_n:
        empty = np.zeros(0, dtype=np.intp)
        return Candidates(
            frame, m_cell, empty, empty, notes=("no zero cell in the frame (S_n = ∅)",)
        )
    s_prime = s_n[0]
    b_m = boundary_cells(values, s_prime)
    g_rows, g_cols = zip(*(s_n + b_m), strict=True)
    r0, r1, c0, c1 = min(g_rows), max(g_rows) + 1, min(g_cols), max(g_cols) + 1
    h, w = r1 - r0, c1 - c0
    in_g = np.zeros((h, 1, w, 1), dtype=bool)
    in_g[np.array(g_rows) - r0, 0, np.array(g_cols) - c0, 0] = True
    free = (heatmap.sub[2 * r0 : 2 * r1, 2 * c0 : 2 * c1] == 0).reshape(h, 2, w, 2)
    allowed = (free & in_g).reshape(2 * h, 2 * w)  # each cell of G onto its 2×2 sub-cells
    sr, sc = free_windows(allowed)
    return Candidates(frame, m_cell, sr + 2 * r0, sc + 2 * c0, s_prime=s_prime, s_n=s_n, b_m=b_m)
