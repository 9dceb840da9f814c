"""``tiltwing sweep SWEEP.toml [--scheduler ADDRESS] [--workers N] [--out DIR]`` (wired in tiltwing.cli).

Exit codes as ``tiltwing fly``: 0 every case ok; 2 a bad sweep file (nothing runs), a bad option or an
unreachable scheduler; 3 the sweep finished but some cases are not ok (failed, refused, timeout: listed,
and in sweep.nc); 1 an internal error; 130 / 143 interrupted (the finished cases are kept in DIR/cases/, a
rerun flies only the others).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path


def _progress_class():
    from ..cli import Progress

    class SweepProgress(Progress):
        """The fly command's bar, over cases: done / total, not-ok count, wall time."""

        def __init__(self, stream=sys.stderr, width: int = 30):
            super().__init__(1.0, stream=stream, width=width)

        def __call__(self, done: int, total: int, bad: int) -> None:
            frac = done / total if total else 1.0
            wall = time.perf_counter() - self.t0
            bar = "#" * int(frac * self.width) + "-" * (self.width - int(frac * self.width))
            self.stream.write(f"\r[{bar}] {done:5d} / {total} cases   {bad} not ok   wall {wall:6.1f} s")
            self.stream.flush()
            self.drawn = True

    return SweepProgress


def run_command(args) -> int:
    from ..cli import EXIT_INTERNAL, EXIT_NUMERICAL, EXIT_OK, Interrupted, SignalGuard, _debug, \
        _fail_input, _one_line, _write_error_log
    from ..config import ConfigError
    from .spec import load_sweep

    try:
        spec = load_sweep(args.sweep)
    except ConfigError as e:
        return _fail_input(str(e))
    if args.workers is not None and args.workers < 1:
        return _fail_input(f"--workers {args.workers}: expected an integer >= 1")
    out = Path(args.out) if args.out else Path(f"sweep-{Path(args.sweep).stem}")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        return _fail_input(f"--out {out}: cannot create the output folder: {e.strerror or e}")
    progress = None if args.quiet else _progress_class()()

    def note(text):
        progress.note(text) if progress is not None else sys.stderr.write(text + "\n")

    from .engine import RESULTS_FILE, run_sweep

    with SignalGuard() as guard:  # noqa: F841  (SIGTERM becomes Interrupted: the cluster is closed cleanly)
        try:
            try:
                ds = run_sweep(spec, workers=args.workers, out=out, progress=progress, scheduler=args.scheduler,
                               note=note)
            except (OSError, TimeoutError) as e:
                if args.scheduler and "connect" in str(e).lower() or isinstance(e, TimeoutError):
                    if progress is not None:
                        progress.close()
                    return _fail_input(f"--scheduler {args.scheduler}: cannot connect: {_one_line(e)}")
                raise
        except Interrupted as e:
            if progress is not None:
                progress.close()
            sys.stderr.write(f"\ntiltwing: {e.reason}; the finished cases are kept in {out / 'cases'}; "
                             f"rerun the same command to fly the others\n")
            return e.exit_code
        except KeyboardInterrupt:
            if progress is not None:
                progress.close()
            sys.stderr.write(f"\ntiltwing: interrupted; the finished cases are kept in {out / 'cases'}\n")
            return 130
        except Exception as e:
            if _debug():
                raise
            if progress is not None:
                progress.close()
            log = _write_error_log(out, e, getattr(args, "argv", None) or sys.argv[1:])
            sys.stderr.write(f"tiltwing: internal error: {_one_line(e)}\n"
                             f"tiltwing: this is a bug; the traceback is in {log or '(could not write the log)'}\n")
            return EXIT_INTERNAL
    if progress is not None:
        progress.close()
    from .report import failed_table, write_figures

    made = []
    if not args.no_plots:
        try:
            made = write_figures(ds, out)
        except Exception as e:  # the results are written; a figure problem is not fatal
            sys.stderr.write(f"tiltwing: warning: could not draw the sweep figures: {_one_line(e)}\n")
    n_ok = int(ds.attrs["n_ok"])
    sys.stdout.write(f"{spec.n} cases: {n_ok} ok, {ds.attrs['n_failed']} failed, {ds.attrs['n_refused']} refused, "
                     f"{ds.attrs['n_timeout']} timed out; flown now {ds.attrs['n_run']}, from an earlier run "
                     f"{ds.attrs['n_reused']}\n")
    sys.stdout.write(f"results: {out / RESULTS_FILE}" + (f", figures: {', '.join(str(m) for m in made)}" if made
                                                          else "") + "\n")
    if n_ok < spec.n:
        sys.stdout.write(failed_table(ds) + "\n")
        return EXIT_NUMERICAL
    return EXIT_OK
