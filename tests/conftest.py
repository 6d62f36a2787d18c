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
def _egcpp_once_per_input():
    """`egcpp` is an anytime search that spends its whole node budget (~20 s on the paper's
    scenarios) and is deterministic: within one test process, a second call with the same
    inputs (the paper's scenarios are planned by `reproduce`, its docs samples, the flight
    rows…) gets a copy of the first call's result. Calls with a progress callback are never
    cached; `tests/planners/test_egcpp.py` calls the search itself, uncached."""
    import copy
    import hashlib
    import pickle

    from eaoa.planners import registry

    search = registry.plan_egcpp

    def once(*args, **kwargs):
        if kwargs.get("progress") is not None:
            return search(*args, **kwargs)
        try:
            key = hashlib.sha256(pickle.dumps((args, sorted(kwargs.items())))).hexdigest()
        except Exception:  # an input that does not pickle: no cache
            return search(*args, **kwargs)
        if key not in _EGCPP_RUNS:
            _EGCPP_RUNS[key] = search(*args, **kwargs)
        return copy.deepcopy(_EGCPP_RUNS[key])

    registry.plan_egcpp = once
    yield
    registry.plan_egcpp = search
