"""Running a sweep on Dask distributed: one case = one ``simulate()`` in a worker.

- The client side validates the file (spec.py), skips the cases already stored in ``out/cases/`` with a
  matching key (resumable), submits the others, and stores each result as it arrives (one small netCDF per
  case, written atomically), so a killed worker, client or machine loses only the cases then in flight.
- ``run_case`` (the task) never raises for a problem of the case itself: a refused configuration, a
  numerical failure, a timeout or an exception in the model all come back as a status and a message.
  A task that a dying worker takes with it is rescheduled by Dask; one that kills ``allowed-failures`` workers
  is recorded as "failed" in this run's results, and not stored, so a rerun tries it again.
- Each worker loads (or compiles) the Numba kernels once: a warm-up task pinned to each worker at the start,
  and a once-per-process guard in ``run_case`` for workers that join later.

Dask is imported here only, and only when a sweep runs.
"""

from __future__ import annotations

import json
import logging
import math
import os
import threading
import time
from pathlib import Path
from typing import Any

import numpy as np

from .metrics import METRICS, compute
from .spec import Case, SweepSpec

CASES_DIR = "cases"
RESULTS_FILE = "sweep.nc"
HISTORIES = "histories.zarr"
STATUSES = ("ok", "failed", "refused", "timeout")

# ------------------------------------------------------------------------------------------ worker side
_warm_lock = threading.Lock()
_warm: dict[str, float] = {}


def warm_up() -> dict:
    """Load (or compile) the kernels in this process, once: a zero-step run of the packaged aircraft."""
    with _warm_lock:
        if "s" not in _warm:
            t0 = time.perf_counter()
            from ..config import load_aircraft, load_scenario
            from ..timeloop import Simulation

            sc = load_scenario().model_copy(deep=True)
            sim = Simulation(load_aircraft(), sc)
            sim.warm_up()
            _warm_xarray()
            _warm["s"] = time.perf_counter() - t0
            _warm["pid"] = os.getpid()
            _warm["count"] = _warm.get("count", 0) + 1
    return dict(warm_up_s=_warm["s"], pid=_warm["pid"], count=_warm["count"])


def _warm_xarray(netcdf: bool = False) -> None:
    """Load what the first results Dataset (and, with ``netcdf``, the first stored file) would import: on its
    first Variable xarray imports its optional array modules (dask.array, about 1 s of CPU), which would
    otherwise land in the first case of each worker and in the client while the workers fly."""
    import xarray as xr

    from .. import results  # noqa: F401  (builds the results Dataset)

    xr.Variable("time", np.zeros(1))
    if netcdf:
        import h5netcdf  # noqa: F401


class CaseTimeout(Exception):
    pass


class _Clock:
    """The run loop's progress hooks: the case's clock starts after the kernels are loaded."""

    def __init__(self, limit: float | None):
        self.limit, self.t0 = limit, time.perf_counter()

    def start(self):
        self.t0 = time.perf_counter()

    def __call__(self, sim):
        if self.limit is not None and time.perf_counter() - self.t0 > self.limit:
            raise CaseTimeout(f"timed out after {time.perf_counter() - self.t0:.1f} s of wall time at "
                              f"t = {sim.t:.2f} s (run.timeout_s = {self.limit:g})")


def _one_line(e: BaseException) -> str:
    text = " ".join(str(e).split())
    return f"{type(e).__name__}: {text}" if text else type(e).__name__


def run_case(index: int, aircraft, scenario, metrics: list[str], keep_histories: bool,
             timeout_s: float | None) -> dict:
    """Fly one case; never raises for a problem of the case. Returns status, message, metrics, timings."""
    from ..config import ConfigError
    from ..timeloop import simulate

    warm = warm_up()
    out: dict[str, Any] = dict(index=index, status="ok", message="", pid=os.getpid(), warm_up_s=warm["warm_up_s"],
                               history=None, metrics={m: math.nan for m in metrics})
    try:
        from distributed import get_worker

        out["worker"] = get_worker().address
    except Exception:
        out["worker"] = f"pid {os.getpid()}"
    clock = _Clock(timeout_s)
    t0 = time.perf_counter()
    try:
        ds = simulate(aircraft, scenario, progress=clock)
    except CaseTimeout as e:
        out.update(status="timeout", message=str(e))
        ds = None
    except ConfigError as e:
        out.update(status="refused", message=" ".join(str(e).split()))
        ds = None
    except Exception as e:  # a bug or an unforeseen failure of this case: recorded, the sweep goes on
        out.update(status="failed", message=_one_line(e))
        ds = None
    out["wall_time_s"] = time.perf_counter() - t0
    if ds is not None:
        if ds.attrs.get("status", "ok") != "ok":
            out.update(status="failed", message=str(ds.attrs.get("failure") or ds.attrs.get("status")))
        try:
            out["metrics"] = compute(metrics, ds, scenario)
        except Exception as e:
            out.update(status="failed", message=f"metrics: {_one_line(e)}")
        if keep_histories:
            out["history"] = ds
    return out


