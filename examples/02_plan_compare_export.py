"""Plan a built-in scenario with several methods, compare them and export the EAOA mission.

Run: python examples/02_plan_compare_export.py [OUT_DIR]
"""

from __future__ import annotations

import sys
from pathlib import Path

from eaoa.export import export_mission
from eaoa.pipeline import compare
from eaoa.scenario.load import load_scenario


def main(out_dir: str = "example-out") -> dict:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    scenario = load_scenario("paper-1")
    result = compare(scenario, ["eaoa", "basic", "discard", "flyover"])
    for name, o in result.outcomes.items():
        m = o.metrics
        print(f"{name:8s} T = {m.length_m:8.3f} m  ΣΦ = {m.turn_deg:7.1f}°  "
              f"τ = {m.time_s:7.3f} s  E = {m.energy_kj:7.3f} kJ  coverage = {m.coverage:.2%}")
    eaoa = result.outcomes["eaoa"]
    for fmt, suffix in (("plan", "plan"), ("waypoints", "waypoints"), ("kml", "kml")):
        export_mission(eaoa.result.path, scenario, fmt, out / f"paper-1-eaoa.{suffix}",
                       method="eaoa", metrics=eaoa.summary())
    print(f"exported to {out}/paper-1-eaoa.{{plan,waypoints,kml}}")
    return result.as_json()


if __name__ == "__main__":
    main(*sys.argv[1:])
