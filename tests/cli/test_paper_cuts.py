"""Paper cuts of issue #10, each through the command line."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from eaoa.cli.main import app, main

runner = CliRunner()


def _main(argv, capsys) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as ex:
        main(argv)
    out, err = capsys.readouterr()
    return ex.value.code, out, err


def test_metrics_reads_the_csv_that_export_writes(tmp_path):
    mission = tmp_path / "mission.csv"
    res = runner.invoke(app, ["export", "paper-1", "--format", "csv", "--out", str(mission),
                               "--every-vertex", "-q"])
    assert res.exit_code == 0, res.output
    assert mission.read_text().splitlines()[0] == "x,y,z,lon,lat,alt"
    # the mission is the whole flight (SPEC §14) from above home back to above home
    from eaoa.metrics import evaluate
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    sc = load_scenario("paper-1")
    airborne = compare(sc, ["eaoa"]).outcomes["eaoa"].flight.airborne
    m = evaluate(airborne, sc, with_coverage=False)
    expected = {"length_m": m.length_m, "turn_deg": m.turn_deg, "waypoints": m.waypoints}
    res = runner.invoke(app, ["metrics", str(mission), "--json"])
    assert res.exit_code == 0, res.output
    got = json.loads(res.stdout)
    # the export writes x, y, z to the millimetre: a few thousandths of a degree per turn
    assert got["length_m"] == pytest.approx(expected["length_m"], abs=0.01)
    assert got["turn_deg"] == pytest.approx(expected["turn_deg"], abs=0.05)
    assert got["waypoints"] == expected["waypoints"]


@pytest.mark.parametrize("command", ["plot", "plan", "sweep"])
def test_out_under_a_file_is_one_line_exit_2(tmp_path, capsys, command):
    a_file = tmp_path / "a-file"
    a_file.write_text("not a folder")
    code, out, err = _main([command, "paper-1", "--out", str(a_file / "sub")], capsys)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("eaoa: error: ")
    assert "'--out'" in err and "lies under the file" in err and "internal" not in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a-file"]  # nothing written


def test_written_paths_are_normalised(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    res = runner.invoke(app, ["plan", "paper-1", "--out", "out//", "--no-pictures"])
    assert res.exit_code == 0, res.output
    assert "written: out/<method>.csv" in res.stdout and "//" not in res.stdout
    assert (tmp_path / "out" / "eaoa.csv").exists()


def test_version(capsys):
    from eaoa import __version__

    code, out, err = _main(["--version"], capsys)
    assert code == 0 and out == f"eaoa {__version__}\n" and err == ""


def test_the_package_version_is_the_project_version():
    import tomllib
    from pathlib import Path

    from eaoa import __version__

    project = tomllib.loads((Path(__file__).resolve().parents[2] / "pyproject.toml").read_text())
    assert project["project"]["version"] == __version__
    assert project["project"]["license"] == "MIT"  # an SPDX expression (PEP 639), no table


def test_progress_hears_phase_1_and_every_run():
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    events = []
    result = compare(load_scenario("paper-1"), ["eaoa"], progress=lambda *e: events.append(e))
    assert events[0] == ("phase 1", 0, 1) and ("phase 1", 1, 1) in events
    runs = [e for e in events if e[0] == "runs (eaoa)"]
    n = len(result.outcomes["eaoa"].result.runs)
    assert n > 0 and [d for _, d, _ in runs] == list(range(n + 1))
    assert all(total == n for *_, total in runs)


def test_the_progress_bar_shows_phase_1_and_the_runs(monkeypatch):
    import io

    from rich.console import Console

    from eaoa.cli import common

    screen = io.StringIO()
    monkeypatch.setattr(common, "err_console", Console(file=screen, force_terminal=True, width=100))
    res = runner.invoke(app, ["plan", "paper-1"])
    assert res.exit_code == 0, res.output
    shown = screen.getvalue()
    assert "phase 1" in shown and "runs (eaoa)" in shown and "methods" in shown
