"""`eaoa sim` — fly the mission closed-loop with a depth camera, among obstacles the map did not
have (SPEC §19)."""

from __future__ import annotations

from pathlib import Path as FsPath

import typer

from eaoa.cli.options import ScenarioArg, out_dir


def register(app: typer.Typer) -> None:
    app.command("sim", short_help="Fly the mission closed-loop with a depth camera (online phase 2).")(sim)


def _file(value: str | None, option: str) -> str | None:
    if value is None:
        return None
    from eaoa.errors import UserInputError

    p = FsPath(value)
    if not p.is_file():
        raise UserInputError(f"{option}: {value}: no such file")
    return str(p)


def sim(
    scenario: ScenarioArg,
    method: str = typer.Option("eaoa", "--method", "-m",
                               help="The method whose decision flies: eaoa, eaoa-optimal, eaoa-energy."),
    unknown: str = typer.Option(None, "--unknown", metavar="FILE",
                                help="Pop-up obstacles the plan never saw: YAML/JSON {obstacles: [...]}."),
    moving: str = typer.Option(None, "--moving", metavar="FILE",
                               help="Moving obstacles: {obstacles: [...]} each with velocity: [vx, vy] or track: [[t, x, y], ...]."),
    depth_noise: float = typer.Option(0.0, "--depth-noise", metavar="S",
                                      help="σ of the depth noise σ·d² [1/m] (0.002: 0.2 m at 10 m)."),
    map_error: float = typer.Option(0.0, "--map-error", metavar="S",
                                    help="σ of the horizontal offset of each mapped obstacle [m]."),
    camera: str = typer.Option(None, "--camera", metavar="WxH,HFOV,RANGE,HZ",
                               help="Depth camera; default 640x480,87,20,15."),
    vehicle: str = typer.Option(None, "--vehicle", help="Vehicle: iris-plus, m100, or a profile YAML (default: the scenario's, else iris-plus)."),
    seed: int = typer.Option(0, "--seed", help="Seed of the map error and the sensor noise."),
    json_out: bool = typer.Option(False, "--json", help="Print the figures as JSON."),
    out: out_dir("Write DIR/flown.csv, the replan frames and the top view.") = None,
    mavlink: str = typer.Option(None, "--mavlink", metavar="URL",
                                help="Stream the flown vehicle as MAVLink 2 (e.g. udpout:127.0.0.1:14550), after the flight."),
    mavlink_speed: float = typer.Option(1.0, "--mavlink-speed", metavar="X",
                                        help="Playback speed of --mavlink (1: real time; inf: as fast as possible)."),
    strict: bool = typer.Option(False, "--strict", help="Refuse a camera whose range is shorter than the stopping distance."),
    no_baselines: bool = typer.Option(False, "--no-baselines", help="Fly the method only (not stop-and-hover, sidestep-2d)."),
) -> None:
    """Fly SCENARIO's mission (planned by --method on the map) closed-loop: a forward depth
    camera renders the true world (the map displaced by --map-error, the --unknown pop-ups, the
    --moving obstacles), and from each frame the onboard loop decides, detours or hovers. The
    figures are set beside the offline plan that knew every obstacle.

    Example: eaoa sim field.yaml --unknown popups.yaml --depth-noise 0.002 --json
    """
    import math

    from eaoa.cli.common import console, err_console, print_json, quiet_logging
    from eaoa.errors import UserInputError
    from eaoa.online.run import parse_camera, simulate
    from eaoa.online.world import build_world

    quiet_logging()
    if mavlink is not None:  # checked before the flight: a bad URL wastes no simulation
        from eaoa.online.mavlink import check_url

        mavlink = check_url(mavlink)
        if scenario.projection_origin is None or scenario.home is None:
            raise UserInputError(f"--mavlink: scenario '{scenario.name}' has no origin: add "
                                 "origin: {lat, lon, alt} to stream it as MAVLink")
        if not (mavlink_speed > 0):
            raise UserInputError(f"--mavlink-speed: must be > 0, got {mavlink_speed!r}")
    if not (math.isfinite(map_error) and map_error >= 0):
        raise UserInputError(f"--map-error: must be a finite number >= 0 m, got {map_error!r}")
    cam = parse_camera(camera, depth_noise)
    world = build_world(scenario, map_error=map_error, unknown=_file(unknown, "--unknown"),
                        moving=_file(moving, "--moving"), seed=seed)
    run = simulate(scenario, world, method=method, camera=cam, vehicle=vehicle, seed=seed,
                   baselines=not no_baselines, strict=strict)
    if out is not None:
        from eaoa.online.outputs import write_outputs

        write_outputs(run, FsPath(out))
    if mavlink is not None:
        from eaoa.online.outputs import stream_flight

        stream_flight(run, mavlink, speed=mavlink_speed)
    doc = run.as_json()
    if json_out:
        print_json(doc)
        return
    _print(console, doc)
    for w in run.warnings:
        err_console.print(f"warning: {w}")


def _print(console, doc: dict) -> None:
    from rich.table import Table

    t = Table(title=f"eaoa sim — {doc['method']} online vs the offline plan that knew everything")
    for col in ("flight", "collisions", "min clearance [m]", "replans", "decision ms (median/p99)",
                "time [s]", "energy [kJ]", "coverage"):
        t.add_column(col)

    def row(name: str, f: dict | None) -> None:
        if f is None:
            t.add_row(name, *["-"] * 7)
            return
        mc = f["min_clearance_m"]
        cov = f["coverage"]
        t.add_row(name, str(f["collisions"]), "-" if mc is None else f"{mc:.2f}", str(f["replans"]),
                  f"{f['decision_ms']['median']:.1f} / {f['decision_ms']['p99']:.1f}",
                  f"{f['time_s']:.1f}", f"{f['energy_kj']:.2f}",
                  "-" if cov is None else f"{100 * cov:.1f} %")

    row(doc["method"], doc)
    for name, f in doc["baselines"].items():
        row(name, f)
    row("offline", doc["offline"])
    console.print(t)
    for e in doc["events"]:
        console.print(f"t = {e['t']:.1f} s  {e['kind']}: {e['note']}")
