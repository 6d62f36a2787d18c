"""Values passed between the stages of the online simulation (SPEC §19)."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

__all__ = ["CameraSpec", "DepthFrame", "FlightFigures", "Pose", "Replan", "SimResult"]


@dataclass(frozen=True)
class CameraSpec:
    """A forward pinhole depth camera, level with the horizon and yawed with the heading.

    ``noise`` is σ of the depth error σ·d² [1/m] (so σ = 0.002 is 0.2 m at 10 m); ``dropout`` the
    fraction of pixels without a return; ``quantum`` the depth step [m]."""

    width: int = 640
    height: int = 480
    hfov_deg: float = 87.0
    range_m: float = 20.0
    rate_hz: float = 15.0
    noise: float = 0.0
    dropout: float = 0.005
    quantum: float = 0.001

    @cached_property
    def focal_px(self) -> float:
        """f = (W / 2) / tan(HFOV / 2) [px]."""
        return 0.5 * self.width / float(np.tan(np.radians(self.hfov_deg) / 2.0))

    @cached_property
    def vfov_deg(self) -> float:
        return float(np.degrees(2.0 * np.arctan(0.5 * self.height / self.focal_px)))


@dataclass(frozen=True)
class Pose:
    """Where the camera is: position (3,) [m], yaw [rad] counter-clockwise from east, time [s]
    from lift-off."""

    position: np.ndarray
    yaw: float
    t: float


@dataclass(frozen=True, eq=False)
class DepthFrame:
    """One depth image: ``depth`` (H, W) float32, the distance along the optical axis [m], inf
    where there is no return (beyond range, sky, dropout)."""

    pose: Pose
    depth: np.ndarray
    camera: CameraSpec


@dataclass(frozen=True)
class Replan:
    """One onboard event: ``kind`` "detour", "hover" or "abort"; the time [s], where [m], why."""

    kind: str
    t: float
    position: tuple[float, float, float]
    note: str
    decision_ms: float = 0.0
    frame_index: int = -1


@dataclass(frozen=True)
class FlightFigures:
    """The figures of one flight (SPEC §19's JSON keys)."""

    collisions: int
    min_clearance_m: float | None
    replans: int
    decision_ms: dict
    time_s: float
    energy_kj: float
    coverage: float | None

    def as_json(self) -> dict:
        return {"collisions": int(self.collisions), "min_clearance_m": self.min_clearance_m,
                "replans": int(self.replans), "decision_ms": dict(self.decision_ms),
                "time_s": self.time_s, "energy_kj": self.energy_kj, "coverage": self.coverage}


@dataclass(frozen=True, eq=False)
class SimResult:
    """One simulated flight: the flown samples (t, x, y, z) [s, m], its events and figures."""

    method: str
    samples: np.ndarray  #: (N, 4) t, x, y, z
    power_w: np.ndarray  #: (N,) [W]
    events: tuple[Replan, ...]
    figures: FlightFigures
    frames: tuple[DepthFrame, ...] = ()  #: the frames that made a replan (kept for pictures)
    warnings: tuple[str, ...] = field(default=())
    completed: bool = True  #: back home on the ground
