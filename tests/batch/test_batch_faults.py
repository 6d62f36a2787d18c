"""Faults lose nothing (SPEC §15): a worker killed mid-run, the whole run killed and resumed, a
torn last line in progress.jsonl, a full disk, two runs on one folder. Each ends with the table
of a clean run (`results_digest`), or is refused with one line; small scenes, 1–2 workers on
the loopback interface."""

from __future__ import annotations

import errno
import functools
import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
import yaml

from eaoa import batch as B
from eaoa.batch import engine
from eaoa.batch.engine import LOCK, PROGRESS
from eaoa.cli.main import main
from eaoa.errors import UserInputError

N_SCENES, METHODS = 3, ["basic", "eaoa"]


def _config(tmp: Path) -> Path:
    path = tmp / "cfg.yaml"
    path.write_text(yaml.safe_dump({"name": "faults", "methods": METHODS,
                                    "generate": {"fields": ["demo"], "n": N_SCENES, "seed": 5}}))
    return path


@pytest.fixture(scope="module")
def clean(tmp_path_factory):
    """The digest of a run without faults, and its config."""
    tmp = tmp_path_factory.mktemp("clean")
    report = B.run(_config(tmp), tmp / "out", workers=1)
    return _config(tmp), report.summary["results_digest"], tmp / "out"


def _rows(out: Path) -> list[dict]:
    """The whole rows of the progress file (a torn one skipped)."""
    rows = []
    for line in (out / PROGRESS).read_bytes().splitlines():
        try:
            rows.append(json.loads(line))
        except ValueError:
            pass
    return rows


# --------------------------------------------------------------------------- a worker killed


def dies_once(marker: str, work, *args):
    """``work(*args)``, but the first call to claim ``marker`` kills its own worker process."""
    try:
        os.rename(marker, marker + ".claimed")
    except FileNotFoundError:
        return work(*args)
    os.kill(os.getpid(), signal.SIGKILL)


@pytest.mark.parametrize(("killed", "allowed_failures"),
                         [("run_task", 3), ("run_task", 0), ("scene_document", 0)])
def test_a_worker_killed_mid_run_loses_nothing(clean, tmp_path, monkeypatch, killed,
                                               allowed_failures):
    """The work of a killed worker is done again elsewhere: the same table as a clean run, no
    error row. With Dask's own retries off (allowed-failures 0), the run retries it itself — a
    task, or a scene's document that its tasks wait for (their dependency failed with it)."""
    import dask

    cfg, digest, _ = clean
    marker = tmp_path / "kill-me"
    marker.touch()
    monkeypatch.setattr(engine, killed, functools.partial(dies_once, str(marker),
                                                          getattr(engine, killed)))
    with dask.config.set({"distributed.scheduler.allowed-failures": allowed_failures}):
        report = B.run(cfg, tmp_path / "out", workers=2)
    assert (tmp_path / "kill-me.claimed").exists()  # a worker really died
    assert all(r["error"] == "" for r in report.run.table.to_pylist())
    assert report.summary["results_digest"] == digest


def test_a_small_window_of_tasks_in_flight_gives_the_clean_table(clean, tmp_path, monkeypatch):
    """The run submits `IN_FLIGHT` tasks at a time and the next as each ends (a client that
    falls behind never holds every future at once): with a window of 2 the table is the clean
    run's, and no more than 2 tasks were ever waiting for their row."""
    from distributed import Client

    cfg, digest, _ = clean
    monkeypatch.setattr(engine, "IN_FLIGHT", 2)
    submitted, rows, most = [0], [0], [0]
    real_submit = Client.submit

    def counting(self, fn, *args, **kwargs):
        if fn is engine.run_task:
            submitted[0] += 1
            most[0] = max(most[0], submitted[0] - rows[0])
        return real_submit(self, fn, *args, **kwargs)

    def seen(done, total):
        rows[0] = done

    monkeypatch.setattr(Client, "submit", counting)
    run = engine.run_batch(B.load_config(cfg), tmp_path / "out", workers=2, progress=seen)
    assert submitted[0] == N_SCENES * len(METHODS)
    assert most[0] <= 2 + 1  # the next is submitted just before its predecessor's row is told
    assert engine.results_digest(run.table) == digest


# --------------------------------------------------------------------------- the run killed


