"""Whirl tower in vacuum ("vacuum": true), rotor held at 40 rad/s, collective 0: flap and lag frequencies of the
assembled model from an initial perturbation, against the formulas from the blade's mass properties.

Flap (rigid blade + links about the flap hinge, A = I_rr, B = I_tt, C = I_nn, S first moment, e_f offset):
    nu_beta^2 = (C - A + e_f S) / B                                       (tests/multibody/test_mechanics.py)
Lag (blade about the lag hinge, with the lag spring k; the pitch is driven at 0, so the lag hinge axis is the
shaft direction):
    w_zeta^2 = (e_l S_zeta Omega^2 + k_zeta) / I_zeta
with the damper c: w_d = w_zeta sqrt(1 - z^2), z = c / (2 I_zeta w_zeta), envelope exp(-c t / (2 I_zeta)).

Flap perturbations of 0.4-1.0 deg about the gravity droop (-0.1 deg) keep the blades above the droop stop
(-2 deg): the stops are never touched (checked). Gravity is on; it shifts the equilibrium, not the frequency.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from model_runs import OMEGA, STEP_S, zero_crossing_period
from tiltwing.config import aircraft_from_dict, scenario_from_dict
from tiltwing.timeloop import run_records

FLAP0 = [1.0, 0.4, 0.7, 1.0]  # deg, per blade
LAG0 = [2.0, 1.0, 1.5, 0.5]  # deg, per blade


def vacuum_run(ac, end_time_s=3.0, flap0=FLAP0):
    sc = scenario_from_dict({
        "solver": {"end_time_s": end_time_s, "output_step_s": STEP_S},
        "spin_up": {"rotor_speed_rad_s": OMEGA},
        "rig": {"mode": "whirl_tower", "vacuum": True, "rotor_speed": "held", "collective": "fixed",
                "fixed_collective_deg": 0.0, "initial_flap_deg": flap0, "initial_lag_deg": LAG0},
    })
    return run_records(ac, sc)


def flap_frequency_formula(ac):
    r, b = ac.rotor, ac.blade
    e = r.flap_hinge_m
    li = b.link_inertia_kg_m2
    I_s, I_c, I_n = ac.blade_inertia_kg_m2
    parts = [(b.flap_link_mass_kg, ac.flap_link_cm_radius_m - e, (li, li, li)),
             (b.pitch_link_mass_kg, ac.pitch_link_cm_radius_m - e, (li, li, li)),
             (b.mass_kg, ac.blade_cm_radius_m - e, (I_s, I_c, I_n))]
    A = sum(p[2][0] for p in parts)
    B = sum(p[2][1] + p[0] * p[1] ** 2 for p in parts)
    C = sum(p[2][2] + p[0] * p[1] ** 2 for p in parts)
    S = sum(p[0] * p[1] for p in parts)
    assert abs(B - ac.flap_inertia_kg_m2) < 1e-9 * B and abs(S - ac.flap_first_moment_kg_m) < 1e-9 * S
    return math.sqrt((C - A + e * S) / B) * OMEGA  # rad/s


def lag_frequency_formula(ac):
    r = ac.rotor
    return math.sqrt((r.lag_hinge_m * ac.lag_first_moment_kg_m * OMEGA ** 2 + r.lag_spring_N_m_per_rad)
                     / ac.lag_inertia_kg_m2)


@pytest.fixture(scope="module")
def undamped():
    ac = aircraft_from_dict({"rotor": {"lag_damper_N_m_s_per_rad": 0.0}})
    return ac, vacuum_run(ac)


def test_flap_frequency(undamped):
    ac, rec = undamped
    w = flap_frequency_formula(ac)
    beta = rec.q("beta")
    assert beta.min() > ac.rotor.droop_stop_rad + math.radians(0.5)  # stops never touched
    assert beta.max() < ac.rotor.up_stop_rad
    for k in range(4):
        period, n = zero_crossing_period(rec.t, beta[:, k])
        assert n >= 30
        assert abs(2 * math.pi / period / w - 1.0) < 5e-3, (k, 2 * math.pi / period, w)
    # the configuration's textbook value 1 + e S / I agrees to 1e-4 here (C - A = B within 0.2 %)
    assert abs(ac.flap_frequency_per_rev * OMEGA / w - 1.0) < 1e-3


def test_lag_frequency_with_spring(undamped):
    ac, rec = undamped
    w = lag_frequency_formula(ac)
    assert abs(w / ac.lag_frequency_rad_s(OMEGA) - 1.0) < 1e-12
    zeta = rec.q("zeta")
    for k in range(4):
        period, n = zero_crossing_period(rec.t, zeta[:, k])
        assert n >= 14
        assert abs(2 * math.pi / period / w - 1.0) < 5e-3, (k, 2 * math.pi / period, w)
        # no damper, no aerodynamics: the amplitude is kept (energy is conserved by RK4 to ~1e-4 here)
        assert abs(np.ptp(zeta[-300:, k]) / np.ptp(zeta[:300, k]) - 1.0) < 1e-2


def test_lag_damped_frequency_and_decay(aircraft):
    """Default damper (23 % of critical): damped frequency within 0.5 %, envelope decay c / (2 I_zeta) within 2 %.
    Flap unperturbed (the Coriolis coupling 2 Omega beta beta_dot would force the lag at twice the flap
    frequency once the free lag motion has decayed)."""
    rec = vacuum_run(aircraft, end_time_s=2.0, flap0=[0.0] * 4)
    c, I = aircraft.rotor.lag_damper_N_m_s_per_rad, aircraft.lag_inertia_kg_m2
    wn = lag_frequency_formula(aircraft)
    z = c / (2 * I * wn)
    wd = wn * math.sqrt(1 - z * z)
    zeta = rec.q("zeta_0")
    x = zeta  # the equilibrium is zeta = 0 (no aerodynamics, pitch 0)
    s = np.sign(x)
    idx = np.where(s[:-1] * s[1:] < 0)[0]
    tc = rec.t[idx] - x[idx] * (rec.t[idx + 1] - rec.t[idx]) / (x[idx + 1] - x[idx])
    tc = tc[tc < 1.0]  # while the free motion (2 deg exp(-4.3 t)) dominates the 0.01 deg Coriolis forcing
    period = 2 * (tc[-1] - tc[0]) / (len(tc) - 1)
    assert abs(2 * math.pi / period / wd - 1.0) < 5e-3, (2 * math.pi / period, wd)
    # envelope: successive extrema of the same sign
    peaks = [np.max(np.abs(x[idx[i]:idx[i + 1] + 1])) for i in range(len(idx) - 1)]
    times = [rec.t[idx[i] + np.argmax(np.abs(x[idx[i]:idx[i + 1] + 1]))] for i in range(len(idx) - 1)]
    n = sum(t < 1.0 for t in times)
    rate = -np.polyfit(times[:n], np.log(peaks[:n]), 1)[0]
    assert abs(rate / (c / (2 * I)) - 1.0) < 0.02, (rate, c / (2 * I))
