"""aero/tail.py: the tail's lift against thin-airfoil theory and its geometry (perpendicular to the flow, up for
a flow from below, the elevator's sign), the lifting-line downwash against epsilon = 2 C_L / (pi AR), the tail
rotor's and the elevator's first-order laws against the exponential step response."""

import math

import numpy as np
import pytest

from tiltwing.aero.tail import Tail, downwash_velocity, elevator_rate, tail_rotor_thrust_rate, tail_surface_force

RHO = 1.225
TAIL = Tail(area=3.0, arm=6.0, height=1.0, lift_slope=4.0, tau=0.5, incidence=0.0,
            alpha_max=math.radians(15.0), elevator_max=math.radians(25.0), wing_span=8.0, rotor_T_max=5000.0,
            rotor_tau=0.1, elevator_tau=0.05)
X, Z = np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])


def lift(W, elevator=0.0, tail=TAIL):
    out = np.zeros(3)
    alpha = tail_surface_force(tail, np.asarray(W, float), X, Z, RHO, elevator, out)
    return alpha, out


def test_flow_from_below_gives_lift_up_perpendicular_to_the_flow():
    V, a = 60.0, math.radians(4.0)
    W = V * np.array([-math.cos(a), 0.0, math.sin(a)])  # air moving aft and up past the tail
    alpha, F = lift(W)
    assert alpha == pytest.approx(a, rel=1e-12)
    assert F[2] > 0.0 and F[0] > 0.0  # up, tilted forward with the flow from below
    assert abs(F @ W) < 1e-9 * np.linalg.norm(F) * V
    q = 0.5 * RHO * V * V
    assert np.linalg.norm(F) == pytest.approx(q * 3.0 * 4.0 * a, rel=1e-12)  # L = q S a_t alpha


def test_elevator_down_lifts_the_tail_and_the_lift_stalls_at_its_limit():
    W = np.array([-50.0, 0.0, 0.0])
    q = 0.5 * RHO * 50.0 ** 2
    d = math.radians(6.0)
    _, F = lift(W, d)
    assert F[2] == pytest.approx(q * 3.0 * 4.0 * 0.5 * d, rel=1e-12)  # tau delta_e adds to alpha
    _, F_big = lift(W, math.radians(80.0))
    assert F_big[2] == pytest.approx(q * 3.0 * 4.0 * math.radians(15.0), rel=1e-12)


def test_no_load_below_the_fade_speed():
    assert np.all(lift([-0.5, 0.0, 0.2])[1] == 0.0)


def test_downwash_is_the_lifting_line_epsilon_times_the_speed_opposite_the_lift():
    V, S, b, L = 70.0, 10.0, 8.0, 12000.0
    out = np.zeros(3)
    downwash_velocity(np.array([0.0, 0.0, L]), V, RHO, b, out)
    C_L, AR = L / (0.5 * RHO * V * V * S), b * b / S
    assert out[2] == pytest.approx(-2.0 * C_L / (math.pi * AR) * V, rel=1e-12)
    assert out[0] == out[1] == 0.0


def test_tail_rotor_and_elevator_follow_first_order_lags_with_limits():
    # integrate dT/dt = (T_c - T)/tau with small steps: T(tau) = (1 - 1/e) T_c
    T, h = 0.0, 1e-5
    for _ in range(int(round(0.1 / h))):
        T += h * tail_rotor_thrust_rate(T, 3000.0, TAIL)
    assert T == pytest.approx(3000.0 * (1.0 - math.exp(-1.0)), rel=1e-4)
    assert tail_rotor_thrust_rate(0.0, 9000.0, TAIL) == pytest.approx(5000.0 / 0.1)  # limited command
    assert elevator_rate(0.0, 1.0, TAIL) == pytest.approx(math.radians(25.0) / 0.05)
