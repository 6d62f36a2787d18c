"""Gain in completion time over speed and rotation rate (the paper's Figures 19 and 23).

The path of each method does not depend on v and ω under the linear energy model, so T and ΣΦ
are planned once and τ = T/v + ΣΦ/ω (Eq. 11) is evaluated over the grid of (v, ω). `sweep`
plans and measures a scenario; `write_sweep` writes its figure and CSV (`eaoa sweep`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path as FsPath

import numpy as np

from eaoa.errors import UserInputError
from eaoa.metrics import completion_time

__all__ = [
    "FIGURES",
    "RATES",
    "SPEEDS",
    "Sweep",
    "default_baseline",
    "figure_points",
    "sweep",
    "time_gain_sweep",
    "write_csv",
    "write_sweep",
]

#: The paper's ranges, v from 4 to 14 m/s and ω from 10 to 60 deg/s, in six steps each (the text
#: gives the ranges only; over these points the paper's own Table 2 paths give exactly the
#: 15.95 % mean gain it quotes for Figure 23, where eleven steps give 15.79 %). The shipped batch
#: configs ``figure-19`` and ``figure-23`` run the same points (`figure_points`).
SPEEDS = np.linspace(4.0, 14.0, 6)
RATES = np.linspace(10.0, 60.0, 6)

#: The shipped batch config of each figure and the paper's scenario it sweeps.
FIGURES: dict[str, str] = {"figure-19": "scenario-1", "figure-23": "scenario-2"}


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


def figure_points(speeds=SPEEDS, rates=RATES) -> list[dict[str, float]]:
    """The (v, ω) points of both panels, in `Sweep.rows` order — panel (a) ``(speeds[i],
    rates[i])``, then (b) ``(speeds[i], rates[K−1−i])`` — as the batch configs' ``parameters``:
    ``[{"uav.speed": v [m/s], "uav.rotation_rate": ω [deg/s]}, …]``."""
    v, w = np.asarray(speeds, dtype=float), np.asarray(rates, dtype=float)
    if len(v) != len(w):
        raise ValueError(f"the panels pair speeds with rates: {len(v)} speeds, {len(w)} rates")
    pairs = [*zip(v, w, strict=True), *zip(v, w[::-1], strict=True)]
    return [{"uav.speed": float(a), "uav.rotation_rate": float(b)} for a, b in pairs]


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


def default_baseline(scenario_name: str) -> str:
    """The method a scenario's gains are measured against: the baseline the paper compares
    with on the scenario it rebuilds (`eaoa.paper.reproduce.PAPER`: ``basic-edge`` for paper-1,
    ref. [31]'s ``egcpp`` for paper-2 and paper-2-grid31), else the 2-D ``basic`` approach."""
    from eaoa.paper.reproduce import PAPER

    return next((p.baseline for p in PAPER.values() if scenario_name in p.builtins), "basic")


def sweep(
    scenario,
    baseline: str | None = None,
    *,
    progress: Callable[[str, int, int], None] | None = None,
) -> Sweep:
    """Plan ``scenario`` with EAOA and ``baseline`` (default `default_baseline`) and sweep the
    gain in completion time over the paper's speeds and rotation rates."""
    from eaoa.pipeline import compare, resolve_methods

    base = baseline or default_baseline(scenario.name)
    if base == "eaoa":
        raise UserInputError("--baseline: must differ from eaoa")
    resolve_methods([base])
    cmp = compare(scenario, [base, "eaoa"], with_coverage=False, progress=progress,
                  partial=False)
    e, b = cmp.outcomes["eaoa"].metrics, cmp.outcomes[base].metrics
    return time_gain_sweep(scenario.name, base, (e.length_m, e.turn_deg), (b.length_m, b.turn_deg))


def write_csv(result: Sweep, path) -> FsPath:
    """``panel,speed_mps,rotation_rate_dps,time_gain_pct``, one row per point of both panels."""
    lines = ["panel,speed_mps,rotation_rate_dps,time_gain_pct"]
    lines += [f"{p},{v:.3f},{w:.3f},{g:.6f}" for p, v, w, g in result.rows()]
    out = FsPath(path)
    out.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return out


def write_sweep(out_dir, result: Sweep) -> list[FsPath]:
    """``DIR/sweep-<scenario>.png`` (both panels) and ``DIR/sweep-<scenario>.csv``."""
    from eaoa.viz import plot_sweep, save_figure

    out = FsPath(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    stem = f"sweep-{result.scenario}"
    fig = plot_sweep(result.speeds, result.rates, result.gains_a, result.gains_b,
                     baseline=result.baseline,
                     title=f"{result.scenario}: gain in completion time of EAOA over {result.baseline}")
    return [save_figure(fig, out / f"{stem}.png"), write_csv(result, out / f"{stem}.csv")]
