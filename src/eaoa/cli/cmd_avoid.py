"""`eaoa avoid` — one avoidance decision on a frame image (SPEC §10; paper Alg. 1–4)."""

from __future__ import annotations

import typer

from eaoa.cli.options import Json, finite, positive

#: Largest Γ drawn as ASCII in the plain-text summary (rows, cols).
_VIEW_MAX = (60, 120)


def register(app: typer.Typer) -> None:
    app.command("avoid")(avoid)


def ascii_view(decision) -> str:
    """Γ as text: '.' free, ':' partly occupied (v < 0.5), '#' occupied, M the drone, S the solution."""
    values = decision.heatmap.values
    marks = {}
    if decision.solution_cell is not None:
        marks[tuple(decision.solution_cell)] = "S"
    marks[tuple(decision.drone_cell)] = "M" if decision.blocked else "*"
    lines = []
    for r in range(values.shape[0]):
        row = []
        for c in range(values.shape[1]):
            v = values[r, c]
            row.append(marks.get((r, c), "." if v == 0 else (":" if v < 0.5 else "#")))
        lines.append("".join(row))
    return "\n".join(lines)


def avoid(
    frame_file: str = typer.Argument(
        ...,
        metavar="FRAME",
        help="Frame image (PNG/JPEG: 0 free … 255 occupied), .npy in [0, 1] or bool.",
    ),
    width: float = typer.Option(
        ..., "--width", callback=positive, help="Frame width B (across the track) [m]."),
    height: float = typer.Option(
        ..., "--height", callback=positive,
        help="Frame height A [m]; F spans [h-min, h-min + A].",
    ),
    h_min: float = typer.Option(
        0.0, "--h-min", callback=finite, help="Lowest altitude of the frame [m]."),
    cell: tuple[float, float] = typer.Option(
        ..., "--cell", metavar="W L", callback=positive,
        help="UAV cell: width W (across) and height L (up) [m].",
    ),
    drone: tuple[float, float] = typer.Option(
        ...,
        "--drone",
        metavar="LATERAL ALTITUDE",
        help="Drone position: lateral from the frame's left edge, altitude from the ground [m].",
    ),
    strategy: str = typer.Option("paper", "--strategy", help="paper (Alg. 1-4) or optimal."),
    depth_threshold: float | None = typer.Option(
        None, "--depth-threshold", help="Read FRAME as a depth image: occupied where depth < T."
    ),
    json_out: Json = False,
) -> None:
    """Where the drone moves to bypass the obstacle seen in FRAME (one decision, no re-render).

    A frame read from an image cannot be re-rendered, so it is never grown: when no free window
    exists the answer is found=false. When the drone's cell is free (not blocked) the position is
    the drone's own, the offset (0, 0) and the solution cell the drone's cell.

    Example: eaoa avoid frame.png --width 16.66 --height 15 --cell 0.69 0.375 --drone 8.33 10.5 --json
    """
    from eaoa.avoidance.decide import decide
    from eaoa.frontal.frame import make_frame
    from eaoa.frontal.image import heatmap_from_file

    # decide() checks the strategy and that the drone is inside the frame.
    frame = make_frame(width, h_min, h_min + height, cell[0], cell[1])
    heatmap = heatmap_from_file(frame_file, frame, depth_threshold)
    decision = decide(heatmap, *drone, strategy=strategy, max_growth=0)

    from eaoa.cli.common import console, print_json

    doc = decision.as_json()
    if json_out:
        print_json(doc)
        return
    rows, cols = doc["grid"]
    console.print(
        f"frame {frame.width:g} m x {frame.height:g} m, Γ {rows} x {cols} cells of "
        f"{frame.cell_w:.4g} m x {frame.cell_h:.4g} m; strategy {strategy}",
        markup=False,
        highlight=False,
    )
    console.print(f"drone cell M = {tuple(doc['drone_cell'])}", markup=False, highlight=False)
    if not decision.blocked:
        console.print("not blocked: the path is unchanged", markup=False, highlight=False)
    elif not decision.found:
        console.print(
            "blocked: no free position in the frame (found: false)", markup=False, highlight=False
        )
    else:
        pos, off = doc["position"], doc["offset"]
        console.print(
            f"blocked: move to cell {tuple(doc['solution_cell'])}, lateral {pos['lateral']:.3f} m, "
            f"altitude {pos['altitude']:.3f} m (offset {off['lateral']:+.3f} m across, "
            f"{off['vertical']:+.3f} m up)",
            markup=False,
            highlight=False,
        )
    if rows <= _VIEW_MAX[0] and cols <= _VIEW_MAX[1]:
        console.print(ascii_view(decision), markup=False, highlight=False, soft_wrap=True)
