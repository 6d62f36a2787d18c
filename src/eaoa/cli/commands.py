"""The list of commands. Each module defines ``register(app)``."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    from eaoa.cli import (
        cmd_avoid,
        cmd_batch,
        cmd_export,
        cmd_generate,
        cmd_metrics,
        cmd_plan,
        cmd_plot,
        cmd_reproduce,
        cmd_scenarios,
        cmd_sweep,
    )

    for module in (
        cmd_scenarios, cmd_plan, cmd_metrics, cmd_avoid, cmd_export, cmd_reproduce,
        cmd_sweep, cmd_plot, cmd_generate, cmd_batch,
    ):
        module.register(app)
