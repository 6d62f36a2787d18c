"""Sorties (SPEC §14): each within the battery, from and back to home, resuming where the one
before stopped, covering the whole path; checked against a brute-force split and a simple model."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.errors import InfeasibleError, UserInputError
from eaoa.path import Path, SegmentKind
from eaoa.planners.sorties import split_sorties, vertical_then_level

HOME = np.array([0.0, 0.0, 0.0])


def simple_energy(path: Path) -> float:
    """0.1 kJ a metre flown plus 0.5 kJ a metre climbed [kJ]: a small, monotone model."""
    d = np.diff(path.points, axis=0)
    return float(0.1 * np.linalg.norm(d, axis=1).sum() + 0.5 * np.clip(d[:, 2], 0, None).sum())


def boustrophedon(cols: int = 6, rows: int = 10, x0: float = 30.0) -> Path:
    pts = []
    for c in range(cols):
        ys = np.arange(rows) * 10.0 if c % 2 == 0 else np.arange(rows)[::-1] * 10.0
        pts += [[x0 + c * 12.0, y, 10.0] for y in ys]
    return Path.from_points(np.array(pts))


def _check(coverage: Path, sorties, budget):
    assert sorties[0].start == 0 and sorties[-1].stop == len(coverage) - 1
    for a, b in itertools.pairwise(sorties):
        assert a.stop == b.start  # resume point
        np.testing.assert_array_equal(b.resume_xyz, coverage.points[a.stop])
    for s in sorties:
        assert s.energy_kj <= budget + 1e-9
        assert s.energy_kj == pytest.approx(simple_energy(s.path))
        np.testing.assert_array_equal(s.path.points[0], HOME)
        np.testing.assert_array_equal(s.path.points[-1], HOME)
        np.testing.assert_array_equal(s.coverage.points, coverage.points[s.start : s.stop + 1])
        assert s.stop > s.start


def test_one_sortie_when_it_fits():
    cov = boustrophedon()
    (s,) = split_sorties(cov, HOME, simple_energy, 1e6)
    assert (s.start, s.stop) == (0, len(cov) - 1)


def test_split_into_sorties_within_the_budget():
    cov = boustrophedon()
    whole = simple_energy(split_sorties(cov, HOME, simple_energy, 1e6)[0].path)
    budget = whole / 2
    sorties = split_sorties(cov, HOME, simple_energy, budget)
    assert len(sorties) >= 2
    _check(cov, sorties, budget)


def _brute_force_greedy(cov: Path, budget: float) -> list[tuple[int, int]]:
    """The same greedy rule by trying every stop vertex."""
    from eaoa.planners.sorties import _sortie_path

    out, s, n = [], 0, len(cov)
    while s < n - 1:
        fits = [e for e in range(s + 1, n)
                if simple_energy(_sortie_path(cov, s, e, HOME, vertical_then_level)) <= budget]  # fmt: skip
        e = max(fits)
        out.append((s, e))
        s = e
    return out


@settings(max_examples=25, deadline=None)
@given(
    cols=st.integers(1, 5),
    rows=st.integers(2, 8),
    x0=st.floats(0, 80),
    share=st.floats(0.25, 1.2),
)
def test_matches_a_brute_force_greedy(cols, rows, x0, share):
    cov = boustrophedon(cols, rows, x0)
    whole = simple_energy(split_sorties(cov, HOME, simple_energy, 1e9)[0].path)
    n = len(cov)
    from eaoa.planners.sorties import _sortie_path

    # the smallest budget that lets every single leg be flown from home
    floor = max(simple_energy(_sortie_path(cov, s, s + 1, HOME, vertical_then_level))
                for s in range(n - 1))  # fmt: skip
    budget = max(whole * share, floor)
    sorties = split_sorties(cov, HOME, simple_energy, budget)
    _check(cov, sorties, budget)
    # with a monotone model the doubling + bisection finds the same stops as trying all
    assert [(s.start, s.stop) for s in sorties] == _brute_force_greedy(cov, budget)


def test_a_battery_too_small_for_one_leg_is_infeasible():
    cov = boustrophedon(x0=500.0)
    with pytest.raises(InfeasibleError, match="more than the battery's usable"):
        split_sorties(cov, HOME, simple_energy, 20.0)


def test_bad_budget_and_a_check_that_refuses():
    cov = boustrophedon()
    with pytest.raises(UserInputError, match="positive energy"):
        split_sorties(cov, HOME, simple_energy, -1)
    with pytest.raises(InfeasibleError, match="breaks the flight rules: too close"):
        split_sorties(cov, HOME, simple_energy, 1e6, check=lambda p: ["too close"])


def test_vertical_then_level():
    p = vertical_then_level(HOME, np.array([30.0, 40.0, 10.0]))
    np.testing.assert_array_equal(p.points, [[0, 0, 0], [0, 0, 10], [30, 40, 10]])
    assert set(p.kinds.tolist()) == {int(SegmentKind.TRANSITION)}
    back = vertical_then_level(np.array([30.0, 40.0, 10.0]), HOME)
    np.testing.assert_array_equal(back.points, [[30, 40, 10], [0, 0, 10], [0, 0, 0]])


# ------------------------------------------------------------------ eaoa export --battery-kj


@pytest.fixture(scope="module")
def paper2_sorties(tmp_path_factory):
    from typer.testing import CliRunner

    from eaoa.cli.main import app

    out = tmp_path_factory.mktemp("sorties") / "m.plan"
    res = CliRunner().invoke(app, ["export", "paper-2", "-f", "plan", "--battery-kj", "60",
                                   "--out", str(out)])  # fmt: skip
    assert res.exit_code == 0, res.output
    return out, res.stdout


def test_cli_sorties_fit_the_battery_and_resume_where_the_last_stopped(paper2_sorties):
    import json

    from qgc_rules import plan_errors

    from eaoa.export.merge import merge_straight_runs
    from eaoa.pipeline import compare
    from eaoa.planners.sorties import _sortie_path, scenario_energy
    from eaoa.scenario.load import load_scenario

    out, stdout = paper2_sorties
    summary = json.loads(out.with_name("m-sorties.json").read_text())
    sorties = summary["sorties"]
    assert summary["budget_kj"] == 60 and len(sorties) >= 2
    assert stdout.count("sortie ") == len(sorties) and "resume points in" in stdout
    sc = load_scenario("paper-2")
    outcome = compare(sc, ["eaoa"]).outcomes["eaoa"]
    flight = getattr(outcome, "flight", None)  # the whole flight's coverage part, when planned
    path = flight.coverage if flight is not None else outcome.result.path
    from eaoa.planners.sorties import whole_flight_planner as _whole_flight_planner

    fly = _whole_flight_planner(sc) if flight is not None else None  # each sortie its flight
    energy = scenario_energy(sc)
    home = np.array([*sc.home_xy, 0.0])
    wps = []
    for s in sorties:
        (name,) = s["files"]
        doc = json.loads(out.with_name(name).read_text())
        assert plan_errors(doc) == []
        items = doc["mission"]["items"]
        assert items[0]["command"] == 22 and items[-1]["command"] in (20, 21)  # from, back home
        wp = [it["params"][4:7] for it in items if it["command"] == 16]
        resume = [s["resume"]["lat"], s["resume"]["lon"]]
        if fly is None:
            assert wp[0][:2] == pytest.approx(resume, abs=1e-9)
        else:  # from above home, the transit, then the resume point
            assert any(w[:2] == pytest.approx(resume, abs=1e-9) for w in wp)
            assert items[-1]["command"] == 21  # lands over home
        a, b = s["coverage_vertices"]
        flight = (
            fly(Path(path.points[a : b + 1], path.kinds[a:b]))
            if fly is not None
            else _sortie_path(path, a, b, home, vertical_then_level)
        )
        assert energy(flight) == pytest.approx(s["energy_kj"]) and s["energy_kj"] <= 60
        mission = (
            Path(flight.points[1:-1], flight.kinds[1:-1])
            if fly is not None
            else Path(path.points[a : b + 1], path.kinds[a:b])
        )
        assert len(wp) == len(merge_straight_runs(mission))
        wps.append(wp)
    for x, y in itertools.pairwise(sorties):
        assert x["stop"] == y["resume"]  # the resume point
    assert sorties[0]["coverage_vertices"][0] == 0
    assert sorties[-1]["coverage_vertices"][1] == len(path) - 1


def test_cli_battery_too_small_exit_2_nothing_written(tmp_path):
    import subprocess
    import sys
    from pathlib import Path as FsPath

    eaoa = FsPath(sys.executable).parent / "eaoa"
    proc = subprocess.run(
        [str(eaoa), "export", "paper-2", "-f", "plan", "--battery-kj", "5", "-o",
         str(tmp_path / "m.plan")],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert proc.returncode == 2, proc.stderr
    (line,) = proc.stderr.splitlines()
    assert "more than the battery's usable 5.0 kJ" in line
    assert list(tmp_path.iterdir()) == []


def test_with_a_whole_flight_planner_each_sortie_is_that_flight():
    """``fly`` gives the whole flight of a coverage part (take-off, transit, part, return,
    landing); the sortie's mission is its airborne part, from above home to above home."""

    def fly(part: Path) -> Path:
        top = np.array([0.0, 0.0, 10.0])
        pts = np.vstack([HOME, top, part.points, top, HOME])
        kinds = [1, 1, *part.kinds.tolist(), 1, 1]
        return Path(pts, np.array(kinds, dtype=np.int8))

    cov = boustrophedon()
    whole = simple_energy(fly(cov))
    sorties = split_sorties(cov, HOME, simple_energy, whole / 2, fly=fly)
    assert len(sorties) >= 2
    for s in sorties:
        np.testing.assert_array_equal(s.path.points, fly(s.coverage).points)
        np.testing.assert_array_equal(s.mission.points[[0, -1]], [[0, 0, 10], [0, 0, 10]])
        assert s.energy_kj <= whole / 2


