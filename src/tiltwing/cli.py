"""Command line: ``tiltwing fly``, ``tiltwing plot``, ``tiltwing config``.

Exit codes: 0 success, 2 bad input (message names the file, the field and the limit; no traceback),
3 numerical failure (diagnostic printed, results up to the failure kept), 130 interrupted (Ctrl-C).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

EXIT_OK, EXIT_INPUT, EXIT_NUMERICAL, EXIT_INTERRUPT = 0, 2, 3, 130


class Progress:
    """A one-line progress bar on stderr: simulated time, and speed against real time."""

    def __init__(self, t_end: float, stream=sys.stderr, width: int = 30):
        self.t_end, self.stream, self.width = t_end, stream, width
        self.t0 = time.perf_counter()

    def __call__(self, sim) -> None:
        t = sim.t
        frac = min(1.0, t / self.t_end)
        wall = time.perf_counter() - self.t0
        rate = t / wall if wall > 0 else 0.0
        bar = "#" * int(frac * self.width) + "-" * (self.width - int(frac * self.width))
        self.stream.write(f"\r[{bar}] t = {t:6.2f} / {self.t_end:.2f} s   {rate:6.1f} x real time   "
                          f"wall {wall:6.1f} s")
        self.stream.flush()

    def close(self) -> None:
        self.stream.write("\n")
        self.stream.flush()


def _fail_input(msg: str) -> int:
    sys.stderr.write(f"tiltwing: error: {msg}\n")
    return EXIT_INPUT


def cmd_fly(args) -> int:
    from .config import ConfigError, load_aircraft, load_scenario
    from .plots import write_figures
    from .results import build_dataset, write_csv, write_netcdf
    from .simulate import STATUS_OK, run_attributes, run_records

    try:
        aircraft = load_aircraft(args.aircraft)
        scenario = load_scenario(args.scenario)
    except ConfigError as e:
        return _fail_input(str(e))
    out = Path(args.out)
    nc = out / "results.nc"
    if nc.exists() and not args.overwrite:
        return _fail_input(f"{nc} exists; pass --overwrite to replace it, or choose another --out")
    out.mkdir(parents=True, exist_ok=True)
    progress = None if args.quiet else Progress(scenario.solver.end_time_s)
    t0 = time.perf_counter()
    try:
        rec = run_records(aircraft, scenario, progress=progress)
    except ConfigError as e:
        return _fail_input(str(e))
    finally:
        if progress is not None:
            progress.close()
    wall = time.perf_counter() - t0
    ds = build_dataset(rec, attrs=run_attributes(aircraft, scenario, rec))
    write_netcdf(ds, nc)
    if args.csv or scenario.output.csv:
        write_csv(ds, out / "results.csv")
    if not args.no_plots:
        write_figures(ds, out)
    summary(ds, wall, sys.stdout)
    if rec.meta["status"] != STATUS_OK:
        sys.stderr.write(f"tiltwing: numerical failure at t = {ds.time.values[-1]:.3f} s: non-finite state; "
                         f"results up to there are in {nc}\n")
        return EXIT_NUMERICAL
    return EXIT_OK


def summary(ds, wall: float, stream) -> None:
    import numpy as np

    t = ds.time.values

    def at(name, when):
        return float(np.interp(when, t, ds[name].values))

    sim_t = float(t[-1])
    lines = [
        f"simulated {sim_t:.2f} s in {wall:.2f} s of wall time ({sim_t / wall:.1f} x real time)",
        f"altitude at 12 s: {at('altitude_ft', 12.0):8.1f} ft" if sim_t >= 12.0 else None,
        f"peak thrust:      {float(ds.thrust.max()) / 1e3:8.2f} kN at {float(t[int(ds.thrust.argmax())]):.2f} s",
        f"speed at the end: {float(ds.speed_kt.values[-1]):8.1f} kt",
        f"altitude at end:  {float(ds.altitude_ft.values[-1]):8.1f} ft",
        f"wing tilt at end: {float(ds.tilt.values[-1]):8.1f} deg",
    ]
    stream.write("\n".join(x for x in lines if x) + "\n")


def cmd_plot(args) -> int:
    import xarray as xr

    from .plots import write_figures

    p = Path(args.results)
    if not p.exists():
        return _fail_input(f"{p}: no such results file")
    ds = xr.load_dataset(p, engine="h5netcdf")
    made = write_figures(ds, Path(args.out) if args.out else p.parent)
    for m in made:
        print(m)
    return EXIT_OK


def cmd_config(args) -> int:
    from .config import default_aircraft_toml, default_scenario_toml

    text = default_aircraft_toml() if args.kind == "aircraft" else default_scenario_toml()
    if args.output:
        p = Path(args.output)
        if p.exists() and not args.overwrite:
            return _fail_input(f"{p} exists; pass --overwrite to replace it")
        p.write_text(text)
    else:
        sys.stdout.write(text)
    return EXIT_OK


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="tiltwing", description="Tilt-wing rotorcraft dynamics (AIAA 92-0487).")
    sub = ap.add_subparsers(dest="command", required=True)
    f = sub.add_parser("fly", help="fly a scenario (default: the paper's flight on the reference aircraft)")
    f.add_argument("--aircraft", help="aircraft TOML file (default: the packaged reference aircraft)")
    f.add_argument("--scenario", help="scenario TOML file (default: the paper's Table 1)")
    f.add_argument("--out", default="out", help="output folder (default: out)")
    f.add_argument("--overwrite", action="store_true", help="replace an existing results file")
    f.add_argument("--csv", action="store_true", help="also write results.csv")
    f.add_argument("--no-plots", action="store_true", help="do not draw the figures")
    f.add_argument("--quiet", action="store_true", help="no progress bar")
    f.set_defaults(fn=cmd_fly)
    p = sub.add_parser("plot", help="redraw the figures from a results file")
    p.add_argument("results", help="results.nc written by 'tiltwing fly'")
    p.add_argument("--out", help="folder for the figures (default: beside the results)")
    p.set_defaults(fn=cmd_plot)
    c = sub.add_parser("config", help="print or write the packaged default aircraft or scenario file")
    c.add_argument("kind", choices=["aircraft", "scenario"])
    c.add_argument("-o", "--output", help="write to this file instead of standard output")
    c.add_argument("--overwrite", action="store_true")
    c.set_defaults(fn=cmd_config)
    return ap


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    try:
        return args.fn(args)
    except KeyboardInterrupt:
        sys.stderr.write("\ntiltwing: interrupted\n")
        return EXIT_INTERRUPT


if __name__ == "__main__":
    sys.exit(main())
