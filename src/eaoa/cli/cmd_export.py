"""`eaoa export` — the planned mission for ground stations (SPEC §10)."""

from __future__ import annotations

import typer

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


def check_out_file(out: str) -> None:
    """`ExportError` unless ``out`` can be written: its folder exists and it is not a folder."""
    from pathlib import Path as FsPath

    from eaoa.errors import ExportError

    if out == "-":
        return
    target = FsPath(out)
    folder = target.parent if str(target.parent) else FsPath(".")
    if not folder.is_dir():
        raise ExportError(f"--out '{out}': folder '{folder}' does not exist")
    if target.is_dir():
        raise ExportError(f"--out '{out}' is a folder: give a file name")


def check_exportable(scenario) -> None:
    """`ExportError` unless the scenario has a geographic origin and home (SPEC §10)."""
    from eaoa.errors import ExportError

    if scenario.projection_origin is None or scenario.home is None:
        raise ExportError(
            f"scenario '{scenario.name}' is in local metres without origin: add "
            "origin: {lat, lon, alt} (home, alt above mean sea level) to export it"
        )


def export(
    scenario: str = typer.Argument(
        ..., help="Scenario file (YAML/JSON) or built-in name (see `eaoa scenarios`)."
    ),
    method: str = typer.Option(
        "eaoa", "--method", "-m",
        help="The one method whose mission is exported: eaoa, eaoa-optimal, basic, discard, "
        "egcpp, flyover, eaoa-energy.",
    ),
    fmt: str = typer.Option(
        None, "--format", "-f",
        help="plan (QGroundControl), waypoints (QGC WPL 110), kml, geojson or csv. "
        "Default: from the suffix of --out.",
    ),
    out: str = typer.Option(..., "--out", "-o", help="The file to write ('-' = stdout)."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar, no summary line."),
) -> None:
    """Plan SCENARIO with one method and export its mission for a ground station.

    The whole flight: take-off at home, one waypoint per vertex from above home through the
    transit, coverage and return legs back to above home, then return to launch (straight
    down). A scenario in local metres needs
    origin: {lat, lon, alt} to be exported.

    Example: eaoa export paper-2 --method eaoa --out mission.plan
    """
    from eaoa.cli.common import err_console, progress_bar, quiet_logging
    from eaoa.errors import UserInputError
    from eaoa.export import EXPORT_FORMATS, export_mission
    from eaoa.pipeline import compare, resolve_methods
    from eaoa.scenario.load import load_scenario

    quiet_logging()
    # Everything is validated before planning, and nothing is written on a bad input.
    key = resolve_format(fmt, out)
    if method == "all":
        raise UserInputError("--method 'all': export takes one method, e.g. --method eaoa")
    (name,) = resolve_methods([method])
    check_out_file(out)
    sc = load_scenario(scenario)
    check_exportable(sc)

    with progress_bar(enabled=not quiet) as tick:
        outcome = compare(sc, [name], progress=tick).outcomes[name]
    summary = outcome.summary()
    metrics = {k: summary[k] for k in EXPORT_METRIC_KEYS if k in summary}
    # the whole flight (SPEC §14): from above home, transit, coverage, return to above home;
    # the formats add the take-off at home and the return/landing from above it
    path = outcome.flight.airborne if outcome.flight is not None else outcome.result.path
    if out == "-":
        import sys

        export_mission(path, sc, key, sys.stdout, method=name, metrics=metrics)
        sys.stdout.flush()
    else:
        export_mission(path, sc, key, out, method=name, metrics=metrics)
    if not quiet:
        target = "stdout" if out == "-" else out
        # On stderr when the mission itself goes to stdout, so that a pipe gets the file only.
        line = (
            f"{sc.name}: {name} mission, {len(path)} waypoints, {metrics['length_m']:.1f} m, "
            f"{metrics['energy_kj']:.2f} kJ -> {target} ({EXPORT_FORMATS[key].description})"
        )
        if out == "-":
            err_console.print(line, markup=False, highlight=False, soft_wrap=True)
        else:
            typer.echo(line)
        for w in outcome.result.warnings:
            err_console.print(f"{name}: {w}", markup=False, highlight=False, soft_wrap=True)
