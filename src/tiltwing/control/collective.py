"""Collective pitch law (docs/theory.md section 6.1; our reconstruction on Peters, Chouchane
& Fulton 1990).

The paper (AIAA 92-0487) uses "a modified version of the collective pitch portion of the Peters, Chouchane,
Fulton approach" with inputs C_T, C_T*, mu, Omega, a time constant tau and a gain K, and the collective
ACCELERATION as output (enforced through the pitch driving constraints).  Its equation was lost; this is the
law of docs/theory.md section 6.1 with exactly those inputs:

    theta0_ddot = ( K Omega (C_T* - C_T) / J(mu) - theta0_dot ) / tau
    J(mu) = dC_T/dtheta0 = (sigma a / 2)(1/3 + mu^2/2)      (blade-element theory, uniform inflow)
    C_T = T / (rho pi R^2 (Omega R)^2)

Units: theta0 in rad, rates rad/s, rad/s^2; Omega rad/s; tau s; K, C_T, mu, sigma dimensionless;
a_lift = lift-curve slope per rad.

Closed loop (derived in docs/control.md): with a quasi-static plant C_T = J_eff theta0,
    tau theta0_ddot + theta0_dot + K Omega (J_eff/J) theta0 = K Omega C_T*/J,
    omega_c = sqrt(K Omega g_J / tau),  zeta_c = 1 / (2 sqrt(K Omega g_J tau)),  g_J = J_eff / J.
The values flown (tau, K) are the scenario's controller section; docs/control.md gives the resulting loop.

Limits (soft stop + anti-windup) [ours]
--------------------------------------
The rate toward a limit is kept below the distance to it over TAU_STOP:
    s_hi = (theta_max - theta0)/TAU_STOP - theta0_dot >= 0,   s_lo = (theta0 - theta_min)/TAU_STOP + theta0_dot >= 0.
The law's acceleration is clipped to [a_lo, a_hi],
    a_hi =  s_hi / TAU_BRAKE - theta0_dot / TAU_STOP,     a_lo = -s_lo / TAU_BRAKE - theta0_dot / TAU_STOP,
(a_hi - a_lo = (theta_max - theta_min)/(TAU_STOP TAU_BRAKE) > 0, always consistent).  With the clip,
d s_hi/dt >= -s_hi/TAU_BRAKE, so s_hi >= 0 is invariant: theta0 approaches a limit no faster than
exp(-t/TAU_STOP) and never reaches or crosses it; on the limit branch the motion is the overdamped
(d/dt + 1/TAU_BRAKE)(d/dt + 1/TAU_STOP) theta0 = 0, i.e. the rate goes to zero at the limit without
overshoot.  Started outside (s < 0) the clip drives it back at rate 1/TAU_BRAKE.  Anti-windup: the law has no
hidden integrator (theta0 itself integrates the error); the clip removes any push into the limit, so the
collective leaves the limit as soon as the law's acceleration reverses.  Flag: +1 when a_hi clips (upper
limit active), -1 when a_lo clips, 0 otherwise.  The glue should warn when the flag stays nonzero (thrust is
not monotonic in theta0 past blade stall; beyond the peak the law pushes the wrong way).
"""

from __future__ import annotations

import math
from collections import namedtuple

import numba

TAU_STOP = 0.10
"""Soft-stop approach time constant (s): the rate toward a limit is at most (distance to it)/TAU_STOP."""
TAU_BRAKE = 0.025
"""Soft-stop braking time constant (s): how fast the rate bound is restored."""
OMEGA_CT_MIN = 1.0
"""Below this rotor speed (rad/s, tip speed 5 m/s for R = 5 m) thrust_coefficient returns 0."""

CollectiveLaw = namedtuple("CollectiveLaw", ["sigma", "a_lift", "K", "tau", "theta_min", "theta_max"])
"""Parameters of ``collective_accel``: solidity sigma, lift-curve slope a_lift (1/rad), gain K, time constant
tau (s), collective limits theta_min, theta_max (rad)."""


@numba.njit(cache=True)
def collective_thrust_slope(mu, sigma, a_lift):
    """J(mu) = dC_T/dtheta0 = (sigma a / 2)(1/3 + mu^2/2) (per rad)."""
    return 0.5 * sigma * a_lift * (1.0 / 3.0 + 0.5 * mu * mu)


@numba.njit(cache=True)
def thrust_coefficient(T, rho, R, Omega):
    """C_T = T / (rho pi R^2 (Omega R)^2); 0 when Omega < OMEGA_CT_MIN (controller off, C_T undefined)."""
    if not (Omega >= OMEGA_CT_MIN):
        return 0.0
    V_tip = Omega * R
    return T / (rho * math.pi * R * R * V_tip * V_tip)


@numba.njit(cache=True)
def advance_ratio(V_ip, Omega, R):
    """mu = V_ip / (Omega R); 0 when Omega < OMEGA_CT_MIN."""
    if not (Omega >= OMEGA_CT_MIN):
        return 0.0
    return V_ip / (Omega * R)


@numba.njit(cache=True)
def collective_accel(theta0, theta0_dot, C_T, C_T_cmd, mu, Omega, law):
    """theta0_ddot (rad/s^2) of the collective law with soft stops (law: CollectiveLaw).  Returns
    (theta0_ddot, flag), flag = +1 upper limit active, -1 lower limit active, 0 free."""
    J = collective_thrust_slope(mu, law.sigma, law.a_lift)
    a = (law.K * Omega * (C_T_cmd - C_T) / J - theta0_dot) / law.tau
    s_hi = (law.theta_max - theta0) / TAU_STOP - theta0_dot
    s_lo = (theta0 - law.theta_min) / TAU_STOP + theta0_dot
    a_hi = s_hi / TAU_BRAKE - theta0_dot / TAU_STOP
    a_lo = -s_lo / TAU_BRAKE - theta0_dot / TAU_STOP
    if a > a_hi:
        return a_hi, 1
    if a < a_lo:
        return a_lo, -1
    return a, 0
