"""The GIF of a flown track (SPEC §19 ``eaoa sim --out``), read back by Pillow: frame count and
size, the UAV marker moving along the track, replans appearing, bounded frames."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image, ImageSequence
from shapely.geometry import Polygon

from eaoa.scenario.types import Origin, Scenario
from eaoa.scene.solids import Box, Cylinder
from eaoa.viz.animation import (
    MAX_FRAMES,
    REPLAN_COLOR,
    TRAIL_COLOR,
    UAV_COLOR,
    frame_times,
    render_animation,
)

SIZE = (320, 240)


def _field() -> Scenario:
    return Scenario(
        name="one-building",
        area=Polygon([(0, 0), (60, 0), (60, 40), (0, 40)]),
        obstacles=(Box(footprint_xy=((20, 10), (35, 10), (35, 30), (20, 30)), base=0, top=10),),
        no_fly_zones=(Polygon([(45, 30), (55, 30), (55, 38), (45, 38)]),),
        home=Origin(lat=43.7, lon=10.4, alt=5.0),
        home_xy=(2.0, 2.0),
    )


def _flight(n: int) -> tuple[np.ndarray, np.ndarray]:
    """West to east along y = 5 (below the building), then north: n samples."""
    t = np.linspace(0.0, 30.0, n)
    x = np.interp(t, [0, 20, 30], [2, 58, 58])
    y = np.interp(t, [0, 20, 30], [5, 5, 35])
    return t, np.column_stack([x, y, np.full(n, 15.0)])


def _frames(path) -> list[np.ndarray]:
    with Image.open(path) as im:
        assert im.format == "GIF"
        return [np.asarray(f.convert("RGB")) for f in ImageSequence.Iterator(im)]


def _centre(frame: np.ndarray, color: str) -> np.ndarray | None:
    """(column, row) centre of the pixels of ``color`` (after the palette: within a few
    levels), None when there is none."""
    rgb = np.array([int(color[i:i + 2], 16) for i in (1, 3, 5)])
    rows, cols = np.nonzero(np.abs(frame.astype(int) - rgb).sum(axis=2) < 24)
    return np.array([cols.mean(), rows.mean()]) if len(rows) else None


@pytest.fixture(scope="module")
def gif(tmp_path_factory):
    t, xyz = _flight(121)
    out = tmp_path_factory.mktemp("anim") / "flight.gif"
    render_animation(_field(), t, xyz, out, replan_t_s=[10.0], max_frames=24, size_px=SIZE,
                     dpi=60, planned_xy=xyz[:, :2],
                     unknown=[Cylinder(x=40.0, y=5.0, radius=1.5, base=0.0, top=20.0)],
                     moving=[np.array([[0.0, 10.0, 36.0], [30.0, 50.0, 36.0]])])
    return out, t, xyz


def test_frame_count_and_size(gif):
    out, _, _ = gif
    frames = _frames(out)
    assert len(frames) == 24
    assert all(f.shape == (SIZE[1], SIZE[0], 3) for f in frames)
    with Image.open(out) as im:
        assert im.size == SIZE and im.info.get("loop") == 0


def test_the_uav_follows_the_track(gif):
    out, t, xyz = gif
    frames = _frames(out)
    ft = frame_times(t, len(frames))
    c = np.array([_centre(f, UAV_COLOR) for f in frames])
    fx, fy = np.interp(ft, t, xyz[:, 0]), np.interp(ft, t, xyz[:, 1])
    east, north = ft <= 19.0, ft >= 21.0
    # pixel column linear in x along the east leg, row linear in y (reversed) on the north leg
    assert np.corrcoef(fx[east], c[east, 0])[0, 1] > 0.999
    assert np.ptp(c[east, 1]) <= 1.0
    assert np.corrcoef(fy[north], c[north, 1])[0, 1] < -0.999
    assert np.ptp(c[north, 0]) <= 1.0
    # one scale on both axes (equal aspect): metres per pixel alike
    sx = np.ptp(c[east, 0]) / np.ptp(fx[east])
    sy = np.ptp(c[north, 1]) / np.ptp(fy[north])
    assert abs(sx - sy) < 0.05 * sx


def _mask(frame: np.ndarray, color: str) -> np.ndarray:
    rgb = np.array([int(color[i:i + 2], 16) for i in (1, 3, 5)])
    return np.abs(frame.astype(int) - rgb).sum(axis=2) < 24


def test_replan_mark_appears_where_the_uav_was(gif):
    out, t, _ = gif
    frames = _frames(out)
    ft = frame_times(t, len(frames))
    pink = np.array([_mask(f, REPLAN_COLOR) for f in frames])  # the legend's entry is there too
    before, after = ft < 10.0, ft >= 10.0
    assert (pink[before] == pink[0]).all()
    assert (pink[after].sum(axis=(1, 2)) > pink[0].sum() + 5).all()  # the UAV covers it at first
    new = pink[-1] & ~pink[0]  # the × itself, the UAV gone on
    assert new.sum() > 10
    rows, cols = np.nonzero(new)
    uav = np.array([_centre(f, UAV_COLOR) for f in frames])
    uav_then = [np.interp(10.0, ft, uav[:, 0]), np.interp(10.0, ft, uav[:, 1])]  # east leg
    assert np.abs(np.array([cols.mean(), rows.mean()]) - uav_then).max() < 2.0  # [pixel]


def test_trail_grows(gif):
    out, _, _ = gif
    n = [int(_mask(f, TRAIL_COLOR).sum()) for f in _frames(out)]
    assert np.all(np.diff(n) >= 0) and n[-1] > n[0]


def test_frames_are_bounded_whatever_the_length(tmp_path):
    t, xyz = _flight(5000)
    out = render_animation(_field(), t, xyz, tmp_path / "long.gif", size_px=(96, 72), dpi=24)
    with Image.open(out) as im:
        assert im.n_frames == MAX_FRAMES


def test_short_track_has_one_frame_per_sample(tmp_path):
    t, xyz = _flight(7)
    out = render_animation(_field(), t, xyz, tmp_path / "short.gif", size_px=(96, 72), dpi=24)
    with Image.open(out) as im:
        assert im.n_frames == 7


@pytest.mark.parametrize("bad", [np.zeros((3, 1)), np.full((4, 3), np.nan)])
def test_bad_track_is_refused(tmp_path, bad):
    with pytest.raises(ValueError, match="xyz"):
        render_animation(_field(), np.arange(len(bad), dtype=float), bad, tmp_path / "x.gif")
    assert not (tmp_path / "x.gif").exists()
