"""``index.html`` as a map page: the plan on a slippy map beside the comparison table.

One self-contained file: Leaflet (vendored in ``vendor/leaflet``, BSD-2-Clause, its licence
kept in the page), the page's own script and style, the plan's data as JSON and every picture as
a base64 ``data:`` URI are all inlined, so it opens from disk without a server and fetches
nothing at run time. The only network use is the optional basemap: when the browser is online
(``navigator.onLine``) and the scenario has a geographic origin, OpenStreetMap tiles (or Esri
World Imagery, chosen in the layers control) are shown under the plan; offline, or for a
scenario in local metres (drawn in Leaflet's ``CRS.Simple``, 1 unit = 1 m), there is none.

Below the map, the page keeps what the plain report had: the scenario, warnings, the pictures and
one section per detour with its numbers and frontal heatmap (the same picture the map's detour
panel shows). All text is HTML-escaped; the output is deterministic.
"""

from __future__ import annotations

import base64
import html
import json
from collections.abc import Mapping
from importlib import resources
from pathlib import Path as FsPath
from typing import Any

from eaoa import __version__
from eaoa.viz.best import BEST_RULE, metric_cells
from eaoa.viz.report import image_data_uri
from eaoa.webmap.data import map_data

__all__ = ["FIGURE_CAPTIONS", "LEAFLET_VERSION", "write_map_page"]

#: The Leaflet release in ``vendor/leaflet`` (from the npm registry, see its README).
LEAFLET_VERSION = "1.9.4"

#: Captions of the pictures shown below the map, in this order (other keys follow, sorted).
FIGURE_CAPTIONS: dict[str, str] = {
    "top_view": "Top view: area, grid (shaded = kept cells), no-fly zones, obstacles and each method's path",
    "view_3d": "3-D view of the path (coloured by segment kind) among the obstacle solids",
    "comparison": "Energy and completion time per method",
    "sweep": "Gain in completion time over speed and rotation rate",
    "decisions": "All avoidance decisions (frontal heatmaps)",
}


def _e(x: Any) -> str:
    return html.escape(str(x), quote=True)


def _anchor(key: str) -> str:
    return "".join(c if c.isalnum() or c in "-_" else "-" for c in key)


def _asset(*parts: str) -> bytes:
    return resources.files("eaoa.webmap").joinpath(*parts).read_bytes()


def _png_uri(data: bytes) -> str:
    return "data:image/png;base64," + base64.b64encode(data).decode("ascii")


def leaflet_css() -> str:
    """Leaflet's stylesheet with its pictures (layers button, default marker) inlined."""
    css = _asset("vendor", "leaflet", "leaflet.css").decode("utf-8")
    for name in ("layers-2x.png", "layers.png", "marker-icon.png"):
        uri = _png_uri(_asset("vendor", "leaflet", "images", name))
        css = css.replace(f"url(images/{name})", f'url("{uri}")')
    return css


def leaflet_js() -> str:
    """Leaflet's minified script, as shipped."""
    return _asset("vendor", "leaflet", "leaflet.js").decode("utf-8")


def leaflet_licence() -> str:
    """Leaflet's BSD-2-Clause licence text, as shipped (it is reproduced in every page)."""
    text = _asset("vendor", "leaflet", "LICENSE").decode("utf-8")
    if "--" in text:
        raise ValueError("the licence text cannot go into an HTML comment")
    return text


def _script_safe(text: str) -> str:
    """Text that cannot end a ``<script>`` element early (its content is raw text in HTML)."""
    if "</script" in text.lower() or "<!--" in text:
        raise ValueError("inline script contains '</script' or '<!--'")
    return text


def _json_script(data: Any) -> str:
    # "<" only occurs inside JSON strings, where \u003c is the same character.
    text = json.dumps(data, ensure_ascii=False, allow_nan=False, separators=(",", ":"))
    return text.replace("<", "\\u003c")


def _kv(items) -> str:
    rows = "".join(f"<dt>{_e(k)}</dt><dd>{_e(v)}</dd>" for k, v in items)
    return f'<dl class="kv">{rows}</dl>'


def _table(methods: list[dict]) -> str:
    """The comparison table; the best value of each column in bold."""
    head, cells = metric_cells([m["metrics"] for m in methods], brief=True)
    body = []
    for k, (m, row) in enumerate(zip(methods, cells, strict=True)):
        swatch = f'<span class="swatch" style="background:{_e(m["colour"])}"></span>'
        body.append(
            f'<tr data-method="{k}"><td>{swatch}{_e(m["name"])}</td>{row}</tr>'
        )
    return (
        f'<div class="table-wrap"><table id="comparison"><thead><tr><th>Method</th>{head}</tr>'
        f"</thead><tbody>{''.join(body)}</tbody></table></div>"
        f'<p class="muted small">Bold: the best of the column; {_e(BEST_RULE)} '
        "Time τ = T/v + ΣΦ/ω (Eq. 11); "
        "energy E = λT + γΣΦ (Eq. 12) or the scenario's energy model.</p>"
    )


