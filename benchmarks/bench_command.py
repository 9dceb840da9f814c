"""The whole command, warm: ``tiltwing fly`` (imports, kernels loaded from the cache, model, flight, results
file, summary, figures) and ``simulate()`` in a fresh process, this checkout against a baseline in one run.

    .venv/bin/python benchmarks/bench_command.py [--baseline ff86cf5] [--runs 3]

Each measurement is a fresh process (wall time from its start to its exit, as a user sees it), one core for
the kernels (OMP/NUMBA threads 1); each version has been run once untimed so that its Numba cache is filled
(warm). Runs alternate (baseline, current, ...) so that the shared machine's load hits both alike; medians are
reported, with the ratios current / baseline. Beside the wall time: the CPU time (user + system, the
processes it forks included: less sensitive than the wall time to the load of a shared machine); the
compiled loop's own time (the run's ``wall_time_s``: the time inside the compiled loop, the load of its
kernel included); the wall time without it (what this benchmark is about: the loop's speed is
bench_flight.py's); and for ``fly`` the moment the summary reaches standard output (the result, before the
figures are done). The load average is printed before and after. The baseline's sources:
benchmarks/baseline_src.py.

Beside them, measured the same way in the same run: ``fly --no-plots`` (the command for scripted use), and
the floor of any process that flies with Numba: ``python -c`` importing numba and calling one trivial
``@njit(cache=True)`` kernel loaded from its cache (Numba initialises its CPU target at the first kernel
load, whatever the kernel: that imports scipy.linalg for BLAS); it needs no tiltwing and is the same for both
versions (it is run once per round).
"""

import argparse
import os
import re
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from baseline_src import ROOT, extract

#: the version before issue 15 item 3, round 4 (the results file rewritten at the close, xarray in the command)
BASELINE = "ff86cf5"
SIMULATE = "import tiltwing; ds = tiltwing.simulate(); print(f\"simulated in {ds.attrs['wall_time_s']} s of wall\")"
LOOP = re.compile(r"simulated .*?in ([0-9.]+) s of wall")
FLOOR_KERNEL = "from numba import njit\n\n\n@njit(cache=True)\ndef one(x):\n    return x + 1.0\n"
FLOOR = "import floor_kernel; floor_kernel.one(1.0)"


def timed(argv, src, cwd) -> dict:
    """wall (s), loop (s, the run's own wall_time_s), result (s to the summary line) and cpu (user + system s,
    its own processes included) of one fresh process."""
    env = dict(os.environ, PYTHONPATH=src, OMP_NUM_THREADS="1", NUMBA_NUM_THREADS="1")
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.Popen(argv, env=env, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    loop = result = None
    for line in p.stdout:
        m = LOOP.search(line)
        if m and loop is None:
            loop, result = float(m.group(1)), time.perf_counter() - t0
    if p.wait() != 0:
        raise RuntimeError(f"{argv} failed with exit code {p.returncode}")
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = r1.ru_utime - r0.ru_utime + r1.ru_stime - r0.ru_stime
    return dict(wall=wall, loop=loop or 0.0, outside=wall - (loop or 0.0), result=result or wall, cpu=cpu)


def commands(out):
    fly = [sys.executable, "-m", "tiltwing", "fly", "--quiet", "--overwrite", "--out", out]
    return {"fly": fly, "fly_noplots": fly + ["--no-plots"], "simulate": [sys.executable, "-c", SIMULATE]}


#: the medians reported for each command
KEYS = {"fly": ("wall", "cpu", "loop", "outside", "result"), "fly_noplots": ("wall", "cpu", "loop", "outside"),
        "simulate": ("wall", "cpu", "loop", "outside"), "floor": ("wall", "cpu")}


def run(baseline=BASELINE, runs=3):
    srcs = {"baseline": extract(baseline), "current": str(ROOT / "src")}
    res = {(v, c): [] for v in srcs for c in KEYS}
    with tempfile.TemporaryDirectory() as tmp:
        cmds = commands(str(Path(tmp) / "out"))
        (Path(tmp) / "floor_kernel.py").write_text(FLOOR_KERNEL)
        floor = [sys.executable, "-c", FLOOR]
        os.environ["NUMBA_CACHE_DIR"] = str(Path(tmp) / "numba-floor")  # the floor's kernel only
        timed(floor, tmp, tmp)  # compile it into its cache, untimed
        del os.environ["NUMBA_CACHE_DIR"]
        for v, src in srcs.items():  # fill each version's cache, untimed
            timed(cmds["simulate"], src, tmp)
        for _ in range(runs):
            for c, argv in cmds.items():
                for v, src in srcs.items():
                    res[v, c].append(timed(argv, src, tmp))
            os.environ["NUMBA_CACHE_DIR"] = str(Path(tmp) / "numba-floor")
            res["current", "floor"].append(timed(floor, tmp, tmp))
            del os.environ["NUMBA_CACHE_DIR"]
    res["baseline", "floor"] = res["current", "floor"]
    out = {}
    for c, keys in KEYS.items():
        for k in keys:
            med = {v: float(np.median([r[k] for r in res[v, c]])) for v in srcs}
            out[f"{c}_{k}"] = (med["baseline"], med["current"], med["current"] / med["baseline"])
    return out


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--baseline", default=BASELINE)
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f}")
    rows = run(a.baseline, a.runs)
    print(f"load average after:  {os.getloadavg()[0]:.2f}")
    print(f"{'':22s} {'baseline':>9s} {'current':>9s} {'ratio':>6s}")
    for k, (b, c, r) in rows.items():
        print(f"{k:22s} {b:9.3f} {c:9.3f} {r:6.2f}")
