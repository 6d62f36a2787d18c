"""Files written all or nothing: `atomic_write` (one file) and `atomic_write_many` (several,
all or none). What every writer of a user's output uses — missions (`eaoa.export`), pictures and
animations (`eaoa.viz`) — so that a reader sees either the old file or the complete new one, and
an error leaves nothing half-written behind.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Mapping
from pathlib import Path as FsPath

from eaoa.errors import ExportError

__all__ = ["atomic_write", "atomic_write_many"]


def _check_target(target: FsPath) -> FsPath:
    folder = target.parent if str(target.parent) else FsPath(".")
    if not folder.is_dir():
        raise ExportError(f"cannot write '{target}': folder '{folder}' does not exist")
    if target.is_dir():
        raise ExportError(f"cannot write '{target}': it is a folder")
    return folder


def _new_file_mode(target: FsPath) -> int:
    if target.exists():
        return target.stat().st_mode & 0o777
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def _write_temp(target: FsPath, data: bytes) -> str:
    folder = _check_target(target)
    mode = _new_file_mode(target)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, mode)  # mkstemp makes 0600; give the file the mode a plain write would
    except BaseException:
        _unlink(tmp)
        raise
    return tmp


def _unlink(name: str | os.PathLike[str]) -> None:
    try:
        os.unlink(name)
    except FileNotFoundError:
        pass


def atomic_write_many(files: Mapping[str | os.PathLike[str], str | bytes]) -> None:
    """Write several files all or none: every file goes to a temporary file first; only when all
    are written do they replace their targets. Should a replace fail, the targets already placed
    that did not exist before are removed again and the temporary files deleted."""
    targets = [FsPath(os.fspath(t)) for t in files]
    for t in targets:
        _check_target(t)
    temps: list[tuple[str, FsPath]] = []
    try:
        for t, data in zip(targets, files.values(), strict=True):
            blob = data.encode("utf-8") if isinstance(data, str) else bytes(data)
            temps.append((_write_temp(t, blob), t))
    except BaseException:
        for tmp, _ in temps:
            _unlink(tmp)
        raise
    placed: list[FsPath] = []
    existed = {t: t.exists() for t in targets}
    try:
        for tmp, t in temps:
            os.replace(tmp, t)
            placed.append(t)
    except BaseException:
        for tmp, _ in temps:
            _unlink(tmp)
        for t in placed:
            if not existed[t]:
                _unlink(t)
        raise


def atomic_write(out_file: str | os.PathLike[str], text: str | bytes) -> None:
    """Write ``text`` (UTF-8, ``\\n`` line ends; or bytes) to ``out_file`` atomically.

    The bytes go to a temporary file in the same folder, which then replaces ``out_file``
    (`os.replace`): a reader sees either the old file or the complete new one, and nothing is
    left behind on error.
    """
    atomic_write_many({out_file: text})
