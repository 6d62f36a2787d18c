"""What runs on the vehicle in the onboard loop (SPEC §19): tracking, the block test and the
decision, from the points of a depth frame (`eaoa.online.perception`) and the onboard map.

1. **block test** — a point within ``clearance`` + pad of the remaining planned path blocks it
   at the path distance of its projection; moving obstacles (see 3.) block where the path and
   their predicted positions meet (`Onboard.blocked`);
2. **decision** — the frontal heatmap Γ on the plane P through the block, perpendicular to the
   heading (frame width 2·t·tan(HFOV/2), what the camera sees there; the scenario's frame band
   h_min…h_max; what the camera does not see there is occupied): every point ahead up to
   `HOLD_SPAN_M` beyond the block, projected on P and grown by the clearance. The method's
   decision (`eaoa.avoidance.decide`: ``paper`` or ``optimal``, objective ``nearest`` or
   ``energy``; the frame grows from the same points) gives S = (s, z), then the 2-D sidesteps
   left and right (`Onboard.targets`);
3. **moving obstacles** — the points are grouped in `VOXEL_M` voxels, connected, and each small
   group (≤ `MAX_MOVER_M` across) is tracked over the frames by a constant-velocity (α-β)
   filter; a track faster than `MOVING_MPS` is moving: its points are avoided where they will
   be when the vehicle passes (the path sampled in time at the cruise speed).

When to decide and how a decision is flown is the loop's (`eaoa.online.loop`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from eaoa.avoidance.decide import decide
from eaoa.flight.scurve import ramp_dist, ramp_time
from eaoa.frontal.frame import make_frame
from eaoa.frontal.types import Frame, Heatmap, cell_means
from eaoa.online.perception import POOL, Points, Track, coarse_points, point_path
from eaoa.online.types import CameraSpec

__all__ = ["HOLD_SPAN_M", "MARGIN_M", "TIME_SLACK_S", "LoopOptions", "Onboard", "grow"]

HOLD_SPAN_M = 4.0  #: what lies this far beyond the block is in the decision's heatmap [m]
MARGIN_M = 0.1  #: kept beyond the clearance by every check [m]
MAX_MOVER_M = 4.0  #: groups of points wider (x or y) than this are not tracked as movers [m]
MOVING_MPS = 0.6  #: a track faster than this is a moving obstacle [m/s]
VOXEL_M = 0.5  #: voxel of the grouping of points [m]
MIN_PLANE_M = 3.0  #: the decision's plane P is never nearer than this [m]
TIME_SLACK_S = 0.5  #: a mover is avoided where it may be this long before/after the vehicle [s]
MIN_POINTS = 2  #: pooled points needed to call a block (a lone noisy return is not one)


def grow(grid: np.ndarray, sub_h: float, sub_w: float, reach: float) -> np.ndarray:
    """``grid`` (sub-cells sub_h × sub_w [m] on the plane P) grown by ``reach`` [m]: a sub-cell
    is occupied when some occupied one lies within one sub-cell (each axis) plus ``reach`` of it
    — the dilation by the structuring element {(i, j): hypot((|i| − 1)⁺·sub_h, (|j| − 1)⁺·sub_w)
    < reach}, done as the 3 × 3 box (shifts) then the disc, the disc by the Euclidean distance
    transform with the sub-cells' sampling (`scipy.ndimage.distance_transform_edt`): the same
    cells as `scipy.ndimage.binary_dilation` by that element, in a third of its time."""
    box = grid.copy()
    box[1:] |= grid[:-1]
    box[:-1] |= grid[1:]
    out = box.copy()
    out[:, 1:] |= box[:, :-1]
    out[:, :-1] |= box[:, 1:]
    if not out.any():
        return out
    return ndimage.distance_transform_edt(~out, sampling=(sub_h, sub_w)) < reach


@dataclass(frozen=True)
class LoopOptions:
    """How the onboard loop flies: ``policy`` "eaoa" (the method's decision), "sidestep" or
    "hover"; the method's ``strategy`` and ``objective``."""

    policy: str = "eaoa"
    strategy: str = "paper"
    objective: str = "nearest"
    hover_limit_s: float = 20.0
    max_time_s: float = 3600.0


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
        self.tracks: list[Track] = []
        self.energy_cost = energy_cost
        self.decision_ms: list[float] = []

    # -- moving obstacles --------------------------------------------------------------------

    def track(self, pts: Points, t: float) -> list[Track]:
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
        new: list[Track] = []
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
                new.append(Track(c, np.zeros(2), t, 1, rad, p))
                continue
            used.add(best)
            tr = self.tracks[best]
            dt = max(t - tr.t, 1e-3)
            pred = tr.c[:2] + tr.v * dt
        # α-β filter (α 0.5, β 0.3 / dt)
            r = c[:2] - pred
            cxy = pred + 0.5 * r
            v = tr.v + (0.3 / dt) * r
            new.append(Track(np.array([cxy[0], cxy[1], c[2]]), v, t, tr.hits + 1, rad, p))
        # keep unmatched tracks for a second
        for k, tr in enumerate(self.tracks):
            if k not in used and t - tr.t < 1.0:
                new.append(tr)
        self.tracks = new
        return [tr for tr in new if tr.hits >= 5 and float(np.hypot(*tr.v)) > MOVING_MPS
                and tr.t == t]

    # -- the block test ----------------------------------------------------------------------

    def blocked(self, pts: Points, path: np.ndarray, movers, t: float, speed: float,
                v0: float | None = None):
        """(path distance of the first block, its forward t) on the remaining path, or None;
        the path flown at ``speed`` from the vehicle's speed ``v0`` (default ``speed``) for
        the movers."""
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
            dist[cand], arc[cand] = point_path(pts.xyz[cand], path)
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
        # movers: the path sampled in time, flown from v0 to the speed
        v = max(speed, 1.0)
        for m in movers:
            s, pos, bad = self._conflicts(path, m, v, v0=v0)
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
        grown = grow(grid, sub_h, sub_w, reach)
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
        return Heatmap(frame=frame, values=cell_means(sub), sub=sub)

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

    def _conflicts(self, path: np.ndarray, m: Track, v: float, reach: float | None = None,
                   v0: float | None = None):
        """(arclength, position, conflict) of the path sampled every ~0.3 m, flown at v from
        speed v0 (default v; `arrival`): a conflict where the mover's predicted position, at
        any time within ± `TIME_SLACK_S` of the vehicle's (it slows in corners), comes within
        clearance + margins."""
        L = np.linalg.norm(np.diff(path, axis=0), axis=1)
        total = float(min(L.sum(), self.cam.range_m if reach is None else reach))
        s = np.linspace(0.0, total, max(int(total / 0.3), 2))
        cum = np.concatenate([[0.0], np.cumsum(L)])
        k = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(L) - 1)
        w = ((s - cum[k]) / np.maximum(L[k], 1e-12))[:, None]
        pos = path[k] + w * (path[k + 1] - path[k])
        tt = arrival(s, v if v0 is None else v0, v, self.vehicle)
        bad = np.zeros(len(s), dtype=bool)
        dz = np.abs(pos[:, 2] - m.c[2])
        for slack in np.linspace(-TIME_SLACK_S, TIME_SLACK_S, 5):
            pred = m.c[:2][None] + m.v[None] * np.maximum(tt + slack, 0.0)[:, None]
            gap = np.hypot(*(pos[:, :2] - pred).T) - m.radius
            bad |= (gap < self.c + 2 * MARGIN_M + 0.3) & (dz < m.radius + self.c + 1.0)
        return s, pos, bad

    def movers_clear(self, route_pts: np.ndarray, movers, speed: float,
                     v0: float | None = None) -> bool:
        """Whether the new path, flown at ``speed`` from speed ``v0`` (default ``speed``),
        keeps clear of every mover's prediction."""
        v = max(speed, 1.0)
        return not any(self._conflicts(route_pts, m, v, reach=3 * self.cam.range_m, v0=v0)[2].any()
                       for m in movers)


def arrival(s: np.ndarray, v0: float, v: float, vehicle) -> np.ndarray:
    """Time [s] to fly the arclengths ``s`` [m] from speed ``v0`` settling at ``v`` [m/s]: the
    S-curve speed change of SPEC §13 (its duration and distance exact), at its mean
    acceleration within it, then at v. From rest this is later than s / v by about half the
    ramp's duration: a mover crossing the path is met then, not before."""
    v0 = min(max(float(v0), 0.0), v)
    if v - v0 < 1e-6:
        return s / v
    ramp_t = float(ramp_time(v - v0, vehicle.accel, vehicle.jerk))
    ramp_d = float(ramp_dist(v0, v, vehicle.accel, vehicle.jerk))
    a = (v - v0) / ramp_t
    inside = (np.sqrt(v0 * v0 + 2.0 * a * np.minimum(s, ramp_d)) - v0) / a
    return np.where(s <= ramp_d, inside, ramp_t + (s - ramp_d) / v)
