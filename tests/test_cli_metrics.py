"""`eaoa metrics` (SPEC §10) against an independent implementation of Eq. 9–12."""

from __future__ import annotations

import itertools
import json
import math
import subprocess
import sys
from pathlib import Path as FsPath

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from eaoa.cli.main import app

runner = CliRunner()
EAOA = FsPath(sys.executable).parent / "eaoa"


def reference_metrics(points, v, omega, lam, gamma) -> dict:
    """Eq. 9–12 done differently: merged vertices, heading change by atan2(|a×b|, a·b)."""
    p = [np.asarray(points[0], float)]
    for q in points[1:]:
        q = np.asarray(q, float)
        if np.linalg.norm(q - p[-1]) > 1e-9:
            p.append(q)
    length = sum(float(np.linalg.norm(b - a)) for a, b in itertools.pairwise(p))
    turn = 0.0
    for a, b, c in zip(p, p[1:], p[2:], strict=False):
        u, w = b - a, c - b
        turn += math.degrees(math.atan2(np.linalg.norm(np.cross(u, w)), float(np.dot(u, w))))
    return {"length_m": length, "turn_deg": turn, "time_s": length / v + turn / omega,
            "energy_kj": lam * length + gamma * turn, "waypoints": len(p)}


def write_csv(path: FsPath, points) -> None:
    path.write_text("x,y,z\n" + "".join(f"{x!r},{y!r},{z!r}\n" for x, y, z in points))


def run_json(csv: FsPath, *opts: str) -> dict:
    res = runner.invoke(app, ["metrics", str(csv), "--json", *opts])
    assert res.exit_code == 0, res.output
    return json.loads(res.stdout)


coord = st.floats(-200, 200).map(lambda v: round(v, 3))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.tuples(coord, coord, coord), min_size=2, max_size=20),
       st.floats(1, 20), st.floats(5, 90), st.floats(0, 1), st.floats(0, 0.1))
def test_metrics_match_reference(tmp_path, pts, v, omega, lam, gamma):
    csv = tmp_path / "p.csv"
    write_csv(csv, pts)
    got = run_json(csv, "--speed", repr(v), "--rotation-rate", repr(omega),
                   "--lambda", repr(lam), "--gamma", repr(gamma))
    ref = reference_metrics(pts, v, omega, lam, gamma)
    assert set(got) == {"length_m", "turn_deg", "time_s", "energy_kj", "waypoints"}
    assert got["waypoints"] == ref["waypoints"]
    assert got["length_m"] == pytest.approx(ref["length_m"], rel=1e-12, abs=1e-9)
    n_turns = max(ref["waypoints"] - 2, 0)
    tol = 2e-3 * n_turns + 1e-9  # law of cosines vs atan2 near straight vertices [deg]
    assert got["turn_deg"] == pytest.approx(ref["turn_deg"], abs=tol)
    assert got["time_s"] == pytest.approx(ref["time_s"], abs=tol / omega + 1e-9)
    assert got["energy_kj"] == pytest.approx(ref["energy_kj"], abs=tol * gamma + 1e-9)


PAPER = [  # T, ΣΦ, n equal turns, τ, E (SPEC §7)
    (507.003, 1476, 12, 112.575, 84.551),
    (486.514, 1107, 9, 97.714, 75.782),
    (1075.5555, 2025, 15, 201.944, 160.229),
    (1033.702, 1260, 14, 171.212, 142.122),
]


@pytest.mark.parametrize("t, phi, n, tau, e", PAPER)
def test_paper_rows(tmp_path, t, phi, n, tau, e):
    seg = t / (n + 1)
    heading = np.radians(phi / n) * np.arange(n + 1)
    xy = np.vstack([[0, 0], np.cumsum(seg * np.column_stack([np.cos(heading), np.sin(heading)]), 0)])
    csv = tmp_path / "paper.csv"
    write_csv(csv, [(x, y, 10.5) for x, y in xy.tolist()])
    got = run_json(csv)
    assert got["length_m"] == pytest.approx(t, abs=1e-6)
    assert got["turn_deg"] == pytest.approx(phi, abs=1e-6)
    assert got["time_s"] == pytest.approx(tau, abs=1e-3)
    assert got["energy_kj"] == pytest.approx(e, abs=5e-3)
    assert got["waypoints"] == n + 2


def test_table_output(tmp_path):
    csv = tmp_path / "sq.csv"
    write_csv(csv, [(0, 0, 10), (100, 0, 10), (100, 50, 10)])
    res = runner.invoke(app, ["metrics", str(csv)])
    assert res.exit_code == 0
    assert "150.000" in res.stdout and "90.000" in res.stdout  # T and ΣΦ
    assert f"{150 / 8 + 3:.3f}" in res.stdout and f"{0.1164 * 150 + 0.0173 * 90:.3f}" in res.stdout


@pytest.mark.parametrize("opt, value", [("--speed", "0"), ("--speed", "-3"),
                                        ("--rotation-rate", "0"), ("--lambda", "-1"),
                                        ("--gamma", "nan")])
def test_bad_values_are_usage_errors_naming_the_option(tmp_path, opt, value):
    csv = tmp_path / "p.csv"
    write_csv(csv, [(0, 0, 0), (1, 0, 0)])
    res = runner.invoke(app, ["metrics", str(csv), opt, value])
    assert res.exit_code == 2 and f"Invalid value for '{opt}'" in res.output


@pytest.mark.skipif(not EAOA.exists(), reason="console script not installed")
@pytest.mark.parametrize(
    "args, code, needle",
    [
        (["--speed", "0"], 2, "--speed"),
        ([], 0, None),
    ],
)
def test_exit_codes_through_the_console_script(tmp_path, args, code, needle):
    csv = tmp_path / "p.csv"
    write_csv(csv, [(0, 0, 0), (3, 4, 0)])
    proc = subprocess.run([str(EAOA), "metrics", str(csv), "--json", *args],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == code, proc.stderr
    if needle:
        assert proc.stderr.count("\n") == 1 and needle in proc.stderr and proc.stdout == ""
    else:
        assert json.loads(proc.stdout)["length_m"] == pytest.approx(5.0)


@pytest.mark.skipif(not EAOA.exists(), reason="console script not installed")
def test_bad_file_exit_2(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("x,y,z\n1,2,oops\n3,4,5\n")
    for target in (bad, tmp_path / "missing.csv"):
        proc = subprocess.run([str(EAOA), "metrics", str(target)], capture_output=True,
                              text=True, timeout=60)
        assert proc.returncode == 2 and proc.stderr.startswith("eaoa: error: ")
        assert proc.stderr.count("\n") == 1
