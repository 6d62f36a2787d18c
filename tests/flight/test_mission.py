"""Mission readers: WPL 110 with comma decimals, QGC .plan, planned paths."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.errors import UserInputError
from eaoa.flight.mission import (
    DO_CHANGE_SPEED,
    NAV_RTL,
    NAV_TAKEOFF,
    NAV_WAYPOINT,
    lonlat_to_local,
    mission_from_path,
    read_mission,
)

from .flight_data import CMU, WPL_COMMA


def test_wpl_with_comma_decimals(tmp_path):
    p = tmp_path / "m.txt"
    p.write_text(WPL_COMMA)
    m = read_mission(p)
    cmds = [i.command for i in m.items]
    assert cmds == [NAV_TAKEOFF, DO_CHANGE_SPEED, NAV_WAYPOINT, NAV_WAYPOINT, DO_CHANGE_SPEED,
                    NAV_WAYPOINT, NAV_RTL]
    assert m.items[1].p2 == pytest.approx(5.180342)
    assert m.home_lat == pytest.approx(43.71595) and m.home_lon == pytest.approx(10.4613)
    wp = m.waypoints
    # 10.46293 − 10.46164 deg of longitude at 43.7157° N ≈ 103.7 m
    assert math.hypot(wp[2].x - wp[1].x, wp[2].y - wp[1].y) == pytest.approx(103.7, abs=0.3)
    assert all(w.z == 10 for w in wp)


def test_home_item_and_global_frame(tmp_path):
    text = ("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t40.0\t-79.0\t300.0\t1\n"
            "1\t0\t0\t16\t2\t3\t0\t0\t40.001\t-79.0\t325.0\t1\n")
    p = tmp_path / "g.waypoints"
    p.write_text(text)
    m = read_mission(p)
    (w,) = m.waypoints
    assert w.z == pytest.approx(25.0)  # MSL 325 − home 300
    assert w.y == pytest.approx(111.2, abs=0.2) and abs(w.x) < 1e-6
    assert (w.p1, w.p2) == (2.0, 3.0)


def test_unknown_items_warn_and_are_skipped(tmp_path):
    text = WPL_COMMA.replace("7\t0\t3\t20", "7\t0\t3\t206")  # DO_SET_CAM_TRIGG_DIST
    p = tmp_path / "m.txt"
    p.write_text(text)
    m = read_mission(p)
    assert any("command 206" in w for w in m.warnings)
    assert all(i.command != 206 for i in m.items)


def test_mission_without_waypoints(tmp_path):
    p = tmp_path / "m.txt"
    p.write_text("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t40\t-79\t0\t1\n1\t0\t3\t22\t0\t0\t0\t0\t0\t0\t10\t1\n")
    with pytest.raises(UserInputError, match="no waypoints"):
        read_mission(p)


def test_not_a_mission(tmp_path):
    p = tmp_path / "m.txt"
    p.write_text("hello\n")
    with pytest.raises(UserInputError, match="QGC WPL"):
        read_mission(p)


def test_qgc_plan_with_survey_items(tmp_path):
    plan = {"fileType": "Plan", "mission": {
        "plannedHomePosition": [40.0, -79.0, 300],
        "items": [
            {"type": "SimpleItem", "command": 22, "frame": 3, "params": [0, 0, 0, None, 0, 0, 15]},
            {"type": "ComplexItem", "complexItemType": "survey", "TransectStyleComplexItem": {"Items": [
                {"type": "SimpleItem", "command": 16, "frame": 3, "params": [0, 0, 0, None, 40.0005, -79.0, 15]},
                {"type": "SimpleItem", "command": 16, "frame": 3, "params": [1, 0, 0, None, 40.0005, -79.001, 15]},
            ]}},
            {"type": "SimpleItem", "command": 20, "frame": 2, "params": [0, 0, 0, 0, 0, 0, 0]},
        ]}}
    p = tmp_path / "m.plan"
    p.write_text(json.dumps(plan))
    m = read_mission(p)
    assert [i.command for i in m.items] == [22, 16, 16, 20]
    assert m.waypoints[1].p1 == 1.0
    assert m.waypoints[0].y == pytest.approx(55.6, abs=0.1)


def test_cmu_mission_file():
    m = read_mission(CMU / "missions" / "12.waypoints")
    assert [i.command for i in m.items] == [22, 178, 16, 16, 16, 21]
    assert m.items[1].p2 == 10.0
    assert (m.waypoints[-1].x, m.waypoints[-1].y) == pytest.approx((0.0, 0.0), abs=1e-6)


def test_mission_from_path_adds_takeoff_and_rtl():
    pts = np.array([[10.0, 0, 12], [50, 0, 12], [50, 20, 12]])
    m = mission_from_path(pts, home=(5.0, -5.0), speed=6.0)
    assert [i.command for i in m.items] == [NAV_TAKEOFF, DO_CHANGE_SPEED, 16, 16, 16, NAV_RTL]
    assert m.items[0].z == 12.0
    assert (m.waypoints[0].x, m.waypoints[0].y) == (5.0, 5.0)  # relative to home
    with pytest.raises(UserInputError, match="no waypoints"):
        mission_from_path(np.zeros((0, 3)))


def test_local_projection_is_metric():
    x, y = lonlat_to_local(45.0, 7.001, 45.0, 7.0)
    assert float(x) == pytest.approx(78.7, abs=0.2) and float(y) == 0.0


def test_malformed_wpl_line_is_named(tmp_path):
    p = tmp_path / "m.txt"
    p.write_text(WPL_COMMA.replace("4\t0\t3\t16\t0\t0\t0\t0\t43,71571\t10,46164\t10\t1",
                                   "4\t0\t3\t16\t0\t0\t0\t0\t43,71571\t10,46164"))
    with pytest.raises(UserInputError, match=r"m.txt:5: a WPL item has 12"):
        read_mission(p)
    p.write_text(WPL_COMMA.replace("\t43,71571\t10,46164\t", "\tnorth\t10,46164\t"))
    with pytest.raises(UserInputError, match="'north' is not a number"):
        read_mission(p)


_FIELD = st.one_of(
    st.integers(-10_000, 10_000).map(str),
    st.floats(-1e6, 1e6, allow_nan=False).map(repr),
    st.floats(-90, 90, allow_nan=False).map(lambda v: f"{v:.8f}"),
    st.floats(-90, 90, allow_nan=False).map(lambda v: f"{v:.5f}".replace(".", ",")),
    st.sampled_from(["nan", "inf", "-inf", "1e400", "", " 3", "3 ", '"3"', "NA", "null", "0x10",
                     "1_0", "north"]),
)


_PLAIN = st.one_of(st.floats(-1e6, 1e6, allow_nan=False).map(repr),
                   st.floats(-90, 90, allow_nan=False).map(lambda v: f"{v:.5f}".replace(".", ",")))
_ROW = st.one_of(
    st.tuples(st.lists(st.integers(0, 500).map(str), min_size=4, max_size=4),
              st.lists(_PLAIN, min_size=8, max_size=8)).map(lambda t: t[0] + t[1]),
    st.lists(_FIELD, min_size=11, max_size=13),
)


@settings(max_examples=150, deadline=None)
@given(rows=st.lists(_ROW, min_size=1, max_size=6),
       sep=st.sampled_from(["\t", " ", "\t\t", "  \t"]), end=st.sampled_from(["\n", "\r\n"]),
       blank=st.booleans(), arrow=st.booleans())
def test_fast_wpl_parse_is_the_line_by_line_one(rows, sep, end, blank, arrow):
    """The one-pass parsers (pyarrow's tab reader, numpy's whitespace parse when pyarrow is
    missing or refuses) read any body either exactly as the line-by-line reader does, or not
    at all (the line-by-line reader then names the bad line)."""
    from eaoa.flight import mission as m

    lines = [sep.join(r) for r in rows]
    if blank:
        lines.insert(1, "")
    body = end.join(lines) + end
    with pytest.MonkeyPatch.context() as mp:
        if not arrow:
            mp.setattr(m, "_tab_table", lambda data: None)
        fast = m._wpl_table_fast(body)
    try:
        slow = m._wpl_rows_slow([ln for ln in body.splitlines() if ln.strip()], "m")
    except UserInputError:
        slow = None
    if fast is not None:
        assert slow is not None
        np.testing.assert_array_equal(fast, slow)
    well_formed = sep == "\t" and all(
        len(r) == 12 and all(_plain_number(v) for v in r) and all(_plain_number(v, int_only=True)
                                                                  for v in r[:4])
        for r in rows)
    if well_formed:
        assert fast is not None, "a well-formed tab-separated body takes the one-pass path"


def test_a_body_of_many_blocks_reads_whole_and_in_order():
    """A body longer than pyarrow's read block (1 MB) comes back in several chunks per
    column: every chunk lands in its rows, as the line-by-line reader has them."""
    from eaoa.flight import mission as m

    k = np.arange(30_000)
    lines = [f"{i}\t0\t3\t16\t{i % 7}\t0\t0\t0\t{43 + i * 1e-6:.8f}\t{10 + i * 2e-6:.8f}\t"
             f"{30 + i % 11}\t1" for i in k]
    body = "\n".join(lines) + "\n"
    assert len(body) > 1 << 20
    fast = m._tab_table(body)
    assert fast is not None
    np.testing.assert_array_equal(fast, m._wpl_rows_slow(lines, "m"))


@pytest.mark.parametrize("sep", ["\t", " "])
@pytest.mark.parametrize("arrow", [True, False])
def test_wpl_items_misaligned_across_lines_are_refused(tmp_path, sep, arrow, monkeypatch):
    """24 numbers on two lines are not two items when one line has 11 and the other 13."""
    from eaoa.flight import mission as m

    if not arrow:
        monkeypatch.setattr(m, "_tab_table", lambda data: None)
    p = tmp_path / "m.waypoints"
    p.write_text("QGC WPL 110\n" + sep.join(["0"] * 11) + "\n" + sep.join(["1"] * 13) + "\n")
    with pytest.raises(UserInputError, match=r"m.waypoints:2: a WPL item has 12 tab-separated "
                                             r"fields, got 11"):
        read_mission(p)


def _plain_number(v: str, int_only: bool = False) -> bool:
    try:
        f = float(v.replace(",", "."))
    except ValueError:
        return False
    return v == v.strip() and not v.startswith('"') and "_" not in v and (
        not int_only or (math.isfinite(f) and f % 1 == 0))
