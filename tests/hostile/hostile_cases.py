"""Hostile input files, generated: every case a function ``(tmp_path) -> argv`` of one `eaoa`
command that must be refused with one line and exit code 2 (docs/hostile-input.md).

The files are written here from a few valid ones (built-in scenarios, tests/data), then broken:
a NaN or an infinity in one numeric field, truncated, cut to its first bytes, overwritten with
random bytes, another format under the suffix, an alias bomb, a zip bomb.
"""

from __future__ import annotations

import json
import math
import random
import struct
import zipfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import yaml

from eaoa.scenario.builtin import BUILTIN_DIR

DATA = Path(__file__).resolve().parents[1] / "data"
TERRAIN = BUILTIN_DIR / "data" / "terrain"
FLIGHTS = DATA / "flights"
MISSION = FLIGHTS / "cmu-m100" / "missions" / "12.waypoints"
CMU_LOG = FLIGHTS / "cmu-m100" / "logs" / "12.csv"

LON0, LAT0 = 10.4613, 43.7160
#: a 150 m x 110 m field at Pisa as [lon, lat]
RING = [[LON0, LAT0], [LON0 + 0.00186, LAT0], [LON0 + 0.00186, LAT0 + 0.00099],
        [LON0, LAT0 + 0.00099]]
UAV = {"altitude": 10.0, "max_altitude": 25.0}

#: a scenario with every section and every kind of obstacle: its numbers are the fields broken
FULL_SCENARIO: dict[str, Any] = {
    "name": "full",
    "area": {"polygon": [[0, 0], [120, 0], [120, 90], [0, 90]],
             "holes": [[[50, 40], [60, 40], [60, 50], [50, 50]]]},
    "no_fly_zones": [{"polygon": [[100, 68], [116, 68], [116, 86], [100, 86]]}],
    "origin": {"lat": LAT0, "lon": LON0, "alt": 7.2},
    "uav": {"altitude": 10.5, "speed": 8, "rotation_rate": 30, "width": 0.69, "height": 0.375,
            "clearance": 0.5, "max_altitude": 30},
    "camera": {"footprint_fov": 62, "aspect": 1.45, "front_fov": 62},
    "grid": {"cell_width": 15, "cell_length": 12, "sweep_angle": 0, "min_coverage": 0.1,
             "anchor": [7.5, 6]},
    "frame": {"h_min": 0, "h_max": 15, "width": 16, "max_growth": 3},
    "energy": {"model": "linear", "lambda": 0.1164, "gamma": 0.0173},
    "obstacles": [
        {"type": "tree", "x": 42, "y": 22.5, "top": 12, "trunk_radius": 0.3, "crown_radius": 2.5,
         "crown_base": 5},
        {"type": "palm", "x": 20, "y": 10, "top": 9},
        {"type": "cylinder", "x": 66, "y": 37.5, "radius": 0.2, "base": 0, "top": 14},
        {"type": "box", "x": 90, "y": 52.5, "length": 10, "width": 8, "yaw": 0, "base": 0,
         "top": 16},
        {"type": "box", "footprint": [[10, 80], [14, 80], [14, 84]], "top": 6},
        {"type": "plate", "x": 30, "y": 67.5, "width": 5, "thickness": 0.2, "yaw": 90,
         "bottom": 8, "top": 12, "posts": [-2, 2], "post_radius": 0.08},
        {"type": "mesh", "file": "rock.stl", "x": 70, "y": 10, "z": 0, "scale": 2, "yaw": 10},
    ],
}

ROCK_STL = ("solid rock\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
            "vertex 0 1 {z}\nendloop\nendfacet\nendsolid rock\n")


