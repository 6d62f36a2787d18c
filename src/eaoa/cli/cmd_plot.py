"""`eaoa plot` — the pictures and ``index.html`` of a plan, as `eaoa plan --out` draws them."""

from __future__ import annotations

import typer

from eaoa.cli.options import DEFAULT_SCENARIO, Methods, Quiet, ScenarioArg, out_dir


def register(app: typer.Typer) -> None:
    app.command("plot")(plot)


def _groups(value: str) -> tuple[str, ...]:
    from eaoa.errors import UserInputError
    from eaoa.viz.figures import figure_groups

    try:
        return figure_groups(value)
    except UserInputError as err:
        raise typer.BadParameter(str(err).removeprefix("--what: ")) from err


def plot(
    scenario: ScenarioArg = DEFAULT_SCENARIO,
    method: Methods = None,
    out: out_dir("The folder of the PNGs and index.html.", required=True) = ...,
    what: str = typer.Option(
        "all", "--what", "-w", callback=_groups,
        help="Comma-separated pictures: top, 3d, decisions, comparison, or all.",
    ),
    path_file: str = typer.Option(
        None, "--path", "-p",
        help="Also draw this path CSV (header x,y,z, local metres), e.g. from `eaoa plan --out`; "
        "then no method is planned unless --method is given.",
    ),
    quiet: Quiet = False,
) -> None:
    """Draw the pictures of SCENARIO's plan and the index.html report into DIR.

    The same files as `eaoa plan --out DIR` without the CSVs: top_view.png, view_3d.png,
    decisions.png and decision-<method>-<i>.png, comparison.png, index.html.

    Example: eaoa plot paper-1 --method all --out pics/ --what top,decisions
    """
    from eaoa.app.outputs import plot_plan
    from eaoa.cli.common import err_console, progress_bar, quiet_logging

    quiet_logging()
    methods = method or ([] if path_file else ["eaoa"])
    with progress_bar(enabled=not quiet) as tick:
        comparison, written = plot_plan(out, scenario, methods, path_file=path_file, what=what,
                                        progress=tick)
    for w in scenario.warnings:  # after the work: a scenario refused on the way shows its error
        err_console.print(f"warning: {w}", style="yellow", highlight=False, soft_wrap=True)
    if not quiet:
        n_png = sum(1 for p in written if p.suffix == ".png")
        typer.echo(f"{scenario.name}: {n_png} picture(s) of {', '.join(comparison.outcomes)} "
                   f"-> {written[-1]}")
        for name, why in comparison.no_plan.items():
            err_console.print(f"{name}: no plan: {why}", markup=False, highlight=False,
                              soft_wrap=True)
        for name, o in comparison.outcomes.items():
            for w in o.result.warnings:
                err_console.print(f"{name}: {w}", markup=False, highlight=False, soft_wrap=True)
