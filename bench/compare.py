"""`bench/run.py --compare REF`: the bench of another git ref in the same run, as ratios.

The machine is noisy, so a figure is only compared with the same figure measured minutes apart
on the same machine. `compare` extracts ``REF`` with ``git archive`` into a temporary folder
(no worktree, nothing left behind), then runs that ref's own ``bench/run.py --json`` and this
tree's in turn, ``rounds`` times each (ABAB…, so a slow spell hits both), each in its own
process with its own ``src`` first on ``PYTHONPATH`` and the same interpreter. Every number of
the two JSON objects is flattened to a dotted key (``avoid_ms.paper``, ``scaling.3.seconds``),
the median over rounds taken, and the ratio this/ref printed: below 1 is faster.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
SCALING_FIELDS = ("cells", "obstacles", "seconds", "ratio")  #: a scaling row's fields, in order


def flatten(doc: Any, prefix: str = "") -> dict[str, float]:
    """Every number of a bench JSON object under a dotted key (``scaling`` rows by field)."""
    out: dict[str, float] = {}
    if isinstance(doc, dict):
        for k, v in doc.items():
            out.update(flatten(v, f"{prefix}{k}."))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            if isinstance(v, list) and 3 <= len(v) <= len(SCALING_FIELDS):
                v = dict(zip(SCALING_FIELDS, v, strict=False))
            out.update(flatten(v, f"{prefix}{i}."))
    elif isinstance(doc, int | float) and not isinstance(doc, bool):
        out[prefix.rstrip(".")] = float(doc)
    return out


def _fail(message: str) -> None:
    """One line on stderr, exit 2 (a ref that does not exist, a bench that failed)."""
    print(message, file=sys.stderr)
    raise SystemExit(2)


def _extract(ref: str, into: Path) -> str:
    """``ref``'s tree under ``into`` (its commit hash returned); exit 2 if unknown."""
    rev = subprocess.run(["git", "rev-parse", "--verify", "--quiet", f"{ref}^{{commit}}"],
                         cwd=ROOT, capture_output=True, text=True)
    if rev.returncode != 0:
        _fail(f"bench: --compare {ref!r} is not a git ref of {ROOT}")
    commit = rev.stdout.strip()
    archive = into / "ref.tar"
    with archive.open("wb") as fh:
        subprocess.run(["git", "archive", "--format=tar", commit], cwd=ROOT, stdout=fh, check=True)
    with tarfile.open(archive) as tar:
        tar.extractall(into / "tree", filter="data")
    return commit


def _bench(tree: Path, args: list[str], label: str) -> dict[str, Any]:
    """One run of ``tree``'s own bench/run.py --json, with ``tree/src`` first on the path."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(tree / "src"),
                                                        os.environ.get("PYTHONPATH", "")]),
           "MPLBACKEND": "Agg"}
    proc = subprocess.run([sys.executable, str(tree / "bench" / "run.py"), "--json", *args],
                          cwd=tree, env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        tail = (proc.stderr.strip().splitlines() or ["(no output)"])[-1]
        _fail(f"bench: the bench/run.py of {label} failed: {tail}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def compare(ref: str, args: list[str], rounds: int = 1) -> dict[str, Any]:
    """Medians of both benches over ``rounds`` alternating runs, and the ratios this/ref."""
    with tempfile.TemporaryDirectory(prefix="eaoa-bench-") as tmp:
        commit = _extract(ref, Path(tmp))
        runs: dict[str, list[dict[str, float]]] = {"ref": [], "this": []}
        for _ in range(max(rounds, 1)):
            runs["ref"].append(flatten(_bench(Path(tmp) / "tree", args, ref)))
            runs["this"].append(flatten(_bench(ROOT, args, "this tree")))
    med = {side: {k: statistics.median(r[k] for r in rs if k in r)
                  for k in dict.fromkeys(k for r in rs for k in r)}
           for side, rs in runs.items()}
    keys = list(dict.fromkeys([*med["this"], *med["ref"]]))
    rows = {k: {"ref": med["ref"].get(k), "this": med["this"].get(k),
                "ratio": (med["this"][k] / med["ref"][k]
                          if med["ref"].get(k) and k in med["this"] else None)}
            for k in keys if not k.endswith((".cells", ".obstacles"))}
    return {"ref": ref, "ref_commit": commit, "rounds": max(rounds, 1), "figures": rows}


def table(doc: dict[str, Any]) -> str:
    """The comparison as text: key, ref, this, ratio (``—`` where one side lacks the figure)."""
    def num(v: float | None) -> str:
        return "—" if v is None else f"{v:.4g}"

    lines = [f"this tree vs {doc['ref']} ({doc['ref_commit'][:10]}), medians of "
             f"{doc['rounds']} alternating run(s) each; ratio < 1 is faster",
             f"{'figure':<34} {'ref':>10} {'this':>10} {'ratio':>7}"]
    for key, row in doc["figures"].items():
        ratio = "—" if row["ratio"] is None else f"{row['ratio']:.3f}"
        lines.append(f"{key:<34} {num(row['ref']):>10} {num(row['this']):>10} {ratio:>7}")
    return "\n".join(lines)
