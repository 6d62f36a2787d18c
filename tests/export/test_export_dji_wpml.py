"""DJI WPML KMZ, read back with lxml and checked element by element against the structure of DJI
Pilot 2's own WPML 1.0.6 export (tests/data/formats/pilot2-seed-wpml-1.0.6.kmz)."""

from __future__ import annotations

import io
import re
import zipfile
from pathlib import Path as FsPath

import numpy as np
import pytest
from export_fixtures import make_path, make_scenario
from lxml import etree

from eaoa.errors import ExportError
from eaoa.export import MissionOptions, export_mission, mission_geodetic, validate_options
from eaoa.export.dji_wpml import DRONES, PAYLOADS, WPML_NS
from eaoa.export.merge import merge_straight_runs
from eaoa.path import Path, SegmentKind

SAMPLE = FsPath(__file__).resolve().parents[1] / "data" / "formats" / "pilot2-seed-wpml-1.0.6.kmz"
NS = {"k": "http://www.opengis.net/kml/2.2", "wpml": WPML_NS}
FILES = ("wpmz/template.kml", "wpmz/waylines.wpml")


def _docs(kmz: bytes | FsPath) -> dict[str, etree._Element]:
    data = kmz.read_bytes() if isinstance(kmz, FsPath) else kmz
    with zipfile.ZipFile(io.BytesIO(data)) as zf:
        assert zf.testzip() is None
        return {n: etree.fromstring(zf.read(n)) for n in zf.namelist()}


def _tags(el) -> list[str]:
    return [etree.QName(c).localname for c in el if isinstance(c.tag, str)]


def _export(tmp_path, **kw) -> dict[str, etree._Element]:
    out = tmp_path / "m.kmz"
    opts = MissionOptions(**kw)
    export_mission(make_path(), make_scenario(), "dji-wpml", out, options=opts)
    return _docs(out)


@pytest.fixture(scope="module")
def sample():
    return _docs(SAMPLE)


def test_the_kmz_holds_the_two_files_of_the_sample(tmp_path, sample):
    ours = _export(tmp_path)
    assert sorted(ours) == sorted(sample) == sorted(FILES)
    for name in FILES:
        assert ours[name].nsmap == sample[name].nsmap  # KML 2.2 + wpmz/1.0.6
        assert etree.QName(ours[name]).localname == "kml"


#: Elements of the sample DJI's reference marks "not required", which we leave out (timestamps
#: would make the output differ from run to run).
OPTIONAL = ("createTime", "updateTime")


def _runs(tags: list[str]) -> list[str]:
    return [t for k, t in enumerate(tags) if k == 0 or tags[k - 1] != t]


def _children_as_in_sample(ours, theirs, where: str, allowed_extra=()):
    """Every element the sample has here we have too, in the sample's order."""
    a, b = _tags(ours), [t for t in _tags(theirs) if t not in OPTIONAL]
    missing = [t for t in b if t not in a]
    assert not missing, f"{where}: missing {missing}"
    order = _runs([t for t in a if t in b])
    assert order == [t for t in _runs(b) if t in order], f"{where}: order {order} vs {b}"
    extra = [t for t in a if t not in b and t not in allowed_extra]
    assert not extra, f"{where}: extra {extra}"


#: What our Placemarks hold beyond the sample's: the per-waypoint speed and turn in the template
#: (useGlobalSpeed 0 and useGlobalTurnParam 0 need them: DJI's reference, template.kml "Waypoint
#: Info") and the action groups (the sample has no action).
PLACEMARK_EXTRA = {"wpmz/template.kml": ("waypointSpeed", "waypointTurnParam"),
                   "wpmz/waylines.wpml": ("actionGroup",)}


