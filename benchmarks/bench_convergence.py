"""Step convergence of the paper's flight: altitude and speed at 30 s and the peak flap for RK4 steps of 2, 1
and 0.5 ms, with the wall time of each.

    .venv/bin/python benchmarks/bench_convergence.py
"""

import time

import numpy as np

from tiltwing.config import load_aircraft, scenario_from_dict
from tiltwing.timeloop import simulate


def run(steps=(0.002, 0.001, 0.0005)):
    rows = []
    for h in steps:
        t0 = time.perf_counter()
        ds = simulate(load_aircraft(), scenario_from_dict({"solver": {"step_s": h}}))
        wall = time.perf_counter() - t0
        t = ds.time.values
        rows.append(dict(step_ms=h * 1e3, wall_s=wall, altitude_30s_ft=float(np.interp(30.0, t, ds.altitude_ft)),
                         speed_30s_kt=float(np.interp(30.0, t, ds.speed_kt)),
                         peak_flap_deg=float(np.abs(ds.flap.values).max()), status=ds.attrs["status"]))
    return rows


if __name__ == "__main__":
    rows = run()
    print("| step (ms) | wall (s) | altitude at 30 s (ft) | speed at 30 s (kt) | peak flap (deg) |")
    print("|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['step_ms']:g} | {r['wall_s']:.2f} | {r['altitude_30s_ft']:.4f} | {r['speed_30s_kt']:.5f} | "
              f"{r['peak_flap_deg']:.5f} |")
