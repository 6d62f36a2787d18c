"""What each export format says it can carry (`ExportFormat`: ``check``, ``firmware``, ``corners``)
against what its writer does: the options `validate_options` refuses before planning are
exactly those the writer itself refuses, and the flown mission cuts corners exactly where the
format says its vehicle does."""

from __future__ import annotations

import itertools

import pytest
from export_fixtures import make_path, make_scenario

from eaoa.errors import ExportError
from eaoa.export import EXPORT_FORMATS, MissionOptions, render_mission, validate_options
from eaoa.export.common import fly_options

ALTITUDES = (None, "relative", "amsl", "terrain")
FIRMWARES = ("px4", "ardupilot")


def _refused(fn) -> str | None:
    try:
        fn()
    except ExportError as e:
        return str(e)
    return None


@pytest.mark.parametrize("fmt", sorted(EXPORT_FORMATS))
def test_the_options_refused_before_planning_are_those_the_writer_refuses(fmt):
    sc, path = make_scenario(), make_path()
    refused_any = False
    for altitude, firmware in itertools.product(ALTITUDES, FIRMWARES):
        options = MissionOptions(altitude=altitude, firmware=firmware)
        early = _refused(lambda o=options: validate_options(fmt, o, sc))
        late = _refused(lambda o=options: render_mission(path, sc, fmt, options=o))
        assert (early is None) == (late is None), (fmt, altitude, firmware, early, late)
        if early is not None:
            assert early == late and early.count("\n") == 0  # one rule, one line
            refused_any = True
    # every format refuses some height reference but the relative one, which all carry
    assert refused_any or fmt == "dji-wpml"


def test_the_flown_mission_cuts_corners_and_reads_the_firmware_where_the_format_says():
    options = MissionOptions(firmware="ardupilot")
    for spec in EXPORT_FORMATS.values():
        fo = fly_options(options, spec)
        assert fo.corners is spec.corners
        assert fo.firmware == ("ardupilot" if spec.firmware else "px4")
    assert {k for k, f in EXPORT_FORMATS.items() if f.firmware} == {"plan", "waypoints"}
    assert {k for k, f in EXPORT_FORMATS.items() if f.corners} == {"plan", "waypoints",
                                                                   "dji-wpml"}
