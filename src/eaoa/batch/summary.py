"""What a batch shows: paired gains with bootstrap confidence intervals, and where EAOA loses.

For the reference method (``eaoa``) against each other method B, over the scenes where both
planned without error:

- energy and time gains, per scene ``(B − eaoa) / B × 100`` [%] (the paper's gain, §4);
- the coverage gain, ``(eaoa − B) × 100`` [percentage points];

each with its mean, median and a 95 % percentile-bootstrap interval of the mean (``resamples``
draws of the scenes with replacement, seeded: the same table gives the same interval). The share
of scenes where EAOA needs more than B's energy + 1 % is reported with, for each such scene,
EAOA's runs that were not a plain ``direct`` bypass (which cells, which shape, which obstacles) —
the decisions that cost it.

Where EAOA sees less than B (``coverage_deficits``: scenes at least `DEFICIT_PP` behind), each
scene is given the causes its rows show (`deficit_causes`; what each means is in
`DEFICIT_CAUSES`, written into the summary as ``coverage_deficit_causes``), the largest with
their scenes: the causes are read from the runs both methods report (shape, altitude, notes).
"""

from __future__ import annotations

import json
from collections import Counter
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from eaoa.errors import NO_PLAN
from eaoa.planners.walk import CHEAPER_2D_NOTE

__all__ = ["DEFICIT_CAUSES", "DEFICIT_PP", "LOSS_MARGIN", "bootstrap_ci", "deficit_causes",
           "is_sim_table", "paired", "paired_gains", "sim_summary", "summarize"]

LOSS_MARGIN = 0.01  #: EAOA "loses" to B on a scene when E_eaoa > (1 + margin)·E_B
COVER_MARGIN = 1e-4  #: a loss "covers more" when coverage_eaoa > coverage_B + margin
DEFICIT_PP = 0.5  #: a coverage deficit worth explaining: EAOA this far behind B [pp]
#: a run of B above EAOA's highest by more than this sees a wider footprint (SPEC §7: z/H) [m]
HIGHER_M = 0.5

#: Why EAOA sees less than another method on a scene: each cause, as the rows show it. Measured
#: on 200 generated scenes (docs/findings.md); the scenes are in tests/data/batch/.
DEFICIT_CAUSES: dict[str, str] = {
    "higher_footprint": (
        "the other method climbs higher than EAOA over some obstacle (flyover over everything "
        "under the ceiling, up to 4 H on the generated scenes), and the camera's footprint grows "
        "with the altitude (SPEC §7: the cell scaled by z/H), so it sees the neighbouring swaths "
        "and the field's margins that the grid leaves unseen at H: the metric's definition, at a "
        "coarser ground resolution, not a defect (gen-016-ahn-suburb: flyover 99.99 % at 33 m "
        "against EAOA's 92.5 %; flyover's path seen with the footprint held at H: 86.3 %)"),
    "cheaper_2d_unseen": (
        "EAOA's frontal window was a climb and the walk flew the 2-D step aside instead, being "
        "cheaper ('2-D detour flown: cheaper …'), passing the run's cells more than half a cell "
        "aside: energy put before coverage (gen-085-paper-1, before planners/walk.py "
        "`_cheaper_fallbacks` weighed the cells a step leaves unseen; a run on newer code should "
        "show it only where the bypass it replaced left as many unseen)"),
    "route_2d_unseen": (
        "no 3-D bypass of the run passed the checks and the walk flew the 2-D route round the "
        "obstacles, far beside the run's cells. Where every shape failed only on its legs to the "
        "phase-1 vertices before a virtual A or after a virtual A″ (a transition blocked by an "
        "obstacle outside the run) the bypass is now flown and `mend` routes those legs "
        "(planners/detour.py `bypass_run`; gen-0010-ahn-suburb: EAOA 89.9 % -> 99.6 %, basic "
        "95.9 %); what is left fails on the bypass itself"),
    "window_aside_unseen": (
        "EAOA's frontal window (the nearest free one on the frame, the paper's rule) is more than "
        "half a cell aside, so the run's cells are passed unseen where the other method climbs "
        "or steps less far"),
    "cells_left": "EAOA left a run's cells uncovered (no way past, or the ceiling)",
    "unexplained": "none of the above shows in the rows",
}


