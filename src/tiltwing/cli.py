"""Command line: ``tiltwing fly``, ``tiltwing plot``, ``tiltwing config``, ``tiltwing sweep``.

Exit codes (EXIT_CODES below; docs/reliability.md):
  0   success: the run reached its end time and flew its manoeuvre
  1   internal error (a bug): short message; the traceback is in tiltwing-error.log in the output folder
  2   bad input: the message names the file, the field, the value and the limit; no traceback
  3   numerical failure: the diagnostic names the time, the phase and the quantity; results up to there kept
  4   manoeuvre missed: the run completed but missed a mission criterion (what, by how much); results complete
  5   cannot write the results (disk full, quota, file-size limit, I/O error); the chunks written are kept
  129 SIGHUP, 130 SIGINT (Ctrl-C), 131 SIGQUIT, 143 SIGTERM: results up to the last chunk kept

Set TILTWING_DEBUG=1 to get the Python traceback of an unexpected error instead of the one-line message.
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
import time
import traceback
from pathlib import Path

from .signals import Interrupted, SignalGuard  # noqa: F401 (re-exported: tests and the sweep use cli's names)

EXIT_OK, EXIT_INTERNAL, EXIT_INPUT, EXIT_NUMERICAL, EXIT_MISSED, EXIT_WRITE = 0, 1, 2, 3, 4, 5
EXIT_INTERRUPT = 128 + signal.SIGINT  # 130
EXIT_TERMINATED = 128 + signal.SIGTERM  # 143

#: every code the program returns, with its meaning (the --help epilog and docs/reliability.md's table)
EXIT_CODES = {
    EXIT_OK: "success (the run reached its end time and flew its manoeuvre)",
    EXIT_INTERNAL: "internal error, a bug (the traceback is in OUT/tiltwing-error.log)",
    EXIT_INPUT: "bad input or command line (the message names the file, field, value and limit)",
    EXIT_NUMERICAL: "numerical failure (time, phase, quantity named; results up to it kept)",
    EXIT_MISSED: "manoeuvre missed: the run completed but missed a mission criterion (results complete)",
    EXIT_WRITE: "cannot write the results or stdout: disk full, quota, file-size limit (written chunks kept)",
    128 + signal.SIGHUP: "stopped by SIGHUP (terminal closed); results up to the last chunk kept",
    EXIT_INTERRUPT: "interrupted by SIGINT (Ctrl-C); results up to the last chunk kept",
    128 + signal.SIGQUIT: "stopped by SIGQUIT (Ctrl-\\); results up to the last chunk kept",
    EXIT_TERMINATED: "terminated by SIGTERM; results up to the last chunk kept",
}
ERROR_LOG = "tiltwing-error.log"


def _debug() -> bool:
    return os.environ.get("TILTWING_DEBUG", "") not in ("", "0")


class InputError(Exception):
    """Bad input: exit code 2 with this message and no traceback."""


class Progress:
    """A one-line progress bar on stderr: simulated time, and speed against real time."""

    def __init__(self, t_end: float, stream=sys.stderr, width: int = 30):
        self.t_end, self.stream, self.width = t_end, stream, width
        self.t0 = time.perf_counter()
        self.drawn = False

    def warming(self) -> None:
        """Shown while the kernels compile or load from the cache, so the bar's rate excludes it."""
        from . import _cache

        if _cache.kernels_cached():
            self.stream.write("loading the compiled kernels from the cache ...")
        else:
            where = f"; later runs load them from {_cache.CACHE_DIR}" if _cache.CACHE_DIR else ""
            self.stream.write(f"compiling the kernels (the first run of this version: two to three minutes{where}) ...")
        self.stream.flush()
        self.drawn = True

    def start(self) -> None:
        """The time loop starts now: the real-time factor is measured from here."""
        self.t0 = time.perf_counter()
        if self.drawn:
            self.stream.write("\r" + " " * 80 + "\r")
            self.stream.flush()
            self.drawn = False

    def __call__(self, sim) -> None:
        t = sim.t
        frac = min(1.0, t / self.t_end)
        wall = time.perf_counter() - self.t0
        rate = t / wall if wall > 0 else 0.0
        bar = "#" * int(frac * self.width) + "-" * (self.width - int(frac * self.width))
        self.stream.write(f"\r[{bar}] t = {t:6.2f} / {self.t_end:.2f} s   {rate:6.1f} x real time   "
                          f"wall {wall:6.1f} s")
        self.stream.flush()
        self.drawn = True

    def note(self, text: str) -> None:
        """A message on its own line (the bar is redrawn below it at the next chunk)."""
        self.stream.write(("\n" if self.drawn else "") + text + "\n")
        self.stream.flush()
        self.drawn = False

    def close(self) -> None:
        if self.drawn:
            self.stream.write("\n")
            self.stream.flush()
        self.drawn = False


