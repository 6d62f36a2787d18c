"""The picture of ``eaoa fly --log``: speed and power over time, predicted and measured."""

from __future__ import annotations

import numpy as np

from eaoa.flight.fly import FlightReport, Measured
from eaoa.flight.logs import FlightLog

__all__ = ["plot_flight"]


def _smooth(t: np.ndarray, y: np.ndarray, window_s: float) -> np.ndarray:
    if len(t) < 3:
        return y
    dt = float(np.median(np.diff(t)))
    n = max(round(window_s / dt), 1)
    if n <= 1:
        return y
    k = np.ones(n) / n
    return np.convolve(y, k, mode="same")


def plot_flight(path: str, report: FlightReport, log: FlightLog | None = None,
                measured: Measured | None = None, title: str = "") -> None:
    """Write a PNG (or any matplotlib format, by the name's ending) of horizontal speed [m/s]
    and battery power [W] against time since lift-off [s]; measured curves when `log` is given."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    s = report.trajectory.samples(0.2)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(10, 6), sharex=True, constrained_layout=True)
    ax1.plot(s["t"], s["speed"] * 0 + _horizontal(report, s), label="predicted", color="tab:blue")
    ax2.plot(s["t"], s["power"], label="predicted", color="tab:blue")
    if log is not None and measured is not None:
        t0 = measured.t0
        tp, sp = log.speed()
        ax1.plot(tp - t0, _smooth(tp, sp, 1.0), label="measured", color="tab:orange", lw=0.9)
        ax2.plot(log.t_power - t0, log.power, label="measured", color="tab:orange", lw=0.9)
        ax1.set_xlim(-5, max(float(s["t"][-1]), measured.phases["flight"][0]) + 5)
    ax1.set_ylabel("horizontal speed [m/s]")
    ax2.set_ylabel("battery power [W]")
    ax2.set_xlabel("time since lift-off [s]")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right")
    ax1.set_title(title or f"{report.vehicle.name}: predicted {report.time_s:.0f} s, "
                  f"{report.energy_kj:.1f} kJ")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _horizontal(report: FlightReport, s: dict) -> np.ndarray:
    """Horizontal part of the along-track speed of the samples."""
    pts = report.trajectory.route.points
    d = np.diff(pts, axis=0)
    L = np.linalg.norm(d, axis=1)
    fh = np.hypot(d[:, 0], d[:, 1]) / L
    return s["speed"] * fh[s["leg"].astype(int)]
