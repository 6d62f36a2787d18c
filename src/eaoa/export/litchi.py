"""Litchi mission CSV export (SPEC §17; Litchi flies consumer DJI drones).

The header is Litchi's own (every column its mission hub reads, in its order, as in the sample
``tests/data/formats/litchi-sample.csv``). One row per waypoint:

- ``latitude``, ``longitude`` [deg, 9 decimals]; ``altitude(m)`` = height above the take-off
  point with ``altitudemode`` 0 (Litchi: 0 = above take-off, 1 = above ground). Over real ground
  (SPEC §16): ``--altitude relative`` (the default) gives mode 0 with the heights over the DTM
  (legs cut where the ground bends), ``--altitude terrain`` mode 1 with the height above the
  ground (Litchi's own elevation data is then what is flown); Litchi has no AMSL mode, so
  ``amsl`` is refused;
- ``heading(deg)`` = the heading of the leg leaving the waypoint (the same as the ``.plan`` yaw),
  ``curvesize(m)`` 0 (straight legs through the waypoints: the planned line is flown, so the
  clearance of SPEC §8 holds), ``rotationdir`` 0;
- ``gimbalmode`` 2 (interpolate) with ``gimbalpitchangle`` when a gimbal pitch is set, else 0;
- actions: ``actiontype1`` 0 (stay, ``actionparam1`` in milliseconds) when the mission holds at
  the waypoint, the 15 action slots otherwise -1 / 0 (Litchi's "none");
- ``speed(m/s)`` the speed of the leg leaving the waypoint;
- no point of interest (``poi_*`` 0, ``poi_altitudemode`` 0);
- ``photo_timeinterval`` -1 and ``photo_distinterval`` d [m] (camera triggering by distance,
  `eaoa.export.survey`) on the rows from the start of the first survey leg to the one before
  the end of the last (Litchi's interval holds from a waypoint to the next), else -1: no photo
  over take-off, transit or return.

Litchi takes at most 99 waypoints a mission: a longer mission is split into several files by the
exporter (`eaoa.export.common.split_mission`; consecutive files share their end / start point).
"""

from __future__ import annotations

from typing import Any

from eaoa.errors import ExportError
from eaoa.export.common import ALT_DECIMALS, LATLON_DECIMALS, GeoMission, fixed

__all__ = ["LITCHI_HEADER", "LITCHI_MAX_WAYPOINTS", "render_litchi"]

LITCHI_MAX_WAYPOINTS = 99  #: Litchi's limit of waypoints in one mission
N_ACTIONS = 15
LITCHI_HEADER: tuple[str, ...] = (
    "latitude",
    "longitude",
    "altitude(m)",
    "heading(deg)",
    "curvesize(m)",
    "rotationdir",
    "gimbalmode",
    "gimbalpitchangle",
    *[f"action{k}{n}" for n in range(1, N_ACTIONS + 1) for k in ("type", "param")],
    "altitudemode",
    "speed(m/s)",
    "poi_latitude",
    "poi_longitude",
    "poi_altitude(m)",
    "poi_altitudemode",
    "photo_timeinterval",
    "photo_distinterval",
)
ACTION_STAY = 0  #: Litchi action "stay for" (param in ms)
GIMBAL_INTERPOLATE = 2
ALTITUDE_ABOVE_TAKEOFF = 0
ALTITUDE_ABOVE_GROUND = 1


def check_options(options) -> None:
    """Litchi's rule of `eaoa.export.common.MissionOptions` (`ExportError`): heights above
    take-off or above the ground, never above sea level."""
    if options.altitude == "amsl":
        raise ExportError("Litchi has no altitude above mean sea level: use --altitude relative "
                          "(above take-off) or terrain (above ground)")


def render_litchi(mission: GeoMission, **_: Any) -> str:
    """The CSV text of one Litchi mission (at most `LITCHI_MAX_WAYPOINTS` rows expected)."""
    pitch = mission.options.gimbal_pitch_deg
    gimbal = ("0", "0.0") if pitch is None else (str(GIMBAL_INTERPOLATE), fixed(pitch, 1))
    span = mission.trigger_span()
    dist = "-1.0" if span is None else fixed(mission.photo.trigger_distance_m, 2)
    check_options(mission.options)
    above_ground = mission.options.altitude == "terrain"
    alt = mission.alt_agl if above_ground else mission.alt_rel
    mode = str(ALTITUDE_ABOVE_GROUND if above_ground else ALTITUDE_ABOVE_TAKEOFF)
    rows = [",".join(LITCHI_HEADER)]
    for i in range(len(mission)):
        actions = [["-1", "0"] for _ in range(N_ACTIONS)]
        hold_ms = round(float(mission.hold_s[i]) * 1000.0)
        if hold_ms > 0:
            actions[0] = [str(ACTION_STAY), str(hold_ms)]
        row = [
            fixed(mission.lat[i], LATLON_DECIMALS),
            fixed(mission.lon[i], LATLON_DECIMALS),
            fixed(alt[i], ALT_DECIMALS),
            fixed(round(float(mission.yaw_deg[i]), 2) % 360.0, 2),
            "0.0",
            "0",
            *gimbal,
            *[v for pair in actions for v in pair],
            mode,
            fixed(mission.speeds[i], 2),
            "0.0",
            "0.0",
            "0.0",
            "0",
            "-1.0",
            dist if span is not None and span[0] <= i < span[1] else "-1.0",
        ]
        rows.append(",".join(row))
    return "\n".join(rows) + "\n"
