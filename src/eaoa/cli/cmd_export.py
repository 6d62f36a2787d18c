"""`eaoa export` — the planned mission for ground stations (SPEC §10)."""

from __future__ import annotations

import typer

from eaoa.cli.options import Method, Quiet, out_file

#: The per-method metrics recorded in the exported file (SPEC §10 `eaoa plan --json` keys).
EXPORT_METRIC_KEYS = (
    "length_m",
    "turn_deg",
    "time_s",
    "energy_kj",
    "coverage",
    "min_clearance_m",
    "uncovered_cells",
)


def register(app: typer.Typer) -> None:
    app.command("export")(export)


def resolve_format(fmt: str | None, out: str) -> str:
    """The export format: ``fmt`` when given (validated), else the one ``out``'s suffix names.

    Raises `ExportError` (a `UserInputError`) for an unknown format or a suffix that names none.
    """
    from eaoa.errors import ExportError
    from eaoa.export import EXPORT_FORMATS, format_for_suffix

    choices = ", ".join(EXPORT_FORMATS)
    if fmt is not None:
        key = str(fmt).strip().lower().lstrip(".")
        if key not in EXPORT_FORMATS:
            raise ExportError(f"--format {fmt!r} is unknown: choose one of {choices}")
        return key
    found = format_for_suffix(out) if out != "-" else None
    if found is None:
        raise ExportError(
            f"--format is missing and the suffix of --out '{out}' names no format: "
            f"give --format {'|'.join(EXPORT_FORMATS)}"
        )
    return found


