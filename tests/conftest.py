"""Test-wide settings.

Under CI (``CI`` set in the environment) hypothesis draws the same examples every run
(``derandomize``), so a submission's result does not depend on the luck of the draw; locally it
keeps exploring new examples.
"""

from __future__ import annotations

import os

import pytest
from hypothesis import settings

settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")


# --------------------------------------------------------------------------- egcpp, once per input

_EGCPP_RUNS: dict[str, object] = {}


@pytest.fixture(autouse=True, scope="session")
def _egcpp_once_per_input(tmp_path_factory):
    """`egcpp` is an anytime search that spends its whole node budget (~20 s on the paper's
    scenarios) and is deterministic: a second call with the same inputs (the paper's scenarios
    are planned by `reproduce`, its docs samples, the flight rows…) gets a copy of the first
    call's result — within one test process, and across the processes of one ``-n`` run through
    files in their common temporary folder (the first process to need an input computes it
    while the others wait on its lock). A progress callback (the CLI's bar) is not part of the
    input: it is told the search is done. `tests/planners/test_egcpp.py` calls the search
    itself, uncached."""
    import copy
    import fcntl
    import hashlib
    import pickle

    from eaoa.planners import registry
    from eaoa.planners.egcpp import DEFAULT_NODE_BUDGET

    search = registry.plan_egcpp
    base = tmp_path_factory.getbasetemp()
    shared = (base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base) / "egcpp-cache"
    shared.mkdir(exist_ok=True)

    def computed(key, args, kwargs):
        path = shared / f"{key}.pickle"
        with open(shared / f"{key}.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            if path.exists():
                return pickle.loads(path.read_bytes())
            result = search(*args, **kwargs)
            part = path.with_suffix(".part")
            part.write_bytes(pickle.dumps(result))
            part.replace(path)
            return result

    def once(*args, **kwargs):
        progress = kwargs.pop("progress", None)
        try:
            key = hashlib.sha256(pickle.dumps((args, sorted(kwargs.items())))).hexdigest()
        except Exception:  # an input that does not pickle: no cache
            return search(*args, progress=progress, **kwargs)
        if key not in _EGCPP_RUNS:
            _EGCPP_RUNS[key] = computed(key, args, kwargs)
        if progress is not None:  # the search is done: its bar full
            budget = kwargs.get("node_budget") or DEFAULT_NODE_BUDGET
            progress(budget, budget)
        return copy.deepcopy(_EGCPP_RUNS[key])

    registry.plan_egcpp = once
    yield
    registry.plan_egcpp = search