@pytest.mark.parametrize("name", FILES)
def test_structure_element_by_element(tmp_path, sample, name):
    ours = _export(tmp_path, gimbal_pitch_deg=-90, front_overlap=0.7, hover_s=2)[name]
    theirs = sample[name]
    d_o, d_t = ours.find("k:Document", NS), theirs.find("k:Document", NS)
    _children_as_in_sample(d_o, d_t, "Document", allowed_extra=("author",))
    mc_o, mc_t = d_o.find("wpml:missionConfig", NS), d_t.find("wpml:missionConfig", NS)
    _children_as_in_sample(mc_o, mc_t, "missionConfig")
    for sub in ("droneInfo", "payloadInfo"):
        _children_as_in_sample(mc_o.find(f"wpml:{sub}", NS), mc_t.find(f"wpml:{sub}", NS), sub)
    f_o, f_t = d_o.find("k:Folder", NS), d_t.find("k:Folder", NS)
    _children_as_in_sample(f_o, f_t, "Folder")
    pm_t = f_t.find("k:Placemark", NS)
    for pm in f_o.findall("k:Placemark", NS):
        _children_as_in_sample(pm, pm_t, "Placemark", allowed_extra=PLACEMARK_EXTRA[name])  # fmt: skip
        for sub in pm_t:
            if len(sub):  # nested parameter blocks: the same children
                got = pm.find(sub.tag)
                assert got is not None, etree.QName(sub).localname
                _children_as_in_sample(got, sub, etree.QName(sub).localname)
        coords = pm.find("k:Point/k:coordinates", NS).text.strip().split(",")
        assert len(coords) == 2  # lon,lat as in the sample


def test_waypoints_heights_speeds(tmp_path):
    sc, path = make_scenario(), make_path()
    ours = _export(tmp_path, speeds={int(SegmentKind.DETOUR): 3.5})
    mission = merge_straight_runs(path)
    lon, lat, alt_rel, _ = mission_geodetic(mission, sc)
    tmpl = ours["wpmz/template.kml"].findall(".//k:Placemark", NS)
    wl = ours["wpmz/waylines.wpml"].findall(".//k:Placemark", NS)
    assert len(tmpl) == len(wl) == len(mission)
    want_speed = [3.5 if k == int(SegmentKind.DETOUR) else 8.0 for k in mission.kinds]
    want_speed.append(want_speed[-1])
    for i, (t, w) in enumerate(zip(tmpl, wl, strict=True)):
        for pm in (t, w):
            assert pm.findtext("wpml:index", namespaces=NS) == str(i)
            x, y = map(float, pm.findtext("k:Point/k:coordinates", namespaces=NS).split(","))
            assert (x, y) == pytest.approx((lon[i], lat[i]), abs=1e-9)
            assert float(pm.findtext("wpml:waypointSpeed", namespaces=NS)) == want_speed[i]
        assert t.findtext("wpml:useGlobalHeight", namespaces=NS) == "0"
        assert t.findtext("wpml:useGlobalSpeed", namespaces=NS) == "0"
        assert float(t.findtext("wpml:height", namespaces=NS)) == pytest.approx(alt_rel[i])
        assert float(w.findtext("wpml:executeHeight", namespaces=NS)) == pytest.approx(alt_rel[i])
    folder = ours["wpmz/waylines.wpml"].find(".//k:Folder", NS)
    assert folder.findtext("wpml:executeHeightMode", namespaces=NS) == "relativeToStartPoint"
    legs = np.linalg.norm(np.diff(mission.points, axis=0), axis=1)
    assert float(folder.findtext("wpml:distance", namespaces=NS)) == pytest.approx(legs.sum(), 1e-3)
    v = np.array(want_speed)
    # the stops read back from the file: brake to rest and speed up again (v/2a each way), turn
    # on the spot to the next leg's heading; a = the fitted DJI M100's, at its yaw rate
    from eaoa.flight.vehicle import load_vehicle

    m100 = load_vehicle("m100")
    modes = [pm.findtext("wpml:waypointTurnParam/wpml:waypointTurnMode", namespaces=NS)
             for pm in wl]
    stop = np.array([m == "toPointAndStopWithDiscontinuityCurvature" for m in modes])
    d = np.diff(mission.points[:, :2], axis=0)
    heading = np.degrees(np.arctan2(d[:, 0], d[:, 1]))
    turn = np.abs((np.diff(heading) + 180) % 360 - 180)
    stop_s = 0.0
    for i in np.flatnonzero(stop):
        v_in = v[i - 1] if i > 0 else 0.0
        v_out = v[i] if i < len(v) - 1 else 0.0
        spin = turn[i - 1] if 0 < i < len(v) - 1 else 0.0
        stop_s += (v_in + v_out) / (2 * m100.accel) + spin / m100.yaw_rate
    duration = float(np.sum(legs / v[:-1])) + stop_s
    assert stop[0] and stop[-1] and stop_s > 0
    assert float(folder.findtext("wpml:duration", namespaces=NS)) == pytest.approx(duration, 1e-3)
    assert len(set(want_speed)) == 2  # the test does see a speed change


