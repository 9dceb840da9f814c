"""Step convergence of the paper's mission outputs, and the 30 s flight's compiled loop against a baseline.

    .venv/bin/python benchmarks/bench_convergence.py [--runs 3] [--write docs/performance.md]

1. The mission's outputs (altitude and forward speed at 12 s and 30 s, blade 0's collective and flap at 30 s,
   the peak flap) for steps of 10, 5, 2.5, 2, 1 and 0.5 ms against a 0.25 ms reference run, with the issue's
   tolerances (0.1 ft, 0.01 kt, 0.05 deg of flap). Steps above the configuration's MAX_STEP_S (5 ms, the
   default; and the stiff modes' h x rate <= 2 of check_compatible) are flown with those checks bypassed, to
   show where accuracy and stability end; they are marked.
2. The compiled loop of the 30 s flight (timeloop.run after the kernels are loaded: CPU time of the process,
   one core), this checkout at the default 5 ms and at 2.5 and 1 ms, against the baseline commit (benchmarks/
   baseline_src.py) at its default 1 ms, each in its own fresh process, runs alternating, median of --runs.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

from baseline_src import BASELINE, extract

ROOT = Path(__file__).resolve().parents[1]
STEPS_MS = (10.0, 5.0, 2.5, 2.0, 1.0, 0.5)
REFERENCE_MS = 0.25
LOOP_STEPS_MS = (5.0, 2.5, 1.0)
DEFAULT_MS = 5.0
MARK = "<!-- bench_convergence -->"
TOL = dict(altitude_30_ft=0.1, speed_30_kt=0.01, flap_30_deg=0.05)


def scenario(step_ms, t_end=30.0):
    """The paper's flight to t_end at step_ms; beyond the configuration's limits by model_copy (no validation)."""
    from tiltwing.config import scenario_from_dict

    sc = scenario_from_dict({"solver": {"end_time_s": t_end, "output_step_s": 0.01}})
    return sc.model_copy(update={"solver": sc.solver.model_copy(update={"step_s": step_ms * 1e-3})})


def outputs(step_ms):
    """The mission outputs for one step (ms), the loop's wall time, whether the checks had to be bypassed."""
    import numpy as np

    import tiltwing.model as model
    from tiltwing.config import DEG, FT, KT, MAX_STEP_S, ConfigError, load_aircraft
    from tiltwing.config.loading import check_compatible
    from tiltwing.timeloop import run_records

    ac, sc = load_aircraft(), scenario(step_ms)
    bypassed = step_ms * 1e-3 > MAX_STEP_S * (1 + 1e-12)
    if not bypassed:
        try:
            check_compatible(ac, sc)
        except ConfigError:
            bypassed = True
    saved = model.check_compatible
    model.check_compatible = lambda *a, **k: None
    try:
        rec = run_records(ac, sc)
    finally:
        model.check_compatible = saved
    a = rec.layout.addr
    i12 = int(np.argmin(abs(rec.t - 12.0)))
    y12, y = rec.y[i12], rec.y[-1]
    return dict(altitude_12_ft=y12[a.q + a.z] / FT, speed_12_kt=y12[a.qdot + a.x] / KT,
                altitude_30_ft=y[a.q + a.z] / FT, speed_30_kt=y[a.qdot + a.x] / KT,
                collective_30_deg=y[a.q + a.pitch[0]] / DEG, flap_30_deg=y[a.q + a.flap[0]] / DEG,
                peak_flap_deg=float(np.abs(rec.y[:, a.q + a.flap[0]]).max()) / DEG,
                loop_s=rec.meta["wall_time_s"], status=int(rec.meta["status"]), bypassed=bypassed)


