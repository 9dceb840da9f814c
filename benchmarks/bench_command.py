"""The whole command, warm: ``tiltwing fly`` (imports, kernels loaded from the cache, model, flight, results
file, figures, summary) and ``simulate()`` in a fresh process, this checkout against a baseline in one run.

    .venv/bin/python benchmarks/bench_command.py [--baseline 0249002] [--runs 3]

Each measurement is a fresh process (wall time from its start to its exit, as a user sees it), one core
(OMP/NUMBA threads 1); each version has been run once untimed so that its Numba cache is filled (warm). Runs
alternate (baseline, current, ...) so that the shared machine's load hits both alike; medians are reported,
with the ratios current / baseline. The baseline's sources: benchmarks/baseline_src.py.
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from baseline_src import BASELINE, ROOT, extract

SIMULATE = "import tiltwing; tiltwing.simulate()"


def timed(argv, src, cwd):
    env = dict(os.environ, PYTHONPATH=src, OMP_NUM_THREADS="1", NUMBA_NUM_THREADS="1")
    t0 = time.perf_counter()
    subprocess.run(argv, env=env, cwd=cwd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def commands(out):
    return {"fly": [sys.executable, "-m", "tiltwing", "fly", "--quiet", "--overwrite", "--out", out],
            "simulate": [sys.executable, "-c", SIMULATE]}


def run(baseline=BASELINE, runs=3):
    srcs = {"baseline": extract(baseline), "current": str(ROOT / "src")}
    res = {(v, c): [] for v in srcs for c in ("fly", "simulate")}
    with tempfile.TemporaryDirectory() as tmp:
        cmds = commands(str(Path(tmp) / "out"))
        for v, src in srcs.items():  # fill each version's cache, untimed
            timed(cmds["simulate"], src, tmp)
        for _ in range(runs):
            for c, argv in cmds.items():
                for v, src in srcs.items():
                    res[v, c].append(timed(argv, src, tmp))
    med = {k: float(np.median(v)) for k, v in res.items()}
    return {f"{c}_{v}_s": med[v, c] for (v, c) in res} | {
        f"{c}_ratio": med["current", c] / med["baseline", c] for c in ("fly", "simulate")}


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--baseline", default=BASELINE)
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    for k, v in run(a.baseline, a.runs).items():
        print(f"{k:22s} {v:8.3f}")
