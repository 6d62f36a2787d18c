"""The survey camera model (SPEC §17, `eaoa.survey`): the table against the makers' numbers and a
pinhole projection done here, the line spacing measured on the planned lines with shapely, the
coverage of the photos against point sampling, `plan --json`'s ``survey`` and the refusals."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path as FsPath

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString
from typer.testing import CliRunner

from eaoa.cli.main import app
from eaoa.metrics import coverage_report
from eaoa.path import Path, SegmentKind
from eaoa.scenario.load import load_scenario
from eaoa.survey import CAMERAS, scenario_survey, survey_geometry
from eaoa.topview.plan import plan_coverage, scenario_cell_size

EAOA = str(FsPath(sys.executable).with_name("eaoa"))

#: The makers' published numbers, typed here from their spec sheets (not read from the table):
#: sensor [mm], real focal length [mm], image [px].
PUBLISHED = {
    "zenmuse-p1-35": ((35.9, 24.0), 35.0, (8192, 5460)),
    "mavic-3e": ((17.3, 13.0), 12.29, (5280, 3956)),
    "matrice-3m": ((17.3, 13.0), 12.29, (5280, 3956)),
    "phantom-4-pro": ((13.2, 8.8), 8.8, (5472, 3648)),
    "generic-1inch": ((13.2, 8.8), 8.8, (5472, 3648)),
}


def _pinhole_ground(sensor, focal, px, height):
    """The ground rectangle and GSD by casting rays through the sensor's corners and through two
    neighbouring pixel centres of a pinhole camera at ``height`` looking down."""
    w, h = sensor
    corners = np.array([[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2]])
    ground = corners * height / focal  # similar triangles of each ray: x_g = x_s · H / f
    rect = shapely.Polygon(ground)
    # neighbouring pixel centres along each axis; the coarser of the two is the GSD
    steps = np.array([[w / px[0], 0.0], [0.0, h / px[1]]])  # mm per pixel
    gsd = max(np.linalg.norm(s * height / focal) for s in steps)
    x0, y0, x1, y1 = rect.bounds
    return x1 - x0, y1 - y0, gsd


@pytest.mark.parametrize("name", list(PUBLISHED))
@pytest.mark.parametrize("height", [30.0, 80.0, 120.0])
def test_table_ground_size_and_gsd_by_a_pinhole(name, height):
    sensor, focal, px = PUBLISHED[name]
    cam = CAMERAS[name]
    assert cam.sensor_mm == sensor and cam.focal_mm == focal and cam.image_px == px
    assert cam.source  # each number has its source
    W, L, gsd = _pinhole_ground(sensor, focal, px, height)
    sv = survey_geometry(cam, 0.7, 0.8, height)
    assert sv.image_ground_m == pytest.approx((W, L), rel=1e-9)
    assert W > L  # the long side lies across the track
    assert sv.gsd_cm == pytest.approx(100 * gsd, rel=1e-9)
    assert sv.line_spacing_m == pytest.approx(0.3 * W) and sv.trigger_m == pytest.approx(0.2 * L)


def test_the_makers_gsd_figures():
    # DJI: Zenmuse P1 35 mm 1.26 cm/px at 100 m... within 2 %; Phantom 4 Pro H/36.5 cm/px
    # (DJI's GSD rule for the 24 mm 1-inch camera: 2.74 cm at 100 m)
    p1 = survey_geometry(CAMERAS["zenmuse-p1-35"], 0, 0, 100.0).gsd_cm
    p4 = survey_geometry(CAMERAS["phantom-4-pro"], 0, 0, 100.0).gsd_cm
    assert p1 == pytest.approx(1.26, rel=0.02)
    assert p4 == pytest.approx(100 / 36.5, rel=0.02)


def _write(tmp_path, camera="{model: mavic-3e}", survey="{side_overlap: 0.7, front_overlap: 0.8}",
           extra="", name="sv.yaml"):
    text = f"""name: sv
