"""The plan on a slippy map: ``index.html`` with Leaflet shipped inside the package.

`write_map_page` writes the page of a `eaoa.pipeline.Comparison`; `map_data` is the JSON it
draws (area, no-fly zones, obstacles, home, each method's path and detours, the metrics).
Leaflet (``vendor/leaflet``, BSD-2-Clause) is inlined into the page, never fetched.
"""

from eaoa.webmap.data import FlownTrack, map_data
from eaoa.webmap.page import write_map_page

__all__ = ["FlownTrack", "map_data", "write_map_page"]