def _lat_lon(lat: float, lon: float) -> str:
    """"52.1234567° N, 4.1234567° E" (south and west without a sign)."""
    return (f"{abs(lat):.7f}° {'N' if lat >= 0 else 'S'}, "
            f"{abs(lon):.7f}° {'E' if lon >= 0 else 'W'}")


def _scenario_items(comparison) -> list[tuple[str, Any]]:
    sc = comparison.scenario
    x0, y0, x1, y1 = sc.area.bounds
    grid = comparison.coverage.grid if comparison.coverage is not None else None
    items: list[tuple[str, Any]] = [
        ("Name", sc.name),
        ("Area", f"{x1 - x0:.1f} m × {y1 - y0:.1f} m (bounding box), {sc.area.area:,.0f} m² "
                 f"({sc.area.area / 1e4:.2f} ha)"),
    ]
    home, o = sc.home, sc.projection_origin
    if home is not None:
        hx, hy = sc.home_xy
        items.append(("Home (take-off)", f"{_lat_lon(home.lat, home.lon)}, {home.alt:g} m above "
                                         f"mean sea level; local ({hx:.1f}, {hy:.1f}) m"))
    if o is not None and (home is None or (o.lat, o.lon) != (home.lat, home.lon)):
        items.append(("Local (0, 0)", f"{_lat_lon(o.lat, o.lon)}, the area's centre (centre of "
                                      "the map's projection)"))
    if grid is not None:
        items.append(("Grid", f"{grid.n_rows} rows × {grid.n_cols} columns of "
                              f"{grid.cell_width:.3f} m × {grid.cell_length:.3f} m, track "
                              f"{grid.angle_deg:.1f}° from east"))
    items.append(("Obstacles", len(sc.obstacles)))
    items.append(("No-fly zones", len(sc.no_fly_zones)))
    u = sc.uav
    items.append(("UAV", f"altitude {u.altitude:g} m, speed {u.speed:g} m/s, rotation rate "
                         f"{u.rotation_rate:g} deg/s, clearance {u.clearance:g} m"))
    if sc.description:
        items.append(("Description", sc.description))
    return items


def _figure(fid: str, uri: str, caption: str) -> str:
    return (
        f'<figure id="{_e(fid)}"><img src="{uri}" alt="{_e(caption)}">'
        f"<figcaption>{_e(caption)}</figcaption></figure>"
    )


def _detour_sections(methods: list[dict], uris: Mapping[str, str]) -> list[str]:
    """One section per detour of each method (its numbers, and its frontal heatmap where there
    is a picture), with a note where only the first decisions have pictures."""
    out = []
    for m in methods:
        sections = []
        for d in m["detours"]:
            key = d.pop("image_key")
            d["image"] = None
            fig = ""
            if key in uris:
                d["image"] = f"heatmap-{_anchor(d['id'])}"
                fig = _figure(d["image"], uris[key], f"{d['title']}: frontal heatmap")
            kind = "decision" if d["decision"] else "detour"  # a frontal decision, or a bypass only
            sections.append(
                f'<section class="{kind}" id="{_e("detour-" + _anchor(d["id"]))}">'
                f"<h3>{_e(d['title'])}</h3>{_kv(d['items'])}{fig}</section>"
            )
        n_dec = sum(1 for d in m["detours"] if d["decision"])
        drawn = sum(1 for d in m["detours"] if d["image"])
        if 0 < drawn < n_dec:
            out.append(
                f'<p class="muted">{_e(m["name"])}: heatmap pictures of the first {drawn} of '
                f"{n_dec} decisions (a cap that keeps large fields fast to draw); every decision "
                "is listed below and on the map.</p>"
            )
        out += sections
    return out


def _figure_keys(images: Mapping[str, Any], uris: Mapping[str, str], methods: list[dict]) -> list[str]:
    """The pictures below the map, in order: the captioned figures, the others, then every
    heatmap no detour on the map shows (after `_detour_sections` has placed them)."""
    heatmaps = {k for k in images if k.startswith("decision:")}
    figures = [k for k in FIGURE_CAPTIONS if k in uris]
    figures += sorted(k for k in uris if k not in FIGURE_CAPTIONS and k not in heatmaps)
    figures += sorted(heatmaps - {f"decision:{m['name']}:{d['index']}" for m in methods
                                  for d in m["detours"] if d["image"]})
    return figures


