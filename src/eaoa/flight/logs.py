"""Real flight logs in: ArduPilot DataFlash (``.bin``/``.log``, pymavlink), Mission Planner's
MATLAB export (``.mat``, scipy.io), PX4 ULog (``.ulg``, pyulog), GPX tracks (gpxpy) and the CMU
Matrice 100 CSV layout (SPEC §13).

Every reader returns a `FlightLog`: battery power samples (V·I [W]) and position samples as east/
north/up metres from the first fix, plus the mission items the autopilot started (DataFlash CMD).
The measured windows follow ``shared/data/flights/README.md``: the *mission* runs from the first
NAV_WAYPOINT reached (the CMD of the item after it) to the last one reached; the *flight* from the
first to the last sample drawing more than a threshold (lift-off to touch-down); energy is the
trapezoid of V·I over the power time stamps, window ends interpolated.
"""

from __future__ import annotations

import math
import os
from contextlib import redirect_stderr, redirect_stdout
from dataclasses import dataclass
from pathlib import Path as FsPath

import numpy as np

from eaoa.errors import UserInputError
from eaoa.extras import require
from eaoa.flight.mission import NAV_WAYPOINT, lonlat_to_local
from eaoa.safeio import sniff

__all__ = ["FlightLog", "Window", "read_log"]

#: the threshold of the CMU data set's flight window [W] (README of the data)
CMU_WINDOW_W = 250.0


@dataclass(frozen=True)
class Window:
    """A measured window of a flight: [t0, t1] [s], its duration [s] and energy [kJ]."""

    t0: float
    t1: float
    time_s: float
    energy_kj: float


@dataclass(frozen=True)
class FlightLog:
    """One real flight. Times [s] on the log's clock; x, y, z [m] east/north/up of the first fix
    (z relative to it); power [W] = voltage · current; events (t [s], seq, command)."""

    source: str
    layout: str
    t_power: np.ndarray
    power: np.ndarray
    t_pos: np.ndarray
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    events: tuple[tuple[float, int, int], ...] = ()
    lat0: float = math.nan
    lon0: float = math.nan
    ground_speed: np.ndarray | None = None  #: the log's own horizontal speed at t_pos [m/s]
    #: the wind over the flight, (east, north) [m/s] of the air mass (where it blows to), from
    #: the log's own estimate (ArduPilot EKF VWN/VWE, PX4 wind topic); None when it has none
    wind: tuple[float, float] | None = None

    @property
    def has_battery(self) -> bool:
        return len(self.power) >= 2

    def require_battery(self) -> None:
        if not self.has_battery:
            raise UserInputError(f"{self.source}: the log has no battery data (voltage and current)")

    def speed(self) -> tuple[np.ndarray, np.ndarray]:
        """Horizontal ground speed [m/s] at t_pos: the log's own (GPS Doppler, velocity fields)
        when it has one, else from the positions (central differences)."""
        if self.ground_speed is not None and len(self.ground_speed) == len(self.t_pos):
            return self.t_pos, self.ground_speed
        if len(self.t_pos) < 3:
            return self.t_pos, np.zeros_like(self.t_pos)
        vx = np.gradient(self.x, self.t_pos)
        vy = np.gradient(self.y, self.t_pos)
        return self.t_pos, np.hypot(vx, vy)

    def energy_kj(self, t0: float, t1: float) -> float:
        """Trapezoid of the power over [t0, t1] [kJ], ends interpolated."""
        self.require_battery()
        t, p = self.t_power, self.power
        inside = (t > t0) & (t < t1)
        tt = np.concatenate([[t0], t[inside], [t1]])
        pp = np.concatenate([[np.interp(t0, t, p)], p[inside], [np.interp(t1, t, p)]])
        return float(np.trapezoid(pp, tt) / 1000.0)

    def flight_window(self, threshold_w: float | None = None) -> Window:
        """Lift-off to touch-down: first to last power sample above `threshold_w` [W]
        (default: 250 W for the CMU layout, else 45 % of the median power in flight)."""
        self.require_battery()
        if threshold_w is None:
            if self.layout == "cmu":
                threshold_w = CMU_WINDOW_W
            else:
                hi = self.power[self.power > 0.25 * self.power.max()]
                threshold_w = 0.45 * float(np.median(hi))
        on = np.flatnonzero(self.power > threshold_w)
        if len(on) < 2:
            raise UserInputError(f"{self.source}: no flight found (power never above {threshold_w:.0f} W)")
        t0, t1 = float(self.t_power[on[0]]), float(self.t_power[on[-1]])
        return Window(t0, t1, t1 - t0, self.energy_kj(t0, t1))

    def mission_window(self) -> Window:
        """First NAV_WAYPOINT reached → last NAV_WAYPOINT reached (from the CMD events)."""
        ev = self.events
        wp = [k for k, e in enumerate(ev) if e[2] == NAV_WAYPOINT]
        if not wp or wp[0] + 1 >= len(ev) or wp[-1] + 1 >= len(ev):
            raise UserInputError(f"{self.source}: the log records no mission (CMD) events to time it")
        t0, t1 = ev[wp[0] + 1][0], ev[wp[-1] + 1][0]
        return Window(t0, t1, t1 - t0, self.energy_kj(t0, t1))

    def window(self, name: str) -> Window:
        return self.mission_window() if name == "mission" else self.flight_window()


