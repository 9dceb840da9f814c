"""The wing's unsteady section (aero/wing.py ``wing_section_loads``, option wing.dynamic_stall): a wing pitching
about its span in a steady horizontal wind, its 8 section states integrated here by classical RK4 (h = 1 ms;
2 ms on the slow sweep; the impulsive states' time constant k_tc K_a c / a is 2.8 ms at c = 1.25 m), against
* the static table (``wing_loads``, the paper's wing): held at an angle the loads settle to the section's steady
  model, which is the table itself beyond the blend (32 deg) and the Kirchhoff fit of its constants below;
* the steady Kirchhoff curve (aero_testutil.kirchhoff_cn) on a slow pitch sweep (k = 3e-4);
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


def wing_history(t, theta, theta_dot, V):
    """RK4 of the wing section's states on theta(t) (callables, rad, rad/s) over the steps of t; returns (C_L, C_D,
    states) at t."""
    W = np.array([-V, 0.0, 0.0])
    qS = 0.5 * RHO * V * V * CHORD * SPAN
    F, M, xd = np.zeros(3), np.zeros(3), np.zeros(N_SECTION_STATES)

    def rate(tt, x):
        c, n = _frame(theta(tt))
        wing_section_loads(c, n, W, theta_dot(tt), RHO, A_SOUND, CHORD * SPAN, CHORD, AIRFOIL, DS, x, xd, F, M)
        return xd.copy()

    x = np.zeros(N_SECTION_STATES)
    cl, cd, xs = np.empty(t.size), np.empty(t.size), np.empty((t.size, N_SECTION_STATES))
    for i, tt in enumerate(t):
        if i:
            t0, h = t[i - 1], tt - t[i - 1]
            k1 = rate(t0, x)
            k2 = rate(t0 + h / 2, x + h / 2 * k1)
            k3 = rate(t0 + h / 2, x + h / 2 * k2)
            k4 = rate(t0 + h, x + h * k3)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        rate(tt, x)  # loads at the updated states
        cl[i], cd[i], xs[i] = F[2] / qS, -F[0] / qS, x
    return cl, cd, xs


def _static(theta, V):
    F, M = np.zeros(3), np.zeros(3)
    c, n = _frame(theta)
    wing_loads(c, n, np.array([-V, 0.0, 0.0]), RHO, CHORD * SPAN, CHORD, AIRFOIL, F, M)
    qS = 0.5 * RHO * V * V * CHORD * SPAN
    return F[2] / qS, -F[0] / qS


@pytest.mark.parametrize("alpha_deg, tol", [(6.0, 0.02), (12.0, 0.05), (40.0, 1e-9), (-40.0, 1e-9)])
def test_held_wing_settles_to_the_static_table(alpha_deg, tol):
    """Held 1 s (about 60 semichords at 30 m/s): the vortex lift decays, f'' settles to the static f, and the
    lift and drag are the static table's -- exactly beyond the blend, within the Kirchhoff fit's difference
    from the table below it (the tabulated NACA 0012 constants against the Sheldahl-Klimas table: 0.01 at 6 deg,
    0.03 at 12 deg, measured)."""
    th = math.radians(alpha_deg)
    t = np.arange(0.0, 1.0 + H / 2, H)
    cl, cd, xs = wing_history(t, lambda _: th, lambda _: 0.0, 30.0)
    cl0, cd0 = _static(th, 30.0)
    assert cl[-1] == pytest.approx(cl0, abs=tol)
    assert cd[-1] == pytest.approx(cd0, abs=max(tol, 1e-9) if abs(alpha_deg) > 32 else 0.01)
    assert abs(xs[-1, 6]) < 1e-6  # no vortex lift left
    assert np.max(np.abs(cl[-100:] - cl[-1])) < 1e-6  # settled


def test_slow_tilt_sweep_reproduces_the_static_curve():
    """theta = 0 -> 20 deg at 1.5 deg/s at M = 0.1 (k = alpha_dot c / (2 V) = 3e-4): the normal force follows the
    steady Kirchhoff model of the section's constants within 0.02 through the stall (the lag of the states,
    T_f ~ 3 semichords at 55 semichords per second, is 0.05 deg); and it is the static table within 0.02 below
    10 deg."""
    V = 34.0
    rate = math.radians(1.5)
    t = np.arange(0.0, 20.0 / 1.5 + H / 2, 2 * H)
    cl, cd, _ = wing_history(t, lambda tt: rate * tt, lambda _: rate, V)
    a = rate * t
    cn = cl * np.cos(a) + cd * np.sin(a)
    steady = np.array([kirchhoff_cn(x, V / A_SOUND)[0] for x in a]) + 0.0064 * np.sin(a)
    sel = t > 1.0
    assert np.max(np.abs(cn - steady)[sel]) < 0.02
    low = sel & (np.degrees(a) < 10.0)
    table = np.array([_static(x, V)[0] for x in a[low]])
    assert np.max(np.abs(cl[low] - table)) < 0.02


def _pitch(mean, amp, omega):
    return (lambda tt: mean + amp * math.sin(omega * tt)), (lambda tt: amp * omega * math.cos(omega * tt))


def test_fast_pitch_through_stall_vortex_overshoot_and_the_driver():
    """theta = 12 + 10 sin(omega t) deg at k = 0.1, M = 0.1 (three cycles): the lift of the last cycle overshoots
    the static table's maximum (1.55 at 16 deg) by the vortex lift -- C_L > 1.8 on the upstroke past the static
    stall, the loop's drag breaking later than the table's -- and the same angle history in the standalone
    section driver gives the same lift and drag within 0.02 (the difference of RK4 at 1 ms and the driver's
    exponential steps at 0.5 ms; measured 0.004)."""
    V, k = 34.03, 0.1
    omega = 2 * V * k / CHORD
    th, thd = _pitch(math.radians(12.0), math.radians(10.0), omega)
    t = np.arange(0.0, 3 * 2 * math.pi / omega, H)
    cl, cd, xs = wing_history(t, th, thd, V)
    last = t > 2 * 2 * math.pi / omega
    a_deg = np.degrees([th(x) for x in t])
    static_max = max(_static(math.radians(x), V)[0] for x in np.arange(0.0, 30.0, 0.25))
    assert static_max < 1.6
    assert cl[last].max() > 1.8
    assert a_deg[last][np.argmax(cl[last])] > 16.0  # past the static stall angle
    assert (xs[last, 7] > 0.0).any() and xs[last, 6].max() > 0.2  # a vortex shed, its lift
    t2 = np.arange(0.0, t[-1] + 1e-12, H / 2)
    h = run_section(t2, np.array([th(x) for x in t2]), V, CHORD, a_sound=A_SOUND, rho=RHO,
                    pitch_rate=np.array([thd(x) for x in t2]), dynamic_stall=True)
    cl_d = np.interp(t, t2, h.C_L)
    cd_d = np.interp(t, t2, h.C_D)
    assert np.max(np.abs(cl - cl_d)[last]) < 0.02
    assert np.max(np.abs(cd - cd_d)[last]) < 0.02
