"""Batch throughput (SPEC §15): `python bench/batch.py [--scenes N] [--methods M ...] [--json]`.

Runs the same generated batch on a warm LocalCluster of 1 and then 2 workers (cluster start-up
not timed: the clusters are started first and the batch is sent by address) and reports the
wall time of each, the scenes per second per worker and the 1 → 2 speed-up (target ≥ 1.8×).
The two result tables must be identical (their digests are compared).
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

from eaoa.batch.config import BatchConfig
from eaoa.batch.engine import local_cluster, results_digest, run_batch

ALL_BUT_EGCPP = ["eaoa", "eaoa-optimal", "basic", "discard", "flyover"]


def _timed(cfg: BatchConfig, workers: int, out: Path) -> tuple[float, str]:
    cluster = local_cluster(workers)
    try:
        t0 = time.perf_counter()
        run = run_batch(cfg, out, scheduler=cluster.scheduler_address, fresh=True)
        return time.perf_counter() - t0, results_digest(run.table)
    finally:
        cluster.close()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=60)
    ap.add_argument("--methods", nargs="*", default=ALL_BUT_EGCPP)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    cfg = BatchConfig(generate={"fields": ["demo", "paper-1", "paper-2"], "n": args.scenes,
                                "seed": 2020}, methods=list(args.methods))
    with tempfile.TemporaryDirectory() as tmp:
        t1, d1 = _timed(cfg, 1, Path(tmp) / "one")
        t2, d2 = _timed(cfg, 2, Path(tmp) / "two")
    doc = {"scenes": args.scenes, "methods": list(args.methods), "workers_1_s": round(t1, 2),
           "workers_2_s": round(t2, 2), "speedup": round(t1 / t2, 2),
           "scenes_per_s_per_worker": round(args.scenes / t1, 3),
           "identical_tables": d1 == d2}
    if args.json:
        print(json.dumps(doc))
    else:
        for k, v in doc.items():
            print(f"{k:>24}: {v}")
        print(f"{'target':>24}: speedup >= 1.8 {'PASS' if doc['speedup'] >= 1.8 else 'FAIL'}")


if __name__ == "__main__":
    main()