def test_cli_vehicle_sorties_each_fit_its_battery_flown_from_the_file(tmp_path):
    """--vehicle: flight's own mission reader and model fly each exported sortie .plan; each
    needs at most the budget, and the sorties resume where the one before stopped."""
    import json

    from typer.testing import CliRunner

    from eaoa.cli.main import app
    from eaoa.flight.fly import fly_mission
    from eaoa.flight.mission import read_mission
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    sortie_outcome = compare(load_scenario("paper-2"), ["eaoa"]).outcomes["eaoa"]
    out = tmp_path / "m.plan"
    res = CliRunner().invoke(
        app,
        [
            "export",
            "paper-2",
            "-f",
            "plan",
            "--vehicle",
            "iris-plus",
            "--battery-kj",
            "40",
            "--out",
            str(out),
        ],
    )
    assert res.exit_code == 0, res.output
    summary = json.loads(out.with_name("m-sorties.json").read_text())
    assert summary["budget_kj"] == 40 and len(summary["sorties"]) >= 2
    assert summary["vehicle"] == "iris-plus" and summary["payload_kg"] == 0
    assert "(vehicle iris-plus, payload 0 kg)" in res.stdout
    assert sortie_outcome.flight is not None
    for s in summary["sorties"]:
        (name,) = s["files"]
        flown = fly_mission(read_mission(out.with_name(name)), "iris-plus")
        assert flown.energy_kj <= 40.0 * 1.01
        # what the summary says the sortie needs is what its file flies
        assert flown.energy_kj == pytest.approx(s["energy_kj"], rel=0.01)
        assert flown.time_s == pytest.approx(s["time_s"], rel=0.01)
    for a, b in itertools.pairwise(summary["sorties"]):
        assert a["coverage_vertices"][1] == b["coverage_vertices"][0]
        assert a["stop"] == b["resume"]


