"""The list of commands: one module per command under `eaoa.cli`, each defining
``register(app)``. A new command is one more module and one more name here."""

from __future__ import annotations

from importlib import import_module

import typer

#: The command modules, in the order of ``eaoa --help``.
COMMANDS = (
    "cmd_scenarios",
    "cmd_plan",
    "cmd_metrics",
    "cmd_avoid",
    "cmd_export",
    "cmd_reproduce",
    "cmd_sweep",
    "cmd_plot",
    "cmd_generate",
    "cmd_batch",
    "cmd_fly", "cmd_calibrate",
    "cmd_sim",
)


def register(app: typer.Typer) -> None:
    for name in COMMANDS:
        import_module(f"eaoa.cli.{name}").register(app)
