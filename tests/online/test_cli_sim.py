"""`eaoa sim` through the command line (SPEC §19): the JSON keys, the files of --out, and bad
input as one line, exit 2, nothing written."""

from __future__ import annotations

import json
import socket
import threading
import time

import lxml.html
import numpy as np
import pytest

from eaoa.cli.main import main

from .scenes import obstacle_file, scenario_file

KEYS = {"collisions", "min_clearance_m", "replans", "decision_ms", "time_s", "energy_kj", "coverage"}
CAM = ["--camera", "96x72,87,20,10"]


def run(capsys, *args: str) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as ex:
        main(list(args))
    out = capsys.readouterr()
    return ex.value.code, out.out, out.err


@pytest.fixture
def field(tmp_path):
    sc = scenario_file(tmp_path, length=24.0)
    pop = obstacle_file(tmp_path, [{"type": "cylinder", "x": 13, "y": 2, "radius": 0.5, "base": 0,
                                    "top": 9}], "pop")
    return sc, pop


def test_json_has_the_method_the_baselines_and_the_offline_figures(capsys, tmp_path, field):
    sc, pop = field
    out = tmp_path / "out"
    code, stdout, err = run(capsys, "sim", str(sc), "--unknown", str(pop), *CAM, "--json",
                            "--out", str(out))
    assert code == 0, err
    doc = json.loads(stdout)
    assert KEYS <= set(doc) and KEYS <= set(doc["offline"])
    assert set(doc["baselines"]) == {"stop-and-hover", "sidestep-2d"}
    assert all(KEYS <= set(b) for b in doc["baselines"].values())
    assert isinstance(doc["collisions"], int) and isinstance(doc["replans"], int)
    assert set(doc["decision_ms"]) == {"median", "p99"}
    assert doc["collisions"] == 0 and doc["replans"] >= 1
    rows = np.loadtxt(out / "flown.csv", delimiter=",", skiprows=1)
    assert (out / "flown.csv").read_text().splitlines()[0] == "t,x,y,z"
    assert rows[0, 0] == 0.0 and np.diff(rows[:, 0]).max() <= 0.1 + 1e-9
    assert rows[0, 3] == 0.0 and rows[-1, 3] == 0.0  # lift-off to touch-down
    np.testing.assert_allclose(rows[-1, 1:3], rows[0, 1:3], atol=1e-6)  # at home
    assert (out / "top-view.png").stat().st_size > 0
    assert (out / "flight.gif").read_bytes()[:6] == b"GIF89a"
    assert sorted(p.name for p in (out / "frames").iterdir())[0] == "replan-00.png"
    # the map page: the mission planned on the map, and every flight as flown with its replans
    page = lxml.html.fromstring((out / "index.html").read_bytes())
    data = json.loads(page.xpath('//script[@id="eaoa-map-data"]')[0].text)
    flown = {f["name"]: f for f in data["flown"]}
    assert set(flown) == {"eaoa", "stop-and-hover", "sidestep-2d", "offline"}
    assert len(flown["eaoa"]["events"]) == doc["replans"] >= 1
    track = np.asarray(flown["eaoa"]["track"])  # [lat, lng] = local [y, x] without an origin
    assert data["crs"] == "local-metres" and 2 <= len(track) < len(rows)
    # simplified to within 5 cm of the samples, never beyond them
    from shapely import LineString, Point

    line = LineString(track[:, ::-1])
    assert max(line.distance(Point(p)) for p in rows[::10, 1:3]) <= 0.05 + 1e-9
    assert [m["name"] for m in data["methods"]] == ["eaoa"]  # the plan the flights started from