def _fail_input(msg: str) -> int:
    sys.stderr.write(f"tiltwing: error: {msg}\n")
    return EXIT_INPUT


def _one_line(e: BaseException) -> str:
    text = " ".join(str(e).split())
    return f"{type(e).__name__}: {text}" if text else type(e).__name__


def _printable(text: str) -> str:
    return text if text.isprintable() else repr(text)


def load_inputs(aircraft_path, scenario_path):
    """Read and check both files and their combination, and the airfoil tables they name.

    Returns (aircraft, scenario); raises InputError with the whole report (every problem of both files,
    then the cross-file checks). Any unexpected exception while reading the input becomes an InputError
    with a one-line message (TILTWING_DEBUG=1 lets it through).
    """
    from .aero.tables import TableError
    from .config import ConfigError, check_compatible, load_aircraft, load_scenario
    from .config.loading import AIRCRAFT_FILE, SCENARIO_FILE

    a_src = _printable(str(aircraft_path)) if aircraft_path else f"<packaged {AIRCRAFT_FILE}>"
    s_src = _printable(str(scenario_path)) if scenario_path else f"<packaged {SCENARIO_FILE}>"
    stage = "reading the input files"
    try:
        errors = []
        aircraft = scenario = None
        try:
            aircraft = load_aircraft(aircraft_path)
        except ConfigError as e:
            errors.append(str(e))
        try:
            scenario = load_scenario(scenario_path)
        except ConfigError as e:
            errors.append(str(e))
        if errors:
            raise InputError("\n".join(errors))
        stage = "checking the aircraft and scenario together"
        try:
            check_compatible(aircraft, scenario, aircraft_source=a_src, scenario_source=s_src)
        except ConfigError as e:
            raise InputError(str(e)) from None
        stage = "checking the run size"
        from .health import preflight

        try:
            preflight(aircraft, scenario, scenario_source=s_src)
        except ConfigError as e:
            raise InputError(str(e)) from None
        stage = "checking that the flight can be flown"
        from .mission import feasibility

        try:
            feasibility(aircraft, scenario, aircraft_source=a_src, scenario_source=s_src)
        except ConfigError as e:
            raise InputError(str(e)) from None
        stage = "reading the airfoil tables"
        from .model import load_airfoil

        for where, part in (("rotor.airfoil", aircraft.rotor), ("wing.airfoil", aircraft.wing)):
            try:
                load_airfoil(part.airfoil, part.airfoil_path)
            except TableError as e:
                raise InputError(f"{a_src}: {where} = {part.airfoil!r}: bad airfoil table: {e}") from None
        return aircraft, scenario
    except (InputError, KeyboardInterrupt):
        raise
    except Exception as e:
        if _debug():
            raise
        raise InputError(f"unexpected error while {stage} ({a_src}, {s_src}): {_one_line(e)} "
                         "[set TILTWING_DEBUG=1 for the traceback]") from None


def _write_error_log(out: Path, exc: BaseException | str, argv) -> Path | None:
    """Append the traceback of ``exc`` (or the traceback text given) to OUT/tiltwing-error.log; its path."""
    from . import __version__

    try:
        out.mkdir(parents=True, exist_ok=True)
        p = out / ERROR_LOG
        with open(p, "a", encoding="utf-8") as f:
            f.write(f"--- tiltwing {__version__}, {time.strftime('%Y-%m-%d %H:%M:%S')}, python {sys.version.split()[0]}\n")
            f.write(f"command: tiltwing {' '.join(argv)}\n")
            f.write(exc if isinstance(exc, str) else
                    "".join(traceback.format_exception(type(exc), exc, exc.__traceback__)))
        return p
    except OSError:
        return None


