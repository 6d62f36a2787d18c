"""`eaoa sweep` — gain in completion time over speed and rotation rate (Figures 19 and 23)."""

from __future__ import annotations

from pathlib import Path

import typer

from eaoa.errors import UserInputError


def register(app: typer.Typer) -> None:
    app.command("sweep")(sweep)


def sweep(
    scenario: str = typer.Argument("paper-1", help="Scenario file or built-in name."),
    baseline: str = typer.Option(
        None, "--baseline", "-b",
        help="Method compared with (default: egcpp for paper-2, basic otherwise).",
    ),
    out: str = typer.Option("sweep-out", "--out", "-o", help="Folder for the PNG and CSV."),
    json_out: bool = typer.Option(False, "--json", help="Print the gains as JSON."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar, no table."),
) -> None:
    """Gain of EAOA in completion time for v = 4…14 m/s and ω = 10…60 deg/s.

    Panel (a): both increasing; panel (b): speed increasing, rotation rate decreasing. Writes
    OUT/sweep-<scenario>.png and OUT/sweep-<scenario>.csv.

    Example: eaoa sweep paper-2 --out figures/
    """
    from eaoa.cli.common import console, print_json, progress_bar, quiet_logging
    from eaoa.paper.sensitivity import time_gain_sweep
    from eaoa.pipeline import compare, resolve_methods
    from eaoa.scenario.load import load_scenario

    quiet_logging()
    sc = load_scenario(scenario)
    base = baseline or ("egcpp" if sc.name == "paper-2" else "basic")
    if base == "eaoa":
        raise UserInputError("--baseline: must differ from eaoa")
    resolve_methods([base])
    out_dir = Path(out)
    if out_dir.exists() and not out_dir.is_dir():
        raise UserInputError(f"--out: {out} exists and is not a folder")
    with progress_bar(enabled=not (quiet or json_out)) as tick:
        cmp = compare(sc, [base, "eaoa"], with_coverage=False, progress=tick)
        tick("sweep", 0, 1)
        e, b = cmp.outcomes["eaoa"].metrics, cmp.outcomes[base].metrics
        result = time_gain_sweep(sc.name, base, (e.length_m, e.turn_deg), (b.length_m, b.turn_deg))
        tick("sweep", 1, 1)
    out_dir.mkdir(parents=True, exist_ok=True)
    stem = f"sweep-{sc.name}"
    csv_path = out_dir / f"{stem}.csv"
    lines = ["panel,speed_mps,rotation_rate_dps,time_gain_pct"]
    lines += [f"{p},{v:.3f},{w:.3f},{g:.6f}" for p, v, w, g in result.rows()]
    csv_path.write_text("\n".join(lines) + "\n")
    from eaoa.viz import plot_sweep, save_figure

    fig = plot_sweep(result.speeds, result.rates, result.gains_a, result.gains_b, baseline=base,
                     title=f"{sc.name}: gain in completion time of EAOA over {base}")
    png = save_figure(fig, out_dir / f"{stem}.png")
    doc = {"scenario": sc.name, "baseline": base, "speeds_mps": result.speeds,
           "rotation_rates_dps": result.rates, "gain_a_pct": result.gains_a,
           "gain_b_pct": result.gains_b, "grid_pct": result.grid,
           "files": [str(png), str(csv_path)]}
    if json_out:
        print_json(doc)
        return
    if quiet:
        return
    from rich.table import Table

    table = Table(title=f"{sc.name}: gain in completion time over {base} [%]")
    for col in ("v [m/s]", "(a) ω [deg/s]", "(a) gain", "(b) ω [deg/s]", "(b) gain"):
        table.add_column(col, justify="right")
    k = len(result.speeds)
    for i in range(k):
        table.add_row(f"{result.speeds[i]:.0f}", f"{result.rates[i]:.0f}", f"{result.gains_a[i]:.2f}",
                      f"{result.rates[k - 1 - i]:.0f}", f"{result.gains_b[i]:.2f}")
    console.print(table)
    console.print(f"mean gain: (a) {result.gains_a.mean():.2f}%, (b) {result.gains_b.mean():.2f}%")
    console.print(f"written: {png}, {csv_path}")
