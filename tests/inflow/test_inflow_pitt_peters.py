"""Pitt-Peters uniform inflow: steady state = momentum theory, dynamics, edge cases.

Reference numbers, the packaged aircraft (reference_aircraft.toml): R = 5 m, rho = 1.225 kg/m^3, hover thrust
= weight = 2000 kg g = 19.61 kN, v_h = sqrt(T/(2 rho A)) = 10.096 m/s, M11 = 8/(3 pi) ("peters").
References: momentum theory's closed-form roots; the exact solutions of the uniform equation after a thrust
step in hover and axial climb (a Riccati equation with constant coefficients, tanh / two-root form).
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.integrate import solve_ivp

from tiltwing.config import load_aircraft
from tiltwing.inflow.pitt_peters import (
    M11_CORRECTED,
    M11_PETERS,
    apparent_mass,
    disk_flow_components,
    hover_induced_velocity,
    hover_time_constant,
    inflow_rate,
    momentum_v0,
)

AC = load_aircraft()
RHO, R = AC.air.density_kg_m3, AC.rotor.radius_m
T_HOVER = AC.total_mass_kg * AC.air.gravity_m_s2  # hover: thrust = weight (the wing is edge-on, no download)
M11_SHIPPED = apparent_mass(AC.rotor.apparent_mass)
A = math.pi * R * R
V_H = math.sqrt(T_HOVER / (2 * RHO * A))  # momentum theory
V_CLIMB = 29.676  # m/s, the flown climb's peak speed (test_schedules_flown: A (T/2 - r/2 - 5 r_m/16))


def test_constants_and_names():
    assert M11_PETERS == pytest.approx(0.848826363, rel=1e-9)
    assert M11_CORRECTED == pytest.approx(0.543248872, rel=1e-9)
    assert apparent_mass("peters") == M11_PETERS
    assert apparent_mass(" Corrected ") == M11_CORRECTED
    with pytest.raises(ValueError, match="peters"):
        apparent_mass("glauert")


def test_hover_values():
    # shipped aircraft: v_h = sqrt(19613.3 N/(2 1.225 kg/m^3 78.54 m^2)) = 10.0960 m/s; the linearised hover
    # time constant M11 R/(4 v_h) = 0.10509 s (measured from the ODE in test_hover_perturbation_time_constant)
    assert (RHO, R, AC.total_mass_kg, M11_SHIPPED) == (1.225, 5.0, 2000.0, M11_PETERS)
    assert V_H == pytest.approx(10.09595, rel=1e-6)
    assert hover_induced_velocity(T_HOVER, RHO, R) == pytest.approx(V_H, rel=1e-15)
    assert momentum_v0(T_HOVER, 0.0, 0.0, RHO, R) == pytest.approx(V_H, rel=1e-15)
    assert hover_time_constant(T_HOVER, RHO, R, M11_PETERS) == pytest.approx(0.1050949, rel=1e-6)
    with pytest.raises(ValueError):
        hover_time_constant(0.0, RHO, R, M11_PETERS)


def test_kernel_finite_at_rest():
    # T = 0, v0 = 0, V = 0: equilibrium, exactly 0; thrust from rest: T / (rho A M11 R), no division by a speed
    assert inflow_rate(0.0, 0.0, 0.0, 0.0, RHO, R, M11_PETERS) == 0.0
    assert inflow_rate(0.0, T_HOVER, 0.0, 0.0, RHO, R, M11_PETERS) == pytest.approx(
        T_HOVER / (RHO * A * M11_PETERS * R), rel=1e-14)
    # steady state is a root of the kernel
    assert abs(inflow_rate(V_H, T_HOVER, 0.0, 0.0, RHO, R, M11_PETERS)) < 1e-12


def test_kernel_mirror_symmetry():
    # odd under (T, V_ax, v0) -> -(T, V_ax, v0): negative thrust is the mirror of positive thrust
    for v0, T, Vax, Vip in [(3.0, 2e4, 10.0, 4.0), (-1.0, -7e3, 100.0, 9.0), (12.0, 3e4, -25.0, 0.0)]:
        f = inflow_rate(v0, T, Vax, Vip, RHO, R, M11_PETERS)
        g = inflow_rate(-v0, -T, -Vax, Vip, RHO, R, M11_PETERS)
        assert g == pytest.approx(-f, rel=1e-14)


@pytest.mark.parametrize("V_c", [0.0, 2.0, 10.0, V_CLIMB, 100.0])
def test_axial_climb_closed_form(V_c):
    exact = -V_c / 2 + math.sqrt((V_c / 2) ** 2 + V_H**2)
    assert momentum_v0(T_HOVER, V_c, 0.0, RHO, R) == pytest.approx(exact, rel=4e-15)  # measured <= 5.6e-16


@pytest.mark.parametrize("V_d", [2.5, 3.0, 6.0])  # descent speed in units of v_h, beyond 2 v_h
def test_windmill_brake_descent_closed_form(V_d):
    # T > 0, V_ax = -V_d v_h: momentum theory's windmill-brake root v = -V/2 - sqrt(V^2/4 - v_h^2), V = V_ax
    V = -V_d * V_H
    exact = -V / 2 - math.sqrt(V * V / 4 - V_H**2)
    v = momentum_v0(T_HOVER, V, 0.0, RHO, R)
    assert v == pytest.approx(exact, rel=4e-15)  # measured <= 6.7e-16
    assert V + 2 * v < 0.0  # all of the stream tube flows up: a consistent momentum-theory state


def test_windmilling_propeller():
    # T < 0 in propeller mode at V_ax = 100 m/s: v0 = -(V/2 - sqrt(V^2/4 - v_h^2)), small and negative
    T = -7000.0
    vh = hover_induced_velocity(T, RHO, R)
    exact = -(50.0 - math.sqrt(2500.0 - vh * vh))
    assert momentum_v0(T, 100.0, 0.0, RHO, R) == pytest.approx(exact, rel=5e-14)  # measured 8.7e-15 (cancellation)
    assert exact == pytest.approx(-0.3652, abs=1e-3)


def test_vortex_ring_region_is_normal_branch_continuation():
    # -2 v_h < V_ax < 0: no momentum solution; the uniform model's root is x = -a/2 + sqrt(a^2/4 + 1)
    for a in (-0.5, -1.0, -1.9):
        x = momentum_v0(T_HOVER, a * V_H, 0.0, RHO, R) / V_H
        assert x == pytest.approx(-a / 2 + math.sqrt(a * a / 4 + 1), rel=1e-14)  # measured <= 1.3e-15


@pytest.mark.parametrize("V", [50.0, 100.0, 150.0])
def test_forward_flight_high_mu(V):
    # edgewise flight: v0 sqrt(V^2 + v0^2) = T/(2 rho A) exactly, v0 ~ T/(2 rho A V) to O((v0/V)^2)
    v = momentum_v0(T_HOVER, 0.0, V, RHO, R)
    approx = T_HOVER / (2 * RHO * A * V)
    assert 2 * v * math.sqrt(V * V + v * v) * RHO * A == pytest.approx(T_HOVER, rel=1e-13)
    assert abs(v / approx - 1) <= (approx / V) ** 2  # the approximation's own error, 1/2 (v/V)^2 < bound


@settings(max_examples=200, deadline=None)
@given(
    T=st.floats(-6e4, 6e4).filter(lambda x: abs(x) > 1.0),
    V_ax=st.floats(-120.0, 120.0),
    V_ip=st.floats(0.0, 120.0),
)
def test_momentum_root_property(T, V_ax, V_ip):
    v = momentum_v0(T, V_ax, V_ip, RHO, R)
    w = T / (RHO * A)
    assert math.copysign(1.0, v) == math.copysign(1.0, T)
    VT = math.hypot(V_ip, V_ax + v)
    assert 2 * VT * v == pytest.approx(w, rel=1e-10)
    # nearest root to zero: the residual keeps the sign of -T between 0 and v (sampled)
    for f in np.linspace(0.0, 1.0, 41)[1:-1]:
        vv = f * v
        assert (w - 2 * math.hypot(V_ip, V_ax + vv) * vv) * math.copysign(1.0, T) > -1e-9 * abs(w)


def _settle(T, V_ax, V_ip, M11, t_end, v_init=0.0):
    f = lambda t, y: [inflow_rate(y[0], T, V_ax, V_ip, RHO, R, M11)]
    sol = solve_ivp(f, (0.0, t_end), [v_init], method="LSODA", rtol=1e-11, atol=1e-12)
    return sol.y[0, -1]


@pytest.mark.parametrize(
    "T, V_ax, V_ip",
    [
        (T_HOVER, 0.0, 0.0),        # hover
        (T_HOVER, 10.0, 0.0),       # axial climb
        (T_HOVER, 5.0, 30.0),       # climbing forward flight
        (7000.0, 100.0, 9.0),       # propeller mode, cruise
        (T_HOVER, -3.0 * V_H, 0.0),  # fast axial descent: windmill-brake root reached from v0 = 0
        (-7000.0, 100.0, 0.0),      # windmilling propeller
    ],
)
def test_ode_settles_to_momentum_theory(T, V_ax, V_ip):
    # slowest case: hover, tau = 0.105 s; 5 s is > 45 time constants, so the transient is below 1e-19 and
    # the fixed point damps the solver's error: measured <= 3e-15 relative; tolerance 2e-14
    v_ss = _settle(T, V_ax, V_ip, M11_PETERS, 5.0)
    assert v_ss == pytest.approx(momentum_v0(T, V_ax, V_ip, RHO, R), rel=2e-14)


@pytest.mark.parametrize("M11", [M11_PETERS, M11_CORRECTED])
def test_hover_perturbation_time_constant(M11):
    # linearised: d(dv)/dt = -(4 v_h / (M11 R)) dv. The exact rate is (1/tau)(1 + dv/(2 v_h)): with a 1e-4
    # perturbation the decay is faster by at most 5e-5 (measured 1.4e-5 on the fitted slope); tolerance 5e-5.
    tau = hover_time_constant(T_HOVER, RHO, R, M11)
    dv0 = 1e-4 * V_H
    f = lambda t, y: [inflow_rate(y[0], T_HOVER, 0.0, 0.0, RHO, R, M11)]
    t = np.linspace(0.0, 3 * tau, 31)
    sol = solve_ivp(f, (0.0, t[-1]), [V_H + dv0], t_eval=t, method="LSODA", rtol=1e-12, atol=1e-14)
    slope = np.polyfit(t, np.log(sol.y[0] - V_H), 1)[0]
    assert 0.0 <= 1.0 - (-1.0 / slope) / tau <= 5e-5


def test_disk_flow_components():
    # helicopter mode (n = +Z), climbing at 10 m/s and drifting forward at 3 m/s
    assert disk_flow_components(3.0, 0.0, 10.0, 0.0, 0.0, 1.0) == pytest.approx((10.0, 3.0), rel=1e-15)
    # propeller mode at 85 deg tilt, flying forward at 100 m/s: V_ax = 100 sin 85, V_ip = 100 cos 85
    d = math.radians(85.0)
    Vax, Vip = disk_flow_components(100.0, 0.0, 0.0, math.sin(d), 0.0, math.cos(d))
    assert Vax == pytest.approx(99.61947, rel=1e-6)
    assert Vip == pytest.approx(8.715574, rel=1e-6)


def _response(T, V_ax, M11, t):
    f = lambda _, y: [inflow_rate(y[0], T, V_ax, 0.0, RHO, R, M11)]
    sol = solve_ivp(f, (0.0, t[-1]), [0.0], t_eval=t, method="DOP853", rtol=1e-12, atol=1e-13 * V_H)
    return sol.y[0]


@pytest.mark.parametrize("M11", [M11_PETERS, M11_CORRECTED])
def test_hover_thrust_step_from_rest_is_exact_tanh(M11):
    # Hover (V = 0, v0 >= 0): M11 R dv/dt = 2 (v_h^2 - v^2), a Riccati equation; from v0 = 0,
    # v(t) = v_h tanh(t / (2 tau)), tau = M11 R/(4 v_h): 76 % of v_h after 2 tau, not the 86 % of a linear lag.
    # Shipped aircraft at its weight. Integration (DOP853, rtol 1e-12): measured <= 4.3e-12 v_h; tol 2e-11.
    # At t = 2 tau: measured 3e-14 relative; tolerance 3e-13.
    tau = M11 * R / (4 * V_H)
    t = np.linspace(0.0, 12 * tau, 121)
    v = _response(T_HOVER, 0.0, M11, t)
    assert np.abs(v - V_H * np.tanh(t / (2 * tau))).max() <= 2e-11 * V_H
    assert v[20] / V_H == pytest.approx(math.tanh(1.0), rel=3e-13)  # t = 2 tau


@pytest.mark.parametrize("V_c", [10.0, V_CLIMB])
def test_climb_thrust_step_from_rest_two_root_solution(V_c):
    # Axial climb at V (V + v > 0): M11 R dv/dt = -2 (v - v1)(v - v2), v1,2 = -V/2 +- sqrt(V^2/4 + v_h^2) the
    # momentum roots. From v0 = 0: (v - v1)/(v - v2) = (v1/v2) exp(-lambda t), lambda = 2 (v1 - v2)/(M11 R),
    # i.e. v = (v1 - q v2)/(1 - q), q = (v1/v2) exp(-lambda t). V_CLIMB = 29.7 m/s is the flown climb's peak
    # speed. Measured <= 5.3e-12 v1 (integration); tolerance 2e-11.
    v1 = -V_c / 2 + math.sqrt(V_c * V_c / 4 + V_H * V_H)
    v2 = -V_c / 2 - math.sqrt(V_c * V_c / 4 + V_H * V_H)
    lam = 2 * (v1 - v2) / (M11_SHIPPED * R)
    t = np.linspace(0.0, 10 / lam, 101)
    q = (v1 / v2) * np.exp(-lam * t)
    v = _response(T_HOVER, V_c, M11_SHIPPED, t)
    assert np.abs(v - (v1 - q * v2) / (1 - q)).max() <= 2e-11 * v1
    assert v1 == pytest.approx(momentum_v0(T_HOVER, V_c, 0.0, RHO, R), rel=4e-15)  # the steady root it tends to
