"""The flown track as a live MAVLink 2 vehicle (SPEC §19 ``--mavlink``), watched by a pymavlink
ground station on loopback: positions, mission progress, battery, heartbeat, mission download."""

from __future__ import annotations

import math
import socket
import threading
import time

import numpy as np
import pytest

pytest.importorskip("pymavlink")
from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega as mavlink2

from eaoa.export.mavlink import MAV_CMD_NAV_LAND, MAV_CMD_NAV_TAKEOFF, MAV_CMD_NAV_WAYPOINT
from eaoa.geo import LocalProjection
from eaoa.online.mavlink import (
    MavlinkURLError,
    StreamTrack,
    check_url,
    served_items,
    stream,
    telemetry,
    waypoint_times,
)

ORIGIN = (47.3977, 8.5456)  # lat, lon [deg]
HOME_ALT = 488.0  # [m AMSL]


def flight(dt: float = 0.05) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Lift-off at home (3, -2), climb, three waypoints, back, land: times, xyz, waypoint times."""
    corners = np.array([[3, -2, 0], [3, -2, 10], [33, -2, 10], [33, 18, 12], [3, 18, 12],
                        [3, -2, 10], [3, -2, 0]], dtype=float)
    legs = np.linalg.norm(np.diff(corners, axis=0), axis=1)
    tc = np.concatenate([[0.0], np.cumsum(legs / 8.0)])  # 8 m/s along every leg
    t = np.arange(0.0, tc[-1] + 1e-9, dt)
    xyz = np.column_stack([np.interp(t, tc, corners[:, i]) for i in range(3)])
    return t, xyz, tc[2:5]  # the three survey corners are the waypoints


def make_track(**kw) -> StreamTrack:
    t, xyz, wt = flight()
    energy = 0.2 * t  # 200 W [kJ]
    return StreamTrack(t_s=t, xyz=xyz, origin_lat=ORIGIN[0], origin_lon=ORIGIN[1],
                       home_alt_m=HOME_ALT, home_xy=(3.0, -2.0), waypoint_t_s=wt,
                       energy_kj=energy, battery_kj=10.0, **kw)


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class GroundStation(threading.Thread):
    """A pymavlink client on ``udpin``: records every message, downloads the mission."""

    def __init__(self, port: int) -> None:
        super().__init__(daemon=True)
        self.conn = mavutil.mavlink_connection(f"udpin:127.0.0.1:{port}", source_system=255,
                                               source_component=190)
        # decode MAVLink 2 without pymavlink's process-wide dialect switch
        self.conn.mav = mavlink2.MAVLink(self.conn, srcSystem=255, srcComponent=190)
        self.conn.WIRE_PROTOCOL_VERSION, self.conn.first_byte = "2.0", False
        self.msgs: list = []
        self.items: dict[int, object] = {}
        self.count: int | None = None
        self.stop = threading.Event()

    def run(self) -> None:
        asked = False
        while not self.stop.is_set():
            msg = self.conn.recv_match(blocking=True, timeout=0.05)
            if msg is None or msg.get_type() == "BAD_DATA":
                continue
            self.msgs.append(msg)
            kind = msg.get_type()
            if kind == "HEARTBEAT" and not asked:
                self.conn.mav.mission_request_list_send(1, 1)
                asked = True
            elif kind == "MISSION_COUNT":
                self.count = msg.count
                self.conn.mav.mission_request_int_send(1, 1, 0)
            elif kind == "MISSION_ITEM_INT":
                self.items[msg.seq] = msg
                if msg.seq + 1 < self.count:
                    self.conn.mav.mission_request_int_send(1, 1, msg.seq + 1)
                else:
                    self.conn.mav.mission_ack_send(1, 1, 0)
        self.conn.close()

    def of(self, kind: str) -> list:
        return [m for m in self.msgs if m.get_type() == kind]


@pytest.fixture(scope="module")
def watched():
    track = make_track()
    gcs = GroundStation(free_port())
    gcs.start()

    def landed_and_read() -> bool:  # the vehicle stays on the link until both (or 5 s)
        beats = gcs.of("HEARTBEAT")
        landed = bool(beats) and not beats[-1].base_mode & mavlink2.MAV_MODE_FLAG_SAFETY_ARMED
        return landed and gcs.count is not None and len(gcs.items) >= gcs.count

    report = stream(track, f"udpout:127.0.0.1:{gcs.conn.port.getsockname()[1]}", speed=25.0,
                    rate_hz=10.0, hold_s=5.0, stop=landed_and_read)
    seen, deadline = -1, time.monotonic() + 2.0
    while len(gcs.msgs) != seen and time.monotonic() < deadline:  # the last burst read too
        seen = len(gcs.msgs)
        time.sleep(0.2)
    gcs.stop.set()
    gcs.join(2.0)
    return track, gcs, report


def test_heartbeat_of_a_mavlink2_quadrotor(watched):
    _, gcs, report = watched
    beats = gcs.of("HEARTBEAT")
    assert beats and report.heartbeats >= len(beats)
    assert all(m.get_srcSystem() == 1 and m.type == mavlink2.MAV_TYPE_QUADROTOR for m in beats)
    assert all(m.get_msgbuf()[0] == 0xFD for m in gcs.msgs)  # MAVLink 2 magic
    assert beats[0].base_mode & mavlink2.MAV_MODE_FLAG_SAFETY_ARMED  # flying
    assert not beats[-1].base_mode & mavlink2.MAV_MODE_FLAG_SAFETY_ARMED  # landed


def test_positions_decode_back_to_the_track(watched):
    track, gcs, report = watched
    pos = gcs.of("GLOBAL_POSITION_INT")
    assert len(pos) == report.ticks == len(telemetry(track)["t"])
    ms = np.array([m.time_boot_ms for m in pos])
    assert ms[0] == 0 and ms[-1] == round(1000 * track.t_s[-1])
    proj = LocalProjection(*ORIGIN)
    x, y = proj.to_local(np.array([m.lon for m in pos]) * 1e-7,
                         np.array([m.lat for m in pos]) * 1e-7)
    t = ms / 1000.0
    want = np.column_stack([np.interp(t, track.t_s, track.xyz[:, i]) for i in range(3)])
    got = np.column_stack([x, y, np.array([m.relative_alt for m in pos]) / 1000.0])
    assert np.abs(got - want).max() < 0.1
    amsl = np.array([m.alt for m in pos]) / 1000.0
    np.testing.assert_allclose(amsl - got[:, 2], HOME_ALT, atol=2e-3)
    # flying east on the first survey leg: heading 90°, vy (east) ≈ 8 m/s
    east = (want[:, 0] > 10) & (want[:, 0] < 25) & (want[:, 1] < -1)
    assert east.any()
    assert np.all(np.abs(np.array([m.hdg for m in pos])[east] - 9000) < 100)
    assert np.all(np.abs(np.array([m.vy for m in pos])[east] - 800) < 10)
    att = gcs.of("ATTITUDE")
    assert len(att) == len(pos)
    yaw = np.degrees(np.array([m.yaw for m in att]))[east]
    assert np.all(np.abs(yaw - 90.0) < 1.0)


def test_mission_sequence_increases_to_the_last_waypoint(watched):
    track, gcs, _ = watched
    _, wp_seqs = served_items(track)
    seq = np.array([m.seq for m in gcs.of("MISSION_CURRENT")])
    assert len(seq) and np.all(np.diff(seq) >= 0)
    assert seq[-1] == wp_seqs[-1]
    assert set(wp_seqs) <= set(seq.tolist())  # flew to every waypoint in turn
    reached = [m.seq for m in gcs.of("MISSION_ITEM_REACHED")]
    assert reached == wp_seqs.tolist()


def test_battery_runs_down(watched):
    track, gcs, _ = watched
    bat = np.array([m.battery_remaining for m in gcs.of("SYS_STATUS")])
    assert len(bat) and np.all(np.diff(bat) <= 0)
    want_end = round(100 * (1 - track.energy_kj[-1] / track.battery_kj))
    assert bat[0] == 100 and bat[-1] == want_end < 100
    status = gcs.of("BATTERY_STATUS")  # with the heartbeat: what QGroundControl's indicator reads
    used = np.array([m.energy_consumed for m in status]) / 10.0  # [hJ] -> [kJ]
    assert len(status) >= 2 and np.all(np.diff(used) >= 0) and used[-1] == pytest.approx(
        track.energy_kj[-1], abs=0.05)
    assert status[-1].battery_remaining == want_end


def test_the_mission_downloads_as_served(watched):
    track, gcs, report = watched
    items, wp_seqs = served_items(track)
    assert gcs.count == len(items) == len(gcs.items) == report.items_served
    got = [gcs.items[k] for k in range(gcs.count)]
    assert [m.command for m in got] == [MAV_CMD_NAV_TAKEOFF, *[MAV_CMD_NAV_WAYPOINT] * 3,
                                        MAV_CMD_NAV_LAND]
    proj = LocalProjection(*ORIGIN)
    wp = [got[k] for k in wp_seqs]
    x, y = proj.to_local([m.y * 1e-7 for m in wp], [m.x * 1e-7 for m in wp])
    want = np.column_stack([np.interp(track.waypoint_t_s, track.t_s, track.xyz[:, i])
                            for i in range(3)])
    assert np.abs(np.column_stack([x, y, [m.z for m in wp]]) - want).max() < 0.1


def test_ardupilot_serves_home_first():
    track = make_track(firmware="ardupilot")
    items, seqs = served_items(track)
    assert items[0].command == MAV_CMD_NAV_WAYPOINT and items[0].frame == 0  # home, AMSL
    assert math.isclose(items[0].alt, HOME_ALT)
    assert items[1].command == MAV_CMD_NAV_TAKEOFF and seqs.tolist() == [2, 3, 4]


def test_items_must_match_the_waypoints():
    items, _ = served_items(make_track())
    with pytest.raises(ValueError, match="3 waypoint times"):
        make_track(items=items[:2])


@pytest.mark.parametrize("url", ["14550", "udpout:127.0.0.1", "udp:host:0", "file.tlog",
                                 "serial:/dev/ttyUSB0:57600", "udpout:127.0.0.1:70000"])
def test_bad_url_is_one_clear_error(url):
    with pytest.raises(MavlinkURLError, match="--mavlink"):
        check_url(url)


def test_a_planned_flight_streams_with_its_exported_mission():
    """The demo's plan flown by the flight model (SPEC §13), its mission the ``.plan`` export's
    items: each waypoint is reached where its item puts it, in item order, the battery drains."""
    from eaoa.export import EXPORT_FORMATS
    from eaoa.export.common import MissionOptions, geo_mission
    from eaoa.export.mavlink import mission_items
    from eaoa.flown.predict import planned_flight, planned_mission
    from eaoa.online.mavlink import track_from_trajectory
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    sc = load_scenario("demo")
    out = compare(sc, ["eaoa"]).outcomes["eaoa"]
    flown = planned_mission(sc, out.flight)
    items = mission_items(geo_mission(out.flight.airborne, sc, MissionOptions(),
                                      fmt=EXPORT_FORMATS["plan"], flown=flown))
    traj = planned_flight(sc, out, vehicle="iris-plus").trajectory
    track = track_from_trajectory(sc, traj, items=items)
    tel = telemetry(track, rate_hz=2.0)
    served, wp_seqs = served_items(track)
    assert served == items and len(wp_seqs) == len(flown)
    assert np.all(np.diff(tel["seq"]) >= 0) and tel["seq"][-1] == wp_seqs[-1]
    assert set(wp_seqs) <= set(tel["seq"].tolist())
    # the track at each waypoint's time is where the exported item is
    proj = LocalProjection(sc.projection_origin.lat, sc.projection_origin.lon)
    wp = [items[k] for k in wp_seqs]
    x, y = proj.to_local([it.lon for it in wp], [it.lat for it in wp])
    at = np.column_stack([np.interp(track.waypoint_t_s, track.t_s, track.xyz[:, i])
                          for i in range(3)])
    assert np.abs(np.column_stack([x, y, [it.alt for it in wp]]) - at).max() < 0.1
    assert tel["battery"][0] == 100 and np.all(np.diff(tel["battery"]) <= 0)
    used = traj.energy_kj / (traj.vehicle.battery_capacity * 3.6)
    assert abs(tel["battery"][-1] - 100 * (1 - used)) <= 1.0


def test_waypoint_times_in_order_and_past_a_skipped_one():
    t, xyz, wt = flight()
    corners = np.interp(wt, t, xyz[:, 0]), np.interp(wt, t, xyz[:, 1])
    wps = np.column_stack(corners)
    got = waypoint_times(t, xyz, wps, tol_m=0.2)
    assert np.all(np.abs(got - wt) <= 0.05 + 1e-9)  # the first sample within 0.2 m at 8 m/s
    # a waypoint 5 m off the first leg: the closest sample; the search goes on from there
    off = np.vstack([[[20.0, 3.0]], wps])
    got = waypoint_times(t, xyz, off, tol_m=0.2)
    i = int(np.argmin(np.hypot(xyz[:, 0] - 20.0, xyz[:, 1] - 3.0)))
    assert got[0] == t[i] and np.all(np.abs(got[1:] - wt) <= 0.05 + 1e-9)
    # home is passed at the start and at the end: the end is found after the last corner
    back = waypoint_times(t, xyz, np.vstack([wps, [[3.0, -2.0]]]), tol_m=0.2)
    assert back[-1] > wt[-1]


def test_mavsdk_ground_station_watches_and_downloads():
    """MAVSDK (an independent MAVLink implementation, the one of QGroundControl's peers) sees
    an armed autopilot, downloads the mission item by item, and reads a position on the track,
    the battery and the mission progress."""
    mavsdk = pytest.importorskip("mavsdk")
    try:
        from mavsdk.component_type import ComponentType
        from mavsdk.mavsdk import Configuration, Mavsdk
        from mavsdk.plugins.mission_raw.mission_raw import MissionRaw
        from mavsdk.plugins.telemetry.telemetry import Telemetry
    except (ImportError, OSError) as exc:  # the native library cannot load here
        pytest.skip(f"mavsdk {getattr(mavsdk, '__version__', '?')} cannot run here: {exc}")
    port = free_port()
    gcs = Mavsdk(Configuration.create_with_component_type(ComponentType.GROUND_STATION))
    done = threading.Event()
    track = make_track()
    try:
        assert int(gcs.add_any_connection(f"udpin://127.0.0.1:{port}")) == 0
        vehicle = threading.Thread(target=stream, args=(track, f"udpout:127.0.0.1:{port}"),
                                   kwargs={"speed": 1.0, "hold_s": 10.0, "stop": done.is_set},
                                   daemon=True)
        vehicle.start()
        system = gcs.first_autopilot(5.0)
        assert system is not None, "no vehicle heard on loopback within 5 s"
        tel, mission = Telemetry(system), MissionRaw(system)
        got = mission.download_mission()
        deadline = time.monotonic() + 3.0
        while time.monotonic() < deadline and (math.isnan(tel.position().latitude_deg)
                                               or math.isnan(tel.battery().remaining_percent)
                                               or not tel.armed()):  # from its next heartbeat
            time.sleep(0.05)
        pos, battery, armed = tel.position(), tel.battery(), tel.armed()
        progress = mission.mission_progress()
    finally:
        done.set()
        gcs.destroy()
    items, wp_seqs = served_items(track)
    assert [(m.seq, m.command) for m in got] == [(k, it.command) for k, it in enumerate(items)]
    assert [(m.x, m.y) for m in got] == [(round(it.lat * 1e7), round(it.lon * 1e7))
                                         for it in items]
    x, y = LocalProjection(*ORIGIN).to_local(pos.longitude_deg, pos.latitude_deg)
    gap = np.hypot(track.xyz[:, 0] - x, track.xyz[:, 1] - y).min()
    assert gap < 0.1
    assert pos.absolute_altitude_m - pos.relative_altitude_m == pytest.approx(HOME_ALT, abs=1e-3)
    assert armed
    assert 0 < battery.remaining_percent <= 100
    assert progress.total == len(items) and progress.current in {0, *wp_seqs.tolist()}


def test_a_url_that_cannot_open_is_one_clear_error():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as taken:
        taken.bind(("127.0.0.1", 0))
        port = taken.getsockname()[1]
        with pytest.raises(MavlinkURLError, match="cannot open it"):
            stream(make_track(), f"udpin:127.0.0.1:{port}", speed=math.inf)


def test_attitude_tilts_into_the_acceleration():
    """Speeding up east at 2 m/s² the nose is down by atan(2 / g), heading east; braking north it
    is the other way round; roll stays level on straight legs."""
    t = np.arange(0.0, 10.0001, 0.05)
    acc_east = np.column_stack([0.5 * 2.0 * t**2, 0 * t, 10 + 0 * t])  # 0 -> 20 m/s east
    acc_north = np.column_stack([0 * t, 20.0 * t - 0.5 * 2.0 * t**2, 10 + 0 * t])  # braking
    want = math.degrees(math.atan(2.0 / 9.80665))
    for xyz, heading, sign in ((acc_east, 90.0, -1.0), (acc_north, 0.0, 1.0)):
        tr = StreamTrack(t_s=t, xyz=xyz, origin_lat=ORIGIN[0], origin_lon=ORIGIN[1],
                         waypoint_t_s=[10.0])
        tel = telemetry(tr, rate_hz=5.0)
        inner = (tel["t"] > 1.0) & (tel["t"] < 9.0)  # away from the ends of the track
        np.testing.assert_allclose(np.degrees(tel["pitch"][inner]), sign * want, atol=0.05)
        np.testing.assert_allclose(np.degrees(tel["roll"][inner]), 0.0, atol=0.05)
        np.testing.assert_allclose(np.degrees(tel["yaw"][inner]) % 360, heading, atol=0.05)


@pytest.mark.parametrize(("kw", "name"), [({"sysid": 0}, "sysid"), ({"compid": 256}, "compid"),
                                          ({"speed": 0}, "speed"), ({"hold_s": -1}, "hold_s"),
                                          ({"rate_hz": 0}, "rate_hz")])
def test_bad_stream_options_are_refused_before_sending(kw, name):
    with pytest.raises(ValueError, match=name):
        stream(make_track(), "udpout:127.0.0.1:9", **kw)