def _need(module: str, what: str):
    """Import an optional reader library, or one line saying which extra brings it."""
    return require(module, "flight", f"reading {what}", error=UserInputError)


#: The samples a log gives, by their name in messages.
_SAMPLES = ("battery time", "power (voltage x current)", "position time", "latitude", "longitude",
            "altitude", "ground speed")


def _all_finite(source: str, arrays) -> None:
    """Every sample of the log is a finite number (no real log holds NaN or infinity; one
    that does is damaged or forged): the first one that is not is refused, named."""
    for name, a in zip(_SAMPLES, arrays, strict=False):
        bad = np.flatnonzero(~np.isfinite(a))
        if len(bad):
            raise UserInputError(f"{source}: {name} sample {bad[0] + 1} of {len(a)} is not a "
                                 f"finite number ({float(a[bad[0]])!r}); the log is damaged")


def mean_wind(north, east) -> tuple[float, float] | None:
    """The mean of a log's wind estimate samples (north, east) [m/s] as (east, north); None
    when there are none or all are exactly zero (an EKF that does not estimate wind logs 0)."""
    vn, ve = np.asarray(north, float).ravel(), np.asarray(east, float).ravel()
    ok = np.isfinite(vn) & np.isfinite(ve) & ((vn != 0) | (ve != 0))
    if not ok.any():
        return None
    return float(np.mean(ve[ok])), float(np.mean(vn[ok]))


def _local(source, layout, tp, p, tg, lat, lon, alt, events=(), speed=None, wind=None) -> FlightLog:
    tp, p = np.asarray(tp, float), np.asarray(p, float)
    tg, lat, lon, alt = (np.asarray(a, float) for a in (tg, lat, lon, alt))
    _all_finite(source, (tp, p, tg, lat, lon, alt,
                         *(() if speed is None else (np.asarray(speed, float),))))
    ok = np.isfinite(tp) & np.isfinite(p)
    tp, p = tp[ok], p[ok]
    order = np.argsort(tp, kind="stable")
    tp, p = tp[order], p[order]
    good = np.isfinite(tg) & np.isfinite(lat) & np.isfinite(lon) & ~((lat == 0) & (lon == 0))
    spd = None if speed is None or len(speed) != len(good) else np.asarray(speed, float)[good]
    tg, lat, lon, alt = tg[good], lat[good], lon[good], alt[good]
    order = np.argsort(tg, kind="stable")
    tg, lat, lon, alt = tg[order], lat[order], lon[order], alt[order]
    if spd is not None:
        spd = spd[order]
    once = np.concatenate([[True], np.diff(tg) > 0]) if len(tg) else np.zeros(0, bool)
    tg, lat, lon, alt = tg[once], lat[once], lon[once], alt[once]  # one fix per time stamp
    if spd is not None:
        spd = spd[once]
    if len(tg):
        x, y = lonlat_to_local(lat, lon, lat[0], lon[0])
        z = alt - alt[0]
        lat0, lon0 = float(lat[0]), float(lon[0])
    else:
        x = y = z = np.zeros(0)
        lat0 = lon0 = math.nan
    return FlightLog(source, layout, tp, p, tg, x, y, z, tuple(events), lat0, lon0, spd, wind)


