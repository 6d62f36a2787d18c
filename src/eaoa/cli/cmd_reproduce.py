"""`eaoa reproduce` — the paper's Tables 1 and 2 beside ours, with the gains (SPEC §10)."""

from __future__ import annotations

import typer

from eaoa.cli.options import Json, Quiet


def register(app: typer.Typer) -> None:
    app.command("reproduce")(reproduce)


def _which(value: str) -> str:
    if value not in ("1", "2", "all"):
        raise typer.BadParameter(f"must be 1, 2 or all, got {value!r}")
    return value


def reproduce(
    scenario: str = typer.Option("all", "--scenario", "-s", callback=_which, help="1, 2 or all."),
    json_out: Json = False,
    quiet: Quiet = False,
) -> None:
    """Rebuild the paper's two scenarios and compare our figures with its tables.

    Scenario 1 compares EAOA with the paper's basic approach (Table 1): basic-edge, the detour
    at the cell's edge, with the 2-D detour basic beside it. Scenario 2 compares EAOA with
    ref. [31] (EG-CPP, Table 2; an anytime search of 10-30 s) on [31]'s own grid
    (paper-2-grid31). Gains are (baseline − eaoa)/baseline.

    Example: eaoa reproduce --scenario 1 --json
    """
    from eaoa.cli.common import console, print_json, progress_bar, quiet_logging
    from eaoa.paper.reproduce import reproduce as run

    quiet_logging()
    with progress_bar(enabled=not (quiet or json_out)) as tick:
        doc = run(scenario, progress=tick)
    if json_out:
        print_json(doc)
        return
    from rich.table import Table

    for key, rep in doc.items():
        table = Table(title=f"{key} ({rep['table']}, built-in {rep['scenario']})")
        for col in ("", "T [m]", "ΣΦ [deg]", "τ [s]", "E [kJ]", "coverage"):
            table.add_column(col, justify="left" if not col else "right")
        base = rep["baseline"]
        for who, methods in (("paper", (base, "eaoa")), ("ours", tuple(rep["ours"]))):
            for m in methods:
                r = rep[who][m]
                cov = r.get("coverage")
                table.add_row(f"{who}: {m}", f"{r['length_m']:.3f}", f"{r['turn_deg']:.1f}",
                              f"{r['time_s']:.3f}", f"{r['energy_kj']:.3f}",
                              "" if cov is None else f"{100 * cov:.2f}%")
        gains = [("paper", rep["paper_gain"]), ("ours", rep["gain"])]
        gains += [(f"ours vs {m}", g) for m, g in rep["gain_vs"].items()]
        for who, g in gains:
            table.add_row(f"gain ({who})", "", "", f"{g['time_pct']:.2f}%", f"{g['energy_pct']:.2f}%", "")
        d = rep["vs_paper_pct"][base]
        table.caption = (f"ours: {base} against the paper's baseline: T {d['length_m']:+.2f}%, "
                         f"ΣΦ {d['turn_deg']:+.2f}%")
        console.print(table)
        console.print(_flight_table(key, rep))
        dec = Table(title=f"{key}: per-obstacle decisions")
        if rep["decisions"].get("note"):
            dec.caption = f"the decisions: {rep['decisions']['note']}"
        for col in ("obstacle", "paper", "ours"):
            dec.add_column(col)
        ours = {d["obstacle"]: d for d in rep["decisions"]["ours"]}
        for p in rep["decisions"]["paper"]:
            o = ours.get(p["obstacle"])
            desc = "no detour (not in the way in 3-D)" if o is None else _describe(o)
            leg = "" if p.get("leg_m") is None else f" (leg {p['leg_m']} m)"
            dec.add_row(p["obstacle"], p["paper"] + leg, desc)
        console.print(dec)


def _flight_table(key: str, rep: dict):
    """The same methods under the real-flight model (SPEC §13), one column group per vehicle,
    and the winner under each model."""
    from rich.table import Table

    fm = rep["flight_model"]
    vehicles = fm["vehicles"]
    table = Table(title=f"{key} under the flight model: rest to rest, asked "
                        f"{fm['speed_m_s']:g} m/s (slower at corners and stops)")
    table.add_column("", justify="left")
    for name in vehicles:
        for col in ("t [s]", "E [kJ]", "batt"):
            table.add_column(f"{name} {col}", justify="right")
    for m in rep["ours"]:
        row = [m]
        for v in vehicles.values():
            r = v["ours"][m]
            row += [f"{r['time_s']:.1f}", f"{r['energy_kj']:.3f}", f"{r['battery_pct']:.1f}%"]
        table.add_row(*row)
    row = ["gain"]
    for v in vehicles.values():
        row += [f"{v['gain']['time_pct']:.2f}%", f"{v['gain']['energy_pct']:.2f}%", ""]
    table.add_row(*row)
    row = ["winner"]
    for v in vehicles.values():
        row += [v["winner"]["time"], v["winner"]["energy"], ""]
    table.add_row(*row)
    lin = fm["winner"]["scenario_model"]
    table.caption = (f"winner under the paper's model (τ, E): {lin['time']}, {lin['energy']}")
    return table


def _describe(d: dict) -> str:
    parts = []
    if d.get("lateral_m"):
        side = "right" if d["lateral_m"] > 0 else "left"
        parts.append(f"{abs(d['lateral_m']):.2f} m {side}")
    if d.get("vertical_m"):
        parts.append(f"{abs(d['vertical_m']):.2f} m {'up' if d['vertical_m'] > 0 else 'down'}")
    text = ", ".join(parts) or d["shape"]
    if d.get("leg_m"):
        text += f", leg {d['leg_m']:.3f} m"
    if d.get("angle_deg") is not None:
        text += f", {d['angle_deg']:.1f} deg"
    return f"{text} ({d['shape']})"