def write_map_page(
    comparison,
    out_dir,
    *,
    images: Mapping[str, Any] | None = None,
    title: str | None = None,
    filename: str = "index.html",
    flown=(),
) -> FsPath:
    """Write ``out_dir/index.html``: the map page of a `eaoa.pipeline.Comparison`.

    Parameters
    ----------
    comparison : eaoa.pipeline.Comparison
    out_dir : folder (created if needed).
    images : {key: PNG file}, optional, as `eaoa.viz.figures.render_figures` returns it: the heatmap
        of decision i (0-based) of a method under ``"decision:<method>:<i>"`` (shown when that
        detour is clicked and in its section), the other pictures below the map.
    title : page title; default "EAOA plan — <scenario>".
    filename : the page's file name in ``out_dir``.
    flown : `eaoa.webmap.data.FlownTrack` flights drawn beside the planned paths (``eaoa sim``).

    Returns
    -------
    pathlib.Path of the page.
    """
    images = dict(images or {})
    data = map_data(comparison, images, flown)
    uris = {key: image_data_uri(key, path) for key, path in images.items()}  # checked before writing
    page_title = title or f"EAOA plan — {comparison.scenario.name}"
    methods = data["methods"]

    detour_sections = _detour_sections(methods, uris)
    figures = _figure_keys(images, uris, methods)

    if data["crs"] == "geographic":
        frame = ("Map: WGS84 lat/lon through the scenario's projection (azimuthal equidistant "
                 "about its origin); basemap tiles when online.")
    else:
        frame = ("Map: local metres (x east, y north) — the scenario has no geographic origin, "
                 "so there is no basemap and the readout is in metres.")
    warnings = [(m, f"no plan: {why}") for m, why in comparison.no_plan.items()]
    warnings += [(m["name"], w) for m in methods for w in m["warnings"]]

    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        '<link rel="icon" href="data:,">',
        f"<title>{_e(page_title)}</title>",
        f"<style>{_script_safe(leaflet_css())}</style>",
        f"<style>{_script_safe(_asset('static', 'map.css').decode('utf-8'))}</style>",
        "</head><body>",
        f'<header><h1>{_e(page_title)}</h1><p class="lead" id="frame-note">{_e(frame)}</p></header>',
        '<div id="layout"><div id="map" role="application" aria-label="Map of the plan"></div>',
        '<aside id="side"><h2>Comparison</h2>',
        _table(methods) if methods else '<p class="muted">No method was run.</p>',
        '<section id="detour-panel" aria-live="polite"><h2>Detour</h2>'
        '<p class="muted" id="detour-hint">Click a detour on the map (a ◆ marker or the thick '
        "piece of a path) to see its numbers and frontal heatmap here.</p>"
        '<div id="detour-body"></div></section>',
        "</aside></div>",
        '<main><h2 id="scenario">Scenario</h2>',
        _kv(_scenario_items(comparison)),
    ]
    if warnings:
        parts.append('<h3>Warnings</h3><ul class="warn">')
        parts += [f"<li><b>{_e(m)}</b>: {_e(w)}</li>" for m, w in warnings]
        parts.append("</ul>")
    parts.append('<h2 id="detours">Detours</h2>')
    parts += detour_sections or ['<p class="muted">No blocked run: no detour was needed.</p>']
    if figures:
        parts.append('<h2 id="figures">Figures</h2>')
        parts += [_figure(f"fig-{_anchor(k)}", uris[k], FIGURE_CAPTIONS.get(k, k)) for k in figures]
    parts += [
        f"<footer>eaoa {_e(__version__)} — EAOA, Future Internet 12(2):29, 2020. Map: Leaflet "
        f"{LEAFLET_VERSION} (BSD-2-Clause, © 2010-2023 Volodymyr Agafonkin, © 2010-2011 "
        "CloudMade), inlined.</footer></main>",
        f'<script type="application/json" id="eaoa-map-data">{_json_script(data)}</script>',
        f"<!-- Leaflet {LEAFLET_VERSION}, inlined below:\n{leaflet_licence()}-->",
        f"<script>{_script_safe(leaflet_js())}</script>",
        f"<script>{_script_safe(_asset('static', 'map.js').decode('utf-8'))}</script>",
        "</body></html>\n",
    ]
    out = FsPath(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    target = out / filename
    target.write_text("\n".join(parts), encoding="utf-8", newline="\n")
    return target
