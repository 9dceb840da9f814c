"""The paper's flight with dynamic stall on the blades (rotor.dynamic_stall), on the wing (wing.dynamic_stall)
and on both, beside the default (four-state blades, static-table wing): where the blade sections and the wing
stall (separated fraction 1 - f'' and the leading-edge vortex over time and radius; the wing's angle of attack
and its section's separation through the conversion), and what it changes.  Writes
docs/figures/flight_dynamic_stall.png and prints the tables quoted in docs/aerodynamics.md section 4.7.

    .venv/bin/python scripts/flight_dynamic_stall.py        # four flights of 30 s: a few minutes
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


CASES = {"default": (False, False), "blades": (True, False), "wing": (False, True), "both": (True, True),
         "wing, attached only": (False, True, False)}
"""(rotor.dynamic_stall, wing.dynamic_stall[, the wing section's separated-flow states]) of each flight.  The
last is an experiment, not a configuration: the wing's unsteady section with its dynamic-stall states held
(the attached states and the static Kirchhoff stall only), to tell the wing's dynamic stall from the section
model's steady difference to the table."""


def fly(blades: bool, wing: bool = False, wing_separated: bool = True):
    """(Records, Dataset) of the packaged flight with the blades' and the wing's dynamic stall on or off."""
    import tomllib

    base = load_aircraft()
    d = tomllib.loads(dump_toml(base))
    d["rotor"]["dynamic_stall"] = blades
    d["wing"]["dynamic_stall"] = wing
    ac = aircraft_from_dict(d, base_dir=ROOT / "src" / "tiltwing" / "data")
    sc = load_scenario()
    sim = Simulation(ac, sc)
    if not wing_separated:  # the experiment of CASES: the wing section's separated-flow states held at 0
        w = sim.model.wing
        sim.model = sim.model._replace(wing=w._replace(section_options=w.section_options._replace(dynamic_stall=0.0)))
    monitor = Monitor(sim.model, sim.layout, sc.solver.output_step_s)
    failure = run(sim, monitor=monitor)
    rec = sim.records(0, sim.n_rec)
    ds = build_dataset(rec, attrs=run_attributes(ac, sc, rec))
    return rec, ds, failure


def at(ds, name, t):
    return float(np.interp(t, ds.time.values, ds[name].values))


def summary(ds):
    conv = (ds.time.values >= 12.0) & (ds.time.values <= 26.0)
    return dict(alt12=at(ds, "altitude_ft", 12.0), kt30=at(ds, "speed_kt", 30.0), alt30=at(ds, "altitude_ft", 30.0),
                thrust=float(ds.thrust.max()) / 1e3, wing_lift=float(ds.wing_lift.values[conv].max()) / 1e3,
                tilt_torque=float(np.abs(ds.tilt_torque.values[conv]).max()) / 1e3)


def wing_stall(rec):
    """(t, alpha (deg), V (m/s), 1 - f'', stalled: |C_N'| > C_N1 at the wing's Mach) of the free wing part."""
    from tiltwing.aero.bl_constants import COL_CN1, tabulated_row
    from tiltwing.layout import OUT

    x = rec.layout.wing_aero_states(rec.y)[:, 0]  # (n, 8): the free part
    V = rec.diag[:, OUT.wing_V]
    a_sound = load_aircraft().air.speed_of_sound_m_s
    cn1 = np.array([tabulated_row(v / a_sound)[COL_CN1] for v in V])
    return rec.t, np.degrees(rec.diag[:, OUT.wing_alpha]), V, x[:, 5], np.abs(x[:, 4]) > cn1


def separated(rec):
    """(t, radii, separated fraction 1 - f'' max over blades (n, n_p), vortex shed (tau_v > 0) any blade)."""
    lay = rec.layout
    aero = lay.aero_states(rec.y)  # (n, n_b, n_p, 8)
    return rec.t, lay.section_radii, aero[..., 5].max(axis=1), (aero[..., 7] > 0.0).any(axis=1)


def figure(recs, dss):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t, r, sep, vortex = separated(recs["both"])
    fig, axs = plt.subplots(4, 1, figsize=(11, 13), sharex=True)
    im = axs[0].pcolormesh(t, r, sep.T, shading="nearest", cmap="magma_r", vmin=0.0, vmax=1.0)
    tv, rv = np.nonzero(vortex)
    axs[0].plot(t[tv], r[rv], "c.", ms=2, label="leading-edge vortex shed (tau_v > 0), any blade")
    fig.colorbar(im, ax=axs[0], location="top", fraction=0.08, pad=0.12,
                 label="separated fraction 1 - f'' (max over blades)")
    axs[0].set_ylabel("section radius (m)")
    axs[0].legend(fontsize=8, loc="upper left")
    axs[0].set_title("Blade sections with dynamic stall on: where the flow separates", fontsize=10)
    tw, aw, Vw, sepw, stw = wing_stall(recs["both"])
    ok = Vw > 10.0  # the angle is undefined near V = 0
    axs[1].plot(tw, np.where(ok, aw, np.nan), "g-", lw=1.0, label="wing angle of attack (free part), airspeed > 10 m/s")
    axs[1].plot(tw[ok & stw], aw[ok & stw], "r.", ms=3, label="wing section past the stall onset (|C_N'| > C_N1)")
    axs[1].axhline(14.0, color="k", ls=":", lw=0.8, label="static stall of the packaged NACA 0012 (14 deg)")
    ax2 = axs[1].twinx()
    ax2.plot(tw, np.where(ok, sepw, np.nan), "m--", lw=0.8, label="wing separated fraction 1 - f''")
    ax2.set_ylabel("1 - f'' (wing)")
    ax2.set_ylim(0, 1.05)
    axs[1].set_ylabel("angle of attack (deg)")
    axs[1].legend(fontsize=8, loc="upper right")
    ax2.legend(fontsize=8, loc="center right")
    axs[1].set_title("Wing with dynamic stall on: the conversion sweeps its angle from 90 deg through stall",
                     fontsize=10)
    for key, style, label in (("default", "b-", "static table (default)"), ("both", "r--", "dynamic stall")):
        axs[2].plot(dss[key].time, dss[key].wing_lift / 1e3, style, lw=0.9, label=f"wing lift, {label}")
    axs[2].set_ylabel("wing lift (kN)")
    axs[2].legend(fontsize=8)
    axs[3].plot(dss["default"].time, dss["default"].thrust / 1e3, "b-", lw=0.8, label="thrust, default")
    axs[3].plot(dss["both"].time, dss["both"].thrust / 1e3, "r--", lw=0.8, label="thrust, dynamic stall on both")
    axs[3].set_ylabel("rotor thrust (kN)")
    axs[3].set_xlabel("time (s)")
    axs[3].legend(fontsize=8)
    fig.suptitle("The paper's flight (spin-up, climb, hover, conversion, cruise) with dynamic stall on blades and "
                 "wing", fontsize=11)
    fig.savefig(FIG, dpi=100, bbox_inches="tight")
    plt.close(fig)
    return FIG


def main():
    runs = {k: fly(*v) for k, v in CASES.items()}
    recs = {k: v[0] for k, v in runs.items()}
    dss = {k: v[1] for k, v in runs.items()}
    sums = {k: summary(v) for k, v in dss.items()}
    print("| | default (four-state blades, static wing) | dynamic stall: blades | wing | both | wing section without "
          "its dynamic-stall states (experiment) |\n|---|---|---|---|---|---|")
    for key, label in (("alt12", "altitude at 12 s (ft)"), ("kt30", "speed at 30 s (kt)"),
                       ("alt30", "altitude at 30 s (ft)"), ("thrust", "peak thrust (kN)"),
                       ("wing_lift", "peak wing lift in the conversion, 12-26 s (kN)"),
                       ("tilt_torque", "peak tilt-drive torque in the conversion (kN m)")):
        print(f"| {label} | " + " | ".join(f"{sums[c][key]:.2f}" for c in CASES) + " |")
    print("| run | " + " | ".join("failed: " + str(runs[c][2]) if runs[c][2] else "ok" for c in CASES) + " |")
    t, r, sep, vortex = separated(recs["both"])
    stalled = sep > 0.3
    print(f"\nblades: sections with 1 - f'' > 0.3 (any blade): {int(stalled.any(axis=1).sum())} of {t.size} records; "
          f"first at t = {t[stalled.any(axis=1)][0]:.2f} s" if stalled.any() else "\nno section has 1 - f'' > 0.3")
    if vortex.any():
        print(f"leading-edge vortex shed at {int(vortex.any(axis=1).sum())} records, t = "
              f"{t[vortex.any(axis=1)][0]:.2f} .. {t[vortex.any(axis=1)][-1]:.2f} s, radii "
              f"{r[vortex.any(axis=0)].min():.2f} .. {r[vortex.any(axis=0)].max():.2f} m")
    tw, aw, Vw, sepw, stw = wing_stall(recs["both"])
    fast = Vw > 10.0
    if (stw & fast).any():
        ts = tw[stw & fast]
        print(f"wing: past the stall onset (|C_N'| > C_N1, airspeed > 10 m/s) from t = {ts[0]:.2f} to {ts[-1]:.2f} s; "
              f"its angle then {aw[stw & fast].max():.1f} .. {aw[stw & fast].min():.1f} deg")
        seg = (tw >= ts[0]) & (tw <= ts[-1])
        with np.errstate(invalid="ignore", divide="ignore"):
            k = np.abs(np.gradient(np.radians(aw), tw)) * load_aircraft().wing.chord_m / (2.0 * Vw)
        below = tw[(tw > ts[0]) & (aw < 14.0)]
        print(f"  reduced frequency k = alpha_dot c / (2 V) there: {k[seg].min():.4f} .. {k[seg].max():.4f} "
              f"(median {np.median(k[seg]):.4f}); the angle passes 14 deg at {below[0]:.2f} s, the section "
              f"reattaches (|C_N'| < C_N1) {ts[-1] - below[0]:.2f} s later")
    conv = fast & (tw > 12.0) & (tw < 26.0)
    rate = np.gradient(aw, tw)
    print(f"wing angle in the conversion (airspeed > 10 m/s): {aw[conv].max():.1f} down to {aw[conv].min():.1f} deg, "
          f"fastest {np.abs(rate[conv]).max():.1f} deg/s")
    sc = load_scenario()
    for name, ds in dss.items():
        print(name, "Table 1:", "; ".join(c.line() for c in criteria(ds, sc)))
    for c in ("wing", "wing, attached only"):
        print(f"altitude difference, {c} - default (ft): " + ", ".join(
            f"{at(dss[c], 'altitude_ft', x) - at(dss['default'], 'altitude_ft', x):+.2f} at {x:g} s"
            for x in (20.0, 21.0, 22.0, 24.0, 26.0, 30.0)))
    d0, d1 = dss["default"], dss["both"]
    conv_t = (d0.time.values >= 12.0) & (d0.time.values <= 26.0)
    dl = np.abs(d1.wing_lift.values - d0.wing_lift.values)[conv_t]
    print(f"largest wing-lift difference in the conversion, both on - default: {dl.max() / 1e3:.2f} kN at "
          f"t = {d0.time.values[conv_t][np.argmax(dl)]:.2f} s")
    print("wrote", figure(recs, dss).relative_to(ROOT))


if __name__ == "__main__":
    main()
