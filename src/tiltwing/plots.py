"""Figures of a run: the paper's Figures 4 (flight path), 5 (required thrust) and 6 (flap of one blade), and a
dashboard of the rest. Axis labels carry units; feet, knots and degrees as the field reads them."""

from __future__ import annotations

from pathlib import Path

import numpy as np

FT = 0.3048


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _weight_N(ds) -> float:
    """The aircraft's weight (N) from the results' attributes (older files: mass times standard gravity)."""
    if "weight_N" in ds.attrs:
        return float(ds.attrs["weight_N"])
    from .config import G0

    return float(ds.attrs.get("total_mass_kg", 0.0)) * G0


def _events(ds):
    """Times where the wing carries half the weight, and where 99 % of the cruise speed is first reached."""
    weight = _weight_N(ds)
    t = ds.time.values
    wing_z = ds.wing_force_z.values
    i_wing = np.argmax(wing_z > 0.5 * weight) if np.any(wing_z > 0.5 * weight) else None
    target = float(ds.attrs.get("cruise_speed_kt", 200.0))
    spd = ds.speed_kt.values
    i_cruise = np.argmax(spd >= 0.99 * target) if np.any(spd >= 0.99 * target) else None
    return i_wing, i_cruise, t


def figure_flight_path(ds, path: Path):
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 4.5))
    x_ft = ds.x.values / FT
    ax.plot(x_ft, ds.altitude_ft.values, "k-", lw=1.5, label="flight path")
    i_wing, i_cruise, t = _events(ds)
    if i_wing is not None:
        ax.plot(x_ft[i_wing], ds.altitude_ft.values[i_wing], "o", color="tab:blue",
                label=f"wing carries half the weight (t = {t[i_wing]:.1f} s)")
    if i_cruise is not None:
        ax.plot(x_ft[i_cruise], ds.altitude_ft.values[i_cruise], "s", color="tab:red",
                label=f"cruise speed reached (t = {t[i_cruise]:.1f} s)")
    ax.set_xlabel("horizontal distance x (ft)")
    ax.set_ylabel("altitude (ft)")
    ax.set_title("Flight path (cf. AIAA 92-0487 Figure 4)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def figure_thrust(ds, path: Path):
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 4.5))
    t = ds.time.values
    ax.plot(t, ds.thrust.values / 1e3, "k-", lw=0.8, label="rotor thrust T")
    ax.plot(t, ds.thrust_command.values / 1e3, "r--", lw=1.2, label="commanded thrust T*")
    weight = _weight_N(ds)
    ax.axhline(weight / 1e3, color="gray", lw=0.8, ls=":", label="weight")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("thrust (kN)")
    ax.set_title("Required thrust (cf. AIAA 92-0487 Figure 5)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def figure_flap(ds, path: Path, blade: int = 0):
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(ds.time.values, ds.flap.values[:, blade], "k-", lw=0.6)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"flap angle of blade {blade} (deg)")
    ax.set_title("Flap response (cf. AIAA 92-0487 Figure 6)")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def figure_dashboard(ds, path: Path):
    plt = _plt()
    fig, axs = plt.subplots(4, 2, figsize=(12, 12), sharex=True)
    t = ds.time.values
    panels = [
        (axs[0, 0], [("altitude_ft", "altitude"), ("altitude_command_ft", "command")], "altitude (ft)"),
        (axs[0, 1], [("speed_kt", "speed")], "forward speed (kt)"),
        (axs[1, 0], [("tilt", "tilt")], "wing tilt (deg)"),
        (axs[1, 1], [("rotor_speed", "Omega")], "rotor speed (rad/s)"),
        (axs[2, 0], [("collective", "theta_0")], "collective (deg)"),
        (axs[2, 1], [("rotor_power", "shaft power")], "power (W)"),
        (axs[3, 0], [("wing_alpha", "wing alpha")], "wing angle of attack (deg)"),
        (axs[3, 1], [("induced_velocity", "v0")], "induced velocity (m/s)"),
    ]
    for ax, series, ylabel in panels:
        for name, label in series:
            v = ds[name].values.astype(float)
            if name == "wing_alpha" and "wing_airspeed" in ds:
                v = np.where(ds.wing_airspeed.values > 1.0, v, np.nan)  # undefined in still air
            ax.plot(t, v, lw=0.8, label=label)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        if len(series) > 1:
            ax.legend()
    for ax in axs[-1]:
        ax.set_xlabel("time (s)")
    fig.suptitle("tiltwing: flight dashboard")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def figure_disk_alpha(ds, path: Path, times=(11.0, 20.0, None)):
    """Section angle of attack over the rotor disk, one revolution of every blade around each chosen time
    (None: the last revolution of the run), seen from above the shaft, azimuth 0 aft."""
    plt = _plt()
    t = ds.time.values
    omega = ds.rotor_speed.values
    times = [x for x in times if x is None or t[0] <= x <= t[-1]]
    fig, axs = plt.subplots(1, len(times), subplot_kw=dict(projection="polar"), figsize=(5.5 * len(times), 5.0))
    axs = np.atleast_1d(axs)
    r = ds.section.values
    nb = ds.sizes["blade"]
    mesh = None
    for ax, tc in zip(axs, times):
        tc = t[-1] if tc is None else tc
        w = float(np.interp(tc, t, omega))
        if w < 1.0:
            ax.set_title(f"t = {tc:.1f} s: rotor stopped")
            continue
        m = (t >= tc - 2 * np.pi / w) & (t <= tc)
        psi = ds.azimuth.values[m]
        a = ds.section_alpha.values[m]  # (time, blade, section)
        az = np.concatenate([(psi + 2 * np.pi * k / nb) % (2 * np.pi) for k in range(nb)])
        al = np.concatenate([a[:, k, :] for k in range(nb)])
        order = np.argsort(az)
        az, al = az[order], al[order]
        az = np.concatenate([az, az[:1] + 2 * np.pi])  # close the disk at psi = 0
        al = np.concatenate([al, al[:1]])
        mesh = ax.pcolormesh(az, r, al.T, shading="nearest", cmap="RdBu_r", vmin=-20, vmax=20)
        ax.tick_params(labelsize=8)
        ax.set_theta_zero_location("S")  # azimuth 0 points aft (down the page)
        ax.set_rlim(0, r[-1] * 1.02)
        ax.set_title(f"t = {tc:.1f} s, {float(np.interp(tc, t, ds.speed_kt.values)):.0f} kt, "
                     f"tilt {float(np.interp(tc, t, ds.tilt.values)):.0f} deg", fontsize=10)
    if mesh is not None:
        fig.colorbar(mesh, ax=list(axs), label="section angle of attack (deg)", shrink=0.8)
    fig.suptitle("Angle of attack over the disk (one revolution; rotation counter-clockwise seen from above)")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_figures(ds, out_dir: Path) -> list[Path]:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    made = []
    for name, fn in [("fig4_flight_path.png", figure_flight_path), ("fig5_thrust.png", figure_thrust),
                     ("fig6_flap.png", figure_flap), ("dashboard.png", figure_dashboard),
                     ("disk_alpha.png", figure_disk_alpha)]:
        fn(ds, out_dir / name)
        made.append(out_dir / name)
    return made
