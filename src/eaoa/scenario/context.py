"""The state of one scenario being resolved (`LoadContext`: its folder, projection, warnings)
and the problem at a key path (`Fail`) that `eaoa.scenario.load` turns into the one-line
`ScenarioError` ``"<file>: <key path>: <problem>"``. Shared by the loader's stages
(`eaoa.scenario.polygons`, `eaoa.scenario.obstacles`, `eaoa.scenario.checks`).
"""

from __future__ import annotations

import logging
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from shapely.geometry import Polygon

from eaoa.geo import LocalProjection
from eaoa.scenario import sanity

__all__ = ["Fail", "LoadContext", "Move"]

#: local metres → local metres (x, y arrays each)
Move = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]

log = logging.getLogger("eaoa.scenario.load")  # the loader's warnings, under the loader's name


class Fail(Exception):
    """A problem at a key path, turned into a ScenarioError with the file name."""

    def __init__(self, key: str, msg: str) -> None:
        super().__init__(msg)
        self.key, self.msg = key, msg


class LoadContext:
    """Resolution state: the scenario's folder, file name and projection."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.folder = path.parent
        self.proj: LocalProjection | None = None
        #: local metres measured from the home → the scenario's frame (None = the same frame)
        self.from_home: Move | None = None
        #: lon/lat [deg] that geographic zones and obstacles must lie near, and its name
        self.ref: tuple[float, float] | None = None
        self.ref_name = ""
        self.warnings: list[str] = []
        #: per OSM source, how many buildings each height rule gave (`Scenario.building_heights`)
        self.building_heights: list[Any] = []
        #: the area in local metres, once known (obstacle sources are read round it)
        self.area: Polygon | None = None
        #: the real ground (``terrain:``, `eaoa.terrain.ground.Ground`), once read
        self.ground: Any = None
        #: home, the take-off point, in local metres, once known
        self.home_xy: tuple[float, float] = (0.0, 0.0)

    def warn(self, msg: str) -> None:
        log.warning("%s: %s", self.path, msg)
        self.warnings.append(msg)

    def check_swapped(self, key: str, lon, lat, what: str, order: str) -> None:
        """Refuse geographic points whose coordinates look swapped against the reference."""
        if self.ref is None:
            return
        other = "" if self.ref_name != "the area's centre" else "or the area's own order"
        found = sanity.far_or_swapped(
            lon, lat, self.ref, what=what, ref_name=self.ref_name, order=order, other=other
        )
        if found is not None and found[0] == "swapped":
            raise Fail(key, found[1])

    def resolve(self, name: str) -> Path:
        p = Path(os.path.expanduser(name))
        return p if p.is_absolute() else self.folder / p

    def need_proj(self, key: str, what: str) -> LocalProjection:
        if self.proj is None:
            raise Fail(
                key,
                f"{what} are lon/lat, but the scenario has no geographic reference: give "
                "origin: {lat, lon, alt} or a geographic area file",
            )
        return self.proj