def numeric_paths(doc: Any, path: tuple = ()) -> Iterator[tuple]:
    """The key path of every number in ``doc`` (bools are not numbers)."""
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from numeric_paths(v, (*path, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from numeric_paths(v, (*path, i))
    elif isinstance(doc, int | float) and not isinstance(doc, bool):
        yield path


def replaced(doc: Any, path: tuple, value: Any) -> Any:
    """A deep copy of ``doc`` with the value at ``path`` replaced."""
    doc = json.loads(json.dumps(doc))
    node = doc
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    return doc


def _label(path: tuple) -> str:
    return ".".join(str(p) for p in path)


# --------------------------------------------------------------------------- helpers


def plan_argv(scenario: Path, tmp: Path) -> list[str]:
    return ["plan", str(scenario), "--out", str(tmp / "out"), "--json", "-m", "basic"]


def _scenario(tmp: Path, doc: dict, suffix: str = ".yaml") -> Path:
    p = tmp / f"s{suffix}"
    if suffix == ".json":
        p.write_text(json.dumps(doc), encoding="utf-8")
    else:
        p.write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    return p


def _area_file(tmp: Path, name: str, body: str | bytes) -> list[str]:
    f = tmp / name
    f.write_bytes(body if isinstance(body, bytes) else body.encode("utf-8"))
    sc = _scenario(tmp, {"area": {"file": name}, "uav": UAV, "origin": {"lat": LAT0, "lon": LON0}})
    return plan_argv(sc, tmp)


def _geojson(ring, extra_props: dict | None = None) -> str:
    return json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": extra_props or {},
         "geometry": {"type": "Polygon", "coordinates": [[*ring, ring[0]]]}}]})


def _kml(ring, alt: Any = 0) -> str:
    coords = " ".join(f"{a!r},{b!r},{alt}" for a, b in ring)
    return ('<?xml version="1.0" encoding="UTF-8"?>\n<kml xmlns="http://www.opengis.net/kml/2.2">'
            f"<Placemark><Polygon><outerBoundaryIs><LinearRing><coordinates>{coords}"
            "</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark></kml>\n")


def _wpl(ring, bad: tuple[int, str] | None = None) -> str:
    rows = [[0, 1, 0, 16, 0, 0, 0, 0, LAT0, LON0, 7.2, 1]]
    rows += [[i, 0, 3, 16, 0, 0, 0, 0, lat, lon, 10, 1] for i, (lon, lat) in enumerate(ring, 1)]
    text = [[str(v) for v in r] for r in rows]
    if bad is not None:
        text[2][bad[0]] = bad[1]
    return "QGC WPL 110\n" + "".join("\t".join(r) + "\n" for r in text)


def _plan(ring, home_alt: Any = 7.2, vertex: Any = None) -> str:
    poly = [[lat, lon] for lon, lat in ring]
    if vertex is not None:
        poly[1][1] = vertex
    doc = {"fileType": "Plan", "version": 1, "groundStation": "QGroundControl",
           "mission": {"version": 2, "plannedHomePosition": [LAT0, LON0, home_alt], "items": [
               {"type": "ComplexItem", "complexItemType": "survey", "polygon": poly}]},
           "geoFence": {"version": 2, "polygons": []}, "rallyPoints": {"version": 2, "points": []}}
    return json.dumps(doc)  # NaN / Infinity as JavaScript writes them


def _noise(n: int, seed: int) -> bytes:
    rng = random.Random(seed)
    return bytes(rng.randrange(256) for _ in range(n))


def damaged(data: bytes, how: str) -> bytes:
    """``data`` broken: ``half`` (truncated), ``head`` (its first 64 bytes), ``noise`` (its header
    kept, the rest random), ``empty``, ``png`` (a PNG under its suffix), ``text``."""
    return {
        "half": lambda: data[: len(data) // 2],
        "head": lambda: data[:64],
        "noise": lambda: data[:16] + _noise(4096, len(data)),
        "empty": lambda: b"",
        "png": lambda: b"\x89PNG\r\n\x1a\n" + bytes(200),
        "text": lambda: b"this is not what the suffix says\n" * 20,
    }[how]()


DAMAGE = ("half", "head", "noise", "empty", "png", "text")


# --------------------------------------------------------------------------- the cases

Case = Callable[[Path], list[str]]
CASES: dict[str, Case] = {}


def case(name: str):
    def deco(fn: Case) -> Case:
        assert name not in CASES, name
        CASES[name] = fn
        return fn
    return deco


def _full(tmp: Path, doc: dict, suffix: str) -> list[str]:
    (tmp / "rock.stl").write_text(ROCK_STL.format(z=1), encoding="utf-8")
    return plan_argv(_scenario(tmp, doc, suffix), tmp)


# every number of the scenario (YAML .nan / .inf, JSON NaN / Infinity)
for _path in numeric_paths(FULL_SCENARIO):
    for _suffix, _bad in ((".yaml", math.nan), (".json", math.inf)):
        def _fn(tmp, p=_path, s=_suffix, b=_bad):
            return _full(tmp, replaced(FULL_SCENARIO, p, b), s)
        CASES[f"scenario{_suffix}:{_label(_path)}={_bad}"] = _fn


@case("scenario.yaml:mesh-vertex=nan")
def _mesh_nan(tmp):
    argv = _full(tmp, FULL_SCENARIO, ".yaml")
    (tmp / "rock.stl").write_text(ROCK_STL.format(z="nan"), encoding="utf-8")
    return argv


def _alias_bomb(leaf: str, width: int, depth: int) -> list[str]:
    """YAML lines ``a0 … a<depth>``, each a list of ``width`` aliases of the one before: ``a<depth>``
    expands to width ** (depth + 1) leaves (the "billion laughs")."""
    lines = [f"a0: &a0 [{', '.join([leaf] * width)}]"]
    for i in range(1, depth + 1):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * width) + "]")
    return lines


