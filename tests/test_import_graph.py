"""The package's own import graph has no cycle, even counting the imports inside functions.

An ``import`` inside a function is fine for a heavy optional library (matplotlib, trimesh) or a
slow start-up path (the CLI), but never to dodge a cycle: so the graph of every ``eaoa`` import
— module level and function level alike, plus the parent packages each one runs — must be
acyclic. Read from the source with `ast`, nothing is imported.
"""

from __future__ import annotations

import ast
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
    mods = _modules()

    def owner(name: str) -> str | None:  # `eaoa.energy.get_model` -> `eaoa.energy`
        while name and name not in mods:
            name = name.rpartition(".")[0]
        return name or None

    graph: dict[str, set[str]] = {m: set() for m in mods}
    for m, f in mods.items():
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                names = [node.module, *(f"{node.module}.{a.name}" for a in node.names)]
            else:
                continue
            for n in names:
                t = owner(n) if n.startswith("eaoa") else None
                if t is None or t == m or m.startswith(t + "."):  # itself, or its own package
                    continue
                parts = t.split(".")  # importing a.b.c runs a.b's __init__ (unless m is in a.b)
                chain = (".".join(parts[:k]) for k in range(2, len(parts) + 1))
                graph[m] |= {p for p in chain if p != m and not m.startswith(p + ".")}
    return graph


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