def cmd_fly(args) -> int:
    with SignalGuard() as guard:
        try:
            return _fly(args, guard)
        except Interrupted as e:
            sys.stderr.write(f"\ntiltwing: {e.reason}\n")
            return e.exit_code


def _fly(args, guard: SignalGuard) -> int:
    try:
        aircraft, scenario = load_inputs(args.aircraft, args.scenario)
    except InputError as e:
        return _fail_input(str(e))
    from .outpaths import OutputError, prepare_results

    out = Path(args.out)
    try:
        nc = prepare_results(out, "results.nc", overwrite=args.overwrite, option="--out")
    except OutputError as e:
        return _fail(str(e), e.code)
    code = _room_for_results(nc, aircraft, scenario)  # before the model is built: quick to refuse
    if code is not None:
        return code
    from .config import ConfigError
    from .health import Monitor
    from .results import ResultsWriteError, ResultsWriter
    from .timeloop import Simulation, run, run_attributes

    progress = None if args.quiet else Progress(scenario.solver.end_time_s)

    def on_warning(message: str):
        text = f"tiltwing: warning: {message}"
        progress.note(text) if progress is not None else sys.stderr.write(text + "\n")

    writer = sim = monitor = None
    argv = getattr(args, "argv", None) or sys.argv[1:]
    try:
        sim = Simulation(aircraft, scenario)
        monitor = Monitor(sim.model, sim.layout, scenario.solver.output_step_s, on_warning=on_warning)
        attrs = run_attributes(aircraft, scenario, sim.records())
        attrs.update(status="running", chunk_s=args.chunk_s)
        with guard.critical():
            writer, code = _open_writer(ResultsWriter, nc, sim, attrs, args.overwrite)
            if writer is None:
                return code
        if not args.no_plots:  # the figures of an earlier run would be mistaken for this one's
            from .plots import remove_figures

            remove_figures(out)
        failure = run(sim, chunk_s=args.chunk_s, progress=progress, monitor=monitor, sink=writer, guard=guard)
    except Interrupted as e:
        _close(progress)
        _finalize(writer, sim, monitor, guard, complete=False, reason=e.reason)
        where = f"; results up to t = {_last_t(sim, writer):.2f} s are in {nc} (complete=0)" if writer else ""
        sys.stderr.write(f"tiltwing: {e.reason}{where}\n")
        return e.exit_code
    except ResultsWriteError as e:
        _close(progress)
        _finalize(writer, sim, monitor, guard, complete=False, reason=f"cannot write the results: {writer.failed}")
        sys.stderr.write(f"tiltwing: error: cannot write the results: {e}\ntiltwing: the results up to "
                         f"t = {_last_t(sim, writer):.2f} s are kept in {nc} (complete=0)"
                         + (f"; {writer.rewrite_note}" if writer.rewrite_note else "") + "\n")
        return EXIT_WRITE
    except ConfigError as e:
        _close(progress)
        _finalize(writer, sim, monitor, guard, complete=False, reason="bad input")
        return _fail_input(str(e))
    except Exception as e:
        if _debug():
            raise
        _close(progress)
        log = _write_error_log(out, e, argv)
        try:
            _finalize(writer, sim, monitor, guard, complete=False, reason=f"crashed: {_one_line(e)}")
        except Exception:
            pass
        sys.stderr.write(f"tiltwing: internal error: {_one_line(e)}\n"
                         f"tiltwing: this is a bug; the traceback is in {log or '(could not write the log)'}"
                         + (f"; results up to t = {_last_t(sim, writer):.2f} s are in {nc}" if writer else "")
                         + "\n")
        return EXIT_INTERNAL
    _close(progress)
    return _conclude(args, scenario, out, nc, sim, writer, monitor, guard, failure, argv)


