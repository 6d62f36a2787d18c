"""The pictures a person looks at, as small composable drawing functions (shapely's plotting
module is the model): each ``draw_*`` / ``plot_*`` function takes what it draws and ``ax=None``
and returns what it added; the figures are composed from them.

- `eaoa.viz.shapes` — polygons, lines, points on an axes;
- `eaoa.viz.topview` — area, grid, no-fly zones, obstacle footprints, paths (`plot_top_view`);
- `eaoa.viz.view3d` — the obstacle solids from their parts and the path in 3-D (`plot_3d`);
- `eaoa.viz.decisions` — frontal heatmaps of avoidance decisions (`plot_decision(s)`);
- `eaoa.viz.charts` — energy/time bars and the speed/rotation-rate sweeps;
- `eaoa.viz.figures` — which pictures a plan gets, their file names (`render_figures`);
- `eaoa.viz.report` — the ``index.html`` page that embeds them (`write_report`).

Matplotlib is imported inside the functions, so ``import eaoa.viz`` never pulls it in. New
figures are plain `matplotlib.figure.Figure` objects on the Agg canvas (no pyplot, no GUI, no
global state); `save_figure` writes a deterministic PNG.

Conventions: local frame x east, y north, z up [m]; frontal frames are drawn as seen facing
forward, lateral from the frame's left edge [m] and altitude [m] (paper Figures 4–7).
"""

from eaoa.viz.canvas import save_figure
from eaoa.viz.charts import plot_comparison, plot_sweep
from eaoa.viz.decisions import decision_summary, draw_decision, plot_decision, plot_decisions
from eaoa.viz.shapes import footprint_of, plot_line, plot_points, plot_polygon
from eaoa.viz.styles import METHOD_STYLES, OBSTACLE_STYLES
from eaoa.viz.topview import plot_top_view
from eaoa.viz.view3d import draw_solid, plot_3d

__all__ = [
    "METHOD_STYLES",
    "OBSTACLE_STYLES",
    "decision_summary",
    "draw_decision",
    "draw_solid",
    "footprint_of",
    "plot_3d",
    "plot_comparison",
    "plot_decision",
    "plot_decisions",
    "plot_line",
    "plot_points",
    "plot_polygon",
    "plot_sweep",
    "plot_top_view",
    "save_figure",
]
