"""The two schedules the packaged flight flies, against references derived here from their geometry.

ramp_two_rate: the wing tilt (conversion 12 -> 26 s, 0 -> 75 deg at the knee 21 s -> 85 deg, 2 s blends).
altitude_command_double_s: the climb's desired altitude (6 -> 10 s, 200 ft, r = 0.25 s, r_m = 0.6 s).

Independent references (none re-types the kernels' sums of shifted quintic terms):
* the geometry of a constant-rate profile joined by quintic blends: a blend from rate a to rate b over t_b
  covers (a + b) t_b / 2, its first half covers a t_b/2 + (b - a) t_b I_half with I_half = int_0^1/2 S = 5/64;
  this gives the two rates of the tilt as a 2 x 2 linear system in the knee geometry;
* the moment identity of a rest-to-rest motion, y(t1) = int (t1 - t) a(t) dt, which gives the peak climb
  acceleration in closed form;
* central differences, one-sided difference stencils across the junctions, quadrature (scipy.quad);
* the bang-bang lower bound 4 h / T^2 on the peak acceleration of any rest-to-rest motion.
The smooth step S(s) = 10 s^3 - 15 s^4 + 6 s^5 is the specification (module docstring); its moments used
below are computed here with numpy.polynomial, not taken from the module.
"""

import math

import numpy as np
import pytest
from numpy.polynomial import Polynomial
from scipy.integrate import quad

from tiltwing.config import load_scenario
from tiltwing.control.schedules import altitude_command_double_s, ramp_two_rate
from tiltwing.model import CLIMB_REVERSAL_S, CLIMB_TRANSITION_S

G0 = 9.80665
S_POLY = Polynomial([0, 0, 0, 10, -15, 6])  # the specified quintic step on [0, 1]
I_HALF = S_POLY.integ()(0.5)  # int_0^1/2 S = 5/64
# int_0^1 (s - 1/2) (S(s) - H(s - 1/2)) ds = 2 int_0^1/2 (s - 1/2) S ds = -1/56: the first moment of a
# quintic step about a sharp step at its centre
MU = 2 * (Polynomial([-0.5, 1]) * S_POLY).integ()(0.5)
S1_MAX = S_POLY.deriv()(0.5)  # max S' = 15/8
S2_MAX = abs(S_POLY.deriv(2)(0.5 - math.sqrt(3) / 6))  # max |S''| = 10/sqrt 3, at s = 1/2 -+ sqrt(3)/6
S3_END = S_POLY.deriv(3)(0.0)  # S'''(0) = S'''(1) = 60: the jump of the first discontinuous derivative
S4_MAX = abs(S_POLY.deriv(4)(0.0))  # max |S''''| = 360 (at the ends)


def test_quintic_moments():
    assert I_HALF == pytest.approx(5 / 64, rel=1e-15)
    assert MU == pytest.approx(-1 / 56, rel=1e-14)
    assert (S1_MAX, S3_END, S4_MAX) == pytest.approx((15 / 8, 60.0, 360.0), rel=1e-15)
    assert S2_MAX == pytest.approx(10 / math.sqrt(3), rel=1e-14)


# --------------------------------------------------------------------------------------------------------
# The shipped flight (paper_flight.toml via load_scenario, and the model's climb constants)

SC = load_scenario()
CONV, CLIMB = SC.conversion, SC.climb


def test_shipped_values_are_the_paper_flight():
    # the cases below take their arguments from the configuration; pin what they are
    assert (CONV.start_s, CONV.knee_s, CONV.end_s, CONV.ramp_blend_s) == (12.0, 21.0, 26.0, 2.0)
    assert (CONV.knee_tilt_deg, CONV.tilt_deg) == (75.0, 85.0)
    assert (CLIMB.start_s, CLIMB.end_s) == (6.0, 10.0)
    assert CLIMB.altitude_m == pytest.approx(200 * 0.3048, rel=1e-15)
    assert (CLIMB_TRANSITION_S, CLIMB_REVERSAL_S) == (0.25, 0.6)


