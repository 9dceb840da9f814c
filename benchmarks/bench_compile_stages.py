"""Which compile sets the cold peak memory: the flight's kernels compiled stage by stage into an empty cache,
each stage in its own process (tiltwing.precompile, what ``tiltwing compile`` does on a cold cache): wall, CPU
and peak memory of each, and of the whole compile in one process for comparison.

    .venv/bin/python benchmarks/bench_compile_stages.py            # minutes: two whole cold compiles
    .venv/bin/python benchmarks/bench_compile_stages.py --stages   # the staged compile alone

The peak is the child's maximum resident set (os.wait4). Each compile gets its own empty NUMBA_CACHE_DIR.
"""

import os
import subprocess
import sys
import tempfile
import time

from tiltwing.precompile import run_stages

ONE_PROCESS = "import tiltwing; tiltwing.simulate(None, {'solver': {'end_time_s': 0.05}}, check=False)"


def one_process(cache: str) -> tuple[float, float, float]:
    """(wall s, CPU s, peak MB) of the whole flight's compile in one process (the 0.05 s flight)."""
    env = dict(os.environ, NUMBA_CACHE_DIR=cache)
    t0 = time.perf_counter()
    p = subprocess.Popen([sys.executable, "-c", ONE_PROCESS], env=env)
    _, status, ru = os.wait4(p.pid, 0)
    if status != 0:
        raise RuntimeError("the one-process compile failed")
    return time.perf_counter() - t0, ru.ru_utime + ru.ru_stime, ru.ru_maxrss / 1024


def show(name, r):
    print(f"{name:12s} wall {r[0]:6.1f} s   cpu {r[1]:6.1f} s   peak {r[2]:5.0f} MB", flush=True)


if __name__ == "__main__":
    print(f"load average {os.getloadavg()[0]:.2f} before")
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache, OMP_NUM_THREADS="1", NUMBA_NUM_THREADS="1")
        stages = run_stages(env, report=show)
        show("all stages", (sum(r[0] for r in stages.values()), sum(r[1] for r in stages.values()),
                            max(r[2] for r in stages.values())))
    print(f"load average {os.getloadavg()[0]:.2f}")
    if "--stages" not in sys.argv:
        with tempfile.TemporaryDirectory() as cache:
            show("one process", one_process(cache))
        print(f"load average {os.getloadavg()[0]:.2f} after")
