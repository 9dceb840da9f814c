"""The wing's unsteady section in the assembled model (wing.dynamic_stall; aero/wing.py, plant.wing_stage, the
layout's wing_aero block), integrated by the flight's RK4:

* whirl tower (airframe clamped, tilt 0, chord vertical) in a steady wind W = V (-sin a, 0, -cos a): the wing
  holds the angle a; its states settle and the lift and drag are the static table's (the paper's wing, option
  off) -- to round-off beyond the blend (40 deg), within the Kirchhoff fit's difference below it (8 deg);
* with the option off the wing_aero states stay exactly 0;
* the paper's flight with the option on: the wing's lift coefficient over the conversion is the standalone
  section driver's (aero/driver.py, exponential integration) run on the recorded angle, speed and tilt rate
  (pitch rate = -tilt rate), where the wing's airspeed exceeds 20 m/s: RMS 0.0019, at most 0.020 (measured);
  the conversion sweeps the wing's angle of attack from 57 deg (at 10 m/s) to 4 deg, through its stall.
"""

from __future__ import annotations

import math
import tomllib

import numpy as np
import pytest

from tiltwing.aero import run_section
from tiltwing.config import aircraft_from_dict, dump_toml, load_aircraft, load_scenario, scenario_from_dict
from tiltwing.layout import OUT
from tiltwing.timeloop import run_records

RHO = 1.225


def _aircraft(wing_ds, blade_ds=False):
    d = tomllib.loads(dump_toml(load_aircraft()))
    d["wing"]["dynamic_stall"] = wing_ds
    d["rotor"]["dynamic_stall"] = blade_ds
    return aircraft_from_dict(d)


def _held(ac, alpha_deg, V=30.0):
    a = math.radians(alpha_deg)
    sc = scenario_from_dict({"solver": {"end_time_s": 1.0, "output_step_s": 0.01},
                             "spin_up": {"rotor_speed_rad_s": 40.0},
                             "rig": {"mode": "whirl_tower", "rotor_speed": "held", "collective": "fixed",
                                     "fixed_collective_deg": 0.0,
                                     "wind_m_s": [-V * math.sin(a), 0.0, -V * math.cos(a)]}})
    return run_records(ac, sc)


@pytest.mark.parametrize("alpha_deg, tol", [(8.0, 0.02), (40.0, 1e-9)])
def test_wing_held_in_a_steady_wind_settles_to_the_static_table(alpha_deg, tol):
    static, ds = _held(_aircraft(False), alpha_deg), _held(_aircraft(True), alpha_deg)
    S = load_aircraft().wing.area_m2
    qS = 0.5 * RHO * 30.0**2 * S
    assert math.degrees(ds.diag[-1, OUT.wing_alpha]) == pytest.approx(alpha_deg, abs=1e-9)
    for o in (OUT.wing_lift, OUT.wing_drag):
        assert ds.diag[-1, o] / qS == pytest.approx(static.diag[-1, o] / qS, abs=tol)
    assert np.all(static.layout.wing_aero_states(static.y) == 0.0)  # held at 0 with the option off
    x = ds.layout.wing_aero_states(ds.y[-1])
    assert np.any(x[0] != 0.0)  # the free part's states moved
    if alpha_deg < 22.0:  # no vortex lift left (beyond the blend it decays too, but carries no weight)
        assert abs(x[0, 6]) < 1e-6


@pytest.fixture(scope="module")
def wing_ds_flight():
    return run_records(_aircraft(True), load_scenario())


def test_flight_wing_lift_is_the_standalone_section_drivers(wing_ds_flight):
    rec = wing_ds_flight
    ac = load_aircraft()
    g, lay = rec.diag, rec.layout
    alpha, V = g[:, OUT.wing_alpha], g[:, OUT.wing_V]
    tilt_rate = rec.y[:, lay.qdot_index("delta")]
    h = run_section(rec.t, alpha, V, ac.wing.chord_m, a_sound=ac.air.speed_of_sound_m_s,
                    rho=RHO, pitch_rate=-tilt_rate, dynamic_stall=True)
    cl_wing = g[:, OUT.wing_lift] / (0.5 * RHO * np.maximum(V, 1e-9) ** 2 * ac.wing.area_m2)
    fast = V > 20.0
    assert fast.sum() > 500
    err = np.abs(cl_wing - h.C_L)[fast]
    assert np.sqrt(np.mean(err**2)) < 0.005  # measured 0.0019
    assert err.max() < 0.03  # measured 0.020, at 19.7 s in the blend band (26 deg), where a secondary vortex is
    # shed every 2 T_vl: the switch falls a step apart in the flight's RK4 (1 ms) and the driver (10 ms records)
    conv = (rec.t > 12.0) & (rec.t < 26.0)
    assert np.degrees(alpha[conv & fast]).max() > 20.0  # past the static stall while the wing converts
    x = lay.wing_aero_states(rec.y)  # (n, 2, 8)
    assert np.abs(x[conv, 0, 5]).max() > 0.3  # the separated fraction 1 - f'' of the free part
