"""Schedules: end values, derivatives vs finite differences, continuity class at the joins, spin-up integral.

The flown tilt and climb (ramp_two_rate, altitude_command_double_s) are in test_schedules_flown.py; here the
quintic step, the constant-rate ramp (the tilt when no knee is given), the spin-up and the quintic altitude
command, at the shipped flight's times and values (paper_flight.toml).

References: the specified quintic S(s) = 10 s^3 - 15 s^4 + 6 s^5 (its derivative maxima from
numpy.polynomial, in test_schedules_flown), central differences with their truncation bound h^2/6 sup|f'''|,
one-sided difference stencils on each side of a join, quadrature.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad
from test_schedules_flown import C_ONE_SIDED, S1_MAX, S2_MAX, S3_END, S4_MAX, junctions, one_sided

from tiltwing.config import load_scenario
from tiltwing.control.schedules import (
    altitude_command,
    ramp_constant_rate,
    smooth_step,
    spin_up_azimuth,
)

SC = load_scenario()  # the shipped flight: spin-up 1-5 s to 40 rad/s, climb 6-10 s to 200 ft,
TILT_END = SC.conversion.tilt_rad  # conversion 12-26 s to 85 deg with 2 s blends
H = SC.climb.altitude_m
OMEGA_F = SC.spin_up.rotor_speed_rad_s


def rate_profile(t_up, t_down, L, r, span, f):
    """A schedule whose RATE is r S((t - t_up)/L) and comes back down from t_down: y is C3 and y'''' jumps
    by +60 r/L^3 at the start and -60 r/L^3 at the end of each blend (they add where two blends touch).
    sup|y^(n)|, n = 1..4: r, r S'max/L, r S''max/L^2, 60 r/L^3."""
    J = S3_END * r / L ** 3
    blends = [(t_up, L, J)] + ([(t_down, L, -J)] if t_down is not None else [])
    return dict(f=f, blends=blends, k=4, span=span,
                sup=abs(r) * np.array([1.0, S1_MAX / L, S2_MAX / L ** 2, S3_END / L ** 3]))


def position_profile(t0, t1, a, span, f):
    """y = a S((t - t0)/T): C2; y''' jumps by +-60 a/T^3 at the ends (module docstring).
    sup|y^(n)|, n = 1..4: a S'max/T, a S''max/T^2, 60 a/T^3, 360 a/T^4."""
    T = t1 - t0
    return dict(f=f, blends=[(t0, T, S3_END * a / T ** 3)], k=3, span=span,
                sup=abs(a) * np.array([S1_MAX / T, S2_MAX / T ** 2, S3_END / T ** 3, S4_MAX / T ** 4]))


# The constant-rate ramp covers r tb/2 in each end blend, so r (T - tb) = D: r = 85 deg/12 s (tb = 2 s) and
# 85 deg/7 s (tb = T/2, an S-curve whose two blends touch at 19 s). The spin-up's rate is Omega_f S.
SCHEDULES = {
    "smooth_step": position_profile(6.0, 10.0, 1.0, (5.0, 11.0), lambda t: smooth_step(t, 6.0, 10.0)),
    "tilt": rate_profile(12.0, 24.0, 2.0, TILT_END / 12.0, (11.0, 27.0),
                         lambda t: ramp_constant_rate(t, 12.0, 26.0, 0.0, TILT_END, 2.0)),
    "tilt_s_curve": rate_profile(12.0, 19.0, 7.0, TILT_END / 7.0, (11.0, 27.0),
                                 lambda t: ramp_constant_rate(t, 12.0, 26.0, 0.0, TILT_END, 7.0)),
    "spin_up": rate_profile(1.0, None, 4.0, OMEGA_F, (0.0, 7.0), lambda t: spin_up_azimuth(t, 1.0, 5.0, OMEGA_F, 0.3)),
    "altitude": position_profile(6.0, 10.0, H, (5.0, 11.0), lambda t: altitude_command(t, 6.0, 10.0, H)),
}


