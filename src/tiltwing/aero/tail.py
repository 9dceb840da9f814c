"""Horizontal tail with an elevator, the wing's downwash at the tail, and the tail rotor's thrust law.

Tail surface (linear lift up to a stall limit, thin-airfoil theory with the elevator as a flap; McCormick,
"Aerodynamics, Aeronautics and Flight Mechanics", 2nd ed. 1995, ch. 3 and 8; Etkin & Reid, "Dynamics of
Flight", 3rd ed. 1996, sec. 2.3):

    alpha_t = atan2(W . z_f, -W . x_f) + i_t            the local flow W (air velocity relative to the tail,
                                                         m/s) in the fuselage's x_f (forward), z_f (up) axes
    C_L,t  = a_t clip(alpha_t + tau delta_e, +-alpha_max)   tau: elevator effectiveness (flap theory)
    L_t    = 1/2 rho |W_xz|^2 S_t C_L,t                  perpendicular to W in the x_f-z_f plane (N)

Wing downwash at the tail (lifting line, elliptic loading; McCormick sec. 8.4, Etkin & Reid eq. 2.3,17):
epsilon = 2 C_L,w / (pi AR_w), a downwash velocity w = epsilon V = 4 L_w / (pi rho V b^2) opposite the
wing's lift vector (AR_w = b^2 / S: the wing area cancels). It is added to the tail's local flow.

Tail rotor (tail propeller with its axis along the fuselage's z_f, thrust up): a commanded thrust with a
first-order lag and limits,

    dT_t/dt = (clip(T_cmd, +-T_max) - T_t) / tau_t        (N/s)

and the elevator follows its command through a first-order servo of time constant tau_e (its deflection is
a plant state, so the loads depend on the state alone):

    d delta_e/dt = (clip(delta_cmd, +-delta_max) - delta_e) / tau_e      (rad/s)

Units: SI (m, m/s, kg/m^3, rad, N). Nothing here imports another physics module.
"""

from __future__ import annotations

import math
from collections import namedtuple

from numba import njit

Tail = namedtuple("Tail", ["area", "arm", "height", "lift_slope", "tau", "incidence", "alpha_max",
                           "elevator_max", "wing_span", "rotor_T_max", "rotor_tau", "elevator_tau"])
"""Area S_t (m^2); arm l_t behind the fuselage CM (m) and
height h_t above it (m), fuselage frame; lift slope a_t (1/rad); elevator effectiveness tau (1); incidence i_t
(rad); stall limit alpha_max (rad); elevator travel (rad); the wing's span b (m, for the downwash); tail rotor
thrust limit T_max (N) and its time constant tau_t (s); the elevator servo's time constant tau_e (s)."""

MIN_SPEED_M_S = 1.0  # m/s: below this the tail surface and the downwash carry no load (fade to zero)


@njit(cache=True, _nrt=False)
def downwash_velocity(lift_vec, V_wing, rho, span, out):
    """Lifting-line downwash at the tail, w = -4 L_w / (pi rho V b^2) (3,) m/s into out (zero below
    MIN_SPEED_M_S)."""
    k = 0.0
    if V_wing > MIN_SPEED_M_S:
        k = -4.0 / (math.pi * rho * V_wing * span * span)
    for c in range(3):
        out[c] = k * lift_vec[c]


@njit(cache=True, _nrt=False)
def tail_surface_force(tail, W, x_f, z_f, rho, elevator, out):
    """The tail's lift (N, world) into out from its local flow W (m/s, world, air relative to the tail) and the
    fuselage axes x_f, z_f; returns its angle of attack alpha_t (rad, without the elevator)."""
    wx = W[0] * x_f[0] + W[1] * x_f[1] + W[2] * x_f[2]
    wz = W[0] * z_f[0] + W[1] * z_f[1] + W[2] * z_f[2]
    V2 = wx * wx + wz * wz
    for c in range(3):
        out[c] = 0.0
    alpha = math.atan2(wz, -wx) + tail.incidence if V2 > 0.0 else 0.0
    if V2 <= MIN_SPEED_M_S * MIN_SPEED_M_S:
        return alpha
    a_eff = min(max(alpha + tail.tau * elevator, -tail.alpha_max), tail.alpha_max)
    L = 0.5 * rho * V2 * tail.area * tail.lift_slope * a_eff
    V = math.sqrt(V2)
    # lift direction: the flow direction (wx, wz)/V turned by +90 deg in the x_f-z_f plane (up for a flow aft)
    lx, lz = wz / V, -wx / V
    for c in range(3):
        out[c] = L * (lx * x_f[c] + lz * z_f[c])
    return alpha


@njit(cache=True, _nrt=False)
def tail_rotor_thrust_rate(T, T_cmd, tail):
    """dT_t/dt (N/s) of the tail rotor's first-order thrust law toward the limited command."""
    Tc = min(max(T_cmd, -tail.rotor_T_max), tail.rotor_T_max)
    return (Tc - T) / tail.rotor_tau



@njit(cache=True, _nrt=False)
def elevator_rate(delta, delta_cmd, tail):
    """d delta_e/dt (rad/s) of the elevator servo toward the limited command."""
    dc = min(max(delta_cmd, -tail.elevator_max), tail.elevator_max)
    return (dc - delta) / tail.elevator_tau
