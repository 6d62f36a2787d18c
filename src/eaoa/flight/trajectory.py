"""The flown trajectory: a jerk- and acceleration-limited speed profile along the mission's legs
(SPEC §13).

`build_route` turns a `Mission` into straight legs between vertices (take-off climb, waypoints,
RTL climb, flight home, descent, landing) with, per vertex, whether the vehicle stops there, how
long it dwells (hold, settling, yawing to the next leg) and the corner radius it may cut a
pass-through corner with; per leg the commanded speed and the vertical limits.

`solve` gives every leg a symmetric S-curve speed profile (`eaoa.flight.scurve`), in closed form
and vectorised over the legs: a leg too short to reach its cruise speed peaks below it; a
pass-through corner of deflection δ with corner radius r is taken at √(a·r/tan(δ/2)) at most.
Energy = ∫P dt by Gauss–Legendre quadrature of `power.power_w` on every piece of the profile,
once per kind of leg (legs alike bit for bit share their samples).
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from eaoa.errors import UserInputError
from eaoa.flight.mission import (
    DO_CHANGE_SPEED,
    NAV_LAND,
    NAV_LOITER_TIME,
    NAV_RTL,
    NAV_TAKEOFF,
    NAV_WAYPOINT,
    Mission,
)
from eaoa.flight.power import air_speed, power_features, power_w
from eaoa.flight.scurve import (
    limit_passes,
    peak_bisect,
    profile_at,
    ramp_dist,
    ramp_nodes,
    ramp_time,
)
from eaoa.flight.vehicle import Vehicle

__all__ = ["PHASES", "Route", "Trajectory", "build_route", "corner_arcs", "flown_path", "path_route",
           "solve"]

#: phase names, indexed by `Route.phase`
PHASES: tuple[str, ...] = ("takeoff", "mission", "return")
_HASH_MUL = np.uint64(0x9E3779B97F4A7C15)  #: 2⁶⁴/φ, the multiplier of a Fibonacci hash


@dataclass(frozen=True)
class Route:
    """Straight legs between vertices, local east/north/up [m] from home.

    points (N, 3) [m]; stop (N,) the vehicle comes to rest at the vertex; hold (N,) [s] dwell
    there (mission holds, RTL loiter); radius (N,) [m] corner radius of a pass-through vertex;
    speed (N-1,) commanded horizontal speed per leg [m/s]; climb/descent (N-1,) vertical speed
    limits per leg [m/s]; phase (N-1,) index into `PHASES`; waypoint (N,) True at the mission's
    NAV_WAYPOINT vertices.
    """

    points: np.ndarray
    stop: np.ndarray
    hold: np.ndarray
    radius: np.ndarray
    speed: np.ndarray
    climb: np.ndarray
    descent: np.ndarray
    phase: np.ndarray
    waypoint: np.ndarray
    warnings: tuple[str, ...] = ()


class _Builder:
    """Collects vertices as rows (x, y, z, stop, hold, radius, wp, speed, descent); rows that do
    not move the vehicle are merged into the vertex before them by `arrays`."""

    def __init__(self, v: Vehicle):
        self.v = v
        self.rows: list[tuple] = [(0.0, 0.0, 0.0, True, v.takeoff_delay, v.corner_radius, False,
                                   0.0, v.descent_speed)]
        self.cur = (0.0, 0.0, 0.0)

    def go(self, x: float, y: float, z: float, *, speed: float, stop: bool, hold: float = 0.0,
           radius: float | None = None, wp: bool = False, descent: float | None = None) -> None:
        self.rows.append((x, y, z, stop, hold, self.v.corner_radius if radius is None else radius,
                          wp, speed, self.v.descent_speed if descent is None else descent))
        self.cur = (x, y, z)

    def extend(self, chunk: np.ndarray) -> None:
        """Append rows given as an (n, 9) array."""
        self.rows.append(chunk)
        self.cur = tuple(float(c) for c in chunk[-1, :3])

    def land(self, speed: float) -> None:
        x, y, z = self.cur
        slow = min(self.v.land_slow_alt, z)
        if z > slow:
            self.go(x, y, slow, speed=speed, stop=False)
        self.go(x, y, 0.0, speed=speed, stop=True, descent=self.v.land_speed)

    def arrays(self):
        a = np.vstack([np.atleast_2d(np.asarray(r, dtype=float)) for r in self.rows])
        pts = a[:, :3]
        moved = np.ones(len(a), dtype=bool)
        moved[1:] = np.linalg.norm(np.diff(pts, axis=0), axis=1) >= 1e-6
        group = np.cumsum(moved) - 1  # vertex index of every row
        n = int(group[-1]) + 1
        keep = np.flatnonzero(moved)
        hold = np.bincount(group, weights=a[:, 4], minlength=n)
        stop = np.bincount(group, weights=a[:, 3], minlength=n) > 0
        wp = np.bincount(group, weights=a[:, 6], minlength=n) > 0
        return (pts[keep], stop, hold, a[keep, 5], wp, a[keep[1:], 7], a[keep[1:], 8])


def _ffill(a: np.ndarray, first: float) -> np.ndarray:
    """NaNs replaced by the last finite value before them (`first` before any)."""
    idx = np.where(np.isfinite(a), np.arange(len(a)), -1)
    np.maximum.accumulate(idx, out=idx)
    return np.where(idx >= 0, a[np.maximum(idx, 0)], first)


def _waypoint_run(b: _Builder, run: np.ndarray, speed: float, pass_mode: bool,
                  warnings: list[str]) -> float:
    """Append a run (table rows) of NAV_WAYPOINT / NAV_LOITER_TIME / DO_CHANGE_SPEED items;
    the speed after it."""
    v = b.v
    cmds = run[:, 1].astype(int)
    p1, p2 = run[:, 2], run[:, 3]
    is_speed = (cmds == DO_CHANGE_SPEED) & (p2 > 0)
    too_fast = np.flatnonzero(is_speed & (p2 > v.max_speed + 1e-9))
    if len(too_fast):
        k = int(too_fast[0])
        raise UserInputError(
            f"item {int(run[k, 0])}: DO_CHANGE_SPEED {p2[k]:g} m/s is faster than vehicle "
            f"{v.name!r} can fly (max_speed {v.max_speed:g} m/s)")
    spd = _ffill(np.where(is_speed, p2, np.nan), speed)
    wps = np.flatnonzero(cmds != DO_CHANGE_SPEED)
    if not len(wps):
        return float(spd[-1])
    leg_spd = spd[wps]
    if v.speed_change == "next-leg":  # a raise takes effect on the leg after (see Vehicle)
        leg_spd = np.minimum(leg_spd, np.concatenate([[speed], leg_spd[:-1]]))
    cx, cy, cz = b.cur
    x = _ffill(run[wps, 4], cx)
    y = _ffill(run[wps, 5], cy)
    z = _ffill(run[wps, 6], cz)
    if cz <= 0.0 and len(b.rows) == 1:  # on the ground: take off first
        warnings.append(f"item {int(run[wps[0], 0])}: no NAV_TAKEOFF before it: climbing vertically")
        b.go(cx, cy, max(float(z[0]), 1.0), speed=float(spd[wps[0]]), stop=True)
    hold = np.maximum(p1[wps], 0.0)
    radius = np.where((cmds[wps] == NAV_WAYPOINT) & (p2[wps] > 0), p2[wps], v.corner_radius)
    stop = (not pass_mode) | (hold > 0)
    stop = np.broadcast_to(stop, hold.shape).copy()
    stop[-1] = True  # the next item does not continue the run: stop there
    chunk = np.empty((len(wps), 9))
    for col, val in enumerate((x, y, z, stop, hold, radius, 1.0, leg_spd, v.descent_speed)):
        chunk[:, col] = val
    b.extend(chunk)
    return float(spd[-1])


def build_route(mission: Mission, v: Vehicle) -> Route:
    """The legs the vehicle `v` flies for `mission` (ArduPilot semantics, SPEC §13).

    Raises
    ------
    UserInputError
        A mission with no NAV_WAYPOINT.
    """
    cmds = mission.commands
    if not np.isin(cmds, (NAV_WAYPOINT, NAV_LOITER_TIME)).any():
        raise UserInputError(f"{mission.source or 'mission'}: the mission has no waypoints")
    b = _Builder(v)
    warnings = list(mission.warnings)
    speed = min(v.cruise_speed, v.max_speed)
    pass_mode = v.waypoint_mode == "pass"
    table = mission.table
    in_run = np.isin(cmds, (NAV_WAYPOINT, NAV_LOITER_TIME, DO_CHANGE_SPEED))
    # where the run of waypoints and speed changes at each item ends (the next other item)
    run_end = [*np.flatnonzero(~in_run).tolist(), len(table)]
    ended = False
    k = 0
    while k < len(table):
        if ended:
            warnings.append(f"item {int(table[k, 0])}: after the landing, skipped")
            k += 1
            continue
        if in_run[k]:  # a run of waypoints and speed changes, vectorised
            j = run_end[bisect.bisect_right(run_end, k)]
            speed = _waypoint_run(b, table[k:j], speed, pass_mode, warnings)
            k = j
            continue
        item = mission.item(k)
        cx, cy, cz = b.cur
        if item.command == NAV_TAKEOFF:
            z = item.z if math.isfinite(item.z) and item.z > 0 else max(cz, 1.0)
            b.go(cx, cy, max(z, cz), speed=speed, stop=True)
        elif item.command == NAV_RTL:
            alt = max(cz, v.rtl_alt)
            b.go(cx, cy, alt, speed=speed, stop=True)
            b.go(0.0, 0.0, alt, speed=speed, stop=True, hold=v.rtl_loiter)
            b.land(speed)
            ended = True
        elif item.command == NAV_LAND:
            x = item.x if math.isfinite(item.x) else cx
            y = item.y if math.isfinite(item.y) else cy
            b.go(x, y, cz, speed=speed, stop=True)
            b.land(speed)
            ended = True
        k += 1
    pts, stop, hold, radius, wp, leg_speed, leg_descent = b.arrays()
    n_leg = len(pts) - 1
    if n_leg < 1:
        raise UserInputError(f"{mission.source or 'mission'}: the mission does not move the vehicle")
    idx = np.flatnonzero(wp)
    first, last = int(idx[0]), int(idx[-1])
    leg_end = np.arange(1, n_leg + 1)
    phase = np.where(leg_end <= first, 0, np.where(leg_end <= last, 1, 2))
    stop[-1] = True
    return Route(pts, stop, hold, radius, leg_speed, np.full(n_leg, v.climb_speed), leg_descent,
                 phase.astype(int), wp, tuple(warnings))


# ----------------------------------------------------------------------------------------------
# legs alike


def _kinds(key: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(rep, inv) of the rows of ``key`` (n, k): the index of one row of every distinct kind
    (bit for bit), and each row's kind, so that ``key[rep][inv] == key``.

    A hash table, in O(n) vector operations (a sort of the rows, `np.unique`, costs more than
    the power it saves): each row's bits hashed to a bucket of a table of at least 4n, the
    bucket's first row its owner. A row bit-equal to its owner is of the owner's kind; the few
    that are not (two kinds in one bucket: equal rows always share theirs) are sorted among
    themselves and make the remaining kinds."""
    key = np.ascontiguousarray(key, dtype=float)
    n = len(key)
    bits = key.view(np.uint64)
    h = np.zeros(n, dtype=np.uint64)
    for col in bits.T:
        h = (h * _HASH_MUL) ^ col
    h *= _HASH_MUL  # Fibonacci hashing: the top bits index the table
    width = max(4 * n, 16).bit_length()
    bucket = (h >> np.uint64(64 - width)).astype(np.intp)
    first = np.empty(1 << width, dtype=np.intp)
    order = np.arange(n)
    first[bucket[::-1]] = order[::-1]  # the last write wins: each bucket's first row
    owner = first[bucket]
    same = (bits == bits[owner]).all(axis=1)
    rep = np.flatnonzero(same & (owner == order))
    kind = np.empty(n, dtype=np.intp)
    kind[rep] = np.arange(len(rep))
    inv = kind[owner]
    odd = np.flatnonzero(~same)
    if len(odd):
        rows = key[odd].view(np.dtype((np.void, 8 * key.shape[1]))).ravel()
        _, at, sub = np.unique(rows, return_index=True, return_inverse=True)
        inv[odd] = len(rep) + sub.ravel()
        rep = np.concatenate([rep, odd[at]])
    return rep, inv


