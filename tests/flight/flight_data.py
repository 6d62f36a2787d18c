"""Where the flight test data lives: the small copies in tests/data/flights, and the full sets
in ../shared/data/flights (or $EAOA_SHARED/data/flights) when present; and `run`, a command
line through the CLI's entry point."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from eaoa.cli.main import main

DATA = Path(__file__).resolve().parents[1] / "data" / "flights"
CMU = DATA / "cmu-m100"


def shared_flights() -> Path:
    env = os.environ.get("EAOA_SHARED")
    if env:
        return Path(env) / "data" / "flights"
    return Path(__file__).resolve().parents[2] / ".." / "shared" / "data" / "flights"


SHARED = shared_flights()
needs_shared = pytest.mark.skipif(not (SHARED / "cmu-m100" / "flights.csv").is_file(),
                                  reason=f"the full flight data sets are not at {SHARED}")

WPL_COMMA = """QGC WPL 110
1\t0\t3\t22\t0\t0\t0\t0\t43,71595\t10,4613\t10\t1
2\t0\t3\t178\t5\t5,180342\t0\t0\t0\t0\t0\t1
3\t0\t3\t16\t0\t0\t0\t0\t43,7159\t10,46138\t10\t1
4\t0\t3\t16\t0\t0\t0\t0\t43,71571\t10,46164\t10\t1
5\t0\t3\t178\t9\t9,574915\t0\t0\t0\t0\t0\t1
6\t0\t3\t16\t0\t0\t0\t0\t43,71571\t10,46293\t10\t1
7\t0\t3\t20\t0\t0\t0\t0\t0\t0\t0\t1
"""


def run(capsys, *args: str) -> tuple[int, str, str]:
    """``eaoa ARGS`` through `main`: its exit code, stdout and stderr."""
    with pytest.raises(SystemExit) as ex:
        main(list(args))
    out = capsys.readouterr()
    return ex.value.code, out.out, out.err
