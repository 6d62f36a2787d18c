"""Large fields: the decision pictures are capped, and the page still lists every decision.

The caps are lowered on paper-1 (4 decisions) so that the test stays fast; the same code path
draws the 1 km², 200-obstacle field of the benchmarks (`bench/run.py`, ``pictures_1km_s``).
"""

from __future__ import annotations

import lxml.html
import pytest
from PIL import Image

from eaoa.app.outputs import write_pictures
from eaoa.viz import figures


@pytest.fixture(scope="module")
def planned():
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    return compare(load_scenario("paper-1"), ["eaoa"])


def test_capped_pictures_are_complete(planned, tmp_path, monkeypatch):
    n = len(planned.outcomes["eaoa"].result.decisions)
    assert n >= 3, "paper-1 has a decision per obstacle in the way"
    monkeypatch.setattr(figures, "MAX_DECISION_FIGURES", 2)
    monkeypatch.setattr(figures, "MAX_OVERVIEW_PANELS", 2)
    monkeypatch.setattr(figures, "LARGE_FIELD_CELLS", 0)  # the large-field resolution too
    written = write_pictures(tmp_path, planned)
    names = sorted(p.name for p in tmp_path.glob("*.png"))
    assert names == ["comparison.png", "decision-eaoa-1.png", "decision-eaoa-2.png",
                     "decisions.png", "top_view.png", "view_3d.png"]
    assert written[-1].name == "index.html"
    for png in tmp_path.glob("*.png"):
        with Image.open(png) as im:
            im.verify()
    doc = lxml.html.fromstring(written[-1].read_text(encoding="utf-8"))
    sections = doc.xpath('//section[@class="decision"]')
    assert len(sections) == n  # every decision listed, with or without its picture
    assert [len(s.xpath(".//img")) for s in sections] == [1, 1] + [0] * (n - 2)
    assert f"the first 2 of {n} decisions" in doc.text_content()
    # the overview says it shows only the first panels
    with Image.open(tmp_path / "decisions.png") as im:
        assert im.size[0] > im.size[1]  # two panels side by side


def test_no_note_when_every_decision_is_drawn(planned, tmp_path):
    written = write_pictures(tmp_path, planned, what="decisions")
    n = len(planned.outcomes["eaoa"].result.decisions)
    assert len(list(tmp_path.glob("decision-eaoa-*.png"))) == n
    assert "heatmap pictures of the first" not in written[-1].read_text(encoding="utf-8")