def test_actions_gimbal_photo_hover(tmp_path):
    ours = _export(tmp_path, gimbal_pitch_deg=-90, front_overlap=0.75, hover_s=1.5)
    groups = ours["wpmz/waylines.wpml"].findall(".//wpml:actionGroup", NS)
    funcs = [g.findtext("wpml:action/wpml:actionActuatorFunc", namespaces=NS) for g in groups]
    n = len(ours["wpmz/waylines.wpml"].findall(".//k:Placemark", NS))
    assert funcs[:2] == ["gimbalRotate", "takePhoto"] and funcs[2:] == ["hover"] * n
    assert [g.findtext("wpml:actionGroupId", namespaces=NS) for g in groups] == [
        str(k) for k in range(len(groups))
    ]
    gimbal, photo = groups[0], groups[1]
    assert gimbal.findtext(".//wpml:gimbalPitchRotateAngle", namespaces=NS) == "-90"
    assert gimbal.findtext(".//wpml:gimbalPitchRotateEnable", namespaces=NS) == "1"
    assert photo.findtext(".//wpml:actionTriggerType", namespaces=NS) == "multipleDistance"
    assert photo.findtext("wpml:actionGroupEndIndex", namespaces=NS) == str(n - 1)
    from eaoa.export.survey import photo_plan

    d = photo_plan(make_scenario(), 0.75).trigger_distance_m
    assert float(photo.findtext(".//wpml:actionTriggerParam", namespaces=NS)) == pytest.approx(
        d, abs=0.005
    )
    assert groups[2].findtext(".//wpml:hoverTime", namespaces=NS) == "1.5"


@pytest.mark.parametrize(("drone", "payload"), [("m3m", None), ("m30t", None), ("m350", "h30t")])
def test_drone_and_payload_enums(tmp_path, drone, payload):
    ours = _export(tmp_path, drone=drone, payload=payload)
    d = DRONES[drone]
    for doc in ours.values():
        mc = doc.find(".//wpml:missionConfig", NS)
        assert mc.findtext("wpml:droneInfo/wpml:droneEnumValue", namespaces=NS) == str(d.enum)
        assert mc.findtext("wpml:droneInfo/wpml:droneSubEnumValue", namespaces=NS) == str(
            d.sub_enum
        )
        want = PAYLOADS[payload or d.payloads[0]]
        assert mc.findtext("wpml:payloadInfo/wpml:payloadEnumValue", namespaces=NS) == str(want)


def test_the_sample_drone_is_m3m(sample):
    mc = sample["wpmz/template.kml"].find(".//wpml:missionConfig", NS)
    got = (mc.findtext(".//wpml:droneEnumValue", namespaces=NS),
           mc.findtext(".//wpml:droneSubEnumValue", namespaces=NS),
           mc.findtext(".//wpml:payloadEnumValue", namespaces=NS))  # fmt: skip
    m3m = DRONES["m3m"]
    assert got == (str(m3m.enum), str(m3m.sub_enum), str(PAYLOADS["m3m"]))


