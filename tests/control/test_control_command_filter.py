"""Speed-command filter: analytic linear responses, the saturated (rate-limited) response, no overshoot,
acceleration never beyond a_max, jerk bound; at the defaults (0.3 g) and the shipped flight's 0.8 g.

References: the linear second-order filter's step responses (critically damped, under- and overdamped) in
closed form; in saturation the first-order lag U_c_dot = a_max (1 - exp(-2 zeta omega t)) with a rigorous
error bound; the filter's own invariants (rate limit, jerk bound) as bounds.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.integrate import solve_ivp

from tiltwing.config import load_scenario
from tiltwing.control.command_filter import speed_command_rate
from tiltwing.model import SPEED_FILTER_OMEGA as OMEGA_DEFAULT, SPEED_FILTER_ZETA as ZETA_DEFAULT

A_MAX_DEFAULT = 0.3 * 9.80665  # m/s^2: a slower command than the flight's 0.8 g (A_MAX_FLOWN)

KT = 0.514444
SC = load_scenario()
A_MAX_FLOWN = SC.cruise.max_acceleration_m_s2  # 0.8 g (paper_flight.toml)
U_CRUISE = SC.cruise.speed_m_s  # 200 kt
U_SWITCH = 100 * KT  # ~100 kt when the speed law takes over (paper_flight.toml, knee comment)


def _run(U0, Ud0, Ut, omega=OMEGA_DEFAULT, zeta=ZETA_DEFAULT, a_max=A_MAX_DEFAULT, t_end=30.0, n=6001):
    f = lambda t, x: speed_command_rate(x[0], x[1], Ut, omega, zeta, a_max)
    t = np.linspace(0.0, t_end, n)
    sol = solve_ivp(f, (0.0, t_end), [U0, Ud0], t_eval=t, method="DOP853", rtol=1e-11, atol=1e-12)
    return t, sol.y[0], sol.y[1]


def test_default_and_shipped_values():
    assert (OMEGA_DEFAULT, ZETA_DEFAULT) == (2.0, 1.0)  # the flight's filter (model.py)
    assert A_MAX_FLOWN == pytest.approx(0.8 * 9.80665, rel=1e-15)
    assert U_CRUISE == pytest.approx(200 * KT, rel=1e-5)


def linear_error(t, e0, omega, zeta):
    """Error e = U_target - U_c of the linear filter e'' + 2 zeta omega e' + omega^2 e = 0, e(0) = e0, e'(0) = 0."""
    if zeta == 1.0:
        return e0 * (1 + omega * t) * np.exp(-omega * t)
    if zeta < 1.0:
        wd = omega * math.sqrt(1 - zeta * zeta)
        return e0 * np.exp(-zeta * omega * t) * (np.cos(wd * t) + zeta * omega / wd * np.sin(wd * t))
    s1, s2 = -omega * (zeta - math.sqrt(zeta * zeta - 1)), -omega * (zeta + math.sqrt(zeta * zeta - 1))
    return e0 * (s2 * np.exp(s1 * t) - s1 * np.exp(s2 * t)) / (s2 - s1)


@pytest.mark.parametrize("zeta", [0.5, 1.0, 2.0])
def test_small_step_is_the_linear_second_order_filter(zeta):
    # tanh argument x = omega e / (2 zeta a_max) = 0.017 (e0 = 0.05 zeta m/s at the default 0.3 g): the
    # forcing's relative error is x^2/3 ~ 1e-4, so the response is the linear one to ~1e-4 of e0 (measured
    # 2.9e-5 for zeta = 1); tolerance 1e-4. The residual is the tanh nonlinearity alone: at a 10 x smaller
    # step it is 100 x smaller (measured ratio 100.0, integration error ~1e-10 of e0).
    om = OMEGA_DEFAULT
    errs = []
    for e0 in (0.05 * zeta, 0.005 * zeta):
        t, U, _ = _run(100.0, 0.0, 100.0 + e0, omega=om, zeta=zeta, t_end=6.0, n=601)
        errs.append(np.max(np.abs((100.0 + e0 - U) - linear_error(t, e0, om, zeta))) / e0)
    assert errs[0] <= 1e-4
    assert errs[0] / errs[1] == pytest.approx(100.0, rel=0.02)


@pytest.mark.parametrize("U0, Ut, a_max", [(115 * KT, 200 * KT, A_MAX_DEFAULT), (200 * KT, 115 * KT, A_MAX_DEFAULT),
                                           (U_SWITCH, U_CRUISE, A_MAX_FLOWN)], ids=["up_0.3g", "down_0.3g", "flown_0.8g"])
def test_large_step_rate_limited_no_overshoot(U0, Ut, a_max):
    t, U, Ud = _run(U0, 0.0, Ut, a_max=a_max)
    step = Ut - U0
    sgn = math.copysign(1.0, step)
    # no jump: starting from rest the command's rate starts at 0 and the state is continuous
    assert speed_command_rate(U0, 0.0, Ut, OMEGA_DEFAULT, ZETA_DEFAULT, a_max)[0] == 0.0
    # overshoot: none in exact arithmetic for zeta = 1; bound 1e-6 of the step (integration error ~1e-10)
    assert np.max((U - Ut) * sgn) <= 1e-6 * abs(step)
    # the commanded acceleration never exceeds a_max (integration error ~1e-11 relative) and is used: the
    # middle of the manoeuvre runs at > 99.9 % of it (measured 99.974 % for the flown case)
    assert np.max(np.abs(Ud)) <= a_max * (1 + 1e-9)
    assert np.max(np.abs(Ud)) >= 0.999 * a_max
    # saturated phase: while tanh(omega e/(2 zeta a_max)) > 1 - d, U_c_dot is the first-order lag of a_max,
    # a_max (1 - exp(-k t)), k = 2 zeta omega, to within a_max d (the lag of a signal within a_max d of a_max);
    # U_c to within a_max d t. Measured 3.3e-5 a_max against d = 4.9e-5 over the first 1.5 s (flown case).
    k = 2 * ZETA_DEFAULT * OMEGA_DEFAULT
    d = 1 - np.tanh(OMEGA_DEFAULT * np.abs(Ut - U) / (2 * ZETA_DEFAULT * a_max))
    sat = np.maximum.accumulate(d) < 1e-3
    Ud_lag = sgn * a_max * (1 - np.exp(-k * t))
    U_lag = U0 + sgn * a_max * (t - (1 - np.exp(-k * t)) / k)
    bound = a_max * np.maximum.accumulate(d)
    assert sat[:100].all()  # saturated for the first second at least
    assert np.all(np.abs(Ud - Ud_lag)[sat] <= bound[sat] + 1e-9 * a_max)
    assert np.all(np.abs(U - U_lag)[sat] <= (bound * t)[sat] + 1e-9 * abs(step))
    # linear tail: from the first time t_s with |x| = omega |e|/(2 zeta a_max) < 0.05 the filter is linear to
    # a relative forcing error x^2/3, so e follows the critically damped (e_s + (e_s' + omega e_s) tau)
    # exp(-omega tau) from that state. Measured 1.1e-4 |e_s| = x^2/7 (all three cases); tolerance x^2/2.
    x = OMEGA_DEFAULT * (Ut - U) / (2 * ZETA_DEFAULT * a_max)
    i = int(np.argmax(np.abs(x) < 0.05))
    tau = t[i:] - t[i]
    e_s, ed_s = Ut - U[i], -Ud[i]
    e_lin = (e_s + (ed_s + OMEGA_DEFAULT * e_s) * tau) * np.exp(-OMEGA_DEFAULT * tau)
    assert np.abs((Ut - U[i:]) - e_lin).max() <= 0.05 ** 2 / 2 * abs(e_s)
    # |U_c_dot| <= a_max, so covering |step| - |e_s| takes at least that over a_max (measured 1.7 s longer in
    # all three cases: the lag 1/k and the soft approach); settled to 1e-6 of the step by the end
    assert t[i] >= (abs(step) - abs(e_s)) / a_max
    assert abs(U[-1] - Ut) < 1e-6 * abs(step)


@pytest.mark.parametrize("a_max", [A_MAX_DEFAULT, A_MAX_FLOWN])
def test_jerk_bound(a_max):
    # |dU_c_dot/dt| = 2 zeta omega |r_d - U_c_dot| <= 2 zeta omega (a_max + |U_c_dot|) <= 4 zeta omega a_max, and
    # the outer bound is reached (to round-off) when U_c_dot = -a_max against a large positive error
    om, zeta = OMEGA_DEFAULT, ZETA_DEFAULT
    worst = 0.0
    for Ud in np.linspace(-a_max, a_max, 21):
        for e in (-1000.0, -1.0, 0.0, 1.0, 1000.0):  # tanh(omega e/(2 zeta a_max)) = +-1 exactly at 1000 m/s
            j = speed_command_rate(100.0, Ud, 100.0 + e, om, zeta, a_max)[1]
            assert abs(j) <= 2 * zeta * om * (a_max + abs(Ud)) * (1 + 1e-15)
            worst = max(worst, abs(j))
    assert worst == pytest.approx(4 * zeta * om * a_max, rel=1e-14)


@settings(max_examples=25, deadline=None)
@given(
    U0=st.floats(40.0, 110.0),
    Ut=st.floats(40.0, 110.0),
    r=st.floats(-1.0, 1.0),
    flown=st.booleans(),
)
def test_acceleration_bound_from_any_admissible_start(U0, Ut, r, flown):
    # invariance: |U_c_dot(0)| <= a_max implies |U_c_dot(t)| <= a_max for all t
    # (tolerance 1e-7: integration error when starting exactly on the bound, r = +-1)
    a_max = A_MAX_FLOWN if flown else A_MAX_DEFAULT
    _, _, Ud = _run(U0, r * a_max, Ut, a_max=a_max, t_end=25.0, n=501)
    assert np.max(np.abs(Ud)) <= a_max * (1 + 1e-7)
