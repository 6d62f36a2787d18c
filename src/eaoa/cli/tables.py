"""Rich tables shared by the commands."""

from __future__ import annotations

from rich.table import Table

from eaoa.pipeline import Comparison


def _f(v, fmt: str) -> str:
    return "—" if v is None else format(v, fmt)


def comparison_table(result: Comparison) -> Table:
    """One row per method: length, turns, time, energy, coverage, least clearance, uncovered."""
    table = Table(title=f"{result.scenario.name}: methods compared")
    for col in ("method", "T [m]", "ΣΦ [°]", "τ [s]", "E [kJ]", "cover",
                "clear [m]", "uncov"):
        table.add_column(col, justify="left" if col == "method" else "right")
    for name, o in result.outcomes.items():
        s = o.summary()
        cov = None if s["coverage"] is None else 100.0 * s["coverage"]
        table.add_row(
            name, _f(s["length_m"], ".3f"), _f(s["turn_deg"], ".1f"), _f(s["time_s"], ".3f"),
            _f(s["energy_kj"], ".3f"), _f(cov, ".2f") + ("%" if cov is not None else ""),
            _f(s["min_clearance_m"], ".3f"), str(s["uncovered_cells"]),
        )
    return table
