"""The figures of the packaged round trip (take-off to landing) in docs/figures/round_trip, and the table of its
phase criteria quoted in docs/mission.md ("The round trip").

    .venv/bin/python scripts/round_trip_media.py                       # fly data/round_trip.toml, then draw
    .venv/bin/python scripts/round_trip_media.py --nc out/results.nc   # draw from a results file

The same as ``tiltwing fly --scenario round_trip --out out && tiltwing plot out/results.nc --out
docs/figures/round_trip``, plus the criteria (tiltwing.mission.criteria) printed one per line.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

DOCS = Path(__file__).resolve().parents[1] / "docs" / "figures" / "round_trip"


def main(argv=None) -> int:
    import xarray as xr

    from tiltwing.cli import main as cli
    from tiltwing.config import load_scenario
    from tiltwing.mission import criteria

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nc", help="results file to draw (default: fly the packaged round trip first)")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        nc = Path(args.nc) if args.nc else Path(tmp) / "results.nc"
        if not args.nc:
            code = cli(["fly", "--scenario", "round_trip", "--out", tmp, "--quiet", "--no-plots", "--overwrite"])
            if code:
                return code
        with xr.open_dataset(nc) as ds:
            for c in criteria(ds.load(), load_scenario("round_trip")):
                print(c.line())
        return cli(["plot", str(nc), "--out", str(DOCS)])


if __name__ == "__main__":
    sys.exit(main())
