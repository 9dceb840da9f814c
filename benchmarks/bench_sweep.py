"""A sweep of 16 flights of the paper's mission on 2 Dask workers against the same 16 in series, same run.

    .venv/bin/python benchmarks/bench_sweep.py [--cases 16] [--workers 2] [--end-time 30]

The 16 flights: the paper's scenario (30 s) with conversion.end_s from 22 to 26 s. Series: ``run_case`` (the
sweep's task: simulate() and the metrics) one after the other in this process, kernels loaded first. Sweep:
``tiltwing.sweep`` on the LocalCluster a sweep starts (``engine.local_cluster``: 2 worker processes, one
thread each, the engine's Dask settings for long CPU-bound tasks) started and warmed beforehand
(start-up and warm-up reported apart), writing its per-case files and sweep.nc into a temporary folder.
Speed-up = series wall / sweep wall. Time per case: the mean of the cases' own wall times in the workers.
Scheduling overhead per case = (workers x sweep wall - sum of the case wall times) / cases: everything the
workers did not spend flying (submission, transfer, the client's writes, idle tail). The CPU seconds of the
client's process (scheduler and nannies included) and of each worker during the sweep, and the hypervisor's
steal time, say where the cores went.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time

import numpy as np


def _cpu() -> float:
    """CPU seconds of this process so far (all its threads)."""
    t = os.times()
    return t.user + t.system


def _steal() -> float:
    """CPU seconds the hypervisor gave to others (steal time, all cores), from /proc/stat; NaN elsewhere."""
    try:
        with open("/proc/stat") as f:
            return int(f.readline().split()[8]) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=16)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--end-time", type=float, default=30.0)
    ap.add_argument("--json", help="also write the numbers to this file")
    args = ap.parse_args()

    from distributed import Client

    from tiltwing.sweep import spec_from_dict
    from tiltwing.sweep.engine import local_cluster, run_case, run_sweep, warm_up

    ends = np.linspace(22.0, 26.0, args.cases).round(4).tolist()
    spec = spec_from_dict({"base": {"scenario": {"solver": {"end_time_s": args.end_time}}},
                           "grid": {"scenario.conversion.end_s": ends},
                           "metrics": {"names": ["peak_thrust_N", "peak_power_W", "final_speed_kt"]}})
    t0 = time.perf_counter()
    warm_up()
    serial_warm = time.perf_counter() - t0

    t0 = time.perf_counter()
    cluster = local_cluster(args.workers)
    client = Client(cluster)
    client.wait_for_workers(args.workers)
    startup = time.perf_counter() - t0
    t0 = time.perf_counter()
    client.run(warm_up)
    warm_s = time.perf_counter() - t0

    import psutil  # a dependency of distributed

    cpu0, wcpu0, steal0 = _cpu(), client.run(_cpu), _steal()
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        ds = run_sweep(spec, client=client, out=out)
        par = time.perf_counter() - t0
    main_cpu, steal = _cpu() - cpu0, _steal() - steal0
    worker_cpu = {k: v - wcpu0[k] for k, v in client.run(_cpu).items()}

    rss = client.run(lambda: psutil.Process(os.getpid()).memory_info().rss / 2**20)
    client.close()
    cluster.close()

    t0 = time.perf_counter()
    serial = [run_case(c.index, c.aircraft, c.scenario, spec.metrics, False, None) for c in spec.cases]
    ser = time.perf_counter() - t0

    same = all(np.array_equal(ds[m].values, [r["metrics"][m] for r in serial]) for m in spec.metrics)
    case_walls = ds.wall_time_s.values
    res = dict(cases=args.cases, workers=args.workers, end_time_s=args.end_time, series_s=ser, sweep_s=par,
               speedup=ser / par, cluster_startup_s=startup, worker_warm_up_s=warm_s,
               series_warm_up_s=serial_warm, case_wall_mean_s=float(case_walls.mean()),
               series_case_mean_s=ser / args.cases,
               overhead_per_case_s=float((args.workers * par - case_walls.sum()) / args.cases),
               client_cpu_s=main_cpu, worker_cpu_s={str(k): round(v, 2) for k, v in worker_cpu.items()},
               steal_s=steal, worker_rss_MiB={str(k): round(v, 1) for k, v in rss.items()}, statuses=sorted(set(ds.status.values)),
               same_as_series=bool(same), cpu_count=os.cpu_count(), load_avg=os.getloadavg())
    print(f"{args.cases} flights of {args.end_time:g} s: series {ser:.1f} s, sweep on {args.workers} workers "
          f"{par:.1f} s: speed-up {ser / par:.2f} x (metrics equal to the series: {same})")
    print(f"time per case: {res['case_wall_mean_s']:.2f} s in a worker, {res['series_case_mean_s']:.2f} s in series;"
          f" scheduling overhead per case {res['overhead_per_case_s'] * 1e3:.0f} ms")
    print(f"CPU during the sweep: client process (scheduler, nannies, client) {main_cpu:.1f} s, workers "
          f"{', '.join(f'{v:.1f} s' for v in worker_cpu.values())} (2 cores x {par:.1f} s = {2 * par:.1f} s); "
          f"steal time {steal:.1f} s")
    print(f"cluster start-up {startup:.1f} s, worker warm-up (kernels from the cache) {warm_s:.1f} s; "
          f"worker memory (RSS) {', '.join(f'{v:.0f} MiB' for v in rss.values())}; load average {os.getloadavg()}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(res, f, indent=1)


if __name__ == "__main__":
    main()
