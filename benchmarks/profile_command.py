"""Where the time of ``tiltwing fly`` and of ``simulate()`` goes, each in a fresh process, warm (the kernels in
the cache): the wall-clock split into stages, the imports and the kernels loaded from Numba's cache.

    .venv/bin/python benchmarks/profile_command.py [--runs 3] [--src SRC] [--baseline 713d877]  # markdown
    .venv/bin/python benchmarks/profile_command.py --child fly|simulate        # one run, JSON (used by the above)

The child times, inside the process and without a profiler's overhead:

- each stage (a function of the command, wrapped: reading and checking the inputs, the room check, building
  the model, the run loop, closing the results file, CSV, figures, summary);
- within every stage, the time spent importing modules (importlib's ``_find_and_load``, outermost calls only)
  and loading compiled kernels from the cache (numba's ``Cache.load_overload``; their number too);
- the compiled loop itself: ``Simulation.wall`` (the time inside the compiled ``advance``) less the kernel
  loads that fell inside it (the first call loads ``advance``).

"start" is the interpreter's own start-up (the parent's wall time to the child's first line) and the import of
the command's module; "other" is what no stage covers. A stage missing in a version is skipped.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

T0 = time.perf_counter()
ROOT = Path(__file__).resolve().parents[1]

#: (stage, module, attribute) wrapped in the child, in the order of the command
STAGES = (
    ("read and check the inputs", "tiltwing.cli", "load_inputs"),
    ("read and check the inputs", "tiltwing.api", "check_inputs"),
    ("room for the results", "tiltwing.cli", "_room_for_results"),
    ("build the model", "tiltwing.timeloop", "Simulation.__init__"),
    ("health monitor", "tiltwing.health", "Monitor.__init__"),
    ("open the results file", "tiltwing.cli", "_open_writer"),
    ("the run loop (chunks, health, writes)", "tiltwing.timeloop", "run"),
    ("close the results file", "tiltwing.cli", "_finalize"),
    ("build the Dataset", "tiltwing.results", "build_dataset"),
    ("judge the manoeuvre", "tiltwing.cli", "_manoeuvre_attrs"),
    ("judge the manoeuvre", "tiltwing.api", "judge"),
    ("CSV", "tiltwing.results", "write_csv"),
    ("summary and criteria", "tiltwing.cli", "summary"),
    ("summary and criteria", "tiltwing.cli", "_criteria"),
    ("figures", "tiltwing.plots", "write_figures"),
    ("figures", "tiltwing.figure_jobs", "FigureJob.__init__"),
    ("figures", "tiltwing.figure_jobs", "FigureJob.finish"),
)


class Clock:
    """Stage, import and kernel-load times of one process (seconds)."""

    def __init__(self):
        self.stage = "start"
        self.t = {}          # stage: wall time
        self.imports = {}    # stage: time in imports
        self.loads = {}      # stage: time loading kernels
        self.n_loads = 0
        self.per_kernel = []  # (name, seconds)
        self._depth = 0
        self._in_stage = False

    def add(self, table, key, dt):
        table[key] = table.get(key, 0.0) + dt


def instrument(clock: Clock) -> None:
    import importlib
    import importlib._bootstrap as boot

    find_and_load = boot._find_and_load

    def timed_import(name, import_):
        if clock._depth:
            return find_and_load(name, import_)
        clock._depth += 1
        t = time.perf_counter()
        try:
            return find_and_load(name, import_)
        finally:
            clock._depth -= 1
            clock.add(clock.imports, clock.stage, time.perf_counter() - t)

    boot._find_and_load = timed_import

    from numba.core import caching

    load = caching.Cache.load_overload

    def timed_load(self, sig, target_context):
        t = time.perf_counter()
        try:
            return load(self, sig, target_context)
        finally:
            dt = time.perf_counter() - t
            clock.add(clock.loads, clock.stage, dt)
            clock.n_loads += 1
            clock.per_kernel.append((self._name.split(" ")[1] if " " in self._name else self._name, dt))

    caching.Cache.load_overload = timed_load

    def wrap(stage, fn):
        def staged(*a, **k):
            if clock._in_stage:
                return fn(*a, **k)
            outer, clock.stage, clock._in_stage = clock.stage, stage, True
            t = time.perf_counter()
            try:
                return fn(*a, **k)
            finally:
                clock.add(clock.t, stage, time.perf_counter() - t)
                clock.stage, clock._in_stage = outer, False
        return staged

    for stage, module, attr in STAGES:
        try:
            mod = importlib.import_module(module)
        except ImportError:
            continue
        owner, name = (getattr(mod, attr.split(".")[0], None), attr.split(".")[1]) if "." in attr else (mod, attr)
        if owner is None or not hasattr(owner, name):
            continue
        setattr(owner, name, wrap(stage, getattr(owner, name)))


def child(kind: str, out: str) -> dict:
    clock = Clock()
    t_import = time.perf_counter()
    if kind == "fly":
        import tiltwing.cli as cli
    else:
        import tiltwing
    clock.add(clock.imports, "start", time.perf_counter() - t_import)
    instrument(clock)  # imports the staged modules: their import time counts in "start"
    import tiltwing.timeloop as tl

    clock.add(clock.t, "start", time.perf_counter() - t_import)

    walls = []
    init = tl.Simulation.__init__

    def keep(self, *a, **k):  # the compiled loop's time: Simulation.wall, read at the end
        init(self, *a, **k)
        walls.append(self)

    tl.Simulation.__init__ = keep
    clock.stage = "other"
    if kind == "fly":
        code = cli.main(["fly", "--quiet", "--overwrite", "--out", out])
        assert code == 0, code
    else:
        tiltwing.simulate()
    total = time.perf_counter() - T0
    advance_load = sum(dt for name, dt in clock.per_kernel if name.endswith("advance"))
    return dict(total=total, stages=clock.t, imports=clock.imports, loads=clock.loads, n_loads=clock.n_loads,
                loop=sum(s.wall for s in walls) - advance_load,
                slowest_loads=sorted(clock.per_kernel, key=lambda x: -x[1])[:8])


def one(kind: str, src: str, tmp: str) -> dict:
    env = dict(os.environ, PYTHONPATH=src, OMP_NUM_THREADS="1", NUMBA_NUM_THREADS="1")
    t = time.perf_counter()
    r = subprocess.run([sys.executable, __file__, "--child", kind, "--out", str(Path(tmp) / "out")],
                       env=env, cwd=tmp, capture_output=True, text=True, check=True)
    wall = time.perf_counter() - t
    d = json.loads(r.stdout.strip().splitlines()[-1])
    d["wall"] = wall
    d["stages"]["start"] += wall - d["total"]  # the interpreter's start-up, before the child's clock
    return d


def measure(kind: str, srcs: dict, runs: int) -> dict:
    """{version: [one run's dict, ...]}, the versions alternating run by run (the load hits them alike)."""
    res = {v: [] for v in srcs}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(runs):
            for v, src in srcs.items():
                res[v].append(one(kind, src, tmp))
    return res


def median(xs):
    xs = sorted(xs)
    n = len(xs)
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def table(kind: str, res: dict) -> str:
    """Markdown: per stage, each version's wall time and this checkout's imports and kernel loads in it."""
    versions = list(res)
    cur = res[versions[0]]
    names = list(dict.fromkeys(k for runs in res.values() for d in runs for k in d["stages"]))
    head = " | ".join(f"{v}: wall" for v in versions)
    lines = [f"`{kind}`, {len(cur)} fresh processes per version, alternating, medians (s):", "",
             f"| stage | {head} | of which imports ({versions[0]}) | of which kernel loads ({versions[0]}) |",
             "|---|" + "---|" * (len(versions) + 2)]

    def col(v, name):
        return median([d["stages"].get(name, 0.0) for d in res[v]])

    for n in names:
        walls = " | ".join(f"{col(v, n):.3f}" for v in versions)
        lines.append(f"| {n} | {walls} | {median([d['imports'].get(n, 0.0) for d in cur]):.3f} | "
                     f"{median([d['loads'].get(n, 0.0) for d in cur]):.3f} |")
    other = " | ".join(f"{median([d['wall'] for d in res[v]]) - sum(col(v, n) for n in names):.3f}"
                       for v in versions)
    lines.append(f"| other | {other} | | |")
    whole = " | ".join(f"**{median([d['wall'] for d in res[v]]):.3f}**" for v in versions)
    lines.append(f"| **whole process** | {whole} | {median([sum(d['imports'].values()) for d in cur]):.3f}"
                 f" | {median([sum(d['loads'].values()) for d in cur]):.3f} |")
    for v in versions:
        loop, wall = median([d["loop"] for d in res[v]]), median([d["wall"] for d in res[v]])
        lines += ["", f"{v}: the compiled loop (Simulation.wall less the load of `advance`) {loop:.3f} s; the "
                  f"whole process without it {wall - loop:.3f} s; kernels loaded from the cache: "
                  f"{median([d['n_loads'] for d in res[v]]):.0f}, the slowest (one run): "
                  + ", ".join(f"{n} {t * 1e3:.0f} ms" for n, t in res[v][-1]["slowest_loads"][:4]) + "."]
    return "\n".join(lines)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--child", choices=["fly", "simulate"])
    ap.add_argument("--out", default="out")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--src", default=str(ROOT / "src"), help="the sources to profile (PYTHONPATH)")
    ap.add_argument("--baseline", help="a baseline commit, profiled alternately beside --src "
                    "(its sources extracted by baseline_src.py)")
    ap.add_argument("--only", choices=["fly", "simulate"])
    a = ap.parse_args()
    if a.child:
        print(json.dumps(child(a.child, a.out)))
    else:
        srcs = {"this checkout": a.src}
        if a.baseline:
            sys.path.insert(0, str(Path(__file__).resolve().parent))
            from baseline_src import extract

            srcs[f"baseline {a.baseline}"] = extract(a.baseline)
        print(f"load average {os.getloadavg()[0]:.1f} before")
        for kind in [a.only] if a.only else ["fly", "simulate"]:
            print(table(kind, measure(kind, srcs, a.runs)) + "\n")
        print(f"load average {os.getloadavg()[0]:.1f} after")
