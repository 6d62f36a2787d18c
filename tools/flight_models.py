"""Calibrate the built-in vehicle profiles on the real flights in ../shared/data/flights and
write the tables of docs/flight-model.md: per flight, measured vs predicted time and energy of
every energy model (linear, zeng, difranco, flight), fit residuals and held-out errors.

    python tools/flight_models.py [--shared DIR] [--write-profiles] [--folds K]
                                  [--grouped M100.json] [--out FILE.md]

Without --write-profiles the shipped profiles are only evaluated. --grouped takes the output of
``eaoa calibrate … --vehicle m100 --cv group --json`` and adds, per M100 flight, its held-out
errors with its whole speed, payload and altitude held out (instead of recomputing them). The flight window of each
data set follows its README: the Iris+ *mission* (first → last NAV_WAYPOINT reached, from the
CMD events), the M100 *flight* (samples above 250 W). The older models have one speed: the
Iris+ missions are charged at the length-weighted mean of their commanded leg speeds, the M100
flights at their set speed; turns at the paper's ω = 30 deg/s.
"""

from __future__ import annotations

import argparse
import csv
import os
import sys
from pathlib import Path as FsPath

import numpy as np

ROOT = FsPath(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from eaoa.energy import get_model  # noqa: E402
from eaoa.flight.calibrate import cross_validate, fit, load_case, residuals, summary  # noqa: E402
from eaoa.flight.trajectory import build_route  # noqa: E402
from eaoa.flight.vehicle import dump_vehicle, load_vehicle  # noqa: E402
from eaoa.metrics import completion_time, turn_angles  # noqa: E402
from eaoa.path import Path  # noqa: E402

OMEGA = 30.0  #: rotation rate of the older models [deg/s]


def shared_dir(arg: str | None) -> FsPath:
    if arg:
        return FsPath(arg)
    if os.environ.get("EAOA_SHARED"):
        return FsPath(os.environ["EAOA_SHARED"]) / "data" / "flights"
    return ROOT / ".." / "shared" / "data" / "flights"


def load_cases(base: FsPath):
    iris = [load_case(str(base / "egcpp-pisa" / f"2017-10-18_{n}.mat")) for n in ("energy14", "normal29")]
    with (base / "cmu-m100" / "flights.csv").open(newline="") as fh:
        ids = [r["flight"] for r in csv.DictReader(fh)]
    m100 = [load_case(str(base / "cmu-m100" / "logs" / f"{i}.csv")) for i in ids]
    return iris, m100


def older_models(case, vehicle) -> dict[str, tuple[float, float]]:
    """(time [s], energy [kJ]) of the window by linear, zeng and difranco at one speed."""
    route = build_route(case.mission, vehicle)
    legs = route.phase == 1 if case.window == "mission" else np.ones(len(route.phase), bool)
    idx = np.flatnonzero(legs)
    pts = route.points[idx[0]: idx[-1] + 2]
    d = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    speed = float(np.average(route.speed[idx], weights=d))
    path = Path(pts, np.zeros(len(pts) - 1, dtype=int))
    length = float(d.sum())
    tau = completion_time(length, float(turn_angles(pts).sum()), speed, OMEGA)
    out = {}
    for name in ("linear", "zeng", "difranco"):
        out[name] = (tau, get_model(name).breakdown(path, speed, OMEGA).total_kj)
    return out


def pct(a: float, b: float) -> str:
    return f"{100 * (a - b) / b:+.1f}"


def grouped_errors(path: str | None) -> dict[str, dict[str, tuple[float, float]]]:
    """flight → condition → (time, energy) held-out error [%] from a grouped-validation JSON."""
    if not path:
        return {}
    import json

    out: dict[str, dict[str, tuple[float, float]]] = {}
    for g in json.loads(FsPath(path).read_text(encoding="utf-8"))["grouped_validation"]:
        for f in g["flights"]:
            out.setdefault(f["flight"], {})[g["condition"]] = (f["time_error_pct"], f["energy_error_pct"])
    return out


GROUPS = ("speed", "payload", "altitude")


def table(cases, vehicle, fit_res, cv_res, grouped=None) -> list[str]:
    grouped = grouped or {}
    lines = [
        "| flight | payload [kg] | window | measured t [s] / E [kJ] | linear E (err %) | zeng E (err %) "
        "| difranco E (err %) | τ [s] (err %) | flight t [s] (err %) | flight E [kJ] (err %) "
        "|" + (" held out speed / payload / altitude: t err % | E err % |" if grouped
               else " held-out t / E err % |"),
        "|---|---|---|---|---|---|---|---|---|---|" + ("---|---|" if grouped else "---|"),
    ]
    for case, r, c in zip(cases, fit_res, cv_res or [None] * len(cases), strict=True):
        old = older_models(case, vehicle)
        tm, em = case.measured.time_s, case.measured.energy_kj
        cells = [case.name, f"{case.payload_kg:g}", case.window, f"{tm:.1f} / {em:.1f}"]
        for name in ("linear", "zeng", "difranco"):
            e = old[name][1]
            cells.append(f"{e:.1f} ({pct(e, em)})")
        tau = old["linear"][0]
        cells.append(f"{tau:.1f} ({pct(tau, tm)})")
        cells.append(f"{r.time_s:.1f} ({pct(r.time_s, tm)})")
        cells.append(f"{r.energy_kj:.1f} ({pct(r.energy_kj, em)})")
        if not grouped:
            cells.append(f"{100 * c.time_err:+.1f} / {100 * c.energy_err:+.1f}")
        else:
            g = grouped.get(case.name, {})
            for k in (0, 1):
                cells.append(" / ".join(f"{g[n][k]:+.1f}" if n in g else "–" for n in GROUPS))
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def summary_lines(name, cases, vehicle, fit_res, cv_res) -> list[str]:
    rows = [older_models(c, vehicle) for c in cases]
    out = []
    for model in ("linear", "zeng", "difranco"):
        e = [100 * (r[model][1] - c.measured.energy_kj) / c.measured.energy_kj for r, c in zip(rows, cases, strict=True)]
        out.append(f"- {name}, `{model}`: energy error median {np.median(e):+.1f} % "
                   f"(range {min(e):+.1f} … {max(e):+.1f} %)")
    t = [100 * (r["linear"][0] - c.measured.time_s) / c.measured.time_s for r, c in zip(rows, cases, strict=True)]
    out.append(f"- {name}, τ (Eq. 11): time error median {np.median(t):+.1f} % (range {min(t):+.1f} … {max(t):+.1f} %)")
    for label, res in (("fit residuals", fit_res), ("held-out (cross-validation)", cv_res)):
        if res is None:
            continue
        s = summary(res)
        out.append(f"- {name}, `flight` {label}: |energy error| median {s['energy_median_pct']:.2f} %, "
                   f"90th pct {s['energy_p90_pct']:.2f} %, max {s['energy_max_pct']:.2f} %; |time error| "
                   f"median {s['time_median_pct']:.2f} %, 90th pct {s['time_p90_pct']:.2f} %, max "
                   f"{s['time_max_pct']:.2f} %")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--shared", help="the flights folder (default ../shared/data/flights)")
    ap.add_argument("--write-profiles", action="store_true", help="refit and write the built-ins")
    ap.add_argument("--folds", type=int, default=8, help="folds of the M100 cross-validation (0: leave-one-out)")
    ap.add_argument("--grouped", help="eaoa calibrate --cv group --json output of the M100 flights")
    ap.add_argument("--out", help="write the markdown here (default: stdout)")
    args = ap.parse_args()
    base = shared_dir(args.shared)
    if not base.is_dir():
        sys.exit(f"no flights folder at {base}")
    iris_cases, m100_cases = load_cases(base)
    md: list[str] = []
    for name, cases, folds in (("iris-plus", iris_cases, None), ("m100", m100_cases, args.folds or None)):
        start = load_vehicle(name)
        vehicle = fit(cases, start) if args.write_profiles else start
        if args.write_profiles:
            (ROOT / "src" / "eaoa" / "flight" / "profiles" / f"{name}.yaml").write_text(
                dump_vehicle(vehicle), encoding="utf-8")
        fit_res = residuals(cases, vehicle)
        grouped = grouped_errors(args.grouped) if name == "m100" else None
        # with the grouped figures, k-fold (which keeps every condition in the fit) is left out
        cv_res = None if grouped else cross_validate(cases, start, folds=folds)
        md.append(f"#### {name}\n")
        md.extend(summary_lines(name, cases, vehicle, fit_res, cv_res))
        md.append("")
        md.extend(table(cases, vehicle, fit_res, cv_res, grouped))
        md.append("")
    text = "\n".join(md) + "\n"
    if args.out:
        FsPath(args.out).write_text(text, encoding="utf-8")
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
