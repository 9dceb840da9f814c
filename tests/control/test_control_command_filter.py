"""Speed-command filter: no jump, no overshoot, acceleration never beyond a_max, linear limit."""

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.integrate import solve_ivp

from tiltwing.control.command_filter import A_MAX_DEFAULT, OMEGA_DEFAULT, ZETA_DEFAULT, speed_command_rate

KT = 0.514444


def _run(U0, Ud0, Ut, omega=OMEGA_DEFAULT, zeta=ZETA_DEFAULT, a_max=A_MAX_DEFAULT, t_end=30.0, n=6001):
    f = lambda t, x: speed_command_rate(x[0], x[1], Ut, omega, zeta, a_max)
    t = np.linspace(0.0, t_end, n)
    sol = solve_ivp(f, (0.0, t_end), [U0, Ud0], t_eval=t, method="DOP853", rtol=1e-11, atol=1e-12)
    return t, sol.y[0], sol.y[1]


def test_default_values():
    assert A_MAX_DEFAULT == pytest.approx(2.941995, rel=1e-6)  # 0.3 g


@pytest.mark.parametrize("U0, Ut", [(115 * KT, 200 * KT), (200 * KT, 115 * KT)])
def test_large_step_rate_limited_no_overshoot(U0, Ut):
    t, U, Ud = _run(U0, 0.0, Ut)
    step = Ut - U0
    # no jump: starting from rest the command's rate starts at 0 and the state is continuous
    assert speed_command_rate(U0, 0.0, Ut, OMEGA_DEFAULT, ZETA_DEFAULT, A_MAX_DEFAULT)[0] == 0.0
    # overshoot: none in exact arithmetic for zeta = 1; bound 1e-6 of the step (integration error ~1e-10)
    assert np.max((U - Ut) * math.copysign(1.0, step)) <= 1e-6 * abs(step)
    # the commanded acceleration never exceeds a_max (requirement: by no more than 1 %)
    assert np.max(np.abs(Ud)) <= A_MAX_DEFAULT * 1.01
    assert np.max(np.abs(Ud)) <= A_MAX_DEFAULT * (1 + 1e-9)
    # and it is actually used: the middle of the manoeuvre runs at > 99.9 % of a_max
    assert np.max(np.abs(Ud)) >= 0.999 * A_MAX_DEFAULT
    # time to reach within 1 % of the step: |step|/a_max = 14.9 s plus the smooth ends (~0.7 s)
    t99 = t[np.argmax(np.abs(U - Ut) < 0.01 * abs(step))]
    assert abs(step) / A_MAX_DEFAULT < t99 < abs(step) / A_MAX_DEFAULT + 1.5
    assert abs(U[-1] - Ut) < 1e-6 * abs(step)


def test_jerk_bound():
    # |dU_c_dot/dt| <= 2 zeta omega (a_max + |U_c_dot|) <= 4 zeta omega a_max
    for Ud in np.linspace(-A_MAX_DEFAULT, A_MAX_DEFAULT, 21):
        for e in (-100.0, -1.0, 0.0, 1.0, 100.0):
            j = speed_command_rate(100.0, Ud, 100.0 + e, 2.0, 1.0, A_MAX_DEFAULT)[1]
            assert abs(j) <= 4 * 1.0 * 2.0 * A_MAX_DEFAULT * (1 + 1e-15)


def test_small_step_is_linear_second_order():
    # error 0.05 m/s: tanh argument omega e / (2 zeta a_max) = 0.017, tanh relative error ~1e-4, so the
    # response is the critically damped e(t) = e0 (1 + omega t) exp(-omega t) to ~1e-4 of e0
    e0, om = 0.05, 2.0
    t, U, _ = _run(100.0, 0.0, 100.0 + e0, omega=om, zeta=1.0, t_end=6.0, n=601)
    e_lin = e0 * (1 + om * t) * np.exp(-om * t)
    assert np.max(np.abs((100.0 + e0 - U) - e_lin)) <= 1e-3 * e0


@settings(max_examples=25, deadline=None)
@given(
    U0=st.floats(40.0, 110.0),
    Ut=st.floats(40.0, 110.0),
    r=st.floats(-1.0, 1.0),
)
def test_acceleration_bound_from_any_admissible_start(U0, Ut, r):
    # invariance: |U_c_dot(0)| <= a_max implies |U_c_dot(t)| <= a_max for all t
    # (tolerance 1e-7: integration error when starting exactly on the bound, r = +-1)
    _, _, Ud = _run(U0, r * A_MAX_DEFAULT, Ut, t_end=25.0, n=501)
    assert np.max(np.abs(Ud)) <= A_MAX_DEFAULT * (1 + 1e-7)
