"""The figures of ``tiltwing fly`` drawn beside the command's own work, and each figure's failure reported alone.

``FigureJob(ds, out)`` is started once the results file is complete: where a CPU is free (os.fork exists and
the load average is at most the CPU count minus one) it forks one process that draws a share of plots.FIGURES
from the results in memory (a results_table.Table, or any Dataset), while this process prints the summary, writes the CSV and then draws the other
share; elsewhere this process draws them all, after the summary. ``finish()`` returns (the figures written, the
failures): a figure that fails (a bug, a full disk) is named with its reason, its partial file removed, and
the other figures are still drawn; the results file is never touched. The forked process draws only: it
resets the stop signals to their default (Ctrl-C reaches the whole process group and ends it; this process
handles its own), never touches the results file, and leaves with os._exit (no exit handlers: the parent's
open HDF5 and Numba state are not its own). If it dies, the figures it had not reported are failures.

The shares balance the drawing time measured on the paper's flight (docs/performance.md): the dashboard and
Figure 6 in the forked process, Figures 4 and 5 and the disk in this one. The figures are the same bytes
whichever process draws them (tests/mission/test_command_outputs.py).
"""

from __future__ import annotations

import json
import os
import signal
import traceback
from dataclasses import dataclass
from pathlib import Path

#: the figures the forked process draws (plots.FIGURES names); this process draws the rest
FORKED_SHARE = ("dashboard.png", "fig6_flap.png")


@dataclass
class Failure:
    """A figure not written: its file name, a one-line reason, whether it was a write error (full disk, file-size
    limit, no permission: exit code 5) or a bug (exit code 1), and the traceback."""

    name: str
    reason: str
    write: bool
    trace: str


def idle_core() -> bool:
    """Whether a second process would find a CPU of its own: os.fork, more than one CPU, and a load average of
    at most the CPU count minus one."""
    if not hasattr(os, "fork"):
        return False
    try:
        n = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        n = os.cpu_count() or 1
    try:
        load = os.getloadavg()[0]
    except OSError:
        return False
    return n > 1 and load <= n - 1


def draw(ds, out: Path, names) -> tuple[list[Path], list[Failure]]:
    """Draw the figures ``names`` of ``ds`` into ``out``, each on its own: (written, failures)."""
    from .atomic_files import write_error
    from .plots import write_figure

    made, failed = [], []
    for name in names:
        try:
            made.append(write_figure(ds, out, name))
        except Exception as e:  # noqa: BLE001 -- reported, and the other figures still drawn
            text = " ".join(str(e).split())
            failed.append(Failure(name, f"{type(e).__name__}: {text}" if text else type(e).__name__,
                                  isinstance(e, OSError) and write_error(e), traceback.format_exc()))
    return made, failed


class FigureJob:
    """The figures of ``ds`` into ``out``: forked at construction where a core is free, collected by finish()."""

    def __init__(self, ds, out: Path, fork: bool | None = None):
        from .plots import FIGURES

        self.ds, self.out = ds, Path(out)
        names = [name for name, _draw, _dpi in FIGURES]
        self.pid = self.fd = None
        if idle_core() if fork is None else fork:
            forked = [n for n in names if n in FORKED_SHARE]
            self.here = [n for n in names if n not in FORKED_SHARE]
            self.there = forked
            self._fork(forked)
        else:
            self.here, self.there = names, []

    def _fork(self, names) -> None:
        r, w = os.pipe()
        pid = os.fork()
        if pid == 0:  # the drawing process
            code = 1
            try:
                os.close(r)
                for s in ("SIGINT", "SIGTERM", "SIGHUP", "SIGQUIT"):
                    if hasattr(signal, s):
                        signal.signal(getattr(signal, s), signal.SIG_DFL)
                made, failed = draw(self.ds, self.out, names)
                report = dict(made=[str(p) for p in made], failed=[f.__dict__ for f in failed])
                data = json.dumps(report).encode()
                while data:
                    data = data[os.write(w, data):]
                code = 0
            finally:
                os._exit(code)
        os.close(w)
        self.pid, self.fd = pid, r

    def _collect(self) -> tuple[list[Path], list[Failure]]:
        chunks = []
        while True:
            b = os.read(self.fd, 1 << 16)
            if not b:
                break
            chunks.append(b)
        os.close(self.fd)
        self.fd = None
        _, status = os.waitpid(self.pid, 0)
        self.pid = None
        try:
            report = json.loads(b"".join(chunks))
            return [Path(p) for p in report["made"]], [Failure(**f) for f in report["failed"]]
        except (ValueError, KeyError, TypeError):
            why = (f"killed by signal {os.WTERMSIG(status)}" if os.WIFSIGNALED(status)
                   else f"exit status {os.WEXITSTATUS(status)}")
            return [], [Failure(n, f"the drawing process ended without drawing it ({why})", False, "")
                        for n in self.there]

    def finish(self) -> tuple[list[Path], list[Failure]]:
        """Draw this process's share, wait for the forked one: (figures written, in FIGURES order; failures).
        Interrupted (a stop signal), it stops the forked process first."""
        from .plots import FIGURES

        try:
            made, failed = draw(self.ds, self.out, self.here)
            if self.pid is not None:
                more, more_failed = self._collect()
                made, failed = made + more, failed + more_failed
        except BaseException:
            self.cancel()
            raise
        order = {name: i for i, (name, _d, _dpi) in enumerate(FIGURES)}
        return sorted(made, key=lambda p: order.get(p.name, 0)), sorted(failed, key=lambda f: order.get(f.name, 0))

    def cancel(self) -> None:
        """Stop the forked process (the command is stopping) and reap it."""
        if self.pid is not None:
            try:
                os.kill(self.pid, signal.SIGTERM)
                os.waitpid(self.pid, 0)
            except OSError:
                pass
            self.pid = None
        if self.fd is not None:
            try:
                os.close(self.fd)
            except OSError:
                pass
            self.fd = None
