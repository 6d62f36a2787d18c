"""Path CSV I/O (SPEC §10): exact format, round trip, determinism, one-line errors."""

from __future__ import annotations

import io

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.errors import PathFileError
from eaoa.export.pathio import read_path_csv, write_path_csv
from eaoa.path import Path, SegmentKind


def test_exact_format(tmp_path):
    f = tmp_path / "p.csv"
    write_path_csv(Path.from_points([[0, 0, 10.5], [1.25, -0.0000001, 10.5]]), f)
    assert f.read_bytes() == b"x,y,z\n0.000000,0.000000,10.500000\n1.250000,0.000000,10.500000\n"


pts = st.lists(st.tuples(*[st.floats(-1e5, 1e5)] * 3), min_size=2, max_size=30)


@settings(max_examples=50, deadline=None)
@given(pts, st.booleans())
def test_round_trip_and_determinism(points, with_kind):
    points = np.array(points)
    kinds = np.arange(len(points) - 1) % 3
    path = Path(points, kinds)
    a, b = io.StringIO(), io.StringIO()
    write_path_csv(path, a, with_kind=with_kind)
    write_path_csv(Path(points.copy(), kinds.copy()), b, with_kind=with_kind)
    assert a.getvalue() == b.getvalue()
    back = read_path_csv(io.StringIO(a.getvalue()))
    assert np.allclose(back.points, points, atol=5.1e-7, rtol=0)
    expected_kinds = kinds if with_kind else np.zeros(len(kinds))
    assert np.array_equal(back.kinds, expected_kinds)


def test_kind_column_names(tmp_path):
    f = tmp_path / "k.csv"
    path = Path(np.repeat(np.arange(3.0)[:, None], 3, axis=1), [SegmentKind.DETOUR, SegmentKind.TRANSITION])
    write_path_csv(path, f, with_kind=True)
    assert f.read_text().splitlines() == [
        "x,y,z,kind", "0.000000,0.000000,0.000000,detour",
        "1.000000,1.000000,1.000000,transition", "2.000000,2.000000,2.000000,",
    ]
    assert list(read_path_csv(f).kinds) == [2, 1]


def test_header_whitespace_blank_lines_and_bom(tmp_path):
    f = tmp_path / "w.csv"
    f.write_text("\ufeff X , y , Z \n1,2,3\n\n4,5,6\n", encoding="utf-8")
    assert read_path_csv(f).points.tolist() == [[1, 2, 3], [4, 5, 6]]


@pytest.mark.parametrize(
    "text, match",
    [
        ("", "empty file"),
        ("\n\n", "empty file"),
        ("a,b,c\n1,2,3\n4,5,6\n", "bad header"),
        ("x,y\n1,2\n3,4\n", "bad header"),
        ("x,y,z\n1,2,3\n", "at least 2"),
        ("x,y,z\n", "at least 2"),
        ("x,y,z\n1,2,3\n4,five,6\n", r"line 3: y is not a number: 'five'"),
        ("x,y,z\n1,2,3\n4,5,nan\n", "line 3: z is not finite"),
        ("x,y,z\n1,2,3\n4,5\n", "line 3: expected 3 fields, got 2"),
        ("x,y,z,kind\n1,2,3,hover\n4,5,6,\n", "unknown kind 'hover'"),
    ],
)
def test_errors_are_one_line(tmp_path, text, match):
    f = tmp_path / "bad.csv"
    f.write_text(text)
    with pytest.raises(PathFileError, match=match) as err:
        read_path_csv(f)
    assert "\n" not in str(err.value) and str(f) in str(err.value)


def test_missing_file_and_directory(tmp_path):
    with pytest.raises(PathFileError, match="no such file"):
        read_path_csv(tmp_path / "nope.csv")
    with pytest.raises(PathFileError, match="directory"):
        read_path_csv(tmp_path)
    with pytest.raises(PathFileError, match="cannot write"):
        write_path_csv(Path.from_points([[0, 0, 0], [1, 1, 1]]), tmp_path / "no" / "dir.csv")
