"""Helpers of the reliability tests: run the CLI (in-process or as a subprocess), write input files."""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

HERE = Path(__file__).parent
sys.path.insert(0, str(HERE))  # _fuzz

#: the paper's flight at half the step (twice the wall time), so that a signal lands well inside the run
SLOW_FLIGHT = """
[solver]
step_s = 0.0005
"""

#: an injected numerical failure (docs/reliability.md): a flap stop far past the explicit step's stability limit
#: (h omega = 5.7, h c / I_beta = 325 at the 1 ms step it sets) with the up stop at 5 deg; the rotor is held at
#: speed from t = 0 (no spin-up on the droop stop), so the blades meet the up stop when the collective rises in
#: the climb and the explicit step diverges there (to a non-finite state; at the default 5 ms the flap runs past
#: the droop stop first). config refuses it (check_compatible), so it is flown with that check disabled
#: (UNCHECKED, cli_unchecked, unchecked_steps).
FAILING_AIRCRAFT = """
[rotor]
up_stop_deg = 5.0
stop_stiffness_N_m_per_rad = 1.0e10
stop_damping_N_m_s_per_rad = 1.0e8
"""
FAILING_SCENARIO = """
[solver]
step_s = 0.001

[rig]
rotor_speed = "held"
"""


#: ``python -c`` program: the CLI with config's explicit-step stability checks disabled
UNCHECKED = ("import sys, tiltwing.config.loading as L; L.step_rates = lambda a, s: {}; "
             "from tiltwing.cli import main; sys.exit(main(sys.argv[1:]))")


def env() -> dict:
    e = dict(os.environ)
    e.pop("TILTWING_DEBUG", None)
    e["PYTHONUNBUFFERED"] = "1"
    return e


def write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


def cli(*args, cwd=None, timeout=120) -> subprocess.CompletedProcess:
    """``python -m tiltwing.cli ARGS`` as a subprocess."""
    return subprocess.run([sys.executable, "-m", "tiltwing.cli", *map(str, args)], cwd=cwd, env=env(),
                          capture_output=True, text=True, timeout=timeout)


def cli_unchecked(*args, cwd=None, timeout=120) -> subprocess.CompletedProcess:
    """``cli`` with config's explicit-step stability checks disabled (to fly FAILING_AIRCRAFT)."""
    return subprocess.run([sys.executable, "-c", UNCHECKED, *map(str, args)], cwd=cwd, env=env(),
                          capture_output=True, text=True, timeout=timeout)


@pytest.fixture
def unchecked_steps(monkeypatch):
    """In-process: config's explicit-step stability checks disabled (to fly FAILING_AIRCRAFT)."""
    import tiltwing.config.loading as loading

    monkeypatch.setattr(loading, "step_rates", lambda a, s: {})


class Running:
    """A ``tiltwing fly`` subprocess whose stderr (the progress bar) is read by a thread."""

    def __init__(self, *args, cwd=None):
        self.p = subprocess.Popen([sys.executable, "-m", "tiltwing.cli", *map(str, args)], cwd=cwd, env=env(),
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        self.err = b""
        self._t = threading.Thread(target=self._read, daemon=True)
        self._t.start()

    def _read(self):
        while True:
            b = self.p.stderr.read1(4096) if hasattr(self.p.stderr, "read1") else self.p.stderr.read(1)
            if not b:
                return
            self.err += b

    def wait_for_chunks(self, n: int, timeout: float = 90.0) -> float:
        """Wait until the progress bar shows n chunks done (each is written to the file before it shows)."""
        t0 = time.monotonic()
        while time.monotonic() - t0 < timeout:
            text = self.err.decode(errors="replace")
            if f"t = {float(n):6.2f}" in text:
                return time.monotonic() - t0
            if self.p.poll() is not None:
                raise AssertionError(f"the run ended early (rc {self.p.returncode}): {text[-2000:]}")
            time.sleep(0.005)
        raise AssertionError(f"no progress after {timeout} s: {self.err[-2000:]!r}")

    def finish(self, timeout: float = 60.0) -> tuple[int, str]:
        rc = self.p.wait(timeout=timeout)
        self._t.join(timeout=5)
        return rc, self.err.decode(errors="replace")


@pytest.fixture
def run_main(capsys, monkeypatch):
    """cli.main(argv) in-process: returns (exit code, stdout, stderr)."""
    from tiltwing import cli as cli_mod

    monkeypatch.delenv("TILTWING_DEBUG", raising=False)

    def run(*argv):
        rc = cli_mod.main([str(a) for a in argv])
        out = capsys.readouterr()
        return rc, out.out, out.err

    return run