# (t0, tk, t1, y0, yk, y1, t_blend): the flown tilt (as build_model passes it: y0 = 0, knee, final tilt), a
# slow-then-fast variant, a case whose blend is clipped to (tk - t0)/2 = 1 s, and a reversing one (r2 < 0)
TILT_FLOWN = (CONV.start_s, CONV.knee_s, CONV.end_s, 0.0, CONV.knee_tilt_rad, CONV.tilt_rad, CONV.ramp_blend_s)
TILT_CASES = {
    "flown": TILT_FLOWN,
    "slow_then_fast": (12.0, 16.0, 26.0, 0.0, math.radians(20.0), math.radians(85.0), 2.0),
    "clipped_blend": (0.0, 2.0, 5.0, -1.0, 0.5, 1.0, 3.0),
    "reversing": (0.0, 4.0, 8.0, 0.0, 1.0, 0.5, 1.0),
}
# (t0, t1, h, r, rm): the flown climb, equal transitions, transitions clipped to (t1 - t0)/4 = 1 s, a descent
CLIMB_FLOWN = (CLIMB.start_s, CLIMB.end_s, CLIMB.altitude_m, CLIMB_TRANSITION_S, CLIMB_REVERSAL_S)
CLIMB_CASES = {
    "flown": CLIMB_FLOWN,
    "equal_transitions": (0.0, 6.0, 30.0, 0.5, 0.5),
    "clipped": (6.0, 10.0, 60.96, 2.0, 3.0),
    "descent": (1.0, 4.0, -12.0, 0.2, 0.4),
}


def tilt_geometry(t0, tk, t1, y0, yk, y1, tb):
    """Effective blend, the two rates from the knee geometry, and the blends as (start, length, rate change).

    Blends (quintic in the rate, each t_b long): 0 -> r1 starting at t0, r1 -> r2 centred on the knee,
    r2 -> 0 ending at t1. Covered distance (I_half = 5/64, c = I_half t_b):
        y(tk) - y0 = r1 t_b/2 + r1 (tk - t_b/2 - t0 - t_b) + r1 t_b/2 + (r2 - r1) c = r1 (tk - t0 - t_b/2) + (r2 - r1) c
        y1 - yk   = r2 (t1 - tk - t_b/2) - (r2 - r1) c
    i.e. the polyline through (t0 + t_b/2, y0), (tk, yk - (r2 - r1) c), (t1 - t_b/2, y1), with its corner moved by
    the half-blend's deficit. The blend is clipped so that each segment keeps a constant-rate part (the kernel's
    rule, min(t_b, (tk - t0)/2, (t1 - tk)/2), not stated in its docstring)."""
    tb = min(tb, 0.5 * (tk - t0), 0.5 * (t1 - tk))
    c = I_HALF * tb
    M = np.array([[tk - t0 - tb / 2 - c, c], [c, t1 - tk - tb / 2 - c]])
    r1, r2 = np.linalg.solve(M, [yk - y0, y1 - yk])
    blends = [(t0, tb, r1), (tk - tb / 2, tb, r2 - r1), (t1 - tb, tb, -r2)]
    return tb, r1, r2, blends


def climb_geometry(t0, t1, h, r, rm):
    """Peak acceleration A, peak speed and blends (start, length, coefficient of A) of the double-S climb.

    Unit acceleration: +1 reached over r, reversed to -1 over 2 rm centred at tm, back to 0 over r. Replace
    each quintic step by a sharp step at its centre: +1 on [t0 + r/2, tm], -1 on [tm, t1 - r/2], which covers
    (T - r)^2/4 by the moment identity y(t1) = int (t1 - t) a dt. Each smoothed step of size c and length L
    adds -c L^2 MU = c L^2/56 (its first moment about its centre; its zeroth moment vanishes). Hence
        y_unit(t1) = (T - r)^2/4 + (r^2 - 4 rm^2)/28,    A = h / y_unit(t1),
    and the peak speed (at tm) is A (r/2 + (T/2 - rm - r) + 2 rm (1/2 - 2 I_half)) = A (T/2 - r/2 - 5 rm/16).
    r and rm are clipped to T/4 (documented)."""
    T = t1 - t0
    r, rm = min(r, T / 4), min(rm, T / 4)
    y_unit = (T - r) ** 2 / 4 - MU * (r * r - 2 * (2 * rm) ** 2 + r * r)
    A = h / y_unit
    v_peak = A * (r / 2 + (T / 2 - rm - r) + 2 * rm * (0.5 - 2 * I_HALF))
    tm = 0.5 * (t0 + t1)
    blends = [(t0, r, 1.0), (tm - rm, 2 * rm, -2.0), (t1 - r, r, 1.0)]
    return r, rm, A, v_peak, blends


