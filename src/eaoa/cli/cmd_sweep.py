"""`eaoa sweep` — gain in completion time over speed and rotation rate (Figures 19 and 23)."""

from __future__ import annotations

import typer

from eaoa.cli.options import DEFAULT_SCENARIO, Json, Quiet, ScenarioArg, out_dir


def register(app: typer.Typer) -> None:
    app.command("sweep")(sweep)


def sweep(
    scenario: ScenarioArg = DEFAULT_SCENARIO,
    baseline: str = typer.Option(
        None, "--baseline", "-b",
        help="Method compared with (default: the paper's baseline on the scenario it rebuilds: "
        "basic-edge for paper-1, egcpp for paper-2 and paper-2-grid31, basic otherwise).",
    ),
    out: out_dir("Folder for the PNG and CSV.") = "sweep-out",
    json_out: Json = False,
    quiet: Quiet = False,
) -> None:
    """Gain of EAOA in completion time for v = 4, 6 … 14 m/s and ω = 10, 20 … 60 deg/s.

    Panel (a): both increasing; panel (b): speed increasing, rotation rate decreasing (the
    points of the batch configs figure-19 and figure-23). Writes OUT/sweep-<scenario>.png and
    OUT/sweep-<scenario>.csv.

    Example: eaoa sweep paper-2 --out figures/
    """
    from eaoa.cli.common import console, print_json, progress_bar, quiet_logging
    from eaoa.paper.sensitivity import sweep as run
    from eaoa.paper.sensitivity import write_sweep

    quiet_logging()
    with progress_bar(enabled=not (quiet or json_out)) as tick:
        result = run(scenario, baseline, progress=tick)
    if not json_out:  # after the work: a scenario refused on the way shows its error only
        from eaoa.cli.common import err_console

        for w in scenario.warnings:
            err_console.print(f"warning: {w}", style="yellow", highlight=False, soft_wrap=True)
    files = write_sweep(out, result)
    doc = {"scenario": result.scenario, "baseline": result.baseline,
           "speeds_mps": result.speeds, "rotation_rates_dps": result.rates,
           "gain_a_pct": result.gains_a, "gain_b_pct": result.gains_b, "grid_pct": result.grid,
           "files": [str(f) for f in files]}
    if json_out:
        print_json(doc)
        return
    if quiet:
        return
    from rich.table import Table

    table = Table(title=f"{result.scenario}: gain in completion time over {result.baseline} [%]")
    for col in ("v [m/s]", "(a) ω [deg/s]", "(a) gain", "(b) ω [deg/s]", "(b) gain"):
        table.add_column(col, justify="right")
    k = len(result.speeds)
    for i in range(k):
        table.add_row(f"{result.speeds[i]:.0f}", f"{result.rates[i]:.0f}", f"{result.gains_a[i]:.2f}",
                      f"{result.rates[k - 1 - i]:.0f}", f"{result.gains_b[i]:.2f}")
    console.print(table)
    console.print(f"mean gain: (a) {result.gains_a.mean():.2f}%, (b) {result.gains_b.mean():.2f}%")
    console.print(f"written: {', '.join(str(f) for f in files)}")
