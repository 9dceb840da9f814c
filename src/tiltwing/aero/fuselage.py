"""Fuselage drag: bluff body with one flat-plate area per axis (theory.md 4; the paper: D = 1/2 rho |V| V f).

Equations
---------
W = v_air - v_fuselage (m/s, world), |W| its magnitude (all three components):

    F_x = 1/2 rho |W| W_x f_x,   F_y = 0,   F_z = 1/2 rho |W| W_z f_z

f_x, f_z: equivalent flat-plate areas (m^2) for flow along X and along Z.  The force is along the relative
air, so it opposes the fuselage's motion through still air.  W = 0 gives zero.

Units: SI (m/s, kg/m^3, m^2, N).
"""

from __future__ import annotations

import math

import numba

__all__ = ["fuselage_drag"]


@numba.njit(cache=True)
def fuselage_drag(W, rho, f_x, f_z, F_out):
    """Writes F_out (3,) [N], world."""
    Wm = math.sqrt(W[0] * W[0] + W[1] * W[1] + W[2] * W[2])
    k = 0.5 * rho * Wm
    F_out[0] = k * W[0] * f_x
    F_out[1] = 0.0
    F_out[2] = k * W[2] * f_z