def _close(progress) -> None:
    if progress is not None:
        progress.close()


def _fail(msg: str, code: int) -> int:
    sys.stderr.write(f"tiltwing: error: {msg}\n")
    return code


def _room_for_results(nc: Path, aircraft, scenario) -> int | None:
    """EXIT_WRITE after the message when the results file cannot fit (free space, ``ulimit -f``), else None."""
    from .atomic_files import space_problem
    from .model import build_layout
    from .results import estimated_bytes

    sol = scenario.solver
    n_rec = int(round(sol.end_time_s / sol.output_step_s)) + 1
    why = space_problem(nc.parent, estimated_bytes(build_layout(aircraft, scenario), n_rec))
    if why:
        return _fail(f"{nc}: no room for the results: {why}; free some space, raise the limit, or choose "
                     "another --out (nothing was flown)", EXIT_WRITE)
    return None


def _open_writer(cls, nc: Path, sim, attrs: dict, overwrite: bool):
    """(ResultsWriter, None), or (None, exit code) after the message: cannot create (2, or 5 for a full disk)."""
    from .atomic_files import write_error

    try:
        return cls(nc, sim.layout, max_records=len(sim.rec_t), attrs=attrs, overwrite=overwrite), None
    except FileExistsError as e:
        msg = str(e) if "symbolic link" in str(e) else f"{nc} exists; pass --overwrite to replace it, or choose another --out"
        return None, _fail_input(msg)
    except OSError as e:
        code = EXIT_WRITE if write_error(e) else EXIT_INPUT
        return None, _fail(f"{nc}: cannot create the results file: {_one_line(e)}", code)


def _conclude(args, scenario, out: Path, nc: Path, sim, writer, monitor, guard, failure, argv) -> int:
    """After the run loop: close the results file as complete or failed, then CSV, figures and summary."""
    if failure is not None:
        _finalize(writer, sim, monitor, guard, complete=False, reason=f"numerical failure: {failure.message()}",
                  extra=failure.attrs())
        sys.stderr.write(f"tiltwing: numerical failure {failure.message()}\n"
                         f"tiltwing: results up to t = {_last_t(sim, writer):.3f} s are in {nc} (complete=0); "
                         f"draw them with: tiltwing plot {nc}\n")
        _warning_totals(monitor, nc)
        return EXIT_NUMERICAL
    _finalize(writer, sim, monitor, guard, complete=True, reason="completed", extra=_manoeuvre_attrs(sim, scenario))
    if guard.pending is not None:  # a stop signal held while the file was closed: honour it now
        stop, guard.pending = Interrupted(guard.pending), None
        sys.stderr.write(f"tiltwing: {stop.reason} as the run ended; the results in {nc} are complete "
                         "(no CSV, figures or summary)\n")
        return stop.exit_code
    if writer.rewrite_note:
        sys.stderr.write(f"tiltwing: note: {nc}: {writer.rewrite_note}\n")
    try:
        return _after_run(args, scenario, out, nc, sim, monitor, writer.dataset, argv)
    except Exception as e:  # the results are complete; a bug in the CSV writer or the figures
        if _debug():
            raise
        from .atomic_files import write_error

        if write_error(e):
            return _fail(f"cannot write the CSV file or the figures: {_one_line(e)}; the results in {nc} are "
                         "complete", EXIT_WRITE)
        log = _write_error_log(out, e, argv)
        sys.stderr.write(f"tiltwing: internal error after the run: {_one_line(e)}\n"
                         f"tiltwing: this is a bug; the traceback is in {log or '(could not write the log)'}; "
                         f"the results in {nc} are complete\n")
        return EXIT_INTERNAL


def _manoeuvre_attrs(sim, scenario) -> dict:
    """``manoeuvre`` ("flown" or "missed") and ``manoeuvre_missed`` of the whole run, as simulate() sets them."""
    from .api import judge
    from .mission import missed_message
    from .results import results_table

    missed = judge(results_table(sim.records()), scenario)
    return dict(manoeuvre="missed" if missed else "flown", manoeuvre_missed=missed_message(missed))