@case("scenario.yaml:billion-laughs")
def _laughs(tmp):
    lines = _alias_bomb('"lol"', 9, 9)
    text = yaml.safe_dump({"area": FULL_SCENARIO["area"], "uav": UAV}) + "extra:\n"
    text += "".join(f"  {ln}\n" for ln in lines)
    p = tmp / "s.yaml"
    p.write_text(text, encoding="utf-8")
    return plan_argv(p, tmp)


@case("batch-config.yaml:billion-laughs")
def _laughs_batch(tmp):
    lines = _alias_bomb('"demo"', 8, 8)
    p = tmp / "cfg.yaml"
    p.write_text("\n".join(lines) + "\nscenarios: *a8\nmethods: [basic]\n", encoding="utf-8")
    return ["batch", str(p), "--out", str(tmp / "out"), "--workers", "1", "--quiet"]


@case("vehicle.yaml:billion-laughs")
def _laughs_vehicle(tmp):
    lines = _alias_bomb("1", 10, 8)
    p = tmp / "v.yaml"
    p.write_text("\n".join(lines) + "\nname: bomb\n", encoding="utf-8")
    return ["fly", str(MISSION), "--vehicle", str(p)]


@case("vehicle.yaml:mass=nan")
def _vehicle_nan(tmp):
    p = tmp / "v.yaml"
    p.write_text("name: v\nparameters:\n  mass: {value: .nan, unit: kg}\n", encoding="utf-8")
    return ["fly", str(MISSION), "--vehicle", str(p)]


@case("batch-config.yaml:generate.seed=nan")
def _batch_nan(tmp):
    p = tmp / "cfg.yaml"
    p.write_text("methods: [basic]\ngenerate: {fields: [demo], n: 2, seed: .nan}\n")
    return ["batch", str(p), "--out", str(tmp / "out"), "--workers", "1", "--quiet"]


@case("batch-config.yaml:obstacle-heights=inf")
def _batch_inf(tmp):
    p = tmp / "cfg.yaml"
    p.write_text("methods: [basic]\ngenerate: {fields: [demo], n: 2, seed: 1, "
                 "obstacles: {count: [0, 3], heights: {tall: .inf}}}\n")
    return ["batch", str(p), "--out", str(tmp / "out"), "--workers", "1", "--quiet"]


for _where in ("lon", "lat"):
    for _bad in ("NaN", "Infinity"):
        def _gj(tmp, w=_where, b=_bad):
            text = _geojson(RING).replace(repr(RING[1][0] if w == "lon" else RING[1][1]), b, 1)
            return _area_file(tmp, "field.geojson", text)
        CASES[f"area.geojson:{_where}={_bad}"] = _gj

        def _km(tmp, w=_where, b=_bad.lower()):
            text = _kml(RING).replace(repr(RING[1][0] if w == "lon" else RING[1][1]), b, 1)
            return _area_file(tmp, "field.kml", text)
        CASES[f"area.kml:{_where}={_bad.lower()}"] = _km


@case("area.kml:alt=nan")
def _kml_alt(tmp):
    return _area_file(tmp, "field.kml", _kml(RING, alt="nan"))


