"""The one-page HTML report of a plan: scenario, comparison table, pictures, avoidance decisions.

``index.html`` is self-contained: inline CSS, every picture embedded as a base64 ``data:`` URI,
no script, no external URL, so it opens from disk in any browser without a server. All text is
HTML-escaped. The output is deterministic (no timestamps): the same inputs give the same bytes.

Image keys understood by `write_report` (the values are paths of PNG files):

- ``"top_view"``, ``"view_3d"``, ``"comparison"``, ``"sweep"``, ``"decisions"`` — the figures
  section, in this order;
- ``"decision:<method>:<i>"`` — the heatmap of ``results[method].decisions[i]`` (0-based), shown
  in that decision's section;
- any other key — shown under "More figures", so every image given is in the page.

`eaoa.viz.figures.render_figures` draws all of these and returns that dict. This module only
writes the page: another page (a map) can replace it without touching the pictures.

The obstacle and cells named in a decision's section are those of its run
(``result.decision_runs[i]``: `eaoa.planners.types.RunOutcome`, ``description`` and ``cells``).
"""

from __future__ import annotations

import base64
import html
import logging
from collections.abc import Mapping
from pathlib import Path as FsPath
from typing import Any

import numpy as np

from eaoa import __version__
from eaoa.errors import UserInputError
from eaoa.metrics import shown_metrics
from eaoa.viz.best import BEST_RULE, metric_cells
from eaoa.viz.decisions import decision_summary

__all__ = [
    "FIGURE_KEYS",
    "decision_image_key",
    "decision_obstacle",
    "image_data_uri",
    "write_report",
]

log = logging.getLogger(__name__)

#: The figures section: image key -> caption.
FIGURE_KEYS: dict[str, str] = {
    "top_view": "Top view: area, grid (shaded = kept cells), no-fly zones, obstacles and each method's path",
    "view_3d": "3-D view of the path (coloured by segment kind) among the obstacle solids",
    "comparison": "Energy and completion time per method",
    "sweep": "Gain in completion time over speed and rotation rate",
    "decisions": "All avoidance decisions (frontal heatmaps)",
}

_CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,Helvetica,Arial,sans-serif;margin:0;
 color:#1d232a;background:#f4f6f8;line-height:1.45}
