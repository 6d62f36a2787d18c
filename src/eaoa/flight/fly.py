"""The whole prediction: mission → route → trajectory → time, energy, battery share, phases and
legs (SPEC §13), and its comparison with a measured log.

`predict_path` is the small entry point other parts call (``eaoa plan``, the energy model of a
scenario): a planned path, home, speed, vehicle and payload → a `FlightReport`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from eaoa.flight.logs import FlightLog
from eaoa.flight.mission import (
    NAV_LOITER_TIME,
    NAV_WAYPOINT,
    Mission,
    lonlat_to_local,
    mission_from_path,
)
from eaoa.flight.trajectory import PHASES, Trajectory, build_route, path_route, solve
from eaoa.flight.vehicle import Vehicle, load_vehicle

__all__ = [
    "FlightReport",
    "battery_warnings",
    "compare_with_log",
    "error_pct",
    "fly_mission",
    "fly_path",
    "log_mismatch",
    "predict_path",
]


@dataclass(frozen=True)
class FlightReport:
    """A predicted flight: the trajectory and its figures; `warnings` from mission and route."""

    vehicle: Vehicle
    payload_kg: float
    trajectory: Trajectory
    warnings: tuple[str, ...]

    @property
    def time_s(self) -> float:
        """Whole flight (take-off + mission + return) [s]."""
        return self.trajectory.time_s

    @property
    def energy_kj(self) -> float:
        """Whole flight energy [kJ]."""
        return self.trajectory.energy_kj

    @property
    def battery_pct(self) -> float:
        """Energy as a share of the usable battery energy [%]."""
        return 100.0 * self.energy_kj / self.vehicle.usable_energy_kj

    def legs(self) -> list[dict]:
        tr = self.trajectory
        cols = zip(tr.length.tolist(), tr.leg_time.tolist(), (tr.energy_j / 1000.0).tolist(),
                   tr.v_peak.tolist(), strict=True)
        return [{"length_m": a, "time_s": b, "energy_kj": c, "v_max": d} for a, b, c, d in cols]

    def as_json(self) -> dict:
        """The document of ``eaoa fly --json`` (SPEC §13 keys)."""
        return {
            "time_s": self.time_s,
            "energy_kj": self.energy_kj,
            "battery_pct": self.battery_pct,
            "phases": {name: {"time_s": t, "energy_kj": e}
                       for name, (t, e) in self.trajectory.phases.items()},
            "legs": self.legs(),
            "vehicle": self.vehicle.name,
            "warnings": list(self.warnings),
        }


def battery_warnings(energy_kj: float, vehicle: Vehicle, sorties: list[float] | None = None) -> list[str]:
    """The warning (one line, or none) for a flight of `energy_kj` [kJ] by `vehicle`: more than
    the usable battery energy (it cannot be flown on one battery), or into the reserve.
    `sorties`, the energies [kJ] of the sorties ``eaoa export --vehicle`` splits it into
    (`eaoa.flown.sorties.vehicle_sorties`), names them; else their least number is estimated."""
    usable = vehicle.usable_energy_kj
    budget = usable * (1.0 - vehicle.reserve_fraction)
    share = 100.0 * energy_kj / usable
    if sorties is not None:
        n = len(sorties)
        each = " + ".join(f"{e:.1f}" for e in sorties)
        split = (f"eaoa export --vehicle flies it in {n} sorties of at most {budget:.1f} kJ, "
                 f"{each} kJ")
    else:
        n = math.ceil(energy_kj / budget) if budget > 0 else 0
        split = f"at least {n} sorties within the reserve; eaoa export --vehicle splits it"
    if energy_kj > usable:
        return [f"battery: the flight needs {energy_kj:.1f} kJ, {share:.0f} % of the usable energy "
                f"of {vehicle.name}'s battery ({usable:.1f} kJ): it cannot be flown on one battery "
                f"({split})"]
    if energy_kj > budget:
        return [f"battery: the flight needs {energy_kj:.1f} kJ, {share:.0f} % of the usable energy "
                f"of {vehicle.name}'s battery: it eats into the {100 * vehicle.reserve_fraction:.0f} % "
                f"reserve ({split})"]
    return []


def fly_mission(mission: Mission, vehicle: Vehicle | str, payload_kg: float = 0.0, *,
                wind=None) -> FlightReport:
    """Predict the flight of `mission` by `vehicle` (profile or name/file) with `payload_kg`
    in `wind` ((east, north) [m/s] of the air mass; None: calm); a flight beyond the usable
    battery (or into its reserve) is warned about."""
    v = load_vehicle(vehicle)
    route = build_route(mission, v)
    tr = solve(route, v, payload_kg, wind=wind)
    warnings = [*route.warnings, *battery_warnings(tr.energy_kj, v)]
    return FlightReport(v, float(payload_kg), tr, tuple(warnings))


def fly_path(points, vehicle: Vehicle | str, speed: float, payload_kg: float = 0.0) -> Trajectory:
    """A bare path (N, 3) [m] flown from rest at its first vertex to rest at its last, at
    `speed` [m/s] (capped by the vehicle), through its vertices as the vehicle takes waypoints
    (stops or corner cuts): no take-off, no return. What the ``flight`` energy model charges a
    path, and the paper's coverage paths under the real-flight model (`eaoa reproduce`)."""
    v = load_vehicle(vehicle)
    pts = np.asarray(points, dtype=float)
    return solve(path_route(pts, speed, v), v, payload_kg)


