"""`eaoa plan` — plan a scenario with one or more methods and compare them (SPEC §10)."""

from __future__ import annotations

import typer

from eaoa.cli.options import DEFAULT_SCENARIO, Json, Methods, Quiet, ScenarioArg, out_dir


def register(app: typer.Typer) -> None:
    app.command("plan")(plan)


def plan(
    scenario: ScenarioArg = DEFAULT_SCENARIO,
    method: Methods = None,
    out: out_dir("Write DIR/<method>.csv, the pictures and index.html.") = None,
    json_out: Json = False,
    no_pictures: bool = typer.Option(False, "--no-pictures", help="With --out: only the CSV files."),
    vehicle: str = typer.Option(
        None, "--vehicle",
        help="Predict each method's whole flight (time, energy, battery share) flown by this "
        "vehicle: iris-plus, m100 or a profile YAML (default: the scenario's energy: {model: "
        "flight, vehicle}, else iris-plus, the paper's airframe; none: no flight columns).",
    ),
    payload: float = typer.Option(
        None, "--payload", help="Payload carried by the vehicle [kg] (default: the scenario's, else 0)."
    ),
    quiet: Quiet = False,
) -> None:
    """Plan the coverage mission of SCENARIO and bypass its obstacles.

    The table adds each method's predicted whole flight as a vehicle flies it (SPEC §13): time,
    energy and share of the usable battery — the vehicle of --vehicle, else the scenario's
    energy model `flight`, else `DEFAULT_VEHICLE` (iris-plus; `--vehicle none` leaves them
    out); a flight beyond the battery is warned about. A method without a
    plan gets a `no plan: <reason>` row and the others are kept (exit 0); exit 2 only when no
    method has a plan.

    Example: eaoa plan paper-1 --method all --out out/
    """
    from eaoa.cli.common import console, err_console, print_json, progress_bar, quiet_logging
    from eaoa.pipeline import compare

    quiet_logging()
    sc = scenario  # loaded by the argument's callback
    chosen, defaulted = _vehicle(sc, vehicle, payload)  # checked before planning: nothing written on error
    with progress_bar(enabled=not (quiet or json_out)) as tick:
        result = compare(sc, method, progress=tick)
    if not json_out:  # with --json they are the document's "warnings"; after planning, so that
        for w in sc.warnings:  # a scenario refused by the planner prints only the error
            err_console.print(f"warning: {w}", style="yellow", highlight=False, soft_wrap=True)
    flights = None
    sorties: dict = {}
    if chosen is not None:
        from eaoa.flown.predict import planned_flight

        flights = {name: planned_flight(sc, o, *chosen) for name, o in result.outcomes.items()}
        sorties = {name: _sorties(sc, o, rep) for name, o in result.outcomes.items()
                   if (rep := flights[name]) is not None}
        flights = {name: _with_sorties(rep, sorties.get(name)) for name, rep in flights.items()}
        if defaulted:  # a flight nobody asked for: its caveats stay in the caption, not warnings
            flights = {name: _quiet(rep) for name, rep in flights.items()}
    if out:
        from eaoa.app.outputs import write_outputs

        write_outputs(out, result, pictures=not no_pictures)
    if json_out:
        doc = result.as_json()
        for name, entry in doc["methods"].items():
            if name in result.no_plan:  # {"no_plan": reason}, no metric keys (SPEC §14)
                continue
            rep = None if flights is None else flights[name]
            entry["predicted_flight"] = None if rep is None else _predicted(rep, sorties[name])
            if rep is not None:
                entry["warnings"] = [*entry["warnings"], *rep.warnings]
        print_json(doc)
        return
    if not quiet:
        from eaoa.cli.tables import comparison_table

        for b in sc.building_heights:  # what the OSM heights rest on, one line per file
            console.print(f"building heights: {b.line()}", highlight=False, soft_wrap=True)
        console.print(comparison_table(result, flights))
        for name, why in result.no_plan.items():
            console.print(f"{name}: no plan: {why}", style="red", soft_wrap=True, highlight=False)
        for name, o in result.outcomes.items():
            more = () if flights is None else flights[name].warnings
            for w in (*o.result.warnings, *more):
                console.print(f"{name}: {w}", style="yellow", soft_wrap=True, highlight=False)
        if out:
            from pathlib import Path

            files = [str(Path(out) / "<method>.csv")]
            if not no_pictures:
                files.append(str(Path(out) / "index.html"))
            console.print(f"written: {', '.join(files)}")


