"""The README's "Extending" recipes work as written: a new export format (and, below, a new
energy model and planner method) is one file plus one registry entry, and the command line
picks it up. Each recipe's file is written into a temporary module here, as a newcomer would."""

from __future__ import annotations

import importlib
import sys
import textwrap
from types import MappingProxyType

import pytest
from typer.testing import CliRunner

from eaoa.cli.main import app

runner = CliRunner()


@pytest.fixture
def module_dir(tmp_path, monkeypatch):
    """A folder on sys.path for the recipe's one file."""
    monkeypatch.syspath_prepend(str(tmp_path))
    yield tmp_path
    for name in [m for m in sys.modules if m.startswith("toy_")]:
        del sys.modules[name]


def _write(folder, name: str, text: str):
    (folder / f"{name}.py").write_text(textwrap.dedent(text))
    return importlib.import_module(name)


def test_export_format_recipe(module_dir, monkeypatch, tmp_path):
    toy = _write(module_dir, "toy_format", '''
        """A toy mission format: one "lat lon alt" line per waypoint."""

        def render_toy(mission, *, method, metrics):
            lines = [f"# {method}: {len(mission.lat)} waypoints"]
            lines += [f"{la:.7f} {lo:.7f} {al:.2f}"
                      for la, lo, al in zip(mission.lat, mission.lon, mission.alt_amsl)]
            return "\\n".join(lines) + "\\n"
    ''')
    import eaoa.export as export

    # the registry line of the recipe: ExportFormat("toy", ".toy", "Toy text", render_toy)
    entry = export.ExportFormat("toy", ".toy", "Toy text", toy.render_toy)
    monkeypatch.setattr(export, "EXPORT_FORMATS",
                        MappingProxyType({**export.EXPORT_FORMATS, "toy": entry}))
    out = tmp_path / "mission.toy"  # the format found from the suffix
    res = runner.invoke(app, ["export", "paper-1", "--out", str(out), "--every-vertex", "-q"])
    assert res.exit_code == 0, res.output
    lines = out.read_text().splitlines()
    n = int(lines[0].split()[2])
    assert lines[0].startswith("# eaoa: ") and len(lines) == n + 1 > 10
    lat, lon, _ = map(float, lines[1].split())
    assert abs(lat - 43.716) < 0.01 and abs(lon - 10.4613) < 0.01  # paper-1's origin is near Pisa
