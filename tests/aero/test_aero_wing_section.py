"""The wing's unsteady section (aero/wing.py ``wing_section_loads``, option wing.dynamic_stall): a wing pitching
about its span in a steady horizontal wind, its 8 section states integrated here by classical RK4 (h = 1 ms;
2 ms on the slow sweep; the impulsive states' time constant k_tc K_a c / a is 2.8 ms at c = 1.25 m), against
* the static table (``wing_loads``, the paper's wing): held at an angle the loads settle to the section's steady
  model, which is the table itself beyond the blend (32 deg) and the Kirchhoff fit of its constants below;
* the steady Kirchhoff curve (aero_testutil.kirchhoff_cn) on a slow pitch sweep (k = 1e-4);
* the standalone section driver (aero/driver.py, exponential integration) on the same angle history: the wing's
  geometry -- U_T = -w_c, U_P = w_n, the nose-up pitch rate about s = c x n, F = span (F_N n + F_C c) -- gives
  the section's lift and drag, to the two integrators' difference;
* the vortex-lift overshoot of a fast pitch through stall (k = 0.1), as the section test (test_aero_dynamic_stall)
  shows on the TM-84245 frames.

Wing frame at pitch angle theta: c = (cos theta, 0, sin theta), n = (-sin theta, 0, cos theta), s = (0, -1, 0);
wind W = (-V, 0, 0): alpha = theta, lift along +z, drag along -x.
"""

from __future__ import annotations

import math

import numba
import numpy as np
import pytest

from aero_testutil import kirchhoff_cn
from tiltwing.aero import airfoil_model, run_section
from tiltwing.aero.section import N_SECTION_STATES, SectionOptions
from tiltwing.aero.tables import naca0012
from tiltwing.aero.wing import wing_loads, wing_section_loads

CHORD, SPAN, RHO, A_SOUND = 1.25, 8.0, 1.225, 340.3
AIRFOIL = airfoil_model(naca0012())
DS = SectionOptions(0.75, 1.0, math.radians(22.0), math.radians(32.0), 1.0)
H = 1e-3


def _frame(theta):
    c = np.array([math.cos(theta), 0.0, math.sin(theta)])
    n = np.array([-math.sin(theta), 0.0, math.cos(theta)])
    return c, n


@numba.njit(cache=True)
def _rate(theta, theta_dot, W, airfoil, opts, x, xd, F, M, c, n):
    c[0], c[1], c[2] = math.cos(theta), 0.0, math.sin(theta)
    n[0], n[1], n[2] = -math.sin(theta), 0.0, math.cos(theta)
    wing_section_loads(c, n, W, theta_dot, RHO, A_SOUND, CHORD * SPAN, CHORD, airfoil, opts, x, xd, F, M)


@numba.njit(cache=True)
def _rk4(theta, theta_dot, h, W, airfoil, opts, cl, cd, xs):
    """RK4 with step h over the samples theta[::2] (theta, theta_dot sampled every h/2: the odd ones are the
    midpoints); writes C_L, C_D, the states at the even samples."""
    ns = xs.shape[1]
    x, xt, xd, F, M, c, n = np.zeros(ns), np.zeros(ns), np.zeros(ns), np.zeros(3), np.zeros(3), np.zeros(3), \
        np.zeros(3)
    k = np.zeros((4, ns))
    qS = 0.5 * RHO * (W[0] * W[0]) * CHORD * SPAN
    for i in range(cl.shape[0]):
        if i > 0:
            j = 2 * (i - 1)
            for s in range(4):
                jj = j + (0, 1, 1, 2)[s]
                for m in range(ns):
                    xt[m] = x[m] + (0.0, 0.5, 0.5, 1.0)[s] * h * (k[s - 1, m] if s > 0 else 0.0)
                _rate(theta[jj], theta_dot[jj], W, airfoil, opts, xt, xd, F, M, c, n)
                for m in range(ns):
                    k[s, m] = xd[m]
            for m in range(ns):
                x[m] += h / 6.0 * (k[0, m] + 2.0 * k[1, m] + 2.0 * k[2, m] + k[3, m])
        _rate(theta[2 * i], theta_dot[2 * i], W, airfoil, opts, x, xd, F, M, c, n)  # loads at the new states
        cl[i] = F[2] / qS
        cd[i] = -F[0] / qS
        for m in range(ns):
            xs[i, m] = x[m]


def wing_history(T_end, theta, theta_dot, V, h=H):
    """RK4 of the wing section's states on theta(t) (vectorised callables, rad, rad/s) with step h from 0 to
    T_end; returns (t, C_L, C_D, states)."""
    n = int(round(T_end / h)) + 1
    tt = np.arange(2 * n - 1) * (h / 2)
    cl, cd, xs = np.empty(n), np.empty(n), np.empty((n, N_SECTION_STATES))
    th = np.ascontiguousarray(np.broadcast_to(theta(tt), tt.shape), dtype=float)
    thd = np.ascontiguousarray(np.broadcast_to(theta_dot(tt), tt.shape), dtype=float)
    _rk4(th, thd, h, np.array([-V, 0.0, 0.0]), AIRFOIL, DS, cl, cd, xs)
    return tt[::2], cl, cd, xs


def _static(theta, V):
    F, M = np.zeros(3), np.zeros(3)
    c, n = _frame(theta)
    wing_loads(c, n, np.array([-V, 0.0, 0.0]), RHO, CHORD * SPAN, CHORD, AIRFOIL, F, M)
    qS = 0.5 * RHO * V * V * CHORD * SPAN
    return F[2] / qS, -F[0] / qS


