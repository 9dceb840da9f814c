"""Schedules: end values, derivatives vs finite differences, continuity at the joins, spin-up integral."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from tiltwing.control.schedules import (
    altitude_command,
    ramp_constant_rate,
    smooth_step,
    spin_up_azimuth,
)

TILT_END = math.radians(85.0)
H = 200 * 0.3048

# (name, function of t returning (y, y', y''), joins, t range): the paper's flight path (Table 1)
SCHEDULES = [
    ("smooth_step", lambda t: smooth_step(t, 6.0, 10.0), (6.0, 10.0), (5.0, 11.0)),
    ("tilt", lambda t: ramp_constant_rate(t, 12.0, 26.0, 0.0, TILT_END, 2.0), (12.0, 14.0, 24.0, 26.0), (11.0, 27.0)),
    ("tilt_s_curve", lambda t: ramp_constant_rate(t, 12.0, 26.0, 0.0, TILT_END, 7.0), (12.0, 19.0, 26.0), (11.0, 27.0)),
    ("spin_up", lambda t: spin_up_azimuth(t, 1.0, 5.0, 40.0, 0.3), (1.0, 5.0), (0.0, 7.0)),
    ("altitude", lambda t: altitude_command(t, 6.0, 10.0, H), (6.0, 10.0), (5.0, 11.0)),
]


def test_end_values():
    assert smooth_step(6.0, 6.0, 10.0) == (0.0, 0.0, 0.0)
    assert smooth_step(10.0, 6.0, 10.0) == (1.0, 0.0, 0.0)
    assert smooth_step(8.0, 6.0, 10.0) == pytest.approx((0.5, 1.875 / 4.0, 0.0), abs=1e-15)
    assert ramp_constant_rate(12.0, 12.0, 26.0, 0.0, TILT_END, 2.0) == (0.0, 0.0, 0.0)
    assert ramp_constant_rate(26.0, 12.0, 26.0, 0.0, TILT_END, 2.0) == (TILT_END, 0.0, 0.0)
    y, yd, ydd = ramp_constant_rate(19.0, 12.0, 26.0, 0.0, TILT_END, 2.0)
    # constant rate r = 85 deg / (14 - 2) s = 7.0833 deg/s; at mid-ramp y = 42.5 deg by symmetry
    assert math.degrees(yd) == pytest.approx(85.0 / 12.0, rel=1e-14)
    assert math.degrees(y) == pytest.approx(42.5, rel=1e-14)
    assert ydd == 0.0
    # spin-up: Omega_f at the end, psi = psi0 + Omega_f (t1 - t0)/2, then grows at Omega_f
    assert spin_up_azimuth(5.0, 1.0, 5.0, 40.0, 0.3) == pytest.approx((0.3 + 80.0, 40.0, 0.0), rel=1e-15)
    assert spin_up_azimuth(6.0, 1.0, 5.0, 40.0, 0.3) == pytest.approx((0.3 + 120.0, 40.0, 0.0), rel=1e-15)
    assert spin_up_azimuth(0.5, 1.0, 5.0, 40.0, 0.3) == (0.3, 0.0, 0.0)
    assert altitude_command(10.0, 6.0, 10.0, H) == (H, 0.0, 0.0)
    # degenerate interval: a step, no division by zero
    assert smooth_step(1.0, 1.0, 1.0) == (1.0, 0.0, 0.0)
    assert ramp_constant_rate(0.0, 1.0, 1.0, 2.0, 3.0, 0.5) == (2.0, 0.0, 0.0)


def test_constant_rate_tilt_is_gentler_than_quintic():
    # peak tilt rate: constant-rate ramp r = D/(T - t_b) vs quintic 1.875 D / T (reference-aircraft.md)
    T, D, tb = 14.0, TILT_END, 2.0
    ts = np.linspace(12.0, 26.0, 2801)
    peak_ramp = max(ramp_constant_rate(t, 12.0, 26.0, 0.0, D, tb)[1] for t in ts)
    peak_quintic = max(D * smooth_step(t, 12.0, 26.0)[1] for t in ts)
    assert peak_ramp == pytest.approx(D / (T - tb), rel=1e-12)
    assert peak_quintic == pytest.approx(1.875 * D / T, rel=1e-12)
    assert peak_ramp / peak_quintic == pytest.approx(14.0 / (12.0 * 1.875), rel=1e-12)  # 0.622
    # peak angular acceleration 1.875 r / t_b
    peak_acc = max(abs(ramp_constant_rate(t, 12.0, 26.0, 0.0, D, tb)[2]) for t in ts)
    assert peak_acc == pytest.approx(1.875 * D / (T - tb) / tb, rel=1e-12)


@pytest.mark.parametrize("name, f, joins, span", SCHEDULES, ids=[s[0] for s in SCHEDULES])
def test_derivatives_match_finite_differences(name, f, joins, span):
    # central differences with h = 1e-4 s: truncation error ~ h^2 |y'''| / 6 ~ 1e-8 of the derivative's scale;
    # round-off ~ eps |y| / h ~ 1e-11 (psi ~ 100 rad: ~ 2e-10). Points closer than 2h to a join are skipped
    # (there a C2 function's third derivative jumps and the central difference of y'' is only O(h)).
    h = 1e-4
    ts = np.linspace(span[0], span[1], 1201)
    ts = [t for t in ts if min(abs(t - j) for j in joins) > 2 * h]
    v = np.array([f(t) for t in ts])
    vp = np.array([f(t + h) for t in ts])
    vm = np.array([f(t - h) for t in ts])
    d1 = (vp[:, 0] - vm[:, 0]) / (2 * h)
    d2 = (vp[:, 1] - vm[:, 1]) / (2 * h)
    s1 = np.max(np.abs(v[:, 1]))
    s2 = np.max(np.abs(v[:, 2]))
    assert np.max(np.abs(d1 - v[:, 1])) <= 1e-6 * s1
    assert np.max(np.abs(d2 - v[:, 2])) <= 1e-6 * s2


@pytest.mark.parametrize("name, f, joins, span", SCHEDULES, ids=[s[0] for s in SCHEDULES])
def test_continuity_at_joins(name, f, joins, span):
    # value, first and second derivative continuous: jumps over +-eps bounded by (next derivative) * 2 eps
    eps = 1e-9
    scale = np.max(np.abs([f(t) for t in np.linspace(*span, 401)]), axis=0)
    for j in joins:
        a = np.array(f(j - eps))
        b = np.array(f(j + eps))
        assert np.all(np.abs(b - a) <= 1e-7 * scale + 1e-12)


def test_tilt_is_c3():
    # the rate follows a quintic step, so the third derivative (FD of y'') is continuous at the joins
    f = lambda t: ramp_constant_rate(t, 12.0, 26.0, 0.0, TILT_END, 2.0)[2]
    h = 1e-6
    for j in (12.0, 14.0, 24.0, 26.0):
        left = (f(j - h) - f(j - 2 * h)) / h
        right = (f(j + 2 * h) - f(j + h)) / h
        # one-sided differences: error ~ h |y''''| ~ 1e-6 (y'''' = r S'''/t_b^3 <= 0.8 rad/s^4). A merely C2
        # ramp (cubic rate blend) would jump here by 6 r / t_b^2 = 0.19 rad/s^3, so 1e-4 discriminates.
        assert abs(left - right) < 1e-4


def test_spin_up_psi_is_integral_of_omega():
    t0, t1, wf, psi0 = 1.0, 5.0, 40.0, 0.3
    for t in (1.7, 3.0, 4.9, 5.0, 6.5):
        q, err = quad(lambda s: spin_up_azimuth(s, t0, t1, wf, psi0)[1], 0.0, t, points=[t0, t1], epsabs=1e-13, epsrel=1e-13)
        assert spin_up_azimuth(t, t0, t1, wf, psi0)[0] == pytest.approx(psi0 + q, rel=1e-12)
        # and Omega_dot is the derivative of Omega (quadrature of Omega_dot gives Omega)
        q2, _ = quad(lambda s: spin_up_azimuth(s, t0, t1, wf, psi0)[2], 0.0, t, points=[t0, t1], epsabs=1e-13)
        assert spin_up_azimuth(t, t0, t1, wf, psi0)[1] == pytest.approx(q2, rel=1e-10, abs=1e-12)


def test_altitude_command_peak_acceleration():
    # quintic: peak acceleration (10/sqrt 3) h/T^2 = 21.99 m/s^2 (2.24 g) for 200 ft in 4 s
    ts = np.linspace(6.0, 10.0, 4001)
    peak = max(altitude_command(t, 6.0, 10.0, H)[2] for t in ts)
    assert peak == pytest.approx(10 / math.sqrt(3) * H / 16, rel=1e-6)
    assert peak == pytest.approx(21.995, rel=1e-4)
