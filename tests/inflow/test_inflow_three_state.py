"""Three-state Pitt-Peters inflow (inflow/three_state.py): the kernel against the uniform model, momentum theory
and the Pitt-Peters longitudinal gradient.

Oracles: the uniform model of inflow/pitt_peters.py (independent code, tested against momentum theory in
test_inflow_pitt_peters.py); local momentum theory of a linearly varying disk loading in hover (docs/inflow.md);
Pitt & Peters' k_x = (15 pi / 32) tan(chi / 2) with chi = atan(V_ip / (V_ax + v0)) computed here.
"""

import math

import numpy as np
import pytest
from scipy.optimize import fsolve

from tiltwing.inflow.pitt_peters import M11_PETERS, inflow_rate, momentum_v0
from tiltwing.inflow.three_state import three_state_rate

# fsolve stops "without good progress" once the residual is at round-off; the residual is asserted instead
pytestmark = pytest.mark.filterwarnings("ignore:The iteration is not making good progress")

RHO, R = 1.225, 5.0
A = math.pi * R * R


def rate(v, T, Mc=0.0, Ls=0.0, V_ax=0.0, V_ip=0.0, psi_w=0.0):
    out = np.zeros(3)
    three_state_rate(np.asarray(v, float), T, Mc, Ls, V_ax, V_ip, math.cos(psi_w), math.sin(psi_w), RHO, R,
                     M11_PETERS, out)
    return out


def steady(T, Mc=0.0, Ls=0.0, V_ax=0.0, V_ip=0.0, psi_w=0.0):
    v0 = momentum_v0(T, V_ax, V_ip, RHO, R)
    sol = fsolve(lambda v: rate(v, T, Mc, Ls, V_ax, V_ip, psi_w), [v0, 0.0, 0.0], xtol=1e-12)
    assert np.abs(rate(sol, T, Mc, Ls, V_ax, V_ip, psi_w)).max() < 1e-9  # m/s^2: a steady state
    return sol


@pytest.mark.parametrize("v0, T, V_ax", [(8.0, 2.0e4, 0.0), (3.0, 2.0e4, 15.0), (12.0, -1.0e4, 40.0)])
def test_axial_flow_mean_state_equals_the_uniform_model(v0, T, V_ax):
    """V_ip = 0 (hover, climb, propeller): dv0/dt is the uniform model's to round-off, whatever v1c, v1s."""
    r3 = rate([v0, 0.7, -0.4], T, 300.0, -200.0, V_ax, 0.0)
    assert r3[0] == pytest.approx(inflow_rate(v0, T, V_ax, 0.0, RHO, R, M11_PETERS), rel=1e-12, abs=1e-12)


def test_hover_steady_state_is_momentum_theory_and_the_harmonics_vanish():
    v = steady(2.0e4)
    assert v[0] == pytest.approx(math.sqrt(2.0e4 / (2 * RHO * A)), rel=1e-10)
    assert abs(v[1]) < 1e-10 and abs(v[2]) < 1e-10


def test_hover_harmonic_gain_is_local_momentum_theory():
    """Hover, a roll moment L_s (thrust moment toward psi = 90 deg): local momentum theory of the loading
    dp = 4 rho v_h v1s (r/R) sin psi gives L_s = rho A R v_h v1s, i.e. v1s = L_s / (rho A R v_h)."""
    T, Ls = 2.0e4, 3.0e3
    v_h = math.sqrt(T / (2 * RHO * A))
    v = steady(T, Ls=Ls)
    assert v[2] == pytest.approx(Ls / (RHO * A * R * v_h), rel=1e-9)
    assert abs(v[1]) < 1e-10


@pytest.mark.parametrize("V_ip", [5.0, 15.0, 40.0, 80.0])
def test_edgewise_gradient_is_pitt_peters_kx_of_the_wake_skew(V_ip):
    """No hub moment: steady v1c / v0 = (15 pi / 32) tan(chi/2), chi = atan(V_ip / (V_ax + v0)) of the state."""
    T, V_ax = 2.0e4, 2.0
    v = steady(T, V_ax=V_ax, V_ip=V_ip)
    chi = math.atan2(V_ip, V_ax + v[0])
    assert v[1] / v[0] == pytest.approx(15 * math.pi / 32 * math.tan(chi / 2), rel=1e-9)
    assert abs(v[2]) < 1e-10
    # the mean state is still momentum theory's (the coupling leaves v0 alone when M_c = 0)
    assert v[0] == pytest.approx(momentum_v0(T, V_ax, V_ip, RHO, R), rel=1e-9)


def test_the_harmonics_turn_with_the_downstream_direction():
    """The same flight with the in-plane flow turned by psi_w: the harmonic vector turns by psi_w."""
    base = steady(2.0e4, Mc=500.0, V_ax=1.0, V_ip=20.0)
    pw = 2.0
    c, s = math.cos(pw), math.sin(pw)
    Mc, Ls = 500.0 * c, 500.0 * s  # the moment turns with the flow
    turned = steady(2.0e4, Mc=Mc, Ls=Ls, V_ax=1.0, V_ip=20.0, psi_w=pw)
    assert turned[0] == pytest.approx(base[0], rel=1e-10)
    assert turned[1] == pytest.approx(base[1] * c - base[2] * s, rel=1e-8, abs=1e-10)
    assert turned[2] == pytest.approx(base[1] * s + base[2] * c, rel=1e-8, abs=1e-10)


def test_finite_at_rest_and_in_reversed_flow():
    assert np.all(rate([0.0, 0.0, 0.0], 0.0) == 0.0)
    assert np.all(np.isfinite(rate([0.0, 0.1, 0.1], 100.0, 10.0, 10.0)))
    r = rate([-3.0, 0.5, 0.2], 1.0e4, 0.0, 0.0, -20.0, 10.0)  # windmill brake side: |V_ax + v0| used for chi
    assert np.all(np.isfinite(r))
