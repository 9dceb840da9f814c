"""The paper's flight with the rotor's slipstream on the wing, against the paper's wing (docs/aerodynamics.md).

    PYTHONPATH=src .venv/bin/python scripts/slipstream_study.py     # prints the numbers, writes the figure

Flies the packaged flight three times: the paper's model (slipstream off, uniform inflow), the slipstream on,
and the slipstream and the three-state inflow on. Prints the Table 1 criteria of each (mission.py), the wing
angle of attack, lift and the rotor thrust through the conversion, and writes
docs/figures/slipstream_conversion.png (wing angle of attack and thrust against time, with and without).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from tiltwing.config import aircraft_from_dict, load_scenario
from tiltwing.layout import OUT
from tiltwing.mission import criteria
from tiltwing.results import build_dataset
from tiltwing.timeloop import run_records

FIGURE = Path(__file__).resolve().parents[1] / "docs" / "figures" / "slipstream_conversion.png"
CASES = {
    "paper (slipstream off, uniform inflow)": {},
    "slipstream on": {"wing": {"slipstream": True}},
    "slipstream on, three-state inflow": {"wing": {"slipstream": True}, "rotor": {"inflow": "three_state"}},
}
TIMES_S = (14.0, 17.0, 20.0, 23.0, 25.0)


def fly(overrides: dict):
    """The flight with the aircraft overrides; returns (dataset, raw records, scenario)."""
    sc = load_scenario()
    rec = run_records(aircraft_from_dict(overrides), sc)
    return build_dataset(rec), rec, sc


def report(name, ds, rec, sc) -> None:
    print(f"\n## {name}")
    for c in criteria(ds, sc):
        print("   ", c.line())
    g, t = rec.diag, rec.t
    for ti in TIMES_S:
        i = int(np.argmin(abs(t - ti)))
        print(f"    t = {ti:4.1f} s  tilt {float(ds.tilt[i]):5.1f} deg  speed {float(ds.speed_kt[i]):5.1f} kt  "
              f"wing alpha free {np.degrees(g[i, OUT.wing_alpha]):5.1f} / immersed "
              f"{np.degrees(g[i, OUT.wing_alpha_slip]):5.1f} deg (f = {g[i, OUT.wing_immersed]:.2f})  "
              f"wing lift {g[i, OUT.wing_lift] / 1e3:5.2f} kN  thrust {g[i, OUT.thrust] / 1e3:5.2f} kN")
    conv = (t >= sc.conversion.start_s) & (t <= sc.conversion.end_s)
    late = conv & (t > sc.conversion.start_s + 0.5)
    i = int(np.argmin(abs(t - 11.5)))
    print(f"    hover at 11.5 s: thrust {g[i, OUT.thrust] / 1e3:.2f} kN, wing force z {g[i, OUT.wing_Fz]:.2f} N, "
          f"slipstream {g[i, OUT.slip_velocity]:.2f} m/s; conversion: largest immersed angle of attack "
          f"{np.degrees(np.abs(g[late, OUT.wing_alpha_slip])).max():.1f} deg")
    print(f"    conversion: peak thrust {g[conv, OUT.thrust].max() / 1e3:.2f} kN, least thrust "
          f"{g[conv, OUT.thrust].min() / 1e3:.2f} kN, peak wing lift {g[conv, OUT.wing_lift].max() / 1e3:.2f} kN")


def figure(runs) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for (name, rec), style in zip(runs.items(), ("-", "--", ":")):
        t, g = rec.t, rec.diag
        k = (t >= 12.5) & (t <= 27.0)
        axs[0].plot(t[k], np.degrees(g[k, OUT.wing_alpha]), style, label=f"{name}: free part")
        f = g[:, OUT.wing_immersed]
        if f.max() > 0:
            a = np.where(f > 0, np.degrees(g[:, OUT.wing_alpha_slip]), np.nan)
            axs[0].plot(t[k], a[k], style, lw=2.5, label=f"{name}: immersed part (f = {f[k].mean():.2f})")
        axs[1].plot(t[k], g[k, OUT.wing_lift] / 1e3, style, label=name)
        axs[2].plot(t[k], g[k, OUT.thrust] / 1e3, style, label=name)
    for ax, lab in zip(axs, ("wing angle of attack (deg)", "wing lift (kN)", "rotor thrust (kN)")):
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axs[2].set_xlabel("time (s); tilt 0 deg at 12 s, 75 deg at 21 s, 85 deg at 26 s")
    axs[0].set_title("Conversion: the wing in the rotor's slipstream (scripts/slipstream_study.py)")
    fig.tight_layout()
    FIGURE.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(FIGURE, dpi=110)
    print(f"\nwrote {FIGURE}")


def hover_download() -> None:
    """The momentum estimate of docs/aerodynamics.md at the reference aircraft's weight."""
    from tiltwing.aero.airfoil import load_airfoil
    from tiltwing.config import load_aircraft

    ac = load_aircraft()
    R, z, rho = ac.rotor.radius_m, ac.slipstream_distance_m, ac.air.density_kg_m3
    v_h = (ac.weight_N / (2 * rho * ac.disk_area_m2)) ** 0.5
    v_s = v_h * (1 + z / (z * z + R * R) ** 0.5)
    tab = load_airfoil(ac.wing.airfoil)
    cd0 = float(np.interp(0.0, tab.alpha, tab.cd[0]))
    f = min(1.0, 2 * R / (1 + z / (z * z + R * R) ** 0.5) ** 0.5 / ac.wing.span_m)
    print(f"hover download estimate at the weight {ac.weight_N / 1e3:.2f} kN: z = {z:.3f} m, v_h = {v_h:.2f} m/s, "
          f"v_s = {v_s:.2f} m/s, R_s = {R / (1 + z / (z * z + R * R) ** 0.5) ** 0.5:.2f} m, f = {f:.2f}, "
          f"c_d(0) = {cd0:.4f}, D = {0.5 * rho * v_s**2 * f * ac.wing.area_m2 * cd0:.2f} N")


def main() -> int:
    hover_download()
    runs = {}
    for name, over in CASES.items():
        ds, rec, sc = fly(over)
        report(name, ds, rec, sc)
        runs[name] = rec
    figure(runs)
    return 0


if __name__ == "__main__":
    sys.exit(main())
