"""Huge polygons (SPEC §14, docs/hostile-input.md): a boundary traced from a raster (10^5
vertices and more; 5·10^4 here) is simplified far below the cell for planning and the warning
says so; a polygon over `MAX_POLYGON_VERTICES` is refused with one line before it is built."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import yaml

from eaoa.cli.main import main
from eaoa.scenario import polygons
from eaoa.scenario.load import load_scenario
from eaoa.scenario.polygons import SIMPLIFY_ABOVE, simplified

LON0, LAT0 = 10.4613, 43.7160


def _traced_ring(n: int, radius_m: float = 60.0, seed: int = 1) -> list[list[float]]:
    """A star-shaped ring of ``n`` vertices (so always simple) with a 3 cm jitter, as a raster
    trace gives, in lon/lat round (LON0, LAT0)."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = radius_m * (1 + 0.15 * np.cos(3 * t)) + rng.uniform(-0.03, 0.03, n)
    dlat = r * np.sin(t) / 111_320.0
    dlon = r * np.cos(t) / (111_320.0 * math.cos(math.radians(LAT0)))
    ring = np.column_stack([LON0 + dlon, LAT0 + dlat]).tolist()
    return [*ring, ring[0]]


def _scenario(tmp_path, n: int):
    gj = {"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
          "geometry": {"type": "Polygon", "coordinates": [_traced_ring(n)]}}]}
    (tmp_path / "traced.geojson").write_text(json.dumps(gj), encoding="utf-8")
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump({"area": {"file": "traced.geojson"},
                                 "uav": {"altitude": 10, "max_altitude": 30}}), encoding="utf-8")
    return p


def test_a_traced_boundary_is_simplified_far_below_the_cell_and_says_so(tmp_path):
    n = 50_000
    sc = load_scenario(_scenario(tmp_path, n))
    kept = len(sc.area.exterior.coords) - 1
    assert kept < SIMPLIFY_ABOVE  # few enough to plan in seconds, not a minute
    note = [w for w in sc.warnings if "simplified" in w]
    assert len(note) == 1 and f"{n:,} vertices simplified to {kept:,}" in note[0], sc.warnings
    assert sc.area.is_valid


def test_the_simplified_polygon_is_within_the_tolerance_of_the_traced_one():
    from shapely.geometry import Polygon

    ring = np.asarray(_traced_ring(50_000))[:-1]
    xy = (ring - [LON0, LAT0]) * [111_320.0 * math.cos(math.radians(LAT0)), 111_320.0]
    traced = Polygon(xy)
    warned: list[str] = []
    ctx = type("Ctx", (), {"warn": lambda self, msg: warned.append(msg)})()
    simple = simplified(ctx, "area", traced, 0.08)
    assert len(simple.exterior.coords) < 2_000 and len(warned) == 1
    assert simple.is_valid and traced.hausdorff_distance(simple) <= 0.08 + 1e-9
    assert abs(simple.area - traced.area) <= 0.08 * traced.length


def test_a_small_polygon_is_left_as_it_is(tmp_path):
    sc = load_scenario(_scenario(tmp_path, 400))
    assert len(sc.area.exterior.coords) - 1 == 400
    assert not [w for w in sc.warnings if "simplified" in w]


def test_a_polygon_over_the_limit_is_one_line_exit_2(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(polygons, "MAX_POLYGON_VERTICES", 5_000)  # the real limit is 1 M: same path
    p = _scenario(tmp_path, 6_000)
    with pytest.raises(SystemExit) as ex:
        main(["plan", str(p), "--out", str(tmp_path / "out"), "-m", "basic"])
    err = capsys.readouterr().err
    assert ex.value.code == 2
    assert len(err.strip().splitlines()) == 1 and "6,000 vertices, over the limit of 5,000" in err
    assert not (tmp_path / "out").exists()