#: the vehicle whose flight `eaoa plan` shows when neither --vehicle nor the scenario's energy
#: model names one: the 3DR Iris+ the paper's field flights (EG-CPP, ref. [31]) were flown with
DEFAULT_VEHICLE = "iris-plus"


def _quiet(rep):
    """`rep` without its 'predicted flight:' notes (the battery warning stays)."""
    if rep is None:
        return None
    from dataclasses import replace

    return replace(rep, warnings=tuple(w for w in rep.warnings if not w.startswith("predicted flight:")))


def _vehicle(sc, vehicle: str | None, payload: float | None):
    """((profile, payload [kg]) that fly the plan, or None for `--vehicle none`; whether it is
    `DEFAULT_VEHICLE`, named by neither the option nor the scenario); `UserInputError` for a
    bad value."""
    import math

    from eaoa.errors import UserInputError
    from eaoa.flight.vehicle import load_vehicle
    from eaoa.flown.predict import scenario_vehicle

    if payload is not None and not (math.isfinite(payload) and payload >= 0):
        raise UserInputError(f"--payload: must be a finite number >= 0 kg, got {payload!r}")
    defaulted = False
    if vehicle == "none":
        chosen = None
    else:
        chosen = scenario_vehicle(sc, vehicle, payload)
        if chosen is None:
            chosen = load_vehicle(DEFAULT_VEHICLE), 0.0 if payload is None else float(payload)
            defaulted = True
    if chosen is None and payload is not None:
        raise UserInputError("--payload needs a vehicle: --vehicle none flies none")
    return chosen, defaulted


def _sorties(sc, outcome, rep):
    """The sorties ``eaoa export --vehicle`` flies a flight beyond the battery's usable energy
    less reserve in (`eaoa.flown.sorties.vehicle_sorties`, the default export's missions), or
    None when it fits one battery (or no whole flight is planned); `_with_sorties` names them
    in the battery warning."""
    v = rep.vehicle
    if outcome.flight is None or rep.energy_kj <= v.usable_energy_kj * (1.0 - v.reserve_fraction):
        return None
    from eaoa.errors import InfeasibleError
    from eaoa.flown.sorties import vehicle_sorties

    try:
        sorties, _ = vehicle_sorties(sc, outcome.flight.coverage, v, rep.payload_kg)
    except InfeasibleError:
        return None  # the estimate's warning stays; export says why it cannot split
    return sorties


def _with_sorties(rep, sorties):
    """``rep`` whose battery warning names the sorties it is flown in (when split)."""
    if rep is None or sorties is None:
        return rep
    from dataclasses import replace

    from eaoa.flight.fly import battery_warnings

    kept = tuple(w for w in rep.warnings if not w.startswith("battery: "))
    named = battery_warnings(rep.energy_kj, rep.vehicle, [p.report.energy_kj for p in sorties])
    return replace(rep, warnings=(*kept, *named))


def _predicted(rep, sorties=None) -> dict:
    """The ``predicted_flight`` object of a method in `eaoa plan --json` (beyond SPEC §10): the
    whole flight flown by the vehicle (SPEC §13 figures); ``sorties``: null when it fits one
    battery, else each sortie of ``eaoa export --vehicle`` (coverage vertices, time, energy)."""
    return {
        "sorties": None if sorties is None else [
            {"coverage_vertices": [int(p.sortie.start), int(p.sortie.stop)],
             "time_s": p.report.time_s, "energy_kj": p.report.energy_kj,
             "battery_pct": p.report.battery_pct} for p in sorties],
        "vehicle": rep.vehicle.name,
        "payload_kg": rep.payload_kg,
        "time_s": rep.time_s,
        "energy_kj": rep.energy_kj,
        "battery_pct": rep.battery_pct,
        "phases": {name: {"time_s": t, "energy_kj": e}
                   for name, (t, e) in rep.trajectory.phases.items()},
    }
