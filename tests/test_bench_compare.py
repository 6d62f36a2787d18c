"""`bench/run.py --compare`: the figures of two bench JSON objects lined up by key (no timing
here: timings live in bench/)."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

BENCH = Path(__file__).resolve().parents[1] / "bench"


def _compare_module():
    spec = importlib.util.spec_from_file_location("bench_compare", BENCH / "compare.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_every_number_of_a_bench_object_gets_one_dotted_key():
    flat = _compare_module().flatten({
        "avoid_ms": {"paper": 0.5, "optimal": 0.7}, "read_ms": 0.1, "lidar": None,
        "scaling": [[100, 6, 0.2], [400, 25, 0.9]], "flag": True,
        "plan_2km_energy": {"seconds": 3.0, "ratio": 2.1}})
    assert flat == {"avoid_ms.paper": 0.5, "avoid_ms.optimal": 0.7, "read_ms": 0.1,
                    "scaling.0.cells": 100.0, "scaling.0.obstacles": 6.0,
                    "scaling.0.seconds": 0.2, "scaling.1.cells": 400.0,
                    "scaling.1.obstacles": 25.0, "scaling.1.seconds": 0.9,
                    "plan_2km_energy.seconds": 3.0, "plan_2km_energy.ratio": 2.1}


def test_a_ref_git_does_not_know_is_one_line_and_exit_2():
    if subprocess.run(["git", "rev-parse", "HEAD"], cwd=BENCH, capture_output=True).returncode:
        pytest.skip("not a git checkout")
    proc = subprocess.run([sys.executable, str(BENCH / "run.py"), "--compare", "no-such-ref-xyz"],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == [
        f"bench: --compare 'no-such-ref-xyz' is not a git ref of {BENCH.parent}"]