def tilt(case):
    args = TILT_CASES[case]
    return lambda t: np.array(ramp_two_rate(t, *args))


def climb(case):
    args = CLIMB_CASES[case]
    return lambda t: np.array(altitude_command_double_s(t, *args))


def fd_coeffs(offsets, k):
    """Weights of the k-th derivative from samples at the given offsets (units of h), exact for polynomials
    of degree len(offsets) - 1."""
    o = np.asarray(offsets, float)
    V = np.array([o ** i for i in range(len(o))])
    b = np.zeros(len(o))
    b[k] = math.factorial(k)
    return np.linalg.solve(V, b)


def one_sided(f, t, k, h, side):
    """k-th derivative at t from samples on one side only (side = +1 right, -1 left), second-order accurate:
    k + 2 points, leading error C_k h^2 f^(k+3) with C_1 = 1/3, C_2 = 11/12, C_3 = 7/4."""
    off = side * np.arange(k + 2)
    return sum(c * f(t + o * h) for c, o in zip(fd_coeffs(off, k), off)) / h ** k


C_ONE_SIDED = {1: 1 / 3, 2: 11 / 12, 3: 7 / 4}


def central_difference_errors(f, t0, t1, h):
    """Largest |central difference of y - y'| and |central difference of y' - y''| over [t0 - 0.5, t1 + 0.5]
    (1601 points, junctions included), and max |y|."""
    ts = np.linspace(t0 - 0.5, t1 + 0.5, 1601)
    v, vp, vm = (np.array([f(t + s) for t in ts]) for s in (0.0, h, -h))
    err1 = np.abs((vp[:, 0] - vm[:, 0]) / (2 * h) - v[:, 1]).max()
    err2 = np.abs((vp[:, 1] - vm[:, 1]) / (2 * h) - v[:, 2]).max()
    return err1, err2, np.abs(v[:, 0]).max()


def junctions(blends):
    """{time: [(sign, L, c), ...]}: every blend (start, L, c) starts (sign +1) and ends (sign -1) a junction;
    where two blends touch (a clipped profile) their contributions add."""
    out = {}
    for start, L, c in blends:
        for j, sign in ((start, 1.0), (start + L, -1.0)):
            key = round(j, 12)
            out.setdefault(key, []).append((sign, L, c))
    return out


# --------------------------------------------------------------------------------------------------------
# ramp_two_rate: the wing tilt


@pytest.mark.parametrize("case", TILT_CASES)
def test_tilt_ends_knee_and_plateau_rates(case):
    t0, tk, t1, y0, yk, y1, _ = TILT_CASES[case]
    f = tilt(case)
    tb, r1, r2, _ = tilt_geometry(*TILT_CASES[case])
    # rest at both ends, before and after: exact (the quintic is clipped)
    for t in (t0 - 1.0, t0):
        assert tuple(f(t)) == (y0, 0.0, 0.0)
    for t in (t1, t1 + 1.0):
        assert f(t) == pytest.approx((y1, 0.0, 0.0), abs=1e-15 * max(1.0, abs(y0), abs(yk), abs(y1)))  # round-off
    # the knee: y = yk, and the rate is the mean of the two by the symmetry S(1/2) = 1/2
    yk_got, ydk, _ = f(tk)
    assert yk_got == pytest.approx(yk, rel=1e-15, abs=1e-15)  # measured <= 1.1e-16 relative
    assert ydk == pytest.approx(0.5 * (r1 + r2), rel=2e-15)  # measured <= 2.2e-16
    # plateaus [t0 + tb, tk - tb/2] and [tk + tb/2, t1 - tb]: the rates from the geometry, zero acceleration,
    # and y linear there (a straight-line fit of y recovers the rate). Measured: rate and acceleration exact
    # or within 6.7e-16 relative, the fitted slope within 2.6e-15.
    for a, b, r in ((t0 + tb, tk - tb / 2, r1), (tk + tb / 2, t1 - tb, r2)):
        ts = np.linspace(a, b, 21)
        v = np.array([f(t) for t in ts])
        assert np.abs(v[:, 1] - r).max() <= 2e-15 * abs(r)
        assert np.abs(v[:, 2]).max() <= 4e-15 * abs(r) / tb
        slope, _ = np.polyfit(ts, v[:, 0], 1)
        assert slope == pytest.approx(r, rel=1e-14)


