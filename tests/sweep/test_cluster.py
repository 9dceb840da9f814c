"""Sweeps on real Dask clusters: a LocalCluster of 2 worker processes, and a scheduler and a worker started with
Dask's own command line (``dask scheduler``, ``dask worker``). Both equal serial simulate() runs bit for bit."""

from __future__ import annotations

import signal
import subprocess

import numpy as np
import pytest
import xarray as xr

from tiltwing.sweep import spec_from_dict
from tiltwing.sweep.engine import HISTORIES, RESULTS_FILE, run_sweep

from _sweep_helpers import SMALL, VENV_BIN, assert_same_as_serial, free_port, small_spec, start, stop, wait_until, \
    wait_workers


@pytest.fixture(scope="module")
def local_client():
    from distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0",
                           silence_logs=40)
    client = Client(cluster)
    yield client
    client.close()
    cluster.close()


@pytest.fixture(scope="module")
def cli_cluster(tmp_path_factory):
    """``dask scheduler`` and one ``dask worker`` (no nanny: killing it kills the worker) on random ports."""
    logs = tmp_path_factory.mktemp("dask-logs")
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    sched = start([str(VENV_BIN / "dask"), "scheduler", "--host", "127.0.0.1", "--port", str(port),
                   "--dashboard-address", ":0"], logs / "scheduler.log")
    procs = {"scheduler": sched}

    def add_worker(name):
        procs[name] = start([str(VENV_BIN / "dask"), "worker", address, "--nthreads", "1", "--no-nanny",
                             "--no-dashboard", "--name", name], logs / f"{name}.log")
        return procs[name]

    add_worker("w0")
    try:
        wait_workers(address, 1)
        yield address, procs, add_worker
    finally:
        for name in [n for n in procs if n != "scheduler"] + ["scheduler"]:
            stop(procs[name])


def test_local_cluster_equals_serial_bit_for_bit(local_client, serial_reference, tmp_path):
    ds = run_sweep(small_spec(), client=local_client, out=tmp_path)
    hist = xr.open_zarr(tmp_path / HISTORIES).load()
    assert_same_as_serial(ds, hist, serial_reference)
    assert ds.attrs["n_workers"] == 2 and len(set(ds.worker.values)) >= 1
    on_disk = xr.load_dataset(tmp_path / RESULTS_FILE, engine="h5netcdf")
    assert np.array_equal(on_disk.peak_power_W.values, ds.peak_power_W.values)
    assert on_disk.peak_power_W.attrs["units"] == "W"
    # the kernels were loaded once per worker process, not once per case
    warm = local_client.run(lambda: __import__("tiltwing.sweep.engine", fromlist=["_warm"])._warm)
    assert len(warm) == 2 and all(w.get("count") == 1 for w in warm.values())


def test_failing_case_is_recorded_and_the_others_complete(local_client, serial_reference, tmp_path):
    spec_ref, runs, metrics = serial_reference
    d = dict(SMALL, grid=None)
    d.pop("grid")
    d["case"] = [{"scenario": {"spin_up": {"rotor_speed_rad_s": 36.0}}},
                 {"scenario": {"spin_up": {"end_s": 1.02}}},           # diverges: a numerical failure at 1.01 s
                 {"scenario": {"controller": {"gain": -1.0}}},         # refused by the configuration checks
                 {"scenario": {"spin_up": {"rotor_speed_rad_s": 44.0}}}]
    d["run"] = {"invalid_cases": "record"}
    ds = run_sweep(spec_from_dict(d), client=local_client, out=tmp_path)
    assert list(ds.status.values) == ["ok", "failed", "refused", "ok"]
    assert "azimuth_drift" in ds.message.values[1] and "t = 1.010 s" in ds.message.values[1]
    assert "controller.gain" in ds.message.values[2] and "expected > 0" in ds.message.values[2]
    assert ds.peak_power_W.values[0] == metrics[0]["peak_power_W"]
    assert ds.peak_power_W.values[3] == metrics[2]["peak_power_W"]
    assert np.isnan(ds.peak_power_W.values[2]) and ds.attrs["n_failed"] == 1 and ds.attrs["n_refused"] == 1


def test_timeout_is_a_status(local_client, tmp_path):
    spec = small_spec(run={"timeout_s": 1e-6}, metrics={"names": ["peak_power_W"]})
    ds = run_sweep(spec, client=local_client)
    assert set(ds.status.values) == {"timeout"} and "timeout_s" in ds.message.values[0]


def test_dask_command_line_cluster_equals_serial(cli_cluster, serial_reference, tmp_path):
    address, _procs, _add = cli_cluster
    ds = run_sweep(small_spec(), scheduler=address, out=tmp_path)
    hist = xr.open_zarr(tmp_path / HISTORIES).load()
    assert_same_as_serial(ds, hist, serial_reference)


def test_killed_worker_loses_no_finished_case_and_the_rerun_completes(cli_cluster, tmp_path):
    address, procs, add_worker = cli_cluster
    sweep = tmp_path / "kill.toml"
    sweep.write_text('[base]\nscenario = { solver = { end_time_s = 5.0 } }\n'
                     '[grid]\n"scenario.spin_up.rotor_speed_rad_s" = [34.0, 36.0, 38.0, 40.0, 42.0, 44.0]\n'
                     '[metrics]\nnames = ["peak_power_W", "peak_flap_deg"]\n')
    out = tmp_path / "out"
    cmd = [str(VENV_BIN / "tiltwing"), "sweep", str(sweep), "--scheduler", address, "--out", str(out), "--quiet",
           "--no-plots"]
    client = start(cmd, tmp_path / "sweep1.log")
    try:
        cases = out / "cases"
        wait_until(lambda: cases.exists() and len(list(cases.glob("case_*.nc"))) >= 1, 120, "a first case")
        procs["w0"].send_signal(signal.SIGKILL)  # the only worker dies mid-sweep
        procs["w0"].wait(10)
        done = {p.name: p.read_bytes() for p in cases.glob("case_*.nc")}
        assert 1 <= len(done) < 6
        client.send_signal(signal.SIGTERM)  # no worker left: stop the sweep; it exits cleanly
        assert client.wait(60) == 143, (tmp_path / "sweep1.log").read_text()
    finally:
        stop(client)
    kept = {p.name: p.read_bytes() for p in cases.glob("case_*.nc")}
    assert all(kept[k] == v for k, v in done.items())  # no finished case lost or rewritten
    add_worker("w1")
    wait_workers(address, 1)
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr + r.stdout
    assert f"flown now {6 - len(kept)}, from an earlier run {len(kept)}" in r.stdout
    ds = xr.load_dataset(out / RESULTS_FILE, engine="h5netcdf")
    assert list(ds.status.values) == ["ok"] * 6 and np.isfinite(ds.peak_power_W.values).all()
    assert all((cases / k).read_bytes() == v for k, v in kept.items())
