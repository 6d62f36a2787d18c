"""Frames from images: load a frame source and resample it to Γ by area averaging (SPEC §4).

Sources:

- grayscale PNG/JPEG (any Pillow format): 0 = free … 255 = fully occupied; colour images are
  reduced to luminance with Pillow's ``convert("L")``; 16-bit grayscale is scaled by 65535;
- a 2-D ``.npy`` array: floats in [0, 1] or booleans;
- a depth image (single-channel image or ``.npy``): occupied (1) where depth < ``depth_threshold``,
  free (0) elsewhere, the threshold in the image's own units.

Pixel (0, 0) is the top-left of the frame; the image is stretched over the whole frame F.

Area averaging is exact for any (non-integer) ratio: a cell's value is the mean of the source
over the cell's rectangle, each pixel weighted by its overlap with the cell. It is separable:
values = Wr @ img @ Wcᵀ with overlap-weight matrices Wr (out_rows, H) and Wc (out_cols, W). These
matrices are block-diagonal with period g = gcd(n_in, n_out) (every n_in/g pixels map onto
exactly n_out/g cells), so only one block is stored and applied to the image reshaped into g
blocks: the same numbers as the dense product at a fraction of its cost.
"""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path

import numpy as np

from eaoa.errors import FrameError
from eaoa.frontal.types import Frame, Heatmap, cell_means, clamp

__all__ = [
    "area_resample",
    "heatmap_from_array",
    "heatmap_from_file",
    "load_frame_image",
    "overlap_weights",
]

_IMAGE_SUFFIXES_16BIT = ("I;16", "I;16B", "I;16L", "I;16N", "I")


@lru_cache(maxsize=256)
def _block_weights(n_in: int, n_out: int) -> tuple[int, np.ndarray]:
    """(g, block) where ``block`` (n_out/g, n_in/g) is one diagonal block of `overlap_weights`."""
    g = math.gcd(n_in, n_out)
    bi, bo = n_in // g, n_out // g
    # Cell edges in pixel units; k·bi/bo is exact whenever it is an integer (correct rounding).
    edges = np.arange(bo + 1, dtype=np.float64) * bi / bo
    px = np.arange(bi, dtype=np.float64)
    ov = np.minimum(edges[1:, None], px[None, :] + 1.0) - np.maximum(edges[:-1, None], px[None, :])
    np.clip(ov, 0.0, None, out=ov)
    ov /= ov.sum(axis=1, keepdims=True)
    ov.setflags(write=False)
    return g, ov


def overlap_weights(n_in: int, n_out: int) -> np.ndarray:
    """Dense area-averaging matrix (n_out, n_in): overlap of each output span with each pixel.

    Row k holds, for every pixel j, the length of [k·n_in/n_out, (k+1)·n_in/n_out] ∩ [j, j+1]
    divided by the span's length, so each row sums to 1. (Reference form; the resampler applies
    its block-diagonal structure.)
    """
    g, block = _block_weights(int(n_in), int(n_out))
    return np.kron(np.eye(g), block)


@lru_cache(maxsize=256)
def _block_weights_t(n_in: int, n_out: int) -> tuple[int, np.ndarray]:
    g, block = _block_weights(n_in, n_out)
    bt = np.ascontiguousarray(block.T)
    bt.setflags(write=False)
    return g, bt


