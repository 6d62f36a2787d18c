"""Rebuild the small terrain samples of the built-in scenarios from ../shared/data (run from the
repository root: python tools/make_terrain_samples.py [SHARED_DATA]). Each sample is
cropped to its field plus a margin of 40 m; the scenario files give the fields."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
HERE = ROOT / "src" / "eaoa" / "scenario" / "builtin" / "data" / "terrain"  #: where they go
SHARED = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / ".." / "shared" / "data"


def crop_dsm() -> None:
    """ahn-suburb: the AHN DSM, 180 m x 160 m round the field (EPSG:7415, 0.5 m, float32)."""
    import rasterio
    from rasterio.windows import from_bounds

    cx, cy = 73410 + 235, 451653.5 - 165  # the field's centre in RD New [m]
    with rasterio.open(SHARED / "terrain" / "ahn-dsm-0.5m.tif") as src:
        win = from_bounds(cx - 90, cy - 80, cx + 90, cy + 80, src.transform).round_offsets()
        win = win.round_lengths()
        data = src.read(1, window=win)
        prof = src.profile.copy()
        prof.update(width=win.width, height=win.height, transform=src.window_transform(win),
                    compress="deflate", predictor=3, tiled=False, nodata=np.nan)
        prof.pop("blockxsize", None)
        prof.pop("blockysize", None)
        data = np.round(data, 2).astype(np.float32)
    with rasterio.open(HERE / "ahn-suburb-dsm.tif", "w", **prof) as dst:
        dst.write(data, 1)


def crop_osm() -> None:
    """liechtenstein-farm: buildings, trees and power within 400 m x 400 m of the field."""
    import osmium

    from eaoa.geo import LocalProjection

    proj = LocalProjection(47.1735, 9.4905)
    lon, lat = proj.to_lonlat(np.array([-200.0, 350.0]), np.array([-150.0, 400.0]))
    out = HERE / "liechtenstein-farm.osm.pbf"
    out.unlink(missing_ok=True)
    src = str(SHARED / "osm" / "liechtenstein.osm.pbf")

    def inside(lo: float, la: float) -> bool:
        return lon[0] <= lo <= lon[1] and lat[0] <= la <= lat[1]

    keys = ("building", "building:part", "power", "natural")
    with osmium.BackReferenceWriter(str(out), ref_src=src, overwrite=True) as w:
        for o in osmium.FileProcessor(src).with_locations().with_filter(
            osmium.filter.KeyFilter(*keys)
        ):
            tags = {t.k: t.v for t in o.tags}
            if isinstance(o, osmium.osm.Node):
                if inside(o.location.lon, o.location.lat) and (
                    tags.get("natural") == "tree" or tags.get("power") in ("tower", "pole")
                ):
                    w.add_node(o)
            elif isinstance(o, osmium.osm.Way):
                if not ("building" in tags or "building:part" in tags
                        or tags.get("power") in ("line", "minor_line")):
                    continue
                if any(n.location.valid() and inside(n.lon, n.lat) for n in o.nodes):
                    w.add_way(o)


def crop_laz() -> None:
    """autzen-stadium: the Autzen LAZ points within 160 m x 160 m round the field."""
    import laspy

    las = laspy.read(SHARED / "terrain" / "autzen_trim.laz")
    x, y = np.asarray(las.x), np.asarray(las.y)
    cx, cy = 636_590.0, 849_210.0  # the field's centre [international ft]
    half = 80.0 / 0.3048
    keep = (np.abs(x - cx) <= half) & (np.abs(y - cy) <= half)
    sub = laspy.LasData(las.header)
    sub.points = las.points[keep].copy()
    sub.write(HERE / "autzen-stadium.laz")


def autzen_dtm() -> None:
    """autzen-slope: a DTM GeoTIFF from the Autzen cloud's ground class (2): the lowest ground
    return per 2 m cell of UTM zone 10N (EPSG:26910, metres; heights NAVD88 converted from
    international feet), cells without a ground return from the nearest cell that has one, then
    a 3 x 3 median (isolated low or high returns) and a Gaussian of one cell (the lowest returns
    jitter by decimetres from cell to cell); 200 m x 200 m round the field; float32, 1 cm."""
    import laspy
    import rasterio
    from pyproj import Transformer
    from rasterio.transform import from_origin
    from scipy import ndimage

    las = laspy.read(SHARED / "terrain" / "autzen_trim.laz")
    g = np.asarray(las.classification) == 2
    t = Transformer.from_crs(las.header.parse_crs(), "EPSG:26910", always_xy=True)
    e, n = t.transform(np.asarray(las.x)[g], np.asarray(las.y)[g])
    z = np.asarray(las.z)[g] * 0.3048
    ce, cn = t.transform(636_590.0, 849_210.0)  # the field's centre [international ft]
    res, half = 2.0, 100.0
    x0, y1 = np.floor(ce - half), np.ceil(cn + half)
    nx = ny = int(2 * half / res)
    j = np.floor((e - x0) / res).astype(int)
    i = np.floor((y1 - n) / res).astype(int)
    ok = (i >= 0) & (i < ny) & (j >= 0) & (j < nx)
    low = np.full((ny, nx), np.inf)
    np.minimum.at(low, (i[ok], j[ok]), z[ok])
    miss = ~np.isfinite(low)
    idx = ndimage.distance_transform_edt(miss, return_distances=False, return_indices=True)
    dtm = ndimage.gaussian_filter(ndimage.median_filter(low[tuple(idx)], size=3), sigma=1.0)
    dtm = np.round(dtm, 2).astype(np.float32)
    prof = dict(driver="GTiff", width=nx, height=ny, count=1, dtype="float32", crs="EPSG:26910",
                transform=from_origin(x0, y1, res, res), nodata=np.nan, compress="deflate",
                predictor=3)
    with rasterio.open(HERE / "autzen-slope-dtm.tif", "w", **prof) as dst:
        dst.write(dtm, 1)


if __name__ == "__main__":
    crop_dsm()
    crop_osm()
    crop_laz()
    autzen_dtm()
    for p in sorted(HERE.iterdir()):
        print(f"{p.name}: {p.stat().st_size / 1024:.0f} KB")
