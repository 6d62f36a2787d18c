"""`eaoa calibrate` — fit a vehicle profile to real flight logs (SPEC §13)."""

from __future__ import annotations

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
    from pathlib import Path as FsPath

    from eaoa.errors import UserInputError
    from eaoa.flight.calibrate import (
        cross_validate,
        fit,
        load_case,
        phase_summary,
        residuals,
        summary,
    )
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
    cases = [load_case(lg, mission[i] if mission else None, payload[i] if payload else None)
             for i, lg in enumerate(logs)]
    fitted = fit(cases, base, bootstrap=bootstrap)
    res = residuals(cases, fitted)
    cv = None
    if folds:
        if len(cases) < 2:
            raise UserInputError("--folds: cross-validation needs at least 2 logs")
        cv = cross_validate(cases, base, folds=None if folds == 1 else folds)
    groups = skipped = floor = None
    if cv_mode == "group":
        from eaoa.flight.validate import all_held_out, group_summary, group_validate, repeat_floor

        if len(cases) < 2:
            raise UserInputError("--cv group: needs at least 2 logs")
        groups, skipped = group_validate(cases, base)
        floor = repeat_floor(cases)
    text = dump_vehicle(fitted)
    tmp = outp.with_name(outp.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(outp)

    def rows(rs):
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

    from eaoa.cli.common import console, print_json
    from eaoa.flight.vehicle import PARAMETERS

    fitted_params = {
        k: {"value": getattr(fitted, k), "unit": PARAMETERS[k].unit,
            "range": list(fitted.range_of(k)), "prior": fitted.priors.get(k),
            "identified": fitted.identified[k], "interval": list(fitted.intervals.get(k, ())) or None}
        for k in PARAMETERS if k in fitted.identified}
    if json_out:
        doc = {"vehicle": fitted.name, "out": str(outp), "fit": rows(res), "fit_summary": summary(res),
               "fit_phases": phase_summary(res), "parameters": fitted_params}
        if cv is not None:
            doc["cross_validation"] = rows(cv)
            doc["cross_validation_summary"] = summary(cv)
            doc["cross_validation_phases"] = phase_summary(cv)
        if groups is not None:
            doc["grouped_validation"] = [
                {"condition": g.condition, "value": g.value, **group_summary(g), "flights": rows(g.results)}
                for g in groups]
            doc["grouped_not_held_out"] = skipped
            if groups:
                doc["grouped_summary"] = summary(all_held_out(groups))
            doc["repeat_floor"] = {"flights": len(floor), **(summary(floor) if floor else {})}
        print_json(doc)
        return
    from rich.table import Table

    def table(title, rs):
        t = Table("flight", "window", "payload [kg]", "time [s]", "measured [s]", "error",
                  "energy [kJ]", "measured [kJ]", "error", title=title)
        for r in rs:
            t.add_row(r.name, r.window, f"{r.payload_kg:g}", f"{r.time_s:.1f}", f"{r.time_meas_s:.1f}",
                      f"{100 * r.time_err:+.2f} %", f"{r.energy_kj:.2f}", f"{r.energy_meas_kj:.2f}",
                      f"{100 * r.energy_err:+.2f} %")
        return t

    def line(name, rs):
        s = summary(rs)
        return (f"{name}: |energy error| median {s['energy_median_pct']:.2f} %, p90 "
                f"{s['energy_p90_pct']:.2f} %; |time error| median {s['time_median_pct']:.2f} %, "
                f"p90 {s['time_p90_pct']:.2f} %")

    def phase_table(title, rs):
        t = Table("flight", "phase", "time [s]", "measured [s]", "error", "energy [kJ]",
                  "measured [kJ]", "error", title=title)
        for r in rs:
            for name, (tp, tm, e, em) in r.phases.items():
                t.add_row(r.name, name, f"{tp:.1f}", f"{tm:.1f}", _pct(tp, tm), f"{e:.2f}",
                          f"{em:.2f}", _pct(e, em))
        return t

    def phase_lines(name, rs):
        for ph, s in phase_summary(rs).items():
            yield (f"{name}, {ph} ({s['flights']} flight{'s' if s['flights'] > 1 else ''}): "
                   f"time error {s['time_min_pct']:+.1f} … {s['time_max_pct']:+.1f} %, energy error "
                   f"{s['energy_min_pct']:+.1f} … {s['energy_max_pct']:+.1f} %")

    pt = Table("parameter", "value", "unit", "range", "prior", "identified", "95 % interval",
               title="fitted parameters (identified: the data shrink the prior's spread at least "
                     "two-fold)")
    for k, d in fitted_params.items():
        iv = d["interval"]
        pt.add_row(k, f"{d['value']:.4g}", d["unit"], f"{d['range'][0]:g} … {d['range'][1]:g}",
                   "–" if d["prior"] is None else f"{d['prior']:g}", "yes" if d["identified"] else "no",
                   "–" if not iv else f"{iv[0]:.4g} … {iv[1]:.4g}")
    from eaoa.flight.fit_power import MIN_BOOTSTRAP

    how = (f"power: 2.5–97.5 % of {bootstrap} refits on the flights drawn with replacement"
           if bootstrap and len(cases) >= MIN_BOOTSTRAP else "power: from the Jacobian")
    pt.caption = (f"intervals — {how}; kinematics: from the Jacobian; wake_share: where the fit's "
                  "cost stays within 1.92 of its least")
    console.print(pt)
    console.print(table("fit residuals (flights the profile was fitted on)", res))
    console.print(line("fit", res))
    console.print(phase_table("fit residuals per phase (what each log measures)", res))
    for text_line in phase_lines("fit", res):
        console.print(text_line, soft_wrap=True)
    if cv is not None:
        console.print(table("held-out predictions (cross-validation)", cv))
        console.print(line("cross-validation", cv))
        console.print(phase_table("held-out predictions per phase", cv))
        for text_line in phase_lines("cross-validation", cv):
            console.print(text_line, soft_wrap=True)
    if groups is not None:
        gt = Table("held out", "flights", "time mean", "time worst", "energy mean", "energy worst",
                   title="grouped validation (whole conditions held out)")
        for g in groups:
            s = group_summary(g)
            gt.add_row(f"{g.condition} = {g.value}", f"{s['flights']:.0f}", f"{s['time_mean_pct']:+.2f} %",
                       f"{s['time_max_pct']:.2f} %", f"{s['energy_mean_pct']:+.2f} %", f"{s['energy_max_pct']:.2f} %")
        console.print(gt)
        if groups:
            console.print(line("grouped validation", all_held_out(groups)))
        if skipped:
            console.print(f"not held out (one value over these flights): {', '.join(skipped)}")
        console.print(line(f"repeat floor, {len(floor)} flights predicted by their repeats", floor)
                      if floor else "repeat floor: no flight has a repeat (same conditions and route)")
    console.print(f"written: {outp}")


def _pct(predicted: float, measured: float) -> str:
    return f"{100 * (predicted - measured) / measured:+.2f} %" if measured > 0 else "–"