def test_cli_a_sortie_whose_return_leg_hits_an_obstacle_is_refused(tmp_path, monkeypatch, capsys):
    """Each sortie's whole flight — the legs between the sorties and home too — is checked again
    by the independent checker, as planned and as flown: a return leg bent through an obstacle
    (a planner fault) refuses the export with one line, and nothing is written."""
    import eaoa.app.export_job as export_job
    from eaoa.cli.main import main
    from eaoa.scenario.load import load_scenario

    sc = load_scenario("paper-2")
    box = np.asarray(sc.obstacles[0].bounds(), dtype=float)  # (xmin, ymin, zmin, xmax, ymax, zmax)
    inside = (box[:3] + box[3:]) / 2
    real = export_job.whole_flight_planner

    def bent(scenario, ctx=None):
        fly = real(scenario, ctx)

        def flight(part):
            p = fly(part)  # ... return, then the landing's two points above and on home
            pts = np.insert(p.points, len(p) - 2, inside, axis=0)
            kinds = np.insert(p.kinds, len(p.kinds) - 1, int(SegmentKind.RETURN))
            return Path(pts, kinds)

        return flight

    monkeypatch.setattr(export_job, "whole_flight_planner", bent)
    out = tmp_path / "m.plan"
    with pytest.raises(SystemExit) as ex:
        main(["export", "paper-2", "-f", "plan", "--battery-kj", "60", "--out", str(out)])
    err = capsys.readouterr().err
    assert ex.value.code == 2, err
    assert "breaks the flight rules" in err and err.count("\n") == 1, err
    assert list(tmp_path.iterdir()) == []
