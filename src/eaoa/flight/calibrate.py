"""Fit a vehicle profile to real flights by least squares (SPEC §13).

Two stages, both on the flights given and nothing else:

1. **kinematics** (times): `scipy.optimize.least_squares` over a few limits of the autopilot
   (acceleration, jerk, climb/descent speeds, settling at stops, or speed cap and corner radius
   for pass-through waypoints) so that the predicted window times — and, where the log records
   the mission items reached, every leg's time — match the measured ones;
2. **power** (energy): with the trajectories fixed, the energy of a window is linear in the power
   parameters θ (`eaoa.flight.power`), so `scipy.optimize.lsq_linear` fits them, with physical
   bounds, on the relative energy errors (and per-leg energies where the log times the legs).

`residuals` reports each flight's predicted vs measured figures; `cross_validate` refits on all
but a fold of flights and predicts the held-out ones, so a held-out error is never a fit residual.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path as FsPath

import numpy as np
from scipy.optimize import least_squares

from eaoa.errors import UserInputError
from eaoa.flight.fit_power import fit_power
from eaoa.flight.logs import FlightLog, Window, read_log
from eaoa.flight.mission import NAV_WAYPOINT, Mission, read_mission
from eaoa.flight.trajectory import Trajectory, build_route, solve
from eaoa.flight.vehicle import Vehicle

__all__ = [
    "CaseResult",
    "FlightCase",
    "cross_validate",
    "find_mission",
    "fit",
    "load_case",
    "phase_summary",
    "predict_case",
    "residuals",
    "summary",
]

@dataclass(frozen=True)
class FlightCase:
    """A real flight: its log, the mission flown, the payload [kg] and the measured window
    (``window`` = ``mission`` or ``flight``); ``reach`` the measured times [s] at which each
    NAV_WAYPOINT was reached (empty when the log does not record them)."""

    name: str
    log: FlightLog
    mission: Mission
    payload_kg: float
    window: str
    measured: Window
    reach: np.ndarray
    climb_s: float = math.nan
    descent_s: float = math.nan


@dataclass(frozen=True)
class CaseResult:
    """Predicted vs measured figures of one flight's window."""

    name: str
    window: str
    payload_kg: float
    time_s: float
    time_meas_s: float
    energy_kj: float
    energy_meas_kj: float
    #: per phase the log measures (``takeoff``, ``mission``, ``return`` where it records the
    #: waypoints reached; ``flight``, lift-off to touch-down, always): (time [s], measured time
    #: [s], energy [kJ], measured energy [kJ])
    phases: Mapping[str, tuple[float, float, float, float]] = field(default_factory=dict)

    def phase_errors(self) -> dict[str, tuple[float, float]]:
        """Relative (time, energy) error (predicted − measured) / measured of each phase."""
        return {name: ((t - tm) / tm, (e - em) / em)
                for name, (t, tm, e, em) in self.phases.items() if tm > 0 and em > 0}

    @property
    def time_err(self) -> float:
        """Relative time error (predicted − measured) / measured."""
        return (self.time_s - self.time_meas_s) / self.time_meas_s

    @property
    def energy_err(self) -> float:
        return (self.energy_kj - self.energy_meas_kj) / self.energy_meas_kj


def find_mission(log_path: str) -> str | None:
    """The mission file beside a log, by the data sets' conventions: ``X.mission.txt`` for
    ``X.mat``/``X.bin``, or ``../missions/N.waypoints`` for a CMU ``logs/N.csv``."""
    p = FsPath(log_path)
    for cand in (p.with_suffix(".mission.txt"), p.with_suffix(".waypoints"),
                 p.parent.parent / "missions" / f"{p.stem}.waypoints", p.with_suffix(".plan")):
        if cand.is_file():
            return str(cand)
    return None


def _cmu_payload(log_path: str) -> float | None:
    """Payload [kg] of a CMU flight from the data set's parameters.csv (grams) beside logs/."""
    p = FsPath(log_path)
    table = p.parent.parent / "parameters.csv"
    if not table.is_file():
        return None
    with table.open(newline="") as fh:
        for row in csv.DictReader(fh):
            if row.get("flight") == p.stem:
                try:
                    g = float(row["payload"])
                except (KeyError, ValueError):
                    return None
                return g / 1000.0 if g > 20 else g  # the table gives grams (0, 500)
    return None


