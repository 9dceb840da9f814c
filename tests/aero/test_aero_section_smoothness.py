"""The section model's switches are C3, so that classical RK4 keeps its fourth order through them.

A jump in the k-th derivative of the right-hand side along the path costs an RK4 step that straddles it a local
error O(h^(k+1)) (Hairer, Norsett & Wanner, Solving ODEs I, II.6); blade sections cross the blend to the static
table, the saturation of the attached model's input and the Kirchhoff break twice a revolution, so a kink
(k = 1) made the flight second order.  Checked here: (1) one-sided derivatives of orders 0..3 match across the
ramp's and a_in's switches (finite differences: polynomial fits on either side), while the 4th is the analytic
value of the ramp polynomial on each side, which shows the fits resolve a jump; the Kirchhoff rounding departs
from the published curve as the 4th power of the distance from its ends (a C3 join); (2) RK4 applied to a section
swept through all the switches converges at order 4 in its loads and states, and not when the path crosses a
kink (a node of a linearly interpolated table), the control that the study resolves the difference.
"""

import math

import numpy as np
import pytest

from tiltwing.aero import AirfoilTable, airfoil_model, section_loads
from tiltwing.aero.bl_constants import COL_ALPHA1, COL_S1, COL_S2, bl_table
from tiltwing.aero.dynamic_stall import kirchhoff_separation_point
from tiltwing.aero.section import (
    DEFAULT_BLEND_HI, DEFAULT_SECTION_OPTIONS, N_SECTION_STATES as NS, SATURATION_WIDTH,
    attached_range_input, c3_step,
)

D = math.pi / 180


def one_sided_derivatives(f, x0, H, side):
    """f^(k)(x0 +- 0), k = 0..4, from a degree-7 polynomial fit of 17 samples on [x0, x0 + side H]."""
    s = np.linspace(0.0, 1.0, 17)[1:]
    x = x0 + side * H * s
    y = np.array([f(v) for v in x])
    c = np.polynomial.polynomial.polyfit(s, y, 7)
    return np.array([math.factorial(k) * c[k] / (side * H) ** k for k in range(5)])


def assert_c3(f, x0, H, scale):
    """Orders 0..3 continuous at x0 to 1e-6 (5 scale)^k, scale = 1/(the switch's width), far below the k-th
    derivative's own size ~ scale^k (a C(k-1) switch would jump by that); returns the 4th on each side."""
    lo, hi = one_sided_derivatives(f, x0, H, -1), one_sided_derivatives(f, x0, H, +1)
    for k in range(4):
        assert abs(hi[k] - lo[k]) <= 1e-6 * (5 * scale) ** k, (k, lo[k], hi[k])
    return lo[4], hi[4]


def test_c3_step_is_c3_with_the_polynomials_fourth_derivative():
    # S = 35 t^4 - 84 t^5 + 70 t^6 - 20 t^7: S'''' = 840 at t = 0+, -840 at 1-, 0 outside: the fits find the
    # jump of the 4th derivative (to 0.1 %) while orders 0..3 agree to round-off
    for t0, s4 in ((0.0, 840.0), (1.0, -840.0)):
        d4_lo, d4_hi = assert_c3(c3_step, t0, 0.02, 1.0)
        inner, outer = (d4_hi, d4_lo) if t0 == 0.0 else (d4_lo, d4_hi)
        assert inner == pytest.approx(s4, rel=1e-3) and abs(outer) < 1e-3


@pytest.mark.parametrize("x0", [DEFAULT_BLEND_HI, math.pi / 2, -DEFAULT_BLEND_HI])
def test_attached_range_input_is_c3(x0):
    # a_in and tau (the factor on the pitch rate) at blend_hi, where a_in saturates, and at 90 deg, where it
    # has faded to 0; H = 0.5 deg against the 10 and 58 deg widths of the ramps
    for k in (0, 2):
        assert_c3(lambda a: attached_range_input(a, 1.0, DEFAULT_BLEND_HI)[k], x0, 0.5 * D, 1.0 / SATURATION_WIDTH)
    # the input equals alpha up to blend_hi, peaks below blend_hi + 3 deg, returns to 0 at 90 deg
    a = np.linspace(0.0, math.pi, 3601)
    a_in = np.array([attached_range_input(v, 1.0, DEFAULT_BLEND_HI)[0] for v in a])
    assert np.all(a_in[a <= DEFAULT_BLEND_HI] == a[a <= DEFAULT_BLEND_HI])
    assert DEFAULT_BLEND_HI < a_in.max() < DEFAULT_BLEND_HI + 3 * D and np.all(a_in[a >= math.pi / 2] == 0.0)


