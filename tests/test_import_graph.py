"""The package's own import graph: no cycle and ordered layers, even counting the imports
inside functions.

An ``import`` inside a function is fine for a heavy optional part (the pictures' matplotlib, the
terrain extra's readers) or a slow start-up path (the CLI), but never to dodge a cycle: so the
graph of every ``eaoa`` import — module level and function level alike, plus the parent packages
each one runs — must be acyclic, and must respect `LAYERS`. Read from the source with `ast`,
nothing is imported.
"""

from __future__ import annotations

import ast
import functools
from pathlib import Path

import eaoa

SRC = Path(eaoa.__file__).resolve().parent


def _modules() -> dict[str, Path]:
    out = {}
    for f in SRC.rglob("*.py"):
        parts = f.relative_to(SRC.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = f
    return out


def import_graph() -> dict[str, set[str]]:
    """module → the eaoa modules it imports (at any depth of its code), parents included."""
    graph: dict[str, set[str]] = {m: set() for m in _modules()}
    for m, t, _line, _lazy in imports():
        graph[m].add(t)
    return graph


@functools.cache
def imports() -> tuple[tuple[str, str, int, bool], ...]:
    """Every eaoa import as (module, imported module, line, inside a function), the parent
    packages it runs included (importing ``a.b.c`` runs ``a.b``'s ``__init__``)."""
    mods = _modules()

    def owner(name: str) -> str | None:  # `eaoa.energy.get_model` -> `eaoa.energy`
        while name and name not in mods:
            name = name.rpartition(".")[0]
        return name or None

    out: list[tuple[str, str, int, bool]] = []
    for m, f in mods.items():
        tree = ast.parse(f.read_text(encoding="utf-8"))
        lazy = {id(n) for fn in ast.walk(tree) if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef))
                for n in ast.walk(fn)}
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                names = [node.module, *(f"{node.module}.{a.name}" for a in node.names)]
            else:
                continue
            found: set[str] = set()
            for n in names:
                t = owner(n) if n.startswith("eaoa") else None
                if t is None or t == m or m.startswith(t + "."):  # itself, or its own package
                    continue
                parts = t.split(".")  # importing a.b.c runs a.b's __init__ (unless m is in a.b)
                chain = (".".join(parts[:k]) for k in range(2, len(parts) + 1))
                found |= {p for p in chain if p != m and not m.startswith(p + ".")}
            out += [(m, t, node.lineno, id(node) in lazy) for t in sorted(found)]
    return tuple(out)


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan, iteratively)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out: list[list[str]] = []
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is not None:
                if w not in graph:
                    continue
                if w not in index:
                    index[w] = low[w] = len(index)
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, iter(sorted(graph[w]))))
                elif w in on_stack:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                if len(comp) > 1:
                    out.append(sorted(comp))
    return out


def test_no_import_cycle_even_through_function_level_imports():
    graph = import_graph()
    assert "eaoa.planners.walk" in graph and "eaoa.energy" in graph["eaoa.metrics"]
    assert cycles(graph) == []


def test_the_cycle_finder_finds_a_cycle():
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}, "e": set()}
    assert cycles(graph) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": set()}) == []


def test_kinematics_sits_below_energy_and_metrics():
    graph = import_graph()
    assert "eaoa.kinematics" in graph["eaoa.energy.base"] and "eaoa.kinematics" in graph["eaoa.metrics"]
    assert not graph["eaoa.kinematics"] - {"eaoa.errors"}
    assert "eaoa.metrics" not in graph["eaoa.energy"] | graph["eaoa.energy.base"]


#: The layers, lowest first. A module may import its own group and the groups of lower layers:
#: never a higher layer, nor another group of its own layer (the groups of one layer stand side
#: by side, independent). A group is a package (its modules) or a top-level module; ``eaoa``
#: is the package's own ``__init__`` alone.
LAYERS: tuple[tuple[str, ...], ...] = (
    ("eaoa.errors",),
    ("eaoa.safeio", "eaoa.atomic", "eaoa.extras", "eaoa.geo", "eaoa.geoid", "eaoa.geometry",
     "eaoa.path", "eaoa.data", "eaoa.methods"),
    ("eaoa", "eaoa.kinematics", "eaoa.survey"),
    ("eaoa.scene",),  # obstacle solids and their index
    ("eaoa.frontal",),  # phase 2's frontal view, rendered from the scene's solids
    ("eaoa.terrain",),  # SPEC §16: sources and ground
    ("eaoa.flight",),  # physics: vehicle, power, missions, trajectory, logs, calibration
    ("eaoa.energy",),  # the energy models (``flight`` prices a path with eaoa.flight)
    ("eaoa.scenario",),  # the scenario read and checked
    ("eaoa.topview", "eaoa.avoidance"),  # phase 1; phase 2's one decision
    ("eaoa.rules", "eaoa.check"),  # SPEC §8 as the planners check it; the independent checker
    ("eaoa.planners",),  # phase 2 and the whole flight
    ("eaoa.metrics", "eaoa.flown"),  # a plan's figures; a plan flown (mission, prediction)
    ("eaoa.pipeline",),
    ("eaoa.viz",),
    ("eaoa.webmap",),
    ("eaoa.export",),
    ("eaoa.app",),  # what plan --out, plot and export write: a plan to its files
    ("eaoa.paper", "eaoa.online"),  # the applications: the paper's experiments, eaoa sim
    ("eaoa.batch",),  # ... and batches of plans or of sim flights
    ("eaoa.cli",),
)

#: The only modules that other modules may import inside a function: they bring a heavy
#: optional part most runs never need (matplotlib for the pictures and the map page's figures;
#: the readers of the ``terrain`` extra's rasterio, laspy and osmium).
LAZY_TARGETS = ("eaoa.viz", "eaoa.webmap", "eaoa.terrain.dsm", "eaoa.terrain.lidar",
                "eaoa.terrain.osm")
