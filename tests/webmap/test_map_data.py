"""The map page's JSON: what is drawn where, checked against the scenario and the plan."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.geo import LocalProjection
from eaoa.path import SegmentKind
from eaoa.webmap import map_data
from eaoa.webmap.data import DRAW_TOLERANCE_M, _Projector


def _to_local(scenario, latlng):
    o = scenario.projection_origin
    p = np.asarray(latlng, dtype=float)
    x, y = LocalProjection(o.lat, o.lon).to_local(p[:, 1], p[:, 0])
    return np.column_stack([x, y])


def _ring_area(ring_xy) -> float:
    x, y = np.asarray(ring_xy, dtype=float).T
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def _detour_runs_naive(kinds) -> list[tuple[int, int]]:
    """(first, last) point index of each run of DETOUR segments, by a plain loop."""
    out, start = [], None
    for i, k in enumerate([*list(kinds), -1]):
        if k == SegmentKind.DETOUR and start is None:
            start = i
        elif k != SegmentKind.DETOUR and start is not None:
            out.append((start, i))
            start = None
    return out


def test_geographic_area_and_home_round_trip(geo_plan):
    sc = geo_plan.scenario
    doc = map_data(geo_plan)
    assert doc["crs"] == "geographic"
    assert doc["origin"] == {"lat": sc.projection_origin.lat, "lon": sc.projection_origin.lon}
    outer = doc["area"][0][0]
    back = _to_local(sc, outer)
    want = np.asarray(sc.area.exterior.coords)[:-1]
    assert back.shape == want.shape
    assert np.abs(back - want).max() < 0.02  # 1e-7 deg rounding: about 1 cm
    # home is given in the scenario as lat/lon: the page puts it there
    assert doc["home"] == pytest.approx([sc.home.lat, sc.home.lon], abs=2e-7)
    (s, w), (n, e) = doc["bounds"]
    pts = np.asarray(outer)
    assert s <= pts[:, 0].min() and pts[:, 0].max() <= n
    assert w <= pts[:, 1].min() and pts[:, 1].max() <= e


def test_local_metres_are_y_x(local_plan):
    sc = local_plan.scenario
    doc = map_data(local_plan)
    assert doc["crs"] == "local-metres" and doc["origin"] is None
    ring = np.asarray(doc["area"][0][0])
    np.testing.assert_allclose(ring[:, ::-1], np.asarray(sc.area.exterior.coords)[:-1], atol=1e-3)
    assert doc["home"] == pytest.approx([sc.home_xy[1], sc.home_xy[0]], abs=1e-3)
    for m, (name, o) in zip(doc["methods"], local_plan.outcomes.items(), strict=True):
        assert m["name"] == name
        np.testing.assert_allclose(np.asarray(m["path"]), o.result.path.points[:, [1, 0]], atol=1e-3)


def test_zones_and_obstacles_drawn_with_their_footprints(local_plan):
    sc = local_plan.scenario
    doc = map_data(local_plan)
    assert len(doc["zones"]) == len(sc.no_fly_zones)
    for z, poly in zip(doc["zones"], sc.no_fly_zones, strict=True):
        assert _ring_area(z["rings"][0][0]) == pytest.approx(poly.area, rel=1e-6)
    assert [(o["kind"], o["name"]) for o in doc["obstacles"]] == [
        (ob.kind, ob.name) for ob in sc.obstacles
    ]
    for o, ob in zip(doc["obstacles"], sc.obstacles, strict=True):
        fp = ob.footprint()
        drawn = sum(_ring_area(p[0]) - sum(_ring_area(h) for h in p[1:]) for p in o["rings"])
        # drawn simplified to 2 cm, rounded to 1 mm: the area moves by less than that strip
        assert drawn == pytest.approx(fp.area, abs=fp.length * (DRAW_TOLERANCE_M + 1e-3))
        assert drawn > 0.5 * fp.area
        b = ob.bounds()
        assert (o["base_m"], o["top_m"]) == (pytest.approx(b[2], abs=0.01), pytest.approx(b[5], abs=0.01))


def test_detour_pieces_match_the_path_and_the_nearest_detour(geo_plan):
    doc = map_data(geo_plan)
    sc = geo_plan.scenario
    for m, o in zip(doc["methods"], geo_plan.outcomes.values(), strict=True):
        path = o.result.path
        runs = _detour_runs_naive(path.kinds)
        assert len(m["pieces"]) == len(runs)
        at = _to_local(sc, [d["at"] for d in m["detours"]]) if m["detours"] else None
        for piece, (a, b) in zip(m["pieces"], runs, strict=True):
            seg = path.points[a : b + 1]
            np.testing.assert_allclose(_to_local(sc, piece["points"]), seg[:, :2], atol=0.02)
            assert piece["length_m"] == pytest.approx(np.linalg.norm(np.diff(seg, axis=0), axis=1).sum(), abs=1e-3)
            assert piece["top_m"] == pytest.approx(seg[:, 2].max(), abs=1e-3)
            if at is None:
                assert piece["detour"] is None
            else:
                dist = [math.dist(seg[:, :2].mean(axis=0), p) for p in at]
                assert dist[piece["detour"]] == pytest.approx(min(dist), abs=0.05)
                flown = f"{piece['length_m']:.1f} m of detour, highest {piece['top_m']:.1f} m above take-off"
                assert ("Flown", flown) in [tuple(i) for i in m["detours"][piece["detour"]]["items"]]


def test_eaoa_detours_carry_the_decision_numbers(geo_plan, geo_images):
    from eaoa.paper.reproduce import decisions_of

    doc = map_data(geo_plan, geo_images)
    eaoa = doc["methods"][0]
    result = geo_plan.outcomes["eaoa"].result
    assert eaoa["name"] == "eaoa" and len(eaoa["detours"]) == len(result.decisions) > 0
    expected = decisions_of(geo_plan, "eaoa")
    for i, (d, want) in enumerate(zip(eaoa["detours"], expected, strict=True)):
        items = dict(d["items"])
        assert d["image_key"] == f"decision:eaoa:{i}" and d["image_key"] in geo_images
        assert items["Shape"] == want["shape"]
        assert want["obstacle"] in items["Obstacle"]
        assert items["Offset |S − M|"] == f"{want['offset_m']:.2f} m"
        if want["leg_m"] is not None:
            assert items["Leg A → S"] == f"{want['leg_m']:.3f} m"
        cells = result.runs[i].cells
        assert items["Blocked cells"] == ", ".join(f"({r}, {c})" for r, c in cells)
        # the marker is at the centre of the blocked cells
        grid = geo_plan.coverage.grid
        centre = grid.centres(*np.asarray(cells).T).mean(axis=0)
        assert np.abs(_to_local(geo_plan.scenario, [d["at"]])[0] - centre).max() < 0.02


def test_methods_without_decisions_have_no_heatmap(geo_plan, geo_images):
    doc = map_data(geo_plan, geo_images)
    basic = doc["methods"][1]
    runs = geo_plan.outcomes["basic"].result.runs
    assert basic["name"] == "basic" and len(basic["detours"]) == len(runs)
    assert all(d["image_key"] is None and not d["decision"] for d in basic["detours"])
    assert all(d["decision"] for d in doc["methods"][0]["detours"])


def test_metrics_are_the_summary_with_coverage_in_percent(geo_plan):
    doc = map_data(geo_plan)
    for m, o in zip(doc["methods"], geo_plan.outcomes.values(), strict=True):
        s = o.summary()
        assert m["metrics"]["length_m"] == pytest.approx(s["length_m"])
        assert m["metrics"]["energy_kj"] == pytest.approx(s["energy_kj"])
        assert m["metrics"]["coverage"] == pytest.approx(100.0 * s["coverage"])
        assert m["metrics"]["uncovered_cells"] == s["uncovered_cells"]
    assert doc["methods"][0]["colour"] != doc["methods"][1]["colour"]


class _Sc:
    def __init__(self, lat, lon):
        self.projection_origin = type("O", (), {"lat": lat, "lon": lon})()


@settings(max_examples=15, deadline=None)
@given(
    st.floats(-80, 80), st.floats(-179, 179),
    st.lists(st.tuples(st.floats(-5000, 5000), st.floats(-5000, 5000)), min_size=1, max_size=8),
)
def test_projection_round_trip_within_two_centimetres(lat0, lon0, xy):
    project = _Projector(_Sc(lat0, lon0))
    latlng = np.asarray(project(np.asarray(xy)))
    x, y = LocalProjection(lat0, lon0).to_local(latlng[:, 1], latlng[:, 0])
    assert np.hypot(x - np.asarray(xy)[:, 0], y - np.asarray(xy)[:, 1]).max() < 0.02


@pytest.fixture(scope="module")
def away_plan(tmp_path_factory):
    """The demo field moved 40 m east and 30 m north of its home: home outside the area."""
    from importlib import resources

    import yaml

    from eaoa.pipeline import compare
    from eaoa.scenario.load import parse_scenario

    src = resources.files("eaoa.scenario.builtin").joinpath("demo.yaml")
    doc = yaml.safe_load(src.read_text(encoding="utf-8"))
    doc["area"] = {"polygon": [[x + 40, y + 30] for x, y in doc["area"]["polygon"]]}
    doc.pop("obstacles")
    doc.pop("no_fly_zones")
    doc["name"] = "demo-away"
    target = tmp_path_factory.mktemp("away") / "demo-away.yaml"
    target.write_text(yaml.safe_dump(doc), encoding="utf-8")
    return compare(parse_scenario(doc, target), ["basic"])


def test_home_outside_the_area_is_in_the_bounds_fitted(away_plan):
    sc = away_plan.scenario
    doc = map_data(away_plan)
    lat, lon = doc["home"]
    assert (lat, lon) == (pytest.approx(sc.home.lat, abs=2e-7), pytest.approx(sc.home.lon, abs=2e-7))
    (s, w), (n, e) = doc["bounds"]
    assert s <= lat <= n and w <= lon <= e  # the page fits home in view, not only the area
    for m in doc["methods"]:
        p = np.asarray(m["path"])
        assert (s <= p[:, 0]).all() and (p[:, 0] <= n).all()
        assert (w <= p[:, 1]).all() and (p[:, 1] <= e).all()


def test_page_lists_home_not_the_centre_as_origin(away_plan, tmp_path):
    import lxml.html

    from eaoa.webmap import write_map_page

    page = write_map_page(away_plan, tmp_path)
    html = lxml.html.fromstring(page.read_text(encoding="utf-8"))
    terms = [dt.text_content() for dt in html.xpath('//dl[@class="kv"]/dt')]
    assert "Home (take-off)" in terms and not any(t.startswith("Origin") for t in terms)
    (dd,) = html.xpath('//dl[@class="kv"]/dt[.="Home (take-off)"]/following-sibling::dd[1]')
    h = away_plan.scenario.home
    assert f"{h.lat:.7f}° N" in dd.text_content() and f"{h.lon:.7f}° E" in dd.text_content()
    assert "7.2 m above mean sea level" in dd.text_content()


def test_lon_lat_area_lists_home_and_the_frame_centre(tmp_path):
    from eaoa.webmap.page import _scenario_items

    class Comparison:  # what _scenario_items reads
        coverage = None

    from shapely.geometry import Polygon

    from eaoa.scenario.types import Origin, Scenario

    Comparison.scenario = Scenario(
        name="ll", area=Polygon([(0, 0), (10, 0), (10, 10), (0, 10)]),
        projection_origin=Origin(lat=-33.5, lon=-70.6), home=Origin(lat=-33.5001, lon=-70.6002, alt=500),
        home_xy=(-18.6, -11.1))
    items = dict(_scenario_items(Comparison))
    assert items["Home (take-off)"].startswith("33.5001000° S, 70.6002000° W, 500 m")
    assert items["Local (0, 0)"].startswith("33.5000000° S, 70.6000000° W")
