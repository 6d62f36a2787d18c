"""Plans and map pages shared by the map page tests (built once per session)."""

from __future__ import annotations

import sys
from importlib import resources
from pathlib import Path as FsPath

import pytest
import yaml

sys.path.insert(0, str(FsPath(__file__).resolve().parents[1]))  # tests/html_checks.py

METHODS = ("eaoa", "basic")


def _images(comparison, out):
    """The decision heatmaps as the report draws them, and a small stand-in top view."""
    from PIL import Image

    from eaoa.viz.figures import render_figures

    results = {k: o.result for k, o in comparison.outcomes.items()}
    images = render_figures(out, comparison.scenario, comparison.coverage, results, what="decisions")
    top = out / "top_view.png"
    Image.new("RGB", (40, 30), (200, 120, 40)).save(top)
    return {"top_view": str(top), **images}


@pytest.fixture(scope="session")
def geo_plan():
    """The built-in demo field (it has a geographic origin), planned by eaoa and basic."""
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    return compare(load_scenario("demo"), list(METHODS))


@pytest.fixture(scope="session")
def local_plan(tmp_path_factory):
    """The demo field without its origin: a scenario in local metres only."""
    from eaoa.pipeline import compare
    from eaoa.scenario.load import parse_scenario

    src = resources.files("eaoa.scenario.builtin").joinpath("demo.yaml")
    doc = yaml.safe_load(src.read_text(encoding="utf-8"))
    del doc["origin"]
    doc["name"] = "demo-local"
    target = tmp_path_factory.mktemp("local") / "demo-local.yaml"
    target.write_text(yaml.safe_dump(doc), encoding="utf-8")
    return compare(parse_scenario(doc, target), list(METHODS))


@pytest.fixture(scope="session")
def geo_images(geo_plan, tmp_path_factory):
    return _images(geo_plan, tmp_path_factory.mktemp("geo-pics"))


@pytest.fixture(scope="session")
def geo_page(geo_plan, geo_images, tmp_path_factory):
    from eaoa.webmap import write_map_page

    return write_map_page(geo_plan, tmp_path_factory.mktemp("geo-page"), images=geo_images)


@pytest.fixture(scope="session")
def local_page(local_plan, tmp_path_factory):
    from eaoa.webmap import write_map_page

    return write_map_page(local_plan, tmp_path_factory.mktemp("local-page"))
