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


def report(name, ds, sc) -> None:
    print(f"\n## {name}")
    for c in criteria(ds, sc):
        print("   ", c.line())
    t = ds.time.values
    for ti in TIMES_S:
        i = int(np.argmin(abs(t - ti)))
        print(f"    t = {ti:4.1f} s  tilt {float(ds.tilt[i]):5.1f} deg  speed {float(ds.speed_kt[i]):5.1f} kt  "
              f"wing alpha {float(ds.wing_alpha[i]):6.1f} deg  wing lift {float(ds.wing_lift[i]) / 1e3:6.2f} kN  "
              f"thrust {float(ds.thrust[i]) / 1e3:6.2f} kN")


def figure(runs) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for (name, (ds, rec)), style in zip(runs.items(), ("-", "--", ":")):
        t = ds.time.values
        conv = (t >= 11.0) & (t <= 27.0)
        axs[0].plot(t[conv], ds.wing_alpha.values[conv], style, label=f"{name}: free part")
        f = rec.diag[:, OUT.wing_immersed]
        if f.max() > 0:
            a = np.where(f > 0, np.degrees(rec.diag[:, OUT.wing_alpha_slip]), np.nan)
            axs[0].plot(rec.t[conv], a[conv], style, lw=2, label=f"{name}: immersed part")
        axs[1].plot(t[conv], ds.thrust.values[conv] / 1e3, style, label=name)
    axs[0].set_ylabel("wing angle of attack (deg)")
    axs[0].legend(fontsize=7)
    axs[1].set_ylabel("rotor thrust (kN)")
    axs[1].set_xlabel("time (s)")
    axs[1].legend(fontsize=7)
    axs[0].set_title("Conversion: the wing in the rotor's slipstream (scripts/slipstream_study.py)")
    fig.tight_layout()
    FIGURE.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(FIGURE, dpi=110)
    print(f"\nwrote {FIGURE}")


def main() -> int:
    runs = {}
    for name, over in CASES.items():
        ds, rec, sc = fly(over)
        report(name, ds, sc)
        runs[name] = (ds, rec)
    figure(runs)
    return 0


if __name__ == "__main__":
    sys.exit(main())
