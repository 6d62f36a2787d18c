"""Path CSV files (SPEC §10): header ``x,y,z``, local metres, one waypoint a row.

`write_path_csv` writes exactly the three columns of the contract with fixed decimals, so the
same path gives byte-identical files (SPEC §8.4). Optionally (``with_kind=True``) a fourth column
``kind`` holds the kind of the segment leaving each row (``sweep``, ``transition``, ``detour``;
empty on the last row); `read_path_csv` reads both forms.
"""

from __future__ import annotations

import csv
import io
import math
import os
from pathlib import Path as FsPath
from typing import IO

import numpy as np

from eaoa.errors import PathFileError
from eaoa.path import Path, SegmentKind

__all__ = ["DECIMALS", "EXTRA_COLUMNS", "read_path_csv", "write_path_csv"]

DECIMALS = 6  #: decimals written for x, y, z [m] (1 µm)
#: Columns a path CSV may hold after x, y, z (``kind`` here; lon, lat, alt from the CSV export).
EXTRA_COLUMNS = ("kind", "lon", "lat", "alt")

_KIND_BY_NAME = {k.name.lower(): int(k) for k in SegmentKind}
_NAME_BY_KIND = {v: k for k, v in _KIND_BY_NAME.items()}


def _fmt(v: float) -> str:
    s = f"{v:.{DECIMALS}f}"
    return s[1:] if s.startswith("-") and float(s) == 0.0 else s  # no "-0.000000"


def write_path_csv(path: Path, file: str | os.PathLike | IO[str], *, with_kind: bool = False) -> None:
    """Write `path` as CSV: header ``x,y,z`` (``x,y,z,kind`` with `with_kind`), ``\\n`` endings.

    Parameters
    ----------
    path : the path [m]
    file : a file name (parent directory must exist) or a text stream
    with_kind : add the ``kind`` column (beyond SPEC §10's three columns)
    """
    buf = io.StringIO()
    buf.write("x,y,z,kind\n" if with_kind else "x,y,z\n")
    kinds = [_NAME_BY_KIND.get(int(k), str(int(k))) for k in path.kinds]
    for i, (x, y, z) in enumerate(np.asarray(path.points, dtype=float)):
        row = f"{_fmt(x)},{_fmt(y)},{_fmt(z)}"
        if with_kind:
            row += "," + (kinds[i] if i < len(kinds) else "")
        buf.write(row + "\n")
    text = buf.getvalue()
    if hasattr(file, "write"):
        file.write(text)  # type: ignore[union-attr]
        return
    target = FsPath(file)
    try:
        with open(target, "w", encoding="utf-8", newline="") as fh:
            fh.write(text)
    except OSError as err:
        raise PathFileError(f"{target}: cannot write ({err.strerror or err})") from err


def _kind_of(value: str, line: int, name: str) -> int:
    v = value.strip().lower()
    if v in _KIND_BY_NAME:
        return _KIND_BY_NAME[v]
    if v.isdigit() and int(v) in _NAME_BY_KIND:
        return int(v)
    valid = ", ".join(_KIND_BY_NAME)
    raise PathFileError(f"{name}: line {line}: unknown kind {value!r} (valid: {valid})")


def read_path_csv(file: str | os.PathLike | IO[str]) -> Path:
    """Read a path CSV into a `Path` [m]: header ``x,y,z`` (SPEC §10), ``x,y,z,kind``, or the
    ``x,y,z,lon,lat,alt`` of `eaoa export --format csv` (any of `EXTRA_COLUMNS` after x,y,z; only
    x, y, z and kind are read).

    Without a ``kind`` column every segment is `SegmentKind.SWEEP`. Blank lines are ignored.

    Raises
    ------
    PathFileError
        Missing or unreadable file, empty file, bad header, a row with the wrong number of
        fields, a non-numeric or non-finite coordinate, an unknown kind, fewer than 2 rows.
    """
    if hasattr(file, "read"):
        name = getattr(file, "name", "<stream>")
        text = file.read()  # type: ignore[union-attr]
    else:
        name = str(file)
        try:
            text = FsPath(file).read_text(encoding="utf-8-sig")
        except FileNotFoundError:
            raise PathFileError(f"{name}: no such file") from None
        except IsADirectoryError:
            raise PathFileError(f"{name}: is a directory, not a CSV file") from None
        except (OSError, UnicodeDecodeError) as err:
            raise PathFileError(f"{name}: cannot read ({err})") from err
    rows = [(i, r) for i, r in enumerate(csv.reader(io.StringIO(text)), start=1) if any(c.strip() for c in r)]
    if not rows:
        raise PathFileError(f"{name}: empty file (expected the header x,y,z)")
    header_line, header = rows[0]
    cols = [c.strip().lower() for c in header]
    if cols[:3] != ["x", "y", "z"] or any(c not in EXTRA_COLUMNS for c in cols[3:]):
        raise PathFileError(
            f"{name}: line {header_line}: bad header {','.join(header)!r} (expected x,y,z, "
            f"optionally followed by {', '.join(EXTRA_COLUMNS)})"
        )
    ncol = len(cols)
    kind_col = cols.index("kind") if "kind" in cols else None
    pts = np.empty((len(rows) - 1, 3))
    kinds: list[int] = []
    for k, (line, r) in enumerate(rows[1:]):
        # the last row of a kind column may leave it out (no segment leaves the last vertex)
        if len(r) != ncol and not (kind_col == ncol - 1 and len(r) == ncol - 1):
            raise PathFileError(f"{name}: line {line}: expected {ncol} fields, got {len(r)}")
        for j in range(3):
            try:
                v = float(r[j])
            except ValueError:
                raise PathFileError(
                    f"{name}: line {line}: {cols[j]} is not a number: {r[j].strip()!r}"
                ) from None
            if not math.isfinite(v):
                raise PathFileError(f"{name}: line {line}: {cols[j]} is not finite: {r[j].strip()!r}")
            pts[k, j] = v
        if kind_col is not None and k < len(rows) - 2:
            kinds.append(_kind_of(r[kind_col] if len(r) > kind_col else "", line, name))
    if len(pts) < 2:
        raise PathFileError(f"{name}: {len(pts)} waypoint row(s); a path needs at least 2")
    if kind_col is None:
        kinds = [int(SegmentKind.SWEEP)] * (len(pts) - 1)
    return Path(pts, np.asarray(kinds, dtype=np.int8))
