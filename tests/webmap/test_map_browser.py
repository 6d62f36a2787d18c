"""The map page in a real headless Chromium (playwright driving Debian's ``chromium``).

Offline: the browser context is set offline and every request that is not for the page's own
file is aborted and recorded, so a page that tried to fetch anything fails here. Every wait is
bounded. Skipped, with the reason, only when no system chromium is installed (``make test``
installs Debian's package first).
"""

from __future__ import annotations

import re
import shutil
from io import BytesIO

import numpy as np
import pytest
from PIL import Image

sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed")

TIMEOUT_MS = 10_000


def _chromium() -> str | None:
    for name in ("chromium", "chromium-browser"):
        found = shutil.which(name)
        if found:
            return found
    return None


@pytest.fixture(scope="module")
def browser():
    exe = _chromium()
    if exe is None:
        pytest.skip("no system chromium (Debian package 'chromium'; `make browser` installs it)")
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(
            executable_path=exe,
            timeout=60_000,
            args=["--host-resolver-rules=MAP * ~NOTFOUND", "--disable-gpu"],
        )
        try:
            yield b
        finally:
            b.close()


class Visit:
    """One page load: the page, its console errors and every request that left the file."""

    def __init__(self, browser, page_file, *, offline=True, tiles=None):
        self.context = browser.new_context(viewport={"width": 1280, "height": 800})
        self.context.set_default_timeout(TIMEOUT_MS)
        self.context.set_offline(offline)
        if offline:
            # Chromium 150 with playwright 1.66 applies the context's offline emulation to the
            # network but not to navigator.onLine on a page's first load (it reads true there and
            # false only after a toggle); a browser that is really offline reads false
            self.context.add_init_script(
                "Object.defineProperty(Navigator.prototype, 'onLine', {get: () => false});"
            )
        self.errors: list[str] = []
        self.outside: list[str] = []
        self.tiles: list[str] = []

        def route(r):
            url = r.request.url
            if url.startswith(("file:", "data:")):
                return r.continue_()
            if tiles is not None and re.match(r"https://tile\.openstreetmap\.org/\d+/\d+/\d+\.png$", url):
                self.tiles.append(url)
                return r.fulfill(status=200, content_type="image/png", body=tiles)
            self.outside.append(url)
            return r.abort()

        self.context.route("**/*", route)
        self.page = self.context.new_page()
        self.page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        self.page.on("pageerror", lambda e: self.errors.append(f"uncaught: {e}"))
        self.page.goto(page_file.as_uri(), timeout=TIMEOUT_MS)
        self.page.wait_for_selector("body[data-map-ready]", timeout=TIMEOUT_MS)

    def close(self):
        self.context.close()


@pytest.fixture
def geo(browser, geo_page):
    v = Visit(browser, geo_page)
    yield v
    v.close()


def _checkbox(page, text):
    label = page.locator(".leaflet-control-layers-overlays label", has_text=text)
    return label.locator("input")


def test_offline_no_console_errors_and_nothing_fetched(geo):
    page = geo.page
    assert page.locator("path.eaoa-area").count() == 1
    assert page.locator("path.eaoa-obstacle").count() >= 4  # plate posts are parts of one footprint
    assert page.locator("path.eaoa-zone").count() == 1
    assert page.locator("path.eaoa-home").count() == 1
    assert page.locator("path.eaoa-path-0").count() == 1 and page.locator("path.eaoa-path-1").count() == 1
    assert "offline: no basemap" in page.inner_text("#readout")
    assert page.locator(".leaflet-tile").count() == 0
    page.wait_for_timeout(300)  # let late errors, if any, arrive
    assert geo.errors == [] and geo.outside == []


