"""One `eaoa sim` run (SPEC §19): the mission planned on the map, flown closed-loop in the true
world by the method and by the baselines, and the offline plan that knew every obstacle.

Both flights are timed and priced the same way: the flight model's trajectory (SPEC §13) from
lift-off (t = 0, the clock of a moving obstacle's ``track``; the take-off delay on the ground is
not part of it) to touch-down, energy = ∫P dt over its samples (every 0.05 s).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from eaoa.errors import InfeasibleError, UserInputError
from eaoa.online.loop import Flown, fly_closed_loop, stopping_distance
from eaoa.online.onboard import LoopOptions, Onboard
from eaoa.online.types import CameraSpec, FlightFigures, SimResult

__all__ = ["BASELINES", "ONLINE_METHODS", "SimRun", "method_options", "parse_camera",
           "simulate"]

#: The baselines flown in the same run: name → loop policy.
BASELINES = {"stop-and-hover": "hover", "sidestep-2d": "sidestep"}


def _online_methods() -> dict[str, tuple[str, str]]:
    """The methods with a frontal decision (the `eaoa` family): name → (strategy, objective).

    ``eaoa-energy`` flies online as the window of least energy on each frame (``optimal``,
    ``energy``): its offline choice over every way past each run, jointly over the runs, needs
    the whole map, which the onboard loop does not have."""
    from eaoa.planners.eaoa import EaoaPolicy
    from eaoa.planners.eaoa_energy import EnergyChoicePlanner
    from eaoa.planners.registry import EXTRA_METHODS, PLANNERS

    out = {}
    for name, planner in {**PLANNERS, **EXTRA_METHODS}.items():
        pol = getattr(planner, "policy", None)
        if isinstance(pol, EaoaPolicy):
            out[name] = (pol.strategy, pol.objective)
        elif isinstance(planner, EnergyChoicePlanner):
            out[name] = ("optimal", "energy")
    return out


ONLINE_METHODS = _online_methods()


def method_options(method: str) -> LoopOptions:
    if method not in ONLINE_METHODS:
        raise UserInputError(f"--method: {method!r} has no frontal decision to fly online; "
                             f"choose one of {', '.join(ONLINE_METHODS)}")
    strategy, objective = ONLINE_METHODS[method]
    return LoopOptions("eaoa", strategy, objective)


def parse_camera(text: str | None, noise: float = 0.0) -> CameraSpec:
    """``WxH,HFOV,RANGE,HZ`` (e.g. ``640x480,87,20,15``) → `CameraSpec`; one clear line on a fault."""
    if not (math.isfinite(noise) and 0.0 <= noise < 1.0):
        raise UserInputError(f"--depth-noise: must be a number in [0, 1) (σ of σ·d², 1/m), got {noise!r}")
    if text is None:
        return CameraSpec(noise=float(noise))
    parts = str(text).split(",")
    try:
        if len(parts) != 4:
            raise ValueError
        w, h = (int(x) for x in parts[0].lower().split("x"))
        hfov, rng, hz = (float(x) for x in parts[1:])
    except ValueError:
        raise UserInputError(f"--camera: expected WxH,HFOV,RANGE,HZ (e.g. 640x480,87,20,15), got {text!r}") from None
    if not (16 <= w <= 4096 and 16 <= h <= 4096):
        raise UserInputError(f"--camera: the image size must be 16..4096 pixels a side, got {w}x{h}")
    if not (math.isfinite(hfov) and 10.0 <= hfov <= 170.0):
        raise UserInputError(f"--camera: HFOV must be in [10, 170] degrees, got {hfov:g}")
    if not (math.isfinite(rng) and 0.5 <= rng <= 200.0):
        raise UserInputError(f"--camera: RANGE must be in [0.5, 200] m, got {rng:g}")
    if not (math.isfinite(hz) and 1.0 <= hz <= 120.0):
        raise UserInputError(f"--camera: HZ must be in [1, 120], got {hz:g}")
    return CameraSpec(w, h, hfov, rng, hz, float(noise))


@dataclass(frozen=True, eq=False)
class SimRun:
    """The flights of one run: the method's, the baselines', the offline plan's."""

    method: str
    online: SimResult
    baselines: dict
    offline: SimResult | None
    warnings: tuple[str, ...]
    world: object
    scenario: object
    mission_waypoints: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    battery_kj: float | None = None  #: the vehicle's battery capacity [kJ]
    plan: object = None  #: the `eaoa.pipeline.Comparison` of the mission planned on the map

    def flights(self) -> list[SimResult]:
        """Every flight of the run: the method's, the baselines', the offline plan's."""
        return [self.online, *self.baselines.values(), *([self.offline] if self.offline else [])]

    def as_json(self) -> dict:
        doc = self.online.figures.as_json()
        doc["method"] = self.method
        doc["completed"] = self.online.completed
        doc["offline"] = None if self.offline is None else self.offline.figures.as_json()
        doc["baselines"] = {k: {**r.figures.as_json(), "completed": r.completed}
                            for k, r in self.baselines.items()}
        doc["events"] = [{"kind": e.kind, "t": e.t, "position": list(e.position), "note": e.note}
                         for e in self.online.events]
        doc["warnings"] = list(self.warnings)
        return doc


