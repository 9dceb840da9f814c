"""Whirl tower in hover at 40 rad/s, fixed collective: inflow, thrust and coning of the assembled model against
momentum theory, an independent steady blade-element trim (steady_rotor.py) and the moment balance about the
flap hinge (docs/model.md, "Verification").

Collectives 4, 8 and 12 deg: the largest section angle of attack is 6.1 deg (12 deg collective), below the
blend to the static table (blend_start_deg = 22 deg) and below the Kirchhoff break alpha1(M) (8.9 deg at the
tip Mach 0.58, 15 deg at the root), so every section is on the attached branch of the Beddoes-Leishman model
(f > 0.7); the thrust peaks near 16 deg collective, C_T/sigma = 0.166 (docs/model.md).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from model_runs import OMEGA, hover_run, last_revolutions
from steady_rotor import BladeModel, linear_coning, textbook_bem_thrust
from tiltwing.aero.bl_constants import COL_ALPHA1, N_COLS, bl_at_mach, bl_table
from tiltwing.aero.blade_element import gauss_points
from tiltwing.layout import OUT

COLLECTIVES = (4.0, 8.0, 12.0)
N_REV = 4  # revolutions averaged at the end of the 3 s run (19 revolutions; the slowest transient, the lag
#            mode at 23 % of critical and 18.8 rad/s, has decayed by exp(-4.3 x 2.4) = 3e-5 by then)


def steady(rec):
    """Means over the last N_REV revolutions: thrust (N), v0 (m/s), beta, zeta (rad, blade mean)."""
    m = last_revolutions(rec.t, N_REV)
    g = rec.diag[m]
    beta, zeta = rec.q("beta")[m], rec.q("zeta")[m]
    return dict(T=g[:, OUT.thrust].mean(), T_ripple=np.ptp(g[:, OUT.thrust]), v0=g[:, OUT.v0].mean(),
                beta=beta.mean(), zeta=zeta.mean(),
                beta_spread=np.ptp(beta), alpha=rec.sec[m][:, :, :, 0], speed=rec.sec[m][:, :, :, 1])


@pytest.fixture(scope="module")
def oracle(aircraft):
    """Independent steady trims (64-point Gauss quadrature over the same span), keyed by collective."""
    r = aircraft.rotor
    x, w = gauss_points(r.root_cutout_m, r.radius_m, 64)
    out = {}
    for th in COLLECTIVES:
        full = BladeModel(aircraft, OMEGA, math.radians(th), x, w).trim()
        classical = textbook_bem_thrust(aircraft, OMEGA, math.radians(th), x, w)
        out[th] = (full, classical)
    return out


@pytest.mark.parametrize("collective", COLLECTIVES)
def test_inflow_settles_to_momentum_theory(aircraft, collective):
    """v0 -> sqrt(T / (2 rho A)) with T the model's own thrust, averaged over whole revolutions."""
    s = steady(hover_run(collective))
    rho, A = aircraft.air.density_kg_m3, aircraft.disk_area_m2
    v_mt = math.sqrt(s["T"] / (2.0 * rho * A))
    assert abs(s["v0"] / v_mt - 1.0) < 5e-3, (s["v0"], v_mt)
    # an axisymmetric rotor on a clamped hub: the 4/rev ripple is zero up to the decayed transient
    assert s["T_ripple"] < 1e-3 * s["T"]


def test_sections_stay_attached(aircraft):
    """The chosen collectives keep every section in the attached range of the section model."""
    s = steady(hover_run(max(COLLECTIVES)))
    row = np.empty(N_COLS)
    alpha, mach = s["alpha"][-1].ravel(), s["speed"][-1].ravel() / aircraft.air.speed_of_sound_m_s
    assert np.all(np.abs(alpha) < aircraft.rotor.blend_start_rad)
    for a, M in zip(alpha, mach):
        bl_at_mach(M, bl_table, row)
        assert abs(a) < row[COL_ALPHA1], (math.degrees(a), M)


