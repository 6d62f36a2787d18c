"""The onboard loop of an online flight, from depth frames only (SPEC §19).

The vehicle flies the mission planned on the map along the flight model's trajectory (SPEC §13,
`eaoa.flight.trajectory`). At every camera frame (``rate_hz``) it renders the true world from its
pose (`eaoa.online.camera`), and onboard, from that frame alone:

1. **points** — the depth image is min-pooled 4 × 4 (the nearest return of each block: a thin
   pole is never lost between samples) and back-projected: t (ahead), s (right), z [m];
2. **block test** — a point within ``clearance`` + pad of the remaining planned path (the pad
   covers the pooled pixel's footprint) blocks it at the path distance of its projection;
   moving obstacles (see 5.) block where the path and their predicted positions meet;
3. **in time?** — the stopping distance d_stop(v) of the vehicle (S-curve braking of SPEC §13 at
   its acceleration and jerk limits, plus one frame of latency). A block nearer than
   d_stop + clearance cannot be avoided by a decision any more: the loop says so and brakes to a
   hover (never flies on blind). A block farther than d_stop + clearance + `DECIDE_BUFFER_M` waits
   for a closer, sharper view;
4. **decision** — the frontal heatmap Γ on the plane P through the block, perpendicular to the
   heading (frame width 2·t·tan(HFOV/2), what the camera sees there; the scenario's frame band
   h_min…h_max; what the camera does not see there is occupied): every point ahead up to
   `HOLD_SPAN_M` beyond the block, projected on P and grown by the clearance. The method's
   decision (`eaoa.avoidance.decide`: ``paper`` or ``optimal``, objective ``nearest`` or
   ``energy``; the frame grows from the same points) gives S = (s, z); the detour — straight on
   while braking would be needed, then to S before the block, S held past it, back onto the
   remaining mission — is spliced into the route and flown from the current speed. Every new leg
   is checked against the frame's points (clearance + pad), the onboard map (SPEC §8's checker:
   the map's solids, no-fly zones, altitude band) and the moving obstacles' predicted positions;
   when the decision fails them, the 2-D sidesteps left and right are tried, then a hover;
5. **moving obstacles** — the points are grouped in 0.5 m voxels, connected, and each small
   group (≤ `MAX_MOVER_M` across) is tracked over the frames by a constant-velocity (α-β) filter;
   a track faster than `MOVING_MPS` is moving: its points are avoided where they will be when
   the vehicle passes (the path is sampled in time at the cruise speed).

Baselines flown by the same loop: ``hover`` (stop and hover until the way clears; after
``hover_limit_s`` the mission is abandoned and the vehicle flies home), ``sidestep`` (the nearest
free lateral window at the flight altitude, a reactive 2-D move).

Kinematics: a new route is flown from the current speed: it starts at a virtual point behind the
vehicle from which the S-curve reaches the current speed exactly at the vehicle (solved by
`eaoa.flight.trajectory.solve` like every route; only its part from the vehicle on is flown).
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field, replace

import numpy as np
from scipy import ndimage

from eaoa.avoidance.decide import decide
from eaoa.flight.trajectory import Route, _ramp_dist, solve
from eaoa.frontal.frame import make_frame
from eaoa.frontal.types import Frame, Heatmap
from eaoa.online.camera import ray_coefficients, render_depth, sensor
from eaoa.online.types import CameraSpec, DepthFrame, Pose, Replan

__all__ = ["Flown", "LoopOptions", "Onboard", "fly_closed_loop", "stopping_distance"]

log = logging.getLogger(__name__)

POOL = 4  #: min-pooling block of the depth image [px]
DECIDE_BUFFER_M = 3.0  #: decide when the block is within d_stop + clearance + this [m]
HOLD_SPAN_M = 4.0  #: what lies this far beyond the block is in the decision's heatmap [m]
DEPTH_GUESS_M = 2.0  #: the unseen depth of a blocking obstacle assumed by the detour [m]
MARGIN_M = 0.1  #: kept beyond the clearance by every check [m]
MAX_MOVER_M = 4.0  #: groups of points wider (x or y) than this are not tracked as movers [m]
MOVING_MPS = 0.6  #: a track faster than this is a moving obstacle [m/s]
VOXEL_M = 0.5  #: voxel of the grouping of points [m]
MIN_PLANE_M = 3.0  #: the decision's plane P is never nearer than this [m]
TIME_SLACK_S = 0.5  #: a mover is avoided where it may be this long before/after the vehicle [s]
SAMPLE_DT = 0.05  #: step of the flown samples [s]
MIN_POINTS = 2  #: pooled points needed to call a block (a lone noisy return is not one)


@dataclass(frozen=True)
class LoopOptions:
    """How the onboard loop flies: ``policy`` "eaoa" (the method's decision), "sidestep" or
    "hover"; the method's ``strategy`` and ``objective``."""

    policy: str = "eaoa"
    strategy: str = "paper"
    objective: str = "nearest"
    hover_limit_s: float = 20.0
    max_time_s: float = 3600.0


def stopping_distance(v: float, vehicle, rate_hz: float) -> float:
    """Braking distance from speed v [m/s] to rest under the vehicle's S-curve limits, plus the
    distance flown during one frame of latency [m]."""
    if v <= 1e-6:
        return 0.0
    return float(_ramp_dist(v, 0.0, vehicle.accel, vehicle.jerk)) + v / rate_hz


# --------------------------------------------------------------------------- flying a route


class _Segment:
    """A solved route flown from sim time ``t0``, entered at route time ``tau0``."""

    def __init__(self, route: Route, vehicle, payload: float, t0: float, tau0: float = 0.0,
                 first_leg: int = 0):
        self.route = route
        self.traj = solve(route, vehicle, payload)
        s = self.traj.samples(dt=SAMPLE_DT)
        keep = np.concatenate([[True], np.diff(s["t"]) > 1e-9])
        self.tau = s["t"][keep]
        self.xyz = np.column_stack([s["x"], s["y"], s["z"]])[keep]
        self.speed = s["speed"][keep]
        self.power = s["power"][keep]
        self.leg = s["leg"][keep].astype(int)
        self.t0, self.tau0 = float(t0), float(tau0)
        self.first_leg = first_leg
        self.end = float(self.tau[-1])

    def at(self, t: float):
        """(position (3,), speed, leg) at sim time t."""
        tau = min(max(t - self.t0 + self.tau0, 0.0), self.end)
        k = int(np.searchsorted(self.tau, tau, side="right") - 1)
        k = min(max(k, 0), len(self.tau) - 2)
        w = (tau - self.tau[k]) / max(self.tau[k + 1] - self.tau[k], 1e-12)
        w = min(max(w, 0.0), 1.0)
        p = self.xyz[k] * (1 - w) + self.xyz[k + 1] * w
        return p, float(self.speed[k] * (1 - w) + self.speed[k + 1] * w), int(self.leg[k + 1] if w > 0.999 else self.leg[k])

    def done(self, t: float) -> bool:
        return t - self.t0 + self.tau0 >= self.end - 1e-9

    def flown(self, t_from: float, t_to: float) -> tuple[np.ndarray, np.ndarray]:
        """Samples (t, x, y, z) and power flown between sim times [t_from, t_to)."""
        tau = self.tau - self.tau0 + self.t0
        sel = (tau >= t_from - 1e-9) & (tau < t_to - 1e-9)
        return np.column_stack([tau[sel], self.xyz[sel]]), self.power[sel]

    def heading(self, leg: int, last: float) -> float:
        """Yaw [rad] of the route at leg ``leg``: the leg's own, or the next horizontal one's."""
        pts = self.route.points
        for k in range(leg, len(pts) - 1):
            d = pts[k + 1, :2] - pts[k, :2]
            if math.hypot(*d) > 0.05:
                return math.atan2(d[1], d[0])
        return last


def _route(points: np.ndarray, *, stop, hold, radius, speed, climb, descent, phase, waypoint):
    return Route(np.asarray(points, dtype=float), np.asarray(stop, dtype=bool),
                 np.asarray(hold, dtype=float), np.asarray(radius, dtype=float),
                 np.asarray(speed, dtype=float), np.asarray(climb, dtype=float),
                 np.asarray(descent, dtype=float), np.asarray(phase, dtype=int),
                 np.asarray(waypoint, dtype=bool))


def _splice(old: Route, leg: int, head: np.ndarray, head_stop: np.ndarray, j: int,
            vehicle, cruise: float, tail_point: np.ndarray | None = None,
            passing: int | None = None) -> Route:
    """A route: ``head`` vertices (new), optionally ``tail_point`` (a point on old leg j − 1),
    then the old route from vertex j on. New vertices pass with the vehicle's corner radius (or
    stop, per the vehicle's waypoint mode / ``head_stop``); new legs fly at ``cruise``."""
    pts = [np.asarray(head, dtype=float).reshape(-1, 3)]
    if tail_point is not None:
        pts.append(np.asarray(tail_point, dtype=float).reshape(1, 3))
    n_new = sum(len(p) for p in pts)
    pts.append(old.points[j:])
    P = np.vstack(pts)
    mode_stop = vehicle.waypoint_mode == "stop"
    stop = np.concatenate([np.asarray(head_stop, dtype=bool) | mode_stop,
                           np.full(n_new - len(head_stop), mode_stop), old.stop[j:]])
    if passing is not None:  # the vehicle's own position, entered at speed: never a stop
        stop[passing] = False
    hold = np.concatenate([np.zeros(n_new), old.hold[j:]])
    radius = np.concatenate([np.full(n_new, vehicle.corner_radius), old.radius[j:]])
    ph = int(old.phase[min(leg, len(old.phase) - 1)])
    n_leg_new = n_new  # legs from each new vertex to the next one
    speed = np.concatenate([np.full(n_leg_new, cruise), old.speed[j:]])
    climb = np.concatenate([np.full(n_leg_new, vehicle.climb_speed), old.climb[j:]])
    descent = np.concatenate([np.full(n_leg_new, vehicle.descent_speed), old.descent[j:]])
    phase = np.concatenate([np.full(n_leg_new, ph), old.phase[j:]])
    wp = np.concatenate([np.zeros(n_new, dtype=bool), old.waypoint[j:]])
    if len(P) - 1 != len(speed):  # the old route's tail from vertex j has len - j - 1 legs
        speed, climb, descent, phase = speed[:len(P) - 1], climb[:len(P) - 1], descent[:len(P) - 1], phase[:len(P) - 1]
    return _route(P, stop=stop, hold=hold, radius=radius, speed=speed, climb=climb,
                  descent=descent, phase=phase, waypoint=wp)


def _drop_short(route: Route, tol: float = 0.05) -> Route:
    """The route without vertices closer than ``tol`` to the one before (zero-length legs)."""
    d = np.linalg.norm(np.diff(route.points, axis=0), axis=1)
    keep = np.concatenate([[True], d > tol])
    if keep.all():
        return route
    leg_keep = keep[1:]
    return replace(route, points=route.points[keep], stop=route.stop[keep],
                   hold=route.hold[keep], radius=route.radius[keep], speed=route.speed[leg_keep],
                   climb=route.climb[leg_keep], descent=route.descent[leg_keep],
                   phase=route.phase[leg_keep], waypoint=route.waypoint[keep])


# --------------------------------------------------------------------------- perception


@dataclass(frozen=True, eq=False)
class Points:
    """The pooled returns of one frame: world xyz (N, 3), t ahead, s right, pad [m] each."""

    xyz: np.ndarray
    t: np.ndarray
    s: np.ndarray
    pad: np.ndarray
    origin: np.ndarray
    fw: np.ndarray
    rt: np.ndarray
    pooled: np.ndarray  #: (h, w) the min-pooled depth image [m]
    ap: np.ndarray  #: (w,) lateral slope of each pooled column
    bp: np.ndarray  #: (h,) vertical slope of each pooled row


@dataclass
class _Track:
    c: np.ndarray  # (3,) centroid [m]
    v: np.ndarray  # (2,) horizontal velocity [m/s]
    t: float
    hits: int
    radius: float
    pts: np.ndarray  # (K, 3) the last points of the group, world


def pooled_points(frame: DepthFrame) -> Points:
    """Back-projection of the 4 × 4 min-pooled depth image (see the module docstring)."""
    cam = frame.camera
    d = frame.depth
    h, w = (cam.height // POOL) * POOL, (cam.width // POOL) * POOL
    d = d[:h, :w]
    cols = d[:, 0::POOL].copy()  # element-wise minima of strided views (a reduce over a
    for k in range(1, POOL):  # 4-long axis is many times slower)
        np.minimum(cols, d[:, k::POOL], out=cols)
    pooled = cols[0::POOL].copy()
    for k in range(1, POOL):
        np.minimum(pooled, cols[k::POOL], out=pooled)
    a, b = ray_coefficients(cam)
    ap = a[:w].reshape(-1, POOL).mean(axis=1)
    bp = b[:h].reshape(-1, POOL).mean(axis=1)
    i, j = np.nonzero(np.isfinite(pooled))
    lam = pooled[i, j].astype(np.float64)
    yaw = frame.pose.yaw
    fw = np.array([math.cos(yaw), math.sin(yaw)])
    rt = np.array([math.sin(yaw), -math.cos(yaw)])
    s = lam * ap[j]
    up = lam * bp[i]
    o = np.asarray(frame.pose.position, dtype=float)
    xyz = np.column_stack([o[0] + lam * fw[0] + s * rt[0], o[1] + lam * fw[1] + s * rt[1],
                           o[2] + up])
    pad = (0.5 * POOL * math.sqrt(2.0)) * lam / cam.focal_px
    return Points(xyz, lam, s, pad, o, fw, rt, pooled, ap, bp)


def coarse_points(pts: Points) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The pooled image min-pooled once more 2 × 2 (8 × 8 pixels a point) and back-projected:
    (xyz (M, 3), surface label (M,) of `_groups`, edge (M,): on the view's left or right
    border) — what the tracker groups (a quarter of the points, the same surfaces)."""
    p = pts.pooled
    h, w = (p.shape[0] // 2) * 2, (p.shape[1] // 2) * 2
    p = p[:h, :w]
    c = np.minimum(np.minimum(p[0::2, 0::2], p[0::2, 1::2]), np.minimum(p[1::2, 0::2], p[1::2, 1::2]))
    ap = 0.5 * (pts.ap[0:w:2] + pts.ap[1:w:2])
    bp = 0.5 * (pts.bp[0:h:2] + pts.bp[1:h:2])
    i, j = np.nonzero(np.isfinite(c))
    lam = c[i, j].astype(np.float64)
    s = lam * ap[j]
    o, fw, rt = pts.origin, pts.fw, pts.rt
    xyz = np.column_stack([o[0] + lam * fw[0] + s * rt[0], o[1] + lam * fw[1] + s * rt[1],
                           o[2] + lam * bp[i]])
    edge = (j == 0) | (j == c.shape[1] - 1)  # cut by the side of the view: its centroid drifts
    return xyz, _groups(c)[i, j], edge


def _groups(pooled: np.ndarray) -> np.ndarray:
    """Connected surfaces of the pooled depth image: neighbouring returns whose depths differ
    by less than 0.3 m + 5 % are one surface. The graph is labelled as an image of twice the
    resolution whose odd pixels are its edges (`scipy.ndimage.label`, 4-connected)."""
    valid = np.isfinite(pooled)
    h, w = pooled.shape
    with np.errstate(invalid="ignore"):
        near = np.fmin(pooled[:, 1:], pooled[:, :-1])
        dh = (np.abs(pooled[:, 1:] - pooled[:, :-1]) < 0.3 + 0.05 * near) & valid[:, 1:] & valid[:, :-1]
        near = np.fmin(pooled[1:], pooled[:-1])
        dv = (np.abs(pooled[1:] - pooled[:-1]) < 0.3 + 0.05 * near) & valid[1:] & valid[:-1]
    g = np.zeros((2 * h - 1, 2 * w - 1), dtype=bool)
    g[::2, ::2] = valid
    g[::2, 1::2] = dh
    g[1::2, ::2] = dv
    lab, _ = ndimage.label(g)
    return lab[::2, ::2] - 1


def _point_path(xyz: np.ndarray, path: np.ndarray):
    """(distance to the polyline, arclength of the nearest point on it) per point."""
    if len(path) < 2 or len(xyz) == 0:
        return np.full(len(xyz), np.inf), np.zeros(len(xyz))
    a, b = path[:-1], path[1:]
    ab = b - a
    L = np.linalg.norm(ab, axis=1)
    cum = np.concatenate([[0.0], np.cumsum(L)])[:-1]
    ap = xyz[:, None, :] - a[None]
    u = np.clip(np.einsum("nsj,sj->ns", ap, ab) / np.maximum(L * L, 1e-12), 0.0, 1.0)
    q = a[None] + u[..., None] * ab[None]
    dist = np.linalg.norm(xyz[:, None, :] - q, axis=2)
    k = dist.argmin(axis=1)
    n = np.arange(len(xyz))
    return dist[n, k], cum[k] + u[n, k] * L[k]


def _segment_points_clear(p0: np.ndarray, p1: np.ndarray, pts: np.ndarray, need: np.ndarray) -> bool:
    """Whether every segment p0[i] → p1[i] keeps ``need`` (per point) from every point."""
    if len(pts) == 0:
        return True
    for a, b in zip(p0, p1, strict=True):
        ab = b - a
        L2 = float(ab @ ab)
        u = np.clip(((pts - a) @ ab) / max(L2, 1e-12), 0.0, 1.0)
        d = np.linalg.norm(pts - (a + u[:, None] * ab), axis=1)
        if np.any(d < need):
            return False
    return True


def _path_at(path: np.ndarray, s: float) -> tuple[np.ndarray, int]:
    """The point at arclength s of a polyline and the index of the vertex after it."""
    L = np.linalg.norm(np.diff(path, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(L)])
    if s >= cum[-1]:
        return path[-1].copy(), len(path) - 1
    k = int(np.searchsorted(cum, s, side="right") - 1)
    w = (s - cum[k]) / max(L[k], 1e-12)
    return path[k] + w * (path[k + 1] - path[k]), k + 1


# --------------------------------------------------------------------------- the onboard brain


class Onboard:
    """What runs on the vehicle: perception, tracking and the decision (frames only)."""

    def __init__(self, scenario, checker, vehicle, camera: CameraSpec, options: LoopOptions,
                 energy_cost=None):
        self.sc = scenario
        self.checker = checker
        self.vehicle = vehicle
        self.cam = camera
        self.opt = options
        self.c = float(scenario.uav.clearance)
        self.tracks: list[_Track] = []
        self.energy_cost = energy_cost
        self.decision_ms: list[float] = []

    # -- moving obstacles --------------------------------------------------------------------

    def track(self, pts: Points, t: float) -> list[_Track]:
        """Update the constant-velocity tracks with this frame's small groups; the movers."""
        groups = []
        xyz, owner, edge = coarse_points(pts)
        if len(xyz):
            order = np.argsort(owner, kind="stable")
            so = owner[order]
            starts = np.flatnonzero(np.r_[True, so[1:] != so[:-1]])
            size = np.diff(np.r_[starts, len(so)])
            xy = xyz[order, :2]
            ext = (np.maximum.reduceat(xy, starts, axis=0) - np.minimum.reduceat(xy, starts, axis=0)).max(axis=1)
            cut = np.maximum.reduceat(edge[order].astype(np.int8), starts) > 0
            # partly out of view (cut): its centroid would drift, it is not tracked
            scene = self.checker.scene
            for g in np.flatnonzero((size >= 2) & ~cut & (ext <= MAX_MOVER_M)):
                p = xyz[order[starts[g]:starts[g] + size[g]]]
                if len(scene):  # a surface of a mapped solid does not move
                    lam = np.linalg.norm(p - pts.origin, axis=1)
                    band = 0.3 + 3.0 * self.cam.noise * lam**2 + 2 * POOL * lam / self.cam.focal_px
                    if np.median(scene.point_clearance(p) - band) < 0:
                        continue
                groups.append(p)
        new: list[_Track] = []
        used = set()
        for p in groups:
            c = p.mean(axis=0)
            rad = float(np.max(np.linalg.norm(p[:, :2] - c[:2], axis=1))) + VOXEL_M
            best, bd = None, np.inf
            for k, tr in enumerate(self.tracks):
                if k in used:
                    continue
                dt = t - tr.t
                pred = tr.c[:2] + tr.v * dt
                dd = float(np.hypot(*(c[:2] - pred)))
                if dd < bd and dd < 1.0 + 3.0 * dt * max(1.0, float(np.hypot(*tr.v))):
                    best, bd = k, dd
            if best is None:
                new.append(_Track(c, np.zeros(2), t, 1, rad, p))
                continue
            used.add(best)
            tr = self.tracks[best]
            dt = max(t - tr.t, 1e-3)
            pred = tr.c[:2] + tr.v * dt
        # α-β filter (α 0.5, β 0.3 / dt)
            r = c[:2] - pred
            cxy = pred + 0.5 * r
            v = tr.v + (0.3 / dt) * r
            new.append(_Track(np.array([cxy[0], cxy[1], c[2]]), v, t, tr.hits + 1, rad, p))
        # keep unmatched tracks for a second
        for k, tr in enumerate(self.tracks):
            if k not in used and t - tr.t < 1.0:
                new.append(tr)
        self.tracks = new
        return [tr for tr in new if tr.hits >= 5 and float(np.hypot(*tr.v)) > MOVING_MPS
                and tr.t == t]

    # -- the block test ----------------------------------------------------------------------

    def blocked(self, pts: Points, path: np.ndarray, movers, t: float, speed: float):
        """(path distance of the first block or None, its forward t, index mask of the
        blocking points, mover conflict) on the remaining path."""
        if len(pts.xyz) == 0 or len(path) < 2:
            return None
        need = self.c + pts.pad + MARGIN_M
        # only the points in the path's box grown by the largest reach can be near it
        lo = path.min(axis=0) - float(need.max())
        hi = path.max(axis=0) + float(need.max())
        cand = np.flatnonzero(np.all((pts.xyz >= lo) & (pts.xyz <= hi), axis=1))
        dist = np.full(len(pts.xyz), np.inf)
        arc = np.zeros(len(pts.xyz))
        if len(cand):
            dist[cand], arc[cand] = _point_path(pts.xyz[cand], path)
        hit = dist < need
        scene = self.checker.scene
        if hit.any() and len(scene):
            # points the map explains (within the noise of a mapped solid's surface): the plan
            # already keeps its clearance from them
            k = np.flatnonzero(hit)
            lam = pts.t[k]
            band = 3.0 * self.cam.noise * lam**2 + pts.pad[k] + 0.05
            hit[k[scene.point_clearance(pts.xyz[k]) < band]] = False
        d_block, t_block = None, None
        if int(hit.sum()) >= MIN_POINTS:
            k = np.flatnonzero(hit)
            order = k[np.argsort(arc[k])]
            j = order[MIN_POINTS - 1]
            d_block, t_block = float(arc[j]), float(pts.t[j])
        # movers: the path sampled in time at the current/cruise speed
        v = max(speed, 1.0)
        for m in movers:
            s, pos, bad = self._conflicts(path, m, v)
            if bad.any():
                i0 = int(np.argmax(bad))
                if d_block is None or s[i0] < d_block:
                    d_block = float(s[i0])
                    t_block = float(max((pos[i0, :2] - pts.origin[:2]) @ pts.fw, 0.5))
        if d_block is None:
            return None
        return d_block, t_block

    # -- the decision ------------------------------------------------------------------------

    def _occupancy(self, frame: Frame, pts: Points, t_block: float, z0: float, extra) -> Heatmap:
        sub_w = frame.width / (2 * frame.cols)
        sub_h = frame.height / (2 * frame.rows)
        reach = self.c + MARGIN_M + 2 * POOL * t_block / self.cam.focal_px  # coarse movers' pixels
        mi, mj = math.ceil(reach / sub_h) + 1, math.ceil(reach / sub_w) + 1
        R, C = 2 * frame.rows + 2 * mi, 2 * frame.cols + 2 * mj
        grid = np.zeros((R, C), dtype=bool)
        sel = (pts.t <= t_block + HOLD_SPAN_M) & (pts.t > 0)
        s = np.concatenate([pts.s[sel], extra[:, 0]]) if len(extra) else pts.s[sel]
        z = np.concatenate([pts.xyz[sel, 2], extra[:, 1]]) if len(extra) else pts.xyz[sel, 2]
        col = np.floor((s + frame.width / 2.0) / sub_w).astype(np.int64) + mj
        row = np.floor((frame.h_max - z) / sub_h).astype(np.int64) + mi
        ok = (col >= 0) & (col < C) & (row >= 0) & (row < R)
        grid[row[ok], col[ok]] = True
        di = np.arange(-mi - 1, mi + 2)
        dj = np.arange(-mj - 1, mj + 2)
        gi = np.maximum(np.abs(di) - 1, 0)[:, None] * sub_h
        gj = np.maximum(np.abs(dj) - 1, 0)[None, :] * sub_w
        struct = np.hypot(gi, gj) < reach
        grown = ndimage.binary_dilation(grid, structure=struct)
        sub = grown[mi:mi + 2 * frame.rows, mj:mj + 2 * frame.cols].astype(np.float64)
        # what the camera does not see on P is occupied (never fly on blind)
        half_v = t_block * math.tan(math.radians(self.cam.vfov_deg) / 2.0)
        half_h = t_block * math.tan(math.radians(self.cam.hfov_deg) / 2.0)
        zc = frame.h_max - (np.arange(2 * frame.rows) + 0.5) * sub_h
        sc = (np.arange(2 * frame.cols) + 0.5) * sub_w - frame.width / 2.0
        unseen_r = (zc + sub_h / 2 > z0 + half_v) | (zc - sub_h / 2 < z0 - half_v)
        unseen_c = (sc + sub_w / 2 > half_h) | (sc - sub_w / 2 < -half_h)
        sub[unseen_r, :] = 1.0
        sub[:, unseen_c] = 1.0
        values = sub.reshape(frame.rows, 2, frame.cols, 2).mean(axis=(1, 3))
        return Heatmap(frame=frame, values=values, sub=sub)

    def targets(self, pts: Points, t_block: float, z0: float, movers, t: float, speed: float):
        """Targets (s, z) in order of preference, and the decision (or None). The plane P lies
        at the block, but never nearer than `MIN_PLANE_M` (a frame a metre away is narrower
        than the room to move in)."""
        sc = self.sc
        t_block = max(t_block, MIN_PLANE_M)
        b = 2.0 * t_block * math.tan(math.radians(self.cam.hfov_deg) / 2.0)
        try:
            frame = make_frame(b, sc.frame.h_min, sc.frame.h_max, sc.uav.width, sc.uav.height)
        except Exception:
            return [], None
        extra = self._mover_points(pts, movers, t_block, speed)

        def render(fr):
            return self._occupancy(fr, pts, t_block, z0, extra)

        heat = render(frame)
        out: list[tuple[float, float]] = []
        decision = None
        zc = min(max(z0, frame.h_min), frame.h_max)
        if self.opt.policy == "eaoa":
            objective = None
            if self.opt.objective == "energy" and self.energy_cost is not None:
                from eaoa.avoidance.objective import energy_objective

                objective = energy_objective(self.energy_cost)
            decision = decide(heat, 0.5 * frame.width, zc, strategy=self.opt.strategy,
                              objective=objective, render=render,
                              max_growth=max(sc.frame.max_growth, 0),
                              max_altitude=sc.uav.max_altitude)
            if decision.found and decision.offset is not None:
                ds, dz = decision.offset
                out.append((float(ds), float(zc + dz)))
        if self.opt.policy in ("eaoa", "sidestep"):
            out.extend(self._sidesteps(heat, zc))
        return out, decision

    def _sidesteps(self, heat: Heatmap, z: float) -> list[tuple[float, float]]:
        """The nearest free lateral windows at altitude z, right and left (2-D sidestep)."""
        fr = heat.frame
        sub = heat.sub
        sh = fr.height / (2 * fr.rows)
        sw = fr.width / (2 * fr.cols)
        r = int(np.clip(math.floor((fr.h_max - z) / sh - 1.0), 0, 2 * fr.rows - 2))
        band = sub[r:r + 2].max(axis=0)
        free = (band[:-1] == 0) & (band[1:] == 0)  # a 2-sub-cell wide window starting at j
        centre = (np.arange(len(free)) + 1.0) * sw - fr.width / 2.0
        ok = np.flatnonzero(free)
        if len(ok) == 0:
            return []
        zz = fr.h_max - (r + 1.0) * sh
        right = ok[centre[ok] >= 0]
        left = ok[centre[ok] < 0]
        cands = []
        if len(right):
            cands.append((float(centre[right[0]]), zz))
        if len(left):
            cands.append((float(centre[left[-1]]), zz))
        cands.sort(key=lambda c: abs(c[0]))
        return cands

    def _mover_points(self, pts: Points, movers, t_block: float, speed: float) -> np.ndarray:
        """(K, 2) (s, z) of the movers where they will be while the vehicle passes: each one's
        points, and its disc of the radius `movers_clear` keeps (so that a free window of the
        heatmap is one the prediction check accepts), every 0.1 m."""
        if not movers:
            return np.empty((0, 2))
        v = max(speed, 1.0)
        out = []
        for m in movers:
            t_pass = t_block / v
            z0, z1 = float(m.pts[:, 2].min()), float(m.pts[:, 2].max())
            big = m.radius + 0.3 + 2 * MARGIN_M - self.c  # the heatmap grows it by c itself
            zs = np.linspace(z0, z1, max(int((z1 - z0) / 0.1) + 1, 2))
            for tt in np.linspace(max(t_pass - 1.5, 0.0), t_pass + 1.5, 7):
                q = m.pts[:, :2] + m.v[None] * tt
                s = (q - pts.origin[:2]) @ pts.rt
                out.append(np.column_stack([s, m.pts[:, 2]]))
                sc = float((m.c[:2] + m.v * tt - pts.origin[:2]) @ pts.rt)
                ss = np.linspace(sc - big, sc + big, max(int(2 * big / 0.1) + 1, 2))
                g = np.stack(np.meshgrid(ss, zs), axis=-1).reshape(-1, 2)
                out.append(g)
        return np.vstack(out)

    def _conflicts(self, path: np.ndarray, m: _Track, v: float, reach: float | None = None):
        """(arclength, position, conflict) of the path sampled every ~0.3 m, flown at v: a
        conflict where the mover's predicted position, at any time within ± `TIME_SLACK_S` of
        the vehicle's (it slows in corners), comes within clearance + margins."""
        L = np.linalg.norm(np.diff(path, axis=0), axis=1)
        total = float(min(L.sum(), self.cam.range_m if reach is None else reach))
        s = np.linspace(0.0, total, max(int(total / 0.3), 2))
        cum = np.concatenate([[0.0], np.cumsum(L)])
        k = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(L) - 1)
        w = ((s - cum[k]) / np.maximum(L[k], 1e-12))[:, None]
        pos = path[k] + w * (path[k + 1] - path[k])
        tt = s / v
        bad = np.zeros(len(s), dtype=bool)
        dz = np.abs(pos[:, 2] - m.c[2])
        for slack in np.linspace(-TIME_SLACK_S, TIME_SLACK_S, 5):
            pred = m.c[:2][None] + m.v[None] * np.maximum(tt + slack, 0.0)[:, None]
            gap = np.hypot(*(pos[:, :2] - pred).T) - m.radius
            bad |= (gap < self.c + 2 * MARGIN_M + 0.3) & (dz < m.radius + self.c + 1.0)
        return s, pos, bad

    def movers_clear(self, route_pts: np.ndarray, movers, speed: float) -> bool:
        """Whether the new path, flown at ``speed``, keeps clear of every mover's prediction."""
        v = max(speed, 1.0)
        return not any(self._conflicts(route_pts, m, v, reach=3 * self.cam.range_m)[2].any()
                       for m in movers)


# --------------------------------------------------------------------------- the closed loop


@dataclass
class Flown:
    """What the loop produced."""

    samples: np.ndarray
    power: np.ndarray
    events: list[Replan] = field(default_factory=list)
    frames: list[DepthFrame] = field(default_factory=list)
    decision_ms: list[float] = field(default_factory=list)
    completed: bool = True
    warnings: list[str] = field(default_factory=list)
    n_frames: int = 0


def fly_closed_loop(route: Route, world, onboard: Onboard, vehicle, payload: float,
                    camera: CameraSpec, rng: np.random.Generator, *, keep_frames: int = 12
                    ) -> Flown:
    """Fly ``route`` (world coordinates, from home on the ground) closed-loop in ``world``.

    State: the *plan* (the route the vehicle means to fly; replaced by every detour) and the
    *segment* being flown (the plan, or a brake to a stop); when a brake has ended, the vehicle
    hovers until a frame shows a safe way on."""
    opt = onboard.opt
    cruise = float(np.max(route.speed)) if len(route.speed) else vehicle.cruise_speed
    plan = route
    seg = _Segment(route, vehicle, payload, 0.0)
    mode = "plan"  # "plan" | "brake" | "hover"
    j_saved = 1  # the plan's next vertex while braking or hovering
    dt = 1.0 / camera.rate_hz
    t = 0.0
    t_flown = 0.0  # samples of the current segment are flown from here
    parts, powers = [], []
    out = Flown(np.empty((0, 4)), np.empty(0))
    yaw = seg.heading(0, 0.0)
    hover_at = np.zeros(3)
    hover_since = 0.0
    hover_power = _hover_power(vehicle, payload)
    aborted = False

    def close(upto: float) -> None:
        if mode == "hover":
            a, b = _hover_samples(hover_at, t_flown, upto, hover_power)
        else:
            a, b = seg.flown(t_flown, upto)
        parts.append(a)
        powers.append(b)

    finished = False
    while t <= opt.max_time_s:
        if mode != "hover":
            p, v, leg = seg.at(t)
            yaw = seg.heading(leg, yaw)
            if seg.done(t):
                t_end = seg.end - seg.tau0 + seg.t0
                end = seg.xyz[-1].copy()
                if mode == "plan" and end[2] <= 1e-6:  # touch-down: the flight is over
                    close(math.inf)
                    finished = True
                    break
                if mode == "plan":  # a plan that ends in the air (cannot happen): hover there
                    j_saved = len(plan.points) - 1
                close(t_end)
                mode, hover_at, hover_since, t_flown = "hover", end, t_end, t_end
                p, v, leg = hover_at, 0.0, -1
            j = leg + 1 if mode == "plan" else j_saved
        else:
            p, v, j = hover_at, 0.0, j_saved
        frame = DepthFrame(Pose(np.asarray(p, dtype=float), yaw, t),
                           sensor(render_depth(camera, p, yaw, world.placed(t)), camera, rng), camera)
        out.n_frames += 1
        act = None
        if p[2] > 0.5 and not aborted:  # airborne on the mission: sense and decide
            act = _step(onboard, plan, j, frame, np.asarray(p, dtype=float), v, t,
                        mode == "hover", cruise, brake_only=(mode == "brake"))
        if act is not None:
            kind, (new_route, note, ms) = act
            if ms > 0:
                out.decision_ms.append(ms)
            if kind in ("detour", "brake", "resume"):
                close(t)
                seg_new = _Segment(new_route, vehicle, payload, t, 0.0)
                if v > 1e-3 and kind != "resume":  # enter it where the vehicle is, at speed v
                    # (the end of its virtual lead-in; a lead-in too short to keep was dropped)
                    head = min(len(seg_new.tau), 400)
                    k = int(np.argmin(np.linalg.norm(seg_new.xyz[:head] - np.asarray(p), axis=1)))
                    seg_new.tau0 = float(seg_new.tau[k])
                seg, t_flown = seg_new, t
                if kind == "brake":
                    if mode == "plan":
                        j_saved = j
                    mode, hover_since = "brake", t
                else:
                    plan, mode = new_route, "plan"
                if kind != "resume":
                    out.events.append(Replan("hover" if kind == "brake" else "detour", t,
                                             tuple(map(float, p)), note, ms, out.n_frames - 1))
                    if len(out.frames) < keep_frames:
                        out.frames.append(frame)
            elif kind == "hover" and t - hover_since > opt.hover_limit_s:
                # give up: fly home at the return altitude and land
                close(t)
                home = route.points[0]
                alt = max(float(hover_at[2]), float(vehicle.rtl_alt))
                back = np.array([hover_at, [hover_at[0], hover_at[1], alt], [home[0], home[1], alt],
                                 [home[0], home[1], 0.0]])
                back = back[np.r_[True, np.linalg.norm(np.diff(back, axis=0), axis=1) > 0.05]]
                n = len(back)
                r = _route(back, stop=np.ones(n, bool), hold=np.zeros(n), radius=np.zeros(n),
                           speed=np.full(n - 1, cruise), climb=np.full(n - 1, vehicle.climb_speed),
                           descent=np.full(n - 1, vehicle.descent_speed), phase=np.full(n - 1, 2),
                           waypoint=np.zeros(n, bool))
                plan = r
                seg, t_flown, mode, aborted = _Segment(r, vehicle, payload, t), t, "plan", True
                out.events.append(Replan("abort", t, tuple(map(float, p)),
                                         f"no safe way on after {opt.hover_limit_s:g} s of hover: "
                                         "the mission is abandoned, flying home", 0.0,
                                         out.n_frames - 1))
                out.warnings.append(out.events[-1].note)
                out.completed = False
        t += dt
    if not finished:
        out.completed = False
        out.warnings.append(f"the flight did not end within {opt.max_time_s:g} s")
        close(t)
    samples = np.vstack([p for p in parts if len(p)])
    power = np.concatenate([p for p in powers if len(p)])
    order = np.argsort(samples[:, 0], kind="stable")
    samples, power = samples[order], power[order]
    keep = np.concatenate([[True], np.diff(samples[:, 0]) > 1e-9])
    out.samples, out.power = samples[keep], power[keep]
    return out


def _hover_power(vehicle, payload: float) -> float:
    from eaoa.flight.power import power_w

    return float(power_w(vehicle, payload, 0.0, 0.0, 0.0))


def _hover_samples(p: np.ndarray, t0: float, t1: float, power: float):
    ts = np.arange(t0, t1 - 1e-9, SAMPLE_DT)
    if len(ts) == 0:
        return np.empty((0, 4)), np.empty(0)
    return np.column_stack([ts, np.tile(p, (len(ts), 1))]), np.full(len(ts), power)


def _remaining(plan: Route, j: int, p: np.ndarray) -> np.ndarray:
    """The remaining planned path: from p through the plan's vertices from j on."""
    return np.vstack([p[None], plan.points[min(j, len(plan.points) - 1):]])


def _step(onboard: Onboard, plan: Route, j: int, frame: DepthFrame, p, v, t, hovering, cruise,
          brake_only: bool = False):
    """The decision of one frame: None (fly on) or (kind, (route, note, ms)) with kind
    "detour" (a new plan), "brake" (stop and hover), "resume" (the plan again, from rest) or
    "hover" (keep hovering)."""
    t_start = time.perf_counter()
    try:
        return _decide_frame(onboard, plan, j, frame, p, v, t, hovering, cruise, brake_only,
                             t_start)
    finally:
        onboard.decision_ms.append((time.perf_counter() - t_start) * 1e3)


def _decide_frame(onboard, plan, j, frame, p, v, t, hovering, cruise, brake_only, t_start):
    vehicle, cam, c = onboard.vehicle, onboard.cam, onboard.c
    pts = pooled_points(frame)
    movers = onboard.track(pts, t)
    if brake_only:
        return None
    path = _remaining(plan, j, p)
    found = onboard.blocked(pts, path, movers, t, v if not hovering else cruise)
    d_stop = stopping_distance(v, vehicle, cam.rate_hz)

    def ms() -> float:
        return (time.perf_counter() - t_start) * 1e3

    if found is None:
        if hovering:  # the way is clear again: fly on from rest
            r = _drop_short(_splice(plan, 0, p[None], np.array([True]), j, vehicle, cruise))
            return "resume", (r, "", ms())
        return None
    d_block, t_block = found
    if not hovering and d_block - c - MARGIN_M > d_stop + DECIDE_BUFFER_M:
        return None  # not yet: decide on a closer view
    heading = np.array([math.cos(frame.pose.yaw), math.sin(frame.pose.yaw)])
    ph = int(plan.phase[min(max(j - 1, 0), len(plan.phase) - 1)])
    if not hovering and d_block - c < d_stop:
        note = (f"obstacle {d_block:.1f} m ahead, inside the stopping distance {d_stop:.1f} m + "
                f"clearance {c:g} m: no decision in time, braking to a hover")
        log.warning(note)
        return "brake", (_brake_route(p, v, heading, ph, vehicle, cruise, path), note, ms())
    opt = onboard.opt
    cands = []
    if opt.policy != "hover":
        cands, _ = onboard.targets(pts, max(t_block, 0.5), float(p[2]), movers, t, max(v, 1.0))
    for s_t, z_t in cands:
        r = _detour(onboard, plan, j, p, v, heading, t_block, s_t, z_t, pts, movers, cruise)
        if r is not None:
            return "detour", (r, f"S = ({s_t:+.2f} m, {z_t:.2f} m) at {t_block:.1f} m ahead", ms())
    if hovering:
        return "hover", (None, "no safe decision yet", ms())
    note = (f"obstacle {d_block:.1f} m ahead: no safe detour from this frame, braking to a hover"
            if opt.policy != "hover" else f"obstacle {d_block:.1f} m ahead: stop and hover")
    return "brake", (_brake_route(p, v, heading, ph, vehicle, cruise, path), note, ms())


def _lead_in(p: np.ndarray, v: float, heading: np.ndarray, vehicle) -> np.ndarray | None:
    """The virtual start behind p from which the S-curve reaches speed v at p."""
    if v <= 1e-3:
        return None
    d = float(_ramp_dist(0.0, v, vehicle.accel, vehicle.jerk))
    return np.array([p[0] - heading[0] * d, p[1] - heading[1] * d, p[2]])


def _brake_route(p, v, heading, ph, vehicle, cruise, path: np.ndarray | None = None) -> Route:
    """From p at speed v to a stop along the remaining planned ``path`` (checked free up to the
    block; an autopilot brakes along its path), else straight on."""
    d = float(_ramp_dist(v, 0.0, vehicle.accel, vehicle.jerk)) if v > 1e-3 else 0.0
    if path is not None and len(path) >= 2 and d > 0:
        L = np.linalg.norm(np.diff(path, axis=0), axis=1)
        cum = np.concatenate([[0.0], np.cumsum(L)])
        q, k = _path_at(path, d)
        along = [path[i] for i in range(1, k) if cum[i] < d]
        ahead = np.vstack([p, *along, q]) if d < cum[-1] else path
    else:
        ahead = np.vstack([p, [p[0] + heading[0] * d, p[1] + heading[1] * d, p[2]]])
    back = _lead_in(p, v, heading, vehicle)
    P = np.vstack([back, ahead]) if back is not None else ahead
    P = P[np.r_[True, np.linalg.norm(np.diff(P, axis=0), axis=1) > 1e-3]]
    if len(P) < 2:
        P = np.vstack([p, p + np.array([heading[0], heading[1], 0.0]) * 1e-2])
    n = len(P)
    stop = np.zeros(n, bool)
    stop[0] = stop[-1] = True
    return _route(P, stop=stop, hold=np.zeros(n), radius=np.full(n, vehicle.corner_radius),
                  speed=np.full(n - 1, max(cruise, v)), climb=np.full(n - 1, vehicle.climb_speed),
                  descent=np.full(n - 1, vehicle.descent_speed), phase=np.full(n - 1, ph),
                  waypoint=np.zeros(n, bool))


def _detour(onboard: Onboard, plan: Route, j: int, p, v, heading, t_block, s_t, z_t,
            pts: Points, movers, cruise) -> Route | None:
    """The new plan through S = (s_t, z_t) on P back onto the remaining mission, or None when a
    leg of it fails the checks. Flown from speed v: straight on for the braking distance (so
    the vehicle could still stop), to S before the block, S held past it, back onto the plan."""
    vehicle, c, uw = onboard.vehicle, onboard.c, onboard.sc.uav.width
    rt = np.array([heading[1], -heading[0]])
    d_straight = float(_ramp_dist(v, 0.0, vehicle.accel, vehicle.jerk)) if v > 1e-3 else 0.0
    t_in = max(t_block - c - MARGIN_M - 0.5 * uw, 0.3)
    # the far side of what blocks: the points within the corridor of the straight track
    near_track = (np.abs(pts.s) < c + uw) & (pts.t >= t_block - 0.5) & (pts.t <= t_block + HOLD_SPAN_M)
    t_far = float(pts.t[near_track].max()) if near_track.any() else t_block
    t_out = max(t_far, t_block) + DEPTH_GUESS_M + c + MARGIN_M + 0.5 * uw
    vv = max(v, cruise)
    for m in movers:  # hold S until each mover coming along the track has passed
        a0 = float((m.c[:2] - p[:2]) @ heading)
        closing = vv - float(m.v @ heading)
        if a0 > 0 and closing > 0.1:
            tau = (a0 + m.radius + c + 1.0) / closing + TIME_SLACK_S
            t_out = max(t_out, min(vv * tau, 3 * onboard.cam.range_m))

    def at(tt, s, z):
        return np.array([p[0] + heading[0] * tt + rt[0] * s, p[1] + heading[1] * tt + rt[1] * s, z])

    entry, exit_ = at(t_in, s_t, z_t), at(t_out, s_t, z_t)
    remaining = _remaining(plan, j, p)
    L = np.linalg.norm(np.diff(remaining, axis=0), axis=1)
    total = float(L.sum())
    s_join = t_out + max(abs(s_t), abs(z_t - p[2]), 1.0)
    if s_join >= total:
        join, k = remaining[-1].copy(), len(remaining) - 1
    else:
        join, k = _path_at(remaining, s_join)
    j_old = min(j + k - 1, len(plan.points) - 1)  # the plan's vertex after the join
    straight = at(d_straight, 0.0, p[2]) if d_straight > 0 and t_in > d_straight + 0.3 else None
    head = [x for x in (p, straight, entry, exit_) if x is not None]
    new_pts = np.vstack([*head, join])
    # every new leg: the frame's points, the onboard map, the moving obstacles
    need = c + pts.pad + MARGIN_M
    if not _segment_points_clear(new_pts[:-1], new_pts[1:], pts.xyz, need):
        return None
    if not bool(onboard.checker.segments_ok(new_pts[:-1], new_pts[1:]).all()):
        return None
    nxt = plan.points[j_old:j_old + 1]
    if not onboard.movers_clear(np.vstack([new_pts, nxt]), movers, max(v, cruise)):
        return None
    back = _lead_in(p, v, heading, vehicle)
    hp = [x for x in (back, *head) if x is not None]
    head_stop = np.zeros(len(hp), bool)
    head_stop[0] = True
    r = _splice(plan, j - 1, np.vstack(hp), head_stop, j_old, vehicle, cruise, tail_point=join,
                passing=1 if back is not None else None)
    return _drop_short(r)
