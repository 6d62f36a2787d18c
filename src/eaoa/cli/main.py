"""The `eaoa` command line (SPEC §10): a thin layer over the library.

Exit codes: 0 success, 2 bad input or a scenario that admits no plan (one line on stderr),
1 internal error.
"""

from __future__ import annotations

import sys

import typer

from eaoa.errors import NO_PLAN, InfeasibleError, UserInputError

app = typer.Typer(
    name="eaoa",
    help="Coverage path planning for UAVs with energy-aware 3-D obstacle avoidance (EAOA).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
    context_settings={"help_option_names": ["-h", "--help"]},
)


def _version(value: bool) -> None:
    if value:
        from eaoa import __version__

        typer.echo(f"eaoa {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(
        False, "--version", "-V", callback=_version, is_eager=True,
        help="Print the version and exit.",
    ),
) -> None:
    """Coverage path planning for UAVs with energy-aware 3-D obstacle avoidance (EAOA)."""


def _register() -> None:
    # Each command lives in its own module and registers itself on `app`.
    from eaoa.cli import commands

    commands.register(app)


_register()


def _fail(message: str, code: int) -> None:
    line = " ".join(str(message).split())  # always one line
    sys.stderr.write(f"eaoa: error: {line}\n")
    sys.exit(code)


def main(argv: list[str] | None = None) -> None:
    """Console entry point: runs the app and maps errors to exit codes."""
    try:
        rc = app(args=argv, standalone_mode=False)
    except UserInputError as err:
        _fail(str(err), 2)
    except InfeasibleError as err:  # the scenario admits no plan by a method: the input's cause
        _fail(f"{NO_PLAN}{err}", 2)
    except typer.Exit as ex:
        sys.exit(ex.exit_code)
    except typer.Abort:
        _fail("aborted", 1)
    except typer.TyperException as err:  # usage errors: bad option, missing argument
        _fail(err.format_message() if hasattr(err, "format_message") else str(err), 2)
    except (BrokenPipeError, KeyboardInterrupt):
        sys.exit(1)
    except Exception as err:  # internal error: keep it to one line as well, exit 1
        _fail(f"internal error: {type(err).__name__}: {err}", 1)
    sys.exit(rc if isinstance(rc, int) else 0)


if __name__ == "__main__":  # pragma: no cover
    main()
