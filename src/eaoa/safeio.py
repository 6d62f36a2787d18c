"""Guards against hostile input files (SPEC §14 "the input is sane"; docs/hostile-input.md).

Every reader of a user's file goes through these before it trusts the file:

- `sniff` names what a file's first bytes say it is (PNG, ZIP/KMZ, TIFF, LAS, ULog, …), so a
  file that is not what its suffix says is refused as "a ZIP archive, not a KML file";
- `yaml_compose_checked` refuses YAML whose aliases expand the document exponentially ("billion
  laughs") before anything is built from it;
- `read_zip_member` reads one member of a ZIP (a KMZ) only after the central directory's
  uncompressed sizes are within `ZIP_LIMIT_BYTES`, and stops reading at the limit whatever the
  directory claims (a zip bomb);
- `first_non_finite` finds the first NaN or infinity of a table, for a one-line message.

Each refusal is an `eaoa.errors.UserInputError` with one line (exit code 2 in the CLI).
"""

from __future__ import annotations

import os
import zipfile
from pathlib import Path

import numpy as np

from eaoa.errors import UserInputError

__all__ = [
    "WPL_FIELDS",
    "YAML_MAX_NODES",
    "ZIP_LIMIT_BYTES",
    "first_non_finite",
    "not_text",
    "read_zip_member",
    "sniff",
    "yaml_compose_checked",
]

#: The most a ZIP (KMZ) may expand to, all members together [bytes].
ZIP_LIMIT_BYTES = 64 * 1024 * 1024

#: The most nodes a YAML document may hold once its aliases are expanded.
YAML_MAX_NODES = 1_000_000

#: The 12 fields of a QGC WPL 110 row, by their name in messages.
WPL_FIELDS = ("index", "current", "frame", "command", "p1", "p2", "p3", "p4", "lat", "lon", "alt",
              "autocontinue")

#: First bytes of the binary formats users hand us by mistake (or on purpose).
_MAGIC: tuple[tuple[bytes, str], ...] = (
    (b"\x89PNG\r\n\x1a\n", "a PNG image"),
    (b"\xff\xd8\xff", "a JPEG image"),
    (b"GIF8", "a GIF image"),
    (b"PK\x03\x04", "a ZIP archive (KMZ, DOCX, ...)"),
    (b"PK\x05\x06", "an empty ZIP archive"),
    (b"\x1f\x8b", "a gzip file"),
    (b"BZh", "a bzip2 file"),
    (b"\xfd7zXZ\x00", "an xz file"),
    (b"7z\xbc\xaf\x27\x1c", "a 7-Zip archive"),
    (b"%PDF", "a PDF document"),
    (b"II*\x00", "a TIFF image"),
    (b"MM\x00*", "a TIFF image"),
    (b"II+\x00", "a BigTIFF image"),
    (b"LASF", "a LAS/LAZ point cloud"),
    (b"ULog\x01\x12\x35", "a PX4 ULog"),
    (b"MATLAB 5.0 MAT-file", "a MATLAB .mat file"),
    (b"\x89HDF\r\n\x1a\n", "an HDF5 file (MATLAB v7.3?)"),
    (b"\x93NUMPY", "a NumPy .npy array"),
    (b"\xa3\x95", "an ArduPilot DataFlash log"),
    (b"\x7fELF", "an executable (ELF)"),
    (b"MZ", "a Windows executable"),
    (b"SQLite format 3\x00", "an SQLite database"),
    (b"solid ", "an ASCII STL mesh"),
)


def sniff(path: str | os.PathLike, head: bytes | None = None) -> str | None:
    """What the first bytes of ``path`` say the file is ("a PNG image"), None when no known
    binary signature matches (text, or an unknown binary)."""
    if head is None:
        try:
            with open(path, "rb") as fh:
                head = fh.read(32)
        except OSError:
            return None
    for magic, name in _MAGIC:
        if head.startswith(magic):
            return name
    if b"\x00\x00\x00" in head[:8] and b"OSMHeader" in head[:32]:
        return "an OpenStreetMap PBF extract"
    return None


