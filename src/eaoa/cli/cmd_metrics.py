"""`eaoa metrics` — path length, turns, completion time and energy of a path CSV (SPEC §10)."""

from __future__ import annotations

import math

import typer

from eaoa.energy.parameters import PAPER_LINEAR
from eaoa.errors import UserInputError


def register(app: typer.Typer) -> None:
    app.command("metrics", short_help="Length, turns, completion time and energy of a path CSV.")(metrics)


def _check(option: str, value: float, *, strict: bool) -> None:
    ok = math.isfinite(value) and (value > 0 if strict else value >= 0)
    if not ok:
        bound = "> 0" if strict else ">= 0"
        raise UserInputError(f"{option}: must be a finite number {bound}, got {value!r}")


def metrics(
    path_csv: str = typer.Argument(..., metavar="PATH.csv", help="Path CSV (header x,y,z) [m]."),
    speed: float = typer.Option(8.0, "--speed", help="UAV speed v [m/s]."),
    rotation_rate: float = typer.Option(30.0, "--rotation-rate", help="Rotation rate ω [deg/s]."),
    lam: float = typer.Option(PAPER_LINEAR["lambda"], "--lambda", help="Energy per metre λ [kJ/m] (Eq. 12)."),
    gamma: float = typer.Option(PAPER_LINEAR["gamma"], "--gamma", help="Energy per degree γ [kJ/deg] (Eq. 12)."),
    json_out: bool = typer.Option(False, "--json", help="Print the metrics as JSON."),
) -> None:
    """Length T, turns ΣΦ (Eq. 9–10), time τ (Eq. 11) and energy E = λT + γΣΦ (Eq. 12) of a path.

    Example: eaoa metrics out/eaoa.csv --speed 8 --rotation-rate 30 --json
    """
    _check("--speed", speed, strict=True)
    _check("--rotation-rate", rotation_rate, strict=True)
    _check("--lambda", lam, strict=False)
    _check("--gamma", gamma, strict=False)

    from eaoa.energy import LinearModel
    from eaoa.export.pathio import read_path_csv
    from eaoa.metrics import completion_time, turn_angles

    path = read_path_csv(path_csv).merged()
    length = path.length_m
    turns = float(turn_angles(path.points).sum())
    doc = {
        "length_m": length,
        "turn_deg": turns,
        "time_s": completion_time(length, turns, speed, rotation_rate),
        "energy_kj": LinearModel(lam=lam, gamma=gamma).breakdown(path, speed, rotation_rate).total_kj,
        "waypoints": len(path),
    }
    from eaoa.cli.common import console, print_json

    if json_out:
        print_json(doc)
        return
    from rich.table import Table

    table = Table("metric", "value", title=f"metrics of {path_csv}")
    table.add_row("path length T [m]", f"{doc['length_m']:.3f}")
    table.add_row("turns ΣΦ [deg]", f"{doc['turn_deg']:.3f}")
    table.add_row("completion time τ [s]", f"{doc['time_s']:.3f}")
    table.add_row("energy E [kJ]", f"{doc['energy_kj']:.3f}")
    table.add_row("waypoints", str(doc["waypoints"]))
    console.print(table)
