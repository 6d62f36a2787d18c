"""The polygons of a scenario (SPEC §1, §9): valid, counter-clockwise, located in the file's own
coordinates when not; the area's and the no-fly zones' rings read inline or from files,
projected, moved from home; refused above `MAX_POLYGON_VERTICES`, simplified above
`SIMPLIFY_ABOVE`.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from typing import Any

import numpy as np
import shapely
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient
from shapely.validation import explain_validity

from eaoa.errors import ScenarioError
from eaoa.geo import LocalProjection
from eaoa.scenario import schema as S
from eaoa.scenario.context import Fail, LoadContext, Move
from eaoa.scenario.readers import ORDER_GEOJSON, LonLatPolygon, read_polygon_file

__all__ = [
    "MAX_POLYGON_VERTICES",
    "SIMPLIFY_ABOVE",
    "SIMPLIFY_TOLERANCE_PER_CELL",
    "area_lonlat",
    "lonlat_arrays",
    "make_polygon",
    "project_polygon",
    "simplified",
    "zone_polygons",
]


_WHERE = re.compile(r"\[(-?[0-9.eE+-]+) (-?[0-9.eE+-]+)\]")


def _explain(poly: Polygon, to_lonlat: Move | None) -> str:
    """shapely's reason why ``poly`` is invalid, its position in lon/lat when ``to_lonlat`` is
    given (the file's own coordinates), else in local metres."""
    text = explain_validity(poly)
    m = _WHERE.search(text)
    if m is None:
        return text
    x, y = float(m.group(1)), float(m.group(2))
    if to_lonlat is None:
        return f"{text[: m.start()]} at x {x:.2f} m, y {y:.2f} m (local metres)"
    lon, lat = to_lonlat(np.array([x]), np.array([y]))
    return f"{text[: m.start()]} at lon {float(lon[0]):.7f}, lat {float(lat[0]):.7f}"


#: The most vertices a polygon (its rings together) may have; more is refused before it is built.
MAX_POLYGON_VERTICES = 1_000_000

#: Polygons of more vertices are simplified (`simplified`) for planning...
SIMPLIFY_ABOVE = 5_000

#: ... to within this share of the grid cell's diagonal (1/200: 8 cm for a 16 m cell).
SIMPLIFY_TOLERANCE_PER_CELL = 1 / 200


def make_polygon(key: str, exterior, holes=(), to_lonlat: Move | None = None) -> Polygon:
    """A valid shapely polygon [m] (oriented counter-clockwise) or a Fail naming ``key``.

    ``to_lonlat`` maps local metres back to the lon/lat the polygon was given in, so that a
    problem is located in the file's own coordinates. Above `MAX_POLYGON_VERTICES` vertices
    the polygon is refused unbuilt (time and memory stay bounded).
    """
    count = len(exterior) + sum(len(h) for h in holes)
    if count > MAX_POLYGON_VERTICES:
        raise Fail(key, f"the polygon has {count:,} vertices, over the limit of "
                    f"{MAX_POLYGON_VERTICES:,}; simplify it first (e.g. ogr2ogr -simplify 0.05)")
    ext = [tuple(map(float, p)) for p in exterior]
    if len(ext) >= 2 and ext[0] == ext[-1]:
        ext.pop()
    n = len(set(ext))
    if n < 3:
        raise Fail(key, f"a polygon needs at least 3 distinct vertices, got {n}")
    rings = []
    for h in holes:
        r = [tuple(map(float, p)) for p in h]
        if len(set(r)) < 3:
            raise Fail(f"{key}.holes", "a hole needs at least 3 distinct vertices")
        rings.append(r)
    poly = Polygon(np.asarray(ext), [np.asarray(r) for r in rings])  # arrays: no per-vertex objects
    if not shapely.multipoints(np.asarray(ext)).convex_hull.area > 0:  # all vertices on one line
        raise Fail(key, f"the polygon has zero area (shapely: {explain_validity(poly)})")
    if not poly.is_valid:
        raise Fail(key, f"invalid polygon: {_explain(poly, to_lonlat)}")
    return orient(poly, 1.0)


def project_polygon(proj: LocalProjection, p: LonLatPolygon, key: str) -> Polygon:
    def ring(r):
        x, y = proj.to_local([q[0] for q in r], [q[1] for q in r])
        return list(zip(x.tolist(), y.tolist(), strict=True))

    return make_polygon(key, ring(p.exterior), [ring(h) for h in p.holes], to_lonlat=proj.to_lonlat)


def lonlat_arrays(polys: Iterable[LonLatPolygon]) -> tuple[np.ndarray, np.ndarray]:
    pts = [q for p in polys for r in (p.exterior, *p.holes) for q in r]
    a = np.asarray(pts, dtype=float).reshape(-1, 2)
    return a[:, 0], a[:, 1]


def _read_area_file(ctx: LoadContext, key: str, spec: S.AreaSpec):
    try:
        return read_polygon_file(ctx.resolve(spec.file))
    except ScenarioError as e:
        raise Fail(f"{key}.file", str(e)) from e


def _check_lonlat_vertices(key: str, ll: LonLatPolygon) -> None:
    for k, (lon, lat) in enumerate(ll.exterior):
        if not (-180 <= lon <= 180 and -90 <= lat <= 90):
            hint = (
                "; the coordinates look swapped: write each vertex as [lon, lat]"
                if -90 <= lon <= 90 and -180 <= lat <= 180
                else ""
            )
            raise Fail(f"{key}[{k}]", f"[{lon:g}, {lat:g}] is not a lon/lat position{hint}")


def area_lonlat(ctx: LoadContext, spec: S.AreaSpec) -> tuple[LonLatPolygon, Any, str] | None:
    """The lon/lat area polygon and the file's home, or None for a local-metre area."""
    if spec.file is None and not spec.lonlat:
        return None
    if spec.file is None:
        ll = LonLatPolygon(
            tuple((p[0], p[1]) for p in spec.polygon),
            tuple(tuple((p[0], p[1]) for p in h) for h in spec.holes),
        )
        _check_lonlat_vertices("area.polygon", ll)
        return ll, None, ORDER_GEOJSON
    pf = _read_area_file(ctx, "area", spec)
    if len(pf.polygons) != 1:
        raise Fail("area.file", f"{pf.path}: holds {len(pf.polygons)} polygons; the area is one")
    return pf.polygons[0], pf.home, pf.order


def zone_polygons(ctx: LoadContext, key: str, spec: S.AreaSpec) -> list[Polygon]:
    if spec.file is None and not spec.lonlat:
        # checked in the user's own frame (a problem is located where they wrote it)
        poly = make_polygon(f"{key}.polygon", spec.polygon, spec.holes)
        if ctx.from_home is None:
            return [poly]
        move = ctx.from_home  # local vertices are measured from the home
        ext = _moved_ring(move, spec.polygon)
        return [make_polygon(f"{key}.polygon", ext, [_moved_ring(move, h) for h in spec.holes])]
    if spec.file is None:
        proj = ctx.need_proj(f"{key}.lonlat", "these vertices")
        ll = LonLatPolygon(
            tuple((p[0], p[1]) for p in spec.polygon),
            tuple(tuple((p[0], p[1]) for p in h) for h in spec.holes),
        )
        _check_lonlat_vertices(f"{key}.polygon", ll)
        ctx.check_swapped(f"{key}.polygon", *lonlat_arrays([ll]), "the zone", ORDER_GEOJSON)
        return [project_polygon(proj, ll, f"{key}.polygon")]
    pf = _read_area_file(ctx, key, spec)
    proj = ctx.need_proj(f"{key}.file", f"the polygons of {pf.path}")
    ctx.check_swapped(
        f"{key}.file", *lonlat_arrays(pf.polygons), f"the zone of {pf.path}", pf.order
    )
    return [
        project_polygon(proj, p, f"{key}.file ({pf.path}, polygon {i + 1})")
        for i, p in enumerate(pf.polygons)
    ]


def _moved_ring(move: Move, ring) -> list[tuple[float, float]]:
    a = np.asarray(ring, dtype=float).reshape(-1, 2)
    x, y = move(a[:, 0], a[:, 1])
    return list(zip(np.asarray(x).tolist(), np.asarray(y).tolist(), strict=True))


def _vertex_count(poly: Polygon) -> int:
    return len(poly.exterior.coords) - 1 + sum(len(r.coords) - 1 for r in poly.interiors)


def simplified(ctx: LoadContext, key: str, poly: Polygon, tolerance: float) -> Polygon:
    """``poly`` with fewer vertices when it has more than `SIMPLIFY_ABOVE` (a boundary traced
    from a raster has hundreds of thousands, and planning time grows with them): Douglas-Peucker
    within ``tolerance`` [m], topology kept, said in a warning; as it was when the simplified
    one would not be valid."""
    n = _vertex_count(poly)
    if n <= SIMPLIFY_ABOVE:
        return poly
    simple = poly.simplify(tolerance, preserve_topology=True)
    if not isinstance(simple, Polygon) or simple.is_empty or not simple.is_valid:
        return poly  # pragma: no cover - preserve_topology keeps a valid polygon valid
    simple = orient(simple, 1.0)
    ctx.warn(f"{key}: {n:,} vertices simplified to {_vertex_count(simple):,} for planning "
             f"(within {tolerance:.3g} m, 1/{round(1 / SIMPLIFY_TOLERANCE_PER_CELL)} of the cell "
             f"diagonal; the area changes by {abs(simple.area - poly.area):.3g} m²)")
    return simple
