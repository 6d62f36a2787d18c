"""An independent checker of SPEC §8 for any method's planned path.

It uses none of the planner's machinery (no `Scene` index, no `PathChecker`, no `NoFlyRouter`):

1. collision-free — every segment's distance to every obstacle solid by brute force over ALL
   obstacles with the solid's own ``segment_distance``, and a dense-sampling cross-check (points
   every 0.1 m along each segment: ``distance`` ≥ clearance − tol and never ``contains``);
2. never inside a no-fly zone — each segment's 2-D line must not meet a zone's interior
   (shapely ``relate_pattern(line, zone, 'T********')``);
3. altitude within [frame.h_min, uav.max_altitude];
plus: at least 2 points, all finite, kinds aligned and valid. Determinism (SPEC §8.4) and the
reported-length check need planning twice / writing files; `csv_bytes` and `csv_length` help.
"""

from __future__ import annotations

import io

import numpy as np
import shapely

from eaoa.export.pathio import read_path_csv, write_path_csv
from eaoa.path import Path, SegmentKind
from eaoa.scenario.types import Scenario

__all__ = ["assert_plan_ok", "check_plan", "csv_bytes", "csv_length"]

SAMPLE_STEP = 0.1  #: spacing of the dense-sampling cross-check [m]


def _points_of(path) -> np.ndarray:
    pts = path.points if isinstance(path, Path) else path
    return np.asarray(pts, dtype=float).reshape(-1, 3)


def check_plan(scenario: Scenario, path, *, tol: float = 1e-6) -> list[str]:
    """Every violation of SPEC §8.1–8.3 by ``path`` (a `Path` or an (N, 3) array); [] = ok."""
    problems: list[str] = []
    pts = _points_of(path)
    if len(pts) < 2:
        return [f"path has {len(pts)} point(s), needs at least 2"]
    if not np.all(np.isfinite(pts)):
        return ["path has non-finite coordinates"]
    if isinstance(path, Path):
        kinds = np.asarray(path.kinds)
        valid = {int(k) for k in SegmentKind}
        if len(kinds) != len(pts) - 1:
            problems.append(f"{len(kinds)} kinds for {len(pts)} points")
        elif not set(kinds.tolist()) <= valid:
            problems.append(f"unknown segment kinds {sorted(set(kinds.tolist()) - valid)}")
    uav = scenario.uav
    c = float(uav.clearance)
    z_lo, z_hi = float(scenario.frame.h_min), float(uav.max_altitude)
    z = pts[:, 2]
    low = np.flatnonzero((z < z_lo - tol) | (z > z_hi + tol))
    for i in low[:5]:
        problems.append(f"point {i} at altitude {z[i]:.4f} m outside [{z_lo}, {z_hi}]")
    p0, p1 = pts[:-1], pts[1:]
    # (1) brute force over every obstacle with its own exact segment distance
    for ob in scenario.obstacles:
        name = f"{ob.kind} {getattr(ob, 'name', '')!r}"
        d = np.asarray(ob.segment_distance(p0, p1), dtype=float)
        bad = np.flatnonzero(~(d >= c - tol))
        for i in bad[:3]:
            problems.append(
                f"segment {i} {p0[i].round(3).tolist()}→{p1[i].round(3).tolist()} is "
                f"{d[i]:.4f} m from {name} (clearance {c})"
            )
    # (1') dense sampling: distance and containment at points every SAMPLE_STEP
    seg = np.linalg.norm(p1 - p0, axis=1)
    counts = np.maximum(np.ceil(seg / SAMPLE_STEP).astype(int), 1)
    idx = np.repeat(np.arange(len(seg)), counts + 1)
    starts = np.concatenate([[0], np.cumsum(counts + 1)[:-1]])
    frac = (np.arange(len(idx)) - np.repeat(starts, counts + 1)) / np.repeat(counts, counts + 1)
    samples = p0[idx] + frac[:, None] * (p1 - p0)[idx]
    for ob in scenario.obstacles:
        name = f"{ob.kind} {getattr(ob, 'name', '')!r}"
        d = np.asarray(ob.distance(samples), dtype=float)
        inside = np.asarray(ob.contains(samples), dtype=bool)
        bad = np.flatnonzero(~(d >= c - tol) | inside)
        if len(bad):
            k = bad[0]
            problems.append(
                f"sample {samples[k].round(3).tolist()} of segment {idx[k]} is {d[k]:.4f} m "
                f"from {name}{' (inside)' if inside[k] else ''}"
            )
    # (2) no-fly zones: the 2-D line must not meet a zone's interior
    for zi, zone in enumerate(scenario.no_fly_zones):
        for i in range(len(p0)):
            a, b = p0[i, :2], p1[i, :2]
            geom = shapely.Point(a) if np.allclose(a, b, atol=1e-12) else shapely.LineString([a, b])
            if geom.relate_pattern(zone, "T********"):
                problems.append(f"segment {i} {a.round(3).tolist()}→{b.round(3).tolist()} "
                                f"enters no-fly zone {zi}")
    return problems


def assert_plan_ok(scenario: Scenario, path, *, tol: float = 1e-6, label: str = "") -> None:
    """Fail with every violation listed when ``path`` breaks SPEC §8.1–8.3."""
    problems = check_plan(scenario, path, tol=tol)
    if problems:
        head = f"{label}: " if label else ""
        raise AssertionError(head + f"{len(problems)} violation(s):\n  " + "\n  ".join(problems[:20]))


def csv_bytes(path: Path) -> bytes:
    """The bytes `eaoa.export.pathio.write_path_csv` writes for ``path``."""
    buf = io.StringIO()
    write_path_csv(path, buf)
    return buf.getvalue().encode()


def csv_length(text: str | bytes) -> float:
    """Length of the path read back from CSV text [m], recomputed here from the vertices."""
    if isinstance(text, bytes):
        text = text.decode()
    pts = read_path_csv(io.StringIO(text)).points
    return float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum())
