"""Rate- and acceleration-limited second-order filter for the cruise-speed command U_c [ours].

Why (docs/control.md): switching to speed hold with a step in the speed command spikes the thrust
to about 2.4 times the weight; a command whose rate is limited to about 0.3 g avoids it.

Equations (states U_c (m/s) and U_c_dot (m/s^2); target U_target (m/s))
------------------------------------------------------------------------
    r_d        = a_max tanh( omega (U_target - U_c) / (2 zeta a_max) )       demanded rate, |r_d| < a_max
    dU_c/dt    = U_c_dot
    dU_c_dot/dt = 2 zeta omega ( r_d - U_c_dot )

* Small errors (tanh linear): U_c_ddot = omega^2 (U_target - U_c) - 2 zeta omega U_c_dot, the ordinary
  second-order filter with natural frequency omega (rad/s) and damping zeta.
* Large errors: U_c_dot relaxes (time constant 1/(2 zeta omega)) towards r_d, which tends smoothly to
  +-a_max.  Since U_c_dot is a first-order lag of a signal bounded by a_max, |U_c_dot| <= a_max holds for all
  time once it holds initially (the commanded acceleration never exceeds a_max).
* The command's jerk is bounded: |U_c_ddot| <= 2 zeta omega (a_max + |U_c_dot|) <= 4 zeta omega a_max.
* U_c is a state, so it never jumps.  Initialise it at the switch to speed hold with U_c = u (the measured
  speed) and U_c_dot = 0 (or the measured acceleration, clipped to +-a_max).
* Overshoot: with zeta >= 1, from rest, none in exact arithmetic (tracking r_d gives |dU_c/dt| <=
  omega |e| / (2 zeta), under the omega |e| no-crossing bound of the critically damped linear tail);
  tests bound it at 1e-6 of the step.

Defaults (docs/control.md): a_max = 0.3 g, omega = 2 rad/s, zeta = 1.
"""

from __future__ import annotations

import math

import numba

@numba.njit(cache=True)
def speed_command_rate(U_c, U_c_dot, U_target, omega, zeta, a_max):
    """(dU_c/dt, dU_c_dot/dt) of the tanh-saturated second-order speed-command filter."""
    k = 2.0 * zeta * omega
    if a_max > 0.0:
        r_d = a_max * math.tanh(omega * (U_target - U_c) / (2.0 * zeta * a_max))
    else:
        r_d = 0.0
    return U_c_dot + 0.0, k * (r_d - U_c_dot)
