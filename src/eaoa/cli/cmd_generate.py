"""`eaoa generate` — write the scenes of a batch config as scenario files (SPEC §15)."""

from __future__ import annotations

import typer

from eaoa.errors import UserInputError


def register(app: typer.Typer) -> None:
    app.command("generate")(generate)


def generate(
    config: str = typer.Argument(None, help="Batch config whose scenes to write."),
    field: list[str] = typer.Option(
        None, "--field", "-f",
        help="Without CONFIG: a field to draw on (built-in name or polygon file; repeatable)."),
    n: int = typer.Option(10, "--n", min=1, help="Without CONFIG: how many scenes."),
    seed: int = typer.Option(0, "--seed", min=0, help="Without CONFIG: the generator's seed."),
    out: str = typer.Option("scenes", "--out", "-o", help="Folder for the scenario files."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="Print nothing."),
) -> None:
    """Write real-field-like scenes (a real field polygon, seeded obstacles and no-fly zones)
    as scenario files that `eaoa plan` reads.

    Example: eaoa generate --field paper-2 --field demo --n 20 --seed 7 --out scenes/
    """
    from eaoa.cli.common import batch_package

    B = batch_package("generate")
    from eaoa.cli.common import console, quiet_logging

    quiet_logging()
    if config is None:
        if not field:
            raise UserInputError("--field: give at least one field (or a CONFIG)")
        config = B.BatchConfig(generate={"fields": list(field), "n": n, "seed": seed})
    elif field:
        raise UserInputError("--field: give either CONFIG or --field, not both")
    written = B.write_scenes(config, out)
    if not quiet:
        console.print(f"written: {len(written)} scenario file(s) in {out}")