def _warning_totals(monitor, nc) -> None:
    if monitor is None or not monitor.warnings:
        return
    parts = ", ".join(f"{k} {n} x ({d:.2f} s)" for k, (n, d) in monitor.totals().items())
    sys.stderr.write(f"tiltwing: {len(monitor.warnings)} warning(s): {parts}; all listed in the 'warnings' "
                     f"attribute of {nc}\n")


def _last_t(sim, writer) -> float:
    n = writer.n if writer is not None else 0
    return float(sim.rec_t[n - 1]) if sim is not None and n > 0 else 0.0


def _finalize(writer, sim, monitor, guard, complete: bool, reason: str, extra: dict | None = None) -> None:
    """Final attributes of the results file; no signal may cut this short."""
    if writer is None:
        return
    with guard.critical(raise_pending=False):
        warnings = monitor.finish() if monitor is not None else []
        attrs = dict(wall_time_s=sim.wall if sim is not None else 0.0,
                     simulated_time_s=_last_t(sim, writer),
                     status="ok" if complete else reason.split(":")[0],
                     n_warnings=len(warnings), warnings=monitor.summary() if monitor is not None else "")
        attrs.update(extra or {})
        kept = sim.records(0, writer.n) if sim is not None and sim.n_rec >= writer.n else None
        writer.close(complete=complete, reason=reason, attrs=attrs, records=kept)


def _after_run(args, scenario, out: Path, nc: Path, sim, monitor, ds=None, argv=()) -> int:
    """Summary, criteria, CSV and figures from ``ds``, the results the file holds (results_table.Table; read
    from the file if None).

    The figures are started first (figure_jobs: a share drawn in a forked process where a core is free), the
    summary and the criteria printed while they are drawn; a figure that fails is named, the others kept."""
    from .results import write_csv

    if ds is None:
        import xarray as xr

        ds = xr.load_dataset(nc, engine="h5netcdf")
    job = None
    if not args.no_plots:
        from .figure_jobs import FigureJob

        job = FigureJob(ds, out)
    try:
        summary(ds, sim.wall, sys.stdout)
        missed = _criteria(ds, scenario, sys.stdout)
        _warning_totals(monitor, nc)
        sys.stdout.flush()  # the result is shown while the figures are drawn
        files = [nc]
        if args.csv or scenario.output.csv:
            write_csv(ds, out / "results.csv")
            files.append(out / "results.csv")
        made, failed = job.finish() if job is not None else ([], [])
    except BaseException:
        if job is not None:
            job.cancel()
        raise
    sys.stdout.write(_files_line(out, files + made))
    if failed:
        return _figures_failed(out, nc, failed, argv)
    if missed:
        sys.stderr.write(f"tiltwing: the manoeuvre was not flown: {len(missed)} mission criteria missed (listed "
                         f"above; tolerances in docs/mission.md); exit code {EXIT_MISSED}\n")
        return EXIT_MISSED
    return EXIT_OK


def _figures_failed(out: Path, nc: Path, failed, argv) -> int:
    """Each figure not drawn, named with its reason: exit 5 when all were write errors, else 1 (a bug, with the
    tracebacks in the error log). The results file is complete either way."""
    for f in failed:
        sys.stderr.write(f"tiltwing: error: figure {f.name} not written: {f.reason}\n")
    bugs = [f for f in failed if not f.write]
    if not bugs:
        return _fail(f"cannot write the figures {', '.join(f.name for f in failed)}; the results in {nc} are "
                     "complete", EXIT_WRITE)
    log = _write_error_log(out, "".join(f.trace or f"{f.name}: {f.reason}\n" for f in bugs), argv)
    sys.stderr.write(f"tiltwing: internal error while drawing {', '.join(f.name for f in bugs)}\n"
                     f"tiltwing: this is a bug; the traceback is in {log or '(could not write the log)'}; "
                     f"the results in {nc} are complete\n")
    return EXIT_INTERNAL


def _files_line(out: Path, files) -> str:
    names = [str(Path(f).relative_to(out)) if Path(f).is_relative_to(out) else str(f) for f in files]
    return f"files written to {out}/: {', '.join(names)}\n"