@pytest.mark.parametrize(
    ("kw", "message"),
    [
        ({"drone": "phantom4"}, "--drone 'phantom4' is unknown: choose one of m300, m350"),
        ({"drone": "m3e", "payload": "h20"}, "does not fit the Mavic 3E: choose m3e"),
        ({"payload": "zenmuse"}, "--camera 'zenmuse' is unknown: choose one of h20"),
        ({"height_mode": "agl"}, "choose one of relativeToStartPoint, EGM96"),
    ],
)
def test_bad_enums_name_the_choices(tmp_path, kw, message):
    with pytest.raises(ExportError, match=message):
        validate_options("dji-wpml", MissionOptions(**kw))
    with pytest.raises(ExportError, match=message):
        export_mission(make_path(), make_scenario(), "dji-wpml", tmp_path / "m.kmz",
                       options=MissionOptions(**kw))  # fmt: skip
    assert list(tmp_path.iterdir()) == []


def test_egm96_heights(tmp_path, monkeypatch):
    import eaoa.export.dji_wpml as dji

    monkeypatch.setattr(dji, "geoid_undulation_m", lambda lon, lat: np.full(len(lon), 47.5))
    ours = _export(tmp_path, height_mode="EGM96")
    t = ours["wpmz/template.kml"].find(".//k:Placemark", NS)
    w = ours["wpmz/waylines.wpml"].find(".//k:Placemark", NS)
    z0 = merge_straight_runs(make_path()).points[0, 2]
    assert float(t.findtext("wpml:height", namespaces=NS)) == pytest.approx(7.2 + z0)
    assert float(t.findtext("wpml:ellipsoidHeight", namespaces=NS)) == pytest.approx(54.7 + z0)
    assert float(w.findtext("wpml:executeHeight", namespaces=NS)) == pytest.approx(54.7 + z0)
    assert ours["wpmz/waylines.wpml"].findtext(".//wpml:executeHeightMode", namespaces=NS) == (
        "WGS84"
    )


#: NGA's published EGM96 test points (lat, lon [deg], N [m]) — the file OUTINTPT.DAT of its
#: EGM96 interpolation program INTPT, computed from the spherical-harmonic model (so the 15′
#: grid's bilinear value may differ by a few centimetres; GeographicLib's GeoidEval documents
#: the same points).
NGA_POINTS = [
    (38.6281550, 269.7791550, -31.628),
    (-14.6212170, 305.0211140, -2.969),
    (46.8743190, 102.4487290, -43.575),
    (-23.6174460, 133.8747120, 15.871),
    (38.6254730, 359.9995000, 50.066),
    (-0.4667440, 0.0023000, 17.329),
]


def test_geoid_undulation_at_nga_test_points_offline():
    from eaoa.geoid import undulation_m

    lat, lon, ref = map(np.array, zip(*NGA_POINTS, strict=True))
    # longitudes as given (0..360) and folded to (-180, 180]: the same N
    for lo in (lon, np.where(lon > 180, lon - 360, lon)):
        assert np.abs(undulation_m(lo, lat) - ref).max() < 0.1
    # the sample fields, loosely (EGM96 maps: about +47 m over Tuscany, −21 m over the
    # Willamette valley): Pisa's tower and Autzen stadium, Eugene, OR
    assert 46.0 < undulation_m(10.3966, 43.7230) < 48.0
    assert -23.5 < undulation_m(-123.0687, 44.0582) < -20.5


def test_geoid_matches_proj_where_proj_has_its_grid():
    """An independent implementation: PROJ's own EGM96 transformation, when PROJ finds its grid
    (PROJ_DATA with us_nga_egm96_15.tif); skipped offline without it."""
    from pyproj import Transformer

    from eaoa.geoid import undulation_m

    lat, lon, _ = map(np.array, zip(*NGA_POINTS, strict=True))
    lon = np.where(lon > 180, lon - 360, lon)
    t = Transformer.from_crs("EPSG:4326+5773", "EPSG:4979", always_xy=True)
    _, _, h = t.transform(lon, lat, np.zeros(len(lon)))
    if np.all(np.asarray(h) == 0.0):
        pytest.skip("PROJ has no EGM96 grid here")
    assert np.abs(undulation_m(lon, lat) - np.asarray(h)).max() < 0.02


