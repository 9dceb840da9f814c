"""Figures of the analyses: the conversion corridor and the Campbell diagram (matplotlib, Agg).

The corridor: tilt (deg) against speed (kt); colour = the horizontal acceleration available with vertical
balance (g), the bold contour a_x = 0 is steady level flight, markers say why each point outside the corridor
is outside (corridor.REASONS), the dashed line is a flown path (tilt against speed). The Campbell diagram:
modal frequency (per rev) against rotor speed, coloured by damping ratio, with the 1/rev lines.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ACCEL_RANGE_G = 1.0  # colour range of the corridor's a_x: the steadily accelerating flight of interest
MARKERS = {"no vertical balance": ("x", "k"), "collective limit": ("s", "tab:purple"),
           "thrust limit": ("^", "tab:red"), "power": ("v", "tab:orange"), "flap stops": ("D", "tab:brown"),
           "wing stall": ("o", "tab:gray")}


def corridor_figure(ds, path, flight=None, title="Conversion corridor"):
    """Draw the corridor dataset (corridor.corridor) to ``path``; flight: (speed_kt, tilt_deg) arrays."""
    fig, ax = plt.subplots(figsize=(8, 5.5))
    V, D = np.meshgrid(ds.speed_kt.values, ds.tilt_deg.values)
    a = np.where(ds.exists.values, ds.accel_x_g.values, np.nan)
    pc = ax.pcolormesh(V, D, a, cmap="coolwarm_r", vmin=-ACCEL_RANGE_G, vmax=ACCEL_RANGE_G, shading="nearest")
    fig.colorbar(pc, ax=ax, label=f"acceleration available a_x (g), with a_z = 0 (clipped at +-{ACCEL_RANGE_G:g} g)")
    acc = np.where(np.isfinite(ds.accel_x_g.values), ds.accel_x_g.values, np.nan)
    if np.isfinite(acc).sum() > 3:
        cs = ax.contour(V, D, acc, levels=[0.0], colors="k", linewidths=2)
        ax.clabel(cs, fmt={0.0: "steady level flight"}, fontsize=8)
    for reason, (m, c) in MARKERS.items():
        sel = ds.reason.values == reason
        if sel.any():
            ax.scatter(V[sel], D[sel], marker=m, color=c, s=28, label=reason, facecolors="none" if m == "o" else c)
    if flight is not None:
        ax.plot(flight[0], flight[1], "g--", lw=1.5, label="packaged flight")
    ax.set_xlabel("flight speed (kt)")
    ax.set_ylabel("wing tilt (deg; 0 = helicopter mode)")
    ax.set_title(title)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def campbell_figure(ds, path, title="Campbell diagram"):
    """Frequency per rev against rotor speed (rad/s), colour = damping ratio."""
    fig, ax = plt.subplots(figsize=(7, 5))
    om = ds.rotor_speed_rad_s.values
    f = ds.frequency_rad_s.values
    z = ds.damping_ratio.values
    sc = None
    for j in range(f.shape[1]):
        sc = ax.scatter(om, f[:, j], c=z[:, j], cmap="viridis", vmin=0, vmax=0.5, s=14)
    for n in (1, 2, 3):
        ax.plot(om, n * om, "k:", lw=0.8)
        ax.annotate(f"{n}/rev", (om[-1], n * om[-1]), fontsize=7)
    if sc is not None:
        fig.colorbar(sc, ax=ax, label="damping ratio")
    ax.set_xlabel("rotor speed (rad/s)")
    ax.set_ylabel("modal frequency |s| (rad/s)")
    ax.set_title(f"{title}: {ds.attrs.get('frame', '')} frame, {ds.attrs.get('aerodynamics', '')}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