# ------------------------------------------------------------------------------------------ client side
def _case_path(out: Path, i: int) -> Path:
    return out / CASES_DIR / f"case_{i:06d}.nc"


def _history_path(out: Path, i: int) -> Path:
    return out / CASES_DIR / f"case_{i:06d}.history.nc"


def _values_json(values: dict) -> str:
    return json.dumps(values, sort_keys=True, default=str)


def store_case(out: Path, case: Case, result: dict) -> None:
    """One case's result as a small netCDF (atomic: written beside, then renamed); its history beside it."""
    import xarray as xr

    d = out / CASES_DIR
    d.mkdir(parents=True, exist_ok=True)
    if result.get("history") is not None:
        h = result["history"]
        tmp = _history_path(out, case.index).with_suffix(".tmp")
        h.to_netcdf(tmp, engine="h5netcdf")
        os.replace(tmp, _history_path(out, case.index))
    data = {m: ((), np.float64(v), {"units": METRICS[m].unit}) for m, v in result["metrics"].items()}
    attrs = dict(index=case.index, key=case.key, status=result["status"], message=result["message"],
                 values=_values_json(case.values), wall_time_s=float(result.get("wall_time_s", math.nan)),
                 warm_up_s=float(result.get("warm_up_s", math.nan)), worker=str(result.get("worker", "")),
                 has_history=int(result.get("history") is not None))
    ds = xr.Dataset({k: xr.Variable(v[0], v[1], v[2]) for k, v in data.items()}, attrs=attrs)
    tmp = _case_path(out, case.index).with_suffix(".tmp")
    ds.to_netcdf(tmp, engine="h5netcdf")
    os.replace(tmp, _case_path(out, case.index))


def load_case(out: Path, case: Case) -> dict | None:
    """The stored result of a case, if there is one for exactly this case (same key), else None."""
    import xarray as xr

    p = _case_path(out, case.index)
    if not p.exists():
        return None
    try:
        ds = xr.load_dataset(p, engine="h5netcdf")
    except Exception:
        return None
    if ds.attrs.get("key") != case.key:
        return None
    if int(ds.attrs.get("has_history", 0)) and not _history_path(out, case.index).exists():
        return None
    return dict(index=case.index, status=str(ds.attrs["status"]), message=str(ds.attrs["message"]),
                metrics={k: float(ds[k].values) for k in ds.data_vars}, wall_time_s=float(ds.attrs["wall_time_s"]),
                warm_up_s=float(ds.attrs["warm_up_s"]), worker=str(ds.attrs["worker"]), stored=True,
                has_history=bool(int(ds.attrs.get("has_history", 0))))


def _refused_result(case: Case, metrics: list[str]) -> dict:
    return dict(index=case.index, status="refused", message=case.refused, metrics={m: math.nan for m in metrics},
                wall_time_s=0.0, warm_up_s=math.nan, worker="")


def _units_of(field: str) -> str:
    name = field.rsplit(".", 1)[-1]
    for suffix, unit in (("_N_m_s_per_rad", "N m s/rad"), ("_N_m_per_rad", "N m/rad"), ("_N_s_per_m", "N s/m"),
                         ("_N_per_m", "N/m"), ("_kg_m2", "kg m^2"), ("_kg_m3", "kg/m^3"), ("_m_s2", "m/s^2"),
                         ("_rad_s", "rad/s"), ("_m_s", "m/s"), ("_m2", "m^2"), ("_deg", "deg"), ("_ft", "ft"),
                         ("_kt", "kt"), ("_kg", "kg"), ("_s", "s"), ("_m", "m"), ("_N", "N"), ("_g", "g"),
                         ("_per_s", "1/s")):
        if name.endswith(suffix):
            return unit
    return "1"


