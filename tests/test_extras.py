"""Every optional feature without its extra: one line naming the extra to install, exit code 2,
nothing written (SPEC §14). Each test hides one package of one extra from the import system, as
a ``pip install eaoa`` without that extra would have it, and runs the feature from the CLI."""

from __future__ import annotations

import importlib
import re
import sys
import tomllib
from pathlib import Path

import pytest
import yaml

from eaoa.cli.main import main
from eaoa.extras import EXTRAS

ROOT = Path(__file__).resolve().parents[1]
TERRAIN = ROOT / "tests" / "data" / "terrain"
FLIGHTS = ROOT / "tests" / "data" / "flights"

#: a distribution name in pyproject.toml -> the module it installs, where the two differ
_MODULE_OF: dict[str, str] = {}


def _hide(monkeypatch, package: str) -> None:
    """``import package`` (and any of its submodules) raises ModuleNotFoundError from now on.

    Every other optional package is imported first, with nothing hidden: one imported while a
    sibling is hidden would keep its absence (laspy without lazrs keeps no LAZ backend) for
    the tests that run after this one."""
    for modules in EXTRAS.values():
        for module in modules:
            importlib.import_module(module)
    for name in list(sys.modules):
        if name == package or name.startswith(package + "."):
            monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, package, None)


def _run(capsys, *args: str) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as ex:
        main(list(args))
    cap = capsys.readouterr()
    return ex.value.code, cap.out, cap.err


def _one_line_naming(err: str, extra: str, package: str) -> None:
    assert err.count("\n") == 1 and err.startswith("eaoa: error:"), err
    assert f"pip install 'eaoa[{extra}]'" in err and package in err, err
    assert "Traceback" not in err and "internal error" not in err, err


def _requirements() -> dict[str, list[str]]:
    doc = tomllib.loads((ROOT / "pyproject.toml").read_text())
    return doc["project"]["optional-dependencies"]


def test_every_extra_in_pyproject_is_listed_with_its_modules():
    req = _requirements()
    for extra, modules in EXTRAS.items():
        dists = [re.split(r"[<>=!~\[ ;]", r, maxsplit=1)[0] for r in req[extra]]
        assert [_MODULE_OF.get(d, d) for d in dists] == list(modules), extra
    # test and docs are the checkout's tools (make test, make docs), not features eaoa imports
    optional = {k for k in req if k not in ("test", "all", "docs")}
    assert optional == set(EXTRAS)


def test_the_all_extra_installs_every_extra():
    (line,) = _requirements()["all"]
    m = re.fullmatch(r"eaoa\[([a-z,]+)\]", line)
    assert m and set(m.group(1).split(",")) == set(EXTRAS)


def _batch_config(tmp_path: Path) -> Path:
    cfg = tmp_path / "cfg.yaml"
    cfg.write_text(yaml.safe_dump({"generate": {"fields": ["demo"], "n": 2}, "methods": ["basic"]}))
    return cfg


@pytest.mark.parametrize("package", EXTRAS["batch"])
def test_batch_without_the_batch_extra(tmp_path, capsys, monkeypatch, package):
    _hide(monkeypatch, package)
    out = tmp_path / "o"
    code, stdout, err = _run(capsys, "batch", str(_batch_config(tmp_path)), "--out", str(out),
                             "--workers", "1")
    assert code == 2, err
    _one_line_naming(err, "batch", package)
    assert stdout == "" and not out.exists()


def test_generate_without_the_batch_extra(tmp_path, capsys, monkeypatch):
    _hide(monkeypatch, "pyarrow")
    out = tmp_path / "scenes"
    code, stdout, err = _run(capsys, "generate", "--field", "demo", "--n", "2", "--out", str(out))
    assert code == 2, err
    _one_line_naming(err, "batch", "pyarrow")
    assert stdout == "" and not out.exists()


def _terrain_scenario(tmp_path: Path, entry: dict) -> Path:
    doc = {
        "area": {"polygon": [[-20, -15], [20, -15], [20, 15], [-20, 15]]},
        "origin": {"lat": 52.045736726221875, "lon": 4.201266913323769, "alt": 0.0},
        "uav": {"altitude": 12, "clearance": 1.0, "max_altitude": 40},
        "obstacles": [entry],
    }
    path = tmp_path / "scenario.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