#: The only importers that may import any eaoa module inside a function: the CLI, whose start-up
#: every command pays (each command imports what it runs).
LAZY_IMPORTERS = ("eaoa.cli",)
#: Function-level imports that remain for no such reason, (module, imported module) → why they
#: are still there; the list only shrinks.
REMAINING: dict[tuple[str, str], str] = {
    ("eaoa.flight.calibrate", "eaoa.flight.fly"): "calibrate.py is being changed elsewhere",
    ("eaoa.flight.calibrate", "eaoa.flight.power"): "calibrate.py is being changed elsewhere",
    ("eaoa.paper.reproduce", "eaoa.flight"): "paper/ is being changed elsewhere",
    ("eaoa.paper.reproduce", "eaoa.flight.fly"): "paper/ is being changed elsewhere",
    ("eaoa.paper.reproduce", "eaoa.flight.vehicle"): "paper/ is being changed elsewhere",
    ("eaoa.paper.sensitivity", "eaoa.paper.reproduce"): "paper/ is being changed elsewhere",
    ("eaoa.paper.sensitivity", "eaoa.pipeline"): "paper/ is being changed elsewhere",
}
#: Packages whose function-level imports all remain for now, → why (the layers hold for them).
REMAINING_PACKAGES: dict[str, str] = {
    "eaoa.online": "being written elsewhere: its imports move up once it settles",
}


def _within(module: str, prefixes) -> bool:
    return any(module == p or (p != "eaoa" and module.startswith(p + ".")) for p in prefixes)


def group_of(module: str) -> tuple[int, str] | None:
    """(layer index, group) of ``module``: the longest group that holds it."""
    best = None
    for i, layer in enumerate(LAYERS):
        for g in layer:
            if _within(module, (g,)) and (best is None or len(g) > len(best[1])):
                best = (i, g)
    return best


def layer_violations(records) -> list[str]:
    """The imports of `records` ((module, imported, line, lazy)) that break `LAYERS`."""
    out = []
    for m, t, line, _lazy in records:
        (lm, gm), (lt, gt) = group_of(m), group_of(t)
        if gm != gt and lt >= lm:
            where = "above" if lt > lm else "beside"
            out.append(f"{m}:{line} imports {t}, {where} it ({gt} in layer {lt}, {gm} in {lm})")
    return out


def lazy_violations(records) -> list[str]:
    """The function-level imports of `records` that neither `LAZY_TARGETS`, `LAZY_IMPORTERS`
    nor `REMAINING` allow."""
    return [f"{m}:{line} imports {t} inside a function: import it at the top of the module"
            for m, t, line, lazy in records
            if lazy and not _within(t, LAZY_TARGETS) and not _within(m, LAZY_IMPORTERS)
            and (m, t) not in REMAINING and not _within(m, REMAINING_PACKAGES)]


def test_every_module_sits_in_a_layer():
    assert [m for m in _modules() if group_of(m) is None] == []


def test_every_import_respects_the_layers_even_inside_functions():
    assert layer_violations(imports()) == []


def test_function_level_imports_only_for_heavy_parts_and_the_cli():
    records = imports()
    assert lazy_violations(records) == []
    lazy = {(m, t) for m, t, _line, is_lazy in records if is_lazy}
    assert [k for k in REMAINING if k not in lazy] == []  # a fixed one leaves the list
    assert [p for p in REMAINING_PACKAGES if not any(_within(m, (p,)) for m, _t in lazy)] == []


def test_the_layer_checks_find_what_breaks_them():
    up = [("eaoa.energy.flight", "eaoa.planners.context", 3, True)]
    assert layer_violations(up) == ["eaoa.energy.flight:3 imports eaoa.planners.context, above it "
                                    "(eaoa.planners in layer 11, eaoa.energy in 7)"]
    beside = [("eaoa.metrics", "eaoa.flown.predict", 1, False)]
    assert layer_violations(beside)[0].startswith("eaoa.metrics:1 imports eaoa.flown.predict, beside")
    assert layer_violations([("eaoa.planners.walk", "eaoa.rules", 1, False)]) == []
    assert lazy_violations([("eaoa.metrics", "eaoa.energy", 9, True)])
    assert not lazy_violations([("eaoa.metrics", "eaoa.energy", 9, False)])
    assert not lazy_violations([("eaoa.app.outputs", "eaoa.viz.figures", 9, True)])
    assert not lazy_violations([("eaoa.cli.cmd_plan", "eaoa.pipeline", 9, True)])


def test_the_flight_physics_sit_below_the_energy_models_and_know_no_plan():
    graph = import_graph()
    flight = {t for m, ts in graph.items() if _within(m, ("eaoa.flight",)) for t in ts}
    assert "eaoa.flight.trajectory" in graph["eaoa.energy.flight"]
    assert {group_of(t)[1] for t in flight} <= {"eaoa.flight", "eaoa.errors", "eaoa.safeio",
                                                 "eaoa.extras", "eaoa.path"}


def test_the_independent_checker_uses_none_of_the_planning_machinery():
    uses = import_graph()["eaoa.check"]
    planning = ("eaoa.planners", "eaoa.rules", "eaoa.scene.index", "eaoa.topview.plan",
                "eaoa.topview.sweep", "eaoa.topview.ordered", "eaoa.topview.assemble", "eaoa.topview.router",
                "eaoa.pipeline", "eaoa.metrics")
    assert [t for t in uses if _within(t, planning)] == []
    assert "eaoa.topview.fence" in uses  # the fence is the scenario's, as phase 1's
