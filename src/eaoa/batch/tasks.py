"""The tasks of a batch: one (scene, method) each, and what running one gives (SPEC §15).

A task carries its scenario as a document (the parsed YAML mapping) and the file it stands for,
so that any worker can rebuild it and a failing one can be written out as a scenario file that
reproduces it. Running a task never raises: an error becomes the row's ``error`` column.
"""

from __future__ import annotations

import glob
import hashlib
import itertools
import json
import logging
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from eaoa.batch.config import BatchConfig
from eaoa.batch.generate import generate_scene, load_field
from eaoa.check import check_plan
from eaoa.errors import EaoaError, UserInputError
from eaoa.pipeline import compare, resolve_methods
from eaoa.scenario.builtin import builtin_names, builtin_path
from eaoa.scenario.load import parse_scenario, read_document

__all__ = ["COLUMNS", "Task", "build_tasks", "file_stem", "run_task", "scene_docs", "standalone"]

#: the result table's columns, in order, with their Arrow types (`eaoa.batch.engine`)
COLUMNS: dict[str, str] = {
    "scenario": "string", "method": "string", "seed": "int64", "field": "string",
    "params": "string", "energy_model": "string", "obstacles": "int64", "no_fly_zones": "int64",
    "length_m": "float64", "turn_deg": "float64", "time_s": "float64", "energy_kj": "float64",
    "coverage": "float64", "cells_covered_ratio": "float64", "min_clearance_m": "float64",
    "uncovered_cells": "int64", "waypoints": "int64", "proven_optimal": "bool_",
    "check_ok": "bool_", "check_problems": "string", "runs": "string", "warnings": "string",
    "error": "string", "seconds": "float64",
}


@dataclass(frozen=True)
class Task:
    """One (scene, method) of a batch."""

    key: str  #: stable id: a digest of everything that decides the result
    scenario: str  #: the scene's name, unique in the batch
    method: str
    doc: dict[str, Any]  #: the scenario document
    doc_path: str  #: the file the document stands for (relative names resolve against it)
    seed: int | None  #: the generator's seed of the scene, None for a given scenario
    field: str  #: the field a generated scene was drawn on ("" for a given scenario)
    params: str  #: the parameter overrides applied, canonical JSON ("{}" for none)


def file_stem(name: str) -> str:
    """A file name for a scene name: letters, digits and ``-_.=,`` kept, the rest ``_``."""
    return "".join(ch if ch.isalnum() or ch in "-_.=," else "_" for ch in name)


def standalone(doc: Any, doc_path: str | Path) -> Any:
    """``doc`` with every relative ``file:`` made absolute against ``doc_path``'s folder, so it
    can be written anywhere and still load."""
    base = Path(doc_path).parent
    if isinstance(doc, dict):
        out = {k: standalone(v, doc_path) for k, v in doc.items()}
        f = out.get("file")
        if isinstance(f, str) and not Path(f).is_absolute():
            out["file"] = str((base / f).resolve())
        return out
    if isinstance(doc, list):
        return [standalone(v, doc_path) for v in doc]
    return doc


def _canonical(value: Any) -> str:
    return json.dumps(value, sort_keys=True, separators=(",", ":"), default=str)


def _set(doc: dict[str, Any], dotted: str, value: Any) -> dict[str, Any]:
    """A copy of ``doc`` with ``a.b.c`` set to value (mappings created on the way)."""
    out = json.loads(json.dumps(doc))
    node = out
    *head, last = dotted.split(".")
    for part in head:
        nxt = node.get(part)
        if nxt is None:
            nxt = node[part] = {}
        if not isinstance(nxt, dict):
            raise UserInputError(f"parameters: {dotted}: {part!r} is not a mapping in the scenario")
        node = nxt
    node[last] = value
    return out


def _sources(cfg: BatchConfig) -> list[tuple[str, dict[str, Any], str, int | None, str]]:
    """(name, document, path, seed, field) of every scene, before the parameter grid."""
    base = Path(cfg.base_dir)
    out = []
    names = set(builtin_names())
    for entry in cfg.scenarios:
        if entry in names:
            paths = [builtin_path(entry)]
        else:
            pattern = entry if Path(entry).is_absolute() else str(base / entry)
            paths = [Path(p) for p in sorted(glob.glob(pattern))]
            if not paths:
                raise UserInputError(f"scenarios: {entry!r} is neither a built-in scenario nor a "
                                     "file (no file matches)")
        for p in paths:
            doc = read_document(Path(p))
            out.append((str(doc.get("name") or Path(p).stem), doc, str(Path(p).resolve()), None, ""))
    gen = cfg.generate
    if gen is not None:
        fields = []
        for f in gen.fields:
            rel = base / f
            fields.append(load_field(str(rel) if rel.exists() else f))
        opts = gen.options()
        seeds = np.random.SeedSequence(gen.seed).generate_state(gen.n, dtype=np.uint32)
        width = len(str(gen.n - 1))
        for i in range(gen.n):
            fld = fields[i % len(fields)]
            seed = int(seeds[i])
            name = f"gen-{i:0{width}d}-{fld.name}"
            doc = generate_scene(fld, seed, opts, name=name)
            out.append((name, doc, str(base / f"{name}.yaml"), seed, fld.name))
    return out


