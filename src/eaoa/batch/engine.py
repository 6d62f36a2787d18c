"""Run a batch on Dask and keep its results (SPEC §15).

Each (scene, method) is one Dask task (`eaoa.batch.tasks.run_task`). By default the command
starts a `distributed.LocalCluster` on this machine — worker processes of one thread each,
listening on the loopback interface only, no dashboard (`local_cluster`) — and stops it at the end; with
``scheduler`` it connects to a running cluster instead.

Results are kept as they arrive in ``DIR/progress.jsonl`` (one row a line, flushed), so a run
that was stopped resumes where it was: tasks whose key is there already are not run again.
At the end ``DIR/results.parquet`` holds one row per task IN TASK ORDER (the order of the
config, never the order of completion), so the table does not depend on how many workers ran
it; only the ``seconds`` column (run time) differs between two runs. ``results_digest`` in the
summary is the SHA-256 of the table without that column. Failing tasks (an error, or a plan
that breaks SPEC §8) are written to ``DIR/failures/`` as scenario files that reproduce them;
a task that passes on a later run (its rows dropped from the progress file) removes its own.

Faults lose nothing (SPEC §15): a task whose worker process dies is run again (by Dask, then by
the run itself, `WORKER_RETRIES` times, before its row says so); a run killed at any moment
resumes from ``progress.jsonl``, whose torn last line is skipped; a write the disk refuses
(full, quota, read-only) ends the run with one line (`StorageError`), the rows already kept
readable and nothing half-written left as a result file; ``DIR/batch.lock`` (an advisory
``flock``, freed by the system when its holder dies) refuses a second run on the same folder.
"""

from __future__ import annotations

import hashlib
import io
import itertools
import json
import logging
import os
import time
from collections import Counter
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq
import yaml

from eaoa.batch.config import BatchConfig
from eaoa.batch.tasks import (
    COLUMNS,
    Task,
    build_tasks,
    file_stem,
    run_task,
    scene_document,
    standalone,
)
from eaoa.errors import StorageError, UserInputError

__all__ = ["BatchRun", "local_cluster", "read_results", "results_digest", "run_batch", "table_of"]

log = logging.getLogger(__name__)

PROGRESS = "progress.jsonl"
RESULTS = "results.parquet"
FAILURES = "failures"
LOCK = "batch.lock"

#: Times a task whose worker died is submitted again by the run, after Dask's own retries
#: (``distributed.scheduler.allowed-failures``), before its row records the deaths.
WORKER_RETRIES = 2


@dataclass(frozen=True, eq=False)
class BatchRun:
    """What a batch run produced."""

    out_dir: Path
    table: pa.Table  #: one row per task, in task order
    ran: int  #: tasks run now (the others were found done in progress.jsonl)
    failures: tuple[Path, ...]  #: the scenario files written for failing tasks


def table_of(rows: list[dict[str, Any]]) -> pa.Table:
    """The result table of ``rows`` with the fixed schema of `COLUMNS`."""
    schema = pa.schema([(name, getattr(pa, kind)()) for name, kind in COLUMNS.items()])
    return pa.Table.from_pylist([{c: r.get(c) for c in COLUMNS} for r in rows], schema=schema)


def results_digest(table: pa.Table) -> str:
    """SHA-256 of the table without its ``seconds`` column (equal for equal results)."""
    stable = table.drop_columns([c for c in ("seconds",) if c in table.column_names])
    buf = io.BytesIO()
    pq.write_table(stable, buf)
    return hashlib.sha256(buf.getvalue()).hexdigest()


def read_results(out_dir: str | os.PathLike) -> pa.Table:
    """The result table of a finished batch."""
    path = Path(out_dir) / RESULTS
    if not path.is_file():
        raise UserInputError(f"{out_dir}: no {RESULTS} here (run `eaoa batch CONFIG --out DIR` first)")
    return pq.read_table(path)


def _done(out_dir: Path) -> dict[str, dict[str, Any]]:
    """Rows already kept, by task key (a torn last line is ignored)."""
    path = out_dir / PROGRESS
    out: dict[str, dict[str, Any]] = {}
    if not path.exists():
        return out
    for line in path.read_bytes().splitlines():
        try:
            item = json.loads(line.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError):  # torn by a kill or a full disk
            continue
        if isinstance(item, dict) and "key" in item and "row" in item:
            out[item["key"]] = item["row"]
    return out


def _failure_path(out_dir: Path, task: Task) -> Path:
    return out_dir / FAILURES / f"{file_stem(task.scenario)}--{task.method}.yaml"