for _col in range(12):
    CASES[f"area.waypoints:field{_col + 1}=nan"] = (
        lambda tmp, c=_col: _area_file(tmp, "field.waypoints", _wpl(RING, (c, "nan"))))
CASES["area.waypoints:home-alt=inf"] = lambda tmp: _area_file(
    tmp, "field.waypoints", _wpl(RING).replace("\t7.2\t", "\tinf\t", 1))
CASES["area.plan:home-alt=NaN"] = lambda tmp: _area_file(tmp, "f.plan", _plan(RING, math.nan))
CASES["area.plan:vertex-lon=Infinity"] = lambda tmp: _area_file(
    tmp, "f.plan", _plan(RING, vertex=math.inf))


for _prop in ("height", "radius"):
    def _obs(tmp, prop=_prop):
        feats = {"type": "FeatureCollection", "features": [
            {"type": "Feature", "properties": {"type": "cylinder", "radius": 1.0, "height": 9.0,
                                               prop: math.nan},
             "geometry": {"type": "Point", "coordinates": [LON0 + 0.0005, LAT0 + 0.0005]}}]}
        (tmp / "obstacles.geojson").write_text(json.dumps(feats), encoding="utf-8")
        doc = {"area": {"polygon": RING, "lonlat": True}, "uav": UAV,
               "origin": {"lat": LAT0, "lon": LON0}, "obstacles": {"file": "obstacles.geojson"}}
        return plan_argv(_scenario(tmp, doc), tmp)
    CASES[f"obstacles.geojson:{_prop}=NaN"] = _obs


# --------------------------------------------------------------------------- KMZ, ZIP


def _kmz(tmp: Path, members: dict[str, bytes], name: str = "field.kmz") -> list[str]:
    buf = tmp / "_k.zip"
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for n, data in members.items():
            zf.writestr(n, data)
    return _area_file(tmp, name, buf.read_bytes())


@case("area.kmz:zip-bomb")
def _bomb(tmp):  # 200 MiB of zeros deflate to about 200 kB
    buf = tmp / "_k.zip"
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        with zf.open("doc.kml", "w", force_zip64=True) as fh:
            block = bytes(1 << 20)
            for _ in range(200):
                fh.write(block)
    return _area_file(tmp, "field.kmz", buf.read_bytes())


@case("area.kmz:zip-bomb-lying-directory")
def _bomb_lie(tmp):  # the directory claims 1 kB, the member inflates to 100 MiB
    buf = tmp / "_k.zip"
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        with zf.open("doc.kml", "w", force_zip64=True) as fh:
            for _ in range(100):
                fh.write(bytes(1 << 20))
    data = bytearray(buf.read_bytes())
    cd = data.rfind(b"PK\x01\x02")  # central directory entry: uncompressed size at +24
    struct.pack_into("<I", data, cd + 24, 1000)
    return _area_file(tmp, "field.kmz", bytes(data))


for _how in ("half", "head", "noise", "empty", "text"):
    def _kmz_bad(tmp, how=_how):
        good = tmp / "_good"
        good.mkdir()
        argv = _kmz(good, {"doc.kml": _kml(RING).encode()})
        data = (good / "field.kmz").read_bytes()
        return _area_file(tmp, "field.kmz", damaged(data, how)) if argv else argv
    CASES[f"area.kmz:{_how}"] = _kmz_bad
CASES["area.kmz:no-kml-inside"] = lambda tmp: _kmz(tmp, {"readme.txt": b"hello"})
CASES["area.kml:is-a-kmz"] = lambda tmp: _kmz(tmp, {"doc.kml": _kml(RING).encode()}, "field.kml")


# --------------------------------------------------------------------------- wrong suffix

CASES["scenario.yaml:is-a-png"] = lambda tmp: plan_argv(_write(tmp, "s.yaml", damaged(b"", "png")), tmp)
CASES["scenario.json:is-yaml"] = lambda tmp: plan_argv(
    _write(tmp, "s.json", yaml.safe_dump({"area": FULL_SCENARIO["area"]}).encode()), tmp)
