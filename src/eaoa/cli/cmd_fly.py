"""`eaoa fly` — time, energy and battery share of a mission as a real multirotor flies it
(SPEC §13)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path as FsPath

import typer

from eaoa.cli.options import METHOD_HELP

_MISSION_ENDINGS = (".txt", ".waypoints", ".plan", ".mission", ".wpl")


def register(app: typer.Typer) -> None:
    app.command("fly", short_help="Fly a mission or a planned scenario as a real drone does.")(fly)


def _is_mission_file(arg: str) -> bool:
    p = FsPath(arg)
    if not p.is_file():
        return False
    if p.suffix.lower() in _MISSION_ENDINGS:
        return True
    head = p.read_text("utf-8", errors="replace")[:4000].lstrip()
    return head.startswith("QGC WPL") or (head.startswith("{") and '"mission"' in head)


def parse_wind(text: str, max_speed: float) -> tuple[float, float, tuple[float, float]]:
    """`--wind SPEED,DIR`: speed [m/s] and the direction it blows FROM [deg, clockwise from
    north, as a weather report gives it] → (speed, from_deg, (east, north) of the air mass).

    Raises
    ------
    UserInputError
        Not two numbers, a negative or non-finite speed, a direction outside [0, 360], or a
        wind the vehicle cannot fly against (at or above its max_speed).
    """
    import math

    from eaoa.errors import UserInputError

    parts = text.split(",")
    try:
        speed, deg = (float(x) for x in parts) if len(parts) == 2 else (math.nan, math.nan)
    except ValueError:
        speed = deg = math.nan
    if not (math.isfinite(speed) and math.isfinite(deg)):
        raise UserInputError(f"--wind: give SPEED,DIR (m/s and degrees it blows from, e.g. 5,270), got {text!r}")
    if speed < 0:
        raise UserInputError(f"--wind: the speed must be >= 0 m/s, got {speed:g}")
    if not 0.0 <= deg <= 360.0:
        raise UserInputError(f"--wind: the direction must be in [0, 360] degrees, got {deg:g}")
    if speed >= max_speed:
        raise UserInputError(f"--wind: {speed:g} m/s is at or above the vehicle's max_speed "
                             f"{max_speed:g} m/s: it cannot fly against it")
    a = math.radians(deg)
    return speed, deg, (-speed * math.sin(a), -speed * math.cos(a))


def _scenario_mission(arg: str, method: str):
    """The mission of a scenario planned with `method`: its whole flight (SPEC §14: take-off at
    home, transit, coverage, return, landing at home — the mission `eaoa export` writes); a
    scenario without a home flies its coverage path from (0, 0) with RTL, and says so."""
    from eaoa.cli.options import load_scenario_quietly
    from eaoa.flight.mission import mission_from_path
    from eaoa.flown.predict import flight_mission
    from eaoa.pipeline import compare, resolve_methods

    names = resolve_methods([method])
    if len(names) != 1:
        from eaoa.errors import UserInputError

        raise UserInputError("--method: give one method for eaoa fly")
    sc = load_scenario_quietly(arg)
    outcome = compare(sc, names, with_coverage=False).outcomes[names[0]]
    notes = [*sc.warnings, *outcome.result.warnings]
    if outcome.flight is not None:
        mission = flight_mission(sc, outcome.flight, names[0])
    else:
        points = outcome.result.path.merged().points
        mission = mission_from_path(points, home=sc.home_xy, speed=sc.uav.speed,
                                    source=f"{sc.name} ({names[0]})")
        why = " (the scenario has no origin)" if sc.home is None else ""
        notes.append(f"no whole flight planned{why}: the coverage path is flown from home with "
                     "RTL, its transit and return legs unchecked")
    if sc.home is not None:  # a log of it is then placed by its GPS (`log_mismatch`)
        mission = replace(mission, home_lat=float(sc.home.lat), home_lon=float(sc.home.lon))
    return replace(mission, warnings=(*mission.warnings, *notes)), sc


def fly(
    mission: str = typer.Argument(..., metavar="MISSION|SCENARIO",
                                  help="Mission file (QGC WPL 110, .plan) or scenario (file or built-in name)."),
    method: str = typer.Option("eaoa", "--method", "-m", help=f"For a scenario: {METHOD_HELP}"),
    vehicle: str = typer.Option(..., "--vehicle", help="Vehicle: iris-plus, m100, or a profile YAML file."),
    payload: float = typer.Option(0.0, "--payload", help="Payload carried [kg]."),
    json_out: bool = typer.Option(False, "--json", help="Print the figures as JSON."),
    log: str = typer.Option(None, "--log", help="A real log of this flight: measured figures beside the predicted."),
    picture: str = typer.Option(None, "--picture", help="Write speed and power over time (PNG) here."),
    wind: str = typer.Option(None, "--wind", metavar="SPEED,DIR",
                             help="Fly in a wind of SPEED m/s from DIR degrees (clockwise from north, where it blows from); default calm, or the --log's own wind estimate."),
) -> None:
    """Predict the flight time, energy and battery share of MISSION (or of SCENARIO planned with
    --method) flown by --vehicle: take-off, mission and return, and every leg.

    Example: eaoa fly mission.waypoints --vehicle m100 --payload 0.5 --log flight.csv
    """
    import math

    from eaoa.errors import UserInputError
    from eaoa.flight.fly import compare_with_log, error_pct, fly_mission, log_mismatch
    from eaoa.flight.logs import read_log
    from eaoa.flight.mission import read_mission
    from eaoa.flight.vehicle import load_vehicle

    if not (math.isfinite(payload) and payload >= 0):
        raise UserInputError(f"--payload: must be a finite number >= 0 kg, got {payload!r}")
    v = load_vehicle(vehicle)
    air = parse_wind(wind, v.max_speed) if wind is not None else None
    if picture and not FsPath(picture).parent.exists():
        raise UserInputError(f"--picture: folder {FsPath(picture).parent} does not exist")
    if _is_mission_file(mission):
        m = read_mission(mission)
    else:
        from eaoa.cli.common import quiet_logging

        quiet_logging()
        m, _ = _scenario_mission(mission, method)
    lg = read_log(log) if log else None
    if lg is not None:
        lg.require_battery()
    wind_doc = None
    if air is not None:
        wind_doc = {"speed_mps": air[0], "from_deg": air[1], "source": "--wind"}
    elif lg is not None and lg.wind is not None:  # the log's own estimate, like calibrate
        east, north = lg.wind
        wind_doc = {"speed_mps": math.hypot(east, north),
                    "from_deg": math.degrees(math.atan2(-east, -north)) % 360.0, "source": "log"}
    report = fly_mission(m, v, payload, wind=air[2] if air is not None else
                         (lg.wind if wind_doc is not None else None))
    if lg is not None and (why := log_mismatch(m, lg, report)) is not None:
        raise UserInputError(why)
    measured = compare_with_log(report, lg) if lg is not None else None
    if picture:
        from eaoa.flight.plot import plot_flight

        plot_flight(picture, report, lg, measured)
    doc = report.as_json()
    if wind_doc is not None:
        doc["wind"] = wind_doc
    if measured is not None:

        def beside(pred: dict, got) -> dict | None:
            """The measured figures and the prediction's error against them [%]."""
            if got is None:
                return None
            return {"time_s": got[0], "energy_kj": got[1],
                    "time_error_pct": error_pct(pred["time_s"], got[0]),
                    "energy_error_pct": error_pct(pred["energy_kj"], got[1])}

        for name, ph in doc["phases"].items():
            ph["measured"] = beside(ph, measured.phases.get(name))
        for leg, got in zip(doc["legs"], measured.legs, strict=True):
            leg["measured"] = None if got is None else {"time_s": got[0], "energy_kj": got[1]}
        doc["measured"] = beside(doc, measured.phases["flight"])
    from eaoa.cli.common import console, print_json

    if json_out:
        print_json(doc)
        return
    _print_tables(console, doc, v.name, payload, m.source)
    if picture:
        console.print(f"written: {picture}")