def _runs(row: dict[str, Any]) -> list[dict[str, Any]]:
    return json.loads(row.get("runs") or "[]")


def _altitudes(runs: list[dict[str, Any]]) -> list[float]:
    return [float(r["altitude_m"]) for r in runs if r.get("altitude_m") is not None]


def deficit_causes(ref_row: dict[str, Any], other_row: dict[str, Any]) -> list[str]:
    """The causes (`DEFICIT_CAUSES`) the rows of one scene show for the reference method seeing
    less than the other: read from the runs each reports (shape, altitude [m], notes)."""
    mine, theirs = _runs(ref_row), _runs(other_row)
    causes = []
    up, base = _altitudes(theirs), _altitudes(mine) + _altitudes(theirs)
    # the other's highest run above every run of ref and above its own lowest (its H, or about)
    if up and max(up) > max(_altitudes(mine), default=min(base)) + HIGHER_M:
        causes.append("higher_footprint")
    for r in mine:
        notes = " ".join(r.get("notes") or [])
        unseen = " not seen: " in notes
        if unseen and CHEAPER_2D_NOTE in notes:
            causes.append("cheaper_2d_unseen")
        elif unseen and r.get("shape") == "route-2d":
            causes.append("route_2d_unseen")
        elif unseen:
            causes.append("window_aside_unseen")
        elif r.get("shape") in ("none", "ceiling"):
            causes.append("cells_left")
    return list(dict.fromkeys(causes)) or ["unexplained"]


