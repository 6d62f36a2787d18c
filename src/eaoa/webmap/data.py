"""The map page's data: one JSON document of everything the page draws (no HTML here).

Coordinates are Leaflet ``[lat, lng]`` pairs. A scenario with an ``origin`` is projected to WGS84
lat/lon [deg] through its own azimuthal equidistant projection (`eaoa.geo.LocalProjection`, SPEC
§1), rounded to 1e-7° (about 1 cm). A scenario in local metres without an origin is drawn in
Leaflet's ``CRS.Simple`` with ``[y, x]`` in metres (rounded to 1 mm); the page says so.

Detours: every blocked run a planner reports in ``result.runs`` (`RunOutcome`) is one detour,
placed at the centre of its blocked grid cells; when the run has a `Decision` (EAOA), the
detour carries that decision's numbers and the key of its heatmap picture
(``images["decision:<method>:<i>"]``, as the report draws them). Each contiguous piece of the path flown as `SegmentKind.DETOUR` is
matched to the detour nearest its midpoint, so clicking the piece or the marker shows the same.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely

from eaoa.geo import LocalProjection
from eaoa.metrics import shown_metrics
from eaoa.path import SegmentKind
from eaoa.viz.decisions import decision_summary
from eaoa.viz.shapes import footprint_of, height_range
from eaoa.viz.styles import method_style, obstacle_style

__all__ = ["FlownTrack", "map_data", "method_line"]


@dataclass(frozen=True, eq=False)
class FlownTrack:
    """A flight as flown (`eaoa sim`): its ``name``, the samples ``xyz`` (N, 3) [m] and its
    onboard events (kind, (x, y, z), note) — drawn on the map page beside the planned paths."""

    name: str
    xyz: np.ndarray
    events: tuple[tuple[str, tuple[float, float, float], str], ...] = ()


def method_line(method: str, index: int) -> tuple[str, str]:
    """(colour, SVG dash pattern) of a method's path: the pictures' style (`eaoa.viz.styles`),
    matplotlib's dashes (in line widths) scaled for a 3 px line."""
    style = method_style(method, index)
    ls = style.get("linestyle", "-")
    dash = "" if isinstance(ls, str) else " ".join(f"{2.0 * v:g}" for v in ls[1])
    return str(style["color"]), dash


class _Projector:
    """Local metres (x east, y north) -> Leaflet [lat, lng] pairs, geographic or CRS.Simple."""

    def __init__(self, scenario) -> None:
        origin = scenario.projection_origin
        self.geographic = origin is not None
        if self.geographic:
            self._proj = LocalProjection(float(origin.lat), float(origin.lon))

    def __call__(self, xy) -> list[list[float]]:
        """(N, 2+) local points [m] -> [[lat, lng], ...]."""
        p = np.atleast_2d(np.asarray(xy, dtype=float))
        if not p.size:
            return []
        if self.geographic:
            lon, lat = self._proj.to_lonlat(p[:, 0], p[:, 1])
            out = np.column_stack([lat, lon]).round(7)
        else:
            out = np.column_stack([p[:, 1], p[:, 0]]).round(3)
        return out.tolist()


def _polygons(geom) -> list:
    """The polygon parts of a shapely geometry (empty for None / empty / non-areal)."""
    if geom is None or geom.is_empty:
        return []
    if geom.geom_type == "Polygon":
        return [geom]
    return [p for g in getattr(geom, "geoms", ()) for p in _polygons(g)]


def _rings(geom, project: _Projector) -> list[list[list[list[float]]]]:
    """Leaflet multi-polygon coordinates: [polygon [ring [lat, lng]...]...]; the closing vertex
    of each ring is dropped (Leaflet closes rings itself)."""
    out = []
    for poly in _polygons(geom):
        rings = [poly.exterior, *poly.interiors]
        out.append([project(np.asarray(r.coords)[:-1, :2]) for r in rings])
    return out


#: Footprints are drawn simplified to this tolerance [m] (a circle's 64 sides need far fewer).
DRAW_TOLERANCE_M = 0.02


def _simplified(geom):
    return None if geom is None else geom.simplify(DRAW_TOLERANCE_M, preserve_topology=True)


def _detour_pieces(path) -> list[tuple[int, int]]:
    """(first, last) point index of each contiguous run of DETOUR segments of ``path``."""
    kinds = np.asarray(path.kinds)
    if not len(kinds):
        return []
    is_d = np.concatenate([[False], kinds == int(SegmentKind.DETOUR), [False]]).astype(np.int8)
    edges = np.flatnonzero(np.diff(is_d))
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2], strict=True)]




