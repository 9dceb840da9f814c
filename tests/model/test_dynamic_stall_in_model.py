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