def _reach_times(log: FlightLog) -> np.ndarray:
    ev = log.events
    out = [ev[k + 1][0] for k, e in enumerate(ev[:-1]) if e[2] == NAV_WAYPOINT]
    return np.asarray(out, dtype=float)


def load_case(log_path: str, mission_path: str | None = None, payload_kg: float | None = None) -> FlightCase:
    """A flight from its log file and mission file (found beside the log when not given).

    Raises
    ------
    UserInputError
        A log without battery data, no mission file, or a mission without waypoints.
    """
    log = read_log(log_path)
    log.require_battery()
    mpath = mission_path or find_mission(log_path)
    if mpath is None:
        raise UserInputError(f"{log_path}: no mission file given (--mission) nor found beside the log")
    mission = read_mission(mpath)
    from eaoa.flight.fly import log_mismatch

    if (why := log_mismatch(mission, log)) is not None:  # fitting on it would fit nonsense
        raise UserInputError(why)
    if payload_kg is None:
        payload_kg = (_cmu_payload(log_path) if log.layout == "cmu" else None) or 0.0
    reach = _reach_times(log)
    window = "mission" if len(reach) >= 2 else "flight"
    measured = log.window(window)
    climb = descent = math.nan
    if window == "flight":
        climb, descent = _vertical_marks(log.t_pos, log.z, measured, _mission_height(mission))
    return FlightCase(FsPath(log_path).stem, log, mission, float(payload_kg), window,
                      measured, reach, climb, descent)


#: share of the mission height that marks the end of the climb and the start of the descent
MARK = 0.6


def _mission_height(mission: Mission) -> float:
    z = mission.table[:, 6]
    z = z[np.isfinite(z)]
    return float(z.max()) if len(z) else 0.0


def _vertical_marks(t, z, w: Window, height: float) -> tuple[float, float]:
    """Time [s] from the window start until the height first reaches MARK·height, and from
    the last time it is there to the window end (NaN when the track does not tell)."""
    if height < 5.0 or len(t) < 10:
        return math.nan, math.nan
    inside = (t >= w.t0) & (t <= w.t1)
    tt, zz = t[inside], z[inside] - np.median(z[inside][:5]) if inside.sum() >= 5 else z[inside]
    above = np.flatnonzero(zz >= MARK * height)
    if len(above) < 2:
        return math.nan, math.nan
    return float(tt[above[0]] - w.t0), float(w.t1 - tt[above[-1]])


def _solve(case: FlightCase, v: Vehicle, features: bool = False) -> Trajectory:
    """The case's mission flown by `v` in the wind its log estimates (calm without one)."""
    return solve(build_route(case.mission, v), v, case.payload_kg, features=features,
                 wind=case.log.wind)


def _window_legs(tr: Trajectory, window: str) -> np.ndarray:
    if window == "mission":
        return tr.route.phase == 1
    return np.ones(len(tr.length), dtype=bool)


def predict_case(case: FlightCase, v: Vehicle) -> CaseResult:
    """The predicted figures of the case's window flown by `v`, and of every phase the log
    measures (`eaoa.flight.fly.compare_with_log`)."""
    from eaoa.flight.fly import FlightReport, compare_with_log

    tr = _solve(case, v)
    sel = _window_legs(tr, case.window)
    measured = compare_with_log(FlightReport(v, case.payload_kg, tr, ()), case.log).phases
    predicted = {**tr.phases, "flight": (tr.time_s, tr.energy_kj)}
    phases = {name: (float(predicted[name][0]), float(got[0]), float(predicted[name][1]),
                     float(got[1]))
              for name, got in measured.items() if got is not None and name in predicted}
    return CaseResult(case.name, case.window, case.payload_kg, float(tr.leg_time[sel].sum()),
                      case.measured.time_s, float(tr.energy_j[sel].sum() / 1000.0),
                      case.measured.energy_kj, phases)


def residuals(cases: Sequence[FlightCase], v: Vehicle) -> list[CaseResult]:
    """Predicted vs measured for every case (with `v` as it is: fit residuals if `v` was fitted
    on these cases)."""
    return [predict_case(c, v) for c in cases]


def _leg_intervals(case: FlightCase, tr: Trajectory) -> tuple[np.ndarray, np.ndarray | None] | None:
    """Cumulative predicted time and features at the reached waypoints, if they match the log."""
    wv = np.flatnonzero(tr.route.waypoint)
    if len(case.reach) < 2 or len(wv) != len(case.reach):
        return None
    t_end = np.cumsum(tr.leg_time)[wv - 1]
    f_end = None if tr.features is None else np.cumsum(tr.features, axis=0)[wv - 1]
    return t_end, f_end


