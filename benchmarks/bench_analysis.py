"""Issue 11's two costs, and the corridor figure: the conversion corridor of the reference aircraft
(0-90 deg by 10, 0-220 kt by 20, two processes) and the linearisation of the paper's 30 s flight at 10
recorded instants. Writes docs/figures/corridor.png, docs/data/corridor.nc and docs/data/bench_analysis.json
(the numbers docs/stability.md quotes), with the machine's load average.

    PYTHONPATH=src .venv/bin/python benchmarks/bench_analysis.py [--workers 2] [--no-flight]

Run it as its own process for the eigenvalue timing: the one-BLAS-thread setting below only acts before numpy
is first imported (under run_all.py an earlier benchmark has imported it).
"""

import argparse
import json
import os
import time
from pathlib import Path

# one BLAS thread: on the shared, oversubscribed machine a multithreaded eigenvalue solve of the 149-state A
# took up to 1.4 s instead of 0.02 s (measured); the processes of the corridor are the parallelism here
for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def flight():
    """The packaged flight, recorded at 0.01 s: (Simulation, its records)."""
    from tiltwing.config import load_aircraft, load_scenario
    from tiltwing.timeloop import Simulation, run

    sim = Simulation(load_aircraft(), load_scenario())
    run(sim)
    return sim


def linearise_instants(sim, n=10):
    """Linearise at n recorded instants evenly over the flight (A, B and the eigenvalues): seconds."""
    from tiltwing.linear import linearize_record

    idx = np.linspace(0, sim.n_rec - 1, n + 2).astype(int)[1:-1]
    linearize_record(sim, int(idx[0]))  # warm: kernels loaded
    t_lin = t_eig = 0.0
    for i in idx:
        t0 = time.perf_counter()
        lin = linearize_record(sim, int(i))
        t1 = time.perf_counter()
        np.linalg.eigvals(lin.A)
        t_lin, t_eig = t_lin + t1 - t0, t_eig + time.perf_counter() - t1
    return t_lin + t_eig, t_lin, [float(sim.rec_t[i]) for i in idx], lin.A.shape[0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--no-flight", action="store_true")
    args = ap.parse_args()
    from tiltwing.analysis_plots import corridor_figure
    from tiltwing.corridor import corridor, level_flight_line

    out = dict(load_average_before=os.getloadavg(), cores=os.cpu_count())
    path = None
    if not args.no_flight:
        t0 = time.perf_counter()
        sim = flight()
        out["flight_s"] = time.perf_counter() - t0
        (out["linearise_10_instants_s"], out["linearise_10_instants_A_B_only_s"], out["instants_s"],
         out["n_states"]) = linearise_instants(sim)
        rec = sim.records()
        a = sim.layout.addr
        path = (rec.y[:, a.qdot + a.x] / 0.514444, np.degrees(rec.y[:, a.q + a.tilt]))
    t0 = time.perf_counter()
    ds = corridor(workers=args.workers)
    out["corridor_s"] = time.perf_counter() - t0
    out["corridor_points"] = int(ds.reason.size)
    out["corridor_inside"] = int(ds.inside.values.sum())
    out["corridor_exists"] = int(ds.exists.values.sum())
    out["load_average_after"] = os.getloadavg()
    line = level_flight_line(ds)
    ds = ds.merge(line)
    (ROOT / "docs" / "data").mkdir(exist_ok=True)
    ds.to_netcdf(ROOT / "docs" / "data" / "corridor.nc")
    corridor_figure(ds, ROOT / "docs" / "figures" / "corridor.png", flight=path,
                    title="Conversion corridor of the reference aircraft (40 rad/s)")
    out["reasons"] = {str(r): int((ds.reason.values == r).sum()) for r in np.unique(ds.reason.values)}
    out["attrs"] = {k: (v if not isinstance(v, np.ndarray) else v.tolist()) for k, v in ds.attrs.items()}
    (ROOT / "docs" / "data" / "bench_analysis.json").write_text(json.dumps(out, indent=1, default=float))
    write_doc_block(out)
    print(json.dumps(out, indent=1, default=float))


BEGIN, END = "<!-- generated: bench_analysis begin -->", "<!-- generated: bench_analysis end -->"


def write_doc_block(out):
    """Replace the generated block of docs/stability.md with this run's numbers."""
    r = out["reasons"]
    lines = [
        f"Measured on the shared {out['cores']}-core machine, load average {out['load_average_before'][0]:.1f} "
        f"before and {out['load_average_after'][0]:.1f} after:",
        "",
        "| quantity | measured | issue 11 asks |",
        "|---|---|---|",
        f"| corridor, {out['corridor_points']} points, {out['cores']} Dask worker processes | {out['corridor_s']:.0f} s | under 2 minutes |",
        f"| linearisation of the 30 s flight at 10 recorded instants ({out['n_states']} free states, A, B and "
        f"eigenvalues; one BLAS thread) | {out.get('linearise_10_instants_s', float('nan')):.2f} s, of which A and B "
        f"{out.get('linearise_10_instants_A_B_only_s', float('nan')):.2f} s | under 10 s |",
        "",
        f"Of the {out['corridor_points']} points, {out['corridor_exists']} have steady flight within the rotor, "
        f"power and flap limits and {out['corridor_inside']} of them an unstalled wing. Reasons: "
        + ", ".join(f"{k} {v}" for k, v in sorted(r.items())) + f". Installed power "
        f"{out['attrs']['power_available_kW']:.0f} kW (twice the trimmed hover power).",
    ]
    p = ROOT / "docs" / "stability.md"
    text = p.read_text(encoding="utf-8")
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    p.write_text(f"{head}{BEGIN}\n" + "\n".join(lines) + f"\n{END}{tail}", encoding="utf-8")


if __name__ == "__main__":
    main()
