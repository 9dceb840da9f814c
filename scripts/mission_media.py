"""The figures and the animation of the paper's flight in docs/figures/mission (docs/mission.md shows them).

    .venv/bin/python scripts/mission_media.py                       # fly the packaged flight, then draw
    .venv/bin/python scripts/mission_media.py --nc out/results.nc   # draw from a results file
    .venv/bin/python scripts/mission_media.py --no-video            # the figures only (the video: minutes)

The same as ``tiltwing fly --out out && tiltwing plot out/results.nc --out docs/figures/mission &&
tiltwing animate out/results.nc --out docs/figures/mission/flight.mp4 --fps 20 --dpi 100``.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

DOCS = Path(__file__).resolve().parents[1] / "docs" / "figures" / "mission"


def main(argv=None) -> int:
    from tiltwing.cli import main as cli

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nc", help="results file to draw (default: fly the packaged flight first)")
    ap.add_argument("--no-video", action="store_true", help="skip the animation")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        nc = Path(args.nc) if args.nc else Path(tmp) / "results.nc"
        if not args.nc:
            code = cli(["fly", "--out", tmp, "--quiet", "--no-plots", "--overwrite"])
            if code:
                return code
        code = cli(["plot", str(nc), "--out", str(DOCS)])
        if code or args.no_video:
            return code
        return cli(["animate", str(nc), "--out", str(DOCS / "flight.mp4"), "--fps", "20", "--dpi", "100"])


if __name__ == "__main__":
    sys.exit(main())