def test_egm96_export_works_offline_with_the_shipped_grid(tmp_path, monkeypatch):
    """--height-mode EGM96 needs no PROJ grid (PROJ pointed at an empty folder, network off):
    the ellipsoid heights are AMSL + N of the shipped grid at each waypoint."""
    from eaoa.geoid import undulation_m

    monkeypatch.setenv("PROJ_NETWORK", "OFF")
    ours = _export(tmp_path, height_mode="EGM96")
    m = mission_geodetic(merge_straight_runs(make_path()), make_scenario())
    t = ours["wpmz/template.kml"].findall(".//k:Placemark", NS)
    w = ours["wpmz/waylines.wpml"].findall(".//k:Placemark", NS)
    assert len(t) == len(w) == len(m[0])
    n = undulation_m(m[0], m[1])
    assert abs(float(n[0])) > 1.0  # a real undulation, not a silent 0
    for k in range(len(t)):
        amsl = float(t[k].findtext("wpml:height", namespaces=NS))
        ell = float(t[k].findtext("wpml:ellipsoidHeight", namespaces=NS))
        assert amsl == pytest.approx(m[3][k], abs=1e-3)
        assert ell == pytest.approx(m[3][k] + n[k], abs=2e-3)
        assert float(w[k].findtext("wpml:executeHeight", namespaces=NS)) == pytest.approx(ell)


def test_too_fast_for_dji_is_refused(tmp_path):
    with pytest.raises(ExportError, match="at most 15 m/s"):
        export_mission(make_path(), make_scenario(uav=make_scenario().uav.__class__(speed=18)),
                       "dji-wpml", tmp_path / "m.kmz")  # fmt: skip
    assert list(tmp_path.iterdir()) == []


def test_kmz_is_byte_identical(tmp_path):
    a, b = tmp_path / "a.kmz", tmp_path / "b.kmz"
    export_mission(make_path(), make_scenario(), "dji-wpml", a)
    export_mission(make_path(), make_scenario(), "dji-wpml", b)
    assert a.read_bytes() == b.read_bytes()


def test_cli_writes_the_kmz_of_the_planned_mission(tmp_path, sample):
    from typer.testing import CliRunner

    from eaoa.cli.main import app
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    out = tmp_path / "paper-2.kmz"
    res = CliRunner().invoke(
        app,
        [
            "export",
            "paper-2",
            "-f",
            "dji-wpml",
            "--drone",
            "m3m",
            "--gimbal-pitch",
            "-90",
            "--front-overlap",
            "0.8",
            "-o",
            str(out),
        ],
    )
    assert res.exit_code == 0, res.output
    assert "DJI WPML 1.0.6 KMZ" in res.stdout
    docs = _docs(out)
    assert sorted(docs) == sorted(sample)
    outcome = compare(load_scenario("paper-2"), ["eaoa"]).outcomes["eaoa"]
    flight = getattr(outcome, "flight", None)
    path = flight.airborne if flight is not None else outcome.result.path
    n = len(merge_straight_runs(path))
    for doc in docs.values():
        assert len(doc.findall(".//k:Placemark", NS)) == n
        assert doc.findtext(".//wpml:droneEnumValue", namespaces=NS) == "77"


def _shared_formats() -> FsPath | None:
    import os

    env = os.environ.get("EAOA_SHARED")
    root = FsPath(env) if env else FsPath(__file__).resolve().parents[2] / ".." / "shared" / "data"
    folder = root / "formats" / "dji-wpml"
    return folder if folder.is_dir() else None


@pytest.mark.skipif(_shared_formats() is None, reason="../shared/data/formats not present")
def test_waylines_hold_every_element_of_each_shared_sample(tmp_path):
    """Both of DJI's samples in the shared set (Pilot 2's 1.0.6 and DJI's own 1.0.0): every
    element their waylines.wpml has, ours has too, at the same place."""
    samples = sorted(_shared_formats().glob("*.kmz"))
    assert len(samples) >= 2
    ours = _export(tmp_path)["wpmz/waylines.wpml"]
    for kmz in samples:
        theirs = _docs(kmz)["wpmz/waylines.wpml"]
        for xpath in (
            "k:Document/wpml:missionConfig",
            "k:Document/k:Folder",
            "k:Document/k:Folder/k:Placemark",
        ):
            ns = {"k": NS["k"], "wpml": theirs.nsmap["wpml"]}  # 1.0.0 or 1.0.6
            mine, ref = ours.find(xpath, NS), theirs.find(xpath, ns)
            missing = set(_tags(ref)) - set(_tags(mine))
            assert not missing, (kmz.name, xpath, missing)


