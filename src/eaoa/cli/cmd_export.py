"""`eaoa export` — the planned mission for ground stations (SPEC §10)."""

from __future__ import annotations

import typer

from eaoa.cli.options import Method, Quiet, out_file


def register(app: typer.Typer) -> None:
    app.command("export")(export)


def export(
    scenario: str = typer.Argument(
        ..., help="Scenario file (YAML/JSON) or built-in name (see `eaoa scenarios`)."
    ),
    method: Method = "eaoa",
    fmt: str = typer.Option(
        None, "--format", "-f",
        help="dji-wpml (DJI Pilot 2 KMZ), litchi (Litchi CSV), plan (QGroundControl), "
        "waypoints (QGC WPL 110), kml, geojson or csv. Default: from the suffix of --out.",
    ),
    out: out_file("The file to write ('-' = stdout).") = ...,
    firmware: str = typer.Option(
        "px4", "--firmware", help="plan/waypoints: the autopilot, px4 or ardupilot."
    ),
    front_overlap: float = typer.Option(
        None, "--front-overlap",
        help="Photo front overlap (0-1): camera triggering by distance, d = L(1 - overlap).",
    ),
    side_overlap: float = typer.Option(
        None, "--side-overlap",
        help="Photo side overlap (0-1) the grid's line spacing must give (checked).",
    ),
    gimbal_pitch: float = typer.Option(
        None, "--gimbal-pitch", help="Gimbal pitch set at the start [deg], -90 = nadir."
    ),
    hover: float = typer.Option(0.0, "--hover", help="Hold at every waypoint [s]."),
    detour_speed: float = typer.Option(
        None, "--detour-speed", help="Speed on detour legs [m/s] (default: uav.speed)."
    ),
    drone: str = typer.Option(
        None, "--drone",
        help="dji-wpml: m300, m350, m30, m30t, m3e (default), m3t, m3m, m3d, m3td.",
    ),
    camera: str = typer.Option(
        None, "--camera", help="dji-wpml: the payload camera (default: the drone's own)."
    ),
    payload: str = typer.Option(
        None, "--payload", hidden=True,
        help="Former name of --camera (the DJI payload; kilograms are --payload-kg).",
    ),
    height_mode: str = typer.Option(
        "relativeToStartPoint", "--height-mode",
        help="dji-wpml: relativeToStartPoint, EGM96 or realTimeFollowSurface (M3E/M3T/M3M).",
    ),
    altitude: str = typer.Option(
        None, "--altitude",
        help="Heights above: relative (home; the default), amsl, or terrain (the ground below: "
        "MAVLink terrain frame for ardupilot, DJI realTimeFollowSurface, Litchi above ground). "
        "Over a terrain: DTM, relative and amsl carry the DTM's ground.",
    ),
    max_waypoints: int = typer.Option(
        None, "--max-waypoints",
        help="Split into files of at most N waypoints (name-1.ext, ...; litchi: 99).",
    ),
    battery_kj: float = typer.Option(
        None, "--battery-kj",
        help="Usable energy of one battery [kJ]: split the mission into sorties from and back "
        "to home that each fit it (scenario energy model), name-sortie-K.ext + name-sorties.json.",
    ),
    vehicle: str = typer.Option(
        None, "--vehicle",
        help="Vehicle profile (iris-plus, m100 or a YAML file): split into sorties that each "
        "fit its usable battery (minus reserve), energy from its flight model; --battery-kj "
        "overrides the budget.",
    ),
    payload_kg: float = typer.Option(
        None, "--payload-kg",
        help="With --vehicle: the payload carried [kg] (default: the scenario's energy: "
        "{payload}, else 0).",
    ),
    every_vertex: bool = typer.Option(
        False, "--every-vertex", help="One waypoint per path vertex (no merging of straight runs)."
    ),
    quiet: Quiet = False,
) -> None:
    """Plan SCENARIO with one method and export its mission for a ground station or app.

    Waypoints on straight runs are merged (turn, height-change and detour vertices kept). A
    scenario in local metres needs origin: {lat, lon, alt} to be exported.

    Example: eaoa export paper-2 --method eaoa --format plan --firmware ardupilot --out mission.plan
    """
    from eaoa.app.export_job import ExportRequest, export_job
    from eaoa.cli.common import err_console, progress_bar, quiet_logging
    from eaoa.cli.options import load_scenario_quietly
    from eaoa.errors import UserInputError
    from eaoa.export import MissionOptions
    from eaoa.path import SegmentKind

    quiet_logging()
    if payload is not None:  # the former name of --camera
        if camera is not None:
            raise UserInputError("--payload is the former name of --camera: give one of them")
        err_console.print("warning: --payload is now --camera (the DJI payload); kilograms "
                          "carried are --payload-kg", markup=False, highlight=False)
        camera = payload
    # Everything is validated before planning, and nothing is written on a bad input.
    job = export_job(ExportRequest(
        method=method, format=fmt, out=out, battery_kj=battery_kj, vehicle=vehicle,
        payload_kg=payload_kg,
        options=MissionOptions(
            merge=not every_vertex,
            firmware=firmware,
            front_overlap=front_overlap,
            side_overlap=side_overlap,
            gimbal_pitch_deg=gimbal_pitch,
            hover_s=hover,
            speeds={} if detour_speed is None else {int(SegmentKind.DETOUR): detour_speed},
            drone=drone,
            payload=camera,
            height_mode=height_mode,
            max_waypoints=max_waypoints,
            altitude=None if altitude is None else altitude.strip().lower(),
        )))
    sc = load_scenario_quietly(scenario)
    stream = None
    if out == "-":
        import sys

        stream = sys.stdout.buffer if job.format.binary else sys.stdout
    with progress_bar(enabled=not quiet) as tick:
        report = job.run(sc, progress=tick, stream=stream, quiet=quiet)
    for w in sc.warnings:  # after planning: a scenario the planner refuses shows its error only
        err_console.print(f"warning: {w}", markup=False, highlight=False, soft_wrap=True)
    for line in report.lines:
        if report.to_stdout:  # on stderr when the mission goes to stdout: a pipe gets the file
            err_console.print(line, markup=False, highlight=False, soft_wrap=True)
        else:
            typer.echo(line)
    if not quiet and not job.request.sorties:
        for w in report.warnings:
            err_console.print(w, markup=False, highlight=False, soft_wrap=True)