def _fmt(x, spec: str = ".1f") -> str:
    return "–" if x is None else format(x, spec)


def _err(meas: dict | None, key: str) -> str:
    """The prediction's error against the measured ``key`` (``time_s``, ``energy_kj``) [%]."""
    got = None if not meas else meas.get(key.split("_")[0] + "_error_pct")
    return "–" if got is None else f"{got:+.1f} %"


def _print_tables(console, doc: dict, vehicle: str, payload: float, source: str) -> None:
    from rich.table import Table

    has_log = "measured" in doc
    wind = doc.get("wind")
    console.print(f"{source}: vehicle {vehicle}, payload {payload:g} kg"
                  + (f", wind {wind['speed_mps']:.1f} m/s from {wind['from_deg']:.0f}°"
                     f"{' (the log’s estimate)' if wind['source'] == 'log' else ''}" if wind else ""))
    hours = f" ({int(doc['time_s'] // 3600)} h {int(doc['time_s'] % 3600 // 60):02d} min)" if doc["time_s"] >= 3600 else ""
    summary = (f"time {doc['time_s']:.1f} s{hours}, energy {doc['energy_kj']:.2f} kJ, "
               f"battery {doc['battery_pct']:.1f} %")
    if has_log:
        ms = doc["measured"]
        summary += (f"   (measured flight: {ms['time_s']:.1f} s, {ms['energy_kj']:.2f} kJ; "
                    f"predicted time {_err(ms, 'time_s')}, energy {_err(ms, 'energy_kj')})")
    console.print(summary)
    cols = ["phase", "time [s]", "energy [kJ]"]
    if has_log:
        cols += ["measured time [s]", "measured energy [kJ]", "time error", "energy error"]
    t = Table(*cols, title="phases")
    for name, ph in doc["phases"].items():
        row = [name, f"{ph['time_s']:.1f}", f"{ph['energy_kj']:.2f}"]
        if has_log:
            m = ph.get("measured")
            row += [_fmt(m and m["time_s"]), _fmt(m and m["energy_kj"], ".2f"),
                    _err(m, "time_s"), _err(m, "energy_kj")]
        t.add_row(*row)
    if has_log:  # the whole flight, lift-off to touch-down
        m = doc["measured"]
        t.add_row("flight", f"{doc['time_s']:.1f}", f"{doc['energy_kj']:.2f}", f"{m['time_s']:.1f}",
                  f"{m['energy_kj']:.2f}", _err(m, "time_s"), _err(m, "energy_kj"))
    console.print(t)
    legs = doc["legs"]
    cols = ["leg", "length [m]", "time [s]", "energy [kJ]", "v_max [m/s]"]
    if has_log:
        cols += ["measured time [s]", "measured energy [kJ]"]
    t = Table(*cols, title="legs")
    shown = legs if len(legs) <= 400 else legs[:200]
    for i, leg in enumerate(shown, start=1):
        row = [str(i), f"{leg['length_m']:.1f}", f"{leg['time_s']:.1f}", f"{leg['energy_kj']:.3f}",
               f"{leg['v_max']:.2f}"]
        if has_log:
            m = leg.get("measured")
            row += [_fmt(m and m["time_s"]), _fmt(m and m["energy_kj"], ".3f")]
        t.add_row(*row)
    console.print(t)
    if len(shown) < len(legs):
        console.print(f"… {len(legs) - len(shown)} more legs (all of them with --json)")
    for w in doc["warnings"]:  # one line each, unwrapped (scripts grep them)
        console.print(f"warning: {w}", style="yellow", soft_wrap=True, highlight=False)