def _write_failure(out_dir: Path, task: Task, row: dict[str, Any]) -> Path:
    path = _failure_path(out_dir, task)
    path.parent.mkdir(parents=True, exist_ok=True)
    doc = standalone(task.scene.document(), task.scene.doc_path)
    extra = dict(doc.get("extra") or {})
    extra["batch"] = {"method": task.method, "error": row.get("error") or "",
                      "check_problems": row.get("check_problems") or "",
                      "seed": task.scene.seed, **dict(task.options)}
    doc = {**doc, "extra": extra}
    head = (f"# Reproduce: eaoa plan {path.name} --method {task.method}\n"
            f"# {row.get('error') or row.get('check_problems')}\n")
    text = head + yaml.safe_dump(doc, sort_keys=False, allow_unicode=True)
    atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))
    return path


def atomic_write(path: Path, write: Callable[[Path], Any], *, kept: str = "") -> None:
    """``write(tmp)`` then rename ``tmp`` to ``path``: ``path`` is whole or as it was. A write
    the disk refuses removes ``tmp`` and raises `StorageError` (``kept``: what stays)."""
    tmp = path.with_name(path.name + ".tmp")
    try:
        write(tmp)
        os.replace(tmp, path)
    except OSError as err:
        tmp.unlink(missing_ok=True)
        raise StorageError(f"{path}: cannot write it ({err.strerror or err})"
                           + (f"; {kept}" if kept else "")) from None


def _open_progress(path: Path):
    """``progress.jsonl`` open to append (binary), on a new line after a torn last row."""
    fh = path.open("a+b")
    if fh.tell() > 0:
        fh.seek(fh.tell() - 1)
        if fh.read(1) != b"\n":
            fh.write(b"\n")
            fh.flush()
    return fh


@contextmanager
def folder_lock(out: Path) -> Iterator[None]:
    """Hold ``out/batch.lock`` (``flock``, exclusive, not waiting) for the run: a second run
    on the same folder is refused with one line naming the holder. The system frees the lock
    when the process ends, killed or not, so a stale file never blocks a resume."""
    try:
        import fcntl
    except ImportError:  # no flock (Windows): no lock
        yield
        return
    path = out / LOCK
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            holder = os.pread(fd, 200, 0).decode("utf-8", "replace").strip() or "unknown"
            raise UserInputError(
                f"--out: {out} is held by another eaoa batch ({holder}); wait for it to end "
                f"or give another --out") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"pid {os.getpid()}, since {time.strftime('%Y-%m-%d %H:%M:%S')}\n"
                  .encode(), 0)
        yield
    finally:
        os.close(fd)  # frees the flock


def _client(scheduler: str | None, workers: int | None):
    """A Dask client: to ``scheduler`` when given, else on a new loopback LocalCluster."""
    from distributed import Client

    if scheduler:
        try:
            return Client(scheduler, timeout="10s"), None
        except OSError as err:
            raise UserInputError(f"--scheduler: cannot reach {scheduler}: {err}") from None
    cluster = local_cluster(workers or os.cpu_count() or 1)
    return Client(cluster), cluster


def local_cluster(workers: int):
    """A LocalCluster of ``workers`` one-thread processes, every port on 127.0.0.1 (the
    scheduler's HTTP endpoints on a free port, no dashboard).

    The workers log only what is critical: a task's failure reaches the table as its row, a lost
    worker as a retried task; what they log above that is noise to the user, such as a heartbeat
    to the scheduler that is closing at the end of a run (an ERROR with two tracebacks)."""
    from distributed import LocalCluster

    return LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
        dashboard_address="127.0.0.1:0", worker_dashboard_address=None,
        silence_logs=logging.CRITICAL, scheduler_kwargs={"dashboard": False},
    )


def run_batch(
    cfg: BatchConfig,
    out_dir: str | os.PathLike,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    fresh: bool = False,
    progress: Callable[[int, int], None] | None = None,
) -> BatchRun:
    """Run every task of ``cfg`` not yet done in ``out_dir`` and write the result table.

    ``workers``: processes of the LocalCluster (default: the machine's cores); ``scheduler``:
    the address of a running Dask scheduler instead; ``fresh``: forget earlier progress;
    ``progress(done, total)`` is called as tasks finish.
    """
    if workers is not None and workers < 1:
        raise UserInputError(f"--workers: must be at least 1, got {workers}")
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise UserInputError(f"--out: {out} exists and is not a folder")
    tasks = build_tasks(cfg)
    out.mkdir(parents=True, exist_ok=True)
    with folder_lock(out):
        return _run_locked(tasks, out, workers, scheduler, fresh, progress)


