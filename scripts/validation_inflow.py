"""The rotor inflow against NASA TM-100541's laser-velocimeter measurement at advance ratio 0.23 (docs/inflow.md).

    PYTHONPATH=src .venv/bin/python scripts/validation_inflow.py          # trims, prints, writes the figure

The rotor (src/tiltwing/data/inflow/tm100541_rotor.toml) on the hub-fixed rig of tm100541_mu023.toml is
trimmed, for each inflow model, to the measured thrust coefficient C_T = 0.0063 and zero first-harmonic
flapping (collective and cyclic, Newton on finite differences). The induced inflow of each model over the disk,
lambda = v / (Omega R) = lambda0 + (r/R)(lambda1c cos psi + lambda1s sin psi), is compared with the measured one
(sign: downwash positive here; the data's "mean" is negative for downwash), point by point and as the least-
squares fit of the same three terms to the data. Writes docs/figures/inflow_tm100541.png.
"""

from __future__ import annotations

import math
import sys
import tomllib
from pathlib import Path

import numpy as np

from tiltwing.config import aircraft_from_dict, scenario_from_dict
from tiltwing.layout import OUT
from tiltwing.timeloop import run_records

DATA = Path(__file__).resolve().parents[1] / "src" / "tiltwing" / "data" / "inflow"
FIGURE = Path(__file__).resolve().parents[1] / "docs" / "figures" / "inflow_tm100541.png"
CT_MEASURED = 0.0063  # TM-100541 (PROVENANCE.md)
TRIM_END_S = 0.8  # s: 28 revolutions per trim run, the transients have decayed
N_REV = 5  # revolutions averaged


def measured():
    """(psi rad, r/R, lambda) of the data, downwash positive; psi = 360 dropped (= 0); the digitising slips
    r/R 0.286 and 0.29 at psi 60 read as 0.86 and 0.90 (PROVENANCE.md)."""
    d = np.genfromtxt(DATA / "nasa_tm100541_mu023.csv", delimiter=",", names=True)
    psi, r, lam = d["psi"], d["rR"], -d["mean"]
    r = np.where((psi == 60) & np.isclose(r, 0.286), 0.86, r)
    r = np.where((psi == 60) & np.isclose(r, 0.29), 0.90, r)
    keep = psi < 360
    return np.radians(psi[keep]), r[keep], lam[keep]


def fit_harmonics(psi, r, lam):
    """Least-squares (lambda0, lambda1c, lambda1s) of lambda = l0 + r (l1c cos psi + l1s sin psi)."""
    A = np.column_stack([np.ones_like(psi), r * np.cos(psi), r * np.sin(psi)])
    return np.linalg.lstsq(A, lam, rcond=None)[0]


def rig(inflow: str, theta):
    """(aircraft, scenario) of the rig with the inflow model and (theta0, theta1c, theta1s) in deg."""
    a = tomllib.loads((DATA / "tm100541_rotor.toml").read_text(encoding="utf-8"))
    a["rotor"]["inflow"] = inflow
    s = tomllib.loads((DATA / "tm100541_mu023.toml").read_text(encoding="utf-8"))
    s["solver"]["end_time_s"] = TRIM_END_S
    s["rig"].update(fixed_collective_deg=float(theta[0]), theta1c_deg=float(theta[1]), theta1s_deg=float(theta[2]))
    return aircraft_from_dict(a), scenario_from_dict(s)


def steady(ac, sc):
    """Means over the last N_REV revolutions: C_T, flap (beta0, beta1c, beta1s) deg, (lambda0, 1c, 1s)."""
    rec = run_records(ac, sc)
    Om, R = sc.spin_up.rotor_speed_rad_s, ac.rotor.radius_m
    m = rec.t > rec.t[-1] - N_REV * 2 * math.pi / Om
    g = rec.diag[m]
    CT = g[:, OUT.thrust].mean() / (ac.air.density_kg_m3 * math.pi * R**2 * (Om * R) ** 2)
    psi, beta = rec.q("psi")[m], rec.q("beta")[m][:, 0]
    A = np.column_stack([np.ones_like(psi), np.cos(psi), np.sin(psi)])
    flap = np.degrees(np.linalg.lstsq(A, beta, rcond=None)[0])
    lam = np.array([g[:, OUT.v0].mean(), g[:, OUT.v1c].mean(), g[:, OUT.v1s].mean()]) / (Om * R)
    steady.chi = float(g[:, OUT.wake_skew].mean())
    return CT, flap, lam


