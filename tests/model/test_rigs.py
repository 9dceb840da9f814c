"""Test rigs of the assembled model (docs/model.md, "Test rigs"): the whirl tower clamps the airframe."""

from __future__ import annotations

import numpy as np

from tiltwing.config import scenario_from_dict
from tiltwing.timeloop import run_records

# every phase early, so that the tilt schedule runs within a 2.5 s run (conversion 1-3 s, 75 deg at 2 s)
EARLY = {
    "solver": {"end_time_s": 2.5, "output_step_s": 0.01},
    "spin_up": {"start_s": 0.0, "end_s": 0.5},
    "climb": {"start_s": 0.5, "end_s": 1.0},
    "hover": {"start_s": 1.0, "end_s": 1.0},
    "conversion": {"start_s": 1.0, "end_s": 3.0, "ramp_blend_s": 0.5, "knee_s": 2.0},
    "cruise": {"start_s": 3.0, "end_s": 7.0},
}


def early_run(aircraft, **rig):
    sc = scenario_from_dict({**EARLY, "rig": {"vacuum": True, "rotor_speed": "held", "collective": "fixed", **rig}})
    return run_records(aircraft, sc)


def test_whirl_tower_clamps_the_fuselage(aircraft):
    rec = early_run(aircraft, mode="whirl_tower")
    assert np.all(rec.q("x") == 0.0) and np.all(rec.q("z") == 0.0)
    assert rec.layout.static_z == 0.0


def test_whirl_tower_clamps_the_wing(aircraft):
    rec = early_run(aircraft, mode="whirl_tower")
    assert np.max(np.abs(rec.q("delta"))) < 1e-12


def test_free_rig_follows_the_tilt_schedule(aircraft):
    """Control case for the test above: in the free rig the same schedule tilts the wing."""
    rec = early_run(aircraft, mode="free")
    assert np.degrees(rec.q("delta")[-1]) > 30.0