def test_flown_tilt_rates():
    # first segment 9.52 deg/s to the knee, second 2.21 deg/s: with the naive polyline through
    # (t0 + tb/2, 0), (tk, 75), (t1 - tb/2, 85) the rates would be 75/8 = 9.375 and 10/4 = 2.5 deg/s; the
    # knee blend's half-deficit (r1 - r2) tb 5/64 = 1.14 deg moves the corner up to 76.14 deg
    tb, r1, r2, _ = tilt_geometry(*TILT_FLOWN)
    assert math.degrees(r1) == pytest.approx(9.5176, abs=1e-4)
    assert math.degrees(r2) == pytest.approx(2.2147, abs=1e-4)
    corner = CONV.knee_tilt_deg + math.degrees(r1 - r2) * tb * 5 / 64
    assert math.degrees(r1) == pytest.approx(corner / (CONV.knee_s - CONV.start_s - tb / 2), rel=1e-13)
    assert math.degrees(r2) == pytest.approx((CONV.tilt_deg - corner) / (CONV.end_s - tb / 2 - CONV.knee_s), rel=1e-13)
    f = tilt("flown")
    # the kernel's plateau rates
    assert f(17.0)[1] == pytest.approx(r1, rel=2e-15)  # measured: equal to the last bit
    assert f(23.0)[1] == pytest.approx(r2, rel=2e-15)
    # peak tilt acceleration 1.875 max(|r1|, |r2 - r1|, |r2|) / tb = 0.156 rad/s^2 (start blend, t = 13 s)
    ts = np.linspace(12.0, 26.0, 1401)  # the blend centres 13, 21, 25 s are on the grid
    peak = np.abs([f(t)[2] for t in ts]).max()
    assert peak == pytest.approx(S1_MAX * max(abs(r1), abs(r2 - r1), abs(r2)) / tb, rel=2e-15)


def test_tilt_without_knee_is_one_constant_rate():
    # build_model passes t_knee = -1 when knee_s is absent: one rate 85 deg/(14 s - 2 s), from the polyline
    # through (t0 + tb/2, 0) and (t1 - tb/2, 85 deg); mid-ramp at half the tilt by symmetry
    args = (12.0, -1.0, 26.0, 0.0, CONV.knee_tilt_rad, CONV.tilt_rad, 2.0)
    y, yd, ydd = ramp_two_rate(19.0, *args)
    assert math.degrees(yd) == pytest.approx(85.0 / 12.0, rel=1e-13)
    assert math.degrees(y) == pytest.approx(42.5, rel=1e-13)
    assert ydd == 0.0
    assert ramp_two_rate(26.0, *args) == pytest.approx((CONV.tilt_rad, 0.0, 0.0), abs=1e-15)


@pytest.mark.parametrize("case", TILT_CASES)
def test_tilt_derivatives_are_the_derivatives_of_the_position(case):
    # central differences, h = 1e-3 s, over the whole span including the junctions (y is C3, ydot C2, so the
    # bound h^2/6 sup|f'''| holds everywhere). sup|y'''| = max|dr| S''max/tb^2, sup|y''''| = max|dr| 60/tb^3.
    # Measured at the shipped values: 4.00e-8 rad/s and 2.05e-7 rad/s^2, equal to the bounds (the sup is
    # attained on the grid); the tolerance is 3 x the bound.
    t0, _, t1 = TILT_CASES[case][:3]
    tb, _, _, blends = tilt_geometry(*TILT_CASES[case])
    dr = max(abs(b[2]) for b in blends)
    h = 1e-3
    err1, err2, y_max = central_difference_errors(tilt(case), t0, t1, h)
    roundoff = 1e-15 * max(y_max, 1.0) / h
    assert err1 <= 3 * h * h / 6 * dr * S2_MAX / tb ** 2 + roundoff
    assert err2 <= 3 * h * h / 6 * dr * S3_END / tb ** 3 + roundoff