def test_layers_toggle_a_path_and_the_obstacles(geo):
    page = geo.page
    box = _checkbox(page, "Path: eaoa")
    box.uncheck()
    assert page.locator("path.eaoa-path-0").count() == 0
    assert page.locator(".eaoa-detour-0").count() == 0  # its detour markers go with it
    assert page.locator("path.eaoa-path-1").count() == 1  # the other method stays
    box.check()
    assert page.locator("path.eaoa-path-0").count() == 1
    obstacles = _checkbox(page, "Obstacles")
    n = page.locator("path.eaoa-obstacle").count()
    obstacles.uncheck()
    assert page.locator("path.eaoa-obstacle").count() == 0
    obstacles.check()
    assert page.locator("path.eaoa-obstacle").count() == n
    assert geo.errors == []


def test_clicking_a_detour_shows_its_heatmap_and_numbers(geo, geo_plan):
    page = geo.page
    assert page.locator("#detour-heatmap").count() == 0
    markers = page.locator(".eaoa-detour-0")
    assert markers.count() == len(geo_plan.outcomes["eaoa"].result.decisions) == 4
    markers.nth(0).click()
    img = page.locator("#detour-heatmap")
    img.wait_for(state="visible")
    width = img.evaluate("i => i.complete ? i.naturalWidth : 0")
    assert width > 100
    body = page.inner_text("#detour-body")
    assert "eaoa — detour 1" in body and "tree 'oak'" in body
    for key in ("Obstacle", "Shape", "Offset", "Leg A → S"):
        assert key in body
    assert "selected" in markers.nth(0).get_attribute("class")
    # a method without frontal decisions: numbers, no heatmap
    page.locator(".eaoa-detour-1").nth(0).click()
    assert page.locator("#detour-heatmap").count() == 0
    assert "basic — detour 1" in page.inner_text("#detour-body")
    # the thick piece of a path picks the same detour as its marker
    page.locator("path.eaoa-piece-0").nth(0).click(force=True)
    assert page.locator("#detour-heatmap").count() == 1
    assert geo.errors == []


def _readout(page):
    m = re.search(r"lat (-?\d+\.\d+)°, lon (-?\d+\.\d+)°", page.inner_text("#readout"))
    assert m, page.inner_text("#readout")
    return float(m.group(1)), float(m.group(2))


def test_lat_lon_readout_follows_the_cursor(geo, geo_plan):
    page = geo.page
    home = page.locator("path.eaoa-home").bounding_box()
    page.mouse.move(home["x"] + home["width"] / 2, home["y"] + home["height"] / 2)
    lat, lon = _readout(page)
    sc = geo_plan.scenario
    # one screen pixel is well under a metre here; 2e-5 deg is about 2 m
    assert (lat, lon) == (pytest.approx(sc.home.lat, abs=2e-5), pytest.approx(sc.home.lon, abs=2e-5))
    page.mouse.move(home["x"] + 200, home["y"] - 150)
    lat2, lon2 = _readout(page)
    assert lat2 > lat and lon2 > lon  # up = north, right = east


