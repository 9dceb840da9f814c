"""Nothing lost: interrupted, killed, failing and crashing runs leave a readable results file saying why;
a complete run says complete=1; the same inputs give the same results bit for bit."""

from __future__ import annotations

import re
import signal

import numpy as np
import pytest
import xarray as xr
from conftest import FAILING_AIRCRAFT, FAILING_SCENARIO, SLOW_FLIGHT, Running, cli, cli_unchecked, write

from tiltwing.config import load_aircraft, load_scenario, scenario_from_dict
from tiltwing.results import REASON_RUNNING
from tiltwing.timeloop import simulate

RECORDS_PER_CHUNK = 100  # 1 s chunks, 0.01 s output step


def load(path):
    return xr.load_dataset(path, engine="h5netcdf")


def scenario_dict(**solver):
    d = load_scenario().model_dump(mode="json", exclude_none=True)
    d["solver"].update(solver)
    return d


def toml_of(d) -> str:
    import tomli_w

    return tomli_w.dumps(d)


@pytest.fixture(scope="module")
def reference_slow():
    """The first 3 s of SLOW_FLIGHT in-process: the same chunks as the subprocess runs, so the same bits."""
    return simulate(load_aircraft(), scenario_from_dict(scenario_dict(step_s=0.0005, end_time_s=3.0)))


def assert_partial(ds, reason, reference):
    assert int(ds.attrs["complete"]) == 0
    assert ds.attrs["reason"] == reason
    n = ds.sizes["time"]
    assert n >= RECORDS_PER_CHUNK and n % RECORDS_PER_CHUNK == 0, n  # whole chunks only
    assert np.all(np.diff(ds.time.values) > 0)
    assert ds.attrs["simulated_time_s"] == float(ds.time[-1])
    for name, v in ds.data_vars.items():
        assert np.all(np.isfinite(v.values)), name
    m = reference.sizes["time"] - 1  # the reference's last record closes its run
    k = min(n, m)
    for name in reference.variables:  # the prefix is the same, bit for bit, as an uninterrupted run
        assert np.array_equal(ds[name].values[:k], reference[name].values[:k]), name


@pytest.mark.parametrize("sig, code, reason", [
    (signal.SIGINT, 130, "interrupted (SIGINT)"),
    (signal.SIGTERM, 143, "terminated (SIGTERM)"),
])
def test_signal_part_way(tmp_path, reference_slow, sig, code, reason):
    s = write(tmp_path / "s.toml", SLOW_FLIGHT)
    run = Running("fly", "--scenario", s, "--out", tmp_path / "o", "--no-plots")
    run.wait_for_chunks(1)
    run.p.send_signal(sig)
    rc, err = run.finish()
    assert rc == code, err
    assert "Traceback" not in err and reason in err
    ds = load(tmp_path / "o" / "results.nc")
    assert_partial(ds, reason, reference_slow)
    assert ds.sizes["time"] < 3000  # stopped part-way
    assert f"results up to t = {float(ds.time[-1]):.2f} s" in err


def test_sigkill_leaves_a_readable_file(tmp_path, reference_slow):
    """No handler can run on SIGKILL: the file is as flushed after the last chunk written."""
    s = write(tmp_path / "s.toml", SLOW_FLIGHT)
    run = Running("fly", "--scenario", s, "--out", tmp_path / "o", "--no-plots")
    run.wait_for_chunks(2)
    run.p.send_signal(signal.SIGKILL)
    rc, _ = run.finish()
    assert rc == -signal.SIGKILL
    assert_partial(load(tmp_path / "o" / "results.nc"), REASON_RUNNING, reference_slow)


def test_numerical_failure(tmp_path):
    a = write(tmp_path / "a.toml", FAILING_AIRCRAFT)
    s = write(tmp_path / "s.toml", FAILING_SCENARIO)
    refused = cli("fly", "--aircraft", a, "--scenario", s, "--out", tmp_path / "refused", "--no-plots", "--quiet")
    assert refused.returncode == 2 and "rotor.stop_stiffness_N_m_per_rad" in refused.stderr  # config refuses it
    r = cli_unchecked("fly", "--aircraft", a, "--scenario", s, "--out", tmp_path / "o", "--no-plots", "--quiet")
    assert r.returncode == 3, r.stderr
    assert "Traceback" not in r.stderr
    m = re.search(r"numerical failure at t = (\d+\.\d+) s \(phase (\w+)\): (\S+): non-finite state", r.stderr)
    assert m, r.stderr
    t_fail, phase, quantity = float(m.group(1)), m.group(2), m.group(3)
    assert phase == "climb" and 6.0 < t_fail < 7.0
    assert "fastest growth" in r.stderr
    ds = load(tmp_path / "o" / "results.nc")
    assert int(ds.attrs["complete"]) == 0 and ds.attrs["reason"].startswith("numerical failure: at t = ")
    assert ds.attrs["failure_phase"] == phase and ds.attrs["failure_quantity"] == quantity
    assert ds.attrs["failure_time_s"] == pytest.approx(t_fail, abs=5e-4)
    t = ds.time.values
    assert t[-1] <= t_fail and t_fail - t[-1] <= 0.01 + 1e-9  # the data up to the failure is on disk
    assert t[0] == 0.0 and len(t) == round(t[-1] / 0.01) + 1
    assert all(np.all(np.isfinite(v.values)) for v in ds.data_vars.values())


