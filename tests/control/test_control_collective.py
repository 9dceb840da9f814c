"""Collective law: closed-loop bandwidth and damping, soft stops, anti-windup, C_T guard.

Reference rotor: sigma = 0.102, a = 5.73 /rad, R = 5 m, Omega = 40 rad/s, tau = 0.15 s, K = 0.15.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from tiltwing.control.collective import (
    OMEGA_CT_MIN,
    TAU_STOP,
    CollectiveLaw,
    advance_ratio,
    collective_accel,
    collective_thrust_slope,
    thrust_coefficient,
)

SIG, A_LIFT, R, OM, RHO = 0.102, 5.73, 5.0, 40.0, 1.225
K, TAU = 0.15, 0.15  # a reference law (the packaged one, K 0.25, tau 0.08 s, is flown in tests/mission)
TH_MIN, TH_MAX = math.radians(-5.0), math.radians(50.0)
LAW = CollectiveLaw(SIG, A_LIFT, K, TAU, TH_MIN, TH_MAX)
M11 = 8.0 / (3.0 * math.pi)
J0 = collective_thrust_slope(0.0, SIG, A_LIFT)


def test_slope_and_coefficients():
    assert J0 == pytest.approx(SIG * A_LIFT / 6, rel=1e-15)  # 0.09741 /rad
    assert collective_thrust_slope(0.5, SIG, A_LIFT) == pytest.approx(0.5 * SIG * A_LIFT * (1 / 3 + 0.125), rel=1e-15)
    # 25 kN at 40 rad/s: C_T = 25e3 / (1.225 * 78.54 * 200^2) = 0.006496, C_T / sigma = 0.0637
    assert thrust_coefficient(25e3, RHO, R, OM) == pytest.approx(0.0064961, rel=1e-4)
    # guarded at Omega -> 0: zero below OMEGA_CT_MIN (1 rad/s), finite at 0
    assert thrust_coefficient(25e3, RHO, R, 0.0) == 0.0
    assert thrust_coefficient(25e3, RHO, R, 0.999 * OMEGA_CT_MIN) == 0.0
    assert thrust_coefficient(25e3, RHO, R, OMEGA_CT_MIN) > 0.0
    assert advance_ratio(10.0, 0.0, R) == 0.0
    assert advance_ratio(10.0, 40.0, R) == pytest.approx(0.05, rel=1e-15)


def test_free_law_value():
    # away from the limits the output is the law itself
    th, thd, ct, cts, mu = 0.15, 0.05, 0.0060, 0.0065, 0.1
    J = collective_thrust_slope(mu, SIG, A_LIFT)
    a, flag = collective_accel(th, thd, ct, cts, mu, OM, LAW)
    assert flag == 0
    assert a == pytest.approx((K * OM * (cts - ct) / J - thd) / TAU, rel=1e-15)


def _loop_quasi_static(t_end, ct_cmd, th0=0.1, gJ=1.0):
    def rhs(t, x):
        ct = gJ * J0 * x[0]
        return [x[1], collective_accel(x[0], x[1], ct, ct_cmd, 0.0, OM, LAW)[0]]

    t = np.linspace(0.0, t_end, 4001)
    return t, solve_ivp(rhs, (0.0, t_end), [th0, 0.0], t_eval=t, rtol=1e-11, atol=1e-13, method="DOP853")


def test_closed_loop_quasi_static_plant():
    # plant C_T = J theta0: tau th'' + th' + K Omega th = K Omega C_T*/J, so
    # omega_c = sqrt(K Omega / tau) = 6.325 rad/s, zeta_c = 1 / (2 sqrt(K Omega tau)) = 0.527
    wc = math.sqrt(K * OM / TAU)
    zc = 1.0 / (2.0 * math.sqrt(K * OM * TAU))
    assert (wc, zc) == (pytest.approx(6.3246, rel=1e-4), pytest.approx(0.52705, rel=1e-4))
    th0 = 0.1
    ct_cmd = J0 * (th0 + math.radians(2.0))  # a 2 deg collective step's worth of thrust
    t, sol = _loop_quasi_static(6.0, ct_cmd, th0)
    ct = J0 * sol.y[0]
    x = (ct - J0 * th0) / (ct_cmd - J0 * th0)  # normalised step response
    wd = wc * math.sqrt(1 - zc * zc)
    exact = 1 - np.exp(-zc * wc * t) * (np.cos(wd * t) + zc / math.sqrt(1 - zc * zc) * np.sin(wd * t))
    assert np.max(np.abs(x - exact)) < 1e-8
    i = np.argmax(x)
    assert x[i] - 1 == pytest.approx(math.exp(-math.pi * zc / math.sqrt(1 - zc * zc)), rel=1e-3)  # 14.2 %
    assert t[i] == pytest.approx(math.pi / wd, abs=2 * (t[1] - t[0]))  # peak at 0.585 s
    # converges to C_T* (type-1 loop: theta0 integrates the error); envelope exp(-zeta w t)/sqrt(1-z^2) = 2e-9 at 6 s
    assert abs(x[-1] - 1) < 1e-8


def test_closed_loop_with_inflow_lag():
    # plant: C_T = J th - (sigma a / 4) lam (blade element, hover);  inflow (Pitt-Peters in time, linearised):
    # (M11 / Omega) lam' = C_T - 4 lam_h lam.  Hover C_T/sigma = 0.06: lam_h = sqrt(C_T/2) = 0.0553.
    # Quasi-static inflow cuts the slope by g_J = 4 lam_h / (4 lam_h + sigma a / 4) = 0.602 -> omega_c = 4.91,
    # zeta_c = 0.68 (the law's design point, about 5 rad/s and damping 0.7, docs/control.md). With the lag the dominant pair is
    # 5.13 rad/s, damping 0.79, and an inflow pole at -15.8 1/s.
    ct_h = 0.06 * SIG
    lam_h = math.sqrt(ct_h / 2)
    k = SIG * A_LIFT / 4
    gJ = 4 * lam_h / (4 * lam_h + k)
    assert gJ == pytest.approx(0.6023, rel=1e-3)
    Acl = np.array([
        [0.0, 1.0, 0.0],
        [-K * OM / TAU, -1.0 / TAU, K * OM * k / (J0 * TAU)],
        [OM / M11 * J0, 0.0, -OM / M11 * (4 * lam_h + k)],
    ])
    ev = np.linalg.eigvals(Acl)
    pair = ev[np.argmax(ev.imag)]
    wn, zeta = abs(pair), -pair.real / abs(pair)
    assert wn == pytest.approx(5.134, rel=1e-3) and zeta == pytest.approx(0.794, rel=1e-3)
    assert wn == pytest.approx(math.sqrt(K * OM * gJ / TAU), rel=0.06)  # quasi-static estimate within 6 %
    assert zeta == pytest.approx(1 / (2 * math.sqrt(K * OM * gJ * TAU)), rel=0.2)  # and damping within 20 %
    # the kernel in the loop (perturbations about trim; C_T* steps by 0.001) follows the linear model exactly
    dct = 1e-3

    def rhs(t, x):
        th, thd, lam = x
        ct = J0 * th - k * lam
        a = collective_accel(th, thd, ct, dct, 0.0, OM, LAW._replace(theta_min=-1.0, theta_max=1.0))[0]
        return [thd, a, OM / M11 * (ct - 4 * lam_h * lam)]

    t = np.linspace(0.0, 4.0, 401)
    sol = solve_ivp(rhs, (0.0, 4.0), [0.0, 0.0, 0.0], t_eval=t, rtol=1e-11, atol=1e-14, method="DOP853")
    b = np.array([0.0, K * OM * dct / (J0 * TAU), 0.0])
    x_ss = -np.linalg.solve(Acl, b)
    lin = np.array([x_ss - expm(Acl * ti) @ x_ss for ti in t]).T
    assert np.max(np.abs(sol.y - lin)) < 1e-6 * np.max(np.abs(lin))
    ct = J0 * sol.y[0] - k * sol.y[2]
    assert ct[-1] == pytest.approx(dct, rel=1e-6)  # converges: error ~ exp(-4.08 * 4) = 8e-8


def test_unreachable_command_soft_stop_and_anti_windup():
    # command twice what theta_max gives: theta0 rises to the upper limit, never crosses it, the rate dies
    # out, the flag says so; after the command drops (t = 2 s) the collective leaves the limit at once.
    def cmd(t):
        return 2 * J0 * TH_MAX if t < 2.0 else J0 * 0.2

    def rhs(t, x):
        return [x[1], collective_accel(x[0], x[1], J0 * x[0], cmd(t), 0.0, OM, LAW)[0]]

    t = np.linspace(0.0, 4.0, 8001)
    sol = solve_ivp(rhs, (0.0, 4.0), [0.1, 0.0], t_eval=t, max_step=1e-3, rtol=1e-10, atol=1e-12)
    th, thd = sol.y
    assert np.all(th < TH_MAX) and np.all(th > TH_MIN)
    i2 = np.searchsorted(t, 2.0) - 1
    assert TH_MAX - th[i2] < 1e-3  # within 0.06 deg of the stop after 2 s
    assert 0.0 <= thd[i2] < (TH_MAX - th[i2]) / TAU_STOP * (1 + 1e-6)  # rate bound: dist / TAU_STOP
    assert collective_accel(th[i2], thd[i2], J0 * th[i2], 2 * J0 * TH_MAX, 0.0, OM, LAW)[1] == 1
    # anti-windup: 0.1 s after the drop the collective is already moving down and has left the stop by > 1 deg
    j = np.searchsorted(t, 2.1)
    assert thd[j] < 0.0 and TH_MAX - th[j] > math.radians(1.0)
    # and it converges to the new command like the free loop
    assert th[-1] == pytest.approx(0.2, abs=1e-3)


def test_stalled_rotor_sits_at_limit_without_leaving_range():
    # thrust peaks at 20 deg and falls beyond (blade stall); a command above the peak drives the law the
    # wrong way past it, up to theta_max, where the soft stop holds it (flag +1) -- inside the range
    th_pk = math.radians(20.0)

    def ct_of(th):
        # slope (pi/2) J0 at 0, peak J0 th_pk at th_pk, zero from 2 th_pk on
        return J0 * th_pk * math.sin(0.5 * math.pi * min(th, 2 * th_pk) / th_pk)

    def rhs(t, x):
        return [x[1], collective_accel(x[0], x[1], ct_of(x[0]), 1.2 * J0 * th_pk, 0.0, OM, LAW)[0]]

    sol = solve_ivp(rhs, (0.0, 6.0), [0.1, 0.0], max_step=2e-3, rtol=1e-9, atol=1e-12)
    th, thd = sol.y
    assert np.all(th < TH_MAX) and np.all(th > TH_MIN)
    assert TH_MAX - th[-1] < 1e-4
    assert collective_accel(th[-1], thd[-1], ct_of(th[-1]), 1.2 * J0 * th_pk, 0.0, OM, LAW)[1] == 1


def test_started_outside_range_is_driven_back():
    a, flag = collective_accel(TH_MAX + 0.01, 0.0, 0.0, 1.0, 0.0, OM, LAW)
    assert flag == 1 and a < 0.0
    a, flag = collective_accel(TH_MIN - 0.01, 0.0, 0.0, -1.0, 0.0, OM, LAW)
    assert flag == -1 and a > 0.0


@settings(max_examples=25, deadline=None)
@given(
    th0=st.floats(TH_MIN + 1e-3, TH_MAX - 1e-3),
    rate=st.floats(-1.0, 1.0),
    ct_cmd=st.floats(-0.02, 0.08),
    mu=st.floats(0.0, 0.5),
)
def test_never_leaves_range(th0, rate, ct_cmd, mu):
    # any start that respects the rate bound |rate toward a stop| <= distance / TAU_STOP stays inside
    thd0 = rate * min(TH_MAX - th0, th0 - TH_MIN) / TAU_STOP
    J = collective_thrust_slope(mu, SIG, A_LIFT)

    def rhs(t, x):
        return [x[1], collective_accel(x[0], x[1], J * x[0], ct_cmd, mu, OM, LAW)[0]]

    sol = solve_ivp(rhs, (0.0, 3.0), [th0, thd0], max_step=5e-3, rtol=1e-9, atol=1e-12)
    assert np.all(sol.y[0] <= TH_MAX) and np.all(sol.y[0] >= TH_MIN)
