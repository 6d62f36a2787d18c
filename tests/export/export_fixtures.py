"""Builders of the export tests: a hand-built scenario near Pisa and a 3-D path over it."""

from __future__ import annotations

import numpy as np
from shapely.geometry import Polygon

from eaoa.path import Path, SegmentKind
from eaoa.scenario.types import UAV, Origin, Scenario

HOME = Origin(43.7160, 10.4613, 7.2)


def make_scenario(**overrides) -> Scenario:
    """A 100 m x 115 m field with one no-fly zone; origin = home = HOME (local (0, 0))."""
    kw = dict(
        name="pisa-test",
        area=Polygon([(-50, -57.5), (50, -57.5), (50, 57.5), (-50, 57.5)]),
        no_fly_zones=(Polygon([(10, 5), (25, 5), (25, 20), (10, 20)]),),
        uav=UAV(altitude=10.5, speed=8.0),
        projection_origin=HOME,
        home=HOME,
        home_xy=(0.0, 0.0),
    )
    kw.update(overrides)
    return Scenario(**kw)


def make_path() -> Path:
    """30 vertices: a boustrophedon of 5 columns x 6 rows at 10.5 m, with a climb over an
    obstacle (14.2 m) and a sideways detour, so that heights and directions all vary."""
    xs = np.linspace(-41.667, 41.667, 5)
    ys = np.linspace(-51.75, 51.75, 6)
    pts = []
    for c, x in enumerate(xs):
        col = ys if c % 2 == 0 else ys[::-1]
        pts += [[x, y, 10.5] for y in col]
    pts = np.array(pts, dtype=float)
    pts[8, 2] = 14.2  # climb over a signboard
    pts[9, 2] = 13.1
    pts[20, 0] += 6.2  # sideways detour around a building
    pts[21, :2] += [3.0, -1.5]
    kinds = np.full(len(pts) - 1, int(SegmentKind.SWEEP), dtype=np.int8)
    kinds[[7, 8, 9, 19, 20, 21]] = int(SegmentKind.DETOUR)
    return Path(pts, kinds)
