"""Tests of eaoa.viz.report: a valid, self-contained, escaped HTML page holding every picture."""

from __future__ import annotations

import base64
import dataclasses
import re
from io import BytesIO

import lxml.html
import pytest
from PIL import Image

from eaoa.errors import UserInputError
from eaoa.planners.types import BypassShape, ObstacleRef, RunOutcome
from eaoa.viz.figures import render_figures
from eaoa.viz.report import decision_image_key, write_report
from html_checks import StrictHTML
from test_plotting import (
    make_coverage,
    make_decision,
    make_grid,
    make_metrics,
    make_results,
    make_scenario,
)


@pytest.fixture(scope="module")
def plan(tmp_path_factory):
    """Scenario, coverage, results (eaoa with 2 decisions), metrics and rendered images."""
    scenario = dataclasses.replace(make_scenario(), name='demo <&> "quoted"')
    grid = make_grid(scenario)
    results = make_results(grid)
    runs = (
        RunOutcome(((3, 0),), (ObstacleRef(0, "palm", "palm <p1>"),), BypassShape.DIRECT,
                   decision=make_decision("tree")),
        RunOutcome(((5, 1), (6, 1)), (ObstacleRef(1, "plate", "sign"),), BypassShape.HELD,
                   decision=make_decision("board")),
    )
    results["eaoa"] = dataclasses.replace(
        results["eaoa"], runs=runs, warnings=("cell (9, 0) <left> uncovered",)
    )
    coverage = make_coverage(grid)
    out = tmp_path_factory.mktemp("report")
    images = render_figures(out, scenario, coverage, results, make_metrics())
    return scenario, coverage, results, make_metrics(), images, out


def _write(plan, **kw):
    scenario, coverage, results, metrics, images, out = plan
    return write_report(out, scenario, coverage, results, metrics, images, **kw)


def test_render_figures_names_every_picture(plan):
    *_, images, out = plan
    assert set(images) == {
        "top_view",
        "view_3d",
        "comparison",
        decision_image_key("eaoa", 0),
        decision_image_key("eaoa", 1),
    }
    for path in images.values():
        with Image.open(path) as im:
            assert im.format == "PNG" and im.size[0] > 300
    assert sorted(p.name for p in out.glob("*.png")) == [
        "comparison.png",
        "decision-eaoa-1.png",
        "decision-eaoa-2.png",
        "top_view.png",
        "view_3d.png",
    ]


def test_report_is_valid_html(plan):
    text = _write(plan).read_text(encoding="utf-8")
    assert text.startswith("<!DOCTYPE html>")
    p = StrictHTML()
    p.feed(text)
    p.close()
    assert p.errors == [] and p.stack == []
    doc = lxml.html.fromstring(text)
    assert doc.tag == "html" and doc.find("head/title") is not None


def test_table_one_row_per_method_with_values(plan):
    _, _, _results, metrics, _, _ = plan
    doc = lxml.html.fromstring(_write(plan).read_text(encoding="utf-8"))
    (table,) = doc.xpath('//table[@id="comparison"]')
    head = [th.text_content() for th in table.xpath(".//thead//th")]
    assert head == [
        "Method",
        "Length [m]",
        "Turns [deg]",
        "Time [s]",
        "Energy [kJ]",
        "Coverage [%]",
        "Least clearance [m]",
        "Uncovered cells",
    ]
    rows = table.xpath(".//tbody/tr")
    assert [r[0].text_content() for r in rows] == list(metrics)
    by_method = {r[0].text_content(): [td.text_content() for td in r[1:]] for r in rows}
    assert by_method["eaoa"] == ["486.514", "1107.0", "97.714", "75.782", "99.50", "0.520", "0"]
    # the best energy and time are bold (eaoa's), the worst coverage (discard's) is not
    eaoa_row = next(r for r in rows if r[0].text_content() == "eaoa")
    assert eaoa_row[4].get("class") == "best" and eaoa_row[3].get("class") == "best"
    discard_row = next(r for r in rows if r[0].text_content() == "discard")
    assert discard_row[5].get("class") is None


