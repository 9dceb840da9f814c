"""The paper's flight, warm, this checkout against a baseline commit, side by side in one run.

    .venv/bin/python benchmarks/bench_baseline.py [--baseline f66077f] [--runs 5]

The baseline's ``src/`` is extracted from git (``git archive``) into a temporary folder and imported from there
(PYTHONPATH) with the same interpreter and packages; each version has its own Numba cache, filled by a first
untimed run. Runs alternate (baseline, current, baseline, ...) so that a change in the machine's load hits both
alike. Reported: the median wall time of the compiled time loop (``run_records``' ``wall_time_s``) and of the
whole run (model build, loop, records), and their ratios current / baseline.

The default baseline f66077f is the last commit before the platform refactor (named layout, grouped
parameters, staged right-hand side, explicit inputs).
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
CHILD = r"""
import json, time
from tiltwing.config import load_aircraft, load_scenario
from tiltwing.timeloop import run_records
ac, sc = load_aircraft(), load_scenario()
t0 = time.perf_counter()
rec = run_records(ac, sc)
t1 = time.perf_counter()
import tiltwing
print(json.dumps(dict(loop_s=rec.meta["wall_time_s"], run_s=t1 - t0, sim_s=float(rec.t[-1]),
                      source=tiltwing.__file__)))
"""


def child(pythonpath, cache):
    env = dict(os.environ, NUMBA_CACHE_DIR=cache, TILTWING_CACHE_DIR=cache, OMP_NUM_THREADS="1",
               NUMBA_NUM_THREADS="1")
    if pythonpath:
        env["PYTHONPATH"] = pythonpath
    out = subprocess.run([sys.executable, "-c", CHILD], env=env, capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def extract(commit, dest):
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", commit, "src"], capture_output=True, check=True)
    subprocess.run(["tar", "-x", "-C", dest], input=archive.stdout, check=True)
    return str(Path(dest) / "src")


def run(baseline="f66077f", runs=5):
    with tempfile.TemporaryDirectory() as tmp:
        base_src = extract(baseline, tmp)
        caches = {"baseline": os.path.join(tmp, "cache_base"), "current": os.path.join(tmp, "cache_cur")}
        paths = {"baseline": base_src, "current": ""}
        for k in paths:  # fill each cache (compile), untimed
            d = child(paths[k], caches[k])
            assert (k == "baseline") == d["source"].startswith(tmp), d["source"]
        res = {"baseline": [], "current": []}
        for _ in range(runs):
            for k in ("baseline", "current"):
                res[k].append(child(paths[k], caches[k]))
    med = {k: {m: float(np.median([r[m] for r in v])) for m in ("loop_s", "run_s")} for k, v in res.items()}
    return dict(baseline=baseline, runs=runs, simulated_s=res["current"][0]["sim_s"],
                baseline_loop_s=med["baseline"]["loop_s"], current_loop_s=med["current"]["loop_s"],
                loop_ratio=med["current"]["loop_s"] / med["baseline"]["loop_s"],
                baseline_run_s=med["baseline"]["run_s"], current_run_s=med["current"]["run_s"],
                run_ratio=med["current"]["run_s"] / med["baseline"]["run_s"])


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--baseline", default="f66077f")
    ap.add_argument("--runs", type=int, default=5)
    a = ap.parse_args()
    for k, v in run(a.baseline, a.runs).items():
        print(f"{k:18s} {v:10.4f}" if isinstance(v, float) else f"{k:18s} {v}")
