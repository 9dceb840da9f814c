"""The paper's 30 s flight with the issue-12 options on (slipstream on the wing, three-state inflow) against the
paper's model, in the same process and the same run: the ratio of the time-loop wall times (warm cache).

    PYTHONPATH=src .venv/bin/python benchmarks/bench_options.py [--runs 3]

Runs alternate (paper, slipstream, three_state, options, paper, ...) so that a change of machine load affects
all; the ratio of the medians to the paper's is the number (docs/inflow.md; the issue's limit for both options
on is 1.3). Then the cost of one right-hand side at the mid-conversion state (t = 20 s) of each model, in
interleaved compiled batches: less exposed to the load of a shared machine than whole flights.
"""

import argparse
import time

import numpy as np
from numba import njit

from tiltwing.assembly import rhs
from tiltwing.config import aircraft_from_dict, load_scenario
from tiltwing.timeloop import Simulation, run, run_records

OPTIONS = {"wing": {"slipstream": True}, "rotor": {"inflow": "three_state"}}
CASES = {"paper": {}, "slipstream": {"wing": {"slipstream": True}}, "three_state": {"rotor": {"inflow": "three_state"}},
         "options": OPTIONS}


@njit(cache=True, _nrt=False)
def _rhs_loop(m, w, t, y, reps):
    for _ in range(reps):
        rhs(m, w, t, y)


def rhs_us(aircraft, reps=5000, repeats=7):
    """Microseconds per right-hand side at the mid-conversion state (t = 20 s) of each model, interleaved."""
    sc = load_scenario()
    sc = sc.model_copy(update={"solver": sc.solver.model_copy(update={"end_time_s": 20.0})})
    sims = {}
    for k, ac in aircraft.items():
        sims[k] = Simulation(ac, sc)
        run(sims[k])
        _rhs_loop(sims[k].model, sims[k].work, 20.0, sims[k].y, 10)
    ts = {k: [] for k in sims}
    for _ in range(repeats):
        for k, s in sims.items():
            t0 = time.perf_counter()
            _rhs_loop(s.model, s.work, 20.0, s.y, reps)
            ts[k].append((time.perf_counter() - t0) / reps * 1e6)
    return {k: float(np.median(v)) for k, v in ts.items()}


def flights(runs=3):
    sc = load_scenario()
    aircraft = {k: aircraft_from_dict(v) for k, v in CASES.items()}
    for ac in aircraft.values():  # compile (or load the cache) outside the timing
        run_records(ac, sc.model_copy(update={"solver": sc.solver.model_copy(update={"end_time_s": 0.01})}))
    wall = {k: [] for k in aircraft}
    for _ in range(runs):
        for k, ac in aircraft.items():
            wall[k].append(run_records(ac, sc).meta["wall_time_s"])
    med = {k: float(np.median(v)) for k, v in wall.items()}
    out = {f"{k}_time_loop_s": v for k, v in med.items()}
    out.update({f"{k}_ratio": med[k] / med["paper"] for k in CASES if k != "paper"})
    out["runs"] = runs
    us = rhs_us(aircraft)
    out.update({f"{k}_rhs_us": v for k, v in us.items()})
    out.update({f"{k}_rhs_ratio": us[k] / us["paper"] for k in CASES if k != "paper"})
    return out


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    for k, v in flights(ap.parse_args().runs).items():
        print(f"{k:26s} {v:10.3f}" if isinstance(v, float) else f"{k:26s} {v}")