@pytest.mark.parametrize(("extra", "says"), [
    (["--unknown", "{bad}"], "top"),
    (["--moving", "{nomove}"], "velocity"),
    (["--unknown", "missing.yaml"], "no such file"),
    (["--camera", "640x480,87"], "--camera"),
    (["--depth-noise", "-1"], "--depth-noise"),
    (["--map-error", "nan"], "--map-error"),
    (["--method", "basic"], "frontal decision"),
    (["--camera", "96x72,87,2,10", "--strict"], "stopping distance"),
    (["--mavlink", "14550"], "--mavlink"),
])
def test_bad_input_is_one_line_exit_2_nothing_written(capsys, tmp_path, field, extra, says):
    sc, _ = field
    bad = obstacle_file(tmp_path, [{"type": "box", "x": 1, "y": 1, "length": 1, "width": 1,
                                    "base": 0, "top": -1}], "bad")
    nomove = obstacle_file(tmp_path, [{"type": "cylinder", "x": 1, "y": 1, "radius": 1,
                                       "base": 0, "top": 3}], "nomove")
    args = [a.replace("{bad}", str(bad)).replace("{nomove}", str(nomove)) for a in extra]
    out = tmp_path / "never"
    code, stdout, err = run(capsys, "sim", str(sc), *CAM, *args, "--out", str(out), "--json")
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and says in err
    assert not out.exists() and stdout == ""


def test_a_camera_shorter_than_the_stopping_distance_is_a_warning_without_strict(capsys, field):
    sc, _ = field
    code, stdout, _ = run(capsys, "sim", str(sc), "--camera", "96x72,87,2,10", "--json",
                          "--no-baselines")
    assert code == 0
    assert any("stopping distance" in w for w in json.loads(stdout)["warnings"])


def test_mavlink_streams_the_flown_track(capsys, tmp_path):
    pytest.importorskip("pymavlink")
    from pymavlink.dialects.v20 import ardupilotmega as mavlink2

    from eaoa.geo import LocalProjection

    sc = scenario_file(tmp_path, length=24.0, origin=True)
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    sock.settimeout(0.1)
    got, done = [], threading.Event()

    def listen() -> None:
        mav = mavlink2.MAVLink(None)
        while not done.is_set():
            try:
                data = sock.recv(65535)
            except TimeoutError:
                continue
            got.extend(mav.parse_buffer(data) or [])

    th = threading.Thread(target=listen, daemon=True)
    th.start()
    out = tmp_path / "out"
    try:
        code, _, err = run(capsys, "sim", str(sc), *CAM, "--no-baselines", "--out", str(out),
                           "--mavlink", f"udpout:127.0.0.1:{sock.getsockname()[1]}",
                           "--mavlink-speed", "inf")
        time.sleep(0.3)
    finally:
        done.set()
        th.join()
        sock.close()
    assert code == 0, err
    flown = np.loadtxt(out / "flown.csv", delimiter=",", skiprows=1)
    pos = [m for m in got if m.get_type() == "GLOBAL_POSITION_INT"]
    assert len(pos) > 20
    proj = LocalProjection(43.7, 10.4)
    x, y = proj.to_local(np.array([m.lon for m in pos]) / 1e7, np.array([m.lat for m in pos]) / 1e7)
    xy = np.column_stack([x, y])
    # every streamed position lies on the flown track (within the 1e-7 degree resolution)
    gap = np.min(np.linalg.norm(xy[:, None, :] - flown[None, :, 1:3], axis=2), axis=1)
    assert gap.max() < 0.5
    assert max(m.relative_alt for m in pos) / 1000.0 == pytest.approx(flown[:, 3].max(), abs=0.05)
    seqs = [m.seq for m in got if m.get_type() == "MISSION_CURRENT"]
    assert seqs == sorted(seqs) and seqs[-1] > seqs[0]


def test_mavlink_needs_a_scenario_with_an_origin(capsys, field):
    pytest.importorskip("pymavlink")
    sc, _ = field
    code, _, err = run(capsys, "sim", str(sc), *CAM, "--mavlink", "udpout:127.0.0.1:14550")
    assert code == 2 and "origin" in err and len(err.strip().splitlines()) == 1
