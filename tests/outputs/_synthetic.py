"""Synthetic runs for the output tests (tests/outputs): results datasets built by results.build_dataset from
empty records and then given known signals (no flight), so that each test knows what a figure, a file or a
frame must show."""

import numpy as np

from tiltwing.config import dump_toml, load_aircraft, load_scenario
from tiltwing.results import Records, build_dataset

OMEGA = 40.0  # rad/s, the packaged rotor speed
PHASE_STARTS = (0.0, 1.0, 2.0, 3.0)  # s: ground, climb, hover, conversion


def synthetic(layout, dt=0.005, t_end=4.0, complete=True, power_peak_W=2.3e6, scenario=None):
    """A 4 s 'run': phases starting at PHASE_STARTS, rotor at OMEGA, flap 2 + 3 cos(psi_k) deg, a path
    x = 50 t^2 m, altitude 5 t m; the thrust command at its limit over 1.5-1.8 s; a wing angle of attack that
    wraps through +-180 deg at 10 m/s (2.2-2.4 s) and is 180 deg in still air (t < 1 s); section angles of
    attack from -40 to +18 deg."""
    ac, sc = load_aircraft(), scenario or load_scenario()
    t = np.arange(0.0, t_end + dt / 2, dt)
    n, nb = len(t), layout.n_blades
    rec = Records(t=t, y=np.zeros((n, layout.n_y)), diag=np.zeros((n, layout.n_diag)),
                  sec=np.zeros((n, nb, layout.n_points, 8)), layout=layout)
    attrs = dict(complete=int(complete), reason="completed" if complete else "numerical failure: test",
                 weight_N=ac.weight_N, cruise_speed_kt=sc.cruise.speed_kt, total_mass_kg=ac.total_mass_kg,
                 aircraft_toml=dump_toml(ac), scenario_toml=dump_toml(sc))
    ds = build_dataset(rec, attrs=attrs)
    psi = OMEGA * t
    ds["phase"].values[:] = np.searchsorted(PHASE_STARTS, t, side="right") - 1
    ds["rotor_speed"].values[:] = OMEGA
    ds["azimuth"].values[:] = psi
    ds["flap"].values[:] = 2.0 + 3.0 * np.cos(psi[:, None] + 2 * np.pi * np.arange(nb) / nb)
    ds["x"].values[:] = 50.0 * t**2
    ds["altitude"].values[:] = 5.0 * t
    ds["altitude_ft"].values[:] = 5.0 * t / 0.3048
    ds["thrust"].values[:] = ac.weight_N
    ds["thrust_command"].values[:] = np.where((t >= 1.5) & (t <= 1.8), 70560.0, ac.weight_N * 1.1)
    ds["rotor_power"].values[:] = power_peak_W * np.sin(np.pi * t / t_end) ** 2
    alpha = np.where(t < 2.0, 10.0 + 5.0 * t, 0.0)
    wrap = (t >= 2.2) & (t < 2.4)
    alpha[wrap] = 170.0 + (t[wrap] - 2.2) * 100.0  # 170 -> 190 deg: stored wrapped, 170 .. 180, -180 .. -170
    alpha = (alpha + 180.0) % 360.0 - 180.0
    alpha[t < 1.0] = 180.0
    ds["wing_alpha"].values[:] = alpha
    ds["wing_airspeed"].values[:] = np.where(t < 1.0, 0.5, 10.0)
    ds["section_alpha"].values[:] = np.linspace(-40.0, 18.0, layout.n_points)[None, None, :]
    return ds