CASES["area.geojson:is-kml"] = lambda tmp: _area_file(tmp, "field.geojson", _kml(RING))
CASES["area.kml:is-geojson"] = lambda tmp: _area_file(tmp, "field.kml", _geojson(RING))
CASES["area.waypoints:is-a-plan"] = lambda tmp: _area_file(tmp, "field.waypoints", _plan(RING))
CASES["area.plan:is-a-png"] = lambda tmp: _area_file(tmp, "field.plan", damaged(b"", "png"))
CASES["area.geojson:is-a-tiff"] = lambda tmp: _area_file(
    tmp, "field.geojson", (TERRAIN / "ahn-suburb-dsm.tif").read_bytes()[:4096])


def _write(tmp: Path, name: str, data: bytes) -> Path:
    p = tmp / name
    p.write_bytes(data)
    return p


# --------------------------------------------------------------------------- terrain files


def _builtin_with(tmp: Path, builtin: str, rel: str, data: bytes, drop: str | None = None):
    name = Path(rel).name
    (tmp / name).write_bytes(data)
    text = (BUILTIN_DIR / f"{builtin}.yaml").read_text(encoding="utf-8").replace(rel, name)
    if drop:
        text = "\n".join(ln for ln in text.splitlines() if not ln.startswith(drop)) + "\n"
    p = tmp / "s.yaml"
    p.write_text(text, encoding="utf-8")
    return plan_argv(p, tmp)


_TERRAIN_FILES = {  # case name: (built-in scenario, its file, a line to drop)
    "dsm.tif": ("ahn-suburb", "data/terrain/ahn-suburb-dsm.tif", None),
    "dtm.tif": ("autzen-slope", "data/terrain/autzen-slope-dtm.tif", "obstacles:"),
    "lidar.laz": ("autzen-slope", "data/terrain/autzen-stadium.laz", "terrain:"),
    "osm.pbf": ("liechtenstein-farm", "data/terrain/liechtenstein-farm.osm.pbf", None),
}
for _kind, (_sc, _rel, _drop) in _TERRAIN_FILES.items():
    for _how in DAMAGE:
        def _t(tmp, sc=_sc, rel=_rel, drop=_drop, how=_how):
            data = damaged((BUILTIN_DIR / rel).read_bytes(), how)
            if drop == "obstacles:":  # the DTM alone: keep the scene's lidar out
                text = (BUILTIN_DIR / f"{sc}.yaml").read_text(encoding="utf-8")
                text = "\n".join(ln for ln in text.splitlines()
                                 if not ln.startswith(("obstacles:", "  - {source"))) + "\n"
                (tmp / "t.yaml").write_text(text.replace(rel, Path(rel).name), encoding="utf-8")
                (tmp / Path(rel).name).write_bytes(data)
                return plan_argv(tmp / "t.yaml", tmp)
            return _builtin_with(tmp, sc, rel, data, drop)
        CASES[f"{_kind}:{_how}"] = _t


# --------------------------------------------------------------------------- flight logs


def _fly_log(tmp: Path, name: str, data: bytes | str) -> list[str]:
    p = _write(tmp, name, data if isinstance(data, bytes) else data.encode("utf-8"))
    return ["fly", str(MISSION), "--vehicle", "m100", "--log", str(p)]


_CMU_COLUMNS = ("time", "battery_voltage", "battery_current", "position_x", "position_y",
                "position_z")
for _c, _colname in enumerate(_CMU_COLUMNS):
    for _bad in ("nan", "inf"):
        def _cmu(tmp, c=_c, b=_bad):
            lines = CMU_LOG.read_text(encoding="utf-8").splitlines()
            f = lines[7].split(",")
            f[c] = b
            lines[7] = ",".join(f)
            return _fly_log(tmp, "12.csv", "\n".join(lines) + "\n")
        CASES[f"log.csv:{_colname}={_bad}"] = _cmu


def _gpx(lat: Any = None, lon: Any = None, ele: Any = None) -> str:
    pts = []
    for i in range(30):
        la, lo, el = 40.45 + i * 1e-5, -79.78, 260.0
        if i == 4:
            la, lo, el = (la if lat is None else lat), (lo if lon is None else lon), (el if ele is None else ele)
        pts.append(f'<trkpt lat="{la}" lon="{lo}"><ele>{el}</ele>'
                   f"<time>2020-01-01T00:00:{i:02d}Z</time></trkpt>")
    return ('<?xml version="1.0"?><gpx version="1.1" creator="t" xmlns="http://www.topografix.com/'
            'GPX/1/1"><trk><trkseg>' + "".join(pts) + "</trkseg></trk></gpx>")


