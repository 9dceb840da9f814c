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

Units: SI (m, m^2, m/s, kg/m^3, N, N m, rad).
"""

from __future__ import annotations

import math

import numba

from .tables import table_lookup

__all__ = ["wing_loads"]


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
