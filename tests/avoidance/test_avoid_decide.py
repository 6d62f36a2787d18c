"""`decide`: input checks, the not-blocked case, frame growth and the no-solution fallback."""

from __future__ import annotations

import numpy as np
import pytest
from avoid_oracles import grid_frame, heatmap_from_sub, scenes
from hypothesis import given, settings

from eaoa.avoidance import Decision, decide, solution_cell_of
from eaoa.errors import FrameError, UserInputError
from eaoa.frontal.frame import grow_frame, make_frame
from eaoa.frontal.types import Frame, Heatmap

W, L = 0.69, 0.375


def _render_scene(occupied):
    """A renderer: ``occupied(s, z) -> bool`` over s = lateral from the track [m], z = altitude [m],
    supersampled 4×4 per sub-cell (the frame is centred on the track)."""

    def render(frame: Frame) -> Heatmap:
        n = 4
        rows, cols = 2 * frame.rows * n, 2 * frame.cols * n
        s = (np.arange(cols) + 0.5) * frame.width / cols - frame.width / 2
        z = frame.h_max - (np.arange(rows) + 0.5) * frame.height / rows
        occ = occupied(s[None, :], z[:, None]).astype(float)
        sub = occ.reshape(2 * frame.rows, n, 2 * frame.cols, n).mean(axis=(1, 3))
        return heatmap_from_sub(frame, sub)

    return render


def test_free_drone_cell_is_never_blocked():
    f = grid_frame(4, 4, 1.0, 1.0)
    sub = np.ones((8, 8))
    sub[2:4, 4:6] = 0.0  # cell (1, 2) free
    d = decide(heatmap_from_sub(f, sub), 2.3, 2.2)
    assert d.drone_cell == (1, 2) and not d.blocked and d.found
    assert d.position == (2.3, 2.2) and d.offset == (0.0, 0.0) and d.solution_cell == (1, 2)
    doc = d.as_json()
    assert doc["blocked"] is False and doc["offset"] == {"lateral": 0.0, "vertical": 0.0}


@settings(max_examples=150, deadline=None)
@given(scenes())
def test_blocked_iff_drone_cell_nonzero_and_position_always_free(scene):
    hm, lat, alt = scene
    for strategy in ("paper", "optimal"):
        d = decide(hm, lat, alt, strategy=strategy)
        assert d.blocked == bool(hm.values[d.drone_cell] > 0)
        if d.blocked and d.found:
            sr, sc = d.solution_sub
            assert np.all(hm.sub[sr : sr + 2, sc : sc + 2] == 0)
            # The reported position is the window's centre and lies in the reported cell (closed).
            r, c = d.solution_cell
            f = hm.frame
            assert c * f.cell_w - 1e-9 <= d.position[0] <= (c + 1) * f.cell_w + 1e-9
            assert (
                f.h_max - (r + 1) * f.cell_h - 1e-9
                <= d.position[1]
                <= f.h_max - r * f.cell_h + 1e-9
            )
            assert d.solution_cell != d.drone_cell or (sr, sc) == tuple(2 * v for v in d.drone_cell)


def test_solution_cell_of_takes_the_side_of_the_move():
    m = (5, 5)
    assert solution_cell_of((10, 10), m) == (5, 5)
    assert solution_cell_of((9, 10), m) == (4, 5)  # centre on the top edge of M: above
    assert solution_cell_of((11, 10), m) == (6, 5)  # bottom edge: below
    assert solution_cell_of((10, 11), m) == (5, 6)
    assert solution_cell_of((10, 9), m) == (5, 4)


def test_no_zero_cell_without_renderer_is_not_found():
    f = grid_frame(4, 4, 1.0, 1.0)
    d = decide(heatmap_from_sub(f, np.ones((8, 8))), 2.0, 2.0)
    assert d.blocked and not d.found and d.position is None and d.growth == 0
    assert d.as_json()["solution_cell"] is None and d.as_json()["offset"] is None
    assert any("renderer" in n for n in d.notes)