def trim(inflow: str, theta0=(8.16, 1.52, -4.13), iterations: int = 4):
    """Collective and cyclic (deg) to C_T = CT_MEASURED and beta1c = beta1s = 0 (Newton, finite differences)."""
    theta = np.array(theta0, float)

    def residual(th):
        CT, flap, lam = steady(*rig(inflow, th))
        return np.array([(CT - CT_MEASURED) * 1e3, flap[1], flap[2]]), (CT, flap, lam)

    r, out = residual(theta)
    for _ in range(iterations):
        if np.abs(r).max() < 0.01:
            break
        J = np.empty((3, 3))
        for j in range(3):
            d = np.zeros(3)
            d[j] = 0.25
            J[:, j] = (residual(theta + d)[0] - r) / 0.25
        theta = theta - np.linalg.solve(J, r)
        r, out = residual(theta)
    return theta, out


def model_lambda(lam, psi, r):
    return lam[0] + r * (lam[1] * np.cos(psi) + lam[2] * np.sin(psi))


def figure(psi, r, lam, models) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(3, 4, figsize=(11, 7.5), sharex=True, sharey=True)
    rr = np.linspace(0.2, 1.0, 30)
    for ax, p in zip(axs.flat, np.unique(psi)):
        k = psi == p
        ax.plot(r[k], lam[k], "ko", ms=3, label="TM-100541 (measured)")
        for (name, l), style in zip(models.items(), ("b--", "r-")):
            ax.plot(rr, model_lambda(l, p, rr), style, label=name)
        ax.set_title(f"psi = {math.degrees(p):.0f} deg", fontsize=9)
        ax.grid(alpha=0.3)
    axs[0, 0].legend(fontsize=7)
    for ax in axs[-1]:
        ax.set_xlabel("r/R")
    for ax in axs[:, 0]:
        ax.set_ylabel("lambda_i (down +)")
    fig.suptitle("Induced inflow at mu = 0.23: NASA TM-100541 against the trimmed models "
                 "(scripts/validation_inflow.py)", fontsize=10)
    fig.tight_layout()
    FIGURE.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(FIGURE, dpi=110)
    print(f"wrote {FIGURE}")


def main() -> int:
    psi, r, lam = measured()
    fit = fit_harmonics(psi, r, lam)
    print(f"measured ({len(psi)} points), fitted: lambda0 {fit[0]:.4f}  lambda1c {fit[1]:.4f}  lambda1s {fit[2]:.4f}  "
          f"(rms of the data about the fit {np.sqrt(np.mean((lam - model_lambda(fit, psi, r)) ** 2)):.4f})")
    models = {}
    for inflow, label in (("uniform", "uniform"), ("three_state", "three-state")):
        theta, (CT, flap, lm) = trim(inflow)
        rms = np.sqrt(np.mean((lam - model_lambda(lm, psi, r)) ** 2))
        print(f"{label:11s}: trim theta0 {theta[0]:.2f} theta1c {theta[1]:.2f} theta1s {theta[2]:.2f} deg; "
              f"C_T {CT:.5f}, beta0 {flap[0]:.2f} beta1c {flap[1]:.3f} beta1s {flap[2]:.3f} deg; "
              f"lambda0 {lm[0]:.4f} lambda1c {lm[1]:.4f} lambda1s {lm[2]:.4f}; rms vs data {rms:.4f}")
        models[label] = lm
        kx = 15 * math.pi / 32 * math.tan(steady.chi / 2)
        print(f"{'':11s}  wake skew chi {math.degrees(steady.chi):.1f} deg, Pitt-Peters k_x(chi) {kx:.2f}, "
              f"lambda1c / lambda0 {lm[1] / lm[0]:.2f}")
    figure(psi, r, lam, models)
    return 0


if __name__ == "__main__":
    sys.exit(main())