def assemble(spec: SweepSpec, results: dict[int, dict], attrs: dict | None = None):
    """The sweep's Dataset: dimension ``case``, swept values as coordinates, metrics, status, message."""
    import xarray as xr

    idx = [c.index for c in spec.cases]
    coords: dict[str, Any] = {"case": ("case", np.array(idx, dtype=np.int64))}
    for f in spec.fields:
        vals = [c.values.get(f, _base_value(spec, f)) for c in spec.cases]
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals):
            arr = np.array(vals, dtype=float)
        else:
            arr = np.array([json.dumps(v) if not isinstance(v, str) else v for v in vals], dtype=object)
        coords[f] = ("case", arr, {"units": _units_of(f), "long_name": f"swept field {f}"})
    data = {}
    for m in spec.metrics:
        data[m] = ("case", np.array([results[i]["metrics"].get(m, math.nan) for i in idx], dtype=float),
                   {"units": METRICS[m].unit, "long_name": METRICS[m].description})
    data["status"] = ("case", np.array([results[i]["status"] for i in idx], dtype=object),
                      {"long_name": "ok, failed, refused or timeout"})
    data["message"] = ("case", np.array([results[i]["message"] for i in idx], dtype=object),
                       {"long_name": "diagnostic of a case that is not ok"})
    data["wall_time_s"] = ("case", np.array([results[i].get("wall_time_s", math.nan) for i in idx], dtype=float),
                           {"units": "s", "long_name": "wall time of the case in its worker (kernels loaded)"})
    data["worker"] = ("case", np.array([str(results[i].get("worker", "")) for i in idx], dtype=object),
                      {"long_name": "the Dask worker that flew the case"})
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(source=spec.source, mode=spec.mode, fields=json.dumps(spec.fields), metrics=json.dumps(spec.metrics),
                    n_cases=spec.n, n_ok=int(sum(results[i]["status"] == "ok" for i in idx)),
                    **{f"n_{s}": int(sum(results[i]["status"] == s for i in idx)) for s in STATUSES[1:]})
    ds.attrs.update(attrs or {})
    return ds


def _base_value(spec: SweepSpec, f: str):
    root, rest = f.split(".", 1)
    d = (spec.base_aircraft if root == "aircraft" else spec.base_scenario).model_dump(mode="json")
    for p in rest.split("."):
        d = d[p]
    return d


def write_histories(spec: SweepSpec, out: Path) -> Path | None:
    """Every stored case history in one Zarr store, along ``case`` (shorter runs padded with NaN)."""
    import xarray as xr

    parts = []
    for c in spec.cases:
        p = _history_path(out, c.index)
        if p.exists():
            h = xr.load_dataset(p, engine="h5netcdf")
            h.attrs = {}
            parts.append(h.expand_dims(case=[c.index]))
    if not parts:
        return None
    if len({h.sizes.get("time", 0) for h in parts}) > 1:  # a failed run is shorter: pad with NaN, so no integers
        parts = [h.map(lambda v: v.astype(np.float64) if np.issubdtype(v.dtype, np.integer) else v) for h in parts]
    ds = xr.concat(parts, dim="case", join="outer", combine_attrs="drop", data_vars="all", coords="different",
                   compat="equals")
    store = out / HISTORIES
    ds.to_zarr(store, mode="w", zarr_format=2, consolidated=True)
    return store


# Dask settings for a cluster the sweep starts itself. With the defaults, the scheduler and the two nannies in
# the client's process and each worker wake every 20 ms (event-loop tick), every 100 ms (memory monitor) and
# every 500 ms (system monitor), and each worker samples its task thread every 10 ms (profiler): measured,
# 7 % of a core in the client's process and 4-5 % in each worker of an idle 2-worker cluster, CPU taken from
# the flights on a machine with one core per worker. With these: 1 % and 0.5 %. Queued tasks (the default
# worker-saturation) are never assigned ahead, so work stealing has nothing to move.
CLUSTER_CONFIG = {
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.tick.cycle": "5s",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.memory.monitor-interval": "1s",
    "distributed.worker.profile.enabled": False,
    "distributed.scheduler.work-stealing": False,
}


def local_cluster(workers: int | None = None, **kwargs):
    """A LocalCluster of ``workers`` processes (default one per core), one thread each, set up for long
    CPU-bound tasks (CLUSTER_CONFIG, passed on to the worker processes)."""
    import dask
    from distributed import LocalCluster

    opts = dict(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                dashboard_address=":0", silence_logs=logging.ERROR)
    opts.update(kwargs)
    with dask.config.set(CLUSTER_CONFIG):
        return LocalCluster(**opts)