@pytest.mark.parametrize("case", TILT_CASES)
def test_tilt_is_c3_and_not_c4_at_every_junction(case):
    # junctions: start and end of each of the three blends. The third derivative y''' (from the returned
    # y'') must not jump: left and right one-sided estimates (h = 1e-3 s) differ only by the stencil error
    # (1/3) h^2 |y^(5)| <= h^2/3 * 360 |dr| / tb^4 (one side is a polynomial of degree < 3, exact) -- measured
    # 1.24e-6 rad/s^3 at t0 of the shipped tilt against a bound of 1.25e-6; tolerance 3 x the bound. A C2
    # blend would jump there by O(|dr|/tb^2) = 0.04 rad/s^3.
    # The fourth derivative does jump, by +-60 dr/tb^3 (S'''(0) = S'''(1) = 60): 1.246 rad/s^4 at t0 of the
    # shipped tilt. The stencil error 11/12 h^2 |y^(6)| with y^(6) = 720 dr/tb^5 is 11 h^2/tb^2 relative:
    # 2.75e-6 (tb = 2 s) and 1.1e-5 (tb = 1 s), measured to 3 digits; tolerance 3 x that.
    tb, r1, r2, blends = tilt_geometry(*TILT_CASES[case])
    a = lambda t: ramp_two_rate(t, *TILT_CASES[case])[2]
    h = 1e-3
    for j, parts in junctions(blends).items():
        jump3 = one_sided(a, j, 1, h, +1) - one_sided(a, j, 1, h, -1)
        assert abs(jump3) <= 3 * sum(C_ONE_SIDED[1] * h * h * S4_MAX * abs(dr) / L ** 4 for _, L, dr in parts), j
        jump4 = one_sided(a, j, 2, h, +1) - one_sided(a, j, 2, h, -1)
        expected = sum(sign * S3_END * dr / L ** 3 for sign, L, dr in parts)
        assert jump4 == pytest.approx(expected, abs=3 * sum(11 * h * h / L ** 2 * abs(S3_END * dr / L ** 3)
                                                             for _, L, dr in parts)), j
    # and y, y', y'' themselves do not jump: over +-eps their change is at most 2 eps sup|next derivative|
    # (sup|y'| = max|r|, sup|y''| = S'max dr/tb, sup|y'''| = S''max dr/tb^2); tolerance 3 x that
    f = tilt(case)
    dr = max(abs(b[2]) for b in blends)
    eps = 1e-9
    sup = np.array([max(abs(r1), abs(r2)), S1_MAX * dr / tb, S2_MAX * dr / tb ** 2])
    for j in junctions(blends):
        assert np.all(np.abs(f(j + eps) - f(j - eps)) <= 3 * 2 * eps * sup + 1e-15), j


@pytest.mark.parametrize("case", TILT_CASES)
def test_tilt_quadrature_of_rate_and_acceleration(case):
    # int y'' = change of y', int y' = change of y: quadrature split at the junctions, where between them
    # y' is a polynomial of degree 5 that quad's 21-point Gauss-Kronrod rule integrates exactly, so the
    # reference is exact to round-off. Measured <= 4.4e-16 (rad, rad/s; scale ~1); tolerance 2e-15 x scale.
    t0, tk, t1, y0 = TILT_CASES[case][:4]
    tb, _, _, blends = tilt_geometry(*TILT_CASES[case])
    f = tilt(case)
    pts = sorted(junctions(blends))
    scale = max(abs(x) for x in TILT_CASES[case][3:6]) + 1.0
    for t in np.linspace(t0 + 0.3, t1 + 0.5, 7):
        inner = [p for p in pts if t0 < p < t]
        dv, _ = quad(lambda s: f(s)[2], t0, t, points=inner or None, epsabs=1e-13, epsrel=1e-13, limit=200)
        dy, _ = quad(lambda s: f(s)[1], t0, t, points=inner or None, epsabs=1e-13, epsrel=1e-13, limit=200)
        assert f(t)[1] == pytest.approx(dv, abs=2e-15 * scale)
        assert f(t)[0] - y0 == pytest.approx(dy, abs=2e-15 * scale)