def _grid(cfg: BatchConfig) -> list[dict[str, Any]]:
    """The parameter combinations (each a {dotted key: value}); [{}] for none."""
    combos: list[dict[str, Any]] = [{}]
    p = cfg.parameters
    if isinstance(p, dict) and p:
        keys = list(p)
        combos = [dict(zip(keys, values, strict=True)) for values in itertools.product(*p.values())]
    elif isinstance(p, list) and p:
        combos = [dict(c) for c in p]
    if cfg.energy_models:
        combos = [{**c, "energy.model": m} for c in combos for m in cfg.energy_models]
    return combos


def scene_docs(cfg: BatchConfig) -> list[tuple[str, dict[str, Any], str, int | None, str, str]]:
    """Every scene of the batch: (name, document, path, seed, field, params JSON)."""
    combos = _grid(cfg)
    out = []
    names: set[str] = set()
    for name, doc, path, seed, fld in _sources(cfg):
        for combo in combos:
            d = doc
            for key, value in combo.items():
                d = _set(d, key, value)
            if combo.get("energy.model"):  # a model's parameters do not carry over to another
                d["energy"] = {"model": combo["energy.model"]}
            label = name if not combo else name + "[" + ",".join(
                f"{k}={v}" for k, v in combo.items()) + "]"
            if label in names:
                raise UserInputError(f"scenarios: {label!r} appears twice in the batch")
            names.add(label)
            d = {**d, "name": label}
            out.append((label, d, path, seed, fld, _canonical(combo)))
    return out


def build_tasks(cfg: BatchConfig) -> list[Task]:
    """Every (scene, method) of the batch, in the order of the result table."""
    methods = resolve_methods(cfg.methods)
    tasks = []
    for name, doc, path, seed, fld, params in scene_docs(cfg):
        for method in methods:
            d = doc
            if method == "egcpp":
                d = _set(doc, "extra.egcpp_node_budget", int(cfg.egcpp_node_budget))
            key = hashlib.sha256(_canonical([name, method, d]).encode()).hexdigest()[:20]
            tasks.append(Task(key, name, method, d, path, seed, fld, params))
    return tasks


def _one_line(err: BaseException) -> str:
    text = " ".join(str(err).split())
    return text if isinstance(err, EaoaError) else f"{type(err).__name__}: {text}"


def _runs(result) -> str:
    """The blocked runs of a plan as JSON (cells, obstacles, shape, target) for the summary."""
    runs = getattr(result, "runs", None)
    if runs is None:
        runs = (getattr(result, "info", None) or {}).get("runs", [])
    out = []
    for r in runs:
        if isinstance(r, dict):
            out.append({k: r.get(k) for k in ("cells", "shape", "target", "obstacles", "notes")})
        else:  # a typed run outcome
            out.append(json.loads(json.dumps(r, default=lambda o: getattr(o, "__dict__", str(o)))))
    return _canonical(out)


def run_task(task: Task) -> dict[str, Any]:
    """Plan one (scene, method), check it (SPEC §8) and measure it: one row of the table."""
    logging.getLogger("eaoa").setLevel(logging.ERROR)
    row: dict[str, Any] = {c: None for c in COLUMNS}
    row.update(scenario=task.scenario, method=task.method, seed=task.seed, field=task.field,
               params=task.params, error="", check_problems="", runs="[]", warnings="[]")
    start = time.perf_counter()
    try:
        sc = parse_scenario(task.doc, task.doc_path, name=task.scenario)
        row.update(energy_model=sc.energy.model, obstacles=len(sc.obstacles),
                   no_fly_zones=len(sc.no_fly_zones))
        outcome = compare(sc, [task.method]).outcomes[task.method]
        s = outcome.summary()
        for key in ("length_m", "turn_deg", "time_s", "energy_kj", "coverage",
                    "cells_covered_ratio", "min_clearance_m", "uncovered_cells", "waypoints"):
            row[key] = s.get(key)
        row["proven_optimal"] = s.get("proven_optimal")
        problems = check_plan(sc, outcome.result.path)
        row["check_ok"] = not problems
        row["check_problems"] = "; ".join(problems[:3])
        row["runs"] = _runs(outcome.result)
        row["warnings"] = _canonical(list(outcome.result.warnings))
    except Exception as err:  # recorded, never raised: a batch reports every failure
        row["error"] = _one_line(err)
        row["check_ok"] = None
    row["seconds"] = time.perf_counter() - start
    return row
