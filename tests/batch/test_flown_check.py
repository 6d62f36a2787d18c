"""The batch's ``check_ok`` is SPEC §8 on the flight as flown (SPEC §15, §13): the exported
mission's pass-through corners cut inside the polyline, its stops kept — not on the polyline
alone. A flight whose polyline keeps every rule but whose flown trajectory does not is a
violation in the table."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

import eaoa.flown.predict as fly
from eaoa.batch.config import load_config
from eaoa.batch.tasks import build_tasks, run_task
from eaoa.check import check_flight, check_plan
from eaoa.pipeline import compare
from eaoa.scenario.load import load_scenario


def _task(tmp_path, scenarios, method):
    cfg = tmp_path / "cfg.yaml"
    cfg.write_text(yaml.safe_dump({"scenarios": scenarios, "methods": [method]}))
    (task,) = build_tasks(load_config(cfg))
    return task


def _cut_every_corner(monkeypatch):
    """The mission without its safe acceptance radii: every corner taken with ArduCopter's 2 m
    default (what a mission written without `eaoa.flight.clearance` flies)."""
    monkeypatch.setattr(fly, "_safe_radii", lambda scenario, pts, checker=None: np.full(len(pts), 2.0))


@pytest.mark.parametrize("scenario, method", [("demo", "flyover"), ("paper-1", "basic")])
def test_a_flight_clear_as_a_polyline_but_not_as_flown_is_a_violation(tmp_path, monkeypatch,
                                                                      scenario, method):
    sc = load_scenario(scenario)
    flight = compare(sc, [method]).outcomes[method].flight
    assert check_flight(sc, flight.path, flight.home[:2]) == []  # the polyline is clear
    task = _task(tmp_path, [scenario], method)
    assert run_task(task)["check_ok"] is True  # flown with its safe radii and stops: clear
    _cut_every_corner(monkeypatch)
    row = run_task(task)
    assert row["error"] == "" and row["flight"] is True
    assert row["check_ok"] is False, row["check_problems"]
    assert row["check_problems"].startswith("flown: segment "), row["check_problems"]


def _local_scene(tmp_path):
    """The paper's Scenario 1 without its origin: no home, so no whole flight (the coverage path
    is what is flown)."""
    from eaoa.scenario.builtin import builtin_path

    doc = yaml.safe_load(builtin_path("paper-1").read_text())
    doc.pop("origin")
    path = tmp_path / "scenes" / "paper-1-no-home.yaml"
    path.parent.mkdir()
    path.write_text(yaml.safe_dump(doc))
    return path


def test_a_coverage_path_without_home_is_checked_as_flown(tmp_path, monkeypatch):
    scene = _local_scene(tmp_path)
    sc = load_scenario(scene)
    path = compare(sc, ["basic"]).outcomes["basic"].result.path
    assert check_plan(sc, path) == []
    task = _task(tmp_path, [str(scene)], "basic")
    row = run_task(task)
    assert (row["flight"], row["check_ok"]) == (False, True), row["check_problems"]
    _cut_every_corner(monkeypatch)
    row = run_task(task)
    assert row["check_ok"] is False and row["check_problems"].startswith("flown: "), row


def test_the_flown_trajectory_cuts_corners_and_keeps_stops(monkeypatch):
    sc = load_scenario("demo")
    flight = compare(sc, ["basic"]).outcomes["basic"].flight
    pts = flight.path.merged().points
    flown = fly.flown_trajectory(sc, flight=flight)
    home = np.array([pts[0, 0], pts[0, 1], 0.0])
    np.testing.assert_allclose(flown[0], home, atol=1e-9)  # home to home, on the ground
    np.testing.assert_allclose(flown[-1], home, atol=1e-9)

    def kept(vertices, line):  # which vertices the flown polyline passes exactly
        d = np.linalg.norm(vertices[:, None, :] - line[None, :, :], axis=2).min(axis=1)
        return d < 1e-6

    assert not kept(pts, flown).all()  # pass-through corners are cut
    # no radius safe anywhere: a stop at every waypoint, the polyline is what is flown
    monkeypatch.setattr(fly, "_safe_radii", lambda scenario, p, checker=None: np.zeros(len(p)))
    assert kept(pts, fly.flown_trajectory(sc, flight=flight)).all()