@pytest.mark.parametrize("case", ["flown", "slow_then_fast", "clipped_blend"])
def test_tilt_monotone_when_both_rates_agree(case):
    # r1, r2 > 0: y' = sum of nonnegative blend pieces >= 0 and y nondecreasing on a 1 ms grid; y stays in
    # [y0, y1] (no overshoot of the final tilt)
    t0, tk, t1, y0, yk, y1, _ = TILT_CASES[case]
    _, r1, r2, _ = tilt_geometry(*TILT_CASES[case])
    assert r1 > 0 and r2 > 0
    f = tilt(case)
    v = np.array([f(t) for t in np.linspace(t0 - 0.1, t1 + 0.1, int((t1 - t0 + 0.2) * 1000) + 1)])
    # (round-off: the three blend terms cancel to ~1e-16 on the plateau ends; measured -1.7e-16 rad/s)
    # y is a sum of terms up to |r| (t1 - t0), so its round-off is ~ eps |r| (t1 - t0): measured -1.1e-15 rad
    # for the clipped case (|y| ~ 1, |r1| = 0.9 rad/s over 5 s); tolerance 8 eps times that scale
    assert v[:, 1].min() >= -1e-15 * max(r1, r2)
    ro = 8 * 2.2e-16 * (abs(y0) + 3 * max(r1, r2, abs(r2 - r1)) * (t1 - t0))
    assert np.diff(v[:, 0]).min() >= -ro
    assert v[:, 0].min() >= y0 - ro and v[:, 0].max() <= y1 + ro


# --------------------------------------------------------------------------------------------------------
# altitude_command_double_s: the climb


def test_flown_climb_peak_acceleration_speed_and_thrust_range():
    # A = 60.96 m / 3.4664 s^2 = 17.586 m/s^2 (1.79 g, docs/control.md: 17.6 m/s^2); peak climb speed
    # A (2 - 0.125 - 0.1875) = 29.68 m/s at mid-climb. The rotor must push 1 + A/g = 2.79 weights and pull
    # 1 - A/g = -0.79 (model.py, the aircraft file: "about -0.8 to +2.8 weights").
    r, rm, A, v_peak, _ = climb_geometry(*CLIMB_FLOWN)
    f = climb("flown")
    ts = np.linspace(6.0, 10.0, 4001)  # the plateaus [6.25, 7.4] and [8.6, 9.75] are sampled
    v = np.array([f(t) for t in ts])
    assert v[:, 2].max() == pytest.approx(A, rel=5e-15)  # measured 2.2e-16
    assert v[:, 2].min() == pytest.approx(-A, rel=5e-15)
    assert v[:, 1].max() == pytest.approx(v_peak, rel=5e-15)  # measured: equal
    assert A == pytest.approx(17.586, abs=1e-3)
    assert v_peak == pytest.approx(29.676, abs=1e-3)
    assert 1 + A / G0 == pytest.approx(2.8, abs=0.02)
    assert 1 - A / G0 == pytest.approx(-0.8, abs=0.02)
    # between the bang-bang bound 4 h/T^2 = 15.24 (any rest-to-rest motion needs it) and the quintic's
    # (10/sqrt 3) h/T^2 = 21.99 m/s^2 (the packaged altitude_command)
    h, T = CLIMB.altitude_m, 4.0
    assert 4 * h / T ** 2 < A < 10 / math.sqrt(3) * h / T ** 2


