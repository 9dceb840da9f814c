"""Section kernel, steady and robustness: held alpha, static-table agreement, blend, full circle, V -> 0."""

import math

import numpy as np
import pytest

from tiltwing.aero import run_section, run_section_uv, section_loads, section_state_coefficients
from tiltwing.aero.section import DEFAULT_BLEND_HI, DEFAULT_BLEND_LO, N_SECTION_STATES as NS, smoothstep

from aero_testutil import kirchhoff_cn

D = math.pi / 180
A_SOUND = 340.3


def _held(alpha, M, chord=0.5, duration=None):
    """Drive a held alpha long enough for every state to settle (s = 2 V t / c > 400 semichords)."""
    V = M * A_SOUND
    T = duration or 250 * chord / V
    t = np.linspace(0.0, T, 2001)
    return run_section(t, alpha, V, chord, pitch_rate=0.0)


@pytest.mark.parametrize("alpha_deg", [-12.0, -5.0, 2.0, 5.0, 8.0, 12.0, 14.0, 16.0, 18.0, 20.0])
@pytest.mark.parametrize("M", [0.3, 0.5])
def test_held_alpha_settles_to_kirchhoff_curve(alpha_deg, M):
    a = alpha_deg * D
    h = _held(a, M)
    cn_k, f, cna, row = kirchhoff_cn(a, M)
    cd0 = row[8]
    # exact steady state of the model: C_N = C_Na ((1+sqrt f)/2)^2 alpha + C_D0 sin alpha (profile drag along the
    # wind); the slowest state has decayed by exp(-b1 beta^2 s) < 1e-20 by the end: 1e-9 is round-off level
    assert h.C_N[-1] == pytest.approx(cn_k + cd0 * math.sin(a), rel=1e-9, abs=1e-12)
    assert h.alpha_E[-1] == pytest.approx(a, rel=1e-9)
    # chord force: eta C_Na alpha^2 sqrt f - C_D0 cos alpha
    assert h.C_C[-1] == pytest.approx(row[7] * cna * a * a * math.sqrt(f) - cd0 * math.cos(a), rel=1e-9, abs=1e-12)
    # steady states: xi_j = alpha / (b_j beta^2), impulsive ones at alpha T_a and 0
    beta2 = 1 - M * M
    assert h.states[-1, 0] == pytest.approx(a / (0.14 * beta2), rel=1e-9)
    assert h.states[-1, 1] == pytest.approx(a / (0.53 * beta2), rel=1e-9)
    assert h.states[-1, 3] == pytest.approx(0.0, abs=1e-15)


@pytest.mark.parametrize("alpha_deg", [1.0, 3.0, 5.0])
def test_attached_range_is_linear(alpha_deg):
    # in the attached range the Kirchhoff factor ((1+sqrt f)/2)^2 is within 0.5 % of 1 (f >= 0.99 up to 5 deg at
    # M = 0.3), so C_N -> C_Na alpha, C_Na = C_Na0 / beta
    a = alpha_deg * D
    h = _held(a, 0.3)
    cna = 6.3025 / math.sqrt(1 - 0.09)
    assert h.C_N[-1] / (cna * a) == pytest.approx(1.0, abs=0.006)


@pytest.mark.parametrize("alpha_deg", [-10, -8, -5, -2, 1, 2, 4, 6, 8, 10])
def test_steady_lift_and_drag_match_static_table_at_low_mach(alpha_deg, table):
    # M = 0.1: the static table is the M ~ 0 Sheldahl-Klimas one.  Lift: same slope C_Na0, the model adds
    # 1/beta = +0.5 %, the Kirchhoff factor (-0.1 % at 2 deg, -2.6 % at 10 deg) and the chord-force tilt
    # (+eta alpha^2 ~ +1.4 % at 10 deg): within 1.5 %.  Drag: the model's C_D = C_Na alpha^2 ((1+sqrt f)^2/4 -
    # eta sqrt f) + C_D0 with C_D0 = cd(0) = 0.0064, i.e. an induced-like rise (1-eta) C_Na alpha^2 instead of the
    # table's measured profile-drag rise: within 0.001 up to 6 deg, 0.005 up to 10 deg.
    a = alpha_deg * D
    h = _held(a, 0.1)
    cl, cd, _ = table.lookup(a)
    assert h.C_L[-1] == pytest.approx(cl, rel=0.015)
    assert abs(h.C_D[-1] - cd) <= (0.001 if abs(alpha_deg) <= 6 else 0.005)
    assert h.C_D[-1] > 0


