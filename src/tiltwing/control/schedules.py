"""Smooth time schedules for the driven coordinates and the commands (docs/theory.md section 6.3).

Every kernel returns (value, first derivative, second derivative) in SI units (s, and m or rad).
Schedules enter the equations as accelerations, so they must be at least C2.

Equations
---------
Quintic smooth step (C2; the third derivative jumps at the ends, by +-60/(t1-t0)^3):

    s = (t - t0)/(t1 - t0) clipped to [0, 1],   S(s) = 10 s^3 - 15 s^4 + 6 s^5,
    S'(s) = 30 s^2 (1 - s)^2,   S''(s) = 60 s (1 - s)(1 - 2 s),   and its integral
    P(s) = int_0^s S = s^4 (5/2 - 3 s + s^2),  P(1) = 1/2.

Constant-rate ramp with smooth ends (used for the wing tilt): the RATE follows a quintic step up over
[t0, t0 + t_b], stays at r, and steps down over [t1 - t_b, t1]:

    r = (y1 - y0) / (t1 - t0 - t_b)      (each end loses r t_b / 2 against a pure constant rate)
    ydot = r S((t - t0)/t_b)  |  r  |  r S((t1 - t)/t_b);   y = exact integral (P above).

So y is C3 (its third derivative is continuous, the fourth jumps).  Peak acceleration 1.875 r / t_b.
t_b is clipped to [0, (t1 - t0)/2]; t_b = 0 is a plain linear ramp (C0, for tests only), t_b = (t1 - t0)/2 an
S-curve with no constant-rate part.

Rotor spin-up of the DRIVEN azimuth: Omega(t) = Omega_f S((t - t0)/(t1 - t0)), so Omega is C2 and psi is C3.
psi is the closed-form integral:  psi = psi0 + Omega_f (t1 - t0) P(s) on [t0, t1],
psi0 + Omega_f (t1 - t0)/2 + Omega_f (t - t1) after t1.  The kernel returns (psi, Omega, Omega_dot).

Desired altitude: y_c = h S((t - t0)/(t1 - t0)), returns (y_c, y_c_dot, y_c_ddot).  Peak acceleration
(10/sqrt 3) h / (t1 - t0)^2: 22 m/s^2 (2.24 g) for 200 ft in 4 s, see docs/control.md.

Degenerate intervals (t1 <= t0) give a step at t0 (zero derivatives), never a division by zero.
"""

from __future__ import annotations

import numba


@numba.njit(cache=True)
def _quintic(s):
    """S(s), S'(s), S''(s) of the quintic step, s clipped to [0, 1]."""
    if s <= 0.0:
        return 0.0, 0.0, 0.0
    if s >= 1.0:
        return 1.0, 0.0, 0.0
    u = 1.0 - s
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s), 30.0 * s * s * u * u, 60.0 * s * u * (1.0 - 2.0 * s)


@numba.njit(cache=True)
def _quintic_integral(s):
    """P(s) = int_0^s S, clipped: 0 below 0, and 1/2 + (s - 1) above 1."""
    if s <= 0.0:
        return 0.0
    if s >= 1.0:
        return 0.5 + (s - 1.0)
    return s * s * s * s * (2.5 - 3.0 * s + s * s)


@numba.njit(cache=True)
def smooth_step(t, t0, t1):
    """Quintic smooth step 0 -> 1 over [t0, t1]: (S, dS/dt, d2S/dt2).  C2 (not C3)."""
    T = t1 - t0
    if T <= 0.0:
        return (1.0 if t >= t0 else 0.0), 0.0, 0.0
    S, dS, ddS = _quintic((t - t0) / T)
    return S, dS / T, ddS / (T * T)


@numba.njit(cache=True)
def ramp_constant_rate(t, t0, t1, y0, y1, t_blend):
    """Constant-rate ramp y0 -> y1 over [t0, t1] with quintic-smoothed rate at both ends (duration t_blend).

    Returns (y, ydot, yddot).  y is C3 for t_blend > 0.
    """
    T = t1 - t0
    if T <= 0.0:
        return (y1 if t >= t0 else y0), 0.0, 0.0
    tb = t_blend
    if tb < 0.0:
        tb = 0.0
    if tb > 0.5 * T:
        tb = 0.5 * T
    r = (y1 - y0) / (T - tb)
    if t <= t0:
        return y0, 0.0, 0.0
    if t >= t1:
        return y1, 0.0, 0.0
    if tb > 0.0 and t < t0 + tb:
        s = (t - t0) / tb
        S, dS, _ = _quintic(s)
        return y0 + r * tb * _quintic_integral(s), r * S, r * dS / tb
    if tb > 0.0 and t > t1 - tb:
        s = (t1 - t) / tb
        S, dS, _ = _quintic(s)
        return y1 - r * tb * _quintic_integral(s), r * S, -r * dS / tb
    return y0 + r * (t - t0 - 0.5 * tb), r, 0.0


@numba.njit(cache=True)
def spin_up_azimuth(t, t0, t1, omega_f, psi0):
    """Driven rotor azimuth for a smooth spin-up 0 -> omega_f over [t0, t1]: (psi, Omega, Omega_dot).

    Omega = omega_f S(s) (C2), psi = psi0 + omega_f (t1 - t0) P(s) (exact integral, C3).
    """
    T = t1 - t0
    if T <= 0.0:
        if t <= t0:
            return psi0, 0.0, 0.0
        return psi0 + omega_f * (t - t0), omega_f, 0.0
    s = (t - t0) / T
    S, dS, _ = _quintic(s)
    return psi0 + omega_f * T * _quintic_integral(s), omega_f * S, omega_f * dS / T


