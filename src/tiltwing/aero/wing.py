"""Wing loads: steady full-circle table look-up (theory.md 4, the paper: NACA 0012, nonlinear table).

Equations
---------
c = c_hat (chord unit vector toward the leading edge), n = n_hat (wing normal; lift is along +n at small
positive alpha), s = c x n (span axis; a moment about +s raises the leading edge toward +n: nose-up).
W = v_air - v_ac, the air velocity relative to the aerodynamic centre (m/s).  The spanwise part is dropped:

    w_c = W . c,  w_n = W . n,  V = sqrt(w_c^2 + w_n^2)
    alpha = atan2(w_n, -w_c)                      (the section convention: U_T = -w_c, U_P = w_n)
    (cl, cd, cm) = table(alpha, M = lowest table Mach row)   [the static table of the Airfoil argument; the
                                                  signature carries no speed of sound; the wing flies below
                                                  M = 0.3, and the packaged table has one row]
    q S = (1/2) rho V^2 area
    drag along W_p = w_c c + w_n n:               D = q S cd W_p / V
    lift perpendicular to W_p in the (c, n) plane: L = q S cl (w_n c - w_c n) / V    (= +n at alpha = 0)
    moment about the aerodynamic centre:          M = q S chord cm s
V = 0 (exactly) gives alpha = 0 and zero loads.

Unsteady wing section (``wing_section_loads``; option wing.dynamic_stall) [ours]
-------------------------------------------------------------------------------
The same section kernel as the blades (section.py: Leishman-Nguyen attached flow, Leishman-Beddoes 1989
separated flow and vortex, dynamic_stall.py, blended to the same full-circle table beyond 22-32 deg), one
section per wing part with its own N_SECTION_STATES states x (the layout's block ``wing_aero``, wing_parts(n_r)
parts: the free part, then the part immersed in each rotor's slipstream), in the (c, n, s) axes above:

    U_T = -w_c,  U_P = w_n                      (so alpha = atan2(U_P, U_T), as above)
    q_pitch = omega_wing . s                    (rad/s, nose-up: the tilt rate; the fuselage does not pitch)
    (F_N, F_C, M) = section_loads(U_T, U_P, q_pitch, chord, rho, a, x)     per unit span (N/m, N m/m)
    F = (area / chord) (F_N n + F_C c),   M = (area / chord) M s          (about the aerodynamic centre, c/4)

The section's M = min(V / a, 0.95) enters through its constants' Mach rows.  Held at a fixed angle the states
settle and the loads tend to the section's steady model (the Kirchhoff fit of the table below 22 deg, the table
itself beyond 32 deg), not exactly to the table of ``wing_loads``: that is why the option is off by default
(the paper's wing is the static table).

Units: SI (m, m^2, m/s, kg/m^3, N, N m, rad).
"""

from __future__ import annotations

import math

import numba

from .section import N_SECTION_STATES, section_loads
from .tables import table_lookup

__all__ = ["wing_loads", "wing_section_loads", "wing_parts", "wing_aero_states"]


def wing_parts(n_rotors: int) -> int:
    """Wing parts with their own section: the free part (index 0), then the part in rotor r's slipstream (1 + r)."""
    return 1 + int(n_rotors)


def wing_aero_states(n_rotors: int) -> int:
    """The wing's declared state count (the layout's block ``wing_aero``): part-major, N_SECTION_STATES each."""
    return wing_parts(n_rotors) * N_SECTION_STATES


@numba.njit(cache=True)
def wing_loads(c_hat, n_hat, W, rho, area, chord, airfoil, F_out, M_out):
    """Writes F_out (3,) [N] and M_out (3,) [N m] (world, about the aerodynamic centre); returns
    (alpha [rad], V [m/s], cl, cd).  airfoil: ``tiltwing.aero.airfoil.Airfoil`` (only its static table is
    used)."""
    tab_alpha = airfoil.alpha
    tab_mach = airfoil.mach
    tab_cl = airfoil.cl
    tab_cd = airfoil.cd
    tab_cm = airfoil.cm
    wc = W[0] * c_hat[0] + W[1] * c_hat[1] + W[2] * c_hat[2]
    wn = W[0] * n_hat[0] + W[1] * n_hat[1] + W[2] * n_hat[2]
    V2 = wc * wc + wn * wn
    if not (V2 > 0.0):
        if V2 == 0.0:
            for k in range(3):
                F_out[k] = 0.0
                M_out[k] = 0.0
            cl, cd, cm = table_lookup(0.0, tab_mach[0], tab_alpha, tab_mach, tab_cl, tab_cd, tab_cm)
            return 0.0, 0.0, cl, cd
    V = math.sqrt(V2)
    alpha = math.atan2(wn, -wc)
    cl, cd, cm = table_lookup(alpha, tab_mach[0], tab_alpha, tab_mach, tab_cl, tab_cd, tab_cm)
    qS = 0.5 * rho * V2 * area
    kd = qS * cd / V
    kl = qS * cl / V
    # span axis s = c x n
    s0 = c_hat[1] * n_hat[2] - c_hat[2] * n_hat[1]
    s1 = c_hat[2] * n_hat[0] - c_hat[0] * n_hat[2]
    s2 = c_hat[0] * n_hat[1] - c_hat[1] * n_hat[0]
    km = qS * chord * cm
    for k in range(3):
        wpk = wc * c_hat[k] + wn * n_hat[k]
        lk = wn * c_hat[k] - wc * n_hat[k]
        F_out[k] = kd * wpk + kl * lk
    M_out[0] = km * s0
    M_out[1] = km * s1
    M_out[2] = km * s2
    return alpha, V, cl, cd


@numba.njit(cache=True, _nrt=False)
def wing_section_loads(c_hat, n_hat, W, pitch_rate, rho, a_sound, area, chord, airfoil, opts, x, xdot, F_out,
                       M_out):
    """The unsteady wing section (module docstring): writes F_out (3,) [N], M_out (3,) [N m] (world, about the
    aerodynamic centre) and xdot (N_SECTION_STATES,) [1/s] from the states x; returns (alpha [rad], V [m/s],
    C_N, C_C, C_M).  pitch_rate: rad/s about s, nose-up."""
    wc = W[0] * c_hat[0] + W[1] * c_hat[1] + W[2] * c_hat[2]
    wn = W[0] * n_hat[0] + W[1] * n_hat[1] + W[2] * n_hat[2]
    FN, FC, MM, alpha, V, CN, CC, CM = section_loads(-wc, wn, pitch_rate, chord, rho, a_sound, airfoil, opts, x,
                                                     xdot)
    span = area / chord
    s0 = c_hat[1] * n_hat[2] - c_hat[2] * n_hat[1]
    s1 = c_hat[2] * n_hat[0] - c_hat[0] * n_hat[2]
    s2 = c_hat[0] * n_hat[1] - c_hat[1] * n_hat[0]
    for k in range(3):
        F_out[k] = span * (FN * n_hat[k] + FC * c_hat[k])
    M_out[0] = span * MM * s0
    M_out[1] = span * MM * s1
    M_out[2] = span * MM * s2
    return alpha, V, CN, CC, CM