@pytest.mark.parametrize("row", range(bl_table.shape[0]))
def test_kirchhoff_break_is_rounded_c3_monotone_and_local(row):
    alpha1, S1, S2 = bl_table[row, COL_ALPHA1], bl_table[row, COL_S1], bl_table[row, COL_S2]

    def f(a):
        return kirchhoff_separation_point(abs(a), alpha1, S1, S2)

    g = np.linspace(-1.5 * D, 1.5 * D, 300001)
    fv = np.array([f(alpha1 + v) for v in g])
    published = np.where(g <= 0, 1 - 0.3 * np.exp(g / S1), 0.04 + 0.66 * np.exp(-g / S2))  # theory.md 3.4
    rounded = np.flatnonzero(published - fv > 1e-12)
    lo, hi = g[rounded[0]], g[rounded[-1]]
    # one interval around the break, at most 1.5 deg wide (the published curve elsewhere, to round-off)
    assert lo < 0 < hi and hi - lo < 1.5 * D and len(rounded) == rounded[-1] - rounded[0] + 1
    outside = np.ones(g.size, bool)
    outside[rounded[0]:rounded[-1] + 1] = False
    assert np.allclose(fv[outside], published[outside], rtol=0, atol=1e-12)
    # C3 at both ends: the rounding departs from the published curve as (g - g_end)^4, i.e. (published - f)^(1/4)
    # is linear in g there (to the next order's 0.2 %), while its cube root is not (2 %: a C2 departure)
    dev = published - fv
    for side in (g < 0, g > 0):
        near = side & (dev > 1e-11) & (dev < 1e-7)
        resid = {}
        for p in (4, 3):
            y = dev[near] ** (1 / p)
            _, r, *_ = np.linalg.lstsq(np.vstack([g[near], np.ones(near.sum())]).T, y, rcond=None)
            resid[p] = math.sqrt(r[0] / near.sum()) / np.ptp(y)
        assert resid[4] < 0.004 and resid[3] > 0.015, resid
    # the separation point moves forward as alpha grows, and the rounding only lowers f (a smooth minimum),
    # by less than 0.07 (4 % of C_N = C_Na ((1 + sqrt f)/2)^2 alpha at the break)
    assert np.all(np.diff(fv) < 0)
    kf = ((1 + np.sqrt(fv)) / 2) ** 2
    kp = ((1 + np.sqrt(published)) / 2) ** 2
    assert np.all(fv <= published + 1e-14) and np.max(published - fv) < 0.07 and np.max(1 - kf / kp) < 0.04


def _table(kink_deg=None):
    """A full-circle table linear in alpha over 10..60 deg (no node crossed by the sweep below) or with one node
    at kink_deg where the slopes change (the control)."""
    nodes = [-180.0, -90.0, 0.0, 10.0, 60.0, 90.0, 180.0]
    cl = {-180.0: 0.0, -90.0: 0.0, 0.0: 0.0, 10.0: 1.1, 60.0: 0.8, 90.0: 0.0, 180.0: 0.0}
    cd = {-180.0: 0.02, -90.0: 1.8, 0.0: 0.01, 10.0: 0.02, 60.0: 1.4, 90.0: 1.8, 180.0: 0.02}
    cm = {-180.0: 0.0, -90.0: 0.45, 0.0: 0.0, 10.0: 0.0, 60.0: -0.35, 90.0: -0.45, 180.0: 0.0}
    if kink_deg is not None:
        nodes = sorted(nodes + [kink_deg])
        cl[kink_deg], cd[kink_deg], cm[kink_deg] = 1.4, 0.3, -0.1
    return AirfoilTable("smooth" if kink_deg is None else "kinked", np.radians(nodes), np.zeros(1),
                        [cl[n] for n in nodes], [cd[n] for n in nodes], [cm[n] for n in nodes])


def _sweep(airfoil, n_steps, T=0.1, V=110.0, chord=2.0):
    """Classical RK4 over one period of alpha = 24 + 12 sin(2 pi t / T + 0.3) deg (12 to 36 deg: the Kirchhoff
    break near 14.7 deg at M = 0.32, blend_lo, blend_hi and the saturation), the pitch rate alpha'; a 2 m chord
    (a wing's) keeps the impulsive states' |lambda| h below 0.4 at the largest step.  Returns xi1, xi2, x3 and
    the impulses of F_N (N s/m) and M (N s) at T."""
    rho, a_sound, opts = 1.225, 340.3, DEFAULT_SECTION_OPTIONS
    w = 2 * math.pi / T

    def rhs(t, y):
        a = (24 + 12 * math.sin(w * t + 0.3)) * D
        q = 12 * D * w * math.cos(w * t + 0.3)
        xd = np.empty(NS)
        FN, FC, MM, *_ = section_loads(V * math.cos(a), V * math.sin(a), q, chord, rho, a_sound, airfoil, opts,
                                       y[:NS], xd)
        return np.concatenate([xd, [FN, MM]])

    y, h = np.zeros(NS + 2), T / n_steps
    for i in range(n_steps):
        t = i * h
        k1 = rhs(t, y)
        k2 = rhs(t + h / 2, y + h / 2 * k1)
        k3 = rhs(t + h / 2, y + h / 2 * k2)
        k4 = rhs(t + h, y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return y[[0, 1, 2, NS, NS + 1]]


def _orders(airfoil):
    """p = log2(|d_k| / |d_k+1|) over the three halvings of h = 2 .. 0.125 ms, (3, 5)."""
    x = [_sweep(airfoil, n) for n in (50, 100, 200, 400, 800)]
    d = [x[i] - x[i + 1] for i in range(4)]
    return np.array([np.log2(np.abs(d[i]) / np.abs(d[i + 1])) for i in range(3)])


def test_rk4_is_fourth_order_through_the_switches_and_not_through_a_kink():
    # measured: p = 3.9 to 4.3 in every output and halving through the switches; with a node of the linear
    # table at 26.3 deg (inside the blend, w > 0) the loads' p scatters from 0.9 to 6.7 (the error of a step
    # across a kink depends on where in the step it falls) while the states, which do not see the table, stay 4
    smooth = _orders(airfoil_model(_table(), constants="naca0012"))
    kinked = _orders(airfoil_model(_table(kink_deg=26.3), constants="naca0012"))
    assert np.all(smooth > 3.8), smooth
    assert np.all(kinked[:, :3] > 3.8) and np.all(kinked[:, 3:].min(axis=0) < 2.5), kinked