def test_shipped_values():
    assert (SC.spin_up.start_s, SC.spin_up.end_s, OMEGA_F) == (1.0, 5.0, 40.0)
    assert (SC.climb.start_s, SC.climb.end_s) == (6.0, 10.0) and H == pytest.approx(60.96, rel=1e-15)
    assert (SC.conversion.start_s, SC.conversion.end_s, SC.conversion.ramp_blend_s) == (12.0, 26.0, 2.0)
    assert math.degrees(TILT_END) == pytest.approx(85.0, rel=1e-15)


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
    # spin-up: Omega_f at the end, psi = psi0 + Omega_f (t1 - t0)/2 (the quintic's mean is 1/2), then grows
    # at Omega_f
    assert spin_up_azimuth(5.0, 1.0, 5.0, 40.0, 0.3) == pytest.approx((0.3 + 80.0, 40.0, 0.0), rel=1e-15)
    assert spin_up_azimuth(6.0, 1.0, 5.0, 40.0, 0.3) == pytest.approx((0.3 + 120.0, 40.0, 0.0), rel=1e-15)
    assert spin_up_azimuth(0.5, 1.0, 5.0, 40.0, 0.3) == (0.3, 0.0, 0.0)
    assert altitude_command(10.0, 6.0, 10.0, H) == (H, 0.0, 0.0)
    # degenerate interval: a step, no division by zero
    assert smooth_step(1.0, 1.0, 1.0) == (1.0, 0.0, 0.0)
    assert ramp_constant_rate(0.0, 1.0, 1.0, 2.0, 3.0, 0.5) == (2.0, 0.0, 0.0)


def test_constant_rate_tilt_is_gentler_than_quintic():
    # peak tilt rate: constant-rate ramp r = D/(T - t_b) (each end blend covers r t_b/2) vs quintic 1.875 D/T
    # (S'(1/2) = 15/8); both maxima lie on the grid (mid-ramp), so equal to round-off
    T, D, tb = 14.0, TILT_END, 2.0
    ts = np.linspace(12.0, 26.0, 2801)
    peak_ramp = max(ramp_constant_rate(t, 12.0, 26.0, 0.0, D, tb)[1] for t in ts)
    peak_quintic = max(D * smooth_step(t, 12.0, 26.0)[1] for t in ts)
    assert peak_ramp == pytest.approx(D / (T - tb), rel=1e-14)
    assert peak_quintic == pytest.approx(1.875 * D / T, rel=1e-14)
    assert peak_ramp / peak_quintic == pytest.approx(14.0 / (12.0 * 1.875), rel=1e-14)  # 0.622
    # peak angular acceleration 1.875 r / t_b (centre of the blends, 13 s and 25 s, on the grid)
    peak_acc = max(abs(ramp_constant_rate(t, 12.0, 26.0, 0.0, D, tb)[2]) for t in ts)
    assert peak_acc == pytest.approx(1.875 * D / (T - tb) / tb, rel=1e-14)


@pytest.mark.parametrize("name", SCHEDULES)
def test_derivatives_match_finite_differences(name):
    # Central differences, h = 1e-4 s: error <= h^2/6 sup|f'''|, i.e. h^2/6 sup|y'''| for y' and
    # h^2/6 sup|y''''| for y''. For the C2 quintics (k = 3) the second bound needs y''' continuous on the
    # stencil, so points within h of a join are skipped there. Measured: equal to the bound to 3 digits in
    # every case (e.g. spin-up 2.42e-8 rad/s and 6.25e-8 rad/s^2, the sup is attained on the grid); tolerance
    # 3 x the bound, plus round-off eps |y| / h (psi ~ 120 rad: 3e-10).
    s = SCHEDULES[name]
    f, k = s["f"], s["k"]
    joins = list(junctions(s["blends"]))
    h = 1e-4
    ts = np.linspace(*s["span"], 1201)
    v, vp, vm = (np.array([f(t + d) for t in ts]) for d in (0.0, h, -h))
    roundoff = 1e-15 * np.abs(v[:, 0]).max() / h + 1e-15 * np.abs(v[:, 1]).max() / h
    d1 = np.abs((vp[:, 0] - vm[:, 0]) / (2 * h) - v[:, 1])
    d2 = np.abs((vp[:, 1] - vm[:, 1]) / (2 * h) - v[:, 2])
    if k == 3:
        d2 = d2[[min(abs(t - j) for j in joins) > 1.01 * h for t in ts]]
    assert d1.max() <= 3 * h * h / 6 * s["sup"][2] + roundoff
    assert d2.max() <= 3 * h * h / 6 * s["sup"][3] + roundoff