@numba.njit(cache=True)
def altitude_command(t, t0, t1, h):
    """Desired altitude 0 -> h over [t0, t1] (quintic): (y_c, y_c_dot, y_c_ddot)."""
    S, dS, ddS = smooth_step(t, t0, t1)
    return h * S, h * dS, h * ddS


@numba.njit(cache=True)
def _quintic_double_integral(s):
    """Q(s) = int_0^s P = s^5/2 - s^6/2 + s^7/7 on [0, 1]; Q(1) = 1/7, continued with slope 1/2."""
    if s <= 0.0:
        return 0.0
    if s >= 1.0:
        e = s - 1.0
        return 1.0 / 7.0 + 0.5 * e + 0.5 * e * e
    return s ** 5 * (0.5 - 0.5 * s + s * s / 7.0)


@numba.njit(cache=True)
def _double_s_unit(t, t0, t1, r, rm):
    """Rest-to-rest profile with unit peak acceleration: (y, ydot, yddot).

    yddot = S((t - t0)/r) - 2 S((t - tm + rm)/(2 rm)) + S((t - t1 + r)/r),  tm = (t0 + t1)/2:
    acceleration rises over r, holds +1, reverses to -1 over 2 rm centred at tm, holds, returns over r.
    Each term c S((t - a)/L) integrates to c L P((t - a)/L) and c L^2 Q((t - a)/L).
    """
    tm = 0.5 * (t0 + t1)
    y = 0.0
    v = 0.0
    acc = 0.0
    for k in range(3):
        if k == 0:
            c, L, a = 1.0, r, t0
        elif k == 1:
            c, L, a = -2.0, 2.0 * rm, tm - rm
        else:
            c, L, a = 1.0, r, t1 - r
        s = (t - a) / L
        S, _, _ = _quintic(s)
        acc += c * S
        v += c * L * _quintic_integral(s)
        y += c * L * L * _quintic_double_integral(s)
    return y, v, acc


@numba.njit(cache=True)
def altitude_command_double_s(t, t0, t1, h, r, rm):
    """Desired altitude 0 -> h over [t0, t1] with a trapezoidal (jerk-limited) acceleration: the smooth
    near-bang-bang profile whose peak acceleration is lowest for the given C2 transition times: r (s) at
    the start and the end, 2 rm (s) for the reversal at the midpoint (the rotor must swing its thrust from
    about 2.8 to -0.8 weights there, so that transition is given more time).

    A = h / y_unit(t1). Returns (y_c, y_c_dot, y_c_ddot). r and rm are clipped to (t1 - t0)/4.
    """
    if t1 <= t0:
        return (h if t >= t0 else 0.0), 0.0, 0.0
    q = 0.25 * (t1 - t0)
    rr = min(r, q)
    rrm = min(rm, q)
    y1, _, _ = _double_s_unit(t1, t0, t1, rr, rrm)
    A = h / y1
    if t >= t1:
        return h, 0.0, 0.0
    y, v, a = _double_s_unit(t, t0, t1, rr, rrm)
    return A * y, A * v, A * a


@numba.njit(cache=True)
def ramp_two_rate(t, t0, tk, t1, y0, yk, y1, t_blend):
    """Two constant-rate segments with smooth (C2-rate, so C3) joins: y0 at t0, yk at the knee tk, y1 at t1.

    ydot = r1 S((t - t0)/tb) + (r2 - r1) S((t - tk + tb/2)/tb) - r2 S((t - t1 + tb)/tb), S the quintic step;
    y is its exact integral, and (r1, r2) solve the two linear conditions y(tk) = yk, y(t1) = y1.
    Used for a conversion that tilts fast to the end of altitude hold, then slowly to the final tilt.
    Returns (y, ydot, yddot).
    """
    tb = t_blend
    if not (t0 < tk < t1) or tb <= 0.0:
        return ramp_constant_rate(t, t0, t1, y0, y1, t_blend)
    tb = min(tb, 0.5 * (tk - t0), 0.5 * (t1 - tk))
    a0, ak, a1 = t0, tk - 0.5 * tb, t1 - tb

    def _f(tt, start):
        return tb * _quintic_integral((tt - start) / tb)

    m11 = _f(tk, a0) - _f(tk, ak)
    m12 = _f(tk, ak) - _f(tk, a1)
    m21 = _f(t1, a0) - _f(t1, ak)
    m22 = _f(t1, ak) - _f(t1, a1)
    det = m11 * m22 - m12 * m21
    r1 = ((yk - y0) * m22 - m12 * (y1 - y0)) / det
    r2 = (m11 * (y1 - y0) - m21 * (yk - y0)) / det
    S1, d1, _ = _quintic((t - a0) / tb)
    S2, d2, _ = _quintic((t - ak) / tb)
    S3, d3, _ = _quintic((t - a1) / tb)
    y = y0 + r1 * _f(t, a0) + (r2 - r1) * _f(t, ak) - r2 * _f(t, a1)
    v = r1 * S1 + (r2 - r1) * S2 - r2 * S3
    a = (r1 * d1 + (r2 - r1) * d2 - r2 * d3) / tb
    return y, v, a


# ---------------------------------------------------------------------------------------------------------
# The phase table (config/phases.py resolved by model.schedule_group): arrays over the phases, times in s.

@numba.njit(cache=True, _nrt=False)
def phase_index(t0, t, n):
    """Index of the phase holding t: the last i with t >= t0[i] (phases contiguous, the last one extended
    past its end); -1 before the first phase (at rest on the ground)."""
    for i in range(n - 1, -1, -1):
        if t >= t0[i]:
            return i
    return -1