def _leg_energy(pw: np.ndarray, p: np.ndarray, inv: np.ndarray, cruise: int, t2: np.ndarray,
                dwell: np.ndarray) -> np.ndarray:
    """Each leg's energy [J], Σ P·w over its samples: ``pw`` (kinds, m) the ramps' products
    P·w of the leg's kind (``inv``), zero at the cruise column `cruise` and the dwell column
    (the last), whose weights, t2 and dwell [s], are the leg's own, times the kind's powers
    ``p`` there. The sum is taken in the order of numpy's row sum of the whole (legs, m)
    products (for m = 14: eight partial sums paired, then the rest one by one), so every
    energy is the same to the last bit, without building the (legs, m) arrays."""
    m = pw.shape[1]
    if m != 14 or cruise != 6:  # another rule's layout: the plain row sum
        full = pw[inv]
        full[:, cruise] = p[inv, cruise] * t2
        full[:, -1] = p[inv, -1] * dwell
        return full.sum(axis=1)
    head = (pw[:, 0] + pw[:, 1]) + (pw[:, 2] + pw[:, 3])
    e = head[inv] + ((pw[:, 4] + pw[:, 5])[inv] + (p[inv, 6] * t2 + pw[inv, 7]))
    for col in range(8, 13):
        e += pw[inv, col]
    e += p[inv, 13] * dwell
    return e


