"""The airfoil drives the section model: a user table whose lift slope is half of NACA 0012's changes the
whirl-tower collective for the same thrust by what blade-element-momentum theory predicts.

Reference (independent of the compiled model): classical hover BEM on a flat disk, linear lift
C_l = a / sqrt(1 - M^2) (theta + twist - phi), profile drag C_D0, uniform inflow from momentum theory
v0 = sqrt(T / (2 rho A)). For one thrust T it gives the collective theta(a); the prediction is
Delta theta = theta(a / 2) - theta(a). The model's Delta theta includes everything the BEM leaves out (coning,
lag, Kirchhoff, pitch rate, Mach-dependent constants of the tabulated set against the fitted one); at 5 deg
collective the sections stay below 5 deg angle of attack on both tables, where those terms change the thrust by
well under 1 %, so the two Delta theta agree within a few %.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from model_runs import OMEGA, RIG_STEP_S, last_revolutions
from tiltwing.aero.airfoil import airfoil_model, lift_slope, load_airfoil
from tiltwing.aero.bl_constants import COL_CD0
from tiltwing.aero.blade_element import gauss_points
from tiltwing.aero.tables import AirfoilTable, write_c81
from tiltwing.config import aircraft_from_dict, load_aircraft, scenario_from_dict
from tiltwing.layout import OUT
from tiltwing.timeloop import run_records

THETA_FULL_DEG = 5.0


def half_lift_table(path):
    t = load_airfoil("naca0012")
    half = AirfoilTable(name="naca0012 half lift", alpha=t.alpha, mach=t.mach, cl=0.5 * t.cl, cd=t.cd, cm=t.cm)
    write_c81(half, path)
    return path


def whirl_thrust(ac, theta_deg: float) -> float:
    sc = scenario_from_dict({"solver": {"end_time_s": 3.0, "output_step_s": 0.002, "step_s": RIG_STEP_S},
                             "spin_up": {"rotor_speed_rad_s": OMEGA},
                             "rig": {"mode": "whirl_tower", "rotor_speed": "held", "collective": "fixed",
                                     "fixed_collective_deg": float(theta_deg)}})
    rec = run_records(ac, sc)
    return float(rec.diag[last_revolutions(rec.t, 4), OUT.thrust].mean())


def model_collective(ac, T: float, guess_deg: float) -> float:
    """The fixed collective (deg) at which the model's whirl-tower thrust is T (secant)."""
    x0, x1 = guess_deg, guess_deg + 1.0
    f0, f1 = whirl_thrust(ac, x0) - T, whirl_thrust(ac, x1) - T
    for _ in range(6):
        x0, x1, f0 = x1, x1 - f1 * (x1 - x0) / (f1 - f0), f1
        f1 = whirl_thrust(ac, x1) - T
        if abs(f1) < 1e-5 * T:
            break
    return x1


def bem_collective(ac, T: float, slope: float, cd0: float) -> float:
    """Collective (rad) at which classical hover BEM (module docstring) gives thrust T."""
    r = ac.rotor
    rho, a, c, R = ac.air.density_kg_m3, ac.air.speed_of_sound_m_s, r.chord_m, r.radius_m
    x, w = gauss_points(r.root_cutout_m, R, 64)
    tw = np.array([r.twist_at_rad(xi) for xi in x])
    v0 = math.sqrt(T / (2.0 * rho * math.pi * R * R))
    UT, UP = OMEGA * x, v0
    phi, V2 = np.arctan2(UP, UT), UT * UT + UP * UP
    M = np.sqrt(V2) / a

    def thrust(theta):
        cl = slope / np.sqrt(1.0 - M * M) * (theta + tw - phi)
        return r.blades * float(np.sum(w * 0.5 * rho * V2 * c * (cl * np.cos(phi) - cd0 * np.sin(phi))))

    return brentq(lambda th: thrust(th) - T, -0.5, 1.0)


@pytest.fixture(scope="module")
def case(tmp_path_factory):
    path = half_lift_table(tmp_path_factory.mktemp("airfoil") / "half.c81")
    full, half = load_aircraft(), aircraft_from_dict({"rotor": {"airfoil": str(path)}})
    T = whirl_thrust(full, THETA_FULL_DEG)
    return full, half, T, model_collective(half, T, 2 * THETA_FULL_DEG)


def test_the_user_table_sets_the_lift_slope(case):
    full, half, _, _ = case
    a_full = lift_slope(airfoil_model(load_airfoil(full.rotor.airfoil)))
    a_half = lift_slope(airfoil_model(load_airfoil(half.rotor.airfoil)))
    assert a_half == pytest.approx(0.5 * a_full, rel=1e-3)  # the C81 file keeps 4 decimals


def test_half_lift_slope_collective_change_matches_bem(case):
    full, half, T, theta_half = case
    a = lift_slope(airfoil_model(load_airfoil(full.rotor.airfoil)))
    cd0 = float(airfoil_model(load_airfoil(full.rotor.airfoil)).bl[0, COL_CD0])
    predicted = math.degrees(bem_collective(full, T, 0.5 * a, cd0) - bem_collective(full, T, a, cd0))
    measured = theta_half - THETA_FULL_DEG
    # measured: 1.470 deg against 1.484 deg predicted (-0.9 %) at T = 13.5 kN; the issue asks 5 %
    assert measured == pytest.approx(predicted, rel=0.05), (measured, predicted)