def test_screenshot_is_a_picture(geo, tmp_path):
    page = geo.page
    page.locator(".eaoa-detour-0").nth(0).click()
    page.locator("#detour-heatmap").wait_for(state="visible")
    shot = page.screenshot(full_page=False)
    (tmp_path / "map.png").write_bytes(shot)
    with Image.open(BytesIO(shot)) as im:
        rgb = np.asarray(im.convert("RGB"), dtype=float)
    assert rgb.shape[:2] == (800, 1280)
    assert rgb.std() > 20
    colours = np.unique(rgb.reshape(-1, 3).astype(np.uint8) // 16, axis=0)
    assert len(colours) > 50
    # the methods' colours are drawn on the map (eaoa red, basic blue)
    box = page.locator("#map").bounding_box()
    x0, y0 = int(box["x"]), int(box["y"])
    inside = rgb[y0 : y0 + int(box["height"]), x0 : x0 + int(box["width"])]
    for colour in ((0xD6, 0x27, 0x28), (0x1F, 0x5F, 0xBF)):
        near = np.abs(inside - np.array(colour)).sum(axis=2) < 60
        assert near.sum() > 50, colour


def test_local_metres_page(browser, local_page, local_plan):
    v = Visit(browser, local_page)
    try:
        page = v.page
        assert page.locator(".leaflet-control-layers-base input").count() == 0  # no basemap
        home = page.locator("path.eaoa-home").bounding_box()
        page.mouse.move(home["x"] + home["width"] / 2, home["y"] + home["height"] / 2)
        m = re.search(r"x (-?\d+\.\d+) m, y (-?\d+\.\d+) m", page.inner_text("#readout"))
        assert m
        hx, hy = local_plan.scenario.home_xy
        assert abs(float(m.group(1)) - hx) < 1.0 and abs(float(m.group(2)) - hy) < 1.0
        assert page.locator("path.eaoa-path-0").count() == 1
        assert v.errors == [] and v.outside == []
    finally:
        v.close()


def test_online_basemap_tiles_drawn_under_the_plan(browser, geo_page):
    buf = BytesIO()
    Image.new("RGB", (256, 256), (170, 211, 223)).save(buf, format="PNG")
    v = Visit(browser, geo_page, offline=False, tiles=buf.getvalue())
    try:
        page = v.page
        page.wait_for_selector(".eaoa-tiles-osm img.leaflet-tile-loaded", timeout=TIMEOUT_MS)
        assert v.tiles and "offline" not in page.inner_text("#readout")
        assert page.locator("path.eaoa-path-0").count() == 1
        assert v.errors == [] and v.outside == []
    finally:
        v.close()


def test_a_page_without_methods_runs_clean(browser, geo_plan, tmp_path):
    from eaoa.pipeline import Comparison
    from eaoa.webmap import write_map_page

    page_file = write_map_page(Comparison(geo_plan.scenario, geo_plan.coverage, {}), tmp_path)
    v = Visit(browser, page_file)
    try:
        assert v.page.locator("path.eaoa-area").count() == 1
        assert v.page.locator("path.eaoa-path-0").count() == 0
        assert v.errors == [] and v.outside == []
    finally:
        v.close()


def test_eaoa_plot_writes_the_map_page(browser, tmp_path):
    """Through the command line: `eaoa plot` writes index.html as the map page, and it works."""
    from typer.testing import CliRunner

    from eaoa.cli.main import app

    out = tmp_path / "pics"
    res = CliRunner().invoke(app, ["plot", "demo", "-m", "eaoa", "--what", "decisions", "--out", str(out), "-q"])
    assert res.exit_code == 0, res.output
    v = Visit(browser, out / "index.html")
    try:
        page = v.page
        assert page.locator("path.eaoa-path-0").count() == 1
        page.locator(".eaoa-detour-0").nth(1).click()
        page.locator("#detour-heatmap").wait_for(state="visible")
        assert "eaoa — detour 2" in page.inner_text("#detour-body")
        assert v.errors == [] and v.outside == []
    finally:
        v.close()


def test_a_flown_track_is_drawn_with_its_events_and_its_own_layer(browser, geo_plan, tmp_path):
    """`eaoa sim`'s page: each flight as flown, a dotted line with a marker per replan, under
    its own "Flown:" layer that turns it off."""
    from eaoa.webmap import FlownTrack, write_map_page

    pts = np.asarray(geo_plan.outcomes["eaoa"].result.path.points, dtype=float)
    flown = pts + np.array([1.0, 1.0, 0.0])  # beside the plan, as a flight drifts
    track = FlownTrack("eaoa", flown, (("detour", tuple(flown[3]), "a pop-up ahead"),
                                       ("hover", tuple(flown[5]), "nothing safe in time")))
    page_file = write_map_page(geo_plan, tmp_path, flown=[track])
    v = Visit(browser, page_file)
    try:
        page = v.page
        assert page.locator("path.eaoa-flown-0").count() == 1
        assert page.locator("path.eaoa-event-detour").count() == 1
        assert page.locator("path.eaoa-event-hover").count() == 1
        _checkbox(page, "Flown: eaoa").uncheck()
        assert page.locator("path.eaoa-flown-0").count() == 0
        assert page.locator("path.eaoa-path-0").count() == 1  # the plan stays
        assert v.errors == [] and v.outside == []
    finally:
        v.close()
