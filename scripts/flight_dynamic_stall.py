"""The paper's flight with the blade sections' dynamic stall on (rotor.dynamic_stall = true) beside the default
four-state model: where the blade sections stall (separated fraction 1 - f'' and the leading-edge vortex over
time and radius), where the wing passes its static stall angle, and what it changes.  Writes
docs/figures/flight_dynamic_stall.png and prints the table quoted in docs/aerodynamics.md section 4.7.

    .venv/bin/python scripts/flight_dynamic_stall.py        # two flights of 30 s: a few minutes

The wing has no section states (static full-circle table, aero/wing.py): its panel shows the angle of attack
against the table's static stall angle.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from tiltwing.config import load_aircraft, load_scenario  # noqa: E402
from tiltwing.config.loading import aircraft_from_dict  # noqa: E402
from tiltwing.config import dump_toml  # noqa: E402
from tiltwing.health import Monitor  # noqa: E402
from tiltwing.mission import criteria  # noqa: E402
from tiltwing.results import build_dataset  # noqa: E402
from tiltwing.timeloop import Simulation, run, run_attributes  # noqa: E402

FIG = ROOT / "docs" / "figures" / "flight_dynamic_stall.png"


def fly(dynamic_stall: bool):
    """(Records, Dataset) of the packaged flight with the blades' dynamic stall on or off."""
    import tomllib

    base = load_aircraft()
    d = tomllib.loads(dump_toml(base))
    d["rotor"]["dynamic_stall"] = dynamic_stall
    ac = aircraft_from_dict(d, base_dir=ROOT / "src" / "tiltwing" / "data")
    sc = load_scenario()
    sim = Simulation(ac, sc)
    monitor = Monitor(sim.model, sim.layout, sc.solver.output_step_s)
    failure = run(sim, monitor=monitor)
    rec = sim.records(0, sim.n_rec)
    ds = build_dataset(rec, attrs=run_attributes(ac, sc, rec))
    return rec, ds, failure


def at(ds, name, t):
    return float(np.interp(t, ds.time.values, ds[name].values))


def summary(ds):
    return dict(alt12=at(ds, "altitude_ft", 12.0), kt30=at(ds, "speed_kt", 30.0), alt30=at(ds, "altitude_ft", 30.0),
                thrust=float(ds.thrust.max()) / 1e3)


def separated(rec):
    """(t, radii, separated fraction 1 - f'' max over blades (n, n_p), vortex shed (tau_v > 0) any blade)."""
    lay = rec.layout
    aero = lay.aero_states(rec.y)  # (n, n_b, n_p, 8)
    return rec.t, lay.section_radii, aero[..., 5].max(axis=1), (aero[..., 7] > 0.0).any(axis=1)


def figure(rec_ds, ds_ds, ds_4):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t, r, sep, vortex = separated(rec_ds)
    fig, axs = plt.subplots(3, 1, figsize=(11, 10), sharex=True)
    im = axs[0].pcolormesh(t, r, sep.T, shading="nearest", cmap="magma_r", vmin=0.0, vmax=1.0)
    tv, rv = np.nonzero(vortex)
    axs[0].plot(t[tv], r[rv], "c.", ms=2, label="leading-edge vortex shed (tau_v > 0), any blade")
    fig.colorbar(im, ax=axs[0], label="separated fraction 1 - f'' (max over blades)")
    axs[0].set_ylabel("section radius (m)")
    axs[0].legend(fontsize=8, loc="upper left")
    axs[0].set_title("Blade sections with dynamic stall on: where the flow separates", fontsize=10)
    alpha = ds_ds.section_alpha.values  # (n, n_b, n_p), deg
    axs[1].plot(ds_ds.time, np.abs(alpha).max(axis=(1, 2)), "r-", lw=0.8, label="max |section alpha|, dynamic stall")
    axs[1].plot(ds_4.time, np.abs(ds_4.section_alpha.values).max(axis=(1, 2)), "b-", lw=0.6, alpha=0.6,
                label="max |section alpha|, four-state")
    wing = np.where(ds_ds.wing_airspeed.values > 10.0, ds_ds.wing_alpha.values, np.nan)  # undefined near V = 0
    axs[1].plot(ds_ds.time, wing, "g-", lw=1.0, label="wing alpha where its airspeed > 10 m/s (static table)")
    axs[1].axhline(14.0, color="k", ls=":", lw=0.8, label="static stall of the packaged NACA 0012 (14 deg)")
    axs[1].set_ylabel("angle of attack (deg)")
    axs[1].set_ylim(-5, 45)
    axs[1].legend(fontsize=8, loc="upper right")
    axs[2].plot(ds_4.time, ds_4.thrust / 1e3, "b-", lw=0.8, label="thrust, four-state (default)")
    axs[2].plot(ds_ds.time, ds_ds.thrust / 1e3, "r--", lw=0.8, label="thrust, dynamic stall")
    axs[2].set_ylabel("rotor thrust (kN)")
    axs[2].set_xlabel("time (s)")
    axs[2].legend(fontsize=8)
    fig.suptitle("The paper's flight (spin-up, climb, hover, conversion, cruise) with blade dynamic stall", fontsize=11)
    fig.tight_layout()
    fig.savefig(FIG, dpi=100)
    plt.close(fig)
    return FIG


def main():
    rec4, ds4, f4 = fly(False)
    recd, dsd, fd = fly(True)
    s4, sd = summary(ds4), summary(dsd)
    print("| | four-state (default) | dynamic stall |\n|---|---|---|")
    for key, label in (("alt12", "altitude at 12 s (ft)"), ("kt30", "speed at 30 s (kt)"),
                       ("alt30", "altitude at 30 s (ft)"), ("thrust", "peak thrust (kN)")):
        print(f"| {label} | {s4[key]:.2f} | {sd[key]:.2f} |")
    print(f"| run | {'failed: ' + str(f4) if f4 else 'ok'} | {'failed: ' + str(fd) if fd else 'ok'} |")
    t, r, sep, vortex = separated(recd)
    stalled = sep > 0.3
    print(f"\nsections with 1 - f'' > 0.3 (any blade): {int(stalled.any(axis=1).sum())} of {t.size} records; "
          f"first at t = {t[stalled.any(axis=1)][0]:.2f} s" if stalled.any() else "\nno section has 1 - f'' > 0.3")
    if vortex.any():
        print(f"leading-edge vortex shed at {int(vortex.any(axis=1).sum())} records, t = "
              f"{t[vortex.any(axis=1)][0]:.2f} .. {t[vortex.any(axis=1)][-1]:.2f} s, radii "
              f"{r[vortex.any(axis=0)].min():.2f} .. {r[vortex.any(axis=0)].max():.2f} m")
    sc = load_scenario()
    for name, ds in (("four-state", ds4), ("dynamic stall", dsd)):
        print(name, "Table 1:", "; ".join(c.line() for c in criteria(ds, sc)))
    print("wrote", figure(recd, dsd, ds4).relative_to(ROOT))


if __name__ == "__main__":
    main()
