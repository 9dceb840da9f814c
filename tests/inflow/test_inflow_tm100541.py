"""The rotor of NASA TM-100541 at mu = 0.23, trimmed to the measured condition (C_T = 0.0063, zero first-harmonic
flapping; src/tiltwing/data/inflow/tm100541_mu023.toml), against the laser-velocimeter inflow it measured
(src/tiltwing/data/inflow/nasa_tm100541_mu023.csv). docs/inflow.md shows the figure and the numbers
(scripts/validation_inflow.py); these tests hold what each model gets right and how far it is off.
"""

from __future__ import annotations

import functools
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from tiltwing.config import load_aircraft, load_scenario
from tiltwing.layout import OUT
from tiltwing.timeloop import run_records

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "src" / "tiltwing" / "data" / "inflow"
sys.path.insert(0, str(ROOT / "scripts"))
from validation_inflow import CT_MEASURED, fit_harmonics, measured, model_lambda  # noqa: E402


@functools.lru_cache(maxsize=None)
def trimmed(inflow: str):
    """(C_T, flap (b0, b1c, b1s) deg, (lambda0, lambda1c, lambda1s)) of the rig at the packaged trim."""
    ac = load_aircraft(DATA / "tm100541_rotor.toml")
    ac = ac.model_copy(update={"rotor": ac.rotor.model_copy(update={"inflow": inflow})})
    sc = load_scenario(DATA / "tm100541_mu023.toml")
    rec = run_records(ac, sc)
    Om, R = sc.spin_up.rotor_speed_rad_s, ac.rotor.radius_m
    m = rec.t > rec.t[-1] - 5 * 2 * math.pi / Om
    g = rec.diag[m]
    CT = g[:, OUT.thrust].mean() / (ac.air.density_kg_m3 * math.pi * R**2 * (Om * R) ** 2)
    psi = rec.q("psi")[m]
    A = np.column_stack([np.ones_like(psi), np.cos(psi), np.sin(psi)])
    flap = np.degrees(np.linalg.lstsq(A, rec.q("beta")[m][:, 0], rcond=None)[0])
    lam = np.array([g[:, OUT.v0].mean(), g[:, OUT.v1c].mean(), g[:, OUT.v1s].mean()]) / (Om * R)
    return CT, flap, lam


def test_the_rig_is_trimmed_to_the_measured_condition():
    CT, flap, _ = trimmed("three_state")
    assert CT == pytest.approx(CT_MEASURED, rel=0.01)
    assert abs(flap[1]) < 0.05 and abs(flap[2]) < 0.05  # deg


def test_the_data_fit_has_the_fore_aft_gradient_and_no_lateral_one():
    psi, r, lam = measured()
    fit = fit_harmonics(psi, r, lam)
    assert fit == pytest.approx([0.0062, 0.0251, -0.0004], abs=1e-4)


def test_three_state_gets_the_fore_aft_gradient_uniform_only_the_mean():
    """The three-state model: lambda1c 0.0179 against the measured 0.0251 (71 %), lambda1s ~ 0 as measured,
    rms error over the 139 points 0.010 against the uniform model's 0.016. Both models' lambda0, 0.0136, is
    twice the fitted 0.0062: the measurement plane lies a chord above the disk and the root upwash and the tip
    vortices (psi = 90 deg) lie outside a linear inflow."""
    psi, r, lam = measured()
    fit = fit_harmonics(psi, r, lam)
    _, _, three = trimmed("three_state")
    _, _, uni = trimmed("uniform")
    assert uni[1] == 0.0 and uni[2] == 0.0
    assert three[0] == pytest.approx(uni[0], rel=0.02)
    assert 0.6 < three[1] / fit[1] < 0.85
    assert abs(three[2]) < 0.002
    rms = {k: np.sqrt(np.mean((lam - model_lambda(v, psi, r)) ** 2)) for k, v in (("3", three), ("u", uni))}
    assert rms["3"] < 0.7 * rms["u"]