def test_every_image_embedded_and_no_urls(plan):
    *_, images, _ = plan
    text = _write(plan).read_text(encoding="utf-8")
    assert not re.search(r"https?://", text, re.IGNORECASE)
    assert "<script" not in text.lower() and "<link" not in text.lower()
    doc = lxml.html.fromstring(text)
    srcs = [img.get("src") for img in doc.iter("img")]
    assert len(srcs) == len(images)
    embedded = []
    for src in srcs:
        assert src.startswith("data:image/png;base64,")
        embedded.append(base64.b64decode(src.split(",", 1)[1]))
    originals = sorted(open(p, "rb").read() for p in images.values())
    assert sorted(embedded) == originals  # each picture exactly once, byte for byte
    with Image.open(BytesIO(embedded[0])) as im:
        im.verify()


def test_sections_scenario_decisions_and_escaping(plan):
    _scenario, coverage, results, _, _, _ = plan
    text = _write(plan).read_text(encoding="utf-8")
    assert "demo &lt;&amp;&gt; &quot;quoted&quot;" in text
    assert "<&>" not in text and "<left>" not in text and "<p1>" not in text
    doc = lxml.html.fromstring(text)
    summary = doc.xpath('//h2[@id="scenario"]/following-sibling::dl[1]')[0].text_content()
    assert "100.0 m × 115.0 m" in summary
    assert f"{int(coverage.grid.kept.sum())} kept of 60" in summary
    assert "5 (1 palm, 1 plate, 1 tree, 1 box, 1 cylinder)" in summary
    sections = doc.xpath('//section[@class="decision"]')
    assert len(sections) == 2
    first = sections[0].text_content()
    d = results["eaoa"].decisions[0]
    assert "palm <p1>" in first  # the obstacle label (escaped in the source, text after parsing)
    assert f"({d.drone_cell[0]}, {d.drone_cell[1]})" in first
    assert f"({d.solution_cell[0]}, {d.solution_cell[1]})" in first
    assert f"({d.offset[0]:.2f}, {d.offset[1]:.2f}) m" in first
    assert len(sections[0].xpath(".//img")) == 1
    assert "cell (9, 0) <left> uncovered" in doc.text_content()  # the warning, as text


def test_report_deterministic_and_without_images(plan, tmp_path):
    a = _write(plan).read_bytes()
    b = _write(plan).read_bytes()
    assert a == b
    scenario, _coverage, _results, _metrics, _, _ = plan
    page = write_report(tmp_path / "bare", scenario, None, {}, {}, {}).read_text(encoding="utf-8")
    assert "No method was run." in page and "No figure." in page and "<img" not in page


def test_report_extra_and_missing_images(plan, tmp_path):
    scenario, coverage, results, metrics, images, _out = plan
    extra = dict(images, extra_view=images["top_view"])
    text = write_report(tmp_path / "x", scenario, coverage, results, metrics, extra).read_text(
        encoding="utf-8"
    )
    assert 'id="more"' in text and text.count("<img") == len(extra)
    with pytest.raises(UserInputError, match="images\\['top_view'\\]"):
        write_report(
            tmp_path / "y",
            scenario,
            coverage,
            results,
            metrics,
            {"top_view": str(tmp_path / "no.png")},
        )
    (tmp_path / "not.png").write_text("hello")
    with pytest.raises(UserInputError, match="not a PNG"):
        write_report(
            tmp_path / "z",
            scenario,
            coverage,
            results,
            metrics,
            {"top_view": str(tmp_path / "not.png")},
        )


def test_decision_sections_name_their_run(plan):
    """Each decision's section shows its run's obstacles and cells (`RunOutcome`)."""
    doc = lxml.html.fromstring(_write(plan).read_text(encoding="utf-8"))
    first, second = (s.text_content() for s in doc.xpath('//section[@class="decision"]'))
    assert "palm 'palm <p1>'" in first and "sign" not in first and "(3, 0)" in first
    assert "plate 'sign'" in second and "palm" not in second and "(5, 1), (6, 1)" in second