class _Started:
    """The Dask client and the cluster a sweep started (closed at the end), or the caller's client."""

    def __init__(self, client=None, scheduler: str | None = None, workers: int | None = None, note=None):
        self.own_cluster = self.own_client = None
        if client is None:
            from distributed import Client

            if scheduler:
                client = Client(scheduler, timeout="30s")
                self.own_client = client
            else:
                self.own_cluster = local_cluster(workers)
                client = Client(self.own_cluster)
                self.own_client = client
        self.client = client
        if note is not None:
            note(f"dask dashboard: {client.dashboard_link}  scheduler: {client.scheduler.address}")

    def close(self):
        if self.own_client is not None:
            self.own_client.close()
        if self.own_cluster is not None:
            self.own_cluster.close()


def run_sweep(spec: SweepSpec, client=None, workers: int | None = None, out=None, progress=None,
              scheduler: str | None = None, note=None, retries: int = 0):
    """Fly the sweep's missing cases on Dask and return the assembled Dataset (written to out/sweep.nc).

    client: a ``distributed.Client`` (left open); else ``scheduler`` (an address) or a LocalCluster with
    ``workers`` worker processes (default one per core), one thread each, closed at the end.
    progress: called as ``progress(done, total, n_bad)`` after each case (and once at the start).
    note: called with one-line messages (the dashboard address, the warm-up).
    """
    out = Path(out) if out is not None else None
    results: dict[int, dict] = {}
    todo: list[Case] = []
    n_reused = 0
    for c in spec.cases:
        if c.refused:
            results[c.index] = _refused_result(c, spec.metrics)
            if out is not None and load_case(out, c) is None:
                store_case(out, c, results[c.index])
            continue
        stored = load_case(out, c) if out is not None else None
        if stored is not None:
            results[c.index] = stored
            n_reused += 1
        else:
            todo.append(c)
    n_bad = sum(r["status"] != "ok" for r in results.values())
    if progress is not None:
        progress(len(results), spec.n, n_bad)
    t_start = time.perf_counter()
    info: dict[str, Any] = dict(n_run=len(todo), n_reused=n_reused)
    if todo:
        started = _Started(client, scheduler, workers, note)
        try:
            info.update(_submit(started.client, spec, todo, out, results, progress, note, retries))
        finally:
            started.close()
    info["sweep_wall_time_s"] = time.perf_counter() - t_start
    ds = assemble(spec, results, attrs={k: v for k, v in info.items() if isinstance(v, (int, float, str))})
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        tmp = out / (RESULTS_FILE + ".tmp")
        ds.to_netcdf(tmp, engine="h5netcdf")
        os.replace(tmp, out / RESULTS_FILE)
        if spec.keep_histories:
            write_histories(spec, out)
    return ds


def _submit(client, spec: SweepSpec, todo: list[Case], out: Path | None, results: dict, progress, note,
            retries: int) -> dict:
    from distributed import as_completed

    t0 = time.perf_counter()
    try:
        client.wait_for_workers(1, timeout=120)
    except Exception:
        pass
    warm = []
    for addr in list(client.scheduler_info(n_workers=-1)["workers"]) if _has_n_workers(client) else \
            list(client.scheduler_info()["workers"]):
        warm.append(client.submit(warm_up, key=f"tiltwing-warm-up-{addr}", workers=[addr],
                                  allow_other_workers=False, pure=False))
    futures = {}
    for c in todo:
        f = client.submit(run_case, c.index, c.aircraft, c.scenario, spec.metrics, spec.keep_histories,
                          spec.timeout_s, key=f"tiltwing-case-{c.index}-{c.key}", pure=False, retries=retries)
        futures[f] = c
    _warm_xarray(netcdf=out is not None)  # while the workers load their kernels
    n_bad = sum(r["status"] != "ok" for r in results.values())
    for f in as_completed(list(futures)):
        c = futures[f]
        try:
            r = f.result()
            lost = False
        except Exception as e:  # the task itself never raises: a worker died with it (KilledWorker) or similar
            r = _refused_result(c, spec.metrics)
            r.update(status="failed", message=f"not flown: {_one_line(e)} (rerun the sweep to try it again)")
            lost = True
        if out is not None and not lost:
            store_case(out, c, r)
        r.pop("history", None)
        results[c.index] = r
        n_bad += r["status"] != "ok"
        if progress is not None:
            progress(len(results), spec.n, n_bad)
    warm_info = []
    for w in warm:
        try:
            warm_info.append(w.result(timeout=1))
        except Exception:
            pass
    wall = time.perf_counter() - t0
    return dict(run_wall_time_s=wall, n_workers=len(warm),
                warm_up_s=json.dumps([round(w["warm_up_s"], 3) for w in warm_info]))


def _has_n_workers(client) -> bool:
    import inspect

    try:
        return "n_workers" in inspect.signature(client.scheduler_info).parameters
    except (TypeError, ValueError):
        return False
