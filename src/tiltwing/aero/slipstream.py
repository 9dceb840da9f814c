"""The rotor's slipstream at the wing: momentum theory of the actuator disk (docs/aerodynamics.md, "The wing in
the slipstream"; docs/theory.md section 4.1).

Equations (Glauert 1935, Durand's Aerodynamic Theory IV, div. L; McCormick 1999, Aerodynamics of V/STOL
Flight, ch. 4; Leishman 2006, Principles of Helicopter Aerodynamics, 2.3 and 3.3)
-----------------------------------------------------------------------------------------------------------
The disk (radius R) has the uniform induced velocity v0 along -n (m/s) and the axial flow V_ax along its
shaft (the hub velocity relative to the air along n, m/s; the flow through the disk is V_ax + v0). On the wake
axis, a distance z behind the disk, the induced velocity of the uniformly loaded disk (a semi-infinite vortex
cylinder) and the slipstream radius from continuity are

    v_s(z) = v0 (1 + z / sqrt(z^2 + R^2))              v0 at the disk, 2 v0 far behind it
    R_s(z) = R sqrt( (V_ax + v0) / (V_ax + v_s(z)) )   R at the disk, R / sqrt(2) far behind it in hover

The wing's span [-b/2, b/2] and the slipstream [y_r - R_s, y_r + R_s] (rotor at the spanwise station y_r)
overlap over the immersed span; the immersed fraction of the wing is

    f = max(0, min(b/2, y_r + R_s) - max(-b/2, y_r - R_s)) / b

The immersed part sees the flight's relative wind plus -v_s n; the rest sees the flight's wind alone. No
slipstream (v_s = 0, f = 0) unless the flow goes through the disk toward the wing (V_ax + v0 > 0, v0 > 0) and
the wing lies behind the disk (z > 0).  Swirl and the slipstream's own deflection by the wing are not modelled.

Units: SI (m, m/s).
"""

from __future__ import annotations

import math

import numba

__all__ = ["slipstream_velocity", "immersed_fraction"]


@numba.njit(cache=True)
def slipstream_velocity(v0, V_ax, z, R):
    """(v_s, R_s): the slipstream's induced velocity (m/s) and radius (m) a distance z (m) behind the disk."""
    a = V_ax + v0
    if not (v0 > 0.0 and a > 0.0 and z > 0.0):
        return 0.0, R
    v_s = v0 * (1.0 + z / math.sqrt(z * z + R * R))
    return v_s, R * math.sqrt(a / (V_ax + v_s))


@numba.njit(cache=True)
def immersed_fraction(R_s, y_rotor, span):
    """Fraction (0..1) of the wing span in a slipstream of radius R_s (m) centred at the station y_rotor (m)."""
    half = 0.5 * span
    overlap = min(half, y_rotor + R_s) - max(-half, y_rotor - R_s)
    return max(0.0, overlap) / span