def predict_path(points, *, vehicle: Vehicle | str, home_xy=(0.0, 0.0), speed: float | None = None,
                 payload_kg: float = 0.0, rtl: bool = True) -> FlightReport:
    """The whole flight of a planned path (local metres): take-off at `home_xy`, the path's
    waypoints at `speed` [m/s] (the vehicle's cruise speed when None), then RTL."""
    mission = mission_from_path(points, home=home_xy, speed=speed, rtl=rtl)
    return fly_mission(mission, vehicle, payload_kg)


@dataclass(frozen=True)
class Measured:
    """Measured figures of a log beside the prediction: per phase and per leg, where the log
    tells them (None where it does not)."""

    phases: dict[str, tuple[float, float] | None]
    legs: list[tuple[float, float] | None]
    t0: float  #: the log time [s] matching the prediction's t = 0 (lift-off)


#: a log whose track passes a waypoint of the mission farther than this (plus the waypoint's
#: acceptance radius) did not fly that mission [m]; real flights pass every waypoint of their
#: mission within 6 m, GPS error and corner cuts included (EG-CPP Pisa: 4.5 and 5.9 m; the 56
#: CMU M100 flights: 0.4 m)
LOG_MATCH_M = 15.0
#: without positions in the log, its flight may last from half to twice the predicted time
LOG_TIME_RATIO = 2.0