def _read_mat(path: str) -> FlightLog:
    import scipy.io

    try:
        m = scipy.io.loadmat(path)
    except Exception as exc:  # scipy raises several types for a bad file
        raise UserInputError(f"{path}: not a readable MATLAB log ({exc})") from None

    def table(name: str) -> dict[str, np.ndarray]:
        if name not in m or f"{name}_label" not in m or m[name].size == 0:
            return {}
        labels = [str(np.ravel(x)[0]) if np.size(x) else "" for x in np.ravel(m[f"{name}_label"])]
        data = np.atleast_2d(m[name])
        return {lab: data[:, k] for k, lab in enumerate(labels) if k < data.shape[1]}

    curr, gps, cmd = table("CURR") or table("BAT"), table("GPS"), table("CMD")
    tp = p = np.zeros(0)
    if curr and "Volt" in curr and "Curr" in curr:
        tp = curr.get("TimeMS", curr.get("TimeUS", np.zeros(0)) / 1000.0) / 1000.0
        volt, amp = curr["Volt"].astype(float), curr["Curr"].astype(float)
        if np.nanmedian(volt) > 100:  # centivolts / centiamps of old logs
            volt, amp = volt / 100.0, amp / 100.0
        p = volt * amp
    tg = lat = lon = alt = np.zeros(0)
    gspd = None
    if gps:
        tg = (gps["T"] if "T" in gps else gps.get("TimeMS", np.zeros(0))) / 1000.0
        lat, lon = gps.get("Lat", np.zeros(0)), gps.get("Lng", np.zeros(0))
        alt = gps.get("RelAlt", gps.get("Alt", np.zeros(0)))
        gspd = gps.get("Spd")
    events = ()
    if cmd and "CId" in cmd:
        tc = cmd.get("TimeMS", np.zeros(len(cmd["CId"]))) / 1000.0
        events = tuple((float(t), int(s), int(c)) for t, s, c in zip(tc, cmd["CNum"], cmd["CId"], strict=True))
    ekf = table("XKF2") or table("NKF2") or table("EKF2")  # ArduPilot's EKF wind estimate
    wind = mean_wind(ekf["VWN"], ekf["VWE"]) if {"VWN", "VWE"} <= set(ekf) else None
    return _local(path, "mat", tp, p, tg, lat, lon, alt, events, gspd if gps else None, wind)


def _read_dataflash(path: str) -> FlightLog:
    mavutil = _need("pymavlink.mavutil", "DataFlash logs")

    if path.lower().endswith(".bin"):
        with open(path, "rb") as fh:
            head = fh.read(32)
        if not head.startswith(b"\xa3\x95"):
            what = sniff(path, head)
            raise UserInputError(f"{path}: not an ArduPilot DataFlash log ("
                                 + (f"it is {what})" if what else "no 0xA3 0x95 message header)"))
    with open(os.devnull, "w") as quiet, redirect_stdout(quiet), redirect_stderr(quiet):
        # pymavlink prints a line per bad byte of a damaged log; the one line is ours
        return _dataflash_samples(mavutil, path)


def _dataflash_samples(mavutil, path: str) -> FlightLog:
    try:
        mlog = mavutil.mavlink_connection(path)
    except Exception as exc:
        raise UserInputError(f"{path}: not a readable DataFlash log ({exc})") from None
    tp, volt, amp, tg, lat, lon, alt, events, gspd = [], [], [], [], [], [], [], [], []
    wn, we = [], []
    old_units = None
    try:
        while True:
            msg = mlog.recv_match(type=["CURR", "BAT", "BATT", "GPS", "CMD", "NKF2", "XKF2", "EKF2"])
            if msg is None:
                break
            d = msg.to_dict()
            t = d["TimeUS"] / 1e6 if "TimeUS" in d else d.get("TimeMS", 0) / 1e3
            kind = msg.get_type()
            if kind in ("CURR", "BAT", "BATT") and "Volt" in d and "Curr" in d:
                if old_units is None:
                    old_units = isinstance(d["Volt"], int) and kind == "CURR"
                tp.append(t)
                volt.append(float(d["Volt"]))
                amp.append(float(d["Curr"]))
            elif kind == "GPS" and d.get("Status", 0) >= 3:
                tg.append(d["T"] / 1e3 if "T" in d else t)
                lat.append(d["Lat"])
                lon.append(d["Lng"])
                alt.append(d.get("RelAlt", d.get("Alt", 0.0)))
                gspd.append(float(d.get("Spd", math.nan)))
            elif kind == "CMD":
                events.append((t, int(d["CNum"]), int(d["CId"])))
            elif "VWN" in d and "VWE" in d and d.get("C", 0) == 0:  # EKF wind, first core
                wn.append(float(d["VWN"]))
                we.append(float(d["VWE"]))
    except Exception as exc:
        raise UserInputError(f"{path}: the DataFlash log is damaged ({exc})") from None
    v, a = np.asarray(volt, float), np.asarray(amp, float)
    if old_units:
        v, a = v / 100.0, a / 100.0
    return _local(path, "dataflash", tp, v * a, tg, lat, lon, alt, events,
                  gspd if np.all(np.isfinite(gspd)) else None, mean_wind(wn, we))


