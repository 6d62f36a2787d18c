"""Litchi CSV: the header of Litchi's own sample column by column, the values each column holds,
and the 99-waypoint limit: several files, all or none, sharing their resume points."""

from __future__ import annotations

import csv
import itertools
import sys
from pathlib import Path as FsPath

import numpy as np
import pytest
from export_fixtures import make_path, make_scenario
from typer.testing import CliRunner

from eaoa.errors import ExportError
from eaoa.export import MissionOptions, export_mission, mission_geodetic
from eaoa.export.litchi import LITCHI_HEADER, LITCHI_MAX_WAYPOINTS
from eaoa.export.merge import merge_straight_runs
from eaoa.path import Path

SAMPLE = FsPath(__file__).resolve().parents[1] / "data" / "formats" / "litchi-sample.csv"
EAOA = FsPath(sys.executable).parent / "eaoa"


def _rows(file) -> tuple[list[str], list[dict[str, str]]]:
    with open(file, newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        return list(reader.fieldnames), list(reader)


def test_header_is_the_samples_column_by_column(tmp_path):
    sample_header, sample_rows = _rows(SAMPLE)
    out = tmp_path / "m.csv"
    export_mission(make_path(), make_scenario(), "litchi", out)
    header, rows = _rows(out)
    assert header == sample_header == list(LITCHI_HEADER)
    assert len(header) == 46
    # every value parses as the sample's does (int columns int, float columns float)
    for col in header:
        s_int = all(_is_int(r[col]) for r in sample_rows)
        for r in rows:
            float(r[col])
            if s_int:
                assert _is_int(r[col]), (col, r[col])


def _is_int(text: str) -> bool:
    try:
        int(text)
    except ValueError:
        return False
    return True


def test_values_per_column(tmp_path):
    sc = make_scenario()
    out = tmp_path / "m.csv"
    opts = MissionOptions(gimbal_pitch_deg=-90, front_overlap=0.7, hover_s=1.5)
    export_mission(make_path(), sc, "litchi", out, options=opts)
    _, rows = _rows(out)
    mission = merge_straight_runs(make_path())
    lon, lat, alt_rel, _ = mission_geodetic(mission, sc)
    assert len(rows) == len(mission)
    from eaoa.export.survey import photo_plan

    d = photo_plan(sc, 0.7).trigger_distance_m
    for i, (r, lo, la, al) in enumerate(zip(rows, lon, lat, alt_rel, strict=True)):
        assert float(r["latitude"]) == pytest.approx(la, abs=1e-9)
        assert float(r["longitude"]) == pytest.approx(lo, abs=1e-9)
        assert float(r["altitude(m)"]) == pytest.approx(al, abs=1e-3)
        assert r["altitudemode"] == "0"  # above the take-off point
        assert float(r["speed(m/s)"]) == 8.0
        assert (r["gimbalmode"], float(r["gimbalpitchangle"])) == ("2", -90.0)
        assert (r["actiontype1"], r["actionparam1"]) == ("0", "1500")  # stay 1.5 s
        assert all(r[f"actiontype{k}"] == "-1" for k in range(2, 16))
        # every leg is a survey leg here: photos on each leg, none beyond the last waypoint
        want = d if i < len(rows) - 1 else -1.0
        assert float(r["photo_distinterval"]) == pytest.approx(want, abs=0.005)
        assert float(r["curvesize(m)"]) == 0.0
        assert 0 <= float(r["heading(deg)"]) < 360


def _long_path(n: int) -> Path:
    """A zig-zag of n vertices that merging cannot shorten (a turn at every vertex)."""
    pts = [[i * 5.0, (i % 2) * 5.0 - 40, 10.0] for i in range(n)]
    pts = np.array(pts) - [n * 2.5, 0, 0]
    return Path.from_points(pts)


def test_99_waypoint_limit_gives_several_files(tmp_path):
    path = _long_path(250)
    out = tmp_path / "field.csv"
    files = export_mission(path, make_scenario(), "litchi", out)
    assert [f.name for f in files] == ["field-1.csv", "field-2.csv", "field-3.csv"]
    assert not out.exists()
    parts = [_rows(f)[1] for f in files]
    assert all(len(p) <= LITCHI_MAX_WAYPOINTS for p in parts)
    assert [len(p) for p in parts] == [99, 99, 54]
    for a, b in itertools.pairwise(parts):
        assert a[-1]["latitude"] == b[0]["latitude"] and a[-1]["longitude"] == b[0]["longitude"]
    assert sum(len(p) for p in parts) - (len(parts) - 1) == 250
    assert sorted(p.name for p in tmp_path.iterdir()) == [f.name for f in files]


def test_split_is_all_or_none(tmp_path, monkeypatch):
    import eaoa.atomic as atomic

    real, calls = atomic.os.replace, []

    def fail_on_second(src, dst):
        calls.append(dst)
        if len(calls) == 2:
            raise OSError("disk full")
        return real(src, dst)

    monkeypatch.setattr(atomic.os, "replace", fail_on_second)
    with pytest.raises(OSError, match="disk full"):
        export_mission(_long_path(250), make_scenario(), "litchi", tmp_path / "field.csv")
    assert list(tmp_path.iterdir()) == []  # the first file placed is taken back, no temp left


def test_a_limit_above_litchis_is_refused(tmp_path):
    with pytest.raises(ExportError, match="at most 99"):
        export_mission(make_path(), make_scenario(), "litchi", tmp_path / "m.csv",
                       options=MissionOptions(max_waypoints=150))  # fmt: skip
    assert list(tmp_path.iterdir()) == []


def test_cli_says_it_split(tmp_path):
    from eaoa.cli.main import app

    out = tmp_path / "m.csv"
    res = CliRunner().invoke(app, ["export", "paper-2", "-f", "litchi", "--max-waypoints", "8",
                                   "--out", str(out)])  # fmt: skip
    assert res.exit_code == 0, res.output
    (line,) = res.stdout.strip().splitlines()
    files = sorted(tmp_path.glob("m-*.csv"))
    assert len(files) >= 2 and f"split into {len(files)} files of at most 8 waypoints" in line
    assert all(str(f) in line for f in files)
