"""The figures and numbers of docs/stability.md besides the corridor (benchmarks/bench_analysis.py): the
Campbell diagram in vacuum and with aerodynamics (rotating and fixed frame), and the ground-resonance
boundary against rotor speed and lag damper, with and without the lag spring, model against reference.

    PYTHONPATH=src .venv/bin/python scripts/stability_figures.py

Writes docs/figures/campbell_*.png, docs/figures/ground_resonance.png and docs/data/stability_numbers.json.
"""

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from tiltwing.analysis_plots import campbell_figure  # noqa: E402
from tiltwing.config import aircraft_from_dict, load_aircraft  # noqa: E402
from tiltwing.ground_resonance import boundary  # noqa: E402
from tiltwing.modes import campbell  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FIG = ROOT / "docs" / "figures"


def campbells(ac):
    """The four diagrams; returns the damping-ratio range of the rotating-frame flap modes with aerodynamics."""
    speeds = 40.0 * np.linspace(0.1, 1.2, 12)
    flap = None
    for aero in (False, True):
        for fixed in (False, True):
            sp = speeds[speeds >= 12.0] if aero else speeds
            ds = campbell(ac, sp, aero=aero, fixed_frame=fixed)
            name = f"campbell_{'aero' if aero else 'vacuum'}_{'fixed' if fixed else 'rotating'}.png"
            campbell_figure(ds, FIG / name)
            if aero and not fixed:
                z = ds.damping_ratio.values[ds.name.values == "flap"]
                flap = dict(min=float(np.nanmin(z)), max=float(np.nanmax(z)), speeds=sp.tolist())
    return flap


def ground_resonance():
    dampers = np.array([25.0, 50.0, 100.0, 200.0, 300.0, 400.0])
    grid = np.arange(10.0, 60.1, 2.5)
    out, fig = {}, plt.figure(figsize=(7, 4.5))
    ax = fig.gca()
    for spring, colour in ((5e4, "tab:blue"), (0.0, "tab:red")):
        ac = aircraft_from_dict({"landing_gear": {"damping_x_N_s_per_m": 4000.0},
                                 "rotor": {"lag_spring_N_m_per_rad": spring}})
        ds = boundary(ac, dampers, grid)
        ref, mod = ds.reference_rad_s.values, ds.model_rad_s.values
        out[f"lag_spring_{spring:g}"] = dict(dampers=dampers.tolist(), reference=ref.tolist(), model=mod.tolist())
        for b in range(2):
            ax.plot(ref[:, b], dampers, "-", color=colour, label=f"Coleman-Feingold, k = {spring:g}" if b == 0 else None)
            ax.plot(mod[:, b], dampers, "o", color=colour, mfc="none", label=f"model, k = {spring:g}" if b == 0 else None)
    ax.set_xlabel("rotor speed (rad/s)")
    ax.set_ylabel("lag damper (N m s/rad)")
    ax.set_title("Ground resonance: unstable inside each curve (gear damping 4000 N s/m)")
    ax.axvline(40.0, color="k", ls=":", lw=0.8)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(FIG / "ground_resonance.png", dpi=110)
    return out


def main():
    ac = load_aircraft()
    numbers = dict(flap_damping_with_aero=campbells(ac), ground_resonance=ground_resonance())
    (ROOT / "docs" / "data" / "stability_numbers.json").write_text(json.dumps(numbers, indent=1))
    print(json.dumps(numbers, indent=1))


if __name__ == "__main__":
    main()