# ------------------------------------------------------------------ turns (SPEC §17, issue 24)

#: DJI's ``waypointTurnMode`` enum (WPML Common Elements, ``wpml:waypointTurnParam``)
TURN_MODES = ("coordinateTurn", "toPointAndStopWithDiscontinuityCurvature",
              "toPointAndStopWithContinuityCurvature", "toPointAndPassWithContinuityCurvature")
STOP, PASS = TURN_MODES[1], TURN_MODES[3]


def _turns(doc) -> tuple[np.ndarray, np.ndarray, list[str], np.ndarray]:
    """(turn mode, damping distance [m], useStraightLine, local x y z [m]) per Placemark of one
    document read back."""
    from eaoa.geo import LocalProjection

    pms = doc.findall(".//k:Placemark", NS)
    mode = np.array([pm.findtext("wpml:waypointTurnParam/wpml:waypointTurnMode", namespaces=NS)
                     for pm in pms])
    damp = np.array([float(pm.findtext("wpml:waypointTurnParam/wpml:waypointTurnDampingDist",
                                       namespaces=NS)) for pm in pms])
    straight = [pm.findtext("wpml:useStraightLine", namespaces=NS) for pm in pms]
    ll = np.array([[float(v) for v in pm.findtext("k:Point/k:coordinates", namespaces=NS)
                    .split(",")] for pm in pms])
    h = np.array([float(pm.findtext("wpml:executeHeight", namespaces=NS)
                        or pm.findtext("wpml:height", namespaces=NS)) for pm in pms])
    proj = LocalProjection(HOME_LAT, HOME_LON)
    x, y = proj.to_local(ll[:, 0], ll[:, 1])
    return mode, damp, straight, np.column_stack([x, y, h])


HOME_LAT, HOME_LON = make_scenario().projection_origin.lat, make_scenario().projection_origin.lon


def _angles(pts) -> np.ndarray:
    u = np.diff(pts, axis=0)
    u /= np.linalg.norm(u, axis=1)[:, None]
    return np.degrees(np.arccos(np.clip(np.einsum("ij,ij->i", u[:-1], u[1:]), -1, 1)))


@pytest.mark.parametrize(("drone", "through"), [("m3e", PASS), ("m30t", PASS),
                                                ("m350", "coordinateTurn")])
def test_turns_fly_through_the_straight_runs(tmp_path, drone, through):
    """The boustrophedon's right-angle turns and the detours' bends are flown through (DJI
    Pilot 2's "turns before waypoint, flies through", or the M300/M350's coordinated turn),
    turning at most the safe corner radius before the point; the ends stop. Before, every
    waypoint was stop-and-turn."""
    from eaoa.flight.clearance import DEFAULT_CORNER_RADIUS_M

    ours = _export(tmp_path, drone=drone)
    for name, doc in ours.items():
        mode, damp, straight, pts = _turns(doc)
        assert set(mode) <= set(TURN_MODES), name
        stop = mode == STOP
        assert stop[0] and stop[-1]
        assert set(mode[~stop]) == {through}
        assert (~stop).sum() >= 0.8 * (len(mode) - 2), name  # most corners flown through
        assert (damp[stop] == 0).all() and (damp[~stop] > 0).all()
        assert damp.max() <= DEFAULT_CORNER_RADIUS_M
        # DJI: "the wayline segment between two waypoints should be greater than the sum of
        # the turn intercepts of two waypoints"
        legs = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        assert (damp[:-1] + damp[1:] < legs).all()
        assert set(straight) == {"1"}  # DJI: pass + useStraightLine 1 = flies through


