"""The tasks of a batch: one (scene, method) each, and what running one gives (SPEC §15).

A task carries its scenario as a document (the parsed YAML mapping) and the file it stands for,
so that any worker can rebuild it and a failing one can be written out as a scenario file that
reproduces it. Running a task never raises: an error becomes the row's ``error`` column.
"""

from __future__ import annotations

import collections
import functools
import glob
import hashlib
import itertools
import json
import logging
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from eaoa.batch.config import BatchConfig
from eaoa.batch.generate import Field, GenerateOptions, generate_scene, load_field
from eaoa.batch.simtasks import SIM_COLUMNS, sim_row
from eaoa.check import check_flight, check_plan
from eaoa.errors import NO_PLAN, EaoaError, InfeasibleError, UserInputError
from eaoa.flown.predict import flown_trajectory
from eaoa.online.run import ONLINE_METHODS
from eaoa.pipeline import Prepared, plan_one, prepare, resolve_methods
from eaoa.planners.types import PlanResult
from eaoa.scenario.builtin import builtin_names, builtin_path
from eaoa.scenario.document import read_document
from eaoa.scenario.load import parse_scenario

__all__ = ["COLUMNS", "Scene", "Task", "build_tasks", "file_stem", "run_task", "scene_document",
           "scenes", "standalone"]

#: the result table's columns, in order, with their Arrow types (`eaoa.batch.engine`)
COLUMNS: dict[str, str] = {
    "scenario": "string", "method": "string", "seed": "int64", "field": "string",
    "params": "string", "energy_model": "string", "obstacles": "int64", "no_fly_zones": "int64",
    "length_m": "float64", "turn_deg": "float64", "time_s": "float64", "energy_kj": "float64",
    "coverage": "float64", "cells_covered_ratio": "float64", "min_clearance_m": "float64",
    "uncovered_cells": "int64", "waypoints": "int64", "proven_optimal": "bool_",
    "check_ok": "bool_", "flight": "bool_", "check_problems": "string", "runs": "string", "warnings": "string",
    "error": "string", "seconds": "float64", **SIM_COLUMNS,
}


@dataclass(frozen=True, eq=False)
class Scene:
    """One scene of a batch: a given scenario document, or a generator's recipe, with the
    parameter overrides of its grid point. `document` builds it (a worker does, once per scene:
    generation runs phase 1, so it is not done by the client for thousands of scenes)."""

    name: str  #: unique in the batch
    doc_path: str  #: the file the document stands for (relative names resolve against it)
    doc: dict[str, Any] | None = None  #: a given scenario's document
    field: str = ""  #: a generated scene's field (a built-in name or a polygon file)
    seed: int | None = None  #: a generated scene's seed
    options: GenerateOptions | None = None  #: a generated scene's generator options
    overrides: tuple[tuple[str, Any], ...] = ()  #: (dotted key, value) of its grid point

    @property
    def params(self) -> str:
        """The overrides as canonical JSON ("{}" for none)."""
        return _canonical(dict(self.overrides))

    @property
    def identity(self) -> str:
        """Everything that decides the scene, as canonical JSON (the task keys' source)."""
        recipe = self.doc if self.doc is not None else {
            "field": self.field, "seed": self.seed, "options": asdict(self.options)}
        return _canonical([self.name, recipe, self.overrides])

    def document(self) -> dict[str, Any]:
        """The scenario document (generated, overridden, named)."""
        if self.doc is not None:
            doc = self.doc
        else:
            doc = generate_scene(_field(self.field), int(self.seed), self.options, name=self.name)
        for key, value in self.overrides:
            doc = _set(doc, key, value)
        if any(key == "energy.model" for key, _ in self.overrides):
            # a model's parameters do not carry over to another model
            doc["energy"] = {"model": dict(self.overrides)["energy.model"]}
        return {**doc, "name": self.name}


@functools.lru_cache(maxsize=64)
def _field(source: str) -> Field:
    return load_field(source)


@dataclass(frozen=True, eq=False)
class Task:
    """One (scene, method) of a batch."""

    key: str  #: stable id: a digest of everything that decides the result
    scene: Scene
    method: str
    options: tuple[tuple[str, Any], ...] = ()  #: method options (egcpp's node budget)

    @property
    def scenario(self) -> str:
        return self.scene.name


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


