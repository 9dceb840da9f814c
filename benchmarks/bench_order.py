"""Order of convergence of the paper's flight in the RK4 step, this checkout against a baseline, in one run.

    .venv/bin/python benchmarks/bench_order.py [--baseline 0249002] [--write docs/performance.md]
    .venv/bin/python benchmarks/bench_order.py --ratios      # this checkout: the ratios over time, below
    .venv/bin/python benchmarks/bench_order.py --steps 5,2.5,1.25,0.625,0.3125   # this checkout, other steps

For each version the flight is flown to 12 s and to 30 s at steps h = 2, 1, 0.5, 0.25, 0.125 ms (run_records,
no health checks); the outputs are the final altitude (ft), forward speed (kt), blade 0's pitch (collective,
deg) and flap (deg). With d_k = x(h_k) - x(h_k / 2) the observed order over each halving is
p = log2(|d_k| / |d_{k+1}|) (4 for a fourth-order scheme in its asymptotic range, 1 when a stage straddles a
jump). ``--from-json`` renders saved outputs (``--json``) without flying. The baseline (the version before the break times, commit 0249002) is extracted with ``git archive`` and
run in a child process with its own sources (benchmarks/baseline_src.py); each version keys its own Numba
cache (tiltwing._cache). ``--baseline ''`` runs this checkout alone.

``--ratios``: where in the flight the order is lost. This checkout's 30 s flight at 1, 0.5 and 0.25 ms
(records every 10 ms); for each output the ratio rms(x(1) - x(0.5)) / rms(x(0.5) - x(0.25)) over time bins
(16 for fourth order, 8 for third, 4 for second; about 1 where an output is still zero to round-off).
"""

import argparse
import json
import math
import os
import subprocess
import sys
from pathlib import Path

from baseline_src import BASELINE, extract

ROOT = Path(__file__).resolve().parents[1]
STEPS_MS = (2.0, 1.0, 0.5, 0.25, 0.125)
OUTPUTS = ("altitude_ft", "speed_kt", "collective_deg", "flap_deg")
MARK = "<!-- bench_order -->"


def fly(t_end, step_ms):
    """The four outputs at t_end (s) for one step (ms)."""
    from tiltwing.config import DEG, FT, KT, load_aircraft, scenario_from_dict
    from tiltwing.timeloop import run_records

    sc = scenario_from_dict({"solver": {"end_time_s": t_end, "step_s": step_ms * 1e-3}})
    rec = run_records(load_aircraft(), sc)
    a, y = rec.layout.addr, rec.y[-1]
    assert abs(rec.t[-1] - t_end) < 1e-9, rec.t[-1]
    return dict(altitude_ft=y[a.q + a.z] / FT, speed_kt=y[a.qdot + a.x] / KT,
                collective_deg=y[a.q + a.pitch[0]] / DEG, flap_deg=y[a.q + a.flap[0]] / DEG)


def table(t_end, steps=STEPS_MS):
    return {h: fly(t_end, h) for h in steps}


def orders(rows):
    """{output: [p over (h0, h1, h2), (h1, h2, h3), ...]} from {h: outputs}."""
    hs = sorted(rows, reverse=True)
    out = {}
    for k in OUTPUTS:
        d = [rows[hs[i]][k] - rows[hs[i + 1]][k] for i in range(len(hs) - 1)]
        out[k] = [math.log2(abs(d[i]) / abs(d[i + 1])) if d[i + 1] != 0 and d[i] != 0 else float("nan")
                  for i in range(len(d) - 1)]
    return out


RATIO_BINS = ((0.0, 6.0), (6.0, 12.0), (12.0, 18.0), (18.0, 21.0), (21.0, 24.0), (24.0, 27.0), (27.0, 30.0))


def records(t_end, step_ms):
    """(t, outputs (n, 4)) of the flight's records for one step (ms)."""
    import numpy as np

    from tiltwing.config import DEG, FT, KT, load_aircraft, scenario_from_dict
    from tiltwing.timeloop import run_records

    sc = scenario_from_dict({"solver": {"end_time_s": t_end, "step_s": step_ms * 1e-3}})
    rec = run_records(load_aircraft(), sc)
    a, y = rec.layout.addr, np.asarray(rec.y)
    return np.asarray(rec.t), np.stack([y[:, a.q + a.z] / FT, y[:, a.qdot + a.x] / KT,
                                        y[:, a.q + a.pitch[0]] / DEG, y[:, a.q + a.flap[0]] / DEG], axis=1)