def _read_ulog(path: str) -> FlightLog:
    ULog = _need("pyulog", "ULog files").ULog

    try:
        ulog = ULog(path, ["battery_status", "vehicle_gps_position", "sensor_gps", "wind",
                           "wind_estimate"])
    except Exception as exc:
        raise UserInputError(f"{path}: not a readable ULog ({exc})") from None
    tp = p = tg = lat = lon = alt = np.zeros(0)
    wind = None
    for d in ulog.data_list:
        if d.name in ("wind", "wind_estimate") and "windspeed_north" in d.data and wind is None:
            wind = mean_wind(d.data["windspeed_north"], d.data["windspeed_east"])
        if d.name == "battery_status" and d.multi_id == 0:
            tp = d.data["timestamp"] / 1e6
            p = d.data["voltage_v"] * d.data["current_a"]
        elif d.name in ("vehicle_gps_position", "sensor_gps") and d.multi_id == 0 and not len(tg):
            tg = d.data["timestamp"] / 1e6
            if "latitude_deg" in d.data:
                lat, lon, alt = d.data["latitude_deg"], d.data["longitude_deg"], d.data["altitude_msl_m"]
            else:
                lat, lon, alt = d.data["lat"] / 1e7, d.data["lon"] / 1e7, d.data["alt"] / 1e3
    return _local(path, "ulog", tp, p, tg, lat, lon, alt, wind=wind)


def _read_gpx(path: str) -> FlightLog:
    gpxpy = _need("gpxpy", "GPX tracks")

    try:
        with open(path, encoding="utf-8") as fh:
            g = gpxpy.parse(fh)
    except Exception as exc:
        raise UserInputError(f"{path}: not a readable GPX file ({exc})") from None
    pts = [pt for trk in g.tracks for seg in trk.segments for pt in seg.points if pt.time is not None]
    if not pts:
        raise UserInputError(f"{path}: the GPX file has no timed track points")
    t0 = pts[0].time
    tg = [(pt.time - t0).total_seconds() for pt in pts]
    return _local(path, "gpx", [], [], tg, [pt.latitude for pt in pts], [pt.longitude for pt in pts],
                  [pt.elevation or 0.0 for pt in pts])


def _read_cmu(path: str) -> FlightLog:
    try:
        d = np.genfromtxt(path, delimiter=",", names=True)
    except (OSError, ValueError) as exc:
        raise UserInputError(f"{path}: not a readable CSV log ({exc})") from None
    names = d.dtype.names or ()
    need = {"time", "position_x", "position_y", "position_z"}
    if not need <= set(names):
        raise UserInputError(f"{path}: not the CMU CSV layout (columns time, position_x/y/z, battery_*)")
    d = np.atleast_1d(d)
    tp = p = np.zeros(0)
    if {"battery_voltage", "battery_current"} <= set(names):
        tp, p = d["time"], d["battery_voltage"] * d["battery_current"]
    speed = None
    if {"velocity_x", "velocity_y"} <= set(names):
        speed = np.hypot(d["velocity_x"], d["velocity_y"])
    # no wind: the onboard anemometer (wind_speed, wind_angle) reads the rotors' wash — fitted
    # as offset + gain·|v_ground − W| it gives +1…4 m/s and 0.6…0.9, and W's direction changes
    # with the model; flown in the wind it suggests, the M100 held-out p90 grows (docs/flight-model.md)
    return _local(path, "cmu", tp, p, d["time"], d["position_y"], d["position_x"], d["position_z"],
                  speed=speed)


def read_log(path: str | FsPath) -> FlightLog:
    """Read a flight log, its format chosen by the file name's ending.

    Raises
    ------
    UserInputError
        A missing or unreadable file, or an ending none of the readers knows.
    """
    p = str(path)
    if not FsPath(p).is_file():
        raise UserInputError(f"{p}: no such log file")
    ext = FsPath(p).suffix.lower()
    if ext == ".mat":
        return _read_mat(p)
    if ext in (".bin", ".log"):
        return _read_dataflash(p)
    if ext == ".ulg":
        return _read_ulog(p)
    if ext == ".gpx":
        return _read_gpx(p)
    if ext == ".csv":
        return _read_cmu(p)
    raise UserInputError(f"{p}: unknown log format {ext!r} (.bin, .log, .mat, .ulg, .gpx, .csv)")
