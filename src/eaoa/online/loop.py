"""The onboard loop of an online flight, from depth frames only (SPEC §19).

The vehicle flies the mission planned on the map along the flight model's trajectory (SPEC §13,
`eaoa.flight.trajectory`). At every camera frame (``rate_hz``) it renders the true world from its
pose (`eaoa.online.camera`), and onboard, from that frame alone:

1. **points** — the depth image min-pooled and back-projected (`eaoa.online.perception`);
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

from eaoa.flight.scurve import ramp_dist
from eaoa.flight.trajectory import Route, solve
from eaoa.online.camera import render_depth, sensor
from eaoa.online.onboard import HOLD_SPAN_M, MARGIN_M, TIME_SLACK_S, Onboard
from eaoa.online.perception import Points, path_at, pooled_points, segments_clear_of_points
from eaoa.online.types import CameraSpec, DepthFrame, Pose, Replan

__all__ = ["Flown", "fly_closed_loop", "stopping_distance"]

log = logging.getLogger(__name__)


DECIDE_BUFFER_M = 3.0  #: decide when the block is within d_stop + clearance + this [m]
DEPTH_GUESS_M = 2.0  #: the unseen depth of a blocking obstacle assumed by the detour [m]
SAMPLE_DT = 0.05  #: step of the flown samples [s]


def stopping_distance(v: float, vehicle, rate_hz: float) -> float:
    """Braking distance from speed v [m/s] to rest under the vehicle's S-curve limits, plus the
    distance flown during one frame of latency [m]."""
    if v <= 1e-6:
        return 0.0
    return _braking(v, vehicle) + v / rate_hz


def _braking(v: float, vehicle) -> float:
    """The S-curve's distance from speed v [m/s] to rest [m] (0 at rest)."""
    return float(ramp_dist(v, 0.0, vehicle.accel, vehicle.jerk)) if v > 1e-3 else 0.0


def _passed(path: np.ndarray, d: float) -> int:
    """How many vertices of ``path`` after its first lie less than ``d`` [m] along it: those
    that a brake over d along the path flies through."""
    cum = np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))
    return int(np.searchsorted(cum, d, side="left"))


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
                    if mode == "plan":  # the vertices the brake flies through are passed
                        j_saved = min(j + _passed(_remaining(plan, j, p), _braking(v, vehicle)),
                                      len(plan.points) - 1)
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
                plan = r = _home_route(hover_at, route.points[0], vehicle, cruise)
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
    out.samples, out.power = _in_time_order(parts, powers)
    return out


def _home_route(at: np.ndarray, home: np.ndarray, vehicle, cruise: float) -> Route:
    """The way home of an abandoned mission: from the hover point `at` up to the return
    altitude (or the hover's, if higher), home at `cruise` and down, stopping at each vertex."""
    alt = max(float(at[2]), float(vehicle.rtl_alt))
    back = np.array([at, [at[0], at[1], alt], [home[0], home[1], alt], [home[0], home[1], 0.0]])
    back = back[np.r_[True, np.linalg.norm(np.diff(back, axis=0), axis=1) > 0.05]]
    n = len(back)
    return _route(back, stop=np.ones(n, bool), hold=np.zeros(n), radius=np.zeros(n),
                  speed=np.full(n - 1, cruise), climb=np.full(n - 1, vehicle.climb_speed),
                  descent=np.full(n - 1, vehicle.descent_speed), phase=np.full(n - 1, 2),
                  waypoint=np.zeros(n, bool))


def _in_time_order(parts: list[np.ndarray], powers: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """The flown pieces' samples (t, x, y, z) and power as one flight in time order, a sample
    at the time of the one before (a piece's end is the next one's start) dropped."""
    samples = np.vstack([p for p in parts if len(p)])
    power = np.concatenate([p for p in powers if len(p)])
    order = np.argsort(samples[:, 0], kind="stable")
    samples, power = samples[order], power[order]
    keep = np.concatenate([[True], np.diff(samples[:, 0]) > 1e-9])
    return samples[keep], power[keep]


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
    found = onboard.blocked(pts, path, movers, t, max(v, cruise), v0=v)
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
    d = float(ramp_dist(0.0, v, vehicle.accel, vehicle.jerk))
    return np.array([p[0] - heading[0] * d, p[1] - heading[1] * d, p[2]])


def _brake_route(p, v, heading, ph, vehicle, cruise, path: np.ndarray | None = None) -> Route:
    """From p at speed v to a stop along the remaining planned ``path`` (checked free up to the
    block; an autopilot brakes along its path), else straight on."""
    d = _braking(v, vehicle)
    if path is not None and len(path) >= 2 and d > 0:
        q, _ = path_at(path, d)
        along = path[1:1 + _passed(path, d)]
        length = float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())
        ahead = np.vstack([p, along, q]) if d < length else path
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
    d_straight = _braking(v, vehicle)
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
        join, k = path_at(remaining, s_join)
    j_old = min(j + k - 1, len(plan.points) - 1)  # the plan's vertex after the join
    straight = at(d_straight, 0.0, p[2]) if d_straight > 0 and t_in > d_straight + 0.3 else None
    head = [x for x in (p, straight, entry, exit_) if x is not None]
    new_pts = np.vstack([*head, join])
    # every new leg: the frame's points, the onboard map, the moving obstacles
    need = c + pts.pad + MARGIN_M
    if not segments_clear_of_points(new_pts[:-1], new_pts[1:], pts.xyz, need):
        return None
    if not bool(onboard.checker.segments_ok(new_pts[:-1], new_pts[1:]).all()):
        return None
    nxt = plan.points[j_old:j_old + 1]
    if not onboard.movers_clear(np.vstack([new_pts, nxt]), movers, max(v, cruise), v0=v):
        return None
    back = _lead_in(p, v, heading, vehicle)
    hp = [x for x in (back, *head) if x is not None]
    head_stop = np.zeros(len(hp), bool)
    head_stop[0] = True
    r = _splice(plan, j - 1, np.vstack(hp), head_stop, j_old, vehicle, cruise, tail_point=join,
                passing=1 if back is not None else None)
    return _drop_short(r)
