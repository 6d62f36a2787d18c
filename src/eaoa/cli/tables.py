"""Rich tables shared by the commands."""

from __future__ import annotations

from rich.table import Table

from eaoa.metrics import METRIC_COLUMNS, shown_metrics
from eaoa.pipeline import Comparison


def _f(v, fmt: str) -> str:
    return "—" if v is None else format(v, fmt)


def comparison_table(result: Comparison, flights: dict | None = None) -> Table:
    """One row per method: length, turns, time, energy, coverage, least clearance, uncovered;
    with `flights` (method → `eaoa.flight.fly.FlightReport`) also the predicted whole flight
    of the vehicle: its time [s], energy [kJ] and share of the usable battery. A method without
    a plan gets a ``no plan`` row (its reason is printed under the table, on one line)."""
    table = Table(title=f"{result.scenario.name}: methods compared")
    cols = ["method", *(c.short for c in METRIC_COLUMNS)]
    if flights:
        cols += ["fly [s]", "fly [kJ]", "batt"]
        rep = next(iter(flights.values()))
        table.caption = (f"fly, batt: the whole flight (take-off to landing) flown by {rep.vehicle.name}, "
                         f"payload {rep.payload_kg:g} kg (SPEC §13 flight model)")
    widest = max((len(n) for n in result.methods), default=6)
    for col in cols:  # a method's name is never cut (a narrow console wraps the headers)
        table.add_column(col, justify="left" if col == "method" else "right",
                         no_wrap=col == "method", min_width=widest if col == "method" else None)
    for name in result.methods:  # in the order asked
        if name in result.no_plan:
            table.add_row(name, "no plan", *([""] * (len(cols) - 2)), style="red")
            continue
        shown = shown_metrics(result.outcomes[name].metric_values())
        row = [name, *("—" if shown[c.key] is None else c.fmt.format(shown[c.key])
                       + ("%" if c.key == "coverage" else "") for c in METRIC_COLUMNS)]
        if flights:
            f = flights.get(name)
            row += [_f(f and f.time_s, ".1f"), _f(f and f.energy_kj, ".2f"),
                    _f(f and f.battery_pct, ".1f") + ("%" if f is not None else "")]
        table.add_row(*row)
    return table
