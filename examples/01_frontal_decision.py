"""One avoidance decision on a frontal frame image (the paper's signboard, Figure 12).

Writes a 640×480 grayscale frame (0 free … 255 occupied) of a board from 6.5 m to 13.5 m (the
board inflated by the clearance) seen 16.66 m wide and 15 m high, then asks where the UAV at
10.5 m should go — first through the library, then as `eaoa avoid` would print it.

Run: python examples/01_frontal_decision.py [OUT_DIR]   (default example-out/, git-ignored)
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from PIL import Image

from eaoa.avoidance.decide import decide
from eaoa.frontal.frame import make_frame
from eaoa.frontal.image import heatmap_from_file


def main(out_dir: str = "example-out") -> dict:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    width, height, h_min = 16.66, 15.0, 0.0
    rows = np.linspace(h_min + height, h_min, 480, endpoint=False)  # altitude of each pixel row
    img = np.zeros((480, 640), dtype=np.uint8)
    img[(rows <= 13.5) & (rows >= 6.5), :] = 255  # the board, across the whole frame
    path = out / "signboard_frame.png"
    Image.fromarray(img).save(path)

    frame = make_frame(width, h_min, h_min + height, 0.69, 0.375)
    decision = decide(heatmap_from_file(path, frame), width / 2, 10.5, strategy="paper")
    doc = decision.as_json()
    print(f"frame {path}: Γ = {frame.rows} × {frame.cols} cells")
    print(f"drone cell M = {doc['drone_cell']}, blocked = {doc['blocked']}")
    print(f"move to {doc['position']} (offset {doc['offset']})")
    return doc


if __name__ == "__main__":
    main(*sys.argv[1:])
