"""The paper's flight with the slipstream on the wing and the three-state inflow (docs/aerodynamics.md, "The
wing in the slipstream"): still every Table 1 criterion; the wing's immersed part stays unstalled through the
conversion while the free stream alone would put it at 90 deg; the rotor's thrust drops where the wing in the
slipstream carries more. Numbers: scripts/slipstream_study.py."""

from __future__ import annotations

import numpy as np
import pytest

from tiltwing.config import aircraft_from_dict, load_aircraft, load_scenario
from tiltwing.layout import OUT
from tiltwing.mission import criteria
from tiltwing.results import build_dataset
from tiltwing.timeloop import run_records


@pytest.fixture(scope="module")
def flights():
    sc = load_scenario()
    paper = run_records(load_aircraft(), sc)
    both = run_records(aircraft_from_dict({"wing": {"slipstream": True}, "rotor": {"inflow": "three_state"}}), sc)
    return sc, paper, both


def test_with_slipstream_and_three_state_inflow_the_flight_meets_table_1(flights):
    sc, _, both = flights
    results = criteria(build_dataset(both), sc)
    # the five phases' own criteria: on the gear, lift-off, hover altitude and speed, conversion altitude, tilt, speed
    assert len(results) == 7 and all(c.ok for c in results), [c.line() for c in results]


def test_the_immersed_wing_stays_below_stall_through_the_conversion(flights):
    """Free part (the paper's wing): 90 deg at the start of the tilt; immersed part: at most 32 deg (measured
    31 deg at 18 s), the whole span immersed (the 10 m rotor on the 8 m wing)."""
    sc, paper, both = flights
    k = (both.t > sc.conversion.start_s + 0.5) & (both.t <= sc.conversion.end_s)
    g, g0 = both.diag[k], paper.diag[k]
    assert np.degrees(np.abs(g0[:, OUT.wing_alpha])).max() > 85.0
    assert np.degrees(np.abs(g[:, OUT.wing_alpha_slip])).max() < 32.0
    assert g[:, OUT.wing_immersed].min() == pytest.approx(1.0)


def test_the_thrust_drops_where_the_wing_carries_more(flights):
    """16-21 s (tilt 27-75 deg): the wing in the slipstream lifts more and the rotor gives less; the peak
    thrust of the conversion 31.8 -> 28.6 kN (measured)."""
    sc, paper, both = flights
    k = (paper.t >= 16.0) & (paper.t <= 21.0)
    lift_gain = (both.diag[k, OUT.wing_lift] - paper.diag[k, OUT.wing_lift]).mean()
    thrust_drop = (paper.diag[k, OUT.thrust] - both.diag[k, OUT.thrust]).mean()
    assert lift_gain > 200.0 and thrust_drop > 200.0  # N
    conv = (paper.t >= sc.conversion.start_s) & (paper.t <= sc.conversion.end_s)
    assert both.diag[conv, OUT.thrust].max() < 0.95 * paper.diag[conv, OUT.thrust].max()
