"""A checker of the rules QGroundControl's loader applies to a ``.plan`` file.

Mirrors the key/type checks of QGroundControl's JsonHelper::validateExternalQGCJsonFile,
MissionController::_loadJsonMissionFileV2, MissionItem::load / SimpleMissionItem::load and
QGCFencePolygon::loadFromJson (a number may be null where it stands for NaN). Returns the list
of violations (empty = loads).
"""

from __future__ import annotations

from numbers import Real

_NUM = "number"


def _is_num(v, nullable=False) -> bool:
    if v is None:
        return nullable
    return isinstance(v, Real) and not isinstance(v, bool)


def _check_keys(obj: dict, spec: list[tuple[str, object, bool]], where: str) -> list[str]:
    errs = []
    for key, typ, required in spec:
        if key not in obj:
            if required:
                errs.append(f"{where}: missing key {key!r}")
            continue
        v = obj[key]
        ok = _is_num(v, nullable=True) if typ is _NUM else isinstance(v, typ)
        if typ is not bool and isinstance(v, bool):
            ok = False
        if not ok:
            errs.append(f"{where}: key {key!r} has the wrong type {type(v).__name__}")
    return errs


def plan_errors(doc: dict) -> list[str]:
    errs = _check_keys(
        doc,
        [("groundStation", str, True), ("fileType", str, True), ("version", _NUM, True)],
        "plan",
    )
    if errs:
        return errs
    if doc["fileType"] != "Plan":
        errs.append("fileType must be 'Plan'")
    if doc["version"] != 1:
        errs.append("plan version must be 1")
    mission = doc.get("mission")
    if not isinstance(mission, dict):
        return [*errs, "mission must be an object"]
    if mission.get("version") != 2:
        errs.append("mission version must be 2")
    errs += _check_keys(
        mission,
        [
            ("plannedHomePosition", list, True),
            ("items", list, True),
            ("firmwareType", _NUM, True),
            ("vehicleType", _NUM, False),
            ("cruiseSpeed", _NUM, False),
            ("hoverSpeed", _NUM, False),
            ("globalPlanAltitudeMode", _NUM, False),
        ],
        "mission",
    )
    home = mission.get("plannedHomePosition", [])
    if len(home) != 3 or not all(_is_num(v) for v in home):
        errs.append("plannedHomePosition must be [lat, lon, alt] numbers")
    items = mission.get("items", [])
    if not items:
        errs.append("a plan needs at least one mission item")
    for i, item in enumerate(items):
        where = f"item {i}"
        if not isinstance(item, dict):
            errs.append(f"{where}: not an object")
            continue
        errs += _check_keys(
            item,
            [
                ("type", str, True),
                ("frame", _NUM, True),
                ("command", _NUM, True),
                ("params", list, True),
                ("autoContinue", bool, True),
                ("doJumpId", _NUM, False),
            ],
            where,
        )
        if item.get("type") != "SimpleItem":
            errs.append(f"{where}: type must be 'SimpleItem'")
        params = item.get("params", [])
        if len(params) != 7:
            errs.append(f"{where}: params must hold 7 values")
        if not all(_is_num(p, nullable=True) for p in params):
            errs.append(f"{where}: params must be numbers or null")
        alt_keys = ("AltitudeMode", "Altitude", "AMSLAltAboveTerrain")
        if any(k in item for k in alt_keys):
            errs += _check_keys(item, [(k, _NUM, True) for k in alt_keys], where)
    fence = doc.get("geoFence", {"version": 2, "polygons": [], "circles": []})
    if fence.get("version") != 2:
        errs.append("geoFence version must be 2")
    for j, poly in enumerate(fence.get("polygons", [])):
        where = f"fence polygon {j}"
        errs += _check_keys(poly, [("version", _NUM, True), ("inclusion", bool, True)], where)
        if poly.get("version") != 1:
            errs.append(f"{where}: version must be 1")
        pts = poly.get("polygon", [])
        if len(pts) < 3 or not all(len(p) == 2 and all(_is_num(v) for v in p) for p in pts):
            errs.append(f"{where}: polygon must hold >= 3 [lat, lon] pairs")
    rally = doc.get("rallyPoints", {"version": 2, "points": []})
    if rally.get("version") != 2:
        errs.append("rallyPoints version must be 2")
    return errs