def _fmt(v: float | None, unit: str = " m", digits: int = 2) -> str:
    return "—" if v is None else f"{v:.{digits}f}{unit}"


def _detours(method: str, result, comparison, project: _Projector, images) -> list[dict]:
    """One entry per blocked run of ``result`` (see the module docstring)."""
    runs = result.runs
    grid = comparison.coverage.grid
    H = float(comparison.scenario.uav.altitude)
    out = []
    n_decisions = 0  # index of the run's decision among the result's decisions
    for i, run in enumerate(runs):
        cells = np.asarray(run.cells, dtype=int).reshape(-1, 2)
        d = run.decision
        j = n_decisions
        n_decisions += d is not None
        if not len(cells):
            continue
        centres = grid.centres(cells[:, 0], cells[:, 1])
        lateral = run.lateral_m
        altitude = run.altitude_m
        vertical = None if altitude is None else altitude - H
        offset = None if lateral is None else float(np.hypot(lateral, vertical or 0.0))
        shape = str(run.shape)
        # the leg from A to the bypass point S, one cell ahead of the blocked cell (paper §4)
        leg = float(np.hypot(grid.cell_length, offset)) if (offset is not None and shape == "direct") else None
        items = [
            ("Obstacle", run.description),
            ("Shape", shape),
            ("Offset (lateral, vertical)", f"{_fmt(lateral)}, {_fmt(vertical)}"),
            ("Offset |S − M|", _fmt(offset)),
            ("Leg A → S", _fmt(leg, digits=3)),
            ("Blocked cells", ", ".join(f"({r}, {c})" for r, c in cells.tolist())),
        ]
        entry: dict[str, Any] = {
            "id": f"{method}-{i + 1}",
            "index": i,
            "at": project(centres.mean(axis=0))[0],
            "cells": [project(grid.cell_corners(int(r), int(c))) for r, c in cells.tolist()],
            "title": f"{method} — detour {i + 1}",
            "image_key": None,
            "decision": d is not None,
        }
        if d is not None:
            entry["title"] += f": {decision_summary(d)}"
            items.insert(1, ("Decision", decision_summary(d)))
            items += [
                ("Frame", f"{d.frame.width:.2f} m × {d.frame.height:.2f} m, "
                          f"Γ {d.frame.rows} × {d.frame.cols}"
                          + (f", grown {d.growth}×" if d.growth else "")),
                ("Strategy", f"{d.strategy} ({d.objective})"),
            ]
            key = f"decision:{method}:{j}"
            if key in images:
                entry["image_key"] = key
        items += [("Note", str(n)) for n in run.notes]
        # SPEC §18: the ways a choosing method priced, the one taken first
        for w in sorted(run.choices, key=lambda w: not w.taken):
            state = {True: "", False: ", not admissible", None: ", not checked"}[w.admissible]
            items.append(("Taken: " + w.label if w.taken else "Way: " + w.label,
                          f"{w.shape}, {w.price_kj:.3f} kJ, {w.unseen} cell(s) unseen{state}"))
        entry["items"] = items
        entry["_xy"] = centres.mean(axis=0)
        out.append(entry)
    return out


def _pieces(path, detours: list[dict], project: _Projector) -> list[dict]:
    """The detour pieces of ``path``: their points, flown length [m], highest point [m] and the
    detour (index into ``detours``) nearest their midpoint, or None."""
    pts = np.asarray(path.points, dtype=float)
    out = []
    at = np.array([d["_xy"] for d in detours]) if detours else np.zeros((0, 2))
    for a, b in _detour_pieces(path):
        seg = pts[a : b + 1]
        mid = seg[:, :2].mean(axis=0)
        near = int(np.argmin(np.hypot(*(at - mid).T))) if len(at) else None
        out.append(
            {
                "points": project(seg[:, :2]),
                "length_m": round(float(np.linalg.norm(np.diff(seg, axis=0), axis=1).sum()), 3),
                "top_m": round(float(seg[:, 2].max()), 3),
                "detour": near,
            }
        )
    return out


