"""Cost per time step against the number of blades (2 to 8) and of Gauss points per blade (4 to 32).

    .venv/bin/python benchmarks/bench_scaling.py [--plot docs/figures/perf_scaling.png]

Each case flies the paper's scenario to 7 s (rotor at speed, climbing) and then times 2000 steps of the
compiled loop (median of 5 batches). Array sizes change, types do not, so nothing recompiles.
"""

import argparse
import time

import numpy as np

from tiltwing.config import aircraft_from_dict, scenario_from_dict
from tiltwing.timeloop import Simulation

BLADES = [2, 3, 4, 6, 8]
POINTS = [4, 8, 16, 32]


def step_cost_us(nb, npts, steps=2000, repeats=5):
    ac = aircraft_from_dict({"rotor": {"blades": nb, "gauss_points": npts}})
    sc = scenario_from_dict({"rig": {"initial_flap_deg": [0.0] * nb, "initial_lag_deg": [0.0] * nb}})
    sim = Simulation(ac, sc)
    sim.run_chunk(int(round(7.0 / sim.h)))
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        sim.run_chunk(steps)
        ts.append((time.perf_counter() - t0) / steps)
    return float(np.median(ts)) * 1e6


def run():
    table = {}
    for nb in BLADES:
        for npts in POINTS:
            table[(nb, npts)] = step_cost_us(nb, npts)
    return table


def markdown(table):
    lines = ["| blades \\ points | " + " | ".join(str(p) for p in POINTS) + " |",
             "|---|" + "---|" * len(POINTS)]
    for nb in BLADES:
        lines.append(f"| {nb} | " + " | ".join(f"{table[(nb, p)]:.1f}" for p in POINTS) + " |")
    return "\n".join(lines)


def plot(table, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for p in POINTS:
        ax[0].plot(BLADES, [table[(nb, p)] for nb in BLADES], "o-", label=f"{p} points")
    ax[0].set_xlabel("number of blades")
    ax[0].set_ylabel("cost per RK4 step (us)")
    ax[0].legend()
    ax[0].grid(True, alpha=0.3)
    for nb in BLADES:
        ax[1].plot([nb * p for p in POINTS], [table[(nb, p)] for p in POINTS], "o-", label=f"{nb} blades")
    ax[1].set_xlabel("blade sections (blades x points)")
    ax[1].set_ylabel("cost per RK4 step (us)")
    ax[1].legend()
    ax[1].grid(True, alpha=0.3)
    fig.suptitle("tiltwing: cost per time step (4 right-hand sides)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--plot", default=None)
    args = ap.parse_args()
    tab = run()
    print(markdown(tab))
    if args.plot:
        plot(tab, args.plot)