def bootstrap_ci(values: np.ndarray, resamples: int = 2000, seed: int = 0,
                 level: float = 0.95) -> tuple[float, float]:
    """Percentile-bootstrap interval of the mean of ``values`` (vectorised, seeded)."""
    x = np.asarray(values, dtype=float)
    if len(x) == 0:
        return (float("nan"), float("nan"))
    rng = np.random.default_rng(seed)
    means = np.empty(resamples)
    step = max(1, 4_000_000 // max(len(x), 1))  # draws per block: bounded memory
    for lo in range(0, resamples, step):
        hi = min(lo + step, resamples)
        idx = rng.integers(0, len(x), size=(hi - lo, len(x)))
        means[lo:hi] = x[idx].mean(axis=1)
    a = (1.0 - level) / 2.0
    lo_q, hi_q = np.quantile(means, [a, 1.0 - a])
    return (float(lo_q), float(hi_q))


def _stats(x: np.ndarray, resamples: int, seed: int) -> dict[str, Any]:
    lo, hi = bootstrap_ci(x, resamples, seed)
    return {"mean": float(np.mean(x)) if len(x) else None,
            "median": float(np.median(x)) if len(x) else None,
            "ci95": [lo, hi] if len(x) else None}


def _by_scene(table: pa.Table, method: str) -> dict[str, dict[str, Any]]:
    rows = table.filter(pc.equal(table["method"], method)).to_pylist()
    return {r["scenario"]: r for r in rows if not r["error"]}


def paired_gains(table: pa.Table, ref: str, other: str):
    """The scenes both methods planned, ``ref``'s and ``other``'s rows by scene, and the per-scene
    gains of ``ref`` (module doc): {"energy_gain_pct", "time_gain_pct" [%], "coverage_gain_pp"}."""
    a, b = _by_scene(table, ref), _by_scene(table, other)
    scenes = [s for s in a if s in b]

    def col(rows, key):
        return np.array([rows[s][key] for s in scenes], dtype=float)

    ea, eb, ta, tb = col(a, "energy_kj"), col(b, "energy_kj"), col(a, "time_s"), col(b, "time_s")
    ok = (eb > 0) & (tb > 0)
    gains = {
        "energy_gain_pct": 100.0 * (eb - ea)[ok] / eb[ok],
        "time_gain_pct": 100.0 * (tb - ta)[ok] / tb[ok],
        "coverage_gain_pp": 100.0 * (col(a, "coverage") - col(b, "coverage")),
    }
    return scenes, a, b, gains


def paired(table: pa.Table, ref: str, other: str, resamples: int = 2000,
           seed: int = 0) -> dict[str, Any]:
    """Paired gains of ``ref`` over ``other`` (module doc)."""
    scenes, a, b, gains = paired_gains(table, ref, other)
    ea = np.array([a[s]["energy_kj"] for s in scenes], dtype=float)
    eb = np.array([b[s]["energy_kj"] for s in scenes], dtype=float)
    loses = [s for s, x, y in zip(scenes, ea, eb, strict=True) if x > (1.0 + LOSS_MARGIN) * y]
    # a loss where ref also covers more is not like for like: the other left cells unseen
    covering_more = [s for s in loses if a[s]["coverage"] > b[s]["coverage"] + COVER_MARGIN]
    shapes: Counter[str] = Counter()
    examples = []
    for s in loses:
        runs = [r for r in json.loads(a[s]["runs"] or "[]") if r.get("shape") != "direct"]
        shapes.update(str(r.get("shape")) for r in runs)
        if len(examples) < 20:
            examples.append({"scenario": s, "energy_kj": a[s]["energy_kj"],
                             f"{other}_energy_kj": b[s]["energy_kj"], "runs": runs[:5]})
    deficits = [{"scenario": s, "deficit_pp": float(-g), "eaoa_coverage": a[s]["coverage"],
                 f"{other}_coverage": b[s]["coverage"], "causes": deficit_causes(a[s], b[s])}
                for s, g in zip(scenes, gains["coverage_gain_pp"], strict=True) if -g >= DEFICIT_PP]
    deficits.sort(key=lambda d: (-d["deficit_pp"], d["scenario"]))
    causes: Counter[str] = Counter(c for d in deficits for c in d["causes"])
    return {
        "scenes": len(scenes),
        **{key: _stats(g, resamples, seed + k) for k, (key, g) in enumerate(gains.items())},
        "eaoa_loses_share": (len(loses) / len(scenes)) if scenes else None,
        "eaoa_loses_covering_more_share": (len(covering_more) / len(loses)) if loses else None,
        "eaoa_covers_less_share": (float(np.mean(gains["coverage_gain_pp"] < -1e-7))
                                   if scenes else None),
        # how much less at worst [pp] (0 when never): against discard this is SPEC §8.5's margin
        "coverage_deficit_max_pp": (float(max(0.0, -gains["coverage_gain_pp"].min()))
                                    if scenes else None),
        "loss_shapes": dict(sorted(shapes.items())),
        "losses": examples,
        # the scenes where ref sees ≥ DEFICIT_PP less, by cause, the largest with their scenes
        "coverage_deficits": {"scenes": len(deficits), "causes": dict(sorted(causes.items())),
                              "largest": deficits[:10]},
    }


def _no_plan(row: dict[str, Any]) -> bool:
    return bool(row["error"]) and str(row["error"]).startswith(NO_PLAN)


def summarize(table: pa.Table, *, ref: str = "eaoa", resamples: int = 2000,
              seed: int = 0) -> dict[str, Any]:
    """The summary of a result table: counts, failures and paired gains of ``ref``."""
    methods = list(dict.fromkeys(table["method"].to_pylist()))
    rows = table.to_pylist()
    per_method: dict[str, dict[str, int]] = {}
    for m in methods:
        mine = [r for r in rows if r["method"] == m]
        per_method[m] = {
            "rows": len(mine),
            # a crash or an input error; a scene that admits no plan by the method is counted
            # apart (``no_plan``: its answer, not a failure — each is still written out)
            "errors": sum(1 for r in mine if r["error"] and not _no_plan(r)),
            "no_plan": sum(1 for r in mine if _no_plan(r)),
            "check_failures": sum(1 for r in mine if r["check_ok"] is False),
            "error_messages": dict(Counter(r["error"] for r in mine if r["error"]).most_common(5)),
            # plans of one waypoint (e.g. discard on a field where one cell holds no obstacle):
            # counted, since they are right only when they claim no more than that cell
            "single_waypoint": sum(1 for r in mine if not r["error"] and (r.get("waypoints") or 0) == 1),
        }
    out: dict[str, Any] = {
        "scenes": len(set(table["scenario"].to_pylist())),
        "rows": table.num_rows,
        "methods": per_method,
        "violations": sum(v["check_failures"] for v in per_method.values()),
        "errors": sum(v["errors"] for v in per_method.values()),
        "no_plan": sum(v["no_plan"] for v in per_method.values()),
        "reference": ref if ref in methods else None,
        "paired": {},
        "coverage_deficit_causes": DEFICIT_CAUSES,
    }
    if is_sim_table(table):  # flights at noise levels, not plans: the noise study instead
        out["sim"] = sim_summary(table)
        return out
    if ref in methods:
        out["paired"] = {m: paired(table, ref, m, resamples, seed) for m in methods if m != ref}
    if "eaoa-energy" in methods:
        out["energy_choice"] = energy_choice_failures(table)
    return out


def is_sim_table(table: pa.Table) -> bool:
    """Whether the rows are the flights of a ``sim:`` batch (their ``noise`` is set)."""
    return "noise" in table.column_names and table["noise"].null_count < table.num_rows


def _quantile(values: list[float], q: float) -> float | None:
    return float(np.quantile(values, q)) if values else None


def sim_summary(table: pa.Table) -> dict[str, Any]:
    """The noise study of a ``sim:`` batch (SPEC §19): per method and noise level, over the
    flights that ran — ``flights``, ``collision_rate`` (the share with at least one
    collision), ``collisions`` (their sum), ``replans_mean``, ``completed_rate`` (back home),
    ``extra_energy_pct`` and ``coverage_gap_pp`` against the offline plan (median, p90)."""
    out: dict[str, dict[str, Any]] = {}
    for r in table.to_pylist():
        if r["noise"] is None or r["error"]:
            continue
        cell = out.setdefault(r["method"], {}).setdefault(f"{r['noise']:g}", [])
        cell.append(r)
    doc: dict[str, Any] = {}
    for method, levels in out.items():
        doc[method] = {}
        for noise, rows in sorted(levels.items(), key=lambda kv: float(kv[0])):
            extra = [r["extra_energy_pct"] for r in rows if r["extra_energy_pct"] is not None]
            gap = [r["coverage_gap_pp"] for r in rows if r["coverage_gap_pp"] is not None]
            doc[method][noise] = {
                "flights": len(rows),
                "collision_rate": sum(1 for r in rows if r["collisions"]) / len(rows),
                "collisions": int(sum(r["collisions"] for r in rows)),
                "replans_mean": float(np.mean([r["replans"] for r in rows])),
                "completed_rate": sum(1 for r in rows if r["completed"]) / len(rows),
                "extra_energy_pct": {"median": _quantile(extra, 0.5), "p90": _quantile(extra, 0.9)},
                "coverage_gap_pp": {"median": _quantile(gap, 0.5), "p90": _quantile(gap, 0.9)},
            }
    return doc


#: The methods eaoa-energy's guarantee is stated against (SPEC §18), and its margin.
GUARANTEE_RIVALS = ("eaoa", "eaoa-optimal", "basic", "basic-edge", "flyover")
GUARANTEE_MARGIN = 0.001


def energy_choice_failures(table: pa.Table) -> dict[str, Any]:
    """SPEC §18's guarantee over a result table: the scenes where ``eaoa-energy`` leaves more
    cells unseen than a rival of `GUARANTEE_RIVALS`, or as many at more than its energy
    (+ `GUARANTEE_MARGIN`; the rows' ``energy_kj``). ``scenes``: those both planned;
    ``failures``: how many fail against some rival; ``examples``: up to five, with the rival."""
    mine = _by_scene(table, "eaoa-energy")
    methods = set(table["method"].to_pylist())
    rivals = {m: _by_scene(table, m) for m in GUARANTEE_RIVALS if m in methods}
    compared, failed = set(), {}
    for scene, row in mine.items():
        for m, theirs in rivals.items():
            other = theirs.get(scene)
            if other is None:
                continue
            compared.add(scene)
            u, v = row["uncovered_cells"] or 0, other["uncovered_cells"] or 0
            if u > v or (u == v and row["energy_kj"] > other["energy_kj"] * (1 + GUARANTEE_MARGIN)):
                failed.setdefault(scene, m)
    return {"scenes": len(compared), "failures": len(failed),
            "examples": [{"scenario": k, "against": v} for k, v in sorted(failed.items())[:5]]}
