"""Frames from images: exact area averaging to Γ and its sub-cells (SPEC §4)."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

from eaoa.errors import FrameError
from eaoa.frontal.frame import make_frame
from eaoa.frontal.image import (
    area_resample,
    heatmap_from_array,
    heatmap_from_file,
    load_frame_image,
    overlap_weights,
)


def oracle_area_mean(img: np.ndarray, out_rows: int, out_cols: int) -> np.ndarray:
    """Brute force: upsample by (out_rows, out_cols) with np.kron, then box-average.

    After the upsampling every output cell is an integer block of H × W sub-pixels."""
    h, w = img.shape
    up = np.kron(img, np.ones((out_rows, out_cols)))
    return up.reshape(out_rows, h, out_cols, w).mean(axis=(1, 3))


def loop_oracle(img: np.ndarray, out_rows: int, out_cols: int) -> np.ndarray:
    """Per-cell loop with exact rational overlaps (independent of the matrices)."""
    h, w = img.shape
    out = np.zeros((out_rows, out_cols))
    for i in range(out_rows):
        r0, r1 = Fraction(i * h, out_rows), Fraction((i + 1) * h, out_rows)
        for j in range(out_cols):
            c0, c1 = Fraction(j * w, out_cols), Fraction((j + 1) * w, out_cols)
            acc = 0.0
            for y in range(int(r0), min(h, int(r1) + 1)):
                oy = min(r1, y + 1) - max(r0, y)
                if oy <= 0:
                    continue
                for x in range(int(c0), min(w, int(c1) + 1)):
                    ox = min(c1, x + 1) - max(c0, x)
                    if ox > 0:
                        acc += float(oy * ox) * img[y, x]
            out[i, j] = acc / float((r1 - r0) * (c1 - c0))
    return out


@settings(max_examples=60, deadline=None)
@given(
    h=st.integers(1, 37),
    w=st.integers(1, 41),
    rows=st.integers(1, 13),
    cols=st.integers(1, 11),
    seed=st.integers(0, 2**32 - 1),
)
def test_area_resample_matches_kron_oracle(h, w, rows, cols, seed):
    img = np.random.default_rng(seed).random((h, w))
    got = area_resample(img, rows, cols)
    np.testing.assert_allclose(got, oracle_area_mean(img, rows, cols), rtol=0, atol=1e-12)


@pytest.mark.parametrize("shape, out", [((7, 5), (3, 4)), ((10, 9), (4, 6)), ((3, 2), (5, 7))])
def test_area_resample_matches_rational_loop_oracle(shape, out):
    img = np.random.default_rng(1).random(shape)
    np.testing.assert_allclose(area_resample(img, *out), loop_oracle(img, *out), atol=1e-12)


def test_overlap_weights_are_dense_matrix_with_unit_rows():
    wm = overlap_weights(7, 3)
    assert wm.shape == (3, 7)
    np.testing.assert_allclose(wm.sum(axis=1), 1.0)
    # First output span is [0, 7/3]: pixels 0, 1 fully, pixel 2 by 1/3.
    np.testing.assert_allclose(wm[0, :3] * 7 / 3, [1, 1, 1 / 3])
    img = np.random.default_rng(2).random((7, 9))
    np.testing.assert_allclose(
        area_resample(img, 3, 4), wm @ img @ overlap_weights(9, 4).T, atol=1e-14
    )


def test_zero_pixels_give_exact_zero_cells():
    img = np.zeros((480, 640))
    img[:, 320:] = 1.0
    f = make_frame(16.66, 0.0, 15.0, 0.69, 0.375)
    hm = heatmap_from_array(img, f)
    assert np.all(hm.values[:, :12] == 0.0)
    np.testing.assert_allclose(hm.values[:, 12:], 1.0, atol=1e-12)


def test_sub_cells_come_from_the_source_not_the_parent():
    # One cell of a 2×2 Γ over an 8×8 image, with its four quarters at 0, 0.25, 0.5, 1.
    f = make_frame(2.0, 0.0, 2.0, 1.0, 1.0)
    img = np.zeros((8, 8))
    img[0:2, 0:2], img[0:2, 2:4], img[2:4, 0:2], img[2:4, 2:4] = 0.0, 0.25, 0.5, 1.0
    hm = heatmap_from_array(img, f)
    np.testing.assert_allclose(hm.sub[:2, :2], [[0.0, 0.25], [0.5, 1.0]])
    assert hm.values[0, 0] == pytest.approx(1.75 / 4)
    assert not np.allclose(hm.sub, np.kron(hm.values, np.ones((2, 2))))


@settings(max_examples=40, deadline=None)
@given(
    h=st.integers(2, 60),
    w=st.integers(2, 60),
    rows=st.integers(1, 9),
    cols=st.integers(1, 9),
    seed=st.integers(0, 2**32 - 1),
)
def test_heatmap_values_and_sub_are_area_means_and_consistent(h, w, rows, cols, seed):
    img = np.random.default_rng(seed).random((h, w))
    f = make_frame(cols * 1.0, 0.0, rows * 1.0, 1.0, 1.0)
    hm = heatmap_from_array(img, f)
    np.testing.assert_allclose(hm.values, oracle_area_mean(img, rows, cols), atol=1e-12)
    np.testing.assert_allclose(hm.sub, oracle_area_mean(img, 2 * rows, 2 * cols), atol=1e-12)
    np.testing.assert_allclose(
        hm.sub.reshape(rows, 2, cols, 2).mean(axis=(1, 3)), hm.values, atol=1e-12
    )


def test_divisible_grid_parent_is_mean_of_sub_block_paper_size():
    img = np.random.default_rng(3).random((480, 720))  # 480 = 12·40, 720 = 15·48
    f = make_frame(16.66, 0.0, 15.0, 0.69, 0.375)
    hm = heatmap_from_array(img, f)
    blocks = img.reshape(40, 12, 24, 30).mean(axis=(1, 3))
    np.testing.assert_allclose(hm.values, blocks, atol=1e-12)
    np.testing.assert_allclose(hm.sub, img.reshape(80, 6, 48, 15).mean(axis=(1, 3)), atol=1e-12)


# -- files --------------------------------------------------------------------------------------

FRAME = make_frame(4.0, 0.0, 3.0, 1.0, 1.0)  # Γ 3 × 4, sub 6 × 8


def _pattern(h=30, w=40):
    """Occupancy levels that are exact in 8 bits, blocks aligned with the sub-cells."""
    levels = np.array([0, 51, 102, 153, 204, 255], dtype=np.uint8)
    idx = (np.arange(6)[:, None] + np.arange(8)[None, :]) % 6
    return np.kron(levels[idx], np.ones((h // 6, w // 8), dtype=np.uint8))


def test_grayscale_png_round_trip(tmp_path):
    px = _pattern()
    p = tmp_path / "f.png"
    Image.fromarray(px, mode="L").save(p)
    np.testing.assert_array_equal(load_frame_image(p), px / 255.0)
    hm = heatmap_from_file(p, FRAME)
    np.testing.assert_allclose(hm.sub, oracle_area_mean(px / 255.0, 6, 8), atol=1e-12)


def test_colour_png_uses_pil_luminance(tmp_path):
    rng = np.random.default_rng(4)
    rgb = rng.integers(0, 256, size=(30, 40, 3), dtype=np.uint8)
    p = tmp_path / "c.png"
    Image.fromarray(rgb, mode="RGB").save(p)
    lum = np.asarray(Image.fromarray(rgb, mode="RGB").convert("L"), dtype=float) / 255.0
    # ITU-R 601-2 luma, as Pillow documents it.
    c = rgb.astype(np.int64)
    ref = (c[..., 0] * 299 + c[..., 1] * 587 + c[..., 2] * 114) / 1000 / 255
    np.testing.assert_allclose(lum, ref, atol=1 / 255)
    np.testing.assert_array_equal(load_frame_image(p), lum)


def test_jpeg_round_trip_within_compression_error(tmp_path):
    px = _pattern(60, 80)
    p = tmp_path / "f.jpg"
    Image.fromarray(px, mode="L").save(p, quality=95)
    hm = heatmap_from_file(p, FRAME)
    np.testing.assert_allclose(hm.sub, oracle_area_mean(px / 255.0, 6, 8), atol=0.02)


def test_16bit_png_is_scaled_to_unit_range(tmp_path):
    px = (np.arange(12, dtype=np.uint16).reshape(3, 4) * 5000).astype(np.uint16)
    p = tmp_path / "f16.png"
    Image.fromarray(px).save(p)
    np.testing.assert_allclose(load_frame_image(p), px / 65535.0)


def test_npy_float_and_bool(tmp_path):
    arr = np.random.default_rng(5).random((17, 23))
    np.save(tmp_path / "a.npy", arr)
    np.save(tmp_path / "b.npy", arr > 0.5)
    np.testing.assert_array_equal(load_frame_image(tmp_path / "a.npy"), arr)
    np.testing.assert_array_equal(load_frame_image(tmp_path / "b.npy"), (arr > 0.5) * 1.0)
    hm = heatmap_from_file(tmp_path / "b.npy", FRAME)
    np.testing.assert_allclose(hm.values, oracle_area_mean((arr > 0.5) * 1.0, 3, 4), atol=1e-12)


def test_depth_npy_and_png_threshold(tmp_path):
    depth = np.random.default_rng(6).uniform(0.5, 20.0, size=(24, 32))
    np.save(tmp_path / "d.npy", depth)
    occ = load_frame_image(tmp_path / "d.npy", depth_threshold=8.0)
    np.testing.assert_array_equal(occ, (depth < 8.0) * 1.0)
    raw = (depth * 1000).astype(np.uint16)  # millimetres, as depth cameras write them
    Image.fromarray(raw).save(tmp_path / "d.png")
    occ_png = load_frame_image(tmp_path / "d.png", depth_threshold=8000)
    np.testing.assert_array_equal(occ_png, (raw < 8000) * 1.0)
    hm = heatmap_from_file(tmp_path / "d.npy", FRAME, depth_threshold=8.0)
    np.testing.assert_allclose(hm.sub, oracle_area_mean((depth < 8.0) * 1.0, 6, 8), atol=1e-12)


def test_pixel_00_is_top_left_of_frame():
    img = np.zeros((6, 8))
    img[0, 0] = 1.0
    hm = heatmap_from_array(img, FRAME)
    assert hm.values[0, 0] > 0 and hm.values.sum() == pytest.approx(hm.values[0, 0])
    # Row 0 is at h_max, column 0 at the left: the top-left cell is where cell_of puts it.
    assert FRAME.cell_of(0.1, FRAME.h_max - 0.1) == (0, 0)


# -- errors -------------------------------------------------------------------------------------


def _one_line_error(fn, *args, **kw):
    with pytest.raises(FrameError) as exc:
        fn(*args, **kw)
    msg = str(exc.value)
    assert msg and "\n" not in msg
    return msg


def test_errors_on_arrays():
    assert "2-D" in _one_line_error(heatmap_from_array, np.zeros((3, 4, 2)), FRAME)
    assert "empty" in _one_line_error(heatmap_from_array, np.zeros((0, 4)), FRAME)
    assert "[0, 1]" in _one_line_error(heatmap_from_array, np.full((3, 4), 1.5), FRAME)
    assert "[0, 1]" in _one_line_error(heatmap_from_array, np.full((3, 4), -0.1), FRAME)
    bad = np.zeros((3, 4))
    bad[1, 2] = np.nan
    assert "NaN" in _one_line_error(heatmap_from_array, bad, FRAME)
    assert "NaN" in _one_line_error(heatmap_from_array, bad, FRAME, depth_threshold=1.0)
    assert _one_line_error(heatmap_from_array, np.array([["a", "b"]]), FRAME)


def test_errors_on_files(tmp_path):
    assert "not found" in _one_line_error(load_frame_image, tmp_path / "missing.png")
    junk = tmp_path / "junk.png"
    junk.write_bytes(b"not an image at all")
    assert _one_line_error(load_frame_image, junk)
    npy = tmp_path / "junk.npy"
    npy.write_bytes(b"\x93NUMPY garbage")
    assert _one_line_error(load_frame_image, npy)
    np.save(tmp_path / "three.npy", np.zeros((2, 2, 2)))
    assert "2-D" in _one_line_error(load_frame_image, tmp_path / "three.npy")
    np.save(tmp_path / "big.npy", np.full((2, 2), 2.0))
    assert "[0, 1]" in _one_line_error(load_frame_image, tmp_path / "big.npy")
    Image.fromarray(np.zeros((4, 4, 3), dtype=np.uint8)).save(tmp_path / "rgb.png")
    assert "single-channel" in _one_line_error(
        load_frame_image, tmp_path / "rgb.png", depth_threshold=3
    )


@settings(max_examples=40, deadline=None)
@given(rows=st.integers(1, 12), cols=st.integers(1, 12), seed=st.integers(0, 2**32 - 1),
       scale=st.sampled_from([1.0, 1e-300, 3.7, 1e300]))
def test_cell_means_are_numpys_mean_of_the_four_sub_cells_bit_for_bit(rows, cols, seed, scale):
    from eaoa.frontal.types import cell_means

    rng = np.random.default_rng(seed)
    sub = rng.random((2 * rows, 2 * cols)) * scale
    sub[rng.random(sub.shape) < 0.3] = 0.0
    want = sub.reshape(rows, 2, cols, 2).mean(axis=(1, 3))
    assert cell_means(sub).tobytes() == want.tobytes()
