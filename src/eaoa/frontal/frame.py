"""The frontal frame F and its grid Γ (SPEC §4; paper §3.3, Eq. 1–2).

F lies on the plane P perpendicular to the track, ``h`` ahead of the drone. Its height is
a = h_max − h_min and its width b = 2·R·sin(φ/2) with R = h/cos(φ/2) (Eq. 1–2). Γ divides F into
rows = ⌊a/L⌋ × cols = ⌊b/W⌋ cells of the UAV's size (L up, W across), stretched to tile F exactly.
"""

from __future__ import annotations

import math

from eaoa.errors import FrameError
from eaoa.frontal.types import Frame

__all__ = ["GROWTH_HEIGHT_FRACTION", "frame_width", "grow_frame", "make_frame"]

#: Guard against round-down of exact quotients computed in floating point (15/0.375 etc.).
_FLOOR_EPS = 1e-9

#: Each growth step raises h_max by this fraction of the current height a (capped at max_altitude).
GROWTH_HEIGHT_FRACTION = 0.25


def _floor(x: float) -> int:
    return math.floor(x + _FLOOR_EPS)


def _check_positive(name: str, value: float) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError) as err:
        raise FrameError(f"{name} must be a number, got {value!r}") from err
    if not math.isfinite(v) or v <= 0.0:
        raise FrameError(f"{name} must be a positive finite number [m], got {value!r}")
    return v


def frame_width(h: float, front_fov_deg: float = 62.0) -> float:
    """Width b of the frame F (Eq. 1–2).

    Parameters
    ----------
    h : float
        Distance from the drone A to the plane P (the along-track cell length, AM) [m].
    front_fov_deg : float
        Front camera angle φ [deg], in (0, 180). The paper uses 62°.

    Returns
    -------
    float
        b = 2·R·sin(φ/2) with R = h / cos(φ/2) (Eq. 1), i.e. b = 2·h·tan(φ/2) (Eq. 2) [m].
    """
    h = _check_positive("h (distance to the frame)", h)
    fov = float(front_fov_deg)
    if not math.isfinite(fov) or not 0.0 < fov < 180.0:
        raise FrameError(f"front_fov must be in (0, 180) degrees, got {front_fov_deg!r}")
    half = math.radians(fov) / 2.0
    r = h / math.cos(half)  # Eq. 1
    return 2.0 * r * math.sin(half)  # Eq. 2


def make_frame(width: float, h_min: float, h_max: float, uav_w: float, uav_h: float) -> Frame:
    """The frame F (b × a) and its grid Γ of UAV-sized cells (paper §3.3; SPEC §4).

    Parameters
    ----------
    width : float
        b, the frame width across the track [m] (see `frame_width`).
    h_min, h_max : float
        Lowest and highest allowed altitude; a = h_max − h_min [m].
    uav_w, uav_h : float
        UAV width W (across) and height L (up) [m].

    Returns
    -------
    Frame
        With rows = ⌊a/L⌋ and cols = ⌊b/W⌋ (a 1e-9 guard keeps exact quotients such as
        15/0.375 = 40 from rounding down). The cells are stretched to a/rows × b/cols.

    Raises
    ------
    FrameError
        If a size is not positive or the frame is smaller than one UAV cell.
    """
    b = _check_positive("frame width", width)
    w = _check_positive("uav width", uav_w)
    lh = _check_positive("uav height", uav_h)
    try:
        lo, hi = float(h_min), float(h_max)
    except (TypeError, ValueError) as err:
        raise FrameError(f"h_min/h_max must be numbers, got {h_min!r}, {h_max!r}") from err
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise FrameError(f"h_min/h_max must be finite, got {h_min!r}, {h_max!r}")
    a = hi - lo
    if a <= 0.0:
        raise FrameError(f"frame height h_max - h_min must be positive, got h_min={lo}, h_max={hi}")
    rows, cols = _floor(a / lh), _floor(b / w)
    if rows < 1:
        raise FrameError(f"frame height {a} m is smaller than one uav height {lh} m")
    if cols < 1:
        raise FrameError(f"frame width {b} m is smaller than one uav width {w} m")
    return Frame(width=b, h_min=lo, h_max=hi, rows=rows, cols=cols, uav_w=w, uav_h=lh)


def grow_frame(
    frame: Frame, max_altitude: float, max_width: float | None = None
) -> Frame | None:
    """One growth step of the frame when no free position was found (SPEC §5).

    h_max rises by ``GROWTH_HEIGHT_FRACTION`` (a quarter) of the current height a, capped at
    ``max_altitude``; b widens by one Γ cell (W′ = b/cols) on each side, capped at ``max_width``
    when given. h_min is kept. The frame stays centred on the track, so a lateral position
    measured from the left edge moves by +(b_new − b)/2, and raising h_max shifts row indices
    (row 0 is at h_max).

    Parameters
    ----------
    frame : Frame
        The current frame.
    max_altitude : float
        The UAV's ceiling [m].
    max_width : float, optional
        Widest frame allowed [m]; None for no limit.

    Returns
    -------
    Frame or None
        The grown frame, or None when neither the height nor the width can grow.
    """
    ceiling = float(max_altitude)
    new_hi = min(frame.h_max + GROWTH_HEIGHT_FRACTION * frame.height, ceiling)
    new_hi = max(new_hi, frame.h_max)
    new_b = frame.width + 2.0 * frame.cell_w
    if max_width is not None:
        new_b = max(min(new_b, float(max_width)), frame.width)
    if new_hi <= frame.h_max and new_b <= frame.width:
        return None
    return make_frame(new_b, frame.h_min, new_hi, frame.uav_w, frame.uav_h)