@pytest.mark.parametrize("case", CLIMB_CASES)
def test_climb_ends_symmetry_peaks_and_jerk(case):
    t0, t1, h, _, _ = CLIMB_CASES[case]
    r, rm, A, v_peak, blends = climb_geometry(*CLIMB_CASES[case])
    f = climb(case)
    tm = 0.5 * (t0 + t1)
    # rest at both ends
    for t in (t0 - 1.0, t0):
        assert f(t) == pytest.approx((0.0, 0.0, 0.0), abs=1e-300)
    for t in (t1, t1 + 1.0):
        assert tuple(f(t)) == (h, 0.0, 0.0)
    # just inside the end: y -> h, y' -> 0, y'' -> 0 continuously (y'' ~ A S(eps/r), S ~ 10 (eps/r)^3)
    y, yd, ydd = f(t1 - 1e-6)
    assert abs(y - h) <= 1e-14 * abs(h) + abs(A) * 1e-12 and abs(yd) <= abs(A) * 1e-12 and abs(ydd) <= abs(A) * 1e-11
    # antisymmetric acceleration about tm: y(tm + s) + y(tm - s) = h, y' even, y'' odd (measured <= 5.9e-16,
    # 6.3e-16 and 2.0e-15 of h, v_peak, A)
    for s in np.linspace(0.0, 0.5 * (t1 - t0), 9):
        p, m = f(tm + s), f(tm - s)
        assert p[0] + m[0] == pytest.approx(h, rel=4e-15)
        assert p[1] == pytest.approx(m[1], abs=4e-15 * abs(v_peak))
        assert p[2] == pytest.approx(-m[2], abs=1e-14 * abs(A))
    # peaks from the geometry: |y''| <= A (attained on the plateaus), y' <= v_peak (attained at tm);
    # measured <= 8.9e-16 relative
    ts = np.linspace(t0, t1, 2001)
    v = np.array([f(t) for t in ts])
    assert np.abs(v[:, 2]).max() == pytest.approx(abs(A), rel=5e-15)
    assert np.abs(v[:, 1]).max() == pytest.approx(abs(v_peak), rel=5e-15)
    # peak jerk 1.875 A/r at the centre of the end blends, 1.875 A/rm at mid-reversal (2 A over 2 rm):
    # central difference of y'' there, h = 1e-5 s, error h^2/6 |y^(5)| = h^2/6 30 |c A|/L^3, i.e.
    # 16 h^2/(6 L^2) relative (4.3e-9 at L = 0.25 s, measured 4.3e-9); tolerance 3 x that. On the grid none larger.
    a = lambda t: f(t)[2]
    dh = 1e-5
    jerk = lambda t: (a(t + dh) - a(t - dh)) / (2 * dh)
    for start, L, c in blends:
        assert jerk(start + L / 2) == pytest.approx(c * A * S1_MAX / L, rel=3 * 16 * dh * dh / (6 * L * L))
    j_max = abs(A) * S1_MAX / min(r, rm)
    assert np.abs([jerk(t) for t in ts]).max() <= j_max * (1 + 1e-7)


@pytest.mark.parametrize("case", CLIMB_CASES)
def test_climb_monotone(case):
    # y' has the sign of h throughout (positive acceleration lobe first, the mirror lobe after), y monotone
    t0, t1, h, _, _ = CLIMB_CASES[case]
    f = climb(case)
    v = np.array([f(t) for t in np.linspace(t0 - 0.1, t1 + 0.1, int((t1 - t0 + 0.2) * 1000) + 1)])
    s = math.copysign(1.0, h)
    assert (s * v[:, 1]).min() >= 0.0
    assert (s * np.diff(v[:, 0])).min() >= -1e-14 * abs(h)
    assert (s * v[:, 0]).max() <= abs(h) * (1 + 1e-15)


@pytest.mark.parametrize("case", CLIMB_CASES)
def test_climb_derivatives_are_the_derivatives_of_the_position(case):
    # central differences, h = 1e-3 s: bounds h^2/6 sup|y'''| (sup|y'''| = A S'max / min(r, rm), the peak
    # jerk) and h^2/6 sup|y''''| (= A max(1/r^2, 2/(2 rm)^2) S''max). Measured at the flown climb: 2.198e-5 m/s
    # and 2.707e-4 m/s^2, equal to the bounds (attained on the grid); tolerance 3 x the bound.
    t0, t1, h_alt, _, _ = CLIMB_CASES[case]
    r, rm, A, _, _ = climb_geometry(*CLIMB_CASES[case])
    h = 1e-3
    err1, err2, _ = central_difference_errors(climb(case), t0, t1, h)
    roundoff = 1e-15 * abs(h_alt) / h
    assert err1 <= 3 * h * h / 6 * abs(A) * S1_MAX / min(r, rm) + roundoff
    assert err2 <= 3 * h * h / 6 * abs(A) * S2_MAX * max(1 / r ** 2, 2 / (2 * rm) ** 2) + roundoff


