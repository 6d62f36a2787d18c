"""`eaoa plan` — plan a scenario with one or more methods and compare them (SPEC §10)."""

from __future__ import annotations

import typer

from eaoa.cli.common import METHOD_HELP

DEFAULT_SCENARIO = "paper-1"


def register(app: typer.Typer) -> None:
    app.command("plan")(plan)


def plan(
    scenario: str = typer.Argument(
        DEFAULT_SCENARIO, help="Scenario file (YAML/JSON) or built-in name (see `eaoa scenarios`)."
    ),
    method: list[str] = typer.Option(
        None, "--method", "-m",
        help=f"{METHOD_HELP} Default: eaoa.",
    ),
    out: str = typer.Option(None, "--out", "-o", help="Write DIR/<method>.csv, pictures, index.html."),
    json_out: bool = typer.Option(False, "--json", help="Print the comparison as JSON."),
    no_pictures: bool = typer.Option(False, "--no-pictures", help="With --out: only the CSV files."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar, no table."),
) -> None:
    """Plan the coverage mission of SCENARIO and bypass its obstacles.

    Example: eaoa plan paper-1 --method all --out out/
    """
    from eaoa.cli.common import console, err_console, print_json, progress_bar, quiet_logging
    from eaoa.pipeline import compare, resolve_methods
    from eaoa.scenario.load import load_scenario

    quiet_logging()
    methods = resolve_methods(method)  # validated before anything is written
    sc = load_scenario(scenario)
    if not json_out:  # with --json they are the document's "warnings"
        for w in sc.warnings:
            err_console.print(f"warning: {w}", style="yellow", highlight=False, soft_wrap=True)
    with progress_bar(enabled=not (quiet or json_out)) as tick:
        result = compare(sc, methods, progress=tick)
    if out:
        from eaoa.export.outputs import write_outputs

        write_outputs(out, result, pictures=not no_pictures)
    if json_out:
        print_json(result.as_json())
        return
    if not quiet:
        from eaoa.cli.tables import comparison_table

        console.print(comparison_table(result))
        for name, o in result.outcomes.items():
            for w in o.result.warnings:
                console.print(f"{name}: {w}", style="yellow")
        if out:
            console.print(f"written: {out}/<method>.csv" + ("" if no_pictures else f", {out}/index.html"))
