"""`to_jsonable`, the values every ``--json`` document is made of (SPEC §10: JSON has no NaN)."""

from __future__ import annotations

import json
import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from eaoa.cli.common import to_jsonable

_LEAF = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(allow_nan=True, allow_infinity=True).map(np.float64),
    st.floats(-1e6, 1e6).map(np.float32),
    st.integers(-(2**40), 2**40),
    st.integers(-(2**31), 2**31 - 1).map(np.int32),
    st.booleans(),
    st.booleans().map(np.bool_),
    st.text(max_size=5),
    st.none(),
)
_DOC = st.recursive(
    _LEAF,
    lambda kids: st.one_of(
        st.lists(kids, max_size=4),
        st.lists(kids, max_size=4).map(tuple),
        st.dictionaries(st.one_of(st.text(max_size=3), st.integers(0, 9)), kids, max_size=4),
        st.lists(st.floats(allow_nan=True), max_size=4).map(np.array),
    ),
    max_leaves=20,
)


def _plain(doc):
    """What each value must become: Python scalars, finite floats, None for NaN and ±inf."""
    if isinstance(doc, dict):
        return {str(k): _plain(v) for k, v in doc.items()}
    if isinstance(doc, list | tuple | np.ndarray):
        return [_plain(v) for v in list(doc)]
    if isinstance(doc, bool | np.bool_):
        return bool(doc)
    if isinstance(doc, int | np.integer):
        return int(doc)
    if isinstance(doc, float | np.floating):
        return float(doc) if math.isfinite(float(doc)) else None
    return doc


@given(_DOC)
def test_every_value_becomes_plain_json(doc):
    """Numpy scalars and arrays become Python values, NaN and infinities None, keys strings;
    the document then serialises with ``allow_nan=False`` and reads back the same."""
    got = to_jsonable(doc)
    want = _plain(doc)
    assert json.dumps(got, allow_nan=False) == json.dumps(want, allow_nan=False)
    assert json.loads(json.dumps(got, allow_nan=False)) == want
    for v in _leaves(got):
        assert type(v) in (float, int, bool, str, type(None)), type(v)


def _leaves(doc):
    if isinstance(doc, dict):
        for v in doc.values():
            yield from _leaves(v)
    elif isinstance(doc, list):
        for v in doc:
            yield from _leaves(v)
    else:
        yield doc
