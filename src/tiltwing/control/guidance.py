"""Commanded rotor thrust T* per flight phase (docs/theory.md section 6.2; AIAA 92-0487 eq. 14 and text).

All forces in N, masses in kg, lengths in m, angles in rad.  F_aero_x, F_aero_z are the measured aerodynamic
forces of wing + fuselage along inertial X (forward) and Z (up), as the glue computes them (drag in a climb
gives F_aero_z < 0).  delta is the wing tilt (shaft n = (sin delta, 0, cos delta)).

Laws
----
Vertical flight, climb and hover (paper eq. 14, with the paper's drag F_D replaced by -F_aero,Z; in a pure
climb F_aero,Z = -F_D so it is the same law):

    T* cos(delta) = M ( g + yc_ddot + K_v (yc_dot - y_dot) + K_p (yc - y) ) - F_aero,Z

Altitude hold, first 75 deg of tilt (the same law with yc_dot = yc_ddot = 0):

    T* cos(delta) = M ( g + K_v (0 - y_dot) + K_p (yc - y) ) - F_aero,Z

Speed hold, last 10 deg of tilt and cruise (U_c, U_c_dot from the command filter, u the forward speed):

    T* sin(delta) = M ( U_c_dot + K_u (U_c - u) ) - F_aero,X

Thrust direction (thrust vectoring, the tilt holding the speed while the thrust holds altitude, from a
back-conversion on; flight_control.tilt_demand): the force both laws ask for, and its angle from the vertical,

    F_x* = M ( U_c_dot + K_u (U_c - u) ) - F_aero,X
    F_z* = M ( g + yc_ddot + K_v (yc_dot - y_dot) + K_p (yc - y) ) - F_aero,Z
    delta* = atan2(F_x*, F_z*)      (with T* cos(delta) = F_z*, T* sin(delta*) = F_x*)

Blend (C2 in delta): w = S((delta - delta_a)/(delta_b - delta_a)), quintic S, and
    T*_raw = (1 - w) T*_alt + w T*_speed,    T* = soft_clip(T*_raw, T_min, T_max, T_band).

Guards
------
* Divisions by cos(delta) and sin(delta) use max(c, DIVISOR_MIN), DIVISOR_MIN = 0.05 (delta > 87.1 deg for
  the altitude law, delta < 2.9 deg for the speed law).  The blend gives a law exactly zero weight outside
  its range, so with 2.9 deg <= delta_a < delta_b <= 87.1 deg the guard never changes T*; it only keeps the
  unused branch finite (e.g. the speed law in hover, sin(0) = 0).  A negative divisor (delta outside
  [0, 90] deg) is floored too: the laws are not meant for it.
* soft_clip is the identity on [T_min + T_band, T_max - T_band] (so a trimmed hover gives exactly M g) and
  a C2 transition (integral of a quintic step in the slope) to the limits, reached at T_min - T_band and
  T_max + T_band; the output never leaves [T_min, T_max].

Gains: altitude_gains(omega_n, zeta) -> (K_p = omega_n^2, K_v = 2 zeta omega_n), the error dynamics
e_ddot + K_v e_dot + K_p e = 0 for a rigid point mass with perfect thrust.  The values flown are the
scenario's (controller section of the configuration); their reasons are in docs/control.md.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numba

from .schedules import _quintic, _quintic_integral

DIVISOR_MIN = 0.05
"""Floor on cos(delta) and sin(delta) in the thrust laws."""

ThrustLaw = namedtuple("ThrustLaw", ["M_total", "g", "K_p", "K_v", "K_u", "delta_a", "delta_b", "T_min", "T_max",
                                     "T_band"])
"""Parameters of ``thrust_command``: mass M_total (kg), gravity g (m/s^2), altitude gains K_p (1/s^2), K_v (1/s),
speed gain K_u (1/s), the blend from the altitude law to the speed law over delta_a..delta_b (rad), and the
limits T_min, T_max with the soft band T_band (N)."""


@numba.njit(cache=True)
def altitude_gains(omega_n, zeta):
    """(K_p, K_v) = (omega_n^2, 2 zeta omega_n) for the altitude error dynamics (1/s^2, 1/s)."""
    return omega_n * omega_n, 2.0 * zeta * omega_n


@numba.njit(cache=True)
def _guard(c):
    return c if c > DIVISOR_MIN else DIVISOR_MIN


@numba.njit(cache=True)
def thrust_vertical(M_total, g, yc, yc_dot, yc_ddot, y, y_dot, K_p, K_v, F_aero_z, cos_delta):
    """T* (N) from paper eq. 14: T* cos(delta) = M (g + yc_ddot + K_v (yc_dot - y_dot) + K_p (yc - y)) - F_aero_z."""
    Fz = M_total * (g + yc_ddot + K_v * (yc_dot - y_dot) + K_p * (yc - y)) - F_aero_z
    return Fz / _guard(cos_delta)


@numba.njit(cache=True)
def thrust_altitude_hold(M_total, g, yc, y, y_dot, K_p, K_v, F_aero_z, cos_delta):
    """T* (N): T* cos(delta) = M (g + K_v (0 - y_dot) + K_p (yc - y)) - F_aero_z."""
    return thrust_vertical(M_total, g, yc, 0.0, 0.0, y, y_dot, K_p, K_v, F_aero_z, cos_delta)


@numba.njit(cache=True)
def thrust_speed_hold(M_total, U_c, U_c_dot, u, K_u, F_aero_x, sin_delta):
    """T* (N): T* sin(delta) = M (U_c_dot + K_u (U_c - u)) - F_aero_x."""
    Fx = M_total * (U_c_dot + K_u * (U_c - u)) - F_aero_x
    return Fx / _guard(sin_delta)


@numba.njit(cache=True)
def thrust_direction(law, yc, yc_dot, yc_ddot, y, y_dot, U_c, U_c_dot, u, F_aero_x, F_aero_z):
    """delta* (rad) = atan2(F_x*, F_z*): the shaft tilt whose thrust holds both the altitude and the speed."""
    Fz = law.M_total * (law.g + yc_ddot + law.K_v * (yc_dot - y_dot) + law.K_p * (yc - y)) - F_aero_z
    Fx = law.M_total * (U_c_dot + law.K_u * (U_c - u)) - F_aero_x
    return math.atan2(Fx, Fz)


@numba.njit(cache=True)
def blend_weight(delta, delta_a, delta_b):
    """Weight of the speed law: 0 for delta <= delta_a, 1 for delta >= delta_b, quintic (C2) between."""
    d = delta_b - delta_a
    if d <= 0.0:
        return 1.0 if delta >= delta_a else 0.0
    return _quintic((delta - delta_a) / d)[0]


@numba.njit(cache=True)
def _soft_upper(x, L, b):
    """min(x, L) made C2: identity below L - b, L above L + b, x - 2b P((x - L + b)/(2b)) between."""
    if b <= 0.0:
        return x if x < L else L
    if x <= L - b:
        return x
    if x >= L + b:
        return L
    return x - 2.0 * b * _quintic_integral((x - L + b) / (2.0 * b))


@numba.njit(cache=True)
def soft_clip(x, lo, hi, band):
    """C2 limiter to [lo, hi]: exact identity on [lo + band, hi - band] (band shrunk to (hi - lo)/4 if needed)."""
    b = band
    if b > 0.25 * (hi - lo):
        b = 0.25 * (hi - lo)
    x = _soft_upper(x, hi, b)
    return -_soft_upper(-x, -lo, b)


@numba.njit(cache=True)
def thrust_command(law, delta, yc, yc_dot, yc_ddot, y, y_dot, U_c, U_c_dot, u, F_aero_x, F_aero_z):
    """Blended, limited thrust command (law: ThrustLaw).  Returns (T_star, T_raw, w): limited T* (N),
    unlimited blend (N), speed-law weight w in [0, 1].  Use yc_dot = yc_ddot = 0 after the climb (altitude
    hold)."""
    w = blend_weight(delta, law.delta_a, law.delta_b)
    T_raw = 0.0
    if w < 1.0:
        T_raw += (1.0 - w) * thrust_vertical(law.M_total, law.g, yc, yc_dot, yc_ddot, y, y_dot, law.K_p, law.K_v,
                                             F_aero_z, math.cos(delta))
    if w > 0.0:
        T_raw += w * thrust_speed_hold(law.M_total, U_c, U_c_dot, u, law.K_u, F_aero_x, math.sin(delta))
    return soft_clip(T_raw, law.T_min, law.T_max, law.T_band), T_raw, w