@pytest.mark.parametrize("package, entry", [
    ("rasterio", {"source": "dsm", "file": str(TERRAIN / "ahn-60m.tif")}),
    ("laspy", {"source": "lidar", "file": str(TERRAIN / "pdal-sample-quarter.las"), "crs": "local"}),
    ("lazrs", {"source": "lidar", "file": str(TERRAIN / "pdal-sample-quarter.las"), "crs": "local"}),
    ("osmium", {"source": "osm", "file": str(TERRAIN / "liechtenstein-farm.osm.pbf")}),
])
def test_terrain_sources_without_the_terrain_extra(tmp_path, capsys, monkeypatch, package, entry):
    _hide(monkeypatch, package)
    csv = tmp_path / "path.csv"
    code, stdout, err = _run(capsys, "plan", str(_terrain_scenario(tmp_path, entry)),
                             "-m", "basic", "--out", str(csv))
    assert code == 2, err
    _one_line_naming(err, "terrain", package)
    assert "obstacles[0]" in err, err  # where in the scenario the feature was asked for
    assert stdout == "" and not csv.exists()


def test_terrain_following_without_the_terrain_extra(tmp_path, capsys, monkeypatch):
    """``terrain: {dtm: FILE}`` reads a GeoTIFF too."""
    _hide(monkeypatch, "rasterio")
    path = _terrain_scenario(tmp_path, {"type": "cylinder", "x": 0, "y": 0, "radius": 1, "top": 5})
    doc = yaml.safe_load(path.read_text())
    doc["terrain"] = {"dtm": str(TERRAIN / "autzen-slope-dtm.tif")}
    path.write_text(yaml.safe_dump(doc))
    code, stdout, err = _run(capsys, "plan", str(path), "-m", "basic")
    assert code == 2, err
    _one_line_naming(err, "terrain", "rasterio")
    assert stdout == ""


@pytest.mark.parametrize("package, log", [
    ("pymavlink", FLIGHTS / "arduplane-sitl-test.BIN"),
])
def test_flight_logs_without_the_flight_extra(tmp_path, capsys, monkeypatch, package, log):
    _hide(monkeypatch, package)
    pic = tmp_path / "out.png"
    mission = FLIGHTS / "cmu-m100" / "missions" / "12.waypoints"
    code, stdout, err = _run(capsys, "fly", str(mission), "--vehicle", "m100", "--log", str(log),
                             "--picture", str(pic))
    assert code == 2, err
    _one_line_naming(err, "flight", package)
    assert stdout == "" and not pic.exists()


@pytest.mark.parametrize("package, suffix", [("pyulog", ".ulg"), ("gpxpy", ".gpx")])
def test_every_flight_reader_names_the_extra(tmp_path, monkeypatch, package, suffix):
    """The readers ask for their package before they open the file."""
    from eaoa.errors import UserInputError
    from eaoa.flight.logs import read_log

    _hide(monkeypatch, package)
    log = tmp_path / f"log{suffix}"
    log.write_bytes(b"\0")
    with pytest.raises(UserInputError, match=re.escape("pip install 'eaoa[flight]'")) as ex:
        read_log(log)
    assert package in str(ex.value) and "\n" not in str(ex.value)


def test_mesh_obstacle_without_the_mesh_extra(tmp_path, capsys, monkeypatch):
    _hide(monkeypatch, "trimesh")
    stl = tmp_path / "box.stl"
    stl.write_text("solid box\nendsolid box\n")
    path = tmp_path / "scenario.yaml"
    path.write_text(yaml.safe_dump({
        "area": {"polygon": [[0, 0], [30, 0], [30, 30], [0, 30]]},
        "obstacles": [{"type": "mesh", "file": str(stl), "x": 15, "y": 15}],
    }))
    csv = tmp_path / "path.csv"
    code, stdout, err = _run(capsys, "plan", str(path), "-m", "basic", "--out", str(csv))
    assert code == 2, err
    _one_line_naming(err, "mesh", "trimesh")
    assert stdout == "" and not csv.exists()