@pytest.mark.parametrize("name", SCHEDULES)
def test_continuity_class_at_joins(name):
    # y is C^(k-1) and no more: y, y', y'' (and y''' when k = 4) do not jump, y^(k) jumps by the stated
    # +-60 c/L^3 (quintic position, k = 3: module docstring "+-60/(t1-t0)^3"; quintic rate, k = 4).
    # Values: over +-eps they change by <= 2 eps sup|next derivative| (measured: equal on a plateau); tol 3 x.
    # Derivatives, from one-sided stencils of the returned y'' on each side (h = 1e-3 s, second order):
    # * y''' (k = 4): the two estimates differ by the stencil error C_1 h^2 |y^(5)| <= h^2/3 * 6 |J|/L
    #   (measured 1.24e-6 rad/s^3 at 12 s for the tilt, bound 1.25e-6); tolerance 3 x. A C2 ramp would jump
    #   by O(r/L^2) = 0.03 rad/s^3 there.
    # * y^(k) jumps by J = 60 c/L^3: stencil error C h^2 |y^(k+2)| = C 12 h^2/L^2 relative (S^(5) = 720 =
    #   12 S'''(0)), 4 h^2/L^2 for k = 3 and 11 h^2/L^2 for k = 4 (measured 2.75e-6 for the tilt); tol 3 x.
    s = SCHEDULES[name]
    k = s["k"]
    f = lambda t: np.array(s["f"](t))
    a = lambda t: f(t)[2]
    h, eps = 1e-3, 1e-9
    for j, parts in junctions(s["blends"]).items():
        assert np.all(np.abs(f(j + eps) - f(j - eps)) <= 3 * 2 * eps * s["sup"][:3] + 1e-15 * abs(f(j)[0])), j
        if k == 4:
            jump3 = one_sided(a, j, 1, h, +1) - one_sided(a, j, 1, h, -1)
            assert abs(jump3) <= 3 * sum(C_ONE_SIDED[1] * h * h * 6 * abs(J) / L for _, L, J in parts), (j, jump3)
        jump_k = one_sided(a, j, k - 2, h, +1) - one_sided(a, j, k - 2, h, -1)
        expected = sum(sign * J for sign, _, J in parts)
        tol = 3 * sum(C_ONE_SIDED[k - 2] * 12 * h * h / L ** 2 * abs(J) for _, L, J in parts)
        assert jump_k == pytest.approx(expected, abs=tol), (j, jump_k, expected)


def test_spin_up_psi_is_integral_of_omega():
    # quadrature (exact for the polynomial pieces, split at the joins); measured: psi to 2.2e-16 relative,
    # Omega to 1.4e-14 rad/s (of 40); tolerance ~5 x
    t0, t1, wf, psi0 = 1.0, 5.0, OMEGA_F, 0.3
    for t in (1.7, 3.0, 4.9, 5.0, 6.5):
        q, err = quad(lambda s: spin_up_azimuth(s, t0, t1, wf, psi0)[1], 0.0, t, points=[t0, t1], epsabs=1e-13, epsrel=1e-13)
        assert spin_up_azimuth(t, t0, t1, wf, psi0)[0] == pytest.approx(psi0 + q, rel=1e-15)
        # and Omega_dot is the derivative of Omega (quadrature of Omega_dot gives Omega)
        q2, _ = quad(lambda s: spin_up_azimuth(s, t0, t1, wf, psi0)[2], 0.0, t, points=[t0, t1], epsabs=1e-13)
        assert spin_up_azimuth(t, t0, t1, wf, psi0)[1] == pytest.approx(q2, abs=1e-13)


def test_altitude_command_peak_acceleration():
    # quintic: peak acceleration (10/sqrt 3) h/T^2 = 21.99 m/s^2 (2.24 g) for 200 ft in 4 s, at
    # s = 1/2 - sqrt(3)/6; the 1 ms grid misses it by <= 0.5 ms, a relative error (1/2)(dt/T)^2 |S''''/S''|
    # = 2.8e-7 (measured 2.7e-7); tolerance 1e-6. (The flight uses the double-S command instead, 17.6 m/s^2.)
    ts = np.linspace(6.0, 10.0, 4001)
    peak = max(altitude_command(t, 6.0, 10.0, H)[2] for t in ts)
    assert peak == pytest.approx(10 / math.sqrt(3) * H / 16, rel=1e-6)
    assert peak == pytest.approx(21.995, rel=1e-4)