@pytest.mark.parametrize("alpha_deg, tol", [(6.0, 0.02), (12.0, 0.05), (40.0, 1e-9), (-40.0, 1e-9)])
def test_held_wing_settles_to_the_static_table(alpha_deg, tol):
    """Held 2.5 s (120 semichords at 30 m/s; the slowest attached pole, b1 2V/c = 6.7 /s, decays to 6e-8): f''
    settles to the static f and the lift and drag are the static table's -- to round-off beyond the blend
    (40 deg), within the difference of the tabulated NACA 0012 constants' Kirchhoff curve from the
    Sheldahl-Klimas table below it (C_L measured 0.0013 at 6 deg, 0.015 at 12 deg; C_D 0.001, 0.0064)."""
    th = math.radians(alpha_deg)
    t, cl, cd, xs = wing_history(2.5, lambda t: th + 0 * t, lambda t: 0 * t, 30.0)
    cl0, cd0 = _static(th, 30.0)
    assert cl[-1] == pytest.approx(cl0, abs=tol)
    assert cd[-1] == pytest.approx(cd0, abs=max(tol, 1e-9) if abs(alpha_deg) > 32 else 0.01)
    assert abs(xs[-1, 6]) < 1e-4  # the vortex lift has decayed (at 40 deg it only sets the blend's weightless part)
    assert np.max(np.abs(cl[-100:] - cl[-1])) < 1e-4  # settled (measured 1.3e-5 over the last 0.1 s)


def test_slow_tilt_sweep_reproduces_the_static_curve():
    """Held at 8 deg for 1.5 s, then theta = 8 -> 20 deg at 0.3 deg/s at M = 0.1 (k = alpha_dot c / (2 V) = 1e-4):
    the normal force follows the steady Kirchhoff model of the section's constants through the stall within 0.02
    (measured 0.013, at the break alpha1 = 15.25 deg where the curve's slope jumps: the states' lag, T_p + T_f ~
    5 semichords = 0.09 s = 0.03 deg, times that slope), peaks at alpha1, and is the static table within 0.015
    below 10 deg (measured 0.009); the vortex lift stays below 0.01 (measured 0.0065)."""
    V = 34.0
    a0, rate, t0 = math.radians(8.0), math.radians(0.3), 1.5
    t, cl, cd, xs = wing_history(t0 + 40.0, lambda t: a0 + rate * np.maximum(t - t0, 0.0),
                                 lambda t: np.where(t > t0, rate, 0.0), V, h=2 * H)
    a = a0 + rate * np.maximum(t - t0, 0.0)
    cn = cl * np.cos(a) + cd * np.sin(a)
    steady = np.array([kirchhoff_cn(x, V / A_SOUND)[0] for x in a]) + 0.0064 * np.sin(a)
    sel = t > t0
    assert np.max(np.abs(cn - steady)[sel]) < 0.02
    assert np.degrees(a[sel][np.argmax(cn[sel])]) == pytest.approx(15.25, abs=0.5)  # the constants' alpha1
    low = sel & (np.degrees(a) < 10.0)
    table = np.array([_static(x, V)[0] for x in a[low]])
    assert np.max(np.abs(cl[low] - table)) < 0.015
    assert np.all(xs[sel, 6] < 0.01)  # hardly any vortex lift at this rate


def test_fast_pitch_through_stall_vortex_overshoot_and_the_driver():
    """theta = 12 + 10 sin(omega t) deg at k = 0.1, M = 0.1 (three cycles): the lift of the last cycle overshoots
    the static table's maximum (1.34 at 14 deg) by the vortex lift -- C_L = 1.79 at 18.9 deg, measured; asserted
    > 1.7, past 16 deg, with a vortex lift state above 0.2 (measured 0.49) -- and the same angle history in the
    standalone section driver (aero/driver.py, exponential steps of 0.5 ms) gives the same lift and drag within
    0.02 (the two integrators' difference; measured 0.0044 and 0.0017)."""
    V, k = 34.03, 0.1
    omega = 2 * V * k / CHORD
    mean, amp = math.radians(12.0), math.radians(10.0)
    period = 2 * math.pi / omega
    t, cl, cd, xs = wing_history(3 * period, lambda t: mean + amp * np.sin(omega * t),
                                 lambda t: amp * omega * np.cos(omega * t), V)
    last = t > 2 * period
    a_deg = np.degrees(mean + amp * np.sin(omega * t))
    static_max = max(_static(math.radians(x), V)[0] for x in np.arange(0.0, 30.0, 0.25))
    assert static_max < 1.4
    assert cl[last].max() > 1.7
    assert a_deg[last][np.argmax(cl[last])] > 16.0  # past the static stall angle
    assert (xs[last, 7] > 0.0).any() and xs[last, 6].max() > 0.2  # a vortex shed, its lift
    t2 = np.arange(0.0, t[-1] + 1e-12, H / 2)
    h = run_section(t2, mean + amp * np.sin(omega * t2), V, CHORD, a_sound=A_SOUND, rho=RHO,
                    pitch_rate=amp * omega * np.cos(omega * t2), dynamic_stall=True)
    cl_d = np.interp(t, t2, h.C_L)
    cd_d = np.interp(t, t2, h.C_D)
    assert np.max(np.abs(cl - cl_d)[last]) < 0.02
    assert np.max(np.abs(cd - cd_d)[last]) < 0.02