def _predicted_marks(tr: Trajectory, height: float) -> tuple[float, float]:
    """Predicted climb and descent marks of `_vertical_marks` [s], from the vertical legs."""
    pts = tr.route.points
    t_end = np.cumsum(tr.leg_time)
    t_begin = t_end - tr.leg_time
    level = MARK * height
    up = np.flatnonzero((pts[:-1, 2] < level) & (pts[1:, 2] >= level))
    down = np.flatnonzero((pts[:-1, 2] >= level) & (pts[1:, 2] < level))
    if not len(up) or not len(down):
        return math.nan, math.nan
    i, k = int(up[0]), int(down[-1])

    def crossing(leg: int) -> float:
        """Time into `leg` [s] at which it crosses `level` (speed profile sampled)."""
        tau = np.linspace(0.0, tr.t_move[leg], 200)
        _, _, s = tr.leg_profile(leg, tau)
        z = pts[leg, 2] + s / tr.length[leg] * (pts[leg + 1, 2] - pts[leg, 2])
        j = int(np.argmax(z >= level)) if pts[leg + 1, 2] > pts[leg, 2] else int(np.argmax(z < level))
        return float(tau[j])

    pre = tr.t_pre if i == 0 else 0.0
    t_up = t_begin[i] + pre + crossing(i)
    t_down = t_begin[k] + crossing(k)
    return t_up, tr.time_s - t_down


#: spacing [s] of the speed series `_speed_residuals` compares, and the lags it tries
SPEED_DT = 0.5
#: both speed series are averaged over this window [s] before they are compared
SMOOTH_S = 2.0
LAGS = np.arange(-6.0, 6.001, 0.1)


def _speed_residuals(case: FlightCase, tr: Trajectory) -> np.ndarray:
    """Predicted minus measured horizontal speed along the case's window, every `SPEED_DT`,
    divided by the window's mean measured speed: the shape of the speed profile — the ramps,
    the corner slowdowns, the cruise — not only its duration (SPEC §13, "a model that
    generalises"). The predicted window is stretched onto the measured one and shifted by the
    lag in `LAGS` that fits best (an autopilot reports a waypoint reached when its target, a
    leash ahead of the vehicle, gets there)."""
    sel = _window_legs(tr, case.window)
    legs = np.flatnonzero(sel)
    if not len(legs):
        return np.zeros(0)
    smp = tr.samples(0.1)
    t0p = float(tr.t_start[legs[0]] - (tr.t_pre if legs[0] == 0 else 0.0))
    t1p = float(tr.t_start[legs[-1]] + tr.t_move[legs[-1]] + tr.dwell[legs[-1]])
    w = case.measured
    n = max(int(w.time_s / SPEED_DT), 2)
    frac = (np.arange(n) + 0.5) / n
    t_meas, v_meas = case.log.speed()
    tm = w.t0 + frac[None, :] * w.time_s + LAGS[:, None]
    vm = np.interp(tm, t_meas, v_meas)
    k = max(round(SMOOTH_S / SPEED_DT), 1)  # both series over the same window: no sampling ripple
    vm = np.apply_along_axis(_smooth, 1, vm, k)
    d = np.diff(tr.route.points, axis=0)
    flat = np.hypot(d[:, 0], d[:, 1]) / np.maximum(tr.length, 1e-12)  # horizontal share of a leg
    speed_h = smp["speed"] * flat[smp["leg"].astype(int)]  # the log's speed is horizontal
    vp = _smooth(np.interp(t0p + frac * (t1p - t0p), smp["t"], speed_h), k)
    err = vp[None, :] - vm
    best = int(np.argmin((err**2).sum(axis=1)))
    scale = max(float(np.mean(vm[best])), 0.5)
    return err[best] / scale


