"""Signals during a run: SIGINT (Ctrl-C), SIGTERM, SIGHUP (the terminal closed) and SIGQUIT (Ctrl-\\) stop it
cleanly; SIGXFSZ (a file-size limit, ``ulimit -f``) is ignored so that the write fails with an error the
run can report (exit code 5) instead of killing the process.

``SignalGuard`` makes these signals raise ``Interrupted`` (a KeyboardInterrupt) in the main thread, except
inside ``critical()`` sections (one chunk: advance, checks, writing the results file), where the signal is held
and raised when the section ends, so a file is never left half-written. Exit code of a stop: 128 + the signal
number (129 SIGHUP, 130 SIGINT, 131 SIGQUIT, 143 SIGTERM).
"""

from __future__ import annotations

import contextlib
import signal


class Interrupted(KeyboardInterrupt):
    """A run stopped by SIGINT (Ctrl-C), SIGTERM, SIGHUP or SIGQUIT; raised by SignalGuard's handler."""

    def __init__(self, signum: int):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum

    @property
    def reason(self) -> str:
        if self.signum == signal.SIGINT:
            return "interrupted (SIGINT)"
        if self.signum == signal.SIGTERM:
            return "terminated (SIGTERM)"
        if self.signum == getattr(signal, "SIGHUP", None):
            return "hung up (SIGHUP)"
        if self.signum == getattr(signal, "SIGQUIT", None):
            return "quit (SIGQUIT)"
        return f"stopped ({signal.Signals(self.signum).name})"

    @property
    def exit_code(self) -> int:
        return 128 + int(self.signum)


class SignalGuard:
    """SIGINT, SIGTERM, SIGHUP and SIGQUIT raise Interrupted in the main loop, except inside ``critical()`` sections (one chunk:
    advance, checks, writing the results file), where the signal is held and raised when the section ends, so
    the file is never left half-written. A context manager; restores the previous handlers on exit."""

    SIGNALS = tuple(getattr(signal, n) for n in ("SIGINT", "SIGTERM", "SIGHUP", "SIGQUIT") if hasattr(signal, n))
    IGNORED = tuple(getattr(signal, n) for n in ("SIGXFSZ",) if hasattr(signal, n))

    def __init__(self):
        self._depth = 0
        self.pending: int | None = None
        self._old: dict = {}

    def _handler(self, signum, frame):
        if self._depth > 0:
            if self.pending is None:
                self.pending = signum
            return
        raise Interrupted(signum)

    def __enter__(self) -> SignalGuard:
        try:
            for s in self.SIGNALS:
                self._old[s] = signal.signal(s, self._handler)
            for s in self.IGNORED:
                self._old[s] = signal.signal(s, signal.SIG_IGN)
        except ValueError:  # not the main thread: leave the handlers alone
            self._old = {}
        return self

    def __exit__(self, *exc) -> None:
        for s, h in self._old.items():
            signal.signal(s, h)
        self._old = {}

    @contextlib.contextmanager
    def critical(self, raise_pending: bool = True):
        self._depth += 1
        try:
            yield
        finally:
            self._depth -= 1
        if raise_pending and self._depth == 0 and self.pending is not None:
            s, self.pending = self.pending, None
            raise Interrupted(s)
