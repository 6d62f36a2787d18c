"""Options and arguments shared by the commands, declared once (rasterio's ``rio/options.py``
is the model).

Each is an ``Annotated`` type a command uses as a parameter annotation; its callback checks the
value as it is parsed and raises `typer.BadParameter`, which names the option in the one-line
error (exit code 2). Callbacks that need the library import it inside, so ``eaoa --help``
stays fast.

    def plan(scenario: ScenarioArg = DEFAULT_SCENARIO, method: Methods = None,
             out: out_dir("Write DIR/<method>.csv.") = None, json_out: Json = False,
             quiet: Quiet = False): ...
"""

from __future__ import annotations

import math
from pathlib import Path as FsPath
from typing import Annotated, Any

import typer

from eaoa.methods import EXTRA_METHOD_NAMES, METHOD_HELP, SPEC_METHOD_NAMES, known_methods

__all__ = [
    "DEFAULT_SCENARIO",
    "METHOD_HELP",
    "Json",
    "Method",
    "Methods",
    "Quiet",
    "ScenarioArg",
    "finite",
    "non_negative",
    "out_dir",
    "out_file",
    "positive",
]

DEFAULT_SCENARIO = "paper-1"

def _bad(err: Exception) -> typer.BadParameter:
    return typer.BadParameter(" ".join(str(err).split()))


# --------------------------------------------------------------------------- scenario, methods


def load_scenario_quietly(value: str):
    """The scenario named by a file or a built-in name, loaded and validated, with what the
    readers (DSM, cloud, OSM, DTM) logged while loading added to its warnings
    (``Scenario.warnings``) instead of printed: the commands print them after their work, so a
    scenario refused on the way shows its error line only, or put them in their JSON.

    Its own errors (`ScenarioError`, which name the key) pass unchanged: they are one line.
    """
    import logging
    from dataclasses import replace

    from eaoa.scenario.load import load_scenario

    logger = logging.getLogger("eaoa")
    held: list[logging.LogRecord] = []

    class _Hold(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            held.append(record)

    saved = logger.level, logger.propagate
    hold = _Hold(logging.WARNING)
    logger.addHandler(hold)
    logger.setLevel(logging.WARNING)  # even after quiet_logging(): they are the scenario's
    logger.propagate = False
    try:
        scenario = load_scenario(value)
    finally:
        logger.removeHandler(hold)
        logger.setLevel(saved[0])
        logger.propagate = saved[1]
    # the loader's own (ctx.warn) are the scenario's warnings already
    more = [r.getMessage() for r in held if r.name != "eaoa.scenario.load"]
    if more:
        scenario = replace(scenario, warnings=(*more, *scenario.warnings))
    return scenario


def _load_scenario(value: str):
    """The ``SCENARIO`` argument's callback: `load_scenario_quietly`."""
    return load_scenario_quietly(value)


#: SCENARIO: a file (YAML/JSON) or built-in name; the command receives the loaded Scenario.
ScenarioArg = Annotated[str, typer.Argument(
    metavar="SCENARIO", callback=_load_scenario, show_default=True,
    help="Scenario file (YAML/JSON) or built-in name (see `eaoa scenarios`).",
)]


def _methods(value: list[str] | None) -> list[str] | None:
    """The methods named (``all`` expanded, duplicates dropped); None when none is given."""
    if not value:
        return None
    fast = known_methods(value)  # the built-in names need no planner loaded
    if fast is not None:
        return fast
    from eaoa.errors import UserInputError
    from eaoa.pipeline import resolve_methods  # a method registered beyond them

    try:
        return resolve_methods(value)
    except UserInputError as err:
        raise _bad(err) from err


def _one_method(value: str) -> str:
    if value == "all":
        raise typer.BadParameter("this command takes one method, e.g. --method eaoa")
    (name,) = _methods([value])
    return name


#: --method M (repeatable) or all; None when not given (the command's default applies).
Methods = Annotated[list[str] | None, typer.Option(
    "--method", "-m", callback=_methods, help=f"{METHOD_HELP} Default: eaoa.",
)]

#: --method M, exactly one method.
Method = Annotated[str, typer.Option(
    "--method", "-m", callback=_one_method,
    help="The one method: " + ", ".join((*SPEC_METHOD_NAMES, *EXTRA_METHOD_NAMES)) + ".",
)]

# --------------------------------------------------------------------------- output


def _out_dir(value: str | None) -> str | None:
    """A folder to write into: normalised (no ``out//x.csv``); refused when it, or a folder
    above it, is an existing file. It is created later, only when there is something to write."""
    if value is None:
        return None
    target = FsPath(value)
    for p in (target, *target.parents):
        if p.exists():
            if not p.is_dir():
                where = "is a file" if p == target else f"lies under the file '{p}'"
                raise typer.BadParameter(f"'{value}' {where}: give a folder")
            break
    return str(target)


def out_dir(help: str, *, required: bool = False) -> Any:
    """The ``--out DIR`` option of a command that writes a folder (its help is the command's)."""
    return Annotated[str | None, typer.Option("--out", "-o", metavar="DIR", callback=_out_dir,
                                              help=help, show_default=not required)]


def _out_file(value: str) -> str:
    """A file to write (``-`` = stdout): its folder exists and it is not a folder itself."""
    if value == "-":
        return value
    target = FsPath(value)
    folder = target.parent
    if not folder.is_dir():
        raise typer.BadParameter(f"'{value}': folder '{folder}' does not exist")
    if target.is_dir():
        raise typer.BadParameter(f"'{value}' is a folder: give a file name")
    return str(target)


def out_file(help: str) -> Any:
    """The ``--out FILE`` option of a command that writes one file."""
    return Annotated[str, typer.Option("--out", "-o", metavar="FILE", callback=_out_file,
                                       help=help)]


#: --json: print the result as one JSON document (SPEC §10 keys).
Json = Annotated[bool, typer.Option("--json", help="Print the result as JSON.")]

#: --quiet: no progress bar and no summary.
Quiet = Annotated[bool, typer.Option("--quiet", "-q", help="No progress bar, no summary.")]

# --------------------------------------------------------------------------- numbers


def _check_numbers(value, ok, bound: str):
    values = value if isinstance(value, tuple) else (value,)
    for v in values:
        if v is not None and not (math.isfinite(v) and ok(v)):
            raise typer.BadParameter(f"must be a finite number {bound}, got {v!r}".rstrip())
    return value


def positive(value):
    """Callback: finite and > 0 (every number of a tuple)."""
    return _check_numbers(value, lambda v: v > 0, "> 0")


def non_negative(value):
    """Callback: finite and >= 0."""
    return _check_numbers(value, lambda v: v >= 0, ">= 0")


def finite(value):
    """Callback: a finite number."""
    return _check_numbers(value, lambda v: True, "")