def loop_time(step_ms):
    """The 30 s flight's compiled loop at step_ms, the configuration's checks bypassed (the baseline: 1 ms):
    the CPU time of the process over the loop (s; the machine is shared, so the wall time also counts the
    other jobs' share of the cores), after a warm-up that loads the kernels."""
    import time

    import tiltwing.model as model
    from tiltwing.config import load_aircraft
    from tiltwing.timeloop import Simulation, run

    model.check_compatible = lambda *a, **k: None
    sim = Simulation(load_aircraft(), scenario(step_ms))
    sim.warm_up()
    c0 = time.process_time()
    run(sim)
    return time.process_time() - c0


def child(src, code):
    env = dict(os.environ, PYTHONPATH=src, OMP_NUM_THREADS="1")
    code = f"import sys, json; sys.path.insert(0, {str(ROOT / 'benchmarks')!r}); import bench_convergence as b; " + code
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def study_table(rows):
    ref = rows[REFERENCE_MS]
    keys = ("altitude_12_ft", "speed_12_kt", "altitude_30_ft", "speed_30_kt", "collective_30_deg", "flap_30_deg",
            "peak_flap_deg")
    lines = ["| step (ms) | " + " | ".join(keys) + " | loop (s) | within the issue's tolerances |",
             "|---|" + "---|" * (len(keys) + 2)]
    r = ref
    lines.append(f"| {REFERENCE_MS:g} (reference) | " + " | ".join(f"{r[k]:.6f}" for k in keys)
                 + f" | {r['loop_s']:.2f} | |")
    for h in STEPS_MS:
        r = rows[h]
        ok = all(abs(r[k] - ref[k]) <= tol for k, tol in TOL.items()) and r["status"] == 0
        mark = " (checks bypassed)" if r["bypassed"] else ""
        lines.append(f"| {h:g}{mark} | " + " | ".join(f"{r[k] - ref[k]:+.1e}" for k in keys)
                     + f" | {r['loop_s']:.2f} | {'yes' if ok else 'no'} |")
    return "\n".join(lines)


def loop_table(times, baseline):
    base = statistics.median(times["baseline"])
    lines = ["| version, step | compiled loop, 30 s flight (CPU s), median | ratio to the baseline | x real time |",
             "|---|---|---|---|"]
    lines.append(f"| baseline {baseline}, 1 ms | {base:.3f} | 1.00 | {30.0 / base:.0f} |")
    for h in LOOP_STEPS_MS:
        t = statistics.median(times[str(h)])
        name = f"{h:g} ms (the default)" if h == DEFAULT_MS else f"{h:g} ms"
        lines.append(f"| this checkout, {name} | {t:.3f} | {t / base:.2f} | {30.0 / t:.0f} |")
    return "\n".join(lines)


def write(path, text):
    doc = Path(path).read_text()
    i, j = doc.index(MARK), doc.rindex(MARK)
    Path(path).write_text(doc[:i + len(MARK)] + "\n" + text + "\n" + doc[j:])


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--baseline", default=BASELINE)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--write", default=None)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    src = str(ROOT / "src")
    rows = {float(h): v for h, v in child(src, f"print(json.dumps({{h: b.outputs(h) for h in "
                                               f"{list(STEPS_MS) + [REFERENCE_MS]!r}}}))").items()}
    times = {"baseline": [], **{str(h): [] for h in LOOP_STEPS_MS}}
    base_src = extract(a.baseline)
    for _ in range(a.runs):  # fresh processes, alternating
        times["baseline"].append(child(base_src, "print(json.dumps(b.loop_time(1.0)))"))
        for h in LOOP_STEPS_MS:
            times[str(h)].append(child(src, f"print(json.dumps(b.loop_time({h!r})))"))
    if a.json:
        Path(a.json).write_text(json.dumps(dict(rows={str(k): v for k, v in rows.items()}, times=times)))
    load = os.getloadavg()
    text = (study_table(rows) + "\n\nThe compiled loop, fresh processes alternating, median of "
            f"{a.runs} (load average at the end {load[0]:.1f}, {load[1]:.1f}, {load[2]:.1f} on 2 cores):\n\n"
            + loop_table(times, a.baseline))
    print(text)
    if a.write:
        write(a.write, text)
