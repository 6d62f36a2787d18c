"""`eaoa plan` — plan a scenario with one or more methods and compare them (SPEC §10)."""

from __future__ import annotations

import typer

from eaoa.cli.options import DEFAULT_SCENARIO, Json, Methods, Quiet, ScenarioArg, out_dir


def register(app: typer.Typer) -> None:
    app.command("plan")(plan)


def plan(
    scenario: ScenarioArg = DEFAULT_SCENARIO,
    method: Methods = None,
    out: out_dir("Write DIR/<method>.csv, the pictures and index.html.") = None,
    json_out: Json = False,
    no_pictures: bool = typer.Option(False, "--no-pictures", help="With --out: only the CSV files."),
    quiet: Quiet = False,
) -> None:
    """Plan the coverage mission of SCENARIO and bypass its obstacles.

    Example: eaoa plan paper-1 --method all --out out/
    """
    from eaoa.cli.common import console, err_console, print_json, progress_bar, quiet_logging
    from eaoa.pipeline import compare

    quiet_logging()
    sc = scenario  # loaded by the argument's callback
    if not json_out:  # with --json they are the document's "warnings"
        for w in sc.warnings:
            err_console.print(f"warning: {w}", style="yellow", highlight=False, soft_wrap=True)
    with progress_bar(enabled=not (quiet or json_out)) as tick:
        result = compare(sc, method, progress=tick)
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
            from pathlib import Path

            files = [str(Path(out) / "<method>.csv")]
            if not no_pictures:
                files.append(str(Path(out) / "index.html"))
            console.print(f"written: {', '.join(files)}")