for _f in ("lat", "lon", "ele"):
    CASES[f"log.gpx:{_f}=nan"] = lambda tmp, f=_f: _fly_log(tmp, "t.gpx", _gpx(**{f: "nan"}))
CASES["log.gpx:noise"] = lambda tmp: _fly_log(tmp, "t.gpx", _noise(600, 3))
CASES["log.gpx:half"] = lambda tmp: _fly_log(tmp, "t.gpx", _gpx()[:700])

_BIN = (FLIGHTS / "arduplane-sitl-test.BIN").read_bytes() if (FLIGHTS / "arduplane-sitl-test.BIN").is_file() else b""
for _how in DAMAGE:
    CASES[f"log.bin:{_how}"] = lambda tmp, h=_how: _fly_log(tmp, "f.bin", damaged(_BIN, h))

_ULOG = b"ULog\x01\x12\x35\x01" + struct.pack("<Q", 0) + _noise(2000, 5)
for _how in DAMAGE:
    CASES[f"log.ulg:{_how}"] = lambda tmp, h=_how: _fly_log(tmp, "f.ulg", damaged(_ULOG, h))

_MAT = b"MATLAB 5.0 MAT-file, Platform: x".ljust(116) + bytes(8) + b"\x00\x01IM" + _noise(3000, 6)
for _how in DAMAGE:
    CASES[f"log.mat:{_how}"] = lambda tmp, h=_how: _fly_log(tmp, "f.mat", damaged(_MAT, h))


# --------------------------------------------------------------------------- missions (fly)

for _col in range(12):
    def _m(tmp, c=_col):
        lines = MISSION.read_text(encoding="utf-8").splitlines()
        f = lines[4].split("\t")
        f[c] = "nan"
        lines[4] = "\t".join(f)
        return ["fly", str(_write(tmp, "m.waypoints", ("\n".join(lines) + "\n").encode())),
                "--vehicle", "m100"]
    CASES[f"mission.waypoints:field{_col + 1}=nan"] = _m
CASES["mission.plan:home-alt=NaN"] = lambda tmp: [
    "fly", str(_write(tmp, "m.plan", _plan(RING, math.nan).encode())), "--vehicle", "m100"]
CASES["mission.plan:param=Infinity"] = lambda tmp: ["fly", str(_write(tmp, "m.plan", json.dumps(
    {"fileType": "Plan", "mission": {"plannedHomePosition": [LAT0, LON0, 7], "items": [
        {"type": "SimpleItem", "command": 16, "frame": 3,
         "params": [math.inf, 0, 0, 0, LAT0 + 1e-4, LON0, 10]}]}}).encode())), "--vehicle", "m100"]


# --------------------------------------------------------------------------- path CSV, frames


@case("path.csv:z=nan")
def _path_nan(tmp):
    p = _write(tmp, "p.csv", b"x,y,z\n0,0,10\n10,0,nan\n20,0,10\n")
    return ["metrics", str(p)]


@case("frame.npy:huge-header")
def _npy(tmp):
    hdr = "{'descr': '<f8', 'fortran_order': False, 'shape': (100000, 100000), }"
    hdr = hdr.ljust(117) + "\n"
    p = _write(tmp, "f.npy", b"\x93NUMPY\x01\x00" + struct.pack("<H", len(hdr)) + hdr.encode()
               + bytes(800))
    return ["avoid", str(p), "--width", "16.56", "--height", "15", "--cell", "0.69", "0.375",
            "--drone", "8.28", "10.5"]


@case("frame.npy:nan")
def _npy_nan(tmp):
    import numpy as np

    a = np.zeros((48, 80))
    a[3, 3] = np.nan
    np.save(tmp / "f.npy", a)
    return ["avoid", str(tmp / "f.npy"), "--width", "16.56", "--height", "15", "--cell", "0.69",
            "0.375", "--drone", "8.28", "10.5"]


@case("frame.png:is-text")
def _png_text(tmp):
    p = _write(tmp, "f.png", damaged(b"", "text"))
    return ["avoid", str(p), "--width", "16.56", "--height", "15", "--cell", "0.69", "0.375",
            "--drone", "8.28", "10.5"]