def test_sharp_turns_and_holds_stop(tmp_path):
    """A turn sharper than a right angle is taken stopped; a gentle one flown through; with a
    hold everywhere every waypoint stops."""
    pts = np.array([[-40, -40], [0, -40], [-30, -30], [-30, 10], [-10, 30], [-10, 50]], float)
    path = Path(np.column_stack([pts, np.full(len(pts), 10.5)]),
                np.zeros(len(pts) - 1, dtype=np.int8))
    out = tmp_path / "t.kmz"
    export_mission(path, make_scenario(), "dji-wpml", out)
    mode, damp, _, got = _turns(_docs(out)["wpmz/waylines.wpml"])
    angle = _angles(got)
    assert angle[0] > 150 and (angle[1:] < 90).all()  # the test's own geometry
    assert list(mode) == [STOP, STOP, PASS, PASS, PASS, STOP]
    export_mission(path, make_scenario(), "dji-wpml", out, options=MissionOptions(hover_s=1))
    mode, damp, _, _ = _turns(_docs(out)["wpmz/waylines.wpml"])
    assert set(mode) == {STOP} and (damp == 0).all()


@pytest.mark.skipif(_shared_formats() is None, reason="../shared/data/formats not present")
def test_enums_written_are_the_references(tmp_path):
    """Every turn and height mode we write is in the row of DJI's WPML reference that defines
    it, and ``realTimeFollowSurface`` — which the reference applies to mapping templates only —
    is never a ``waypoint`` template's height mode."""
    ref = {p.name: p.read_text() for p in _shared_formats().glob("spec-*.md")}

    def row(doc: str, element: str) -> str:
        return next(ln for ln in ref[doc].splitlines() if ln.startswith(f"| wpml:{element} "))

    turn_row = row("spec-40.common-element.md", "waypointTurnMode")
    for m in TURN_MODES:
        assert f"`{m}`" in turn_row
    height_row = row("spec-20.template-kml.md", "heightMode")
    assert re.search(r"realTimeFollowSurface:[^<]*\(Only applies for mapping\)", height_row)
    for drone in ("m3e", "m350"):
        for doc in _export(tmp_path, drone=drone).values():
            mode, *_ = _turns(doc)
            assert set(mode) <= set(TURN_MODES)
    tpl = _export(tmp_path)["wpmz/template.kml"]
    assert tpl.findtext(".//wpml:templateType", namespaces=NS) == "waypoint"
    assert tpl.findtext(".//wpml:heightMode", namespaces=NS) in re.findall(r"`(\w+)`",
                                                                           height_row)


def test_cli_camera_names_the_payload_and_payload_is_its_former_name(tmp_path, capsys):
    """``--camera`` picks the DJI payload enum; ``--payload`` (its former name, kilograms
    everywhere else) still works with a warning, and both at once are refused, nothing written."""
    from eaoa.cli.main import main

    def run(*extra):
        out = tmp_path / f"m{len(list(tmp_path.iterdir()))}.kmz"
        with pytest.raises(SystemExit) as ex:
            main(["export", "paper-2", "-f", "dji-wpml", "--drone", "m350", *extra,
                  "-o", str(out), "-q"])
        return ex.value.code, capsys.readouterr().err, out

    def payload_enum(kmz):
        mc = _docs(kmz)["wpmz/template.kml"].find(".//wpml:missionConfig", namespaces=NS)
        return mc.findtext("wpml:payloadInfo/wpml:payloadEnumValue", namespaces=NS)

    code, err, out = run("--camera", "h30t")
    assert code == 0, err
    assert payload_enum(out) == str(PAYLOADS["h30t"]) != str(PAYLOADS[DRONES["m350"].payloads[0]])
    assert "warning" not in err
    code, err, former = run("--payload", "h30t")
    assert code == 0, err
    assert payload_enum(former) == str(PAYLOADS["h30t"])
    assert "--payload is now --camera" in err
    n = len(list(tmp_path.iterdir()))
    code, err, both = run("--payload", "h30t", "--camera", "h20")
    assert code == 2 and "former name of --camera" in err and err.count("\n") == 1, err
    assert not both.exists() and len(list(tmp_path.iterdir())) == n
