"""The map page as a file: valid HTML, self-contained, Leaflet and its licence inside."""

from __future__ import annotations

import base64
import json
from dataclasses import replace
from importlib import resources
from io import BytesIO

import lxml.html
import pytest
from PIL import Image

from eaoa.errors import UserInputError
from eaoa.webmap import map_data, write_map_page
from eaoa.webmap.page import LEAFLET_VERSION
from html_checks import StrictHTML


def _doc(path):
    text = path.read_text(encoding="utf-8")
    p = StrictHTML()
    p.feed(text)
    p.close()
    assert p.errors == [] and p.stack == []
    return text, lxml.html.fromstring(text)


def test_valid_html_with_leaflet_inlined(geo_page):
    text, doc = _doc(geo_page)
    assert doc.tag == "html" and doc.find("head/title").text == "EAOA plan — demo"
    scripts = doc.xpath("//script")
    assert scripts and all(s.get("src") is None for s in scripts)  # nothing loaded from elsewhere
    assert all(link.get("href", "").startswith("data:") for link in doc.xpath("//link"))
    shipped = resources.files("eaoa.webmap").joinpath("vendor/leaflet/leaflet.js").read_text("utf-8")
    assert shipped.startswith("/* @preserve\n * Leaflet " + LEAFLET_VERSION)
    assert any(s.text == shipped for s in scripts)
    licence = resources.files("eaoa.webmap").joinpath("vendor/leaflet/LICENSE").read_text("utf-8")
    assert "BSD 2-Clause License" in licence and licence in text
    css = "".join(s.text for s in doc.xpath("//style"))
    assert "url(images/" not in css  # Leaflet's pictures inlined, not looked up beside the page


def test_data_is_the_map_json(geo_plan, geo_images, geo_page):
    _, doc = _doc(geo_page)
    (node,) = doc.xpath('//script[@id="eaoa-map-data"]')
    assert node.get("type") == "application/json"
    data = json.loads(node.text)
    want = map_data(geo_plan, geo_images)
    assert data["area"] == want["area"] and data["obstacles"] == want["obstacles"]
    assert [m["path"] for m in data["methods"]] == [m["path"] for m in want["methods"]]
    # each eaoa detour names the figure holding its heatmap, which is in the page
    ids = {f.get("id"): f for f in doc.xpath("//figure")}
    eaoa = data["methods"][0]
    assert eaoa["detours"] and all(d["image"] in ids for d in eaoa["detours"])
    for i, d in enumerate(eaoa["detours"]):
        src = ids[d["image"]].find("img").get("src")
        png = base64.b64decode(src.split(",", 1)[1])
        assert png == open(geo_images[f"decision:eaoa:{i}"], "rb").read()


def test_table_and_sections(geo_plan, geo_page):
    _, doc = _doc(geo_page)
    rows = doc.xpath('//table[@id="comparison"]/tbody/tr')
    assert [r.xpath("string(td[1])") for r in rows] == list(geo_plan.outcomes)
    length = [float(r.xpath("string(td[2])")) for r in rows]
    assert length == pytest.approx([o.metrics.length_m for o in geo_plan.outcomes.values()], abs=0.05)
    n_runs = sum(len(o.result.runs) for o in geo_plan.outcomes.values())
    n_decisions = sum(len(o.result.decisions) for o in geo_plan.outcomes.values())
    assert len(doc.xpath('//section[@class="decision"]')) == n_decisions == 4
    assert len(doc.xpath('//section[@class="detour"]')) == n_runs - n_decisions > 0
    assert doc.xpath('//figure[@id="fig-top_view"]/img')  # the pictures stay below the map
    for img in doc.xpath("//img"):
        src = img.get("src")
        assert src.startswith("data:image/png;base64,")
        with Image.open(BytesIO(base64.b64decode(src.split(",", 1)[1]))) as im:
            im.verify()


def test_local_page_says_metres(local_page):
    _, doc = _doc(local_page)
    note = doc.xpath('string(//p[@id="frame-note"])')
    assert "local metres" in note and "no geographic origin" in note
    assert json.loads(doc.xpath('//script[@id="eaoa-map-data"]')[0].text)["crs"] == "local-metres"


