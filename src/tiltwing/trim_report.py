"""The trim report as an xarray Dataset with units, and the time-marched check that a trim holds (glue).

Every quantity is a mean over one revolution of the periodic state (trim.py) unless named otherwise:
collective theta_0 (pitch at 0.75 R), rotor thrust T along the shaft, shaft torque Q = lambda_psi and power
P = Q Omega, C_T / sigma = T / (rho A (Omega R)^2 sigma), flapping beta = beta_0 + beta_1c cos psi +
beta_1s sin psi (blade 0), mean lag, uniform inflow v0, wing angle of attack and its share of the vertical
force <F_z,wing> / W, tilt-actuator torque lambda_delta and pitch-link moment lambda_theta (mean and
half peak-to-peak), the accelerations left (a_x: available; a_z: the residual), the periodicity residual.
Units: SI variables, with deg and kt copies labelled in their names.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from . import periodic
from .layout import OUT, PITCH_LINK_OUT
from .trim import DEG, FT, KT, Trim, flap_harmonics


def trim_values(t: Trim, aircraft) -> dict:
    """{name: (value, unit, description)} of a trim."""
    d, a = t.mean.diag, t.rig.layout.addr
    X = t.mean.states
    b0, b1c, b1s = flap_harmonics(t)
    sigma, R = aircraft.solidity, aircraft.rotor.radius_m
    rho, A = aircraft.air.density_kg_m3, aircraft.disk_area_m2
    vt = t.condition.omega * R
    link = t.mean.diag_rev[:, PITCH_LINK_OUT]
    c = t.condition
    return {
        "speed_kt": (c.speed / KT, "kt", "flight speed"),
        "climb_rate_ft_s": (c.climb / FT, "ft/s", "climb rate"),
        "tilt_deg": (t.tilt / DEG, "deg", "wing tilt (0: helicopter mode)"),
        "rotor_speed_rad_s": (c.omega, "rad/s", "rotor speed Omega"),
        "collective_deg": (t.collective / DEG, "deg", "collective pitch at 0.75 R"),
        "thrust_N": (d[OUT.thrust], "N", "rotor thrust along the shaft"),
        "CT_over_sigma": (d[OUT.thrust] / (rho * A * vt * vt * sigma), "1", "blade loading C_T / sigma"),
        "shaft_torque_N_m": (d[OUT.shaft_torque], "N m", "shaft torque lambda_psi"),
        "shaft_power_W": (d[OUT.rotor_power], "W", "shaft power lambda_psi Omega"),
        "coning_deg": (b0 / DEG, "deg", "flap beta_0 (blade 0)"),
        "flap_1c_deg": (b1c / DEG, "deg", "flap beta_1c, cos psi (blade 0)"),
        "flap_1s_deg": (b1s / DEG, "deg", "flap beta_1s, sin psi (blade 0)"),
        "lag_deg": (float(X[:, a.q + a.lag[0]].mean()) / DEG, "deg", "mean lag zeta (blade 0, > 0 back)"),
        "inflow_m_s": (d[OUT.v0], "m/s", "uniform induced velocity v0 along -n"),
        "advance_ratio": (d[OUT.mu], "1", "advance ratio mu = V_ip / (Omega R)"),
        "wing_alpha_deg": (d[OUT.wing_alpha] / DEG, "deg", "wing angle of attack"),
        "wing_lift_share": (d[OUT.wing_Fz] / aircraft.weight_N, "1", "wing vertical force / weight"),
        "tilt_torque_N_m": (d[OUT.tilt_torque], "N m", "tilt actuator torque lambda_delta"),
        "pitch_link_moment_N_m": (float(link.mean()), "N m", "pitch-link moment lambda_theta, blade 0, mean"),
        "pitch_link_moment_amplitude_N_m": (float(np.ptp(link) / 2), "N m", "its half peak-to-peak"),
        "accel_x_m_s2": (t.mean.accel_x, "m/s^2", "horizontal acceleration available (0: steady level flight)"),
        "accel_z_m_s2": (t.mean.accel_z, "m/s^2", "vertical force residual / M"),
        "periodicity": (t.mean.periodicity, "rad, m/s", "max |y(T) - y(0)| of flap, lag, inflow over a rev"),
        "iterations": (t.iterations, "1", "trim iterations"),
    }


def trim_dataset(t: Trim, aircraft) -> xr.Dataset:
    """The trim report: one scalar variable per quantity, with its units and description."""
    ds = xr.Dataset({k: xr.DataArray(v, attrs={"units": u, "long_name": s})
                     for k, (v, u, s) in trim_values(t, aircraft).items()})
    ds.attrs.update(title="tiltwing trim", converged=1)
    return ds


def hold(t: Trim, aircraft, seconds: float = 5.0) -> dict:
    """Start the free aircraft (nothing clamped, controller off: inputs u = 0) from the trim's periodic state
    and march it ``seconds``: the altitude rate (ft/s) and the speed change (kt) at the end, means over the last
    revolution, and the altitude change (ft)."""
    free = periodic.make_rig(aircraft, t.condition.omega, clamp=())
    y = t.state.copy()
    a = free.layout.addr
    z0, u0 = y[a.q + a.z], y[a.qdot + a.x]
    n_rev = max(1, int(round(seconds * t.condition.omega / (2 * math.pi))))
    states, _ = periodic.march(free, y, n_rev, record=True)
    zdot = float(states[:, a.qdot + a.z].mean())
    xdot = float(states[:, a.qdot + a.x].mean())
    return dict(seconds=n_rev * 2 * math.pi / t.condition.omega, altitude_rate_ft_s=zdot / FT,
                speed_change_kt=(xdot - u0) / KT, altitude_change_ft=(y[a.q + a.z] - z0) / FT)