# ----------------------------------------------------------------------------------------------
# the solved trajectory


@dataclass(frozen=True)
class Trajectory:
    """A solved flight: per leg (arrays of length N-1) and per vertex (N).

    length [m], v_in / v_peak / v_out along-track speeds [m/s], t_move [s] motion time,
    dwell [s] time at the leg's end vertex (holds, settling, yaw), energy_j [J] (motion + dwell;
    the first leg's also the wait before it), t_start [s] when each leg starts; t_pre [s] the
    wait on the ground before the first leg (take-off delay); ``phases`` name → (time [s],
    energy [kJ]).
    """

    route: Route
    vehicle: Vehicle
    payload_kg: float
    length: np.ndarray
    v_in: np.ndarray
    v_peak: np.ndarray
    v_out: np.ndarray
    accel: np.ndarray
    jerk: np.ndarray
    t_move: np.ndarray
    dwell: np.ndarray
    energy_j: np.ndarray
    t_start: np.ndarray
    features: np.ndarray | None
    t_pre: float = 0.0
    phases: Mapping[str, tuple[float, float]] = field(default_factory=dict)
    #: the wind flown in, (east, north) [m/s] of the air mass (0, 0: calm)
    wind: tuple[float, float] = (0.0, 0.0)

    @property
    def time_s(self) -> float:
        return float(self.t_pre + self.t_move.sum() + self.dwell.sum())

    @property
    def energy_kj(self) -> float:
        return float(self.energy_j.sum() / 1000.0)

    @property
    def leg_time(self) -> np.ndarray:
        """Time of every leg [s]: motion, dwell at its end (and the first, the wait before it)."""
        out = self.t_move + self.dwell
        out[0] += self.t_pre
        return out

    def leg_profile(self, leg: int, tau: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Speed [m/s], acceleration [m/s²] and distance flown [m] along `leg` at the times
        `tau` [s] from its start, ``tau`` spanning its motion (0 … ``t_move[leg]``): the
        distance is the speed's trapezoid integral, scaled to end at the leg's length."""
        L = self.length[leg]
        spd, acc = profile_at(tau, self.v_in[leg], self.v_peak[leg], self.v_out[leg],
                              self.accel[leg], self.jerk[leg], L)
        s = np.concatenate([[0.0], np.cumsum(0.5 * (spd[1:] + spd[:-1]) * np.diff(tau))])
        s *= L / s[-1] if s[-1] > 0 else 0.0
        return spd, acc, s

    def samples(self, dt: float = 0.2) -> dict[str, np.ndarray]:
        """Time-parameterised samples every `dt` [s]: t [s], x, y, z [m], speed [m/s],
        power [W], leg index. Dwell periods appear at the vertex with speed 0."""
        pts = self.route.points
        d = np.diff(pts, axis=0)
        out: dict[str, list[np.ndarray]] = {k: [] for k in ("t", "x", "y", "z", "speed", "power", "leg")}
        for i in range(len(self.length)):
            L = self.length[i]
            n = max(math.ceil(self.t_move[i] / dt), 2)
            tau = np.linspace(0.0, self.t_move[i], n)
            spd, acc, s = self.leg_profile(i, tau)
            f = s / L
            fh, fz = math.hypot(d[i, 0], d[i, 1]) / L, d[i, 2] / L
            p = power_w(self.vehicle, self.payload_kg, spd * fh, acc * fh, spd * fz, acc * fz,
                        self._air(spd * fh, i))
            t0 = self.t_start[i]
            cols = [t0 + tau, pts[i, 0] + f * d[i, 0], pts[i, 1] + f * d[i, 1], pts[i, 2] + f * d[i, 2],
                    spd, p, np.full(n, i)]
            if self.dwell[i] > 0:
                m = max(math.ceil(self.dwell[i] / dt), 2)
                td = np.linspace(0.0, self.dwell[i], m)[1:]
                ph = float(power_w(self.vehicle, self.payload_kg, 0.0, 0.0, 0.0,
                                   air_h=self._air(0.0, i)))
                extra = [t0 + self.t_move[i] + td, np.full(m - 1, pts[i + 1, 0]),
                         np.full(m - 1, pts[i + 1, 1]), np.full(m - 1, pts[i + 1, 2]),
                         np.zeros(m - 1), np.full(m - 1, ph), np.full(m - 1, i)]
                cols = [np.concatenate([c, e]) for c, e in zip(cols, extra, strict=True)]
            for k, c in zip(out, cols, strict=True):
                out[k].append(c)
        if self.t_pre > 0:  # the wait on the ground before lift-off
            m = max(math.ceil(self.t_pre / dt), 2)
            tp = np.linspace(0.0, self.t_pre, m)[:-1]
            ph = float(power_w(self.vehicle, self.payload_kg, 0.0, 0.0, 0.0))
            pre = [tp, np.full(m - 1, pts[0, 0]), np.full(m - 1, pts[0, 1]), np.full(m - 1, pts[0, 2]),
                   np.zeros(m - 1), np.full(m - 1, ph), np.zeros(m - 1)]
            for k, c in zip(out, pre, strict=True):
                out[k].insert(0, c)
        return {k: np.concatenate(v) for k, v in out.items()}


    def _air(self, speed_h, leg: int):
        """Horizontal air speed [m/s] at ground speed `speed_h` along leg `leg` (None: calm)."""
        if self.wind == (0.0, 0.0):
            return None
        d = np.diff(self.route.points[leg:leg + 2], axis=0)[0]
        lh = math.hypot(d[0], d[1])
        ue, un = (d[0] / lh, d[1] / lh) if lh > 1e-9 else (0.0, 0.0)
        return air_speed(speed_h, ue, un, self.wind)


@dataclass(frozen=True)
class _Legs:
    """The legs' geometry and limits (arrays of N − 1): direction d (N − 1, 3), length L,
    horizontal length Lh, horizontal and vertical shares fh = Lh/L, fz = dz/L, the speed cap
    vmax (commanded speed and vertical limits along the leg), the acceleration and jerk limits
    along it."""

    d: np.ndarray
    L: np.ndarray
    Lh: np.ndarray
    fh: np.ndarray
    fz: np.ndarray
    vmax: np.ndarray
    amax: np.ndarray
    jmax: np.ndarray


def _legs(route: Route, v: Vehicle) -> _Legs:
    """`_Legs` of `route` flown by `v`: a leg's limits are the horizontal and vertical ones
    along its slope, whichever binds first."""
    d = np.diff(route.points, axis=0)
    L = np.linalg.norm(d, axis=1)
    Lh = np.hypot(d[:, 0], d[:, 1])
    fh = Lh / L
    fz = d[:, 2] / L
    with np.errstate(divide="ignore"):
        vmax = np.minimum.reduce([
            np.where(fh > 1e-9, route.speed / np.maximum(fh, 1e-12), np.inf),
            np.where(fz > 1e-9, route.climb / np.maximum(fz, 1e-12), np.inf),
            np.where(fz < -1e-9, route.descent / np.maximum(-fz, 1e-12), np.inf),
        ])
        amax = np.minimum(np.where(fh > 1e-9, v.accel / np.maximum(fh, 1e-12), np.inf),
                          np.where(np.abs(fz) > 1e-9, v.accel_z / np.maximum(np.abs(fz), 1e-12),
                                   np.inf))
    return _Legs(d, L, Lh, fh, fz, vmax, amax, amax * (v.jerk / v.accel))


def _vertex_speeds(route: Route, v: Vehicle, g: _Legs) -> tuple[np.ndarray, np.ndarray]:
    """(speed at every vertex (N,), cos of the deflection at the interior ones (N − 2,)): the
    corner caps (the firmware's corner law; 0 at a stop), then lowered to what the S-curve
    can reach over each leg from the neighbouring caps (`limit_passes`)."""
    n = len(route.points)
    cap = np.zeros(n)
    cosd = np.ones(max(n - 2, 0))
    if n > 2:
        d, L = g.d, g.L
        u_in, u_out = d[:-1] / L[:-1, None], d[1:] / L[1:, None]
        cosd = np.clip(np.einsum("ij,ij->i", u_in, u_out), -1.0, 1.0)
        half = 0.5 * np.arccos(cosd)
        with np.errstate(divide="ignore", invalid="ignore"):  # 0 / tan(0) where not used
            radius = np.where(half > 1e-6, route.radius[1:-1] / np.tan(half), np.inf)
        if v.corner_law == "wpnav3":  # ArduCopter 3.x fast waypoints (`corner_keep`)
            keep = np.maximum(v.corner_keep + (1.0 - v.corner_keep) * cosd, 0.0)
            corner = keep * g.vmax[:-1]
        else:
            corner = np.sqrt(v.accel * radius)
        cap[1:-1] = np.minimum.reduce([corner, g.vmax[:-1], g.vmax[1:]])
    cap[route.stop] = 0.0
    return limit_passes(cap, g.L, g.amax, g.jmax), cosd


def _dwell(route: Route, v: Vehicle, g: _Legs, cosd: np.ndarray, vp: np.ndarray) -> np.ndarray:
    """The dwell at each leg's end vertex (N − 1,) [s]: its hold, and at a stop the settling
    and the yaw to the next leg; under ``wpnav3`` also the reversal of a sharp corner's
    along-track overshoot at peak speed `vp`."""
    n = len(route.points)
    head = np.degrees(np.arctan2(g.d[:, 0], g.d[:, 1]))
    yaw = np.zeros(n)
    if n > 2:
        turn = np.abs((head[1:] - head[:-1] + 180.0) % 360.0 - 180.0)
        both = (g.Lh[:-1] > 0.5) & (g.Lh[1:] > 0.5)
        yaw[1:-1] = np.where(both, turn / v.yaw_rate, 0.0)
    stop_extra = np.where(route.stop, v.stop_settle + yaw, 0.0)
    stop_extra[-1] = 0.0  # touch-down / end of the flight
    if v.corner_law == "wpnav3" and n > 2:  # reversing the along-track overshoot of a sharp corner
        back = np.maximum(-cosd, 0.0) * vp[:-1]
        stop_extra[1:-1] += np.where(route.stop[1:-1], 0.0, 2.0 * back / v.accel)
    return (route.hold + stop_extra)[1:]


def solve(route: Route, v: Vehicle, payload_kg: float = 0.0, *, features: bool = False,
          wind=None) -> Trajectory:
    """The speed profile, times and energy of `route` flown by `v` carrying `payload_kg` [kg];
    with `features`, also each leg's integrated `power_features` (for calibration). `wind`:
    (east, north) [m/s], the air mass's velocity; the power terms take the air speed (the
    kinematics, the autopilot's ground speeds, are the same in any wind it can fly)."""
    if not (math.isfinite(payload_kg) and payload_kg >= 0):
        raise UserInputError(f"--payload must be a finite number >= 0 kg, got {payload_kg!r}")
    wind = (0.0, 0.0) if wind is None else (float(wind[0]), float(wind[1]))
    g = _legs(route, v)
    L, amax, jmax = g.L, g.amax, g.jmax
    cap, cosd = _vertex_speeds(route, v, g)
    u, w = cap[:-1], cap[1:]
    # the legs' kinds: a leg's profile depends on its end speeds, limits and length only, its
    # power samples also on its slope (and its heading in a wind), so legs alike share them (a
    # survey has a handful of kinds): the peak speed, the ramps and P once per kind of leg
    heading: tuple[np.ndarray, ...] = ()
    if wind != (0.0, 0.0):  # air speed along each leg's heading (vertical legs: the wind's)
        d, Lh = g.d, g.Lh
        with np.errstate(invalid="ignore", divide="ignore"):
            heading = (np.where(Lh > 1e-9, d[:, 0] / Lh, 0.0), np.where(Lh > 1e-9, d[:, 1] / Lh, 0.0))
    kind = (u, w, amax, jmax, L, g.vmax, g.fh, g.fz)
    rep, inv = _kinds(np.column_stack(kind + heading))
    uk, wk, ak, jk, Lk, vmk, fhk, fzk = (c[rep] for c in kind)
    # the peak speed: the largest vp <= vmax with ramps fitting in L (bisection)
    lo = np.maximum(uk, wk)
    hi = np.maximum(vmk, lo)
    fits = ramp_dist(uk, hi, ak, jk) + ramp_dist(hi, wk, ak, jk) <= Lk
    vk = hi.copy()
    short = np.flatnonzero(~fits)  # only the legs too short for vmax are searched
    if len(short):
        vk[short] = peak_bisect(uk[short], wk[short], ak[short], jk[short], Lk[short],
                                lo[short], hi[short])
    rest = np.maximum(Lk - ramp_dist(uk, vk, ak, jk) - ramp_dist(vk, wk, ak, jk), 0.0)
    t2k = np.where(vk > 0, rest / np.maximum(vk, 1e-12), 0.0)
    vp, t2 = vk[inv], t2k[inv]
    t1 = ramp_time(vk - uk, ak, jk)[inv]
    t3 = ramp_time(vk - wk, ak, jk)[inv]
    t_move = t1 + t2 + t3
    dwell = _dwell(route, v, g, cosd, vp)
    t_pre = float(route.hold[0])
    # energy: quadrature of P over the ramps (per kind), cruise at vp, hover over the dwell
    wa, sa, aa = ramp_nodes(uk, vk, ak, jk)
    wd, sd, ad = ramp_nodes(vk, wk, ak, jk)
    none = np.zeros((len(rep), 1))
    spd = np.hstack([sa, vk[:, None], sd, none])
    acc = np.hstack([aa, none, ad, none])
    args = (spd * fhk[:, None], acc * fhk[:, None], spd * fzk[:, None], acc * fzk[:, None])
    air = None
    if heading:
        air = air_speed(args[0], heading[0][rep][:, None], heading[1][rep][:, None], wind)
    p = power_w(v, payload_kg, *args, air_h=air)  # per kind, clipped at the avionics draw
    energy = _leg_energy(p * np.hstack([wa, none, wd, none]), p, inv, wa.shape[1], t2, dwell)
    leg_feats = None
    if features:  # per-leg integrated features, for calibration
        wts = np.hstack([wa[inv], t2[:, None], wd[inv], dwell[:, None]])
        feats = power_features(v, payload_kg, *args, air_h=air)[inv]
        leg_feats = np.einsum("lk,lkf->lf", wts, feats)
    if t_pre > 0:  # on the ground, motors at hover power, before lift-off
        energy[0] += t_pre * float(power_w(v, payload_kg, 0.0, 0.0, 0.0))
        if leg_feats is not None:
            leg_feats[0] += t_pre * power_features(v, payload_kg, 0.0, 0.0, 0.0)
    t_leg = t_move + dwell
    t_leg[0] += t_pre
    t_start = np.concatenate([[t_pre], t_pre + np.cumsum(t_move + dwell)[:-1]])
    phases = {}
    for k, name in enumerate(PHASES):
        sel = route.phase == k
        phases[name] = (float(t_leg[sel].sum()), float(energy[sel].sum() / 1000.0))
    return Trajectory(route, v, float(payload_kg), L, u, vp, w, amax, jmax, t_move, dwell,
                      energy, t_start, leg_feats, t_pre, phases, wind)


def corner_arcs(points: np.ndarray, radius, n_arc: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """The corner cut of every interior vertex of the polyline `points` (N, 3) [m] taken with
    corner radius `radius` [m] (scalar or (N,)): a quadratic Bézier with the vertex as control
    point from the tangent point A = P − d·u_in to C = P + d·u_out, d = min(radius, half of
    either leg), sampled at `n_arc` points. Returns the arcs (N-2, n_arc, 3) and (N-2,) True
    where the vertex turns (a straight-through vertex is not cut). The cut lies inside the
    corner, its middle at (A + 2P + C)/4."""
    pts = np.asarray(points, dtype=float)
    n = len(pts)
    if n < 3:
        return np.zeros((0, n_arc, 3)), np.zeros(0, dtype=bool)
    d = np.diff(pts, axis=0)
    L = np.linalg.norm(d, axis=1)
    u = d / np.maximum(L, 1e-12)[:, None]
    inner = np.arange(1, n - 1)
    cosd = np.einsum("ij,ij->i", u[:-1], u[1:])
    turning = (cosd < 1.0 - 1e-9) & (L[:-1] > 1e-9) & (L[1:] > 1e-9)
    r = np.broadcast_to(np.asarray(radius, dtype=float), (n,))[inner]
    dist = np.minimum.reduce([r, L[:-1] / 2, L[1:] / 2])
    a = pts[inner] - dist[:, None] * u[:-1]
    c = pts[inner] + dist[:, None] * u[1:]
    t = np.linspace(0.0, 1.0, n_arc)[None, :, None]
    arcs = (1 - t) ** 2 * a[:, None] + 2 * (1 - t) * t * pts[inner][:, None] + t**2 * c[:, None]
    return arcs, turning


def flown_path(route: Route, n_arc: int = 8) -> np.ndarray:
    """The polyline the vehicle actually flies (M, 3) [m]: every pass-through vertex replaced by
    its corner cut (`corner_arcs` with the vertex's corner radius), while stops keep the vertex.
    Check clearance on this, not only on the waypoints' polyline (SPEC §13). The arcs are
    computed at once; the loop only picks, per vertex, the arc or the vertex."""
    pts = route.points
    n = len(pts)
    if n < 3:
        return pts.copy()
    arcs, turning = corner_arcs(pts, route.radius, n_arc)
    cut = ~route.stop[1:-1] & turning
    pieces = [pts[:1]]
    for k in range(n - 2):
        pieces.append(arcs[k] if cut[k] else pts[k + 1][None])
    pieces.append(pts[-1:])
    return np.vstack(pieces)


def path_route(points: np.ndarray, speed: float, v: Vehicle) -> Route:
    """The route of a bare path (N, 3) [m]: from rest at the first point to rest at the last,
    stopping at every waypoint or passing with the vehicle's corner radius."""
    pts = np.asarray(points, dtype=float)
    n = len(pts)
    stop = np.full(n, v.waypoint_mode == "stop")
    stop[0] = stop[-1] = True
    return Route(pts, stop, np.zeros(n), np.full(n, v.corner_radius),
                 np.full(n - 1, min(speed, v.max_speed)), np.full(n - 1, v.climb_speed),
                 np.full(n - 1, v.descent_speed), np.ones(n - 1, dtype=int), np.ones(n, dtype=bool))
