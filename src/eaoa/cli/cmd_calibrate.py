"""`eaoa calibrate` — fit a vehicle profile to real flight logs (SPEC §13)."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, replace
from pathlib import Path as FsPath
from typing import Any

import typer


def register(app: typer.Typer) -> None:
    app.command("calibrate", short_help="Fit a vehicle profile to real flight logs.")(calibrate)


def calibrate(
    logs: list[str] = typer.Argument(..., metavar="LOG...", help="Flight logs: .bin/.log, .mat, .ulg, .gpx, CMU .csv."),
    mission: list[str] = typer.Option(None, "--mission", help="Mission file of each log, in order (default: found beside the log)."),
    out: str = typer.Option(..., "--out", "-o", help="Write the fitted profile (YAML) here."),
    vehicle: str = typer.Option("iris-plus", "--vehicle", help="Starting profile: its fixed parameters are kept."),
    payload: list[float] = typer.Option(None, "--payload", help="Payload of each log [kg], in order (default: 0, or the CMU table's)."),
    folds: int = typer.Option(0, "--folds", help="Also cross-validate: k folds (0: none; 1: leave-one-out)."),
    cv_mode: str = typer.Option("", "--cv", help="group: also hold out whole conditions (a day, a commanded speed, a payload, an altitude) and print each group's held-out errors."),
    bootstrap: int = typer.Option(200, "--bootstrap", help="Power parameters' intervals from this many refits on flights drawn with replacement (0: from the Jacobian)."),
    json_out: bool = typer.Option(False, "--json", help="Print residuals (and held-out errors) as JSON."),
) -> None:
    """Fit the power and kinematic parameters of --vehicle on LOG... by least squares, print each
    flight's residual and write the profile to --out.

    Example: eaoa calibrate logs/*.csv --vehicle m100 --out my-m100.yaml --folds 8
    """
    from eaoa.cli.common import console, print_json

    cal = _calibration(logs, mission, out, vehicle, payload, folds, cv_mode, bootstrap)
    if json_out:
        print_json(_as_json(cal))
    else:
        for item in _printed(cal):  # lines unwrapped, as copied
            console.print(item, soft_wrap=isinstance(item, str))


@dataclass(frozen=True)
class _Calibration:
    """What one ``eaoa calibrate`` computed: the fitted profile (written to ``out``), its fit
    residuals, and the held-out predictions asked for."""

    out: FsPath
    fitted: Any
    cases: tuple
    bootstrap: int
    residuals: tuple
    cv: tuple | None = None  #: --folds
    groups: tuple | None = None  #: --cv group: the grouped validation's groups ...
    skipped: tuple = ()  #: ... the conditions it could not hold out ...
    floor: tuple = ()  #: ... and the repeat floor


def _calibration(logs, mission, out, vehicle, payload, folds, cv_mode, bootstrap) -> _Calibration:
    """The options checked (`UserInputError`, before any log is read), the profile fitted and
    written to ``out`` (whole or not at all), and the validations asked for."""
    from eaoa.errors import UserInputError
    from eaoa.flight.calibrate import cross_validate, fit, load_case, residuals
    from eaoa.flight.validate import group_validate, repeat_floor
    from eaoa.flight.vehicle import dump_vehicle, load_vehicle

    if mission and len(mission) != len(logs):
        raise UserInputError(f"--mission: give one per log ({len(logs)}), got {len(mission)}")
    if payload and len(payload) != len(logs):
        raise UserInputError(f"--payload: give one per log ({len(logs)}), got {len(payload)}")
    if folds < 0:
        raise UserInputError(f"--folds: must be >= 0, got {folds}")
    if bootstrap < 0:
        raise UserInputError(f"--bootstrap: must be >= 0, got {bootstrap}")
    if cv_mode not in ("", "group"):
        raise UserInputError(f"--cv: must be 'group', got {cv_mode!r}")
    outp = FsPath(out)
    if not outp.parent.exists():
        raise UserInputError(f"--out: folder {outp.parent} does not exist")
    base = load_vehicle(vehicle)
    cases = tuple(load_case(lg, mission[i] if mission else None, payload[i] if payload else None)
                  for i, lg in enumerate(logs))
    if folds and len(cases) < 2:
        raise UserInputError("--folds: cross-validation needs at least 2 logs")
    if cv_mode and len(cases) < 2:
        raise UserInputError("--cv group: needs at least 2 logs")
    fitted = fit(cases, base, bootstrap=bootstrap)
    cal = _Calibration(outp, fitted, cases, bootstrap, tuple(residuals(cases, fitted)))
    if folds:
        cal = replace(cal, cv=tuple(cross_validate(cases, base, folds=None if folds == 1 else folds)))
    if cv_mode == "group":
        groups, skipped = group_validate(cases, base)
        cal = replace(cal, groups=tuple(groups), skipped=tuple(skipped),
                      floor=tuple(repeat_floor(cases)))
    tmp = outp.with_name(outp.name + ".tmp")
    tmp.write_text(dump_vehicle(fitted), encoding="utf-8")
    tmp.replace(outp)
    return cal


def _parameters(fitted) -> dict[str, dict]:
    """Each fitted parameter: value, unit, range, prior, whether the logs identify it, interval."""
    from eaoa.flight.vehicle import PARAMETERS

    return {
        k: {"value": getattr(fitted, k), "unit": PARAMETERS[k].unit,
            "range": list(fitted.range_of(k)), "prior": fitted.priors.get(k),
            "identified": fitted.identified[k], "interval": list(fitted.intervals.get(k, ())) or None}
        for k in PARAMETERS if k in fitted.identified}


def _rows(rs) -> list[dict]:
    return [{"flight": r.name, "window": r.window, "payload_kg": r.payload_kg,
             "time_s": r.time_s, "time_measured_s": r.time_meas_s,
             "energy_kj": r.energy_kj, "energy_measured_kj": r.energy_meas_kj,
             "time_error_pct": 100 * r.time_err, "energy_error_pct": 100 * r.energy_err,
             "phases": {name: {"time_s": t, "time_measured_s": tm, "energy_kj": e,
                               "energy_measured_kj": em,
                               "time_error_pct": 100 * (t - tm) / tm if tm > 0 else None,
                               "energy_error_pct": 100 * (e - em) / em if em > 0 else None}
                        for name, (t, tm, e, em) in r.phases.items()}}
            for r in rs]


def _as_json(cal: _Calibration) -> dict:
    """The ``--json`` document."""
    from eaoa.flight.calibrate import phase_summary, summary
    from eaoa.flight.validate import all_held_out, group_summary

    res = cal.residuals
    doc = {"vehicle": cal.fitted.name, "out": str(cal.out), "fit": _rows(res),
           "fit_summary": summary(res), "fit_phases": phase_summary(res),
           "parameters": _parameters(cal.fitted)}
    if cal.cv is not None:
        doc["cross_validation"] = _rows(cal.cv)
        doc["cross_validation_summary"] = summary(cal.cv)
        doc["cross_validation_phases"] = phase_summary(cal.cv)
    if cal.groups is not None:
        doc["grouped_validation"] = [
            {"condition": g.condition, "value": g.value, **group_summary(g), "flights": _rows(g.results)}
            for g in cal.groups]
        doc["grouped_not_held_out"] = list(cal.skipped)
        if cal.groups:
            doc["grouped_summary"] = summary(all_held_out(cal.groups))
        doc["repeat_floor"] = {"flights": len(cal.floor), **(summary(cal.floor) if cal.floor else {})}
    return doc


def _line(name: str, rs) -> str:
    from eaoa.flight.calibrate import summary

    s = summary(rs)
    return (f"{name}: |energy error| median {s['energy_median_pct']:.2f} %, p90 "
            f"{s['energy_p90_pct']:.2f} %; |time error| median {s['time_median_pct']:.2f} %, "
            f"p90 {s['time_p90_pct']:.2f} %")


def _table(title: str, rs):
    from rich.table import Table

    t = Table("flight", "window", "payload [kg]", "time [s]", "measured [s]", "error",
              "energy [kJ]", "measured [kJ]", "error", title=title)
    for r in rs:
        t.add_row(r.name, r.window, f"{r.payload_kg:g}", f"{r.time_s:.1f}", f"{r.time_meas_s:.1f}",
                  f"{100 * r.time_err:+.2f} %", f"{r.energy_kj:.2f}", f"{r.energy_meas_kj:.2f}",
                  f"{100 * r.energy_err:+.2f} %")
    return t


def _phases(title: str, name: str, rs) -> Iterator:
    """The per-phase table of ``rs`` and one line per phase of its ranges."""
    from rich.table import Table

    from eaoa.flight.calibrate import phase_summary

    t = Table("flight", "phase", "time [s]", "measured [s]", "error", "energy [kJ]",
              "measured [kJ]", "error", title=title)
    for r in rs:
        for ph, (tp, tm, e, em) in r.phases.items():
            t.add_row(r.name, ph, f"{tp:.1f}", f"{tm:.1f}", _pct(tp, tm), f"{e:.2f}",
                      f"{em:.2f}", _pct(e, em))
    yield t
    for ph, s in phase_summary(rs).items():
        yield (f"{name}, {ph} ({s['flights']} flight{'s' if s['flights'] > 1 else ''}): "
               f"time error {s['time_min_pct']:+.1f} … {s['time_max_pct']:+.1f} %, energy error "
               f"{s['energy_min_pct']:+.1f} … {s['energy_max_pct']:+.1f} %")


def _printed(cal: _Calibration) -> Iterator:
    """The console output: the parameters, the residuals, the held-out predictions, in order."""
    from rich.table import Table

    from eaoa.flight.fit_power import MIN_BOOTSTRAP
    from eaoa.flight.validate import all_held_out, group_summary

    pt = Table("parameter", "value", "unit", "range", "prior", "identified", "95 % interval",
               title="fitted parameters (identified: the data shrink the prior's spread at least "
                     "two-fold)")
    for k, d in _parameters(cal.fitted).items():
        iv = d["interval"]
        pt.add_row(k, f"{d['value']:.4g}", d["unit"], f"{d['range'][0]:g} … {d['range'][1]:g}",
                   "–" if d["prior"] is None else f"{d['prior']:g}", "yes" if d["identified"] else "no",
                   "–" if not iv else f"{iv[0]:.4g} … {iv[1]:.4g}")
    how = (f"power: 2.5–97.5 % of {cal.bootstrap} refits on the flights drawn with replacement"
           if cal.bootstrap and len(cal.cases) >= MIN_BOOTSTRAP else "power: from the Jacobian")
    pt.caption = (f"intervals — {how}; kinematics: from the Jacobian; wake_share: where the fit's "
                  "cost stays within 1.92 of its least")
    yield pt
    yield _table("fit residuals (flights the profile was fitted on)", cal.residuals)
    yield _line("fit", cal.residuals)
    yield from _phases("fit residuals per phase (what each log measures)", "fit", cal.residuals)
    if cal.cv is not None:
        yield _table("held-out predictions (cross-validation)", cal.cv)
        yield _line("cross-validation", cal.cv)
        yield from _phases("held-out predictions per phase", "cross-validation", cal.cv)
    if cal.groups is not None:
        gt = Table("held out", "flights", "time mean", "time worst", "energy mean", "energy worst",
                   title="grouped validation (whole conditions held out)")
        for g in cal.groups:
            s = group_summary(g)
            gt.add_row(f"{g.condition} = {g.value}", f"{s['flights']:.0f}", f"{s['time_mean_pct']:+.2f} %",
                       f"{s['time_max_pct']:.2f} %", f"{s['energy_mean_pct']:+.2f} %", f"{s['energy_max_pct']:.2f} %")
        yield gt
        if cal.groups:
            yield _line("grouped validation", all_held_out(cal.groups))
        if cal.skipped:
            yield f"not held out (one value over these flights): {', '.join(cal.skipped)}"
        yield (_line(f"repeat floor, {len(cal.floor)} flights predicted by their repeats", cal.floor)
               if cal.floor else "repeat floor: no flight has a repeat (same conditions and route)")
    yield f"written: {cal.out}"


def _pct(predicted: float, measured: float) -> str:
    return f"{100 * (predicted - measured) / measured:+.2f} %" if measured > 0 else "–"
