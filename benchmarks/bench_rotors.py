"""Cost per time step against the number of rotors on the wing (1, 2, 4, 8), the cost per rotor.

    .venv/bin/python benchmarks/bench_rotors.py [--write docs/performance.md]

Each case is the packaged aircraft with n rotors (4 blades, 8 Gauss points each, alternating rotation) spaced
10.5 m apart on a wing long enough to carry them, on the whirl tower in hover (rotors held at 40 rad/s,
collective 8 deg): 0.5 s to settle, then 9 batches of 1000 steps of the compiled loop, the rotor counts in
turn in each batch (round-robin, so that a shared machine's load falls on all alike), median per count. The
1-rotor case is the paper's tree on the same wing; the ratios are to it, measured in the same run. With
--write, the table replaces the generated block of the section "Cost per rotor" of docs/performance.md.
"""

import argparse
import time

import numpy as np

from tiltwing.config import aircraft_from_dict, scenario_from_dict
from tiltwing.model import replace_generated
from tiltwing.timeloop import Simulation

ROTORS = [1, 2, 4, 8]
SPACING_M = 10.5  # m: 2 R = 10 m plus a margin
BEGIN, END = "<!-- generated: bench_rotors begin -->", "<!-- generated: bench_rotors end -->"


def aircraft(n):
    span = SPACING_M * max(n, 1) + 1.0
    stations = [SPACING_M * (i - 0.5 * (n - 1)) for i in range(n)]
    rotors = [] if n == 1 else [{"station_m": y, "rotation": "ccw" if i % 2 == 0 else "cw"}
                                for i, y in enumerate(stations)]
    return aircraft_from_dict({"wing": {"span_m": span, "chord_m": 1.25, "area_m2": 1.25 * span},
                               "rotors": rotors})


def settled(n):
    """The whirl-tower simulation of n rotors, 0.5 s into the hover."""
    sc = scenario_from_dict({
        "solver": {"end_time_s": 30.0},
        "spin_up": {"rotor_speed_rad_s": 40.0},
        "rig": {"mode": "whirl_tower", "rotor_speed": "held", "collective": "fixed", "fixed_collective_deg": 8.0},
    })
    sim = Simulation(aircraft(n), sc)
    sim.run_chunk(int(round(0.5 / sim.h)))
    return sim


def step_costs_us(steps=1000, repeats=9):
    """Median us per step of each rotor count, the counts timed in turn in every batch (round-robin), so that
    the load of a shared machine falls on all of them alike."""
    sims = {n: settled(n) for n in ROTORS}
    ts = {n: [] for n in ROTORS}
    for _ in range(repeats):
        for n, sim in sims.items():
            t0 = time.perf_counter()
            sim.run_chunk(steps)
            ts[n].append((time.perf_counter() - t0) / steps)
    return {n: (float(np.median(v)) * 1e6, sims[n].layout.n_y) for n, v in ts.items()}


def markdown(rows):
    base = rows[0][1]
    lines = ["| rotors | states n_y | us per RK4 step | ratio to 1 rotor | us per added rotor |",
             "|---|---|---|---|---|"]
    for n, us, ny in rows:
        per = "" if n == 1 else f"{(us - base) / (n - 1):.1f}"
        lines.append(f"| {n} | {ny} | {us:.1f} | {us / base:.2f} | {per} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--write", default=None, help="docs/performance.md: replace the generated table")
    args = ap.parse_args()
    for n in ROTORS:  # compile and warm every size first
        Simulation(aircraft(n), scenario_from_dict({})).run_chunk(10)
    costs = step_costs_us()
    rows = [(n, *costs[n]) for n in ROTORS]
    table = markdown(rows)
    print(table)
    if args.write:
        replace_generated(args.write, BEGIN, END, table)
