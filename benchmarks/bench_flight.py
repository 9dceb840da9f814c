"""The paper's 30 s flight: wall time and real-time factor, warm (compile cache filled) and cold (empty cache,
the compile included), and peak memory. Each measurement runs in a fresh process; median of several runs.

    .venv/bin/python benchmarks/bench_flight.py [--runs 3]

Cold uses a new, empty NUMBA_CACHE_DIR; warm runs reuse the cache the cold run filled.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

CHILD = r"""
import json, resource, time
t0 = time.perf_counter()
from tiltwing.config import load_aircraft, load_scenario
from tiltwing.timeloop import run_records
t1 = time.perf_counter()
rec = run_records(load_aircraft(), load_scenario())
t2 = time.perf_counter()
print(json.dumps(dict(import_s=t1 - t0, run_s=t2 - t1, advance_s=rec.meta["wall_time_s"],
                      sim_s=float(rec.t[-1]), peak_rss_mb=resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)))
"""


def child(cache_dir):
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir, OMP_NUM_THREADS="1", NUMBA_NUM_THREADS="1")
    t0 = __import__("time").perf_counter()
    out = subprocess.run([sys.executable, "-c", CHILD], env=env, capture_output=True, text=True, check=True)
    total = __import__("time").perf_counter() - t0
    d = json.loads(out.stdout.strip().splitlines()[-1])
    d["process_s"] = total
    return d


def run(runs=3):
    cold, warm = [], []
    for _ in range(runs):
        with tempfile.TemporaryDirectory() as cache:
            cold.append(child(cache))
            warm.append(child(cache))
            warm.append(child(cache))
    med = lambda xs, k: float(np.median([x[k] for x in xs]))  # noqa: E731
    sim = cold[0]["sim_s"]
    return {
        "simulated_s": sim,
        "warm_run_s": med(warm, "run_s"),
        "warm_time_loop_s": med(warm, "advance_s"),
        "warm_real_time_factor": sim / med(warm, "run_s"),
        "warm_process_s": med(warm, "process_s"),
        "cold_process_s": med(cold, "process_s"),
        "cold_run_s": med(cold, "run_s"),
        "peak_rss_mb_warm": med(warm, "peak_rss_mb"),
        "peak_rss_mb_cold": med(cold, "peak_rss_mb"),
        "runs": runs,
    }


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    for k, v in run(ap.parse_args().runs).items():
        print(f"{k:24s} {v:10.3f}" if isinstance(v, float) else f"{k:24s} {v}")