area: {{polygon: [[0, 0], [100, 0], [100, 60], [0, 60]]}}
origin: {{lat: 44.05, lon: -123.07, alt: 130}}
uav: {{altitude: 30, max_altitude: 60}}
frame: {{h_max: 40}}
camera: {camera}
{"" if survey is None else f"survey: {survey}"}
{extra}
"""
    f = tmp_path / name
    f.write_text(text)
    return f


def _lines(path: Path) -> list[np.ndarray]:
    """The sweep lines of a phase-1 path: runs of consecutive SWEEP segments."""
    out, cur = [], []
    for i, k in enumerate(path.kinds):
        if k == SegmentKind.SWEEP:
            cur = cur or [path.points[i]]
            cur.append(path.points[i + 1])
        elif cur:
            out.append(np.array(cur))
            cur = []
    if cur:
        out.append(np.array(cur))
    return out


@pytest.mark.parametrize(("model", "side"), [("mavic-3e", 0.7), ("phantom-4-pro", 0.6),
                                             ("zenmuse-p1-35", 0.3)])
def test_side_overlap_measured_between_the_lines_image_strips(tmp_path, model, side):
    sc = load_scenario(_write(tmp_path, f"{{model: {model}}}", f"{{side_overlap: {side}}}"))
    cov = plan_coverage(sc)
    sensor, focal, _ = PUBLISHED[model]
    W = 30.0 * max(sensor) / focal  # across the track
    lines = _lines(cov.path)
    assert len(lines) >= 2
    strips = [LineString(ln[:, :2]).buffer(W / 2, cap_style="flat") for ln in lines]
    for a, b, la in zip(strips, strips[1:], lines, strict=False):
        length = LineString(la[:, :2]).length
        overlap = shapely.intersection(a, b).area / length / W
        assert overlap == pytest.approx(side, abs=0.02)


def _photos_by_hand(path: Path, d: float):
    """Photo positions and headings: every d metres of horizontal flight, from the start of the
    first survey leg to the end of the last (a walk along the legs, one by one)."""
    sweep = [i for i, k in enumerate(path.kinds) if k == SegmentKind.SWEEP]
    pos, head, carry = [], [], 0.0  # carry: distance since the last photo
    for i in range(sweep[0], sweep[-1] + 1):
        a, b = path.points[i], path.points[i + 1]
        seg = math.hypot(*(b[:2] - a[:2]))
        if seg < 1e-9:
            continue
        u = (b[:2] - a[:2]) / seg
        t = 0.0 if not pos else d - carry
        while t <= seg + 1e-9:
            pos.append(a + (b - a) * (t / seg))
            head.append(u)
            t += d
        carry = seg - (t - d)
    return np.array(pos), np.array(head)


def _sampled_coverage(sc, path, W, L, d, step=0.5):
    xs, ys = np.meshgrid(np.arange(step / 2, 100, step), np.arange(step / 2, 60, step))
    pts = np.column_stack([xs.ravel(), ys.ravel()])
    seen = np.zeros(len(pts), dtype=bool)
    pos, head = _photos_by_hand(path, d)
    for p, u in zip(pos, head, strict=True):
        s = p[2] / sc.uav.altitude
        rel = pts - p[:2]
        along = rel @ u
        across = rel @ np.array([-u[1], u[0]])
        seen |= (np.abs(along) <= L * s / 2) & (np.abs(across) <= W * s / 2)
    return seen.mean()


def test_coverage_is_that_of_the_photos(tmp_path):
    sc = load_scenario(_write(tmp_path, survey="{side_overlap: 0.2, front_overlap: 0.5}"))
    cov = plan_coverage(sc)
    sv = scenario_survey(sc)
    W, L = sv.image_ground_m
    d = 0.5 * L
    full = coverage_report(cov.path, sc, cov.grid)
    assert full.rate == pytest.approx(_sampled_coverage(sc, cov.path, W, L, d), abs=0.01)
    assert full.rate > 0.99
    # every other line flown: the photos leave strips unseen, and the rate says so
    lines = _lines(cov.path)
    kept = [ln for k, ln in enumerate(lines) if k % 2 == 0]
    pts = np.vstack(kept)
    kinds = []
    for ln in kept:
        kinds += [SegmentKind.SWEEP] * (len(ln) - 1) + [SegmentKind.TRANSITION]
    sparse = Path(pts, np.array(kinds[:-1], dtype=np.int8))
    rep = coverage_report(sparse, sc, cov.grid)
    assert rep.rate == pytest.approx(_sampled_coverage(sc, sparse, W, L, d), abs=0.01)
    assert rep.rate < 0.9 and rep.cells_covered_ratio < 0.9


def test_the_grid_cells_are_the_survey_cells(tmp_path):
    sc = load_scenario(_write(tmp_path, "{model: phantom-4-pro}",
                              "{side_overlap: 0.65, front_overlap: 0.75}"))
    W, L = 30 * 13.2 / 8.8, 30 * 8.8 / 8.8
    assert scenario_cell_size(sc) == pytest.approx((0.35 * W, 0.25 * L))


def test_own_camera_keys(tmp_path):
    sc = load_scenario(_write(tmp_path, "{sensor_mm: [23.5, 15.6], focal_mm: 16, "
                              "image_px: [6000, 4000]}", "{side_overlap: 0.5, front_overlap: 0.6}"))
    sv = scenario_survey(sc)
    assert sv.image_ground_m == pytest.approx((30 * 23.5 / 16, 30 * 15.6 / 16))
    assert sv.gsd_cm == pytest.approx(100 * 30 * 23.5 / 16 / 6000)


def test_plan_json_has_the_survey_object(tmp_path):
    f = _write(tmp_path, survey="{side_overlap: 0.6, front_overlap: 0.7}")
    res = CliRunner().invoke(app, ["plan", str(f), "--json", "-m", "eaoa"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    s = doc["survey"]
    assert set(s) == {"gsd_cm", "image_ground_m", "line_spacing_m", "trigger_m", "photos"}
    W, L = 30 * 17.3 / 12.29, 30 * 13.0 / 12.29
    assert s["image_ground_m"] == pytest.approx([W, L])
    assert s["line_spacing_m"] == pytest.approx(0.4 * W)
    assert s["trigger_m"] == pytest.approx(0.3 * L)
    assert s["gsd_cm"] == pytest.approx(100 * 30 * max(17.3 / 5280, 13.0 / 3956) / 12.29)
    sc = load_scenario(f)
    pos, _ = _photos_by_hand(plan_coverage(sc).path, 0.3 * L)
    assert s["photos"] == len(pos)
    assert doc["methods"]["eaoa"]["coverage"] > 0.99


def test_without_survey_the_footprint_model_stays(tmp_path):
    """A camera model alone changes nothing of the plan (SPEC §17: without survey: the paper's
    footprint model)."""
    a = _write(tmp_path, "{model: mavic-3e}", None, name="a.yaml")
    b = _write(tmp_path, "{}", None, name="b.yaml")
    out = [CliRunner().invoke(app, ["plan", str(f), "--json"]) for f in (a, b)]
    assert all(r.exit_code == 0 for r in out), out[0].output
    assert out[0].stdout == out[1].stdout
    assert "survey" not in json.loads(out[0].stdout)


@pytest.mark.parametrize(("camera", "survey", "extra", "message"), [
    ("{model: zenmuse-p2}", "{}", "", r"camera.model: 'zenmuse-p2' is not a known camera \(did "
     r"you mean 'zenmuse-p1-35'\?\); known: zenmuse-p1-35, mavic-3e"),
    ("{}", "{side_overlap: 0.7}", "", r"survey: needs a survey camera: camera: \{model: NAME\}"),
    ("{sensor_mm: [13.2, 8.8], focal_mm: 8.8}", "{}", "", r"camera.image_px: sensor_mm, "
     r"focal_mm and image_px go together"),
    ("{model: mavic-3e, focal_mm: 10}", "{}", "", r"camera.focal_mm: give camera.model or"),
    ("{model: mavic-3e}", "{side_overlap: 1.0}", "", r"survey.side_overlap"),
    ("{model: mavic-3e}", "{}", "grid: {cell_width: 5, cell_length: 5}",
     r"grid.cell_width: the survey sets the cells"),
])
def test_bad_survey_inputs_one_line_exit_2(tmp_path, camera, survey, extra, message):
    import re

    f = _write(tmp_path, camera, survey, extra)
    proc = subprocess.run([EAOA, "plan", str(f), "--json"], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2, proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and re.search(message, lines[0]), proc.stderr
    assert proc.stdout == ""
