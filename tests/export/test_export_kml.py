"""KML: parsed back by fastkml, valid against the OGC KML 2.2 schema."""

from __future__ import annotations

import pathlib

import fastkml
import numpy as np
import pytest
from fastkml import validator
from fastkml.enums import AltitudeMode
from lxml import etree

from eaoa.export import MissionOptions, export_mission, mission_geodetic

VERTEX = MissionOptions(merge=False)

SCHEMA = pathlib.Path(fastkml.__file__).parent / "schema" / "ogckml22.xsd"


@pytest.fixture
def kmlfile(tmp_path, path, scenario, metrics):
    out = tmp_path / "mission.kml"
    export_mission(path, scenario, "kml", out, method="eaoa", metrics=metrics, options=VERTEX)
    return out


def _placemarks(feature):
    for f in getattr(feature, "features", []) or []:
        if isinstance(f, fastkml.Placemark):
            yield f
        yield from _placemarks(f)


def test_kml_is_valid_against_the_kml22_schema(kmlfile):
    assert SCHEMA.is_file()
    assert validator.validate(schema=SCHEMA, file_to_validate=kmlfile) is True
    schema = etree.XMLSchema(etree.parse(str(SCHEMA)))
    assert schema.validate(etree.parse(str(kmlfile))), schema.error_log


def test_schema_check_can_fail(tmp_path, kmlfile):
    broken = tmp_path / "broken.kml"
    broken.write_text(kmlfile.read_text().replace("<altitudeMode>absolute", "<altitudeMode>up", 1))
    schema = etree.XMLSchema(etree.parse(str(SCHEMA)))
    assert not schema.validate(etree.parse(str(broken)))


def test_fastkml_reads_the_mission_back(kmlfile, path, scenario, metrics):
    doc = fastkml.KML.parse(kmlfile)
    marks = {p.name: p for p in _placemarks(doc)}
    mission = marks["mission (eaoa)"]
    line = mission.kml_geometry
    assert isinstance(line, fastkml.LineString)
    assert line.altitude_mode == AltitudeMode.absolute
    coords = np.array(line.geometry.coords)
    assert coords.shape == (len(path), 3)
    lon, lat, _, alt_amsl = mission_geodetic(path, scenario)
    np.testing.assert_allclose(coords[:, 0], lon, atol=1e-9)
    np.testing.assert_allclose(coords[:, 1], lat, atol=1e-9)
    np.testing.assert_allclose(coords[:, 2], alt_amsl, atol=1e-6)
    np.testing.assert_allclose(coords[:, 2] - 7.2, path.points[:, 2], atol=1e-6)
    data = {d.name: d.value for d in mission.extended_data.elements}
    assert data["method"] == "eaoa" and data["scenario"] == "pisa-test"
    assert float(data["energy_kj"]) == pytest.approx(metrics["energy_kj"])
    home = marks["home"].kml_geometry
    assert home.altitude_mode == AltitudeMode.absolute
    assert home.geometry.coords[0] == pytest.approx((10.4613, 43.7160, 7.2), abs=1e-9)
    nfz = marks["no-fly zone 1"].kml_geometry
    assert isinstance(nfz, fastkml.Polygon)
    assert len(nfz.geometry.exterior.coords) == 5  # closed ring of the square zone
    assert "area of interest" in marks