@pytest.mark.parametrize("alpha_deg", [33.0, 45.0, 90.0, 135.0, 175.0, 180.0, -33.0, -90.0, -150.0])
def test_beyond_blend_is_exactly_the_static_table(alpha_deg, table, kernel_args):
    airfoil, opts = kernel_args
    a = alpha_deg * D
    V = 60.0
    x = np.array([0.3, 0.1, 0.01, 0.0, 0.0, 0.0, 0.0, 0.0])  # any states: the unsteady branch has zero weight
    xd = np.zeros(NS)
    FN, FC, M, alpha, Vo, CN, CC, CM = section_loads(V * math.cos(a), V * math.sin(a), 0.3, 0.4, 1.225, A_SOUND,
                                                     airfoil, opts, x, xd)
    cl, cd, cm = table.lookup(a, V / A_SOUND)
    assert CN == pytest.approx(cl * math.cos(a) + cd * math.sin(a), abs=1e-12)
    assert CC == pytest.approx(cl * math.sin(a) - cd * math.cos(a), abs=1e-12)
    assert CM == pytest.approx(cm, abs=1e-12)
    q = 0.5 * 1.225 * V * V * 0.4
    assert (FN, FC, M) == pytest.approx((q * CN, q * CC, q * 0.4 * CM), rel=1e-12, abs=1e-12)


def test_blend_defaults_and_fade_ramp():
    # the blend's C3 weight is checked in test_aero_section_smoothness.py; the low-speed fade keeps the C1 ramp
    lo, hi = DEFAULT_BLEND_LO, DEFAULT_BLEND_HI
    assert (lo, hi) == pytest.approx((22 * D, 32 * D))
    eps = 1e-7
    for edge in (0.0, 1.0):
        # slope of 3t^2 - 2t^3 vanishes at both ends
        assert abs(smoothstep(edge + eps) - smoothstep(edge - eps)) < 1e-12
    assert smoothstep(0.5) == 0.5


def test_still_air_gives_finite_zeros(kernel_args):
    airfoil, opts = kernel_args
    x = np.array([2.0, 0.5, 0.1, 0.05, 0.3, 0.2, 0.1, 1.0])
    xd = np.full(NS, np.nan)
    out = section_loads(0.0, 0.0, 0.7, 0.4, 1.225, A_SOUND, airfoil, opts, x, xd)
    assert out == (0.0,) * 8 and np.all(xd == 0.0)
    lam, g = np.full(4, np.nan), np.full(4, np.nan)
    section_state_coefficients(0.0, 0.0, 0.7, 0.4, A_SOUND, airfoil, opts, lam, g)
    assert np.all(lam == 0.0) and np.all(g == 0.0)
    # NaN inputs are not hidden
    assert math.isnan(section_loads(math.nan, 1.0, 0.0, 0.4, 1.225, A_SOUND, airfoil, opts, x, xd)[0])


def test_state_derivative_is_the_linear_equation(kernel_args):
    """section_loads' xdot equals lam x + g of section_state_coefficients (the driver integrates the latter)."""
    airfoil, opts = kernel_args
    rng = np.random.default_rng(3)
    for _ in range(200):
        V = rng.uniform(0.0, 3.0) if rng.random() < 0.3 else rng.uniform(0.0, 250.0)
        a = rng.uniform(-math.pi, math.pi)
        rate = rng.normal(0.0, 2.0)
        x = rng.normal(0.0, 1.0, NS)
        xd = np.empty(NS)
        lam, g = np.empty(4), np.empty(4)
        section_loads(V * math.cos(a), V * math.sin(a), rate, 0.4, 1.225, A_SOUND, airfoil, opts, x, xd)
        section_state_coefficients(V * math.cos(a), V * math.sin(a), rate, 0.4, A_SOUND, airfoil, opts, lam, g)
        assert np.allclose(xd[:4], lam * x[:4] + g, rtol=1e-13, atol=1e-12)
        assert np.all(xd[4:] == 0.0)  # the separated-flow states are held with dynamic stall off
        assert np.all(lam <= 0.0)  # every state is stable (or frozen)


