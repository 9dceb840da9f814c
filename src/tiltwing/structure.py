"""Structural forces a real rotor and airframe have, which the paper leaves out (docs/theory.md section 7) [ours].

All are compiled kernels returning generalized forces on one joint coordinate (N m for hinges, N for the
gear), to be added to Lhat's row of that coordinate.

Lag damper at each lag hinge (linear, with an optional spring):
    Q_zeta = - c_zeta zeta_dot - k_zeta zeta                                          (N m)
Droop and up stops at each flap hinge: one-sided spring-damper, active only in contact, never pulling:
    below beta_droop:  Q_beta = max(0, -k_s (beta - beta_droop) - c_s beta_dot)
    above beta_up:     Q_beta = min(0, -k_s (beta - beta_up)    - c_s beta_dot)       (N m)
Landing gear under the fuselage: z is the height of the fuselage centre of mass above its height with the
gear just touching, so the gear deflection is p = -z > 0 in contact:
    Q_z = max(0, k_z p - c_z z_dot)                                                   (N)
    Q_x = - s (k_x (x - x_0) + c_x x_dot),   s = min(1, p / p_ref)                     (N, brakes)
The brake spring is anchored at the start position x_0 (the aircraft starts at rest and does not land again
in the flight); s fades the brake out over the last p_ref of gear extension so that the force is
continuous at lift-off.
"""

from __future__ import annotations

from numba import njit


@njit(cache=True)
def lag_damper_moment(zeta, zeta_dot, c_zeta, k_zeta):
    return -c_zeta * zeta_dot - k_zeta * zeta


@njit(cache=True)
def flap_stop_moment(beta, beta_dot, beta_droop, beta_up, k_stop, c_stop):
    if beta < beta_droop:
        m = -k_stop * (beta - beta_droop) - c_stop * beta_dot
        return m if m > 0.0 else 0.0
    if beta > beta_up:
        m = -k_stop * (beta - beta_up) - c_stop * beta_dot
        return m if m < 0.0 else 0.0
    return 0.0


@njit(cache=True)
def gear_forces(x, z, x_dot, z_dot, x0, k_z, c_z, k_x, c_x, p_ref):
    """(Q_x, Q_z) of the landing gear (N)."""
    p = -z
    if p <= 0.0:
        return 0.0, 0.0
    fz = k_z * p - c_z * z_dot
    if fz < 0.0:
        fz = 0.0
    s = p / p_ref if p < p_ref else 1.0
    fx = -s * (k_x * (x - x0) + c_x * x_dot)
    return fx, fz
