"""The figures of the packaged round trip (take-off to landing) in docs/figures/round_trip, and the table of its
phase criteria quoted in docs/mission.md ("The round trip").

    .venv/bin/python scripts/round_trip_media.py                       # fly data/round_trip.toml, then draw
    .venv/bin/python scripts/round_trip_media.py --nc out/results.nc   # draw from a results file

The same as ``tiltwing fly --scenario round_trip --out out && tiltwing plot out/results.nc --out
docs/figures/round_trip``, plus the criteria (tiltwing.mission.criteria) printed one per line and the numbers
quoted in docs/mission.md.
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
            code = cli(["fly", "--scenario", "round_trip", "--out", tmp, "--quiet",
                        "--no-plots", "--overwrite"])
            if code:
                return code
        with xr.open_dataset(nc) as ds:
            ds = ds.load()
        for c in criteria(ds, load_scenario("round_trip")):
            print(c.line())
        numbers(ds)
        return cli(["plot", str(nc), "--out", str(DOCS)])


def numbers(ds) -> None:
    """The flight's extremes quoted in docs/mission.md, phase by phase."""
    import numpy as np

    t = ds.time.values

    def span(name, t0, t1):
        v = ds[name].values[(t >= t0) & (t <= t1)]
        return f"{v.min():.1f} to {v.max():.1f}"

    print(f"back-conversion 30-75 s: altitude {span('altitude_ft', 30, 75)} ft, tilt {span('tilt', 30, 75)} deg, "
          f"thrust {span('thrust', 30, 75)} N, speed {span('speed_kt', 30, 75)} kt")
    i = np.argmax(t >= 75.0)
    print(f"at 75 s: speed {ds.speed_kt.values[i]:.2f} kt, tilt {ds.tilt.values[i]:.2f} deg, altitude "
          f"{ds.altitude_ft.values[i]:.2f} ft")
    print(f"peak thrust {float(ds.thrust.max()) / 1e3:.2f} kN at {float(t[int(np.argmax(ds.thrust.values))]):.2f} s; "
          f"end: altitude {ds.altitude_ft.values[-1]:.3f} ft, gear force {ds.gear_force_z.values[-1]:.0f} N "
          f"(weight {ds.attrs['weight_N']:.0f} N)")


if __name__ == "__main__":
    sys.exit(main())