@pytest.mark.parametrize("collective", COLLECTIVES)
def test_thrust_matches_independent_blade_element_trim(oracle, collective):
    """Same assumptions as the model (docs/model.md "Steady hover trim"): exact blade geometry with coning and
    lag, steady attached Beddoes-Leishman section (C_Na0 / sqrt(1 - M^2), Kirchhoff factor, C_D0,
    leading-edge suction eta, pitch-rate term q c / 2V of the coned blade), uniform momentum inflow, no tip
    loss. Measured agreement ~3e-5; asserted 0.5 % (the oracle drops the section pitching moment's virtual
    work and uses 64 instead of 8 Gauss points, both < 1e-4)."""
    s = steady(hover_run(collective))
    full, _ = oracle[collective]
    assert abs(s["T"] / full.thrust - 1.0) < 5e-3, (s["T"], full.thrust)
    assert abs(s["v0"] / full.v0 - 1.0) < 5e-3


@pytest.mark.parametrize("collective", COLLECTIVES)
def test_thrust_near_textbook_blade_element_momentum(oracle, collective):
    """The textbook BEM (flat disk, C_l = C_Na0 alpha / sqrt(1 - M^2), C_d = C_D0) is within 5 %: the model's
    extra terms, each of 0.5-3.5 % and partly cancelling (docs/model.md table), are the Kirchhoff factor
    (-), the pitch-rate (virtual camber) term of the coned blade (+), coning (-) and the pitch change beta zeta
    of the lag hinge outboard of the pitch bearing (+). Measured -1.6, -3.0, -3.4 %."""
    s = steady(hover_run(collective))
    _, (T_bem, _) = oracle[collective]
    assert abs(s["T"] / T_bem - 1.0) < 0.05, (s["T"], T_bem)


@pytest.mark.parametrize("collective", COLLECTIVES)
def test_coning_and_lag_from_moment_balance(aircraft, oracle, collective):
    """Coning beta0: (i) the exact steady moment balance of the oracle (gravity, centrifugal potential of the
    three bodies, lag spring, aerodynamic generalized forces), within 0.5 % (measured 1e-4); (ii) the linearised
    balance about the hinges (steady_rotor.linear_coning, derived in docs/model.md) with the oracle's
    aerodynamic moments, within 5 % (measured 0.01, 0.2, 1.0 %); the lag angle of the same balance within 6 %
    (measured 0.07, 1.1, 4.1 %: at 12 deg it is the difference of the aerodynamic lag moment, -4.5 kN m, and the
    flap-lag coupling moment Omega^2 K beta, +10 kN m, so the linearisation error is doubled). All blades alike
    (axisymmetric)."""
    s = steady(hover_run(collective))
    full, _ = oracle[collective]
    assert s["beta_spread"] < 1e-6
    assert abs(s["beta"] / full.beta - 1.0) < 5e-3, (math.degrees(s["beta"]), math.degrees(full.beta))
    assert abs(s["zeta"] / full.zeta - 1.0) < 5e-3, (math.degrees(s["zeta"]), math.degrees(full.zeta))
    beta_lin, zeta_lin, _ = linear_coning(aircraft, OMEGA, math.radians(collective), full.flap_moment,
                                          full.lag_moment)
    assert abs(s["beta"] / beta_lin - 1.0) < 0.05, (math.degrees(s["beta"]), math.degrees(beta_lin))
    assert abs(s["zeta"] / zeta_lin - 1.0) < 0.06, (math.degrees(s["zeta"]), math.degrees(zeta_lin))
    # the blades stay clear of the flap stops
    assert aircraft.rotor.droop_stop_rad < s["beta"] < aircraft.rotor.up_stop_rad


def test_thrust_rises_with_collective():
    T = [steady(hover_run(th))["T"] for th in COLLECTIVES]
    assert T[0] < T[1] < T[2]
