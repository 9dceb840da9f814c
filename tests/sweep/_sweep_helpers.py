"""Helpers of the sweep tests: a small sweep (3 short flights) and its serial reference."""

from __future__ import annotations

import copy
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

VENV_BIN = Path(sys.executable).parent

#: 3 flights of 2.5 s (spin-up): differ in rotor speed, so in power, flap and thrust
SMALL = {
    "base": {"scenario": {"solver": {"end_time_s": 2.5}}},
    "grid": {"scenario.spin_up.rotor_speed_rad_s": [36.0, 40.0, 44.0]},
    "metrics": {"names": ["peak_thrust_N", "peak_power_W", "peak_flap_deg", "final_altitude_ft",
                          "peak_section_alpha_deg"], "keep_histories": True},
}


def small_spec(**changes):
    from tiltwing.sweep import spec_from_dict

    d = copy.deepcopy(SMALL)
    d.update(changes)
    return spec_from_dict(d)


def assert_same_as_serial(ds, histories, serial_reference):
    """The sweep's metrics and histories equal the serial simulate() runs bit for bit."""
    spec, runs, metrics = serial_reference
    assert list(ds.status.values) == ["ok"] * spec.n
    for m in spec.metrics:
        got = ds[m].values
        want = np.array([r[m] for r in metrics])
        assert np.array_equal(got, want, equal_nan=True), (m, got, want)
        assert ds[m].attrs["units"]
    assert np.array_equal(ds["scenario.spin_up.rotor_speed_rad_s"].values, [36.0, 40.0, 44.0])
    for i, ref in enumerate(runs):
        h = histories.sel(case=i)
        for name, var in ref.data_vars.items():
            a, b = h[name].values, var.values
            assert a.shape == b.shape and a.tobytes() == b.tobytes(), name


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start(cmd: list[str], log: Path) -> subprocess.Popen:
    f = open(log, "w")
    return subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, start_new_session=True)


def stop(p: subprocess.Popen) -> None:
    """End a process we started (its own session: the process group is only it and its children)."""
    if p.poll() is None:
        try:
            os.killpg(p.pid, signal.SIGTERM)
            p.wait(10)
        except (ProcessLookupError, subprocess.TimeoutExpired):
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            p.wait(10)


def wait_workers(address: str, n: int, timeout: float = 60.0) -> None:
    from distributed import Client

    with Client(address, timeout="30s") as c:
        c.wait_for_workers(n, timeout=timeout)


def wait_until(pred, timeout: float, what: str) -> None:
    t0 = time.monotonic()
    while not pred():
        if time.monotonic() - t0 > timeout:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.05)
