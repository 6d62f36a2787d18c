"""The power stage of calibration (SPEC §13, "a model that generalises").

With the trajectories fixed, power is linear in θ (`eaoa.flight.power`): P = F·θ. The fit is a
bounded, regularised least squares:

* **logged power samples** — at every battery sample inside a flight's window, the features of
  the *measured* motion there (the log's ground speed, its rate of change and the climb rate,
  smoothed over 1 s) against the measured V·I;
* **energies** — each window's (and each timed leg's) energy over the predicted trajectory;
* **priors** — every free parameter is drawn towards its ``prior`` in the profile (else the
  starting profile's value) with the standard deviation a quarter of its physical range (the
  profile's ``range``), so a parameter the data do not see keeps its prior instead of running
  to a bound.

The energy rows and the sample rows are two groups, each whitened by its own residual scale
(from a first fit without priors): the samples carry wind gusts and transients where the
logged motion lags the power, so they weigh less than the energies wherever the two disagree
(on the M100, energies and samples weighed alike give P0 ≈ 52 W and miss a held-out payload by
7 %; the energies over two payloads say P0 ≈ 0). From the whitened system, ``(AᵀA)⁻¹`` gives
each parameter's standard deviation; a parameter is *identified* when that is at most half its
prior standard deviation; its interval is the 95 % one (±1.96 sd), clipped to the range —
or, with ``bootstrap``, the 2.5–97.5 percentiles of refits on flights drawn with replacement
(what `eaoa calibrate` writes: the samples of one flight are correlated, so (AᵀA)⁻¹ is
optimistic).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from scipy.optimize import lsq_linear

from eaoa.flight.power import THETA, power_features, theta
from eaoa.flight.vehicle import Vehicle

__all__ = ["PowerFit", "fit_power", "sample_rows", "theta_bounds"]



#: fewer flights than this are too few to draw from: their intervals come from (AᵀA)⁻¹
MIN_BOOTSTRAP = 10


def theta_bounds(v: Vehicle, name: str) -> tuple[float, float]:
    """The physical range of the θ entry `name` (θ holds 1/η_c and −k_d)."""
    lo, hi = v.range_of(name)
    if name == "climb_efficiency":
        return 1.0 / hi, 1.0 / lo
    if name == "descent_factor":
        return -hi, -lo
    return lo, hi


def _smooth(y: np.ndarray, n: int) -> np.ndarray:
    if n <= 1 or len(y) < n:
        return y
    return np.convolve(y, np.ones(n) / n, mode="same")


def sample_rows(case, v: Vehicle) -> tuple[np.ndarray, np.ndarray]:
    """(F, P): the power features of the measured motion at every battery sample inside the
    case's window, and the measured power there [W]. Empty when the track is too short."""
    log = case.log
    t = log.t_pos
    w = case.measured
    if len(t) < 20 or not log.has_battery:
        return np.zeros((0, len(THETA))), np.zeros(0)
    dt = float(np.median(np.diff(t)))
    n = max(round(1.0 / dt), 1)
    vh = _smooth(log.speed()[1], n)
    ah = _smooth(np.gradient(vh, t), n)
    vz = _smooth(np.gradient(_smooth(log.z, n), t), n)
    tp = log.t_power
    inside = (tp > w.t0 + 1.0) & (tp < w.t1 - 1.0)
    ts = tp[inside]
    air = None
    if log.wind is not None:  # the air speed: the ground velocity (from the track) less the wind
        ve = _smooth(np.gradient(log.x, t), n)
        vn = _smooth(np.gradient(log.y, t), n)
        air = np.interp(ts, t, np.hypot(ve - log.wind[0], vn - log.wind[1]))
    feats = power_features(v, case.payload_kg, np.interp(ts, t, vh), np.interp(ts, t, ah),
                           np.interp(ts, t, vz), air_h=air)
    # the power is averaged like the motion, so a peak on either side lines up with the other's
    dtp = float(np.median(np.diff(tp))) if len(tp) > 1 else dt
    power = _smooth(log.power, max(round(1.0 / dtp), 1))
    return feats, power[inside]


class PowerFit:
    """The result of `fit_power`: parameter name → value, identified, 95 % interval."""

    def __init__(self, values: dict[str, float], identified: dict[str, bool],
                 intervals: dict[str, tuple[float, float]], cost: float = 0.0,
                 scales: tuple[float, ...] = ()):
        self.values = values
        self.identified = identified
        self.intervals = intervals
        #: ½·Σ of the squared whitened residuals (data and priors) at the solution
        self.cost = cost
        #: each group's residual scale the rows were whitened by
        self.scales = scales