def test_the_whole_run_killed_and_resumed_gives_the_clean_table(clean, tmp_path):
    cfg, digest, _ = clean
    out = tmp_path / "out"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(Path(engine.__file__).parents[2]), os.environ.get("PYTHONPATH", "")])}
    proc = subprocess.Popen(
        [sys.executable, "-c", "from eaoa.cli.main import main; main()", "batch", str(cfg),
         "--out", str(out), "--workers", "1", "--quiet"],
        env=env, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and proc.poll() is None:
            if (out / PROGRESS).exists() and len(_rows(out)) >= 1:
                break
            time.sleep(0.05)
        assert proc.poll() is None, proc.stderr.read().decode()
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the run and its workers, at once
        proc.wait()
    kept = len(_rows(out))
    assert 1 <= kept < N_SCENES * len(METHODS)
    again = B.run(cfg, out, workers=1)  # the lock of the killed run does not hold
    assert again.run.ran == N_SCENES * len(METHODS) - kept
    assert again.summary["results_digest"] == digest


def test_a_torn_last_line_is_run_again(clean, tmp_path):
    cfg, digest, _ = clean
    out = tmp_path / "out"
    B.run(cfg, out, workers=1)
    lines = (out / PROGRESS).read_bytes().splitlines(keepends=True)
    # cut in the middle of the last row, even of a byte sequence: the row is redone, not lost
    (out / PROGRESS).write_bytes(b"".join(lines[:-1]) + lines[-1][:37] + b"\xe2\x80")
    (out / "results.parquet").unlink()
    again = B.run(cfg, out, workers=1)
    assert again.run.ran == 1
    assert again.summary["results_digest"] == digest
    assert len(_rows(out)) == len(lines)  # the torn line skipped: every row on its own line


# --------------------------------------------------------------------------- a full disk


class FullDisk:
    """A binary file whose disk fills after ``room`` bytes: the write that passes it writes
    what fits, then raises ENOSPC (as write(2) does)."""

    def __init__(self, fh, room: int):
        self.fh, self.room = fh, room

    def write(self, data: bytes) -> int:
        if len(data) > self.room:
            self.fh.write(data[: self.room])
            self.fh.flush()
            self.room = 0
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        self.room -= len(data)
        return self.fh.write(data)

    def __getattr__(self, name):
        return getattr(self.fh, name)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.fh.close()


def test_a_full_disk_is_one_line_and_what_was_written_stays_readable(clean, tmp_path,
                                                                      monkeypatch, capsys):
    cfg, digest, clean_out = clean
    out = tmp_path / "out"
    longest = max(map(len, (clean_out / PROGRESS).read_bytes().splitlines(keepends=True)))
    real = engine._open_progress  # the disk fills in the second or third row
    monkeypatch.setattr(engine, "_open_progress", lambda path: FullDisk(real(path), 3 * longest // 2))
    with pytest.raises(SystemExit) as ex:
        main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--quiet"])
    err = capsys.readouterr().err
    assert ex.value.code == 2, err
    assert len(err.strip().splitlines()) == 1, err
    assert "No space left on device" in err and PROGRESS in err, err
    assert "Traceback" not in err and "internal error" not in err
    kept = _rows(out)  # what was written reads back, the torn row aside
    assert 1 <= len(kept) < N_SCENES * len(METHODS)
    assert not (out / "results.parquet").exists()
    assert not list(out.glob("*.tmp"))
    monkeypatch.undo()
    again = B.run(cfg, out, workers=1)  # space freed: the run resumes
    assert again.run.ran == N_SCENES * len(METHODS) - len(kept)
    assert again.summary["results_digest"] == digest


def test_a_full_disk_while_writing_the_table_keeps_no_half_file(clean, tmp_path, monkeypatch):
    cfg, digest, _ = clean
    out = tmp_path / "out"

    def full(table, where, *a, **k):
        Path(where).write_bytes(b"PAR1 half")
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(engine.pq, "write_table", full)
    with pytest.raises(UserInputError, match="No space left on device"):
        B.run(cfg, out, workers=1)
    assert not (out / "results.parquet").exists() and not list(out.glob("*.tmp"))
    monkeypatch.undo()
    assert B.run(cfg, out, workers=1).run.ran == 0  # every row was kept
    assert B.summary_of(out).summary["results_digest"] == digest


# --------------------------------------------------------------------------- two runs, one DIR


def test_a_second_run_on_a_held_folder_is_refused_with_one_line(clean, tmp_path, capsys):
    cfg, digest, _ = clean
    out = tmp_path / "out"
    started, go = threading.Event(), threading.Event()
    result: dict = {}

    def first_progress(done, total):
        started.set()
        go.wait(60)

    def first():
        try:
            result["report"] = B.run(cfg, out, workers=1, progress=first_progress)
        except BaseException as e:  # pragma: no cover - reported below
            result["error"] = e

    t = threading.Thread(target=first)
    t.start()
    try:
        assert started.wait(120)
        with pytest.raises(SystemExit) as ex:
            main(["batch", str(cfg), "--out", str(out), "--workers", "1", "--quiet"])
        err = capsys.readouterr().err
        assert ex.value.code == 2
        assert len(err.strip().splitlines()) == 1 and "another eaoa batch" in err, err
        assert str(os.getpid()) in err  # who holds it
        assert (out / LOCK).exists()
    finally:
        go.set()
        t.join(300)
    assert "error" not in result, result.get("error")
    assert result["report"].summary["results_digest"] == digest
    assert B.run(cfg, out, workers=1).run.ran == 0  # the lock is free once the run ended
