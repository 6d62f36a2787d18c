"""`eaoa plan` through the CLI (SPEC §10): the JSON contract, outputs, and user mistakes
(one line on stderr, exit code 2, nothing written)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from eaoa.cli.main import app

EAOA = str(Path(sys.executable).with_name("eaoa"))
SPEC_KEYS = {"length_m", "turn_deg", "time_s", "energy_kj", "coverage", "min_clearance_m",
             "uncovered_cells"}


def test_json_contract_on_the_default_scenario():
    res = CliRunner().invoke(app, ["plan", "--json", "-m", "eaoa", "-m", "basic"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["scenario"] == "paper-1"  # the default
    assert list(doc["methods"]) == ["eaoa", "basic"]
    for m in doc["methods"].values():
        assert SPEC_KEYS <= set(m)
        assert isinstance(m["uncovered_cells"], int)
        assert 0.0 <= m["coverage"] <= 1.0
        assert m["min_clearance_m"] >= 0.5 - 1e-6


def test_default_method_is_eaoa():
    res = CliRunner().invoke(app, ["plan", "demo", "--json"])
    assert res.exit_code == 0, res.output
    assert list(json.loads(res.stdout)["methods"]) == ["eaoa"]


def test_out_writes_one_csv_per_method_with_header(tmp_path):
    out = tmp_path / "o"
    res = CliRunner().invoke(app, ["plan", "demo", "-m", "eaoa", "-m", "flyover", "--out",
                                   str(out), "--no-pictures", "--quiet"])
    assert res.exit_code == 0, res.output
    # the coverage path (SPEC §10) and the whole flight home to home (SPEC §14)
    assert sorted(p.name for p in out.iterdir()) == [
        "eaoa-flight.csv", "eaoa.csv", "flyover-flight.csv", "flyover.csv"]
    for p in out.iterdir():
        header = "x,y,z,kind" if p.name.endswith("-flight.csv") else "x,y,z"
        assert p.read_text().splitlines()[0] == header


def test_table_is_printed(tmp_path):
    res = CliRunner().invoke(app, ["plan", "demo", "-m", "eaoa"])
    assert res.exit_code == 0
    assert "eaoa" in res.stdout and "E [kJ]" in res.stdout


BAD = {
    "empty.yaml": "",
    "syntax.yaml": "name: x\narea: {polygon: [[0, 0], [1, 0]\n",
    "not_mapping.yaml": "- 1\n- 2\n",
    "unknown_key.yaml": "area: {polygon: [[0,0],[100,0],[100,100],[0,100]]}\nuav: {altitute: 10}\n",
    "negative_speed.yaml": "area: {polygon: [[0,0],[100,0],[100,100],[0,100]]}\nuav: {speed: -3}\n",
    "bowtie.yaml": "area: {polygon: [[0,0],[100,100],[100,0],[0,100]]}\n",
    "two_points.yaml": "area: {polygon: [[0,0],[100,0]]}\n",
    "bad_model.yaml": "area: {polygon: [[0,0],[100,0],[100,100],[0,100]]}\nenergy: {model: quadratic}\n",
    "bad_obstacle.yaml": ("area: {polygon: [[0,0],[100,0],[100,100],[0,100]]}\n"
                          "obstacles: [{type: tree, x: 5, y: 5, top: 3, trunk_radius: 0.2,"
                          " crown_radius: 1, crown_base: 6}]\n"),
    "wrong_type.yaml": "area: {polygon: [[0,0],[100,0],[100,100],[0,100]]}\nuav: {altitude: high}\n",
    "missing_area_file.yaml": "area: {file: nowhere.geojson}\n",
    "band.yaml": "area: {polygon: [[0,0],[100,0],[100,100],[0,100]]}\nframe: {h_min: 10, h_max: 5}\n",
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_scenario_one_line_exit_2_nothing_written(tmp_path, name):
    f = tmp_path / name
    f.write_text(BAD[name])
    out = tmp_path / "out"
    proc = subprocess.run([EAOA, "plan", str(f), "--out", str(out), "--json"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith("eaoa: error: ")
    assert "Traceback" not in proc.stderr
    assert proc.stdout == ""
    assert not out.exists()


@pytest.mark.parametrize("args", [
    ["plan", "no-such-scenario"],
    ["plan", "demo", "--method", "teleport"],
    ["plan", "demo", "--bogus-option"],
])
def test_bad_arguments_one_line_exit_2(tmp_path, args):
    proc = subprocess.run([EAOA, *args, "--out", str(tmp_path / "o")], capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 2
    assert len(proc.stderr.strip().splitlines()) == 1, proc.stderr
    assert not (tmp_path / "o").exists()


ALL_BLOCKED = ("area: {polygon: [[0,0],[30,0],[30,30],[0,30]]}\n"
               "obstacles: [{type: box, footprint: [[-5,-5],[35,-5],[35,35],[-5,35]], base: 0,"
               " top: 8}]\nextra: {egcpp_node_budget: 3000}\n")


@pytest.mark.parametrize("methods", [["discard"], ["egcpp"], ["discard", "egcpp"]])
def test_no_plan_is_one_line_exit_2_nothing_written(tmp_path, methods):
    """A field whose every cell is blocked leaves the top-view methods nothing to fly: when no
    method asked has a plan, the scenario's cause, so one line naming each method, exit 2 and
    no output (the bypassing methods still plan it)."""
    f = tmp_path / "blocked.yaml"
    f.write_text(ALL_BLOCKED)
    out = tmp_path / "out"
    args = [a for m in methods for a in ("-m", m)]
    proc = subprocess.run([EAOA, "plan", str(f), *args, "--out", str(out), "--json"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.strip().splitlines() == [proc.stderr.strip()]
    assert proc.stderr.startswith(f"eaoa: error: no plan: {methods[0]}: ")
    assert all(f"{m}: " in proc.stderr for m in methods)
    assert proc.stdout == "" and not out.exists()
    ok = subprocess.run([EAOA, "plan", str(f), "-m", "eaoa", "--json"], capture_output=True,
                        text=True, timeout=120)
    assert ok.returncode == 0, ok.stderr
    assert json.loads(ok.stdout)["methods"]["eaoa"]["uncovered_cells"] == 0


def test_one_method_without_a_plan_keeps_the_others(tmp_path):
    """SPEC §14: `--method all` on a field where discard and egcpp have no plan (every cell
    blocked) exits 0 with a `no plan` entry for each — `{"no_plan": reason}` in the JSON, no
    metric keys, no files — and every other method's entry, CSV files and pictures."""
    f = tmp_path / "blocked.yaml"
    f.write_text(ALL_BLOCKED)
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["plan", str(f), "-m", "all", "--json", "--out", str(out)])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    methods = doc["methods"]
    assert list(methods) == ["eaoa", "eaoa-optimal", "basic", "discard", "egcpp", "flyover"]
    assert methods["discard"] == {"no_plan": "every cell of the coverage path is blocked"}
    assert methods["egcpp"] == {"no_plan": "no free cell to cover"}
    planned = [m for m in methods if m not in ("discard", "egcpp")]
    for m in planned:
        assert SPEC_KEYS <= set(methods[m]) and "no_plan" not in methods[m]
    csvs = sorted(p.name for p in out.glob("*.csv"))
    assert csvs == sorted(f"{m}.csv" for m in planned)
    for m in planned:  # each file read back: the path the JSON measured
        rows = (out / f"{m}.csv").read_text().splitlines()
        assert rows[0] == "x,y,z" and len(rows) - 1 == methods[m]["waypoints"]
    page = (out / "index.html").read_text(encoding="utf-8")
    assert "no plan: every cell of the coverage path is blocked" in page
    assert (out / "top_view.png").stat().st_size > 0

    table = CliRunner().invoke(app, ["plan", str(f), "-m", "discard", "-m", "eaoa"])
    assert table.exit_code == 0, table.output
    rows = [ln for ln in table.stdout.splitlines() if ln.startswith(("│ discard", "│ eaoa"))]
    assert [r.split("│")[1].strip() for r in rows] == ["discard", "eaoa"]  # the order asked
    assert rows[0].split("│")[2].strip() == "no plan"
    assert "discard: no plan: every cell of the coverage path is blocked" in table.stdout