def test_full_circle_sweep_is_continuous_and_bounded():
    # alpha swept slowly through three full turns (0.1 deg per sample, q = 0.005) at 50 m/s.  The steepest
    # ingredient slopes are the Kirchhoff stall break (|dC_N/dalpha| ~ 0.17 /deg at M = 0.15) and the static table
    # (|dcl/dalpha| <= 0.183 /deg, |dcd/dalpha| <= 0.126 /deg): a jump above 0.25 /deg * 0.1 deg = 0.025 between
    # neighbouring samples would be a discontinuity.  Bound: |C_N| <= 1.85 (the table's broadside 1.8 plus the
    # C_D0 and pitch-rate terms), |C_C| <= 0.4, |C_M| <= 0.5.
    n = 3 * 3600 + 1
    t = np.linspace(0.0, 30.0, n)
    alpha = np.linspace(-math.pi, 5 * math.pi, n)
    h = run_section(t, alpha, 50.0, 0.4)
    for name, bound in (("C_N", 1.85), ("C_C", 0.4), ("C_M", 0.5), ("C_L", 1.6), ("C_D", 1.85)):
        y = getattr(h, name)
        assert np.all(np.isfinite(y)), name
        assert np.max(np.abs(y)) <= bound, name
        assert np.max(np.abs(np.diff(y))) <= 0.025, name
    # |xi_j| <= max |a_in| / (b_j beta^2): at 50 m/s (M = 0.147) b1 = 0.092 between the rows M = 0 (Jones,
    # 0.0455) and 0.3 (Beddoes, 0.14), |a_in| <= 34.82 deg (its peak, section.py item 1): 6.77 (measured 6.695)
    assert np.all(np.isfinite(h.states)) and np.max(np.abs(h.states[:, :2])) < 6.77
    # the sweep passes through reverse flow: there the loads are the table's
    rev = np.abs(h.alpha) > 150 * D
    assert rev.sum() > 1000


@pytest.mark.parametrize("slope, rate", [(0.0, 0.0), (0.5, 0.0), (0.5, 0.5), (-2.0, 1.0)])
def test_speed_ramp_through_zero(slope, rate):
    # U_T ramps from -3 to +3 m/s in 6 s (U_P = slope U_T): the speed passes exactly through 0 at t = 3 s and the
    # flow direction flips.  Loads must stay finite, vanish at V = 0 and change by less than 2 % of their peak
    # between 1-ms samples; the states stay bounded (the circulatory ones by |a_in| / b_1 <= 0.56 / 0.14).
    n = 6001
    t = np.linspace(0.0, 6.0, n)
    UT = np.linspace(-3.0, 3.0, n)
    h = run_section_uv(t, UT, slope * UT, 0.4, pitch_rate=rate)
    i0 = n // 2
    assert UT[i0] == 0.0
    for name in ("F_N", "F_C", "M", "C_N", "C_C", "C_M", "alpha_E"):
        assert np.all(np.isfinite(getattr(h, name))), name
    assert h.F_N[i0] == 0.0 and h.F_C[i0] == 0.0 and h.M[i0] == 0.0
    for name in ("F_N", "F_C", "M"):
        y = getattr(h, name)
        peak = max(np.max(np.abs(y)), 1e-12)
        assert np.max(np.abs(np.diff(y))) <= 0.02 * peak + 1e-9, name
        # below the fade speed (1 m/s) the load is at most w_f times its size at 1 m/s
        near = np.abs(np.hypot(UT, slope * UT)) < 0.05
        assert np.max(np.abs(y[near])) <= 0.01 * peak + 1e-9, name
    assert np.max(np.abs(h.states[:, :2])) <= 0.56 / 0.0455 * 1.001  # the slowest pole: b1 of the M = 0 row
