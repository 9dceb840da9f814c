"""Pitch attitude controller: attitude, rate and integral feedback to a pitching-moment demand, split between
the tail rotor (low speed) and the elevator (high speed).

Moment demand about the fuselage CM (nose up, N m), a second-order attitude loop of natural frequency w_n and
damping zeta on the aircraft's pitch inertia I (the attitude-attitude entry of the mass matrix), with an
integral term that removes the steady error of an untrimmed moment:

    e = theta - theta_c,    M_c = -I (w_n^2 e + 2 zeta w_n de/dt + k_i int e dt)

The tail force that makes it acts at the tail arm l_t behind the CM (upward force, nose down): F_c = -M_c / l_t.
It is shared by dynamic pressure at the tail, s = smoothstep((q - q_lo) / (q_hi - q_lo)):

    tail rotor thrust command  T_cmd   = (1 - s) F_c                                   (N)
    elevator                   delta_e = s F_c / (q S_t a_t tau), clipped to +-delta_max  (rad)

the elevator's force per radian q S_t a_t tau being the tail surface's in its linear range (aero/tail.py).
The integral state is the controller's (layout block ``pitch_control``). Units: SI (rad, N, N m, Pa).
"""

from __future__ import annotations

from collections import namedtuple

from numba import njit

PitchLaw = namedtuple("PitchLaw", ["inertia", "omega", "zeta", "k_i", "arm", "q_lo", "q_hi",
                                   "elevator_area_slope", "elevator_max", "attitude_cmd"])
"""Pitch inertia I (kg m^2); w_n (rad/s); zeta (1); k_i (1/s^3); tail arm l_t (m); blend
dynamic pressures q_lo, q_hi (Pa); S_t a_t tau (m^2/rad); elevator travel (rad); commanded attitude (rad)."""


@njit(cache=True, _nrt=False)
def blend_weight(q, q_lo, q_hi):
    """s in [0, 1]: 0 below q_lo (tail rotor alone), 1 above q_hi (elevator alone), C1 smoothstep between."""
    if q <= q_lo:
        return 0.0
    if q >= q_hi:
        return 1.0
    x = (q - q_lo) / (q_hi - q_lo)
    return x * x * (3.0 - 2.0 * x)


@njit(cache=True, _nrt=False)
def pitch_moment_demand(law, theta, theta_dot, integral):
    """M_c (N m, nose up) of the attitude loop."""
    e = theta - law.attitude_cmd
    w = law.omega
    return -law.inertia * (w * w * e + 2.0 * law.zeta * w * theta_dot + law.k_i * integral)


@njit(cache=True, _nrt=False)
def pitch_split(law, M_c, q):
    """(tail rotor thrust command (N), elevator (rad)) that make the moment M_c at tail dynamic pressure q."""
    F_c = -M_c / law.arm
    s = blend_weight(q, law.q_lo, law.q_hi)
    delta = 0.0
    if s > 0.0:
        delta = s * F_c / (q * law.elevator_area_slope)
        delta = min(max(delta, -law.elevator_max), law.elevator_max)
    return (1.0 - s) * F_c, delta