WALL = ("area: {polygon: [[0,0],[100,0],[100,100],[0,100]]}\n"
        "obstacles: [{type: box, footprint: [[-5,45],[105,45],[105,58],[-5,58]], base: 0,"
        " top: 8}]\nextra: {egcpp_node_budget: 3000}\n")


def test_a_warning_names_its_method_once(tmp_path):
    """A wall across the field cuts the top-view methods' far side off: each warns once, its
    name in front of the line once (it read `discard: discard: 56 cell(s) ...`)."""
    f = tmp_path / "wall.yaml"
    f.write_text(WALL)
    res = CliRunner().invoke(app, ["plan", str(f), "-m", "discard", "-m", "egcpp"])
    assert res.exit_code == 0, res.output
    said = [ln for ln in res.stdout.splitlines() if "left uncovered" in ln]
    assert [ln.split(":")[0] for ln in said] == ["discard", "egcpp"]
    for line in said:
        name = line.split(":")[0]
        assert line.count(f"{name}:") == 1, line


def test_unknown_method_lists_the_choices():
    proc = subprocess.run([EAOA, "plan", "demo", "-m", "teleport"], capture_output=True, text=True)
    assert "eaoa-optimal" in proc.stderr and "egcpp" in proc.stderr


def test_same_input_same_bytes(tmp_path):
    for d in ("a", "b"):
        res = CliRunner().invoke(app, ["plan", "paper-1", "-m", "eaoa", "-m", "basic", "--out",
                                       str(tmp_path / d), "--no-pictures", "--quiet"])
        assert res.exit_code == 0
    for name in ("eaoa.csv", "basic.csv"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