def _criteria(ds, scenario, stream) -> list:
    """The Table 1 criteria of a free flight flown by the controller: met, or which were not and by how much.
    Returns those missed."""
    from .api import judge
    from .mission import criteria

    missed = judge(ds, scenario)
    if scenario.rig.mode != "free" or scenario.rig.collective != "controller" or not scenario.rig.controller_enabled:
        return missed
    results = criteria(ds, scenario)
    if not results:
        stream.write("mission criteria: none judged (the run ends before the climb; tiltwing.mission)\n")
    elif not missed:
        stream.write(f"mission criteria: all {len(results)} met (tiltwing.mission)\n")
    else:
        stream.write(f"mission criteria: {len(missed)} of {len(results)} NOT MET:\n")
        for c in missed:
            stream.write(f"  {c.line()}\n")
    return missed


def _fmt(x: float, spec: str) -> str:
    """Format without a negative zero (-0.0 kt reads as a sign of something)."""
    text = format(x, spec)
    return text.replace("-", " ", 1) if text.strip().startswith("-") and float(text) == 0 else text


def summary(ds, wall: float, stream) -> None:
    import numpy as np

    t = ds.time.values

    def at(name, when):
        return float(np.interp(when, t, ds[name].values))

    sim_t = float(t[-1])
    rate = f" ({sim_t / wall:.1f} x real time)" if wall > 0 else ""
    lines = [
        f"simulated {sim_t:.2f} s in {wall:.2f} s of wall time{rate}",
        f"altitude at 12 s: {_fmt(at('altitude_ft', 12.0), '8.1f')} ft" if sim_t >= 12.0 else None,
        f"peak thrust:      {_fmt(float(ds.thrust.max()) / 1e3, '8.2f')} kN at {float(t[int(np.argmax(ds.thrust.values))]):.2f} s",
        f"speed at the end: {_fmt(float(ds.speed_kt.values[-1]), '8.1f')} kt",
        f"altitude at end:  {_fmt(float(ds.altitude_ft.values[-1]), '8.1f')} ft",
        f"wing tilt at end: {_fmt(float(ds.tilt.values[-1]), '8.1f')} deg",
    ]
    stream.write("\n".join(x for x in lines if x) + "\n")


#: what makes a netCDF file a tiltwing results file (results.dataset_rows names)
RESULTS_VARIABLES = ("altitude_ft", "speed_kt", "tilt", "thrust", "flap")


def _results_problem(ds) -> str | None:
    missing = [v for v in RESULTS_VARIABLES if v not in ds.variables]
    if "time" not in ds.dims or missing:
        return (f"not a tiltwing results file (written by 'tiltwing fly'): missing "
                f"{', '.join(missing) if missing else 'the time dimension'}")
    if ds.sizes.get("time", 0) == 0:
        return f"the results file holds no records (reason: {ds.attrs.get('reason', '?')})"
    return None


def cmd_plot(args) -> int:
    import xarray as xr

    from .outpaths import OutputError, ensure_folder
    from .plots import write_figures

    p = Path(args.results)
    if not p.exists():
        return _fail_input(f"{_printable(str(p))}: no such results file")
    if p.is_dir():
        return _fail_input(f"{_printable(str(p))}: is a folder; give the results file, e.g. {p / 'results.nc'}")
    try:
        ds = xr.load_dataset(p, engine="h5netcdf")
    except Exception as e:
        if _debug():
            raise
        return _fail_input(f"{p}: cannot read the results file (not netCDF-4, or damaged): {_one_line(e)}")
    problem = _results_problem(ds)
    if problem:
        return _fail_input(f"{p}: {problem}")
    if not int(ds.attrs.get("complete", 1)):
        sys.stderr.write(f"tiltwing: note: {p} is a partial run ({ds.attrs.get('reason', '?')}), "
                         f"up to t = {float(ds.time[-1]):.2f} s\n")
    try:
        out = ensure_folder(Path(args.out) if args.out else p.parent, "--out" if args.out else "the results folder")
        made = write_figures(ds, out)
    except OutputError as e:
        return _fail(str(e), e.code)
    except OSError as e:
        from .atomic_files import write_error

        return _fail(f"cannot write the figures: {_one_line(e)}", EXIT_WRITE if write_error(e) else EXIT_INPUT)
    for m in made:
        print(m)
    return EXIT_OK


