"""`eaoa batch` — many scenes × every method on Dask, checked and summarised (SPEC §15)."""

from __future__ import annotations

import typer

from eaoa.errors import UserInputError


def register(app: typer.Typer) -> None:
    app.command("batch")(batch)


def batch(
    config: str = typer.Argument(None, help="Batch config (YAML/JSON); see SPEC §15."),
    scheduler: str = typer.Option(
        None, "--scheduler", help="Address of a running Dask scheduler (default: a LocalCluster "
        "on this machine, loopback only)."),
    workers: int = typer.Option(None, "--workers", "-w", min=1,
                                help="Worker processes of the LocalCluster (default: the cores)."),
    out: str = typer.Option("batch-out", "--out", "-o", help="Folder of the results."),
    summary: str = typer.Option(None, "--summary",
                                help="Only summarise the finished batch in this folder."),
    fresh: bool = typer.Option(False, "--fresh", help="Forget earlier progress in --out."),
    json_out: bool = typer.Option(False, "--json", help="Print the summary as JSON."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar, no table."),
) -> None:
    """Plan every scene of CONFIG with every method, one Dask task each; write
    OUT/results.parquet, OUT/summary.json (paired gains with bootstrap 95 % intervals),
    OUT/summary.png and OUT/failures/*.yaml (scenario files that reproduce each failure).
    A stopped run resumes where it was.

    Example: eaoa batch wide.yaml --workers 2 --out runs/wide
    """
    from eaoa.cli.common import batch_package

    B = batch_package()
    from eaoa.cli.common import console, print_json, progress_bar, quiet_logging

    quiet_logging()
    if summary is not None:
        if config is not None:
            raise UserInputError("--summary: give either CONFIG or --summary DIR, not both")
        report = B.summary_of(summary)
    else:
        if config is None:
            raise UserInputError("CONFIG: missing (or give --summary DIR)")
        with progress_bar(enabled=not (quiet or json_out)) as tick:
            report = B.run(config, out, workers=workers, scheduler=scheduler, fresh=fresh,
                           progress=lambda done, total: tick("tasks", done, total))
    if json_out:
        print_json(report.summary)
        return
    if not quiet:
        _print(console, report)


def _print(console, report) -> None:
    from rich.table import Table

    s = report.summary
    console.print(f"{s['scenes']} scenes, {s['rows']} plans: {s['violations']} SPEC 8 violation(s), "
                  f"{s['errors']} error(s), {s['no_plan']} without a plan (the scene admits none "
                  "by that method)")
    if s["paired"]:
        table = Table(title=f"{s['reference']} against each method (paired, 95 % bootstrap CI)")
        for col in ("vs", "scenes", "energy gain [%]", "time gain [%]", "coverage gain [pp]",
                    "eaoa loses", "of which covering more"):
            table.add_column(col, justify="right")

        def cell(st) -> str:
            if st["mean"] is None:
                return "-"
            lo, hi = st["ci95"]
            return f"{st['mean']:.2f} [{lo:.2f}, {hi:.2f}]"

        for m, p in s["paired"].items():
            share, more = p["eaoa_loses_share"], p["eaoa_loses_covering_more_share"]
            table.add_row(m, str(p["scenes"]), cell(p["energy_gain_pct"]), cell(p["time_gain_pct"]),
                          cell(p["coverage_gain_pp"]),
                          "-" if share is None else f"{100 * share:.1f}%",
                          "-" if more is None else f"{100 * more:.0f}%")
        console.print(table)
    console.print("written: " + ", ".join(str(f) for f in report.files[:4])
                  + (f" and {len(report.files) - 4} failure file(s)" if len(report.files) > 4 else ""))