def _route_of(scenario, method: str, vehicle):
    """The mission route (world coordinates, from home on the ground, no take-off delay) of
    ``scenario`` planned by ``method``, and the comparison it came from."""
    from eaoa.flight.mission import mission_from_path
    from eaoa.flight.trajectory import build_route
    from eaoa.flown.predict import flight_mission
    from eaoa.pipeline import compare

    cmp = compare(scenario, [method], with_coverage=False, partial=False)
    out = cmp.outcomes[method]
    if out.flight is not None:
        mission = flight_mission(scenario, out.flight, method)
        home = out.flight.path.points[0]
    else:
        pts = out.result.path.merged().points
        mission = mission_from_path(pts, home=scenario.home_xy, speed=scenario.uav.speed,
                                    source=scenario.name)
        home = np.array([scenario.home_xy[0], scenario.home_xy[1], 0.0])
    route = build_route(mission, vehicle)
    hold = route.hold.copy()
    hold[0] = 0.0  # t = 0 is lift-off
    route = replace(route, points=route.points + np.array([home[0], home[1], 0.0]), hold=hold)
    return route, cmp


def _figures(scenario, grid, world, samples, power, replans: int, decision_ms) -> FlightFigures:
    from eaoa.metrics import coverage_report
    from eaoa.path import Path

    clear = world.clearance(samples)
    c = float(scenario.uav.clearance)
    collisions = int(np.sum(clear < c - 1e-6))
    mc = float(clear.min()) if len(clear) and np.isfinite(clear.min()) else None
    t = samples[:, 0]
    energy = float(np.sum(0.5 * (power[1:] + power[:-1]) * np.diff(t))) / 1000.0 if len(t) > 1 else 0.0
    cov = None
    if grid is not None and len(samples) > 1:
        step = max(1, round(0.5 / max(float(np.median(np.diff(t))), 1e-3)))
        xyz = samples[::step, 1:]
        if not np.allclose(xyz[-1], samples[-1, 1:]):
            xyz = np.vstack([xyz, samples[-1, 1:]])
        cov = float(coverage_report(Path.from_points(xyz), scenario, grid).rate)
    dm = np.asarray(decision_ms, dtype=float)
    stats = ({"median": float(np.median(dm)), "p99": float(np.percentile(dm, 99))} if len(dm)
             else {"median": 0.0, "p99": 0.0})
    return FlightFigures(collisions, mc, int(replans), stats, float(t[-1] - t[0]) if len(t) else 0.0,
                         energy, cov)