def test_deterministic_and_small_without_pictures(geo_plan, tmp_path):
    a = write_map_page(geo_plan, tmp_path / "a")
    b = write_map_page(geo_plan, tmp_path / "b")
    assert a.read_bytes() == b.read_bytes()
    # Leaflet (~165 kB) + the data and the page's own code: well under 300 kB for the demo field
    assert a.stat().st_size < 300_000
    _doc(a)


def test_text_is_escaped(geo_plan, tmp_path):
    page = write_map_page(geo_plan, tmp_path, title="<b>field</b> & co")
    text, doc = _doc(page)
    assert "<b>field</b>" not in text and doc.find("head/title").text == "<b>field</b> & co"


def test_bad_image_names_the_key_and_writes_nothing(geo_plan, tmp_path):
    bad = tmp_path / "not.png"
    bad.write_text("hello")
    with pytest.raises(UserInputError, match=r"images\['top_view'\].*not a PNG"):
        write_map_page(geo_plan, tmp_path / "out", images={"top_view": bad})
    with pytest.raises(UserInputError, match=r"images\['x'\].*cannot read"):
        write_map_page(geo_plan, tmp_path / "out", images={"x": tmp_path / "missing.png"})
    assert not (tmp_path / "out").exists()


def test_every_shipped_file_is_package_data():
    """Leaflet and the page's script and style are in the package's data globs (pyproject)."""
    import fnmatch
    import tomllib
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    globs = tomllib.loads((root / "pyproject.toml").read_text("utf-8"))["tool"]["setuptools"][
        "package-data"
    ]["eaoa"]
    pkg = root / "src" / "eaoa"
    files = [p for p in (pkg / "webmap").rglob("*") if p.is_file() and p.suffix not in (".py", ".pyc")]
    assert any(p.name == "leaflet.js" for p in files)
    for p in files:
        rel = p.relative_to(pkg).as_posix()
        assert any(fnmatch.fnmatchcase(rel, g) and rel.count("/") == g.count("/") for g in globs), rel


def test_no_method_and_a_bare_path(geo_plan, tmp_path):
    """`eaoa plot` without a method, or with a path file only: no table, no detour, still a page."""
    from eaoa.path import Path
    from eaoa.pipeline import Comparison, Outcome

    empty = Comparison(geo_plan.scenario, geo_plan.coverage, {})
    _, doc = _doc(write_map_page(empty, tmp_path / "none"))
    assert not doc.xpath('//table[@id="comparison"]') and "No method was run" in doc.text_content()
    from eaoa.planners.base import PlanResult

    o = geo_plan.outcomes["eaoa"]
    bare = Outcome(PlanResult(method="flown", path=Path.from_points(o.result.path.points)), o.metrics, None)
    page = write_map_page(Comparison(geo_plan.scenario, geo_plan.coverage, {"flown": bare}), tmp_path / "one")
    _, doc = _doc(page)
    data = json.loads(doc.xpath('//script[@id="eaoa-map-data"]')[0].text)
    (m,) = data["methods"]
    assert m["name"] == "flown" and m["detours"] == [] and m["pieces"] == []
    assert m["metrics"]["min_clearance_m"] is None
    assert "No blocked run" in doc.text_content()


def test_map_page_bolds_the_cost_of_the_method_at_the_highest_coverage(geo_plan, tmp_path):
    """Through the page: basic made cheaper than eaoa but covering 6 pp less gets no bold
    energy; eaoa, at the highest coverage, gets it."""
    eaoa, basic = geo_plan.outcomes["eaoa"], geo_plan.outcomes["basic"]
    top = eaoa.metrics.coverage
    cheap = replace(basic, metrics=replace(basic.metrics, energy_kj=eaoa.metrics.energy_kj - 1.0,
                                           coverage=top - 0.06))
    comparison = replace(geo_plan, outcomes={"eaoa": eaoa, "basic": cheap})
    page = write_map_page(comparison, tmp_path)
    doc = lxml.html.fromstring(page.read_text(encoding="utf-8"))
    rows = {r.xpath("string(td[1])"): r for r in doc.xpath('//table[@id="comparison"]/tbody/tr')}
    energy = 4  # after the method's cell: length, turns, time, energy
    assert rows["eaoa"][energy].get("class") == "best"
    assert rows["basic"][energy].get("class") is None
    assert "at the highest coverage" in doc.xpath('string(//table[@id="comparison"]/../..)')