def ratio_table(t_end=30.0, steps=(1.0, 0.5, 0.25)):
    """Markdown: the ratio of successive differences per output and time bin (module docstring)."""
    import numpy as np

    runs = [records(t_end, h) for h in steps]
    n = min(len(t) for t, _ in runs)
    t = runs[0][0][:n]
    assert all(np.allclose(r[0][:n], t) for r in runs)
    d1, d2 = runs[0][1][:n] - runs[1][1][:n], runs[1][1][:n] - runs[2][1][:n]
    head = " | ".join(f"{lo:g}-{hi:g} s" for lo, hi in RATIO_BINS)
    lines = [f"| output | {head} |", "|---|" + "---|" * len(RATIO_BINS)]
    for k, name in enumerate(OUTPUTS):
        cells = []
        for lo, hi in RATIO_BINS:
            m = (t >= lo) & (t <= hi + 1e-9)
            r2 = math.sqrt(float(np.mean(d2[m, k] ** 2)))
            cells.append(f"{math.sqrt(float(np.mean(d1[m, k] ** 2))) / r2:.1f}" if r2 > 0 else "-")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def child_run(src, t_ends):
    env = dict(os.environ, PYTHONPATH=src, OMP_NUM_THREADS="1")
    code = (f"import sys, json; sys.path.insert(0, {str(ROOT / 'benchmarks')!r}); import bench_order as b; "
            f"print(json.dumps({{str(t): b.table(t) for t in {list(t_ends)!r}}}))")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    res = json.loads(out.stdout.strip().splitlines()[-1])
    return {float(t): {float(h): v for h, v in r.items()} for t, r in res.items()}


def markdown(results, baseline):
    lines = ["| version | window | output | " + " | ".join(f"x({h:g} ms)" for h in STEPS_MS) +
             " | p (2,1,0.5) | p (1,0.5,0.25) | p (0.5,0.25,0.125) |",
             "|---|---|---|" + "---|" * (len(STEPS_MS) + 3)]
    for version, res in results.items():
        name = "this checkout" if version == "current" else f"baseline {baseline}"
        for t_end, rows in res.items():
            p = orders(rows)
            for k in OUTPUTS:
                xs = " | ".join(f"{rows[h][k]:.7f}" for h in STEPS_MS)
                ps = " | ".join(f"{v:.2f}" for v in p[k])
                lines.append(f"| {name} | {t_end:g} s | {k} | {xs} | {ps} |")
    return "\n".join(lines)


def step_study(res, reference=0.25, window=30.0):
    """|x(h) - x(reference)| at the end of the window for each step: the convergence study of the default step
    (the issue's tolerances: 0.1 ft, 0.01 kt, 0.05 deg)."""
    rows = res[window]
    lines = ["| step (ms) | altitude (ft) | speed (kt) | collective (deg) | flap (deg) |", "|---|---|---|---|---|"]
    for h in STEPS_MS:
        if h != reference:
            d = [abs(rows[h][k] - rows[reference][k]) for k in OUTPUTS]
            lines.append(f"| {h:g} | " + " | ".join(f"{v:.1e}" for v in d) + " |")
    return "\n".join(lines)


def write(path, text):
    doc = Path(path).read_text()
    i, j = doc.index(MARK), doc.rindex(MARK)
    Path(path).write_text(doc[:i + len(MARK)] + "\n" + text + "\n" + doc[j:])


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--baseline", default=BASELINE)
    ap.add_argument("--windows", default="12,30")
    ap.add_argument("--write", default=None, help="the markdown file whose bench_order block is replaced")
    ap.add_argument("--json", default=None, help="also save the raw outputs there")
    ap.add_argument("--from-json", default=None, help="render saved outputs instead of flying")
    ap.add_argument("--ratios", action="store_true", help="print this checkout's ratios over time and stop")
    ap.add_argument("--steps", default=None,
                    help="this checkout only, at these steps (ms, comma-separated, halving): print p and stop")
    a = ap.parse_args()
    if a.ratios:
        print(ratio_table())
        raise SystemExit(0)
    if a.steps:
        steps = [float(x) for x in a.steps.split(",")]
        for t in (float(x) for x in a.windows.split(",")):
            p = orders(table(t, steps))
            print(f"{t:g} s, p over ({', '.join(f'{h:g}' for h in steps)}) ms: "
                  + "; ".join(f"{k} " + " ".join(f"{v:.2f}" for v in p[k]) for k in OUTPUTS))
        raise SystemExit(0)
    t_ends = [float(x) for x in a.windows.split(",")]
    if a.from_json:
        raw = json.loads(Path(a.from_json).read_text())
        results = {v: {float(t): {float(h): x for h, x in r.items()} for t, r in res.items()}
                   for v, res in raw.items()}
    else:
        results = {}
        if a.baseline:
            results["baseline"] = child_run(extract(a.baseline), t_ends)
        results["current"] = child_run(str(ROOT / "src"), t_ends)
    if a.json:
        Path(a.json).write_text(json.dumps({v: {str(t): {str(h): x for h, x in r.items()} for t, r in res.items()}
                                            for v, res in results.items()}))
    text = (markdown(results, a.baseline) + "\n\nDeviation from the 0.25 ms run at 30 s (this checkout):\n\n"
            + step_study(results["current"]))
    print(text)
    if a.write:
        write(a.write, text)
