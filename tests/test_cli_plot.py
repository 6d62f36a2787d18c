"""`eaoa plot`: the pictures and index.html of a plan, the same as `eaoa plan --out` draws."""

from __future__ import annotations

import base64
import subprocess
import sys
from io import BytesIO
from pathlib import Path as FsPath

import lxml.html
import pytest
from PIL import Image
from typer.testing import CliRunner

from eaoa.cli.main import app
from html_checks import StrictHTML

runner = CliRunner()
EAOA = FsPath(sys.executable).parent / "eaoa"
METHODS = ("eaoa", "basic")




def _png_ok(path) -> tuple[int, int]:
    with Image.open(path) as im:
        im.verify()
    with Image.open(path) as im:
        assert im.format == "PNG"
        im.load()
        return im.size


def _page(index: FsPath):
    text = index.read_text(encoding="utf-8")
    p = StrictHTML()
    p.feed(text)
    p.close()
    assert p.errors == [] and p.stack == []
    doc = lxml.html.fromstring(text)
    assert doc.tag == "html" and doc.find("head/title") is not None
    return doc


def _embedded(doc) -> list[bytes]:
    out = []
    for img in doc.xpath("//img"):
        src = img.get("src")
        assert src.startswith("data:image/png;base64,")
        out.append(base64.b64decode(src.split(",", 1)[1]))
    return out


@pytest.fixture(scope="module")
def planned():
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    return compare(load_scenario("paper-1"), list(METHODS))


@pytest.fixture(scope="module")
def plotted(tmp_path_factory):
    out = tmp_path_factory.mktemp("plot") / "pics"  # created by the command
    args = ["plot", "paper-1", *[a for m in METHODS for a in ("-m", m)], "--out", str(out)]
    res = runner.invoke(app, args)
    assert res.exit_code == 0, res.output
    return out, res.stdout


def test_pictures_and_index_are_valid(plotted, planned):
    out, stdout = plotted
    n_dec = {m: len(o.result.decisions) for m, o in planned.outcomes.items()}
    assert n_dec["eaoa"] > 0  # paper-1 has obstacles on the path
    expected = {"top_view.png", "view_3d.png", "comparison.png", "decisions.png"}
    expected |= {f"decision-{m}-{i + 1}.png" for m, n in n_dec.items() for i in range(n)}
    assert {p.name for p in out.glob("*.png")} == expected
    for png in out.glob("*.png"):
        w, h = _png_ok(png)
        assert w > 300 and h > 200
    assert not list(out.glob("*.csv"))  # plot draws; `plan --out` writes the CSVs
    doc = _page(out / "index.html")
    blobs = _embedded(doc)
    assert len(blobs) == len(expected)  # every picture is in the page
    for b in blobs:
        with Image.open(BytesIO(b)) as im:
            im.verify()
    text = doc.text_content()
    assert all(m in text for m in METHODS)
    assert len(stdout.strip().splitlines()) == 1 and "index.html" in stdout


def test_same_pictures_as_plan_out(tmp_path, plotted):
    out, _ = plotted
    res = runner.invoke(app, ["plan", "paper-1", "-m", "eaoa", "-m", "basic", "-o", str(tmp_path), "-q"])
    assert res.exit_code == 0, res.output
    from_plan = {p.name for p in tmp_path.iterdir() if p.suffix != ".csv"}
    assert from_plan == {p.name for p in out.iterdir()}
    assert {p.name for p in tmp_path.glob("*.csv")} == (
        {f"{m}.csv" for m in METHODS} | {f"{m}-flight.csv" for m in METHODS})


def test_what_selects_the_pictures(tmp_path):
    res = runner.invoke(app, ["plot", "paper-1", "--out", str(tmp_path), "--what", "top,3d", "-q"])
    assert res.exit_code == 0 and res.stdout == ""
    assert sorted(p.name for p in tmp_path.iterdir()) == ["index.html", "top_view.png", "view_3d.png"]
    assert len(_embedded(_page(tmp_path / "index.html"))) == 2


def test_what_decisions_only(tmp_path, planned):
    res = runner.invoke(app, ["plot", "paper-1", "-o", str(tmp_path), "-w", "decisions", "-q"])
    assert res.exit_code == 0
    n = len(planned.outcomes["eaoa"].result.decisions)
    names = {p.name for p in tmp_path.glob("*.png")}
    assert names == {"decisions.png"} | {f"decision-eaoa-{i + 1}.png" for i in range(n)}
    w, _ = _png_ok(tmp_path / "decisions.png")
    assert w > 1000  # one panel per decision, side by side


def test_path_file_is_drawn_alone(tmp_path, planned):
    from eaoa.export.pathio import write_path_csv

    csv_file = tmp_path / "survey.csv"
    write_path_csv(planned.outcomes["basic"].result.path, csv_file)
    out = tmp_path / "pics"
    res = runner.invoke(app, ["plot", "paper-1", "--path", str(csv_file), "-o", str(out)])
    assert res.exit_code == 0, res.output
    assert "survey" in res.stdout
    # a path file has no decisions: top, 3-D and comparison only
    assert sorted(p.name for p in out.glob("*.png")) == ["comparison.png", "top_view.png", "view_3d.png"]
    doc = _page(out / "index.html")
    rows = doc.xpath('//table[@id="comparison"]//tbody/tr')
    assert [r[0].text_content() for r in rows] == ["survey"]


def test_help_has_an_example():
    res = runner.invoke(app, ["plot", "--help"])
    assert res.exit_code == 0 and "Example:" in res.stdout and "--what" in res.stdout


@pytest.mark.parametrize(
    ("case", "args", "message"),
    [
        ("bad-what", ["paper-1", "--out", "{d}/pics", "--what", "top,heat"], "heat"),
        ("bad-method", ["paper-1", "--out", "{d}/pics", "-m", "astar"], "astar"),
        ("missing-scenario", ["{d}/nope.yaml", "--out", "{d}/pics"], "nope.yaml"),
        ("missing-path", ["paper-1", "--path", "{d}/nope.csv", "--out", "{d}/pics"], "nope.csv"),
        ("out-is-a-file", ["paper-1", "--out", "{d}/file.txt"], "file.txt"),
    ],
)
def test_bad_input_exit_2_one_line_nothing_written(tmp_path, case, args, message):
    (tmp_path / "file.txt").write_text("x")
    before = sorted(tmp_path.rglob("*"))
    proc = subprocess.run(
        [str(EAOA), "plot", *[a.format(d=tmp_path) for a in args]],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2, (case, proc.stderr)
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("eaoa: error: "), proc.stderr
    assert message in lines[0]
    assert sorted(tmp_path.rglob("*")) == before