def map_data(comparison, images: Mapping[str, Any] | None = None,
             flown: Sequence[FlownTrack] = ()) -> dict:
    """The JSON document the map page draws, for a `eaoa.pipeline.Comparison`.

    Keys: ``crs`` ("geographic" or "local-metres"), ``origin`` ({lat, lon} or None), ``bounds``
    ([[south, west], [north, east]] of the area, the home and the paths:
    the page fits them in view), ``area``, ``zones`` and ``obstacles`` (each
    with ``rings``), ``home``, and ``methods`` (name, colour, dash, the 2-D ``path``, its detour
    ``pieces``, ``detours`` with their numbers and the ``image_key`` of their heatmap in ``images``, and
    ``metrics``), ``flown`` (name, colour, the 2-D ``track`` simplified to `DRAW_TOLERANCE_M`,
    its ``events`` with kind, where and note). ``images`` maps ``"decision:<method>:<i>"``
    (0-based) to PNG files; only its keys are used here.
    """
    sc = comparison.scenario
    images = dict(images or {})
    project = _Projector(sc)
    x0, y0, x1, y1 = sc.area.bounds
    # what the page fits in view: the area, the home (often outside it) and every path
    seen = [np.array([[x0, y0], [x1, y1], [x0, y1], [x1, y0]]), np.atleast_2d(sc.home_xy)]
    seen += [np.asarray(o.result.path.points, dtype=float)[:, :2]
             for o in comparison.outcomes.values() if len(o.result.path.points)]
    seen += [np.asarray(f.xyz, dtype=float)[:, :2] for f in flown if len(f.xyz)]
    xy = np.vstack(seen)
    corners = project([[xy[:, 0].min(), xy[:, 1].min()], [xy[:, 0].max(), xy[:, 1].max()],
                       [xy[:, 0].min(), xy[:, 1].max()], [xy[:, 0].max(), xy[:, 1].min()]])
    lat = [c[0] for c in corners]
    lng = [c[1] for c in corners]
    obstacles = []
    for ob in sc.obstacles:
        base, top = height_range(ob) or (None, None)  # [m above take-off ground]
        style = obstacle_style(ob.kind)
        obstacles.append(
            {
                "kind": ob.kind,
                "colour": style.get("color"),
                "edge": style.get("edge"),
                "name": ob.name,
                "base_m": None if base is None else round(base, 2),
                "top_m": None if top is None else round(top, 2),
                "rings": _rings(_simplified(footprint_of(ob)), project),
            }
        )
    methods = []
    for k, (name, outcome) in enumerate(comparison.outcomes.items()):
        colour, dash = method_line(name, k)
        result = outcome.result
        detours = _detours(name, result, comparison, project, images)
        pieces = _pieces(result.path, detours, project)
        for piece in pieces:  # what was flown round the run, beside what was decided
            if piece["detour"] is not None:
                detours[piece["detour"]]["items"].append(
                    ("Flown", f"{piece['length_m']:.1f} m of detour, highest {piece['top_m']:.1f} m above take-off")
                )
        for d in detours:
            del d["_xy"]
        pts = np.asarray(result.path.points, dtype=float)
        methods.append(
            {
                "name": name,
                "colour": colour,
                "dash": dash,
                "path": project(pts[:, :2]) if len(pts) else [],
                "altitude_m": [round(float(pts[:, 2].min()), 2), round(float(pts[:, 2].max()), 2)]
                if len(pts)
                else None,
                "pieces": pieces,
                "detours": detours,
                "metrics": shown_metrics(outcome.metric_values()),
                "warnings": [str(w) for w in result.warnings],
            }
        )
    origin = sc.projection_origin
    return {
        "scenario": sc.name,
        "crs": "geographic" if project.geographic else "local-metres",
        "origin": None if origin is None else {"lat": origin.lat, "lon": origin.lon},
        "bounds": [[min(lat), min(lng)], [max(lat), max(lng)]],
        "area": _rings(sc.area, project),
        "zones": [{"rings": _rings(z, project)} for z in sc.no_fly_zones],
        "obstacles": obstacles,
        "home": project([sc.home_xy])[0],
        "methods": methods,
        "flown": [_flown(f, len(methods) + k, project) for k, f in enumerate(flown)],
    }


def _flown(track: FlownTrack, index: int, project) -> dict:
    xy = np.asarray(track.xyz, dtype=float)[:, :2]
    if len(xy) > 1:  # drawn as the footprints are, within the same tolerance
        xy = shapely.get_coordinates(_simplified(shapely.linestrings(xy)))
    colour, _ = method_line(track.name, index)
    return {
        "name": track.name,
        "colour": colour,
        "track": project(xy) if len(xy) else [],
        "events": [{"kind": str(kind), "at": project([p[:2]])[0], "note": str(note)}
                   for kind, p, note in track.events],
    }