def check_exportable(scenario) -> None:
    """`ExportError` unless the scenario has a geographic origin and home (SPEC §10)."""
    from eaoa.errors import ExportError
    from eaoa.scenario.sanity import missing_home_reason

    if (reason := missing_home_reason(scenario)) is not None:
        raise ExportError(reason)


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
    payload: str = typer.Option(
        None, "--payload", help="dji-wpml: the payload (default: the drone's own camera)."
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
    from eaoa.cli.common import err_console, progress_bar, quiet_logging
    from eaoa.cli.options import load_scenario_quietly
    from eaoa.errors import UserInputError
    from eaoa.export import EXPORT_FORMATS, MissionOptions, export_mission, validate_options
    from eaoa.path import SegmentKind
    from eaoa.pipeline import compare

    quiet_logging()
    # Everything is validated before planning, and nothing is written on a bad input.
    key = resolve_format(fmt, out)
    options = MissionOptions(
        merge=not every_vertex,
        firmware=firmware,
        front_overlap=front_overlap,
        side_overlap=side_overlap,
        gimbal_pitch_deg=gimbal_pitch,
        hover_s=hover,
        speeds={} if detour_speed is None else {int(SegmentKind.DETOUR): detour_speed},
        drone=drone,
        payload=payload,
        height_mode=height_mode,
        max_waypoints=max_waypoints,
        altitude=None if altitude is None else altitude.strip().lower(),
    )
    validate_options(key, options)
    if vehicle is not None:
        from eaoa.flight.vehicle import load_vehicle

        load_vehicle(vehicle)  # an unknown vehicle is refused before planning
    if payload_kg is not None:
        import math

        if vehicle is None:
            raise UserInputError("--payload-kg needs --vehicle (the vehicle that carries it)")
        if not (math.isfinite(payload_kg) and payload_kg >= 0):
            raise UserInputError(f"--payload-kg: must be a finite number >= 0 kg, got {payload_kg!r}")
    if (battery_kj is not None or vehicle is not None) and out == "-":
        raise UserInputError("sorties are one file each: give --out a file name, not '-'")
    if battery_kj is not None and not battery_kj > 0:
        raise UserInputError(f"--battery-kj {battery_kj:g}: must be a positive energy [kJ]")
    name = method  # one known method: the option checked it
    sc = load_scenario_quietly(scenario)
    check_exportable(sc)
    validate_options(key, options, sc)
    with progress_bar(enabled=not quiet) as tick:
        outcome = compare(sc, [name], progress=tick).outcomes[name]
    for w in sc.warnings:  # after planning: a scenario the planner refuses shows its error only
        err_console.print(f"warning: {w}", markup=False, highlight=False, soft_wrap=True)
    summary = outcome.summary()
    metrics = {k: summary[k] for k in EXPORT_METRIC_KEYS if k in summary}
    # The whole flight (SPEC §14: from above home, through transit, coverage and return, to
    # above home; take-off and landing are the formats' own items) when the pipeline plans
    # one, else the coverage path.
    flight = getattr(outcome, "flight", None)
    path = flight.airborne if flight is not None else outcome.result.path
    spec = EXPORT_FORMATS[key]
    if battery_kj is not None or vehicle is not None:
        coverage = flight.coverage if flight is not None else outcome.result.path
        _export_sorties(sc, coverage, key, out, name, battery_kj, vehicle, options, quiet,
                        flight, payload_kg)
        return
    if out == "-":
        import sys

        stream = sys.stdout.buffer if spec.binary else sys.stdout
        export_mission(path, sc, key, stream, method=name, metrics=metrics, options=options)
        stream.flush()
        written = []
    else:
        written = export_mission(path, sc, key, out, method=name, metrics=metrics, options=options)
    if not quiet:
        from eaoa.export import mission_parts

        parts = mission_parts(path, sc, key, options=options)
        n_wp = sum(len(p) for p in parts) - (len(parts) - 1)
        target = "stdout" if out == "-" else ", ".join(str(w) for w in written)
        split = ""
        if len(parts) > 1:  # the user's --max-waypoints, the app's or the autopilot's limit
            limit = options.max_waypoints or spec.max_waypoints or max(len(p) for p in parts)
            split = f", split into {len(parts)} files of at most {limit} waypoints"
        # On stderr when the mission itself goes to stdout, so that a pipe gets the file only.
        line = (
            f"{sc.name}: {name} mission, {n_wp} waypoints ({len(path)} path vertices), "
            f"{metrics['length_m']:.1f} m, {metrics['energy_kj']:.2f} kJ{split} -> {target} "
            f"({spec.description})"
        )
        if out == "-":
            err_console.print(line, markup=False, highlight=False, soft_wrap=True)
        else:
            typer.echo(line)
        for w in outcome.result.warnings:
            err_console.print(f"{name}: {w}", markup=False, highlight=False, soft_wrap=True)


def _whole_flight_planner(sc):
    """``part -> Path``: the whole flight of a coverage part by the pipeline's own planner
    (`eaoa.export.sorties.whole_flight_planner`)."""
    from eaoa.export.sorties import whole_flight_planner

    return whole_flight_planner(sc)


def _export_sorties(sc, path, key, out, method, battery_kj, vehicle, options, quiet,
                    flight=None, payload_kg=None) -> None:
    """`eaoa export --battery-kj/--vehicle`: the mission split into sorties (SPEC §14), all
    files or none. With a vehicle each sortie is a whole flight (take-off, transit, its part,
    return, landing) whose flown mission — the one its file holds — the vehicle's flight model
    prices within its usable battery less reserve (`vehicle_sorties`); else the scenario's
    energy model prices home → climb → part → level → home."""
    import numpy as np

    from eaoa.check import check_plan
    from eaoa.errors import ExportError, InfeasibleError
    from eaoa.export import sortie_files
    from eaoa.export.common import atomic_write_many, fly_options
    from eaoa.export.sorties import (
        scenario_energy,
        split_sorties,
        vehicle_sorties,
    )

    home = (float(sc.home_xy[0]), float(sc.home_xy[1]), 0.0)
    def check_whole(flight):
        """SPEC §8 and §14 on a sortie's whole flight — its legs to and from home included — as
        planned and as flown (its mission's corner cuts, stops), by the independent checker."""
        from eaoa.check import check_flight
        from eaoa.flown.predict import flown_trajectory

        problems = check_flight(sc, flight, home[:2])
        flown = flown_trajectory(sc, flight=flight, vehicle=vehicle)
        return problems + [f"flown: {p}" for p in check_plan(sc, flown, ground_ends=True,
                                                            fence=False)]

    payload = None
    try:
        if vehicle is not None:
            from eaoa.flown.predict import scenario_vehicle

            v, payload = scenario_vehicle(sc, vehicle, payload_kg)
            sorties, budget = vehicle_sorties(
                sc, path, v, payload, fly_options(options, key),
                budget_kj=battery_kj, check=check_whole)
            shown = [p.sortie for p in sorties]
        else:  # each sortie the whole flight of its part, checked again, when planned
            budget = float(battery_kj)
            if flight is not None:
                sorties = split_sorties(path, home, scenario_energy(sc), budget,
                                        fly=_whole_flight_planner(sc), check=check_whole)
            else:
                sorties = split_sorties(path, home, scenario_energy(sc), budget,
                                        check=lambda p: check_plan(sc, p))
            shown = sorties
    except InfeasibleError as e:
        raise ExportError(str(e)) from None
    files = sortie_files(sorties, sc, key, out, method=method, budget_kj=budget, options=options,
                         vehicle=vehicle, payload_kg=payload)
    atomic_write_many(files)
    if quiet:
        return
    names = list(files)
    model = (f"vehicle {vehicle}, payload {payload:g} kg" if vehicle is not None
             else "the scenario's energy model")
    plural = "sorties" if len(shown) > 1 else "sortie"
    typer.echo(
        f"{sc.name}: {method} mission in {len(shown)} {plural} of at most {budget:.1f} kJ "
        f"each ({model}) -> {', '.join(str(n) for n in names[:-1])}; resume points in {names[-1]}"
    )
    for s in shown:
        x, y, z = np.asarray(s.resume_xyz, dtype=float)
        typer.echo(
            f"  sortie {s.index}: coverage vertices {s.start}-{s.stop}, {s.energy_kj:.1f} kJ, "
            f"resumes at x={x:.1f} y={y:.1f} z={z:.1f} m"
        )