def _kin_residuals(cases, v: Vehicle, speeds: bool = True) -> np.ndarray:
    out = []
    for c in cases:
        tr = _solve(c, v)
        if speeds:
            r = _speed_residuals(c, tr)
            out.extend(r / math.sqrt(max(len(r), 1)))
        if math.isfinite(c.climb_s):
            up, down = _predicted_marks(tr, _mission_height(c.mission))
            if math.isfinite(up):
                out.append((up - c.climb_s) / c.measured.time_s)
                out.append((down - c.descent_s) / c.measured.time_s)
        sel = _window_legs(tr, c.window)
        t_meas = c.measured.time_s
        legs = _leg_intervals(c, tr)
        if legs is not None:
            dp = np.diff(legs[0])
            dm = np.diff(c.reach)
            out.extend((dp - dm) / t_meas)
            out.append(math.sqrt(len(dp)) * (tr.leg_time[sel].sum() - t_meas) / t_meas)
        else:
            out.append((tr.leg_time[sel].sum() - t_meas) / t_meas)
    return np.asarray(out)


def _smooth(y: np.ndarray, n: int) -> np.ndarray:
    if n <= 1 or len(y) < n:
        return y
    return np.convolve(y, np.ones(n) / n, mode="same")


def speed_bins(case: FlightCase, width: float = 1.0, least: int = 15) -> tuple[np.ndarray, np.ndarray]:
    """Measured steady level flight of a case: (bin speed [m/s], median power [W]) over 1 m/s
    bins of horizontal speed, from samples inside the window, above half the mission height,
    with |vz| < 0.3 m/s and |dV/dt| < 0.3 m/s² (speed from the positions, smoothed over 1 s)."""
    log = case.log
    t = log.t_pos
    if len(t) < 20 or not log.has_battery:
        return np.zeros(0), np.zeros(0)
    dt = float(np.median(np.diff(t)))
    n = max(round(1.0 / dt), 1)
    vh = _smooth(log.speed()[1], n)
    vz = _smooth(np.gradient(log.z, t), 2 * n)
    acc = _smooth(np.gradient(vh, t), n)
    w = case.measured
    h = _mission_height(case.mission)
    sel = (t > w.t0 + 1) & (t < w.t1 - 1) & (log.z > 0.5 * h) & (np.abs(vz) < 0.3) & (np.abs(acc) < 0.3)
    p = np.interp(t[sel], log.t_power, log.power)
    k = np.floor(vh[sel] / width).astype(int)
    speeds, powers = [], []
    for b in np.unique(k):
        m = k == b
        if m.sum() >= least:
            speeds.append(float(np.median(vh[sel][m])))
            powers.append(float(np.median(p[m])))
    return np.asarray(speeds), np.asarray(powers)