def _distance_to_track(p: np.ndarray, track: np.ndarray) -> np.ndarray:
    """Horizontal distance [m] of each point ``p`` (k, 2) from the polyline ``track`` (m, 2)."""
    if len(track) == 1:
        return np.hypot(*(p - track[0]).T)
    a, ab = track[:-1], np.diff(track, axis=0)
    denom = np.einsum("ij,ij->i", ab, ab)
    out = np.empty(len(p))
    step = max(1, 2_000_000 // len(a))  # bounded memory for long logs
    for i in range(0, len(p), step):
        q = p[i:i + step, None, :] - a[None]  # (k, m, 2)
        t = np.clip(np.einsum("kmj,mj->km", q, ab) / np.where(denom > 0, denom, 1.0), 0.0, 1.0)
        d = q - t[..., None] * ab[None]
        out[i:i + step] = np.sqrt(np.einsum("kmj,kmj->km", d, d).min(axis=1))
    return out


def log_mismatch(mission: Mission, log: FlightLog, report: FlightReport | None = None) -> str | None:
    """Why `log` is not a flight of `mission` (one line), or None when it is.

    With positions in the log, every waypoint of the mission (NAV_WAYPOINT, NAV_LOITER_TIME)
    must lie within `LOG_MATCH_M` plus its acceptance radius of the log's track, in the
    mission's frame: the track placed by its first fix relative to the mission's home when
    both are geographic, else from its take-off at home. Without positions, the log's flight
    window must last between 1/`LOG_TIME_RATIO` and `LOG_TIME_RATIO` times the predicted
    flight (`report`; no check without one)."""
    t = mission.table
    wp = t[np.isin(t[:, 1], (NAV_WAYPOINT, NAV_LOITER_TIME)) & np.isfinite(t[:, 4]) & np.isfinite(t[:, 5])]
    name = mission.source or "the mission"
    if len(log.t_pos) >= 1 and len(wp):
        dx = dy = 0.0
        geo = all(math.isfinite(c) for c in (mission.home_lat, mission.home_lon, log.lat0, log.lon0))
        if geo:
            dx, dy = (float(c) for c in lonlat_to_local(log.lat0, log.lon0, mission.home_lat,
                                                        mission.home_lon))
        track = np.column_stack([log.x + dx, log.y + dy])
        d = _distance_to_track(wp[:, 4:6], track)
        tol = LOG_MATCH_M + np.maximum(wp[:, 3], 0.0)
        miss = np.flatnonzero(d > tol)
        if not len(miss):
            return None
        off = math.hypot(dx, dy)
        where = (f"its track starts {off / 1000:.1f} km from the mission's home and "
                 if geo and off > 1000.0 else "its track ")
        worst = int(miss[np.argmax(d[miss])])
        return (f"{log.source}: the log did not fly {name}: {where}misses {len(miss)} of its "
                f"{len(wp)} waypoints by more than {LOG_MATCH_M:g} m (item {int(wp[worst, 0])} by "
                f"{_km_or_m(d[worst])}); give the log of this mission")
    if report is not None and log.has_battery:
        fw = log.flight_window()
        ratio = fw.time_s / report.time_s if report.time_s > 0 else math.inf
        if not (1.0 / LOG_TIME_RATIO <= ratio <= LOG_TIME_RATIO):
            return (f"{log.source}: the log did not fly {name}: its flight lasts {fw.time_s:.1f} s, "
                    f"the mission's predicted {report.time_s:.1f} s (and the log has no positions "
                    "to tell); give the log of this mission")
    return None


def _km_or_m(d: float) -> str:
    return f"{d / 1000:.1f} km" if d >= 1000.0 else f"{d:.1f} m"


def error_pct(predicted: float, measured: float) -> float | None:
    """(predicted − measured) / measured [%]; None when nothing was measured."""
    if not (math.isfinite(measured) and measured > 0):
        return None
    return 100.0 * (predicted - measured) / measured


def compare_with_log(report: FlightReport, log: FlightLog) -> Measured:
    """Measured time [s] and energy [kJ] per phase and per leg of `log`.

    The prediction's t = 0 is lift-off, matched to the log's flight window start. With the
    autopilot's mission events (DataFlash CMD) the legs are timed by the waypoints reached; the
    phases then are take-off = lift-off → first waypoint reached, mission, return = last
    waypoint reached → touch-down. Without them only the whole flight is measured.
    """
    log.require_battery()
    fw = log.flight_window()
    tr = report.trajectory
    ev = log.events
    reach = [ev[k + 1][0] for k, e in enumerate(ev[:-1]) if e[2] == 16]
    wv = np.flatnonzero(tr.route.waypoint)
    phases: dict[str, tuple[float, float] | None] = dict.fromkeys(PHASES)
    legs: list[tuple[float, float] | None] = [None] * len(tr.length)
    if len(reach) >= 2 and len(reach) == len(wv):
        bounds = {"takeoff": (fw.t0, reach[0]), "mission": (reach[0], reach[-1]),
                  "return": (reach[-1], fw.t1)}
        for name, (a, b) in bounds.items():
            if b > a:
                phases[name] = (b - a, log.energy_kj(a, b))
        for k in range(1, len(wv)):
            a, b = reach[k - 1], reach[k]
            if wv[k] - wv[k - 1] == 1:  # one leg between the two waypoints
                legs[wv[k] - 1] = (b - a, log.energy_kj(a, b))
    phases["flight"] = (fw.time_s, fw.energy_kj)
    return Measured(phases, legs, fw.t0)