main{max-width:1180px;margin:0 auto;padding:24px 28px 48px;background:#fff;min-height:100vh}
h1{font-size:1.7em;margin:0 0 4px}h2{font-size:1.3em;margin:34px 0 10px;padding-bottom:4px;
 border-bottom:2px solid #d8dee4}h3{font-size:1.08em;margin:22px 0 8px}
p.lead{color:#56606b;margin:0 0 14px}
table{border-collapse:collapse;margin:8px 0 6px;font-variant-numeric:tabular-nums}
th,td{padding:6px 12px;border-bottom:1px solid #e3e7eb;text-align:right}
th{background:#eef2f6;font-weight:600}td:first-child,th:first-child{text-align:left}
tr:hover td{background:#f8fafc}td.best{font-weight:700;color:#0b6e3d}
dl.kv{display:grid;grid-template-columns:max-content 1fr;gap:4px 18px;margin:6px 0}
dl.kv dt{color:#56606b}dl.kv dd{margin:0}
figure{margin:14px 0 22px}figure img{max-width:100%;height:auto;border:1px solid #e3e7eb;
 border-radius:4px}figcaption{color:#56606b;font-size:.92em;margin-top:4px}
section.decision{border:1px solid #e3e7eb;border-radius:6px;padding:4px 16px 10px;margin:14px 0;
 background:#fcfdfe}
ul.warn{color:#8a4b00}.muted{color:#8a949e}nav a{margin-right:14px}
footer{margin-top:40px;color:#8a949e;font-size:.85em}
"""


def decision_image_key(method: str, index: int) -> str:
    """The image key of decision ``index`` (0-based) of ``method``."""
    return f"decision:{method}:{index}"


def _e(x: Any) -> str:
    return html.escape(str(x), quote=True)


def image_data_uri(key: str, path) -> str:
    """A ``data:`` URI of the PNG, JPEG or SVG picture at ``path`` (one clear error naming
    ``images[key]`` when it is unreadable or of another kind); pages embed their pictures so."""
    p = FsPath(path)
    try:
        data = p.read_bytes()
    except OSError as err:
        raise UserInputError(f"images[{key!r}]: cannot read {p}: {err.strerror or err}") from err
    if data[:8] == b"\x89PNG\r\n\x1a\n":
        mime = "image/png"
    elif data[:3] == b"\xff\xd8\xff":
        mime = "image/jpeg"
    elif p.suffix.lower() == ".svg":
        mime = "image/svg+xml"
    else:
        raise UserInputError(f"images[{key!r}]: {p} is not a PNG, JPEG or SVG image")
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"


def _anchor(key: str) -> str:
    return "".join(c if c.isalnum() or c in "-_" else "-" for c in key)


def _figure(key: str, path, caption: str) -> str:
    return (
        f'<figure id="fig-{_e(_anchor(key))}"><img src="{image_data_uri(key, path)}" alt="{_e(caption)}">'
        f"<figcaption>{_e(caption)}</figcaption></figure>"
    )


def _kv(items: list[tuple[str, Any]]) -> str:
    rows = "".join(f"<dt>{_e(k)}</dt><dd>{_e(v)}</dd>" for k, v in items)
    return f'<dl class="kv">{rows}</dl>'


def _grid_of(coverage):
    if coverage is None:
        return None
    return coverage.grid if hasattr(coverage, "grid") else coverage


def _scenario_summary(scenario, coverage) -> list[tuple[str, Any]]:
    x0, y0, x1, y1 = scenario.area.bounds
    items: list[tuple[str, Any]] = [
        ("Name", scenario.name),
        (
            "Area",
            f"{x1 - x0:.1f} m × {y1 - y0:.1f} m (bounding box), {scenario.area.area:,.0f} m² "
            f"({scenario.area.area / 1e4:.2f} ha)",
        ),
    ]
    grid = _grid_of(coverage)
    if grid is not None:
        kept = int(np.count_nonzero(grid.kept))
        items.append(
            (
                "Grid",
                f"{grid.n_rows} rows × {grid.n_cols} columns of {grid.cell_width:.3f} m × "
                f"{grid.cell_length:.3f} m, track {grid.angle_deg:.1f}° from east",
            )
        )
        items.append(("Cells", f"{kept} kept of {grid.n_rows * grid.n_cols}"))
    kinds: dict[str, int] = {}
    for ob in scenario.obstacles:
        kinds[ob.kind] = kinds.get(ob.kind, 0) + 1
    per = ", ".join(f"{n} {k}" for k, n in kinds.items())
    items.append(("Obstacles", f"{len(scenario.obstacles)}" + (f" ({per})" if per else "")))
    items.append(("No-fly zones", len(scenario.no_fly_zones)))
    u = scenario.uav
    items.append(
        (
            "UAV",
            f"altitude {u.altitude:g} m, speed {u.speed:g} m/s, rotation rate "
            f"{u.rotation_rate:g} deg/s, size {u.width:g} m × {u.height:g} m, "
            f"clearance {u.clearance:g} m",
        )
    )
    if scenario.description:
        items.append(("Description", scenario.description))
    return items


def _table(methods: list[str], metrics: Mapping[str, Mapping[str, Any]]) -> str:
    head, cells = metric_cells([shown_metrics(metrics.get(m, {})) for m in methods])
    body = [f"<tr><td>{_e(m)}</td>{c}</tr>" for m, c in zip(methods, cells, strict=True)]
    return (
        f'<table id="comparison"><thead><tr><th>Method</th>{head}</tr></thead>'
        f"<tbody>{''.join(body)}</tbody></table>"
        f'<p class="muted">Bold: the best value of the column; {_e(BEST_RULE)} '
        "Time τ = T/v + ΣΦ/ω (Eq. 11); "
        "energy E = λT + γΣΦ (Eq. 12) or the scenario's energy model.</p>"
    )


def _fmt_pair(p, unit: str = "") -> str:
    if p is None:
        return "—"
    if all(isinstance(v, int | np.integer) for v in p):
        return f"({int(p[0])}, {int(p[1])})"
    return f"({float(p[0]):.2f}, {float(p[1]):.2f}){unit}"


def _run_of(result, i: int):
    """The `RunOutcome` behind decision i (None when the result has no run for it)."""
    runs = result.decision_runs
    return runs[i] if i < len(runs) else None


def decision_obstacle(i: int, d, result, scenario=None, grid=None) -> str | None:
    """The obstacles behind decision i (`RunOutcome.description`, e.g. "tree 'oak'"), or None."""
    run = _run_of(result, i)
    return None if run is None else run.description


def _decision_section(
    method: str, i: int, d, result, images: Mapping[str, Any], scenario, grid
) -> str:
    run = _run_of(result, i)
    cells = run.cells if run is not None else None
    obstacle = decision_obstacle(i, d, result) or "—"
    off = d.offset
    items: list[tuple[str, Any]] = [
        ("Obstacle", obstacle),
        ("Blocked grid cells", ", ".join(f"({r}, {c})" for r, c in cells) if cells else "—"),
        ("Decision", decision_summary(d)),
        ("Drone M (cell)", _fmt_pair(d.drone_cell)),
        ("Drone (lateral, altitude)", _fmt_pair(d.drone, " m")),
        ("Solution cell", _fmt_pair(d.solution_cell)),
        ("S_position (lateral, altitude)", _fmt_pair(d.position, " m")),
        ("Offset (lateral, vertical)", _fmt_pair(off, " m")),
        ("|B_m|, |S_n|", f"{len(d.b_m)}, {len(d.s_n)}"),
        (
            "Frame",
            f"{d.frame.width:.2f} m × {d.frame.height:.2f} m, Γ {d.frame.rows} × {d.frame.cols}"
            + (f", grown {d.growth}×" if d.growth else ""),
        ),
        ("Strategy", d.strategy),
    ]
    items += [("Note", n) for n in d.notes]
    key = decision_image_key(method, i)
    fig = (
        _figure(key, images[key], f"{method}, decision {i + 1}: frontal heatmap")
        if key in images
        else ""
    )
    return (
        f'<section class="decision" id="{_e(_anchor(f"decision-{method}-{i + 1}"))}">'
        f"<h3>{_e(method)} — decision {i + 1}: {_e(decision_summary(d))}</h3>{_kv(items)}{fig}</section>"
    )


def write_report(
    out_dir,
    scenario,
    coverage,
    results: Mapping[str, Any],
    metrics: Mapping[str, Mapping[str, Any]],
    images: Mapping[str, Any],
    *,
    title: str | None = None,
) -> FsPath:
    """Write ``out_dir/index.html``: the whole plan on one self-contained page.

    Parameters
    ----------
    out_dir : folder (created if needed).
    scenario : eaoa.scenario.types.Scenario
    coverage : CoveragePlan or Grid from phase 1, or None.
    results : {method: PlanResult}; each decision gets its own section.
    metrics : {method: {"length_m", "turn_deg", "time_s", "energy_kj", "coverage",
        "min_clearance_m", "uncovered_cells"}} (SPEC §10; coverage as a ratio in [0, 1]).
    images : {key: path of a PNG}; keys as in the module docstring. Every image is embedded.
    title : str, optional page title.

    Returns
    -------
    pathlib.Path of ``index.html``.
    """
    out = FsPath(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    results = dict(results or {})
    metrics = dict(metrics or {})
    images = dict(images or {})
    methods = list(metrics) + [m for m in results if m not in metrics]
    page_title = title or f"EAOA plan — {scenario.name}"

    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{_e(page_title)}</title><style>{_CSS}</style></head><body><main>",
        f"<h1>{_e(page_title)}</h1>",
        f'<p class="lead">{len(methods)} method(s): {_e(", ".join(methods))}. Local frame: x east, '
        "y north, z up, metres.</p>",
        '<nav><a href="#scenario">Scenario</a><a href="#results">Comparison</a>'
        '<a href="#figures">Figures</a><a href="#decisions">Avoidance decisions</a></nav>',
        '<h2 id="scenario">Scenario</h2>',
        _kv(_scenario_summary(scenario, coverage)),
        '<h2 id="results">Comparison</h2>',
        _table(methods, metrics) if methods else '<p class="muted">No method was run.</p>',
    ]
    warn = [(m, w) for m in methods if m in results for w in results[m].warnings]
    if warn:
        parts.append('<h3>Warnings</h3><ul class="warn">')
        parts += [f"<li><b>{_e(m)}</b>: {_e(w)}</li>" for m, w in warn]
        parts.append("</ul>")

    parts.append('<h2 id="figures">Figures</h2>')
    shown = [k for k in FIGURE_KEYS if k in images]
    parts += [_figure(k, images[k], FIGURE_KEYS[k]) for k in shown]
    if not shown:
        parts.append('<p class="muted">No figure.</p>')

    parts.append('<h2 id="decisions">Avoidance decisions</h2>')
    used = set(shown)
    n_dec = 0
    for m in methods:
        r = results.get(m)
        if r is None or not r.decisions:
            continue
        drawn = sum(decision_image_key(m, i) in images for i in range(len(r.decisions)))
        if 0 < drawn < len(r.decisions):
            parts.append(
                f'<p class="muted">{_e(m)}: heatmap pictures of the first {drawn} of '
                f"{len(r.decisions)} decisions (a cap that keeps large fields fast to draw); "
                "every decision is listed below.</p>"
            )
        for i, d in enumerate(r.decisions):
            parts.append(_decision_section(m, i, d, r, images, scenario, _grid_of(coverage)))
            used.add(decision_image_key(m, i))
            n_dec += 1
    if not n_dec:
        parts.append('<p class="muted">No blocked cell: no avoidance decision was needed.</p>')

    rest = sorted(k for k in images if k not in used)
    if rest:
        parts.append('<h2 id="more">More figures</h2>')
        parts += [_figure(k, images[k], k) for k in rest]

    parts.append(f"<footer>eaoa {_e(__version__)} — EAOA, Future Internet 12(2):29, 2020.</footer>")
    parts.append("</main></body></html>\n")
    index = out / "index.html"
    index.write_text("\n".join(parts), encoding="utf-8", newline="\n")
    return index