def not_text(path: str | os.PathLike, expected: str) -> str:
    """The problem of a binary file where ``expected`` (a text format) was due."""
    what = sniff(path)
    return f"is {what}, not {expected}" if what else "not a text file"


# --------------------------------------------------------------------------- YAML


def yaml_compose_checked(text: str, loader_cls, where: str):
    """The YAML document of ``text`` built by ``loader_cls`` once its composed node graph,
    aliases expanded, holds at most `YAML_MAX_NODES` nodes ("billion laughs" refused)."""
    loader = loader_cls(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        total = _expanded_size(node)
        if total > YAML_MAX_NODES:
            raise UserInputError(
                f"{where}: YAML aliases expand to more than {YAML_MAX_NODES:,} nodes "
                f"({total:.3g}); refused (an alias bomb, or repeat the content without aliases)")
        return loader.construct_document(node)
    finally:
        loader.dispose()


def _expanded_size(root) -> int:
    """Nodes of the graph under ``root`` counted as a tree (every alias by its full subtree);
    each distinct node is sized once (memoised), so the count itself costs no expansion."""
    import yaml

    size: dict[int, int] = {}
    stack = [(root, False)]
    while stack:
        node, ready = stack.pop()
        key = id(node)
        if key in size and not ready:
            continue
        if isinstance(node, yaml.ScalarNode):
            size[key] = 1
            continue
        kids = ([c for pair in node.value for c in pair] if isinstance(node, yaml.MappingNode)
                else list(node.value))
        if ready:
            size[key] = 1 + sum(size.get(id(c), 0) for c in kids)
            continue
        size[key] = 0  # in progress: a recursive alias counts nothing more
        stack.append((node, True))
        stack.extend((c, False) for c in kids if id(c) not in size)
    return size[id(root)]


# --------------------------------------------------------------------------- ZIP (KMZ)


def read_zip_member(path: Path, suffix: str, *, limit: int = ZIP_LIMIT_BYTES) -> tuple[str, bytes]:
    """(name, bytes) of the first member of the ZIP at ``path`` whose name ends with ``suffix``
    (``doc.kml`` first when there is one); refused when the archive is damaged or its
    uncompressed members exceed ``limit`` bytes (by the directory, or by what inflating them
    gives)."""
    try:
        zf = zipfile.ZipFile(path)
    except (zipfile.BadZipFile, OSError, ValueError) as e:
        raise UserInputError(f"{path}: not a readable ZIP/KMZ archive ({e})") from None
    with zf:
        infos = zf.infolist()
        declared = sum(i.file_size for i in infos)
        if declared > limit:
            raise UserInputError(
                f"{path}: the archive expands to {declared / 2**20:,.0f} MiB, over the "
                f"{limit / 2**20:.0f} MiB limit (a zip bomb?); refused")
        names = [i for i in infos if i.filename.lower().endswith(suffix) and not i.is_dir()]
        if not names:
            raise UserInputError(f"{path}: the archive holds no {suffix} file")
        names.sort(key=lambda i: (os.path.basename(i.filename).lower() != f"doc{suffix}",
                                  i.filename))
        info = names[0]
        try:
            with zf.open(info) as fh:
                data = fh.read(limit + 1)
        except (zipfile.BadZipFile, OSError, EOFError, ValueError, NotImplementedError) as e:
            raise UserInputError(f"{path}: {info.filename}: damaged in the archive ({e})") from None
        if len(data) > limit:
            raise UserInputError(
                f"{path}: {info.filename} inflates past the {limit / 2**20:.0f} MiB limit "
                "(its directory lies: a zip bomb?); refused")
    return info.filename, data


# --------------------------------------------------------------------------- numbers


def first_non_finite(table: np.ndarray) -> tuple[int, int] | None:
    """(row, column) of the first NaN or infinity in a 2-D float table, None when all finite."""
    bad = ~np.isfinite(np.asarray(table, dtype=float))
    if not bad.any():
        return None
    r, c = np.argwhere(bad)[0]
    return int(r), int(c)
