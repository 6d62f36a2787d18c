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
    if "sim" in s:
        _print_sim(console, report)
        return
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
    _written(console, report)


def _written(console, report) -> None:
    console.print("written: " + ", ".join(str(f) for f in report.files[:4])
                  + (f" and {len(report.files) - 4} failure file(s)" if len(report.files) > 4 else ""))


def _print_sim(console, report) -> None:
    """The noise study of a ``sim:`` batch: a row per method and noise level."""
    from rich.table import Table

    s = report.summary
    console.print(f"{s['scenes']} scenes, {s['rows']} flights closed-loop: {s['errors']} error(s)")
    table = Table(title="closed-loop flights per depth noise (against the offline plan)")
    widest = max((len(m) for m in s["sim"]), default=6)
    for col in ("method", "noise σ", "flights", "collided", "collisions", "replans",
                "completed", "extra energy [%] median / p90", "coverage gap [pp] median"):
        # a method's name is never cut (a narrow console wraps the headers)
        table.add_column(col, justify="left" if col == "method" else "right",
                         no_wrap=col == "method", min_width=widest if col == "method" else None)

    def num(v, fmt: str) -> str:
        return "-" if v is None else format(v, fmt)

    for method, levels in s["sim"].items():
        for noise, c in levels.items():
            e, g = c["extra_energy_pct"], c["coverage_gap_pp"]
            table.add_row(method, noise, str(c["flights"]), f"{100 * c['collision_rate']:.1f}%",
                          str(c["collisions"]), f"{c['replans_mean']:.2f}",
                          f"{100 * c['completed_rate']:.0f}%",
                          f"{num(e['median'], '.1f')} / {num(e['p90'], '.1f')}",
                          num(g["median"], ".2f"))
    console.print(table)
    _written(console, report)
