"""What ``eaoa sim --out DIR`` writes (SPEC §19): ``flown.csv`` (t, x, y, z from lift-off to
touch-down every 0.05 s), ``frames/replan-NN.png`` (the depth frame of every replan),
``top-view.png`` (the flights and the replans over the scenario) and ``flight.gif`` (the flight
over the top view, `eaoa.viz.animation`) and ``index.html`` (the map page, `eaoa.webmap`: the
mission planned on the map, every flight as flown with its replans, the top view). Everything is made in a temporary folder beside DIR
first, then moved in: a failure leaves nothing half-written. `stream_flight` plays the flown
track as a MAVLink 2 vehicle (`eaoa.online.mavlink`, ``--mavlink``)."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import numpy as np

__all__ = ["animation_inputs", "stream_flight", "write_flown_csv", "write_outputs"]


def write_flown_csv(path: Path, samples: np.ndarray) -> None:
    """``t,x,y,z`` [s, m] with a header, one row per sample."""
    with open(path, "w", encoding="utf-8", newline="") as f:
        f.write("t,x,y,z\n")
        np.savetxt(f, np.asarray(samples, dtype=float), fmt="%.3f", delimiter=",")


def write_outputs(run, out: Path) -> list[Path]:
    """Write the run's files into ``out`` (created when missing); the paths written."""
    out = Path(out)
    parent = out.parent if str(out.parent) else Path(".")
    parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".eaoa-sim-", dir=parent))
    try:
        write_flown_csv(tmp / "flown.csv", run.online.samples)
        from eaoa.viz.sim import plot_replan_frames, plot_sim_top_view

        plot_sim_top_view(run, tmp / "top-view.png")
        from eaoa.viz.animation import render_animation

        render_animation(run.scenario, run.online.samples[:, 0], run.online.samples[:, 1:],
                         tmp / "flight.gif", **animation_inputs(run))
        if run.online.frames:
            (tmp / "frames").mkdir()
            plot_replan_frames(run, tmp / "frames")
        if run.plan is not None:
            from eaoa.webmap import FlownTrack, write_map_page

            tracks = [FlownTrack(f.method, f.samples[:, 1:4],
                                 tuple((e.kind, e.position, e.note) for e in f.events))
                      for f in run.flights()]
            write_map_page(run.plan, tmp, images={"top_view": tmp / "top-view.png"},
                           title=f"EAOA sim — {run.scenario.name}", flown=tracks)
        out.mkdir(parents=True, exist_ok=True)
        written = []
        for f in sorted(tmp.rglob("*")):
            if f.is_file():
                dest = out / f.relative_to(tmp)
                dest.parent.mkdir(parents=True, exist_ok=True)
                shutil.move(str(f), dest)
                written.append(dest)
        return written
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def animation_inputs(run) -> dict:
    """The keyword arguments of `eaoa.viz.animation.render_animation` for a run: its replans,
    the offline plan, the pop-ups and the movers' tracks (t, x, y of their reference point)."""
    from eaoa.online.world import reference_xy

    world = run.world
    t_end = float(run.online.samples[-1, 0])
    tt = np.linspace(0.0, t_end, 200)
    moving = [np.column_stack([tt, np.asarray(reference_xy(m.solid)) + m.offset(tt)])
              for m in world.moving]
    planned = None if run.offline is None else run.offline.samples[:, 1:3]
    return {"replan_t_s": [e.t for e in run.online.events if e.kind in ("detour", "hover")],
            "planned_xy": planned,
            "unknown": list(world.static[len(world.static) - world.n_unknown:]),
            "moving": moving, "title": f"{run.scenario.name} — flown online by {run.method}"}


def stream_flight(run, url: str, *, speed: float = 1.0):
    """Play the method's flown track to ``url`` as a MAVLink 2 vehicle: its energy from the
    flight model's power, the waypoints of the mission it flew (reached, or passed nearest on a
    detour). Returns the `eaoa.online.mavlink.StreamReport`."""
    from eaoa.online.mavlink import stream, track_from_scenario, waypoint_times

    s, power = run.online.samples, run.online.power_w
    t, xyz = s[:, 0], s[:, 1:]
    energy = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(t))])
    wps = run.mission_waypoints
    track = track_from_scenario(run.scenario, t, xyz, waypoint_times(t, xyz, wps),
                                energy_kj=energy / 1000.0, battery_kj=run.battery_kj,
                                ground_m=np.zeros(len(t)))
    return stream(track, url, speed=speed)