def _run_locked(tasks: list[Task], out: Path, workers, scheduler, fresh, progress) -> BatchRun:
    if fresh:
        for stale in (out / PROGRESS, out / RESULTS):
            stale.unlink(missing_ok=True)
    done = _done(out)
    todo = [t for t in tasks if t.key not in done]
    total = len(tasks)
    if progress is not None:
        progress(total - len(todo), total)
    if todo:
        _run(todo, out, done, workers, scheduler, progress, total)
    rows = [done[t.key] for t in tasks]
    table = table_of(rows)
    atomic_write(out / RESULTS, lambda tmp: pq.write_table(table, tmp),
                 kept=f"every row is kept in {out / PROGRESS}: free space and run again")
    failing = {t.key for t in tasks
               if done[t.key].get("error") or done[t.key].get("check_ok") is False}
    failures = tuple(_write_failure(out, t, done[t.key]) for t in tasks if t.key in failing)
    for t in tasks:  # a task that failed on an earlier run and now passes leaves no file
        if t.key not in failing:
            _failure_path(out, t).unlink(missing_ok=True)
    return BatchRun(out, table, len(todo), failures)


def _run(todo: list[Task], out: Path, done: dict, workers, scheduler, progress, total) -> None:
    with _forked_workers():
        _run_on(todo, out, done, workers, scheduler, progress, total)


@contextmanager
def _forked_workers() -> Iterator[None]:
    """The LocalCluster's worker processes forked from a server that has imported eaoa's tasks
    once (multiprocessing's ``forkserver``, where the platform has it), instead of fresh
    interpreters that each import numpy, scipy, shapely and eaoa again — seconds per worker,
    and again for every worker that replaces one that died."""
    import multiprocessing

    if "forkserver" not in multiprocessing.get_all_start_methods():
        yield
        return
    import dask
    from distributed.utils import get_mp_context

    with dask.config.set({"distributed.worker.multiprocessing-method": "forkserver"}):
        get_mp_context().set_forkserver_preload(["distributed", "eaoa.batch.tasks"])
        yield


#: Tasks submitted to the scheduler at a time: the run keeps this many in flight and submits
#: the next as each ends, so a client that falls behind (a loaded machine) never holds tens of
#: thousands of futures and their scene documents at once.
IN_FLIGHT = 256


def _run_on(todo: list[Task], out: Path, done: dict, workers, scheduler, progress,
            total) -> None:
    from distributed import KilledWorker, as_completed

    client, cluster = _client(scheduler, workers)
    by_key: dict[str, Task] = {}
    finished = total - len(todo)
    try:
        # each scene's document once (generation runs phase 1), on the workers; its tasks wait;
        # a scene's document is let go when the last of its tasks has its row
        docs: dict[str, Any] = {}
        left = Counter(t.scene.name for t in todo)
        waiting = iter(todo)

        def submit(task: Task, key: str, *, scene_key: str | None = None):
            if task.scene.name not in docs or scene_key is not None:
                docs[task.scene.name] = client.submit(
                    scene_document, task.scene, key=f"eaoa-scene-{scene_key or task.key}")
            by_key[key] = task
            return client.submit(run_task, task, docs[task.scene.name], key=key)

        def next_ones(n: int) -> list:
            return [submit(t, f"eaoa-task-{t.key}") for t in itertools.islice(waiting, n)]

        queue = as_completed(next_ones(IN_FLIGHT))
        tries = {t.key: 0 for t in todo}
        path = out / PROGRESS
        try:
            fh = _open_progress(path)
        except OSError as err:
            raise StorageError(f"{path}: cannot write it ({err.strerror or err})") from None
        with fh:
            for fut in queue:
                task = by_key.pop(fut.key)
                try:
                    row = fut.result()
                except KilledWorker as err:  # its worker died (Dask gave up): again, elsewhere
                    if tries[task.key] < WORKER_RETRIES:
                        tries[task.key] += 1
                        retry = f"{task.key}-retry{tries[task.key]}"
                        # the scene's document may have died with a worker (its tasks fail
                        # with it): that too is made again, once for all the scene's tasks
                        again = retry if docs[task.scene.name].status == "error" else None
                        queue.add(submit(task, f"eaoa-task-{retry}", scene_key=again))
                        continue
                    row = _lost(task, f"its worker died {tries[task.key] + 1} time(s) running it "
                                f"(out of memory, or a crash in a library?): {err}")
                except Exception as err:  # a worker lost: the row says so
                    row = _lost(task, f"task failed on its worker: {type(err).__name__}: {err}")
                line = (json.dumps({"key": task.key, "row": row}, sort_keys=True) + "\n").encode()
                try:
                    fh.write(line)
                    fh.flush()
                except OSError as err:
                    raise StorageError(
                        f"{path}: cannot write it ({err.strerror or err}) after {finished} of "
                        f"{total} results; those are kept in it, free space and run again to "
                        "resume") from None
                done[task.key] = row
                finished += 1
                left[task.scene.name] -= 1
                if not left[task.scene.name]:
                    docs.pop(task.scene.name, None)
                for new in next_ones(1):
                    queue.add(new)
                if progress is not None:
                    progress(finished, total)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _lost(task: Task, why: str) -> dict[str, Any]:
    row: dict[str, Any] = {c: None for c in COLUMNS}
    row.update(scenario=task.scenario, method=task.method, seed=task.scene.seed,
               params=task.scene.params, error=why)
    return row