@pytest.mark.parametrize("case", CLIMB_CASES)
def test_climb_is_c4_and_not_c5_at_every_junction(case):
    # The acceleration is a sum of quintic steps (C2), so y is C4: y'''' = (y'')'' must not jump at the six
    # junctions. One-sided second differences of the returned y'' (h = 1e-3 s) differ by the stencil error
    # (11/12) h^2 |y^(6)| <= 11/12 h^2 360 |c A| / L^4: measured 1.473 m/s^4 at t0 of the flown climb against
    # a bound of 1.486; tolerance 3 x the bound. A C3 profile would jump there by O(|A|/r^2) ~ 300 m/s^4.
    # y^(5) jumps by +-60 c A/L^3 (67530 m/s^5 at t0): one-sided third differences, error (7/4) h^2 |y^(7)|
    # with y^(7) = 720 c A/L^5, i.e. 21 h^2/L^2 relative: 3.36e-4 at L = r = 0.25 s, measured 3.36e-4;
    # tolerance 3 x that.
    r, rm, A, v_peak, blends = climb_geometry(*CLIMB_CASES[case])
    a = lambda t: altitude_command_double_s(t, *CLIMB_CASES[case])[2]
    h = 1e-3
    for j, parts in junctions(blends).items():
        jump4 = one_sided(a, j, 2, h, +1) - one_sided(a, j, 2, h, -1)
        assert abs(jump4) <= 3 * sum(C_ONE_SIDED[2] * h * h * S4_MAX * abs(c * A) / L ** 4 for _, L, c in parts), j
        jump5 = one_sided(a, j, 3, h, +1) - one_sided(a, j, 3, h, -1)
        expected = sum(sign * S3_END * c * A / L ** 3 for sign, L, c in parts)
        assert jump5 == pytest.approx(expected, abs=3 * sum(21 * h * h / L ** 2 * abs(S3_END * c * A / L ** 3)
                                                             for _, L, c in parts)), j
    # y, y', y'' do not jump: over +-eps they change by at most 2 eps sup|next derivative| (measured: exactly
    # 2 eps A for y' on a plateau); tolerance 3 x that
    f = climb(case)
    eps = 1e-9
    sup = np.array([abs(v_peak), abs(A), abs(A) * S1_MAX / min(r, rm)])
    for j in junctions(blends):
        assert np.all(np.abs(f(j + eps) - f(j - eps)) <= 3 * 2 * eps * sup + 1e-14 * abs(A)), j


@pytest.mark.parametrize("case", CLIMB_CASES)
def test_climb_quadrature_of_speed_and_acceleration(case):
    # int y'' = change of y', int y' = change of y: quadrature split at the junctions (exact for the
    # polynomial pieces of degree <= 6, see the tilt). Measured <= 3.1e-16 of the peak speed and 4.4e-16 of
    # the altitude; tolerance 2e-15 of those.
    t0, t1, h, _, _ = CLIMB_CASES[case]
    r, rm, A, v_peak, blends = climb_geometry(*CLIMB_CASES[case])
    f = climb(case)
    pts = sorted(junctions(blends))
    for t in np.linspace(t0 + 0.1, t1, 7):
        inner = [p for p in pts if t0 < p < t]
        dv, _ = quad(lambda s: f(s)[2], t0, t, points=inner or None, epsabs=1e-12, epsrel=1e-13, limit=200)
        dy, _ = quad(lambda s: f(s)[1], t0, t, points=inner or None, epsabs=1e-12, epsrel=1e-13, limit=200)
        assert f(t)[1] == pytest.approx(dv, abs=2e-15 * abs(v_peak))
        assert f(t)[0] == pytest.approx(dy, abs=2e-15 * abs(h))


def test_climb_degenerate_interval_is_a_step():
    assert altitude_command_double_s(5.9, 6.0, 6.0, 60.96, 0.25, 0.6) == (0.0, 0.0, 0.0)
    assert altitude_command_double_s(6.0, 6.0, 6.0, 60.96, 0.25, 0.6) == (60.96, 0.0, 0.0)
