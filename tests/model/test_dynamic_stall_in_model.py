"""The blades' dynamic stall in the assembled model (rotor.dynamic_stall): on the whirl tower at a held rotor
speed and collective the flow is steady, so the separated-flow states settle to the static Kirchhoff model
(aero/dynamic_stall.py: the steady state is the static f, the vortex lift decays to 0) and the thrust is the
four-state model's -- exactly so below the stall onset (8 deg collective: asserted 1e-4 relative).  At 16 deg
the outboard sections pass the onset (C_N' > C_N1), where the one steady difference of the two models is the
chord force (the leading-edge suction lost, D_f; test_aero_dynamic_stall's held-angle test): the thrust is
0.12 % higher (measured; asserted 0.3 %).  Thrust over the last 4 revolutions of 3 s.
"""

from __future__ import annotations

import tomllib

import numpy as np
import pytest

from model_runs import OMEGA, RIG_STEP_S, last_revolutions
from tiltwing.config import aircraft_from_dict, dump_toml, load_aircraft, scenario_from_dict
from tiltwing.layout import OUT
from tiltwing.timeloop import run_records


def _aircraft(dynamic_stall):
    d = tomllib.loads(dump_toml(load_aircraft()))
    d["rotor"]["dynamic_stall"] = dynamic_stall
    return aircraft_from_dict(d)


def _whirl(ac, theta_deg):
    sc = scenario_from_dict({"solver": {"end_time_s": 3.0, "output_step_s": 0.002, "step_s": RIG_STEP_S},
                             "spin_up": {"rotor_speed_rad_s": OMEGA},
                             "rig": {"mode": "whirl_tower", "rotor_speed": "held", "collective": "fixed",
                                     "fixed_collective_deg": float(theta_deg)}})
    return run_records(ac, sc)


@pytest.mark.parametrize("theta_deg, rel", [(8.0, 1e-4), (16.0, 3e-3)])
def test_steady_whirl_tower_thrust_equals_the_four_state_model(theta_deg, rel):
    four, ds = _whirl(_aircraft(False), theta_deg), _whirl(_aircraft(True), theta_deg)
    m = last_revolutions(four.t, 4)
    T4, Td = four.diag[m, OUT.thrust].mean(), ds.diag[m, OUT.thrust].mean()
    assert Td == pytest.approx(T4, rel=rel)
    aero = ds.layout.aero_states(ds.y[-1])  # (n_b, n_p, 8)
    assert np.all(four.layout.aero_states(four.y[-1])[..., 4:] == 0.0)  # held at 0 with the option off
    assert np.abs(aero[..., 6]).max() < 1e-6  # the vortex lift has decayed
    if theta_deg == 16.0:
        assert (aero[..., 7] > 0.0).any()  # some section is past the stall onset (a vortex age grows)


def _paper_flight(step_s):
    sc = scenario_from_dict({"solver": {"end_time_s": 30.0, "step_s": step_s}})
    return run_records(_aircraft(True), sc)


def test_the_paper_flight_with_dynamic_stall_at_the_default_step():
    """The separated-flow states' decay rates reach 2V/c (x8 while unstalled: about 900 1/s at the tip) and
    classical RK4 diverged on them at the default 5 ms (non-finite at 9.41 s, in the climb's push-down);
    stepped exponentially with the impulsive states (section_loads writes their rates), the flight completes
    and is the 1 ms flight's to within the step study's own errors (docs/performance.md, "The step": 0.007 ft
    and 0.0005 kt at 30 s for the four-state model; measured here 0.015 ft, 0.0016 kt), asserted 0.1 ft
    and 0.01 kt, the issue's tolerances."""
    from tiltwing.config import FT, KT

    fine, coarse = _paper_flight(1e-3), _paper_flight(5e-3)
    assert coarse.t[-1] == pytest.approx(30.0) and np.all(np.isfinite(coarse.y))
    a = coarse.layout.addr
    alt = [rec.y[-1, a.q + a.z] / FT for rec in (fine, coarse)]
    spd = [rec.y[-1, a.qdot + a.x] / KT for rec in (fine, coarse)]
    assert abs(alt[1] - alt[0]) < 0.1 and abs(spd[1] - spd[0]) < 0.01