def area_resample(img: np.ndarray, out_rows: int, out_cols: int) -> np.ndarray:
    """Exact area average of a 2-D array onto an ``out_rows × out_cols`` grid.

    Parameters
    ----------
    img : ndarray (H, W) float
        The source, pixel (0, 0) at the top-left.
    out_rows, out_cols : int
        Output grid size (may be larger or smaller than the source, any ratio).

    Returns
    -------
    ndarray (out_rows, out_cols) float64
        Wr @ img @ Wcᵀ (see the module docstring).
    """
    a = np.ascontiguousarray(img, dtype=np.float64)
    h, w = a.shape
    gr, br = _block_weights(h, int(out_rows))
    gc, bct = _block_weights_t(w, int(out_cols))
    # Multiply-adds of each order; the first stage reads the whole image, so reduce the
    # dimension that shrinks the work most first (rows first on ties).
    rows_first = out_rows * (h // gr) * w + out_cols * (w // gc) * out_rows
    cols_first = out_cols * (w // gc) * h + out_rows * (h // gr) * out_cols
    if rows_first <= cols_first:
        t = _apply_rows(a, gr, br)
        return _apply_cols(t, gc, bct)
    return _apply_rows(_apply_cols(a, gc, bct), gr, br)


def _apply_rows(a: np.ndarray, g: int, block: np.ndarray) -> np.ndarray:
    """Wr @ a, with Wr block-diagonal: g blocks ``block`` (bo, bi)."""
    h, k = a.shape
    if g == 1:
        return block @ a
    return np.matmul(block, a.reshape(g, h // g, k)).reshape(g * block.shape[0], k)


def _apply_cols(a: np.ndarray, g: int, block_t: np.ndarray) -> np.ndarray:
    """a @ Wcᵀ, with Wc block-diagonal: g blocks whose transpose is ``block_t`` (bi, bo)."""
    k, w = a.shape
    a = np.ascontiguousarray(a)
    return (a.reshape(k * g, w // g) @ block_t).reshape(k, g * block_t.shape[1])


def _check_unit_range(a: np.ndarray, what: str) -> None:
    lo, hi = float(a.min()), float(a.max())  # NaN propagates into min/max
    if math.isnan(lo) or math.isnan(hi):
        raise FrameError(f"{what} contains NaN values")
    if lo < 0.0 or hi > 1.0:
        raise FrameError(f"{what} values must be in [0, 1], got range [{lo:g}, {hi:g}]")


def _as_occupancy(
    arr: np.ndarray, what: str, depth_threshold: float | None = None, check: bool = True
) -> np.ndarray:
    """Validate a 2-D source and return it as float occupancy in [0, 1]."""
    a = np.asarray(arr)
    if a.ndim != 2:
        raise FrameError(f"{what} must be a 2-D array, got shape {a.shape}")
    if a.size == 0:
        raise FrameError(f"{what} is empty (shape {a.shape})")
    if a.dtype == bool:
        if depth_threshold is not None:
            raise FrameError(f"{what}: a boolean array cannot be a depth image")
        return a.astype(np.float64)
    if a.dtype.kind not in "iuf":  # integers or floats
        raise FrameError(f"{what} must hold numbers or booleans, got dtype {a.dtype}")
    if depth_threshold is not None:
        thr = float(depth_threshold)
        if math.isnan(thr):
            raise FrameError(f"depth_threshold must be a number, got {depth_threshold!r}")
        if a.dtype.kind == "f" and np.isnan(a).any():
            raise FrameError(f"{what} contains NaN depths")
        return (a < thr).astype(np.float64)
    a = a.astype(np.float64, copy=False)
    if check:
        _check_unit_range(a, what)
    return a


#: The most pixels a frame may have (a 4K frame has 8.3 M); a bigger header is refused unread.
MAX_FRAME_PIXELS = 50_000_000


def _check_pixels(path: Path, shape: tuple[int, ...]) -> None:
    if int(np.prod(shape, dtype=object)) > MAX_FRAME_PIXELS:
        raise FrameError(f"frame {path} is {' x '.join(map(str, shape))}, over the "
                         f"{MAX_FRAME_PIXELS:,}-pixel limit of a frame")


def _read_npy(path: Path) -> np.ndarray:
    try:  # mapped first: the header's shape is checked before anything is allocated
        mapped = np.load(path, allow_pickle=False, mmap_mode="r")
        if isinstance(mapped, np.ndarray):
            _check_pixels(path, mapped.shape)
        return np.array(mapped)
    except (OSError, ValueError, EOFError) as err:
        raise FrameError(f"cannot read frame array {path}: {err}") from err


def _read_image(path: Path, depth: bool) -> np.ndarray:
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(path) as im:
            _check_pixels(path, (im.height, im.width))
            im.load()
            mode = im.mode
            if depth:
                if mode not in ("L", "F", *_IMAGE_SUFFIXES_16BIT):
                    raise FrameError(
                        f"depth image {path} must be single-channel (L, I;16, I or F), got mode {mode}"
                    )
                return np.asarray(im)
            if mode == "F":
                return np.asarray(im, dtype=np.float64)
            if mode in _IMAGE_SUFFIXES_16BIT:
                return np.asarray(im, dtype=np.float64) / 65535.0
            return np.asarray(im.convert("L"), dtype=np.float64) / 255.0
    except FrameError:
        raise
    except (OSError, UnidentifiedImageError, ValueError, Image.DecompressionBombError) as err:
        raise FrameError(f"cannot read frame image {path}: {err}") from err


def load_frame_image(path: str | Path, depth_threshold: float | None = None) -> np.ndarray:
    """Read a frame source as occupancy in [0, 1] (SPEC §4).

    Parameters
    ----------
    path : str or Path
        ``.npy`` (2-D float in [0, 1] or bool) or an image Pillow reads (PNG, JPEG…).
    depth_threshold : float, optional
        When given, the source is a depth image: occupied (1.0) where depth < threshold, in the
        image's own units (raw pixel values for images).

    Returns
    -------
    ndarray (H, W) float64
        Occupancy, pixel (0, 0) at the top-left of the frame.

    Raises
    ------
    FrameError
        Unreadable file, not 2-D, empty, values outside [0, 1], NaN.
    """
    p = Path(path)
    if not p.is_file():
        raise FrameError(f"frame file not found: {p}")
    depth = depth_threshold is not None
    raw = _read_npy(p) if p.suffix.lower() == ".npy" else _read_image(p, depth)
    return _as_occupancy(raw, f"frame {p.name}", depth_threshold)


def heatmap_from_array(
    arr: np.ndarray, frame: Frame, depth_threshold: float | None = None, *, check: bool = True
) -> Heatmap:
    """Heatmap over Γ from a 2-D occupancy array by exact area averaging (SPEC §4; Eq. 3).

    Parameters
    ----------
    arr : ndarray (H, W)
        Occupancy in [0, 1] (float) or bool, pixel (0, 0) at the frame's top-left; or a depth
        image when ``depth_threshold`` is given.
    frame : Frame
        The frame whose Γ (rows × cols) the heatmap covers.
    depth_threshold : float, optional
        Depth below which a pixel is occupied (same units as ``arr``).
    check : bool
        Check that float values lie in [0, 1] and hold no NaN (two passes over the array, about
        as long as the resampling itself). Pass False only for arrays already checked, e.g.
        the output of `load_frame_image`.

    Returns
    -------
    Heatmap
        ``sub`` (2·rows, 2·cols) is the area average of the source over each sub-cell; ``values``
        (rows, cols) is the mean of its 2×2 sub-cells, which is exactly the area average of the
        source over the cell (the four sub-cells tile it with equal areas).
    """
    occ = _as_occupancy(arr, "frame array", depth_threshold, check)
    sub = area_resample(occ, 2 * frame.rows, 2 * frame.cols)
    clamp(sub, 0.0, 1.0, out=sub)
    return Heatmap(frame=frame, values=cell_means(sub), sub=sub)


def heatmap_from_file(
    path: str | Path, frame: Frame, depth_threshold: float | None = None
) -> Heatmap:
    """Heatmap over Γ from an image / ``.npy`` / depth file (see `load_frame_image`)."""
    return heatmap_from_array(load_frame_image(path, depth_threshold), frame, check=False)