def test_growth_raises_the_frame_until_the_wall_top_is_free():
    # A wall across the whole width up to 16 m; the frame starts at [0, 15] m.
    render = _render_scene(lambda s, z: (z <= 16.0) & (s == s))
    f0 = make_frame(16.56, 0.0, 15.0, W, L)
    d = decide(render(f0), 8.28, 10.5, render=render, max_altitude=30.0)
    assert d.found and d.growth == 1 and d.frame.h_max == pytest.approx(18.75)
    sr, sc = d.solution_sub
    assert np.all(d.heatmap.sub[sr : sr + 2, sc : sc + 2] == 0)
    assert d.position[1] - L / 2 >= 16.0 - 1e-9  # the whole UAV cell is above the wall
    # The drone stays on the track: lateral measured from the grown frame's left edge.
    assert d.drone[0] - d.frame.width / 2 == pytest.approx(8.28 - 16.56 / 2)


def test_growth_widens_the_frame_past_a_wide_building():
    # A building 17.9 m wide (|s| <= 8.95 m), taller than the ceiling: only widening helps.
    render = _render_scene(lambda s, z: (np.abs(s) <= 8.95) & (z == z))
    f0 = make_frame(16.56, 0.0, 15.0, W, L)
    d = decide(render(f0), 8.28, 10.5, render=render, max_altitude=15.0)
    assert d.found and d.growth == 2
    assert d.frame.width == pytest.approx(grow_frame(grow_frame(f0, 15.0), 15.0).width)
    # The whole UAV cell is clear of the building, at the drone's altitude (the nearest).
    assert abs(d.position[0] - d.frame.width / 2) - W / 2 >= 8.95 - 1e-9
    assert abs(d.offset[1]) <= L / 2 + 1e-9


def test_growth_stops_at_max_growth():
    render = _render_scene(lambda s, z: (s == s) & (z == z))  # everything occupied
    f0 = make_frame(6.9, 0.0, 3.0, W, L)
    d = decide(render(f0), 3.0, 1.0, render=render, max_growth=2, max_altitude=100.0)
    assert not d.found and d.growth == 2 and d.position is None
    d0 = decide(render(f0), 3.0, 1.0, render=render, max_growth=0)
    assert not d0.found and d0.growth == 0


def test_input_checks():
    f = grid_frame(2, 3, 1.0, 1.0)
    hm = heatmap_from_sub(f, np.ones((4, 6)))
    with pytest.raises(UserInputError, match="valid choices: paper, optimal"):
        decide(hm, 1.0, 1.0, strategy="spiral")
    with pytest.raises(FrameError, match="lateral"):
        decide(hm, 3.5, 1.0)
    with pytest.raises(FrameError, match="altitude"):
        decide(hm, 1.0, -0.1)
    with pytest.raises(FrameError, match="altitude"):
        decide(hm, 1.0, float("nan"))
    with pytest.raises(UserInputError, match="max_growth"):
        decide(hm, 1.0, 1.0, max_growth=-1)
    bad = Heatmap(frame=f, values=np.ones((3, 2)), sub=np.ones((4, 6)))
    with pytest.raises(FrameError, match="shape"):
        decide(bad, 1.0, 1.0)
    bad = Heatmap(frame=f, values=np.ones((2, 3)), sub=np.ones((2, 3)))
    with pytest.raises(FrameError, match="sub-cells have shape"):
        decide(bad, 1.0, 1.0)
    bad = Heatmap(frame=f, values=np.full((2, 3), 1.5), sub=np.ones((4, 6)))
    with pytest.raises(FrameError, match=r"\[0, 1\]"):
        decide(bad, 1.0, 1.0)


def test_decision_json_document_keys():
    f = grid_frame(2, 2, 1.0, 1.0)
    sub = np.zeros((4, 4))
    sub[2:, 2:] = 1.0
    d = decide(heatmap_from_sub(f, sub), 1.5, 0.5)
    assert isinstance(d, Decision)
    doc = d.as_json()
    assert set(doc) == {
        "blocked",
        "grid",
        "drone_cell",
        "solution_cell",
        "position",
        "offset",
        "found",
    }
    assert doc["grid"] == [2, 2] and doc["drone_cell"] == [1, 1] and doc["blocked"] is True
    # Nearest to M = (1, 1): the cell above (1 m) ties with the cell to the left; lateral first.
    assert doc["solution_cell"] == [1, 0] and doc["offset"] == {"lateral": -1.0, "vertical": 0.0}
