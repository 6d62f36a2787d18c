"""The scene generator: reproducible by seed, valid scenarios, obstacles where they matter."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapely.geometry import Point, Polygon

from eaoa.batch.generate import (
    HOME_ROOM,
    GenerateOptions,
    ObstacleMix,
    generate_scene,
    load_field,
)
from eaoa.pipeline import compare
from eaoa.scenario.load import parse_scenario

FIELDS = {name: load_field(name) for name in ("demo", "paper-1", "paper-2")}


def _load(doc):
    return parse_scenario(doc, Path("generated.yaml"))


def test_same_field_and_seed_give_the_same_document():
    a = generate_scene(FIELDS["paper-2"], 123)
    b = generate_scene(FIELDS["paper-2"], 123)
    assert a == b
    assert a != generate_scene(FIELDS["paper-2"], 124)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(name=st.sampled_from(sorted(FIELDS)), seed=st.integers(0, 2**32 - 1))
def test_every_scene_is_a_valid_scenario_on_a_scaled_copy_of_its_field(name, seed):
    fld = FIELDS[name]
    opt = GenerateOptions()
    doc = generate_scene(fld, seed, opt)
    sc = _load(doc)
    # the field's shape is kept: area scaled by s² with s within the drawn range
    ratio = sc.area.area / fld.polygon.area
    assert opt.scale[0] ** 2 - 1e-3 <= ratio <= opt.scale[1] ** 2 + 1e-3
    assert len(sc.obstacles) <= opt.obstacles.count[1]
    for zone in sc.no_fly_zones:
        assert sc.area.buffer(1e-6).contains(zone)
    H, ceiling = sc.uav.altitude, sc.uav.max_altitude
    assert opt.altitude[0] <= H <= opt.altitude[1]
    assert opt.ceiling_above[0] - 1e-3 <= ceiling - H <= opt.ceiling_above[1] + 1e-3
    # geographic fields keep their place on Earth, so the scene exports like any scenario
    assert (sc.projection_origin is None) == (fld.origin is None)
    if fld.origin is not None:  # home (local (0, 0)) is left a vertical take-off
        column = np.array([[0.0, 0.0, 0.0]]), np.array([[0.0, 0.0, H]])
        for ob in sc.obstacles:  # oracle: each solid's own exact distance to the column
            assert float(ob.segment_distance(*column)[0]) >= sc.uav.clearance + HOME_ROOM
        assert not any(z.intersects(Point(0, 0).buffer(sc.uav.clearance)) for z in sc.no_fly_zones)


def test_home_inside_an_obstacle_loses_only_that_obstacle():
    fld = FIELDS["paper-2"]
    seed = next((s for s in range(400) if _home_crowded(fld, s)), None)
    assert seed is not None, "some seeds draw an obstacle over home"
    doc = generate_scene(fld, seed)
    assert _load(doc).obstacles  # the others stay
    plan = compare(_load(doc), ["eaoa"]).outcomes["eaoa"]
    assert plan.flight is not None  # the whole flight takes off at home


def _home_crowded(fld, seed) -> bool:
    """Whether the seed's raw draw (before home is kept free) puts an obstacle over home."""
    import eaoa.batch.generate as gen

    keep = gen._keep_home_free
    try:
        gen._keep_home_free = lambda doc: None
        raw = generate_scene(fld, seed)
    finally:
        gen._keep_home_free = keep
    sc = _load(raw)
    col = np.array([[0.0, 0.0, 0.0]]), np.array([[0.0, 0.0, sc.uav.altitude]])
    return any(float(ob.segment_distance(*col)[0]) < sc.uav.clearance + HOME_ROOM
               for ob in sc.obstacles)


def test_obstacles_cover_every_kind_and_height_class():
    docs = [generate_scene(FIELDS["demo"], s) for s in range(30)]
    kinds = {o["type"] for d in docs for o in d["obstacles"]}
    assert kinds == {"box", "cylinder", "tree", "palm", "plate"}
    tops = np.array([[o["top"], d["uav"]["altitude"], d["uav"]["max_altitude"]]
                     for d in docs for o in d["obstacles"]])
    top, H, ceiling = tops.T
    assert (top < H - 1.5).any() and (abs(top - H) < 1.5).any()
    assert ((top > H + 2.5) & (top < ceiling)).any() and (top > ceiling).any()


def test_a_mix_of_one_kind_and_a_fixed_count():
    mix = ObstacleMix(count=(4, 4), kinds={"palm": 1.0})
    doc = generate_scene(FIELDS["paper-1"], 5, GenerateOptions(obstacles=mix))
    assert [o["type"] for o in doc["obstacles"]] == ["palm"] * 4


def test_edge_obstacles_stand_on_the_field_boundary():
    mix = ObstacleMix(count=(6, 6), places={"edge": 1.0})
    doc = generate_scene(FIELDS["demo"], 9, GenerateOptions(obstacles=mix, rotate=False,
                                                             scale=(1.0, 1.0)))
    area = Polygon(doc["area"]["polygon"])
    for o in doc["obstacles"]:
        assert area.exterior.distance(Point(o["x"], o["y"])) < 0.01


def test_a_polygon_file_is_a_field(tmp_path):
    src = Path(__file__).resolve().parents[2] / "src/eaoa/scenario/builtin/data/real_flight_area.waypoints"
    fld = load_field(src)
    assert fld.origin is not None and 15_000 < fld.polygon.area < 40_000
    assert _load(generate_scene(fld, 1)).area.is_valid


def test_a_missing_field_file_is_one_clear_error():
    from eaoa.errors import UserInputError

    with pytest.raises(UserInputError, match="no such field file"):
        load_field("nowhere/field.geojson")
