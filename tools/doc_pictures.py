"""Write the pictures of the README's tour and of the docs into docs/img/ (small palette PNGs).

    python tools/doc_pictures.py [--out docs/img]

They are the pictures `eaoa plan paper-1 --method all --out DIR` draws (`eaoa plot` without the
CSV files), each scaled to at most WIDTH pixels across and reduced to 128 colours so that the
repository stays small (each file ≤ 150 kB; tests/test_docs.py checks the links and the sizes).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from PIL import Image

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

WIDTH = 900  #: largest width of a picture [px]
COLOURS = 128  #: palette size of the written PNGs
#: picture in the `eaoa plot` folder -> file under docs/img/
PICTURES = {
    "top_view.png": "top_view.png",
    "view_3d.png": "view_3d.png",
    "decision-eaoa-4.png": "decision_palm.png",
    "decisions.png": "decisions.png",
    "comparison.png": "comparison.png",
}


def shrink(src: Path, dst: Path, width: int = WIDTH) -> None:
    """`src` scaled to at most `width` pixels across, as a `COLOURS`-colour palette PNG."""
    im = Image.open(src).convert("RGB")
    if im.width > width:
        im = im.resize((width, round(im.height * width / im.width)), Image.Resampling.LANCZOS)
    im.quantize(COLOURS, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(
        dst, optimize=True)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "docs" / "img"), help="folder to write into")
    args = ap.parse_args(argv)
    from typer.testing import CliRunner

    from eaoa.cli.main import app

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        res = CliRunner().invoke(app, ["plot", "paper-1", "--method", "all", "--out", tmp])
        if res.exit_code != 0:
            print(res.output, file=sys.stderr)
            return 1
        for name, target in PICTURES.items():
            shrink(Path(tmp) / name, out / target)
            print(f"written: {out / target} ({(out / target).stat().st_size // 1024} kB)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