def _power_system(cases, v: Vehicle, bins: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Rows of the linear energy fit: each window's energy, each timed leg's energy, and (with
    `bins`) each case's steady level-flight power per speed bin — all relative to the measured
    figure; a case's legs and bins together weigh as much as its window."""
    from eaoa.flight.power import power_features

    rows, rhs = [], []
    for c in cases:
        if bins:
            spd, pw = speed_bins(c)
            if len(spd) >= 2:
                wb = 1.0 / math.sqrt(len(spd))
                rows.append(wb * power_features(v, c.payload_kg, spd, 0.0, 0.0) / pw[:, None])
                rhs.append(np.full(len(spd), wb))
        tr = _solve(c, v, features=True)
        sel = _window_legs(tr, c.window)
        e_meas = c.measured.energy_kj * 1000.0
        legs = _leg_intervals(c, tr)
        if legs is not None:
            seg_f = np.diff(legs[1], axis=0)
            seg_e = np.array([c.log.energy_kj(a, b) * 1000.0 for a, b in
                              zip(c.reach[:-1], c.reach[1:], strict=True)])
            rows.append(seg_f / e_meas)
            rhs.append(seg_e / e_meas)
            w = math.sqrt(len(seg_e))
            rows.append(w * tr.features[sel].sum(axis=0)[None] / e_meas)
            rhs.append(np.array([w]))
        else:
            rows.append(tr.features[sel].sum(axis=0)[None] / e_meas)
            rhs.append(np.ones(1))
    return np.vstack(rows), np.concatenate(rhs)


def default_fit_params(cases: Sequence[FlightCase], v: Vehicle) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The parameters fitted by default: kinematics by waypoint mode, every power term."""
    if v.waypoint_mode == "stop":
        kin = ("accel", "jerk", "accel_z", "climb_speed", "descent_speed", "land_speed",
               "stop_settle", "takeoff_delay")
    else:
        kin = ("corner_keep",)  # accel, jerk, max_speed: firmware and datasheet (docs/flight-model.md)
    # every power term is free: the priors (`fit_power`) hold what the data do not see
    power = ("induced_factor", "profile_power", "drag_area", "climb_efficiency", "accel_factor",
             "descent_factor")
    if "wake_share" in v.ranges:  # a profile that bounds it has it fitted
        power = ("wake_share", *power)
    return kin, power


def _kin_intervals(sol, names, x, lo, hi):
    """Identified flags and 95 % intervals of the kinematic fit from its Jacobian: a parameter
    is identified when its interval spans less than half its range."""
    J = sol.jac * (1.0 / (hi - lo))[None, :]  # d residual / d x
    dof = max(len(sol.fun) - len(names), 1)
    s2 = float(np.sum(sol.fun**2)) / dof
    cov = np.linalg.pinv(J.T @ J) * s2
    sd = np.sqrt(np.maximum(np.diag(cov), 0.0))
    ident, ivals = {}, {}
    for k, name in enumerate(names):
        a, z = max(x[k] - 1.96 * sd[k], lo[k]), min(x[k] + 1.96 * sd[k], hi[k])
        ivals[name] = (float(a), float(z))
        ident[name] = bool(z - a < 0.5 * (hi[k] - lo[k]))
    return ident, ivals


def fit(cases: Sequence[FlightCase], v: Vehicle, *, kinematics: Sequence[str] | None = None,
        power: Sequence[str] | None = None, label: str | None = None,
        bins: bool | None = None, bootstrap: int = 0) -> Vehicle:
    """`v` with the chosen parameters fitted on `cases` (the others kept). `bins`: add each
    flight's steady level-flight power per speed bin to the energy fit (default: only when
    every flight carried the same payload — then they are what separates induced power from
    profile power and drag; with several payloads the energies alone fit better). `bootstrap`:
    the power parameters' intervals from that many refits on flights drawn with replacement
    (`fit_power`; else from the Jacobian)."""
    if not cases:
        raise UserInputError("calibrate: no flights given")
    dk, dp = default_fit_params(cases, v)
    kinematics = tuple(dk if kinematics is None else kinematics)
    power = tuple(dp if power is None else power)
    label = label or f"fitted on {len(cases)} flight(s): " + ", ".join(c.name for c in cases[:8]) + (
        " …" if len(cases) > 8 else "")
    if kinematics:
        lo = np.array([v.range_of(k)[0] for k in kinematics])
        hi = np.array([v.range_of(k)[1] for k in kinematics])
        x0 = np.array([getattr(v, k) for k in kinematics])
        # solve in z = 1 + (x − lo)/(hi − lo) ∈ [1, 2]: comparable steps for every parameter
        z0 = 1.0 + np.clip((x0 - lo) / (hi - lo), 0.01, 0.99)

        def to_x(z):
            return lo + (z - 1.0) * (hi - lo)

        def f(z):
            return _kin_residuals(cases, v.with_params(**dict(zip(kinematics, to_x(z), strict=True))))

        sol = least_squares(f, z0, bounds=(1.0, 2.0), diff_step=1e-2, max_nfev=300)
        x = to_x(sol.x)
        v = v.with_params(source=f"{label} (speed series and times, least squares)",
                          **dict(zip(kinematics, x, strict=True)))
        v = v.with_fit_info(*_kin_intervals(sol, kinematics, x, lo, hi))
    if power:
        if bins is None:
            bins = False

        def energy_rows(cs, veh):
            return _power_system(cs, veh, bins=bins)

        rest = tuple(p for p in power if p != "wake_share")
        if "wake_share" in power:
            v, pf = _fit_wake(cases, v, rest, energy_rows, label)
            if bootstrap:
                boot = fit_power(cases, v, rest, energy_rows, pf.scales, bootstrap=bootstrap)
                pf.identified = {**pf.identified, **boot.identified}
                pf.intervals = {**pf.intervals, **boot.intervals}
        else:
            pf = fit_power(cases, v, power, energy_rows, bootstrap=bootstrap)
        v = v.with_params(source=f"{label} (logged power and energies, bounded least squares "
                                 "with priors)", **pf.values)
        v = v.with_fit_info(pf.identified, pf.intervals)
    return v


def _fit_wake(cases, v: Vehicle, power: tuple[str, ...], energy_rows, label: str):
    """`wake_share` β enters the induced feature non-linearly: the linear power fit is solved on
    a grid of β over its range and refined by golden-section search on the whitened cost (the
    groups' scales held from the prior's fit, β's prior added like the others'). Its 95 %
    interval is where the cost stays within 1.92 (χ²₁/2) of the least; identified when that
    spans at most 1.96 prior sd (a posterior sd at most half the prior's, as `fit_power`)."""
    lo, hi = v.range_of("wake_share")
    prior = v.priors.get("wake_share", v.wake_share)
    sd = (hi - lo) / 4.0
    first = fit_power(cases, v.with_params(wake_share=prior), power, energy_rows)
    memo: dict[float, tuple[float, object]] = {}

    def cost(b: float) -> float:
        b = float(min(max(b, lo), hi))
        if b not in memo:
            pf = fit_power(cases, v.with_params(wake_share=b), power, energy_rows, first.scales)
            memo[b] = (pf.cost + 0.5 * ((b - prior) / sd) ** 2, pf)
        return memo[b][0]

    grid = np.linspace(lo, hi, 7)
    k = int(np.argmin([cost(b) for b in grid]))
    a, z = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    phi = (math.sqrt(5.0) - 1.0) / 2.0
    for _ in range(6):
        c, d = z - phi * (z - a), a + phi * (z - a)
        if cost(c) < cost(d):
            z = d
        else:
            a = c
    best = min(memo, key=lambda b: memo[b][0])
    c0, pf = memo[best]

    def edge(far: float) -> float:
        """Where the cost crosses c0 + 1.92 between `best` and `far` (bisection), or `far`."""
        if cost(far) <= c0 + 1.92:
            return far
        inner, outer = best, far
        for _ in range(4):
            mid = 0.5 * (inner + outer)
            inner, outer = (mid, outer) if cost(mid) <= c0 + 1.92 else (inner, mid)
        return 0.5 * (inner + outer)

    ival = (float(edge(lo)), float(edge(hi)))
    pf.values = {**pf.values, "wake_share": float(best)}
    pf.identified = {**pf.identified, "wake_share": bool(ival[1] - ival[0] <= 1.96 * sd)}
    pf.intervals = {**pf.intervals, "wake_share": ival}
    return v.with_params(wake_share=best), pf


def cross_validate(cases: Sequence[FlightCase], v: Vehicle, *, folds: int | None = None,
                   progress: Callable[[int, int], None] | None = None, **fit_kw) -> list[CaseResult]:
    """Held-out predictions: `folds`-fold (default leave-one-out) over `cases`, each fold
    predicted by a profile fitted on the other flights only (from `v`'s starting values)."""
    n = len(cases)
    if n < 2:
        raise UserInputError("calibrate: cross-validation needs at least 2 flights")
    k = n if folds is None else max(2, min(folds, n))
    order = np.arange(n)
    groups = [order[i::k] for i in range(k)]
    out: list[CaseResult | None] = [None] * n
    for g, held in enumerate(groups):
        train = [cases[i] for i in order if i not in set(held.tolist())]
        fitted = fit(train, v, **fit_kw)
        for i in held:
            out[i] = predict_case(cases[i], fitted)
        if progress:
            progress(g + 1, k)
    return [r for r in out if r is not None]


def phase_summary(results: Sequence[CaseResult]) -> dict[str, dict[str, float]]:
    """Per phase, over the flights that measure it: the number of flights and the least and
    greatest time and energy error [%] (signed: a phase predicted too long shows as +)."""
    out: dict[str, dict[str, float]] = {}
    errs = [r.phase_errors() for r in results]
    for name in ("takeoff", "mission", "return", "flight"):
        got = np.array([e[name] for e in errs if name in e]) * 100.0
        if len(got):
            out[name] = {"flights": len(got), "time_min_pct": float(got[:, 0].min()),
                         "time_max_pct": float(got[:, 0].max()),
                         "energy_min_pct": float(got[:, 1].min()),
                         "energy_max_pct": float(got[:, 1].max())}
    return out


def summary(results: Sequence[CaseResult]) -> dict[str, float]:
    """Median and 90th percentile of |error| [%] of energy and time, and their worst."""
    e = np.abs([r.energy_err for r in results]) * 100
    t = np.abs([r.time_err for r in results]) * 100
    return {"energy_median_pct": float(np.median(e)), "energy_p90_pct": float(np.percentile(e, 90)),
            "energy_max_pct": float(e.max()), "time_median_pct": float(np.median(t)),
            "time_p90_pct": float(np.percentile(t, 90)), "time_max_pct": float(t.max())}
