"""`eaoa plot` — the pictures and ``index.html`` of a plan, as `eaoa plan --out` draws them."""

from __future__ import annotations

import typer

from eaoa.cli.common import METHOD_HELP

DEFAULT_SCENARIO = "paper-1"


def register(app: typer.Typer) -> None:
    app.command("plot")(plot)


def check_out_dir(out: str) -> None:
    """`UserInputError` when ``out`` exists and is not a folder (else it is created later)."""
    from pathlib import Path as FsPath

    from eaoa.errors import UserInputError

    target = FsPath(out)
    if target.exists() and not target.is_dir():
        raise UserInputError(f"--out '{out}' is a file: give a folder for the pictures")


def path_label(path_file: str, taken) -> str:
    """The name a ``--path`` file goes by in the pictures: its stem, prefixed if a method has it."""
    from pathlib import Path as FsPath

    stem = FsPath(path_file).stem or "path"
    return stem if stem not in taken else f"file:{stem}"


def plot(
    scenario: str = typer.Argument(
        DEFAULT_SCENARIO, help="Scenario file (YAML/JSON) or built-in name (see `eaoa scenarios`)."
    ),
    method: list[str] = typer.Option(
        None, "--method", "-m",
        help=f"{METHOD_HELP} Default: eaoa (none with --path).",
    ),
    out: str = typer.Option(..., "--out", "-o", help="The folder of the PNGs and index.html."),
    what: str = typer.Option(
        "all", "--what", "-w",
        help="Comma-separated pictures: top, 3d, decisions, comparison, or all.",
    ),
    path_file: str = typer.Option(
        None, "--path", "-p",
        help="Also draw this path CSV (header x,y,z, local metres), e.g. from `eaoa plan --out`.",
    ),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar, no summary line."),
) -> None:
    """Draw the pictures of SCENARIO's plan and the index.html report into DIR.

    The same files as `eaoa plan --out DIR` without the CSVs: top_view.png, view_3d.png,
    decisions.png and decision-<method>-<i>.png, comparison.png, index.html.

    Example: eaoa plot paper-1 --method all --out pics/ --what top,decisions
    """
    from eaoa.cli.common import err_console, progress_bar, quiet_logging
    from eaoa.pipeline import Comparison, compare, resolve_methods
    from eaoa.scenario.load import load_scenario
    from eaoa.viz.figures import figure_groups

    quiet_logging()
    # Everything is validated before planning, and nothing is written on a bad input.
    methods = resolve_methods(method) if (method or not path_file) else []
    groups = figure_groups(what)
    given = None
    if path_file:
        from eaoa.export.pathio import read_path_csv

        given = read_path_csv(path_file)
    check_out_dir(out)
    sc = load_scenario(scenario)

    with progress_bar(enabled=not quiet) as tick:
        if methods:
            comparison = compare(sc, methods, progress=tick)
        else:
            from eaoa.topview.plan import plan_coverage

            comparison = Comparison(sc, plan_coverage(sc), {})
    if given is not None:
        from eaoa.pipeline import measure
        from eaoa.planners.context import PlanContext
        from eaoa.planners.types import PlanResult

        name = path_label(path_file, comparison.outcomes)
        outcome = measure(PlanContext.build(sc), comparison.coverage, PlanResult(name, given))
        comparison = Comparison(sc, comparison.coverage, {**comparison.outcomes, name: outcome})

    from eaoa.export.outputs import write_pictures

    written = write_pictures(out, comparison, what=groups)
    if not quiet:
        n_png = sum(1 for p in written if p.suffix == ".png")
        typer.echo(
            f"{sc.name}: {n_png} picture(s) of {', '.join(comparison.outcomes)} "
            f"-> {written[-1]}"
        )
        for name, o in comparison.outcomes.items():
            for w in o.result.warnings:
                err_console.print(f"{name}: {w}", markup=False, highlight=False, soft_wrap=True)