def _to_param(name: str, x):
    """θ entry → profile parameter (1/η_c → η_c, −k_d → k_d)."""
    if name == "climb_efficiency":
        return 1.0 / x
    if name == "descent_factor":
        return -x
    return x


def fit_power(cases: Sequence, v: Vehicle, free: Sequence[str], energy_rows,
              scales: Sequence[float] | None = None, bootstrap: int = 0,
              seed: int = 0) -> PowerFit:
    """Fit the power parameters `free` of `v` on `cases` (see the module's text).

    `energy_rows(cases, v)` gives the energy rows (A, b), relative to the measured energies;
    `scales`: the groups' residual scales (default: from a first fit without priors), given
    when fits of several `v` are to be compared by their cost. `bootstrap` > 0: the intervals
    and identified flags come from that many refits on flights drawn with replacement (a
    flight's samples are correlated, so the flights, not the samples, are the independent
    draws; only with at least `MIN_BOOTSTRAP` flights); else from the whitened system's
    (AᵀA)⁻¹."""
    th = theta(v)
    idx = [THETA.index(k) for k in free]
    fixed = [i for i in range(len(THETA)) if i not in idx]
    # per flight: its energy rows (A, b) and its logged power samples (a flight's samples
    # weigh like one row together); None where it has too few
    energy, samples = [], []
    for c in cases:
        A_e, b_e = energy_rows([c], v)
        energy.append((A_e, b_e))
        F, P = sample_rows(c, v)
        if len(P) < 5:
            samples.append(None)
            continue
        scale = float(np.mean(P))
        wgt = 1.0 / math.sqrt(len(P))
        samples.append((wgt * F / scale, wgt * P / scale))
    bounds = [theta_bounds(v, THETA[i]) for i in idx]
    lo = np.array([x[0] for x in bounds])
    hi = np.array([x[1] for x in bounds])
    th_prior = theta(v.with_params(**{k: x for k, x in v.priors.items() if k in THETA}))
    x0 = np.clip(th_prior[idx], lo, hi)
    sd_prior = (hi - lo) / 4.0

    def solve(pick: Sequence[int], scl):
        e = [energy[i] for i in pick]
        smp = [samples[i] for i in pick]
        ge = None
        if e:
            A = np.vstack([a for a, _ in e])
            b = np.concatenate([bb for _, bb in e])
            ge = (A[:, idx], b - A[:, fixed] @ th[fixed], len(b))
        gs = None
        got = [x for x in smp if x is not None]
        if got:
            A = np.vstack([a for a, _ in got])
            b = np.concatenate([bb for _, bb in got])
            gs = (A[:, idx], b - A[:, fixed] @ th[fixed], len(got))
        used = [g for g in (ge, gs) if g is not None]
        if scl is None:  # each group's noise scale from a fit without priors (never below 0.5 %)
            first = lsq_linear(np.vstack([g[0] for g in used]), np.concatenate([g[1] for g in used]),
                               bounds=(lo, hi))
            scl = [max(math.sqrt(float(np.sum((A @ first.x - b) ** 2)) / max(n, 1)), 0.005)
                   for A, b, n in used]
        Aw = np.vstack([*(A / s_g for (A, _, _), s_g in zip(used, scl, strict=True)),
                        np.diag(1.0 / sd_prior)])
        bw = np.concatenate([*(b / s_g for (_, b, _), s_g in zip(used, scl, strict=True)),
                             x0 / sd_prior])
        return lsq_linear(Aw, bw, bounds=(lo, hi)), Aw, list(scl)

    everyone = list(range(len(cases)))
    sol, Aw, scales = solve(everyone, scales)
    if bootstrap > 0 and len(cases) >= MIN_BOOTSTRAP:
        rng = np.random.default_rng(seed)
        draws = np.array([solve(rng.integers(0, len(cases), len(cases)), scales)[0].x
                          for _ in range(bootstrap)])
        sd = draws.std(axis=0)
        lo_b, hi_b = np.percentile(draws, 2.5, axis=0), np.percentile(draws, 97.5, axis=0)
    else:
        cov = np.linalg.pinv(Aw.T @ Aw)
        sd = np.sqrt(np.maximum(np.diag(cov), 0.0))
        lo_b = np.maximum(sol.x - 1.96 * sd, lo)
        hi_b = np.minimum(sol.x + 1.96 * sd, hi)
    values, identified, intervals = {}, {}, {}
    for k, i in enumerate(idx):
        name = THETA[i]
        values[name] = float(_to_param(name, sol.x[k]))
        identified[name] = bool(sd[k] <= 0.5 * sd_prior[k])
        a, z = _to_param(name, lo_b[k]), _to_param(name, hi_b[k])
        intervals[name] = (float(min(a, z)), float(max(a, z)))
    return PowerFit(values, identified, intervals, float(sol.cost), tuple(scales))