def cmd_config(args) -> int:
    from .config import default_aircraft_toml, default_scenario_toml
    from .outpaths import OutputError, prepare_file, write_text

    text = default_aircraft_toml() if args.kind == "aircraft" else default_scenario_toml()
    if not args.output:
        sys.stdout.write(text)
        return EXIT_OK
    try:
        write_text(prepare_file(Path(args.output), args.overwrite, "-o"), text, "-o")
    except OutputError as e:
        return _fail(str(e), e.code)
    sys.stderr.write(f"tiltwing: wrote the packaged {args.kind} file to {args.output}\n")
    return EXIT_OK


def cmd_sweep(args) -> int:
    """``tiltwing sweep``: flight sweeps on Dask (tiltwing/sweep/command.py)."""
    from .sweep.command import run_command

    return run_command(args)


def _positive(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number > 0, got {text!r}") from None
    if not v > 0 or v == float("inf"):
        raise argparse.ArgumentTypeError(f"expected a number > 0, got {text!r}")
    return v


EXAMPLES = """examples:
  tiltwing fly                                  the paper's flight (30 s) into ./out
  tiltwing config scenario -o my_flight.toml    copy the packaged scenario, then edit it
  tiltwing fly --scenario my_flight.toml --out run1 --csv
  tiltwing plot run1/results.nc                 redraw the figures (also of a partial or a live run)
  python -c "import tiltwing; print(tiltwing.simulate(None, {'solver': {'end_time_s': 3.0}}))"
"""


def _epilog() -> str:
    codes = "\n".join(f"  {code:<4d}{text}" for code, text in EXIT_CODES.items())
    return f"{EXAMPLES}\nexit codes (docs/reliability.md):\n{codes}\n"


def cmd_compile(args) -> int:
    """Compile the flight's kernels into the on-disk cache (the install step of ``make``). With an empty cache,
    in stages, each in its own process (tiltwing.precompile: the peak memory is the largest stage's, not the
    whole flight's); then, or with a filled cache, a 0.05 s flight of the packaged scenario through simulate()
    here, so every kernel a flight loads is compiled once, here."""
    from . import _cache

    t0 = time.perf_counter()
    cached = _cache.kernels_cached()  # another checkout of the same sources may have filled the cache
    staged = not cached and _cache.CACHE_DIR is not None and _cache.uses_locator()
    if staged:
        from .precompile import run_stages

        run_stages()
    else:
        from .api import simulate

        simulate(None, {"solver": {"end_time_s": 0.05}}, check=False)
    where = _cache.CACHE_DIR or "memory only (no writable cache folder: every start compiles again)"
    done = ("compiled stage by stage, each in its own process (all" if staged
            else "were in the cache already (loaded" if cached else "compiled (or loaded")
    print(f"tiltwing: the flight's kernels {done} in {time.perf_counter() - t0:.0f} s); cache: {where}")
    return EXIT_OK


def parser() -> argparse.ArgumentParser:
    from . import __version__

    ap = argparse.ArgumentParser(prog="tiltwing", description="Tilt-wing rotorcraft dynamics (AIAA 92-0487).",
                                 epilog=_epilog(), formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--version", action="version", version=f"tiltwing {__version__}")
    sub = ap.add_subparsers(dest="command", required=True)
    f = sub.add_parser("fly", help="fly a scenario (default: the paper's flight on the reference aircraft)",
                       epilog=_epilog(), formatter_class=argparse.RawDescriptionHelpFormatter)
    f.add_argument("--aircraft", help="aircraft TOML file (default: the packaged reference aircraft)")
    f.add_argument("--scenario", help="scenario TOML file, or a packaged one by name: paper_flight (the "
                   "default: the paper's Table 1), round_trip (take-off to landing, docs/mission.md)")
    f.add_argument("--out", default="out", help="output folder (default: out)")
    f.add_argument("--overwrite", action="store_true", help="replace an existing results file")
    f.add_argument("--csv", action="store_true", help="also write results.csv")
    f.add_argument("--no-plots", action="store_true", help="do not draw the figures")
    f.add_argument("--quiet", action="store_true", help="no progress bar")
    f.add_argument("--chunk-s", type=_positive, default=1.0, metavar="S",
                   help="simulated seconds between health checks and writes of the results file (default 1.0; "
                        "the same chunks give the same results bit for bit)")
    f.set_defaults(fn=cmd_fly)
    p = sub.add_parser("plot", help="redraw the figures from a results file")
    p.add_argument("results", help="results.nc written by 'tiltwing fly'")
    p.add_argument("--out", help="folder for the figures (default: beside the results)")
    p.set_defaults(fn=cmd_plot)
    from .animate import add_parser as add_animate

    add_animate(sub, _positive)
    c = sub.add_parser("config", help="print or write the packaged default aircraft or scenario file")
    c.add_argument("kind", choices=["aircraft", "scenario"])
    c.add_argument("-o", "--output", help="write to this file instead of standard output")
    c.add_argument("--overwrite", action="store_true")
    c.set_defaults(fn=cmd_config)
    w = sub.add_parser("sweep", help="fly a sweep of cases on Dask (grid, list or random samples; docs/sweep.md)")
    w.add_argument("sweep", help="sweep TOML file")
    w.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler, tcp://host:port "
                   "(default: a LocalCluster on this machine)")
    w.add_argument("--workers", type=int, metavar="N", help="worker processes of the LocalCluster (default: cores)")
    w.add_argument("--out", metavar="DIR", help="output folder (default: sweep-<file name>); a rerun into the same "
                   "folder flies only the missing cases")
    w.add_argument("--no-plots", action="store_true", help="do not draw the summary figures")
    w.add_argument("--quiet", action="store_true", help="no progress bar")
    w.set_defaults(fn=cmd_sweep)
    k = sub.add_parser("compile", help="compile the flight's kernels into the on-disk cache (make does it at "
                       "install, so that the first flight only loads them)")
    k.set_defaults(fn=cmd_compile)
    from .cli_analysis import add_parsers  # trim, corridor, modes (issue 11); each sets its own fn

    add_parsers(sub)
    return ap


def _write_error(e: OSError) -> bool:
    from .atomic_files import write_error

    return write_error(e)


def _silence_stdout() -> None:
    """After a failed write to stdout, point it at /dev/null so that Python's own flush at exit stays quiet."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):
        pass


def _without_dask() -> None:
    """Mark Dask as absent in a command's own process that makes no Dask arrays (every command but sweep).

    xarray looks for Dask the first time it builds a Variable (its duck-array check imports dask.array) and
    when it writes a file (the scheduler's write lock imports distributed): 1.5-2 s of the command's 5, for
    arrays that are all NumPy. Only when main() runs as the process's command (argv None) and Dask is not
    yet imported, so an in-process caller (a test, a notebook) keeps its Dask."""
    if "dask" not in sys.modules:
        sys.modules["dask"] = None  # import dask now raises ImportError, which xarray takes as "not installed"


def main(argv=None) -> int:
    as_command = argv is None
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        args = parser().parse_args(argv)
        args.argv = argv
        if as_command and args.fn is not cmd_sweep:
            _without_dask()
        code = args.fn(args)
        sys.stdout.flush()  # here, not at exit, where a failure could only be ignored
        return code
    except OSError as e:  # the commands handle their files: this is standard output (full disk, closed pipe)
        if not (isinstance(e, BrokenPipeError) or _write_error(e)):
            raise
        _silence_stdout()
        sys.stderr.write(f"tiltwing: error: cannot write the standard output: {e.strerror or e}\n")
        return EXIT_WRITE
    except Interrupted as e:
        sys.stderr.write(f"\ntiltwing: {e.reason}\n")
        return e.exit_code
    except KeyboardInterrupt:
        sys.stderr.write("\ntiltwing: interrupted\n")
        return EXIT_INTERRUPT


if __name__ == "__main__":
    sys.exit(main())
