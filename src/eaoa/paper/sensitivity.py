"""Gain in completion time over speed and rotation rate (the paper's Figures 19 and 23).

The path of each method does not depend on v and ω under the linear energy model, so T and ΣΦ
are planned once and τ = T/v + ΣΦ/ω (Eq. 11) is evaluated over the grid of (v, ω).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from eaoa.metrics import completion_time

__all__ = ["RATES", "SPEEDS", "Sweep", "time_gain_sweep"]

#: The paper's ranges: v from 4 to 14 m/s, ω from 10 to 60 deg/s (11 values each).
SPEEDS = np.linspace(4.0, 14.0, 11)
RATES = np.linspace(10.0, 60.0, 11)


@dataclass(frozen=True, eq=False)
class Sweep:
    """Gains [%] of EAOA over a baseline on the (v, ω) grid.

    ``grid[i, j]`` is the gain at (speeds[i], rates[j]); ``gains_a[i]`` at (speeds[i], rates[i])
    (both increasing, Figures 19a/23a); ``gains_b[i]`` at (speeds[i], rates[K−1−i]) (speed
    increasing, rate decreasing, Figures 19b/23b).
    """

    scenario: str
    baseline: str
    speeds: np.ndarray
    rates: np.ndarray
    grid: np.ndarray

    @property
    def gains_a(self) -> np.ndarray:
        return np.diagonal(self.grid).copy()

    @property
    def gains_b(self) -> np.ndarray:
        return self.grid[np.arange(len(self.speeds)), np.arange(len(self.rates))[::-1]].copy()

    def rows(self) -> list[tuple[str, float, float, float]]:
        """(panel, v, ω, gain) rows of both panels, for the CSV."""
        k = len(self.speeds)
        a = [("a", self.speeds[i], self.rates[i], self.gains_a[i]) for i in range(k)]
        b = [("b", self.speeds[i], self.rates[k - 1 - i], self.gains_b[i]) for i in range(k)]
        return a + b


def time_gain_sweep(
    scenario: str,
    baseline: str,
    eaoa: tuple[float, float],
    base: tuple[float, float],
    speeds=SPEEDS,
    rates=RATES,
) -> Sweep:
    """Gain (τ_baseline − τ_eaoa)/τ_baseline × 100 [%] for (T [m], ΣΦ [deg]) of both paths."""
    v = np.asarray(speeds, dtype=float)
    w = np.asarray(rates, dtype=float)
    tau = np.vectorize(completion_time, otypes=[float])
    t_e = tau(eaoa[0], eaoa[1], v[:, None], w[None, :])
    t_b = tau(base[0], base[1], v[:, None], w[None, :])
    return Sweep(scenario, baseline, v, w, 100.0 * (t_b - t_e) / t_b)
