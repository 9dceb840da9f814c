"""Blade element: Gauss points, kernel against an independent quadrature of the same section law, signs."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from tiltwing.aero import (
    DEFAULT_SECTION_OPTIONS as OPTS, BladeAir, BladeKinematics, BladeLoads, RotorSections, airfoil_model, blade_element_loads,
    gauss_points, section_loads, section_state_coefficients,
)
from tiltwing.aero.section import N_SECTION_STATES as NS

D = math.pi / 180


def uniform_air(v, nb):
    """The same air velocity along every blade (uniform inflow)."""
    return BladeAir(np.tile(np.asarray(v, float), (nb, 1)), np.zeros((nb, 3)))

RHO, A, CHORD = 1.225, 340.3, 0.4


def test_gauss_points_integrate_polynomials_exactly():
    r, w = gauss_points(0.8, 4.0, 8)
    assert r.shape == (8,) and np.all(np.diff(r) > 0) and 0.8 < r[0] and r[-1] < 4.0
    assert w.sum() == pytest.approx(3.2, rel=1e-14)
    for p in range(16):  # exact through degree 2n - 1 = 15
        assert np.dot(w, r**p) == pytest.approx((4.0 ** (p + 1) - 0.8 ** (p + 1)) / (p + 1), rel=1e-12)
    with pytest.raises(ValueError):
        gauss_points(1.0, 1.0, 8)


def _rot(axis, ang):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(ang) * K + (1 - math.cos(ang)) * K @ K


def _blade(psi, beta, theta, Omega, beta_dot, theta_dot):
    """Blade frame (columns e1 = r, e2, e3) and angular velocity (world) of a hinged blade at azimuth psi."""
    n = np.array([0.0, 0.0, 1.0])
    r0 = np.array([-math.cos(psi), -math.sin(psi), 0.0])  # psi = 0: blade over the tail (-X)
    t0 = np.cross(n, r0)
    R0 = np.column_stack([r0, t0, n])
    Rf = _rot(-t0, beta)                  # flap about -t raises the tip toward +n
    R = Rf @ R0
    R = R @ _rot([1, 0, 0], theta)         # pitch about +e1 (blade frame): leading edge toward +n
    w = Omega * n + beta_dot * (-t0) + theta_dot * R[:, 0]
    return R, w


CASE = dict(psi=0.7, beta=3 * D, theta=13 * D, Omega=22.0, beta_dot=0.2, theta_dot=0.3)
R_ROOT, R_TIP, R_CM = 0.8, 4.0, 2.3
TW1 = -8 * D
V_AIR = np.array([2.0, 0.5, -5.0])  # wind + induced, uniform


def _section_world(r, R, w, p_cm, v_cm, table):
    """Independent section law at radius r: force per span (world) and couple per span (world), steady states."""
    tw = TW1 * (r / R_TIP - 0.75)
    rb = np.array([r - R_CM, 0.0, 0.0])
    rw = R @ rb
    v = v_cm + np.cross(w, rw)
    W = V_AIR - v
    c = R @ np.array([0.0, math.cos(tw), math.sin(tw)])
    ns = R @ np.array([0.0, -math.sin(tw), math.cos(tw)])
    e1 = R[:, 0]
    UT, UP, q = -W @ c, W @ ns, w @ e1
    lam, g = np.empty(4), np.empty(4)
    airfoil = airfoil_model(table)
    section_state_coefficients(UT, UP, q, CHORD, A, airfoil, OPTS, lam, g)
    x = np.concatenate([-g / lam, np.zeros(NS - 4)])
    FN, FC, M, *_ = section_loads(UT, UP, q, CHORD, RHO, A, airfoil, OPTS, x, np.empty(NS))
    f = FN * ns + FC * c
    return f, np.cross(rw, f) + M * e1, x


def test_blade_integral_matches_scipy_quad(table):
    R, w = _blade(**CASE)
    p_cm = R @ np.array([R_CM, 0.0, 0.0]) + np.array([0.1, 0.0, 0.0])
    v_cm = np.array([1.0, 0.0, 0.3]) + np.cross(w, R @ np.array([R_CM, 0.0, 0.0]))
    r, wt = gauss_points(R_ROOT, R_TIP, 8)
    pt_r = np.zeros((8, 3))
    pt_r[:, 0] = r - R_CM
    twist = TW1 * (r / R_TIP - 0.75)
    x = np.empty((1, 8, NS))
    for j in range(8):
        x[0, j] = _section_world(r[j], R, w, p_cm, v_cm, table)[2]
    xdot = np.zeros_like(x)
    F, Mo, sec = np.zeros((1, 3)), np.zeros((1, 3)), np.zeros((1, 8, 8))
    blade_element_loads(BladeKinematics(R[None], v_cm[None], w[None]), uniform_air(V_AIR, 1), RotorSections(CHORD, pt_r, twist, wt),
                        airfoil_model(table), OPTS, RHO, A, x, xdot, BladeLoads(F, Mo, sec))
    # independent quadrature of the same section law (adaptive, tight).  The case keeps every section attached
    # (0 < alpha < 9 deg), above the fade speed (V > 18 m/s) and below M = 0.3 (tip 88 m/s), where the Mach
    # tables are flat: the integrand is then analytic in r and 8 Gauss points reach ~1e-9 relative.  (A section
    # crossing M = 0.3 or alpha = 0 puts a kink in the integrand -- the Mach tables are piecewise linear and f uses
    # |alpha_E| -- and the 8-point rule is then good to ~1e-5 only.)
    Fq = np.array([quad(lambda s: _section_world(s, R, w, p_cm, v_cm, table)[0][k], R_ROOT, R_TIP,
                        epsabs=1e-12, epsrel=1e-12)[0] for k in range(3)])
    Mq = np.array([quad(lambda s: _section_world(s, R, w, p_cm, v_cm, table)[1][k], R_ROOT, R_TIP,
                        epsabs=1e-12, epsrel=1e-12)[0] for k in range(3)])
    scale_F, scale_M = np.linalg.norm(Fq), np.linalg.norm(Mq)
    assert np.allclose(F[0], Fq, rtol=0, atol=1e-7 * scale_F)
    assert np.allclose(Mo[0], Mq, rtol=0, atol=1e-7 * scale_M)
    # the held steady states give xdot = 0
    assert np.max(np.abs(xdot)) < 1e-9
    # sec_out layout: (alpha, V, C_N, C_C, C_M, F_N, F_C, M); F_N = q c C_N
    q = 0.5 * RHO * sec[0, :, 1] ** 2 * CHORD
    assert np.allclose(sec[0, :, 5], q * sec[0, :, 2]) and np.allclose(sec[0, :, 7], q * CHORD * sec[0, :, 4])
    assert np.all((sec[0, :, 0] > 0) & (sec[0, :, 0] < 9 * D)) and np.all(sec[0, :, 1] > 18)
    assert np.all(sec[0, :, 1] < 0.3 * A)


def test_hover_signs_thrust_up_torque_against_rotation(table):
    # four blades in hover, collective 8 deg, downwash 5 m/s: thrust along +n, in-plane drag against the
    # rotation (CCW seen from +Z), so the aerodynamic torque about the shaft is negative
    nb = 4
    r, wt = gauss_points(R_ROOT, R_TIP, 8)
    pt_r = np.zeros((8, 3))
    pt_r[:, 0] = r - R_CM
    twist = TW1 * (r / R_TIP - 0.75)
    Rb, pc, vc, wb = (np.empty((nb, 3, 3)), np.empty((nb, 3)), np.empty((nb, 3)), np.empty((nb, 3)))
    for b in range(nb):
        R, w = _blade(psi=b * math.pi / 2, beta=0.0, theta=8 * D, Omega=30.0, beta_dot=0.0, theta_dot=0.0)
        Rb[b], wb[b] = R, w
        pc[b] = R @ np.array([R_CM, 0, 0])
        vc[b] = np.cross(w, pc[b])
    x = np.zeros((nb, 8, NS))
    airfoil = airfoil_model(table)
    # settle the states: the section equations are linear, x = -g / lam at each point
    for b in range(nb):
        for j in range(8):
            tw = twist[j]
            rw = Rb[b] @ pt_r[j] + pc[b]
            Wv = np.array([0, 0, -5.0]) - np.cross(wb[b], rw)
            c = Rb[b] @ [0, math.cos(tw), math.sin(tw)]
            ns = Rb[b] @ [0, -math.sin(tw), math.cos(tw)]
            lam, g = np.empty(4), np.empty(4)
            section_state_coefficients(-Wv @ c, Wv @ ns, 0.0, CHORD, A, airfoil, OPTS, lam, g)
            x[b, j, :4] = -g / lam
    xdot, F, Mo, sec = np.zeros_like(x), np.zeros((nb, 3)), np.zeros((nb, 3)), np.zeros((nb, 8, 8))
    blade_element_loads(BladeKinematics(Rb, vc, wb), uniform_air([0, 0, -5.0], nb), RotorSections(CHORD, pt_r, twist, wt),
                        airfoil, OPTS, RHO, A, x, xdot, BladeLoads(F, Mo, sec))
    T = F[:, 2]
    assert np.all(T > 0) and np.allclose(T, T[0], rtol=1e-12)  # axisymmetric: every blade the same thrust
    Q = sum(np.cross(pc[b], F[b])[2] + Mo[b, 2] for b in range(nb))
    assert Q < 0
    assert np.allclose(F.sum(axis=0)[:2], 0.0, atol=1e-9 * T.sum())  # in-plane forces cancel
    # thrust of blade 0 = sum_j w_j (F_N cos(theta + tw) + F_C sin(theta + tw)) (section axes tilted by the pitch)
    th = 8 * D + twist
    assert T[0] == pytest.approx(np.sum(wt * (sec[0, :, 5] * np.cos(th) + sec[0, :, 6] * np.sin(th))), rel=1e-12)
    # and the order of magnitude of blade-element theory: T ~ (rho/2) c C_Na sum_j w_j (Omega r_j)^2 alpha_j
    cna = 6.3025
    est = 0.5 * RHO * CHORD * cna * np.sum(wt * (30.0 * r) ** 2 * sec[0, :, 0])
    assert T[0] == pytest.approx(est, rel=0.06)


def test_air_varying_along_the_blade_is_seen_point_by_point(table):
    """BladeAir(v, dv): the air at a point r_j1 outboard of the CM is v + dv r_j1. Oracle: the same kernel, one
    Gauss point at a time, with that point's air as a uniform air (the sections are independent)."""
    r, wt = gauss_points(R_ROOT, R_TIP, 8)
    pt_r = np.zeros((8, 3))
    pt_r[:, 0] = r - R_CM
    twist = TW1 * (r / R_TIP - 0.75)
    R, w = _blade(psi=0.7, beta=0.05, theta=8 * D, Omega=30.0, beta_dot=0.1, theta_dot=0.0)
    p_cm = R @ np.array([R_CM, 0, 0])
    kin = BladeKinematics(R[None], np.cross(w, p_cm)[None], w[None])
    v, dv = np.array([3.0, -1.0, -6.0]), np.array([0.0, 0.0, -0.8])  # downwash growing outboard (1/s)
    airfoil = airfoil_model(table)
    x = np.full((1, 8, NS), 0.01)
    F, Mo, sec = np.zeros((1, 3)), np.zeros((1, 3)), np.zeros((1, 8, 8))
    blade_element_loads(kin, BladeAir(v[None], dv[None]), RotorSections(CHORD, pt_r, twist, wt), airfoil, OPTS,
                        RHO, A, x, np.zeros_like(x), BladeLoads(F, Mo, sec))
    Fsum = np.zeros(3)
    for j in range(8):
        f1, m1, s1 = np.zeros((1, 3)), np.zeros((1, 3)), np.zeros((1, 1, 8))
        blade_element_loads(kin, uniform_air(v + dv * pt_r[j, 0], 1),
                            RotorSections(CHORD, pt_r[j:j + 1], twist[j:j + 1], wt[j:j + 1]), airfoil, OPTS, RHO,
                            A, x[:, j:j + 1], np.zeros((1, 1, NS)), BladeLoads(f1, m1, s1))
        np.testing.assert_allclose(sec[0, j], s1[0, 0], rtol=1e-12, atol=1e-12)
        Fsum += f1[0]
    np.testing.assert_allclose(F[0], Fsum, rtol=1e-12)
    assert abs(sec[0, -1, 0] - sec[0, 0, 0]) > 0.01  # the gradient really changes alpha along the blade
