"""Hostile input through the command line (SPEC §14; docs/hostile-input.md): every generated
case of `hostile_cases` — a NaN or an infinity in each numeric field of each file type, corrupt
or truncated binary files, a zip bomb, a YAML alias bomb, a file that is not what its suffix
says — is refused with exit code 2, one line on stderr naming the file, no traceback, and no
output file written."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hostile_cases import CASES, FULL_SCENARIO, numeric_paths

from eaoa.cli.main import main

NEEDS = {"dsm.tif": "rasterio", "dtm.tif": "rasterio", "lidar.laz": "laspy", "osm.pbf": "osmium",
         "log.bin": "pymavlink", "log.ulg": "pyulog", "log.gpx": "gpxpy", "area.kml": "lxml",
         "area.kmz": "lxml", "mesh": "trimesh"}


#: ``EAOA_HOSTILE_TABLE=docs/hostile-input.md pytest tests/hostile`` writes the table of every
#: case with its message (the docs' table is made so; each message's temporary folder as ``…/``).
TABLE = os.environ.get("EAOA_HOSTILE_TABLE")
_MESSAGES: dict[str, str] = {}


@pytest.fixture(scope="module", autouse=True)
def _table():
    yield
    if TABLE and _MESSAGES:
        _write_table(Path(TABLE), _MESSAGES)


def _write_table(path: Path, messages: dict[str, str]) -> None:
    head = path.read_text(encoding="utf-8").split("<!-- cases -->")[0] if path.is_file() else ""
    rows = ["| case | the one line (exit code 2) |", "|---|---|"]
    for name in sorted(messages):
        msg = messages[name].removeprefix("eaoa: error: ").replace("|", "\\|")
        # a code span: a message's [0][1] or <file> is not Markdown (the strict docs build fails
        # on [..][0] as a reference to nothing)
        rows.append(f"| `{name}` | ``{msg}`` |" if "`" in msg else f"| `{name}` | `{msg}` |")
    path.write_text(head + "<!-- cases -->\n" + "\n".join(rows) + "\n", encoding="utf-8")


def _run(capsys, argv: list[str]) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as ei:
        main(argv)
    cap = capsys.readouterr()
    return ei.value.code, cap.out, cap.err


@pytest.mark.parametrize("name", sorted(CASES))
def test_hostile_input_is_refused_on_one_line(capsys, tmp_path, name):
    for prefix, module in NEEDS.items():
        if name.startswith(prefix) or prefix in name:
            pytest.importorskip(module)
    argv = CASES[name](tmp_path)
    before = {p for p in tmp_path.rglob("*")}
    code, out, err = _run(capsys, argv)
    assert code == 2, (name, err, out[:300])
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("eaoa: error: "), (name, err[:2000])
    assert "Traceback" not in err and "internal error" not in err, err
    assert out == "", out[:300]
    assert not (tmp_path / "out").exists()
    assert {p for p in tmp_path.rglob("*")} == before  # nothing written beside the inputs
    if TABLE:
        _MESSAGES[name] = lines[0].replace(str(tmp_path) + os.sep, "…/").replace(
            str(tmp_path), "…")


def test_every_number_of_the_full_scenario_is_a_case():
    """The generator really covers each numeric field (and the full scenario is valid)."""
    paths = list(numeric_paths(FULL_SCENARIO))
    assert len(paths) > 60
    for p in paths:
        assert any(n.startswith("scenario.yaml:" + ".".join(map(str, p)) + "=") for n in CASES)


def test_the_unbroken_full_scenario_plans(capsys, tmp_path):
    """The cases fail for their broken field, not because the base scenario is wrong."""
    pytest.importorskip("trimesh")
    import json

    import yaml
    from hostile_cases import ROCK_STL

    (tmp_path / "rock.stl").write_text(ROCK_STL.format(z=1), encoding="utf-8")
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump(FULL_SCENARIO, sort_keys=False), encoding="utf-8")
    code, out, err = _run(capsys, ["plan", str(p), "--json", "-m", "basic"])
    assert code == 0, err
    assert json.loads(out)
