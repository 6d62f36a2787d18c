"""What ``eaoa sim --out DIR`` writes (SPEC §19): ``flown.csv`` (t, x, y, z from lift-off to
touch-down every 0.05 s), ``frames/replan-NN.png`` (the depth frame of every replan), and
``top-view.png`` (the flights and the replans over the scenario). Everything is made in a
temporary folder beside DIR first, then moved in: a failure leaves nothing half-written."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import numpy as np

__all__ = ["write_flown_csv", "write_outputs"]


def write_flown_csv(path: Path, samples: np.ndarray) -> None:
    """``t,x,y,z`` [s, m] with a header, one row per sample."""
    with open(path, "w", encoding="utf-8", newline="") as f:
        f.write("t,x,y,z\n")
        np.savetxt(f, np.asarray(samples, dtype=float), fmt="%.3f", delimiter=",")


def write_outputs(run, out: Path) -> list[Path]:
    """Write the run's files into ``out`` (created when missing); the paths written."""
    out = Path(out)
    parent = out.parent if str(out.parent) else Path(".")
    parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".eaoa-sim-", dir=parent))
    try:
        write_flown_csv(tmp / "flown.csv", run.online.samples)
        from eaoa.viz.sim import plot_replan_frames, plot_sim_top_view

        plot_sim_top_view(run, tmp / "top-view.png")
        if run.online.frames:
            (tmp / "frames").mkdir()
            plot_replan_frames(run, tmp / "frames")
        out.mkdir(parents=True, exist_ok=True)
        written = []
        for f in sorted(tmp.rglob("*")):
            if f.is_file():
                dest = out / f.relative_to(tmp)
                dest.parent.mkdir(parents=True, exist_ok=True)
                shutil.move(str(f), dest)
                written.append(dest)
        return written
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
