"""All benchmarks, one after the other (``make bench``); the numbers go into docs/performance.md.

    .venv/bin/python benchmarks/run_all.py
"""

import runpy
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
SCRIPTS = [
    ("Multibody kernel against Pinocchio", "bench_multibody.py", []),
    ("Joint against absolute coordinates", "bench_absolute.py", []),
    ("Aerodynamics kernel", "bench_aero.py", []),
    ("Right-hand side split", "bench_rhs.py", []),
    ("Scaling with blades and Gauss points", "bench_scaling.py", ["--plot", "docs/figures/perf_scaling.png"]),
    ("Cost per rotor", "bench_rotors.py", ["--write", "docs/performance.md"]),
    ("The paper's flight: warm, cold, memory", "bench_flight.py", ["--runs", "3"]),
    ("The flight against the baseline commit, side by side", "bench_baseline.py", ["--runs", "5"]),
    ("Order of convergence through the breaks, against 0249002", "bench_order.py", ["--windows", "6.1,12,30"]),
    ("The whole command and a fresh simulate(), against 713d877", "bench_command.py", ["--runs", "3"]),
    ("Where the command's time goes", "profile_command.py", ["--runs", "3"]),
    ("The figures alone or with a forked share", "bench_figures.py", ["--runs", "5"]),
    ("The cold compile stage by stage, each in its own process, against one process: the peak memory",
     "bench_compile_stages.py", []),
    ("Flight sweeps on 2 Dask workers against the series", "bench_sweep.py", []),
    ("Conversion corridor and linearisation of the flight (docs/stability.md)", "bench_analysis.py", []),
]

if __name__ == "__main__":
    sys.path.insert(0, str(HERE.parent / "tests" / "multibody"))
    sys.path.insert(0, str(HERE))
    for title, script, argv in SCRIPTS:
        print(f"\n## {title}  ({script})\n", flush=True)
        sys.argv = [script] + argv
        runpy.run_path(str(HERE / script), run_name="__main__")
