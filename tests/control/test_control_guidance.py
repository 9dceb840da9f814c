"""Commanded thrust: trimmed hover, the phase laws, the blend, limiting, guards, and the altitude gains."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from tiltwing.control.guidance import (
    ThrustLaw,
    altitude_gains,
    blend_weight,
    soft_clip,
    thrust_altitude_hold,
    thrust_command,
    thrust_speed_hold,
    thrust_vertical,
)
from tiltwing.control.schedules import altitude_command

M, G = 2500.0, 9.80665
W = M * G
H = 200 * 0.3048
OMEGA_N, ZETA, K_U = 2.0, 0.9, 0.5  # reference gains (the packaged ones are flown in tests/mission)
KP, KV = altitude_gains(OMEGA_N, ZETA)
DA, DB = math.radians(73.0), math.radians(77.0)
T_MAX = 2.4 * W
T_BAND = 0.05 * T_MAX


def _cmd(delta, y=H, y_dot=0.0, yc=H, yc_dot=0.0, yc_ddot=0.0, U_c=0.0, U_c_dot=0.0, u=0.0, Fx=0.0, Fz=0.0,
         T_min=0.0, T_max=T_MAX):
    return thrust_command(law(T_min, T_max), delta, yc, yc_dot, yc_ddot, y, y_dot, U_c, U_c_dot, u, Fx, Fz)


def law(T_min=0.0, T_max=T_MAX):
    return ThrustLaw(M, G, KP, KV, K_U, DA, DB, T_min, T_max, T_BAND)


def test_gains():
    assert altitude_gains(2.0, 0.9) == (4.0, 3.6)
    assert (KP, KV) == (4.0, pytest.approx(3.6, rel=1e-15))


def test_trimmed_hover_is_exactly_weight():
    assert thrust_vertical(M, G, H, 0.0, 0.0, H, 0.0, KP, KV, 0.0, 1.0) == W
    T_star, T_raw, w = _cmd(0.0)
    assert (T_star, T_raw, w) == (W, W, 0.0)


def test_eq14_numbers():
    # yc_ddot = 1, rate error 0.5 m/s, position error 2 m, 400 N of drag (F_aero_z = -400 N):
    # T* = 2500 (9.80665 + 1 + 3.6*0.5 + 4*2) + 400 = 51916.625 N
    T = thrust_vertical(M, G, H, 1.0, 1.0, H - 2.0, 0.5, KP, KV, -400.0, 1.0)
    assert T == pytest.approx(51916.625, rel=1e-15)
    assert T == pytest.approx(51916.625, rel=1e-15)


def test_altitude_hold_with_tilt_and_wing_lift():
    # at 60 deg tilt, level and on altitude, the wing carrying 10 kN: T* cos 60 = W - 10 kN
    d = math.radians(60.0)
    T = thrust_altitude_hold(M, G, H, H, 0.0, KP, KV, 10_000.0, math.cos(d))
    assert T == pytest.approx((W - 10_000.0) / 0.5, rel=1e-14)
    assert T == pytest.approx(29033.25, rel=1e-12)


def test_speed_hold_numbers():
    # at 85 deg: accelerate at 0.3 g with 1 m/s of speed error against 6 kN of drag
    d = math.radians(85.0)
    T = thrust_speed_hold(M, 100.0, 0.3 * G, 99.0, 0.5, -6000.0, math.sin(d))
    assert T == pytest.approx((M * (0.3 * G + 0.5) + 6000.0) / math.sin(d), rel=1e-14)


def test_guards_keep_unused_branch_finite():
    # the speed law in hover (sin 0 = 0) and the altitude law at 90 deg are finite (floored divisor 0.05)
    assert thrust_speed_hold(M, 1.0, 0.0, 0.0, 0.5, 0.0, 0.0) == pytest.approx(M * 0.5 / 0.05, rel=1e-15)
    assert thrust_altitude_hold(M, G, H, H, 0.0, KP, KV, 0.0, math.cos(math.pi / 2)) == pytest.approx(W / 0.05)
    # ...and do not reach T*: with a speed error in hover the command is still the weight
    assert _cmd(0.0, U_c=50.0, u=0.0)[0] == W


def test_blend_weight_values_and_smoothness():
    assert blend_weight(DA, DA, DB) == 0.0
    assert blend_weight(DB, DA, DB) == 1.0
    assert blend_weight(0.5 * (DA + DB), DA, DB) == pytest.approx(0.5, abs=1e-15)
    # C2: first and second derivative vanish at both ends (finite differences from inside)
    h = 1e-6
    for d0, s in ((DA, 1.0), (DB, -1.0)):
        w0 = blend_weight(d0, DA, DB)
        w1 = blend_weight(d0 + s * h, DA, DB)
        # near an end w ~ 10 (h/D)^3, so the one-sided slope is ~ 10 h^2 / D^3 = 2.9e-8 (D = 4 deg); a C0 or
        # C1 blend would give ~1e-2 or ~1 here
        assert abs(w1 - w0) / h < 1e-7
    assert blend_weight(1.0, 1.0, 1.0) == 1.0  # degenerate range: a switch, no division by zero


def test_thrust_command_continuous_through_the_blend():
    # mid-conversion state: wing lift 15 kN, drag 5 kN, speed 60 m/s, command started at u
    def max_jump(n):
        ds = np.linspace(math.radians(70.0), math.radians(80.0), n + 1)
        T = np.array([_cmd(d, y=H - 1.0, y_dot=0.2, U_c=60.0, U_c_dot=1.0, u=60.0, Fx=-5000.0, Fz=15000.0)[0]
                      for d in ds])
        return np.max(np.abs(np.diff(T))), (ds[1] - ds[0])

    j1, h1 = max_jump(10000)
    j2, _ = max_jump(20000)
    # continuous (indeed Lipschitz): halving the step halves the largest jump; a discontinuity would not shrink
    assert j1 / j2 == pytest.approx(2.0, rel=0.01)
    # slope bound: max|dw/ddelta| |T_alt - T_spd| = (1.875 / 4 deg) * ~52 kN = 1.4e6 N/rad
    assert j1 / h1 < 1.6e6
    # and the ends are the pure laws
    T_alt = thrust_altitude_hold(M, G, H, H - 1.0, 0.2, KP, KV, 15000.0, math.cos(DA))
    T_spd = thrust_speed_hold(M, 60.0, 1.0, 60.0, K_U, -5000.0, math.sin(DB))
    assert _cmd(DA, y=H - 1.0, y_dot=0.2, U_c=60.0, U_c_dot=1.0, u=60.0, Fx=-5000.0, Fz=15000.0)[1] == pytest.approx(T_alt, rel=1e-15)
    assert _cmd(DB, y=H - 1.0, y_dot=0.2, U_c=60.0, U_c_dot=1.0, u=60.0, Fx=-5000.0, Fz=15000.0)[1] == pytest.approx(T_spd, rel=1e-15)


def test_soft_clip():
    lo, hi, b = 0.0, T_MAX, T_BAND
    xs = np.linspace(-2 * T_MAX, 3 * T_MAX, 100001)
    ys = np.array([soft_clip(x, lo, hi, b) for x in xs])
    assert ys.min() >= lo and ys.max() <= hi
    inside = (xs >= lo + b) & (xs <= hi - b)
    assert np.all(ys[inside] == xs[inside])  # exact identity: hover T* = M g untouched
    assert soft_clip(hi + b, lo, hi, b) == hi and soft_clip(lo - b, lo, hi, b) == lo
    # C1 (indeed C2): slope continuous, 1 inside, 0 beyond the limits, monotone
    slope = np.diff(ys) / np.diff(xs)
    assert np.all(slope >= -1e-9) and np.all(slope <= 1 + 1e-9)
    assert np.max(np.abs(np.diff(slope))) < 2e-3  # ~ step / band: no kinks
    # thrust_command limits: a huge climb demand gives T_max, a huge sink demand T_min
    assert _cmd(0.0, y=0.0)[0] == T_MAX
    assert _cmd(0.0, y=2 * H)[0] == 0.0


def test_altitude_error_dynamics_match_gains():
    # rigid point mass, perfect thrust, no aero: e'' + K_v e' + K_p e = 0. zeta = 0.9, omega_n = 2:
    # e(t) = e0 exp(-zeta wn t) (cos wd t + zeta wn / wd sin wd t), wd = wn sqrt(1 - zeta^2)
    e0 = 1.0

    def rhs(t, x):
        T = thrust_vertical(M, G, H, 0.0, 0.0, x[0], x[1], KP, KV, 0.0, 1.0)
        return [x[1], T / M - G]

    t = np.linspace(0.0, 5.0, 101)
    sol = solve_ivp(rhs, (0.0, 5.0), [H - e0, 0.0], t_eval=t, rtol=1e-11, atol=1e-12)
    wn, z = OMEGA_N, ZETA
    wd = wn * math.sqrt(1 - z * z)
    e = e0 * np.exp(-z * wn * t) * (np.cos(wd * t) + z * wn / wd * np.sin(wd * t))
    assert np.max(np.abs((H - sol.y[0]) - e)) < 1e-8
    # overshoot exp(-pi zeta / sqrt(1 - zeta^2)) = 0.15 % of the error
    assert -np.min(H - sol.y[0]) / e0 == pytest.approx(math.exp(-math.pi * z / math.sqrt(1 - z * z)), rel=1e-2)


def _climb(t1, T_min, T_max, wi=4.9, zi=0.68):
    """Point mass from the ground, quintic climb 6 s -> t1 to 200 ft, thrust limited and lagged by the
    collective inner loop (second order, wi rad/s, damping zi, docs/control.md)."""

    def rhs(t, x):
        y, v, T, Td = x
        yc, ycd, ycdd = altitude_command(t, 6.0, t1, H)
        Ts = W if t < 6.0 else thrust_command(law(T_min, T_max), 0.0, yc, ycd, ycdd, y, v, 0.0, 0.0, 0.0, 0.0, 0.0)[0]
        acc = (T - W) / M
        if y <= 0.0 and acc < 0.0:
            acc = 0.0  # on the ground
        return [v, acc, Td, wi * wi * (Ts - T) - 2 * zi * wi * Td]

    return solve_ivp(rhs, (5.5, 12.0), [0.0, 0.0, W, 0.0], max_step=0.01, dense_output=True, rtol=1e-7, atol=1e-8)


def test_paper_climb_in_4_s_cannot_hold_200_ft_from_10_s():
    # Time-optimal bound: full thrust 2.4 W up (1.4 g), zero thrust down (1 g), rest to rest over 200 ft:
    # v^2 = 2 h / (1/a1 + 1/a2), t = v/a1 + v/a2 = 4.62 s > 4 s. So no law holds 200 ft +-3 ft from 10 s.
    a1, a2 = 1.4 * G, G
    v = math.sqrt(2 * H / (1 / a1 + 1 / a2))
    assert v / a1 + v / a2 == pytest.approx(4.62, abs=0.01)
    # With eq. 14, the quintic 6-10 s and T in [0, 2.4 W], the aircraft overshoots by tens of feet
    sol = _climb(10.0, 0.0, T_MAX)
    y = sol.sol(np.linspace(10.0, 12.0, 201))[0]
    assert np.max(np.abs(y - H)) / 0.3048 > 30.0


def test_recommended_gains_hold_a_feasible_climb():
    # The same loop with the climb spread over 6-12 s (what the paper's text describes: "reaches 200 ft at
    # 12 s"): peak demand 1.0 g, T stays inside [0, 2.4 W] and the altitude tracks y_c within 3 ft.
    sol = _climb(12.0, 0.0, T_MAX)
    ts = np.linspace(6.0, 12.0, 601)
    y = sol.sol(ts)[0]
    yc = np.array([altitude_command(t, 6.0, 12.0, H)[0] for t in ts])
    assert np.max(np.abs(y - yc)) / 0.3048 < 3.0
    assert abs(y[-1] - H) / 0.3048 < 3.0