def test_crash_in_the_run_exit_1_with_log(tmp_path, run_main, monkeypatch):
    """A bug in the run loop: exit 1, a short message, the traceback in the log, the results kept."""
    import tiltwing.health as health

    calls = {"n": 0}
    real = health.Monitor.check

    def buggy(self, sim, i0, i1, status):
        calls["n"] += 1
        if calls["n"] == 3:
            raise ZeroDivisionError("injected bug")
        return real(self, sim, i0, i1, status)

    monkeypatch.setattr(health.Monitor, "check", buggy)
    s = write(tmp_path / "s.toml", toml_of(scenario_dict(end_time_s=5.0)))
    rc, _, err = run_main("fly", "--scenario", s, "--out", tmp_path / "o", "--quiet", "--no-plots")
    assert rc == 1
    assert "Traceback" not in err and "internal error: ZeroDivisionError: injected bug" in err
    log = (tmp_path / "o" / "tiltwing-error.log").read_text()
    assert "Traceback" in log and "ZeroDivisionError: injected bug" in log and "buggy" in log
    ds = load(tmp_path / "o" / "results.nc")
    assert int(ds.attrs["complete"]) == 0 and ds.attrs["reason"] == "crashed: ZeroDivisionError: injected bug"
    assert ds.sizes["time"] == 2 * RECORDS_PER_CHUNK


def test_simulation_bugs_are_not_hidden(tmp_path, run_main, monkeypatch):
    """TILTWING_DEBUG=1 lets the exception through (developers get the traceback)."""
    from tiltwing.timeloop import Simulation

    monkeypatch.setattr(Simulation, "warm_up", lambda sim: 1 / 0)
    monkeypatch.setenv("TILTWING_DEBUG", "1")
    s = write(tmp_path / "s.toml", toml_of(scenario_dict(end_time_s=1.0)))
    from tiltwing import cli as cli_mod

    with pytest.raises(ZeroDivisionError):
        cli_mod.main(["fly", "--scenario", str(s), "--out", str(tmp_path / "o"), "--quiet", "--no-plots"])


def test_complete_run_and_determinism(tmp_path, run_main):
    """Two runs of the same inputs (through the CLI, streamed to disk) and the library's simulate(): the
    same variables, units, long names and values, bit for bit; complete=1."""
    d = scenario_dict(end_time_s=7.0)  # spin-up, then the controller in the climb (and its thrust warning)
    s = write(tmp_path / "s.toml", toml_of(d))
    files = []
    for k in range(2):
        rc, out, err = run_main("fly", "--scenario", s, "--out", tmp_path / f"o{k}", "--quiet", "--no-plots")
        assert rc == 0, err
        files.append(load(tmp_path / f"o{k}" / "results.nc"))
    a, b = files
    ref = simulate(load_aircraft(), scenario_from_dict(d))
    assert list(a.data_vars) == list(ref.data_vars) and set(a.variables) == set(ref.variables)
    for name in ref.variables:
        for x in (a, b):
            assert x[name].dims == ref[name].dims and x[name].dtype == ref[name].dtype, name
            assert x[name].attrs["units"] == ref[name].attrs["units"], name
            assert x[name].attrs["long_name"] == ref[name].attrs["long_name"], name
            assert np.array_equal(x[name].values, ref[name].values), name
    assert int(a.attrs["complete"]) == 1 and a.attrs["reason"] == "completed" and a.attrs["status"] == "ok"
    assert a.attrs["scenario_toml"] == b.attrs["scenario_toml"] == ref.attrs["scenario_toml"]
    n = int(a.attrs["n_warnings"])  # the paper's climb holds the thrust command at its limit for a while
    assert n == int(b.attrs["n_warnings"]) and a.attrs["warnings"] == b.attrs["warnings"]
    assert err.count("tiltwing: warning: ") == min(n, 5 * 4)


def test_overwrite(tmp_path, run_main):
    s = write(tmp_path / "s.toml", toml_of(scenario_dict(end_time_s=1.0)))
    out = tmp_path / "o"
    assert run_main("fly", "--scenario", s, "--out", out, "--quiet", "--no-plots")[0] == 0
    rc, _, err = run_main("fly", "--scenario", s, "--out", out, "--quiet", "--no-plots")
    assert rc == 2 and "exists" in err
    assert run_main("fly", "--scenario", s, "--out", out, "--quiet", "--no-plots", "--overwrite")[0] == 0
    assert int(load(out / "results.nc").attrs["complete"]) == 1


def test_plot_a_partial_file(tmp_path, run_main, unchecked_steps):
    """`tiltwing plot` draws a partial (failed) run, noting it is partial."""
    a = write(tmp_path / "a.toml", FAILING_AIRCRAFT)
    s = write(tmp_path / "s.toml", FAILING_SCENARIO)
    assert run_main("fly", "--aircraft", a, "--scenario", s, "--out", tmp_path / "o", "--quiet")[0] == 3
    rc, out, err = run_main("plot", tmp_path / "o" / "results.nc")
    assert rc == 0 and "partial run (numerical failure" in err and ".png" in out
