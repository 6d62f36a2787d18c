"""`eaoa metrics` — path length, turns, completion time and energy of a path CSV (SPEC §10)."""

from __future__ import annotations

import typer

from eaoa.cli.options import Json, non_negative, positive
from eaoa.energy.parameters import PAPER_LINEAR


def register(app: typer.Typer) -> None:
    app.command("metrics", short_help="Length, turns, completion time and energy of a path CSV.")(metrics)


def metrics(
    path_csv: str = typer.Argument(
        ..., metavar="PATH.csv",
        help="Path CSV [m]: header x,y,z (eaoa plan --out), x,y,z,kind, or the x,y,z,lon,lat,alt "
        "of eaoa export --format csv.",
    ),
    speed: float = typer.Option(8.0, "--speed", callback=positive, help="UAV speed v [m/s]."),
    rotation_rate: float = typer.Option(
        30.0, "--rotation-rate", callback=positive, help="Rotation rate ω [deg/s]."),
    lam: float = typer.Option(
        PAPER_LINEAR["lambda"], "--lambda", callback=non_negative, help="Energy per metre λ [kJ/m] (Eq. 12)."),
    gamma: float = typer.Option(
        PAPER_LINEAR["gamma"], "--gamma", callback=non_negative, help="Energy per degree γ [kJ/deg] (Eq. 12)."),
    json_out: Json = False,
) -> None:
    """Length T, turns ΣΦ (Eq. 9–10), time τ (Eq. 11) and energy E = λT + γΣΦ (Eq. 12) of a path.

    Example: eaoa metrics out/eaoa.csv --speed 8 --rotation-rate 30 --json
    """
    from shapely.geometry import Polygon

    from eaoa.export.pathio import read_path_csv
    from eaoa.metrics import evaluate
    from eaoa.scenario.types import UAV, EnergySpec, Scenario

    # The options are a scenario with no area: only the path's own figures are measured.
    flown = Scenario(name="path", area=Polygon(), uav=UAV(speed=speed, rotation_rate=rotation_rate),
                     energy=EnergySpec("linear", {"lambda": lam, "gamma": gamma}))
    m = evaluate(read_path_csv(path_csv), flown, with_coverage=False)
    doc = {"length_m": m.length_m, "turn_deg": m.turn_deg, "time_s": m.time_s,
           "energy_kj": m.energy_kj, "waypoints": m.waypoints}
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