def _result(name, scenario, grid, world, flown: Flown, ms) -> SimResult:
    replans = sum(1 for e in flown.events if e.kind in ("detour", "hover"))
    fig = _figures(scenario, grid, world, flown.samples, flown.power, replans, ms)
    return SimResult(name, flown.samples, flown.power, tuple(flown.events), fig,
                     tuple(flown.frames), tuple(flown.warnings), flown.completed)


def _offline(scenario, world, method, vehicle, payload, grid) -> tuple[SimResult | None, list[str]]:
    """The plan that knew every static obstacle of the true world, flown open-loop."""
    from eaoa.flight.trajectory import solve
    from eaoa.online.loop import SAMPLE_DT

    true_sc = replace(scenario, obstacles=tuple(world.static))
    try:
        route, _ = _route_of(true_sc, method, vehicle)
    except InfeasibleError as err:
        return None, [f"offline: the plan that knew every obstacle has none: {err}"]
    traj = solve(route, vehicle, payload)
    s = traj.samples(dt=SAMPLE_DT)
    keep = np.concatenate([[True], np.diff(s["t"]) > 1e-9])
    samples = np.column_stack([s["t"], s["x"], s["y"], s["z"]])[keep]
    flown = Flown(samples, s["power"][keep])
    notes = []
    if world.moving:
        notes.append("offline: the plan knew the static obstacles; the moving ones are checked "
                     "against its flight at their time")
    return _result("offline", true_sc, grid, world, flown, []), notes


def simulate(scenario, world, *, method: str = "eaoa", camera: CameraSpec | None = None,
             vehicle=None, payload: float | None = None, seed: int = 0,
             baselines: bool = True, strict: bool = False) -> SimRun:
    """Fly ``scenario``'s mission (planned by ``method`` on the map) closed-loop in ``world``."""
    from eaoa.avoidance.objective import model_detour_cost
    from eaoa.flight.vehicle import load_vehicle
    from eaoa.flown.predict import CHECK_VEHICLE, scenario_vehicle

    cam = camera or CameraSpec()
    opt = method_options(method)
    chosen = scenario_vehicle(scenario, vehicle, payload)
    v, pay = chosen if chosen is not None else (load_vehicle(CHECK_VEHICLE), float(payload or 0.0))
    warnings: list[str] = []
    cruise = min(float(scenario.uav.speed), float(v.max_speed))
    d_stop = stopping_distance(cruise, v, cam.rate_hz) + float(scenario.uav.clearance)
    if cam.range_m < d_stop:
        msg = (f"--camera: the range {cam.range_m:g} m is shorter than the stopping distance "
               f"{d_stop:.1f} m (braking from {cruise:g} m/s, one frame of latency and the "
               f"clearance): obstacles are seen too late to avoid")
        if strict:
            raise UserInputError(msg)
        warnings.append(msg)
    route, cmp = _route_of(scenario, method, v)
    grid = cmp.coverage.grid
    ctx = cmp.context
    cost = model_detour_cost(ctx.energy, grid.cell_length, scenario.uav.speed,
                             scenario.uav.rotation_rate)
    ss = np.random.SeedSequence([int(seed), 19, 2])

    def fly(name: str, o: LoopOptions) -> SimResult:
        board = Onboard(scenario, ctx.checker, v, cam, o, energy_cost=cost)
        rng = np.random.default_rng(ss)  # the same sensor noise for every flight
        flown = fly_closed_loop(route, world, board, v, pay, cam, rng)
        return _result(name, scenario, grid, world, flown, board.decision_ms)

    online = fly(method, opt)
    base = {}
    if baselines:
        for name, pol in BASELINES.items():
            base[name] = fly(name, replace(opt, policy=pol))
    offline, notes = _offline(scenario, world, method, v, pay, grid)
    warnings += notes + list(online.warnings)
    return SimRun(method, online, base, offline, tuple(dict.fromkeys(warnings)), world, scenario,
                  route.points[np.asarray(route.waypoint, dtype=bool)],
                  float(v.battery_capacity) * 3.6, cmp)
