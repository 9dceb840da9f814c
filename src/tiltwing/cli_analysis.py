"""Command line of the analyses: ``tiltwing trim``, ``tiltwing corridor``, ``tiltwing modes``.

``add_parsers(sub)`` adds the three subcommands to cli.py's parser. Bad input (an unreadable aircraft file, a
tilt outside 0-90 deg, a speed the rotor cannot reach, a trim that cannot exist or does not converge) is one
message on stderr naming the field or the residual and its limit, exit code 2, never a traceback.
Units at this edge: kt, ft/s, deg, kW (labelled); SI inside.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def _number(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if v != v or v in (float("inf"), float("-inf")):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return v


def _grid(text: str):
    """'start:stop:step' (inclusive) or 'a,b,c'."""
    import numpy as np

    try:
        if ":" in text:
            a, b, s = (float(x) for x in text.split(":"))
            if not s > 0 or b < a:
                raise ValueError
            return np.arange(a, b + 0.5 * s, s)
        return np.array([float(x) for x in text.split(",")])
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected start:stop:step (step > 0) or a,b,c; got {text!r}") from None


def add_parsers(sub) -> None:
    t = sub.add_parser("trim", help="trim steady flight (hover, climb, level flight) and report it")
    t.add_argument("--aircraft", help="aircraft TOML file (default: the packaged reference aircraft)")
    t.add_argument("--speed-kt", type=_number, default=0.0, help="flight speed, kt (default 0)")
    t.add_argument("--climb-ft-s", type=_number, default=0.0, help="climb rate, ft/s (default 0)")
    g = t.add_mutually_exclusive_group()
    g.add_argument("--tilt-deg", type=_number, default=0.0, help="wing tilt, deg (default 0: helicopter mode)")
    g.add_argument("--level", action="store_true", help="steady level flight: solve the tilt as well")
    t.add_argument("--rotor-speed", type=_number, help="rotor speed, rad/s (default: the spin-up speed)")
    t.add_argument("--out", help="write the report as netCDF to this file")
    t.set_defaults(fn=cmd_trim)
    c = sub.add_parser("corridor", help="the conversion corridor over tilt and speed (figure and dataset)")
    c.add_argument("--aircraft", help="aircraft TOML file (default: the packaged reference aircraft)")
    c.add_argument("--tilts-deg", type=_grid, help="tilt grid, deg (default 0:90:10)")
    c.add_argument("--speeds-kt", type=_grid, help="speed grid, kt (default 0:220:20)")
    c.add_argument("--power-kw", type=_number, help="installed power, kW (default: twice the hover power)")
    c.add_argument("--workers", type=int, help="processes (default: the cores)")
    c.add_argument("--out", default="corridor", help="output folder (default: corridor)")
    c.set_defaults(fn=cmd_corridor)
    m = sub.add_parser("modes", help="eigenmodes about a trim, Floquet exponents, Campbell diagram")
    m.add_argument("--aircraft", help="aircraft TOML file (default: the packaged reference aircraft)")
    m.add_argument("--speed-kt", type=_number, default=0.0, help="flight speed, kt (default 0)")
    m.add_argument("--tilt-deg", type=_number, default=0.0, help="wing tilt, deg (default 0)")
    m.add_argument("--fixed-frame", action="store_true", help="multiblade (fixed-frame) coordinates")
    m.add_argument("--floquet", action="store_true", help="Floquet exponents over one revolution")
    m.add_argument("--campbell", action="store_true", help="Campbell diagram 0.1-1.2 x nominal rotor speed")
    m.add_argument("--vacuum", action="store_true", help="Campbell diagram in vacuum")
    m.add_argument("--ground-resonance", action="store_true",
                   help="unstable rotor-speed band on the gear, model and Coleman-Feingold reference, for "
                        "the lag dampers of --lag-dampers")
    m.add_argument("--lag-dampers", type=_grid, help="lag dampers, N m s/rad (default: the aircraft's)")
    m.add_argument("--out", default="modes", help="output folder for --campbell (default: modes)")
    m.set_defaults(fn=cmd_modes)


def _guarded(body):
    """Run body(); bad input and failed trims become exit code 2 with one message, a bug exit code 1 with one
    line (TILTWING_DEBUG=1 lets its traceback through)."""
    from .cli import EXIT_INTERNAL, _debug, _fail_input, _one_line
    from .config import ConfigError
    from .trim import TrimError

    try:
        return body()
    except (ConfigError, TrimError) as e:
        return _fail_input(" ".join(str(e).split()) if isinstance(e, TrimError) else str(e))
    except FloatingPointError as e:
        return _fail_input(f"trim did not converge: {e}")
    except (KeyboardInterrupt, SystemExit):
        raise
    except Exception as e:
        if _debug():
            raise
        sys.stderr.write(f"tiltwing: internal error: {_one_line(e)} [set TILTWING_DEBUG=1 for the traceback]\n")
        return EXIT_INTERNAL


def _aircraft(path):
    from .config import load_aircraft

    return load_aircraft(path)


def cmd_trim(args) -> int:
    def body():
        from .trim import trim
        from .trim_report import trim_dataset, trim_values

        ac = _aircraft(args.aircraft)
        t = trim(ac, speed_kt=args.speed_kt, climb_ft_s=args.climb_ft_s,
                 tilt_deg=None if args.level else args.tilt_deg, rotor_speed_rad_s=args.rotor_speed)
        for name, (v, unit, text) in trim_values(t, ac).items():
            sys.stdout.write(f"{name:34s} {v:12.5g} {unit:8s} {text}\n")
        if args.out:
            trim_dataset(t, ac).to_netcdf(args.out)
            sys.stdout.write(f"wrote {args.out}\n")
        return 0

    return _guarded(body)


def cmd_corridor(args) -> int:
    def body():
        from .analysis_plots import corridor_figure
        from .corridor import corridor

        ac = _aircraft(args.aircraft)
        ds = corridor(ac, tilts_deg=args.tilts_deg, speeds_kt=args.speeds_kt, power_available_kW=args.power_kw,
                      workers=args.workers)
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        ds.to_netcdf(out / "corridor.nc")
        corridor_figure(ds, out / "corridor.png")
        inside = int(ds.inside.values.sum())
        sys.stdout.write(f"{inside} of {ds.inside.size} points inside; wrote {out / 'corridor.nc'} and "
                         f"{out / 'corridor.png'}\n")
        return 0

    return _guarded(body)


def cmd_modes(args) -> int:
    def body():
        ac = _aircraft(args.aircraft)
        if args.campbell:
            return _campbell(ac, args)
        if args.ground_resonance:
            return _ground_resonance(ac, args)
        return _modes_at_trim(ac, args)

    return _guarded(body)


def _modes_at_trim(ac, args) -> int:
    from . import modes
    from .trim import trim

    t = trim(ac, speed_kt=args.speed_kt, tilt_deg=args.tilt_deg)
    R = ac.rotor.radius_m
    if args.floquet:
        ds = modes.floquet(t.rig, t.state, radius=R)
    else:
        ds = modes.linear_modes(t.rig, t.state, vacuum=False, fixed_frame=args.fixed_frame)
    sys.stdout.write(f"{'mode':22s} {'real (1/s)':>11s} {'imag (rad/s)':>12s} {'|s| (/rev)':>10s} {'damping':>8s}\n")
    for i in range(len(ds.mode)):
        m = ds.isel(mode=i)
        if float(m.imag_rad_s) < 0 or float(m.frequency_per_rev) > 3.0 or str(m["name"].values) == "section states":
            continue
        sys.stdout.write(f"{str(m['name'].values):22s} {float(m.real_1_per_s):11.4g} {float(m.imag_rad_s):12.4g} "
                         f"{float(m.frequency_per_rev):10.4f} {float(m.damping_ratio):8.4f}\n")
    return 0


def _campbell(ac, args) -> int:
    import numpy as np

    from .analysis_plots import campbell_figure
    from .modes import campbell
    from .trim import aircraft_omega

    om = aircraft_omega(ac) * np.linspace(0.1 if args.vacuum else 0.3, 1.2, 12)
    ds = campbell(ac, om, aero=not args.vacuum, fixed_frame=args.fixed_frame)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    ds.to_netcdf(out / "campbell.nc")
    campbell_figure(ds, out / "campbell.png")
    sys.stdout.write(f"wrote {out / 'campbell.nc'} and {out / 'campbell.png'}\n")
    return 0


def _ground_resonance(ac, args) -> int:
    import numpy as np

    from .ground_resonance import boundary
    from .trim import aircraft_omega

    dampers = args.lag_dampers if args.lag_dampers is not None else [ac.rotor.lag_damper_N_m_s_per_rad]
    grid = aircraft_omega(ac) * np.arange(0.1, 1.501, 0.05)
    ds = boundary(ac, dampers, grid)
    sys.stdout.write("lag damper (N m s/rad)   unstable rotor speeds (rad/s): model | Coleman-Feingold\n")
    for i, c in enumerate(ds.lag_damper_N_m_s_per_rad.values):
        m, r = ds.model_rad_s.values[i], ds.reference_rad_s.values[i]
        band = (lambda b: "stable" if np.isnan(b[0]) else f"{b[0]:.2f}-{b[1]:.2f}")
        sys.stdout.write(f"{c:22.1f}   {band(m):>18s} | {band(r)}\n")
    return 0
