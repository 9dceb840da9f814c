"""Break times: the instants, known before the run, where the right-hand side or one of its low derivatives
jumps. The time loop (timeloop.advance) puts a step boundary on each, so that no RK4 stage straddles one.

Why: classical RK4 is fourth order only if f(t, y) is smooth (C4) over every step. A step that contains a jump
of the k-th time derivative of f has a local error O(h^(k+1)) (k = 0: a jump of f itself, e.g. the switch from
the ground collective to the flight controller), and that one step sets the global error: first order for a
jump of f, second for a jump of its slope. Honouring the break (a step ends on it, the next starts on it, each
side evaluated with its own law) restores O(h^4).

What breaks, from the compiled Schedule and Control (flight_control.py, control/schedules.py):

* spin-up start and end (Omega_dot = Omega_f S'(s)/T: its slope jumps at both ends);
* climb start (the flight controller takes over from the ground collective: f jumps), end, and the inner
  transitions of the double-S altitude command, t0 + r, t_m -+ r_m, t1 - r (quintic pieces, clipped as there);
* conversion: start, end of the start blend, the knee blend t_k -+ t_b/2, start of the end blend, end
  (ramp_two_rate; or ramp_constant_rate's four when there is no knee), and the times at which the scheduled
  tilt crosses the thrust-law blend delta_a and delta_b (the speed command's law and the blend weight
  switch on the tilt, which is driven, so these are known in advance: found by bisection on the schedule);
* cruise start (phase 4);
* the points of a scheduled collective (piecewise linear: its slope jumps).

Not known in advance, so not here: the gear's contact (unilateral spring, on the state), the flap stops, the
soft thrust limits and the collective acceleration limit. docs/performance.md states what they do to the order.

Units: s. This is the one place that knows the schedule's pieces; a new schedule adds its breaks here.
"""

from __future__ import annotations

import numpy as np

from .control.schedules import ramp_two_rate
from .flight_control import MODE_SCHEDULED


def _double_s_breaks(t0, t1, r, rm):
    if t1 <= t0:
        return [t0]
    q = 0.25 * (t1 - t0)
    r, rm = min(r, q), min(rm, q)
    tm = 0.5 * (t0 + t1)
    return [t0, t0 + r, tm - rm, tm + rm, t1 - r, t1]


def _tilt_breaks(s):
    t0, tk, t1, tb = s.t_conv0, s.t_knee, s.t_conv1, s.tilt_blend
    if t1 <= t0:
        return [t0]
    if t0 < tk < t1 and tb > 0.0:
        tb = min(tb, 0.5 * (tk - t0), 0.5 * (t1 - tk))
        return [t0, t0 + tb, tk - 0.5 * tb, tk + 0.5 * tb, t1 - tb, t1]
    tb = min(max(tb, 0.0), 0.5 * (t1 - t0))
    return [t0, t0 + tb, t1 - tb, t1]


def _tilt(s, t):
    return ramp_two_rate(t, s.t_conv0, s.t_knee, s.t_conv1, 0.0, s.delta_knee, s.delta_f, s.tilt_blend)[0]


def tilt_crossing(s, delta, tol=1e-13):
    """First time (s) at which the scheduled tilt reaches delta (rad), or None (never, or already at t = 0)."""
    if s.tilt_locked or _tilt(s, s.t_conv1) < delta or delta <= 0.0:
        return None
    lo, hi = s.t_conv0, s.t_conv1  # the ramp is monotonic from 0 to delta_f
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if _tilt(s, mid) >= delta:
            hi = mid
        else:
            lo = mid
    return hi


def break_times(model, t_end=np.inf) -> np.ndarray:
    """Sorted, unique break times (s) in (0, t_end) of a compiled model (assembly.Model)."""
    s, c = model.schedule, model.control
    t = []
    if not s.rotor_held:
        t += [s.t_spin0, s.t_spin1]
    t += _double_s_breaks(s.t_climb0, s.t_climb1, s.climb_r, s.climb_rm)
    if not s.tilt_locked:
        t += _tilt_breaks(s)
        for d in (c.thrust_law.delta_a, c.thrust_law.delta_b):
            tc = tilt_crossing(s, d)
            if tc is not None:
                t.append(tc)
    t.append(s.t_cruise0)
    if c.mode == MODE_SCHEDULED:
        t += list(c.schedule[:, 0])
    t = np.unique(np.asarray(t, dtype=float))
    return t[(t > 0.0) & (t < t_end)]