def _sources(cfg: BatchConfig) -> list[Scene]:
    """Every scene of the config before the parameter grid."""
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
            out.append(Scene(str(doc.get("name") or Path(p).stem), str(Path(p).resolve()), doc))
    gen = cfg.generate
    if gen is not None:
        fields = []
        for f in gen.fields:
            rel = base / f
            source = str(rel.resolve()) if rel.exists() else f
            fields.append((source, _field(source).name))  # checked here: one line if bad
        opts = gen.options()
        seeds = np.random.SeedSequence(gen.seed).generate_state(gen.n, dtype=np.uint32)
        width = len(str(gen.n - 1))
        for i in range(gen.n):
            source, label = fields[i % len(fields)]
            name = f"gen-{i:0{width}d}-{label}"
            out.append(Scene(name, str(base / f"{name}.yaml"), None, source, int(seeds[i]), opts))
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


def scenes(cfg: BatchConfig) -> list[Scene]:
    """Every scene of the batch, grid points included, in config order."""
    out = []
    names: set[str] = set()
    for sc in _sources(cfg):
        for combo in _grid(cfg):
            label = sc.name if not combo else sc.name + "[" + ",".join(
                f"{k}={v}" for k, v in combo.items()) + "]"
            if label in names:
                raise UserInputError(f"scenarios: {label!r} appears twice in the batch")
            names.add(label)
            out.append(replace(sc, name=label, overrides=tuple(combo.items())))
    return out


def build_tasks(cfg: BatchConfig) -> list[Task]:
    """Every (scene, method) of the batch — with ``sim:``, every (scene, method, noise level) —
    in the order of the result table."""
    methods = _sim_methods(cfg.methods) if cfg.sim is not None else resolve_methods(cfg.methods)
    if cfg.sim is not None:  # a task per noise level, the level in the task's sim options
        spec = cfg.sim.model_dump()
        levels = [(("sim", _canonical({**spec, "noise": float(s)})),) for s in cfg.sim.noise]
    tasks = []
    for sc in scenes(cfg):
        for method in methods:
            if cfg.sim is not None:
                variants = levels
            elif method == "egcpp":
                variants = [(("egcpp_node_budget", int(cfg.egcpp_node_budget)),)]
            else:
                variants = [()]
            for opts in variants:
                key = hashlib.sha256(_canonical([sc.identity, method, opts]).encode()).hexdigest()[:20]
                tasks.append(Task(key, sc, method, opts))
    return tasks


def _sim_methods(names: list[str]) -> list[str]:
    """The methods of a ``sim:`` batch: the `eaoa` family (``all``: all of it)."""
    online = list(ONLINE_METHODS)
    out: list[str] = []
    for name in names:
        for m in online if name == "all" else resolve_methods([name]):
            if m not in online:
                raise UserInputError(f"methods: {m!r} has no frontal decision to fly online "
                                     f"(sim:); choose among {', '.join(online)} or 'all'")
            if m not in out:
                out.append(m)
    return out


def scene_document(scene: Scene) -> dict[str, Any] | str:
    """`Scene.document`, or the one-line reason it cannot be built (run on a worker)."""
    try:
        return scene.document()
    except Exception as err:  # the scene's tasks report it as their error
        return _one_line(err)


def _one_line(err: BaseException) -> str:
    text = " ".join(str(err).split())
    if isinstance(err, InfeasibleError):
        return NO_PLAN + text
    return text if isinstance(err, EaoaError) else f"{type(err).__name__}: {text}"


def _runs(result: PlanResult) -> str:
    """The blocked runs of a plan as JSON, for the summary's "why EAOA lost" (which cells,
    which obstacles, which shape, which target, what notes)."""
    out = [{"cells": [list(c) for c in r.cells], "obstacles": r.description,
            "shape": str(r.shape), "lateral_m": r.lateral_m, "altitude_m": r.altitude_m,
            "notes": list(r.notes)} for r in result.runs]
    return _canonical(out)


