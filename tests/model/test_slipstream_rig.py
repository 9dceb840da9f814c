"""The wing in the rotor's slipstream on the whirl tower (docs/aerodynamics.md, "The wing in the slipstream").

Hover at tilt 0: the slipstream runs along the chord, so the wing carries no lift and a download equal to the
profile drag in the slipstream, D = (1/2) rho v_s^2 f S c_d(0), v_s = v_h (1 + z / sqrt(z^2 + R^2)).
Partial tilt: the tower holds the shaft vertical, and a wind -V (cos delta, 0, sin delta) is the flight at speed
V and tilt delta; the wing force is the momentum-theory estimate of the docs, computed here from the measured
thrust (momentum_v0), the slipstream relations and the airfoil table, in plain numpy.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from model_runs import RIG_STEP_S, last_revolutions
from tiltwing.aero.airfoil import load_airfoil
from tiltwing.config import aircraft_from_dict, scenario_from_dict
from tiltwing.inflow.pitt_peters import momentum_v0
from tiltwing.layout import OUT
from tiltwing.timeloop import run_records

OMEGA = 40.0


def tower(wind, station=0.0, collective=8.0, end=3.0):
    ac = aircraft_from_dict({"wing": {"slipstream": True, "rotor_station_m": station}})
    sc = scenario_from_dict({
        "solver": {"end_time_s": end, "output_step_s": 0.002, "step_s": RIG_STEP_S},
        "spin_up": {"rotor_speed_rad_s": OMEGA},
        "rig": {"mode": "whirl_tower", "rotor_speed": "held", "collective": "fixed",
                "fixed_collective_deg": collective, "wind_m_s": list(wind)}})
    rec = run_records(ac, sc)
    g = rec.diag[last_revolutions(rec.t, 4, OMEGA)]
    return ac, {k: g[:, getattr(OUT, k)].mean() for k in ("thrust", "wing_Fx", "wing_Fz", "wing_lift", "wing_drag",
                                                           "wing_immersed", "V_ax", "V_ip")}


def table(ac):
    t = load_airfoil(ac.wing.airfoil)
    return lambda a: (np.interp(a, t.alpha, t.cl[0]), np.interp(a, t.alpha, t.cd[0]))


def slipstream(ac, T, V_ax, V_ip):
    """(v_s, f) from momentum theory: the docs' estimate."""
    R, rho, z = ac.rotor.radius_m, ac.air.density_kg_m3, ac.slipstream_distance_m
    v0 = momentum_v0(T, V_ax, V_ip, rho, R)
    v_s = v0 * (1 + z / math.hypot(z, R))
    R_s = R * math.sqrt((V_ax + v0) / (V_ax + v_s))
    b, y = ac.wing.span_m, ac.wing.rotor_station_m
    f = max(0.0, min(b / 2, y + R_s) - max(-b / 2, y - R_s)) / b
    return v_s, f


def part_force(W, S, rho, cl_cd):
    """2D force (x, z) on a wing part of area S with the chord along +z, the normal along -x, in the air W."""
    wc, wn = W[1], -W[0]  # components along the chord (z) and the normal (-x)
    alpha = math.atan2(wn, -wc)
    cl, cd = cl_cd(alpha)
    q = 0.5 * rho * (wc * wc + wn * wn) * S
    V = math.hypot(wc, wn)
    drag = q * cd * np.array([W[0], W[1]]) / V  # along the flow
    lift = q * cl * np.array([wc, wn]) / V  # (w_n c - w_c n) in (x, z): c = (0, 1), n = (-1, 0)
    return drag + lift


def test_hover_at_tilt_0_the_wing_carries_its_profile_drag_in_the_slipstream():
    ac, s = tower((0.0, 0.0, 0.0))
    v_s, f = slipstream(ac, s["thrust"], 0.0, 0.0)
    _, cd0 = table(ac)(0.0)
    download = 0.5 * ac.air.density_kg_m3 * v_s**2 * f * ac.wing.area_m2 * cd0
    assert f == pytest.approx(1.0) and s["wing_immersed"] == pytest.approx(1.0)  # 2 R_s = 8.8 m > 8 m span
    assert -s["wing_Fz"] == pytest.approx(download, rel=1e-5)  # measured: 9.40 N at T = 28.0 kN, to 1e-7
    assert abs(s["wing_Fx"]) < 1e-6 * s["thrust"]  # no lift: the slipstream runs along the chord


@pytest.mark.parametrize("delta_deg", [30.0, 60.0])
def test_partial_tilt_wing_force_follows_the_momentum_estimate(delta_deg):
    """Rotor at 3 m from mid-span (part of the wing outside the slipstream), V = 20 m/s."""
    V, d = 20.0, math.radians(delta_deg)
    wind = (-V * math.cos(d), 0.0, -V * math.sin(d))
    ac, s = tower(wind, station=3.0, collective=10.0)
    v_s, f = slipstream(ac, s["thrust"], s["V_ax"], s["V_ip"])
    assert s["V_ax"] == pytest.approx(V * math.sin(d), rel=1e-9)
    assert 0.3 < f < 1.0 and s["wing_immersed"] == pytest.approx(f, rel=0.01)
    rho, S, cl_cd = ac.air.density_kg_m3, ac.wing.area_m2, table(ac)
    free = np.array([wind[0], wind[2]])
    F = part_force(free, (1 - f) * S, rho, cl_cd) + part_force(free - [0.0, v_s], f * S, rho, cl_cd)
    F_without = part_force(free, S, rho, cl_cd)
    # measured: within 2e-7 of |F| (the inflow state has settled on momentum theory; the thrust ripple averages)
    assert s["wing_Fx"] == pytest.approx(F[0], abs=1e-5 * np.hypot(*F))
    assert s["wing_Fz"] == pytest.approx(F[1], abs=1e-5 * np.hypot(*F))
    # the slipstream lowers the immersed part's angle of attack from 90 - delta to atan(V cos / (V sin + v_s))
    assert abs(F[0] - F_without[0]) > 0.05 * abs(F_without[0])
