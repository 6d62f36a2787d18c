"""`eaoa scenarios` — list the built-in scenarios."""

from __future__ import annotations

import typer

from eaoa.cli.options import Json


def register(app: typer.Typer) -> None:
    app.command("scenarios")(scenarios)


def scenarios(
    json_out: Json = False,
) -> None:
    """List the built-in scenarios (usable wherever a SCENARIO is asked for).

    Example: eaoa scenarios
    """
    from eaoa.cli.common import console, print_json
    from eaoa.scenario.builtin import builtin_descriptions

    items = builtin_descriptions()
    if json_out:
        print_json({"scenarios": [{"name": k, "description": v} for k, v in items.items()]})
        return
    from rich.table import Table

    table = Table("name", "description", title="built-in scenarios")
    for name, text in items.items():
        table.add_row(name, text)
    console.print(table)