def run_task(task: Task, doc: dict[str, Any] | str | None = None) -> dict[str, Any]:
    """Plan one (scene, method), check it (SPEC §8) and measure it: one row of the table.

    ``doc``: the scene's document when already built (`scene_document`; a string is the reason
    it could not be), else it is built here."""
    logging.getLogger("eaoa").setLevel(logging.ERROR)
    sc_ = task.scene
    row: dict[str, Any] = {c: None for c in COLUMNS}
    row.update(scenario=sc_.name, method=task.method, seed=sc_.seed, field=_label(sc_),
               params=sc_.params, error="", check_problems="", runs="[]", warnings="[]")
    start = time.perf_counter()
    try:
        if doc is None:
            doc = sc_.document()
        if isinstance(doc, str):
            raise _SceneError(doc)
        prepared = _prepared(sc_, doc)
        sc = prepared.context.scenario
        row.update(energy_model=sc.energy.model, obstacles=len(sc.obstacles),
                   no_fly_zones=len(sc.no_fly_zones))
        options = dict(task.options)
        if "sim" in options:  # a flight, not a plan (eaoa.batch.simtasks)
            flown = sim_row(sc, prepared.coverage, task.method, int(sc_.seed or 0),
                            json.loads(options["sim"]))
            row.update(flown, warnings=_canonical(flown["warnings"]))
            row["seconds"] = time.perf_counter() - start
            return row
        outcome = plan_one(prepared.with_options(options), task.method)
        s = outcome.summary()
        for key in ("length_m", "turn_deg", "time_s", "energy_kj", "coverage",
                    "cells_covered_ratio", "min_clearance_m", "uncovered_cells", "waypoints"):
            row[key] = s.get(key)
        row["proven_optimal"] = s.get("proven_optimal")
        # SPEC §15: the checker on the whole flight when there is one (home given), else on the
        # coverage path — both as planned and as flown (SPEC §13: corner cuts, holds)
        flight = outcome.flight
        problems = (check_flight(sc, flight.path, flight.home[:2]) if flight is not None
                    else check_plan(sc, outcome.result.path))
        problems += _flown_problems(sc, flight, outcome.result.path, prepared.context.checker)
        row["check_ok"] = not problems
        row["flight"] = flight is not None
        row["check_problems"] = "; ".join(problems[:3])
        row["runs"] = _runs(outcome.result)
        row["warnings"] = _canonical(list(outcome.result.warnings))
    except Exception as err:  # recorded, never raised: a batch reports every failure
        row["error"] = str(err) if isinstance(err, _SceneError) else _one_line(err)
        row["check_ok"] = None
    row["seconds"] = time.perf_counter() - start
    return row


def _flown_problems(sc: Any, flight: Any, path: Any, checker: Any = None) -> list[str]:
    """SPEC §8 on the trajectory the vehicle flies (`eaoa.flown.predict.flown_trajectory`: the
    exported mission's corner cuts inside the polyline, its stops and holds), each problem marked
    ``flown:``. Its clearance, no-fly zones and altitude band are checked; the fence stays the
    polyline's (a corner cut lies inside its corner)."""
    if flight is not None:
        flown = flown_trajectory(sc, flight=flight, checker=checker)
        problems = check_plan(sc, flown, ground_ends=True, fence=False)
    else:
        flown = flown_trajectory(sc, path=path, checker=checker)
        problems = check_plan(sc, flown, fence=False)
    return [f"flown: {p}" for p in problems]


#: the last scenes prepared on this worker (scenario, context, phase 1, whole-flight legs), by
#: scene identity: a scene's methods are tasks of their own, and most run on the worker that
#: holds the scene's document, so phase 1 is planned once per scene, not once per method.
#: Planning is deterministic, so a hit gives the row a miss would.
_PREPARED: collections.OrderedDict[str, Prepared] = collections.OrderedDict()
_PREPARED_SIZE = 4


def _prepared(scene: Scene, doc: dict[str, Any]) -> Prepared:
    key = scene.identity
    if key in _PREPARED:
        _PREPARED.move_to_end(key)
        return _PREPARED[key]
    out = prepare(parse_scenario(doc, scene.doc_path, name=scene.name))
    _PREPARED[key] = out
    while len(_PREPARED) > _PREPARED_SIZE:
        _PREPARED.popitem(last=False)
    return out


class _SceneError(Exception):
    """The scene's document could not be built (its one-line reason)."""


def _label(scene: Scene) -> str:
    return _field(scene.field).name if scene.field else ""
