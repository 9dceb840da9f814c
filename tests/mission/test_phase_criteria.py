"""The mission check reads each phase's own targets (mission.criteria): an ideal flight of the round trip (the
references themselves) meets every one; a flight off a target misses that phase's criterion alone, named by
phase index and kind, with the amount it missed by."""

import math

import numpy as np
import pytest
import xarray as xr

from tiltwing.config import FT, KT, load_scenario
from tiltwing.flight_control import references
from tiltwing.mission import criteria
from tiltwing.model import schedule_group


def ideal(sc, dt=0.01):
    """A results-like Dataset that flies the references exactly: altitude = y_c, tilt = the schedule, speed =
    the phase's target (left-continuous: at a join, the phase ending there)."""
    sch = schedule_group(sc)
    t = np.arange(0.0, sc.solver.end_time_s + dt / 2, dt)
    r = [references.py_func(sch, x) for x in t]
    h = np.array([x.yc for x in r])
    return xr.Dataset({"altitude": ("time", h), "altitude_ft": ("time", h / FT),
                       "tilt": ("time", np.degrees([x.tilt for x in r])),
                       "speed_kt": ("time", np.array([references.py_func(sch, max(x - 1e-9, 0.0)).speed for x in t])
                                    / KT)}, coords={"time": t})


@pytest.fixture(scope="module")
def round_trip():
    sc = load_scenario("round_trip")
    return sc, ideal(sc)


def test_the_ideal_round_trip_meets_every_phase(round_trip):
    sc, ds = round_trip
    got = criteria(ds, sc)
    assert all(c.ok for c in got), [c.line() for c in got if not c.ok]
    phases = {c.phase for c in got}
    assert {"phase 1 (climb)", "phase 3 (conversion)", "phase 5 (back_conversion)", "phase 7 (descent)",
            "phase 8 (landing)"} <= phases


def test_a_landing_left_in_the_air_names_the_phase_and_the_miss(round_trip):
    sc, ds = round_trip
    ds = ds.copy(deep=True)
    ds["altitude_ft"].values[-1] += 2.0  # 2 ft above the gear at the end, against 0.5 ft
    missed = [c for c in criteria(ds, sc) if not c.ok]
    assert [c.phase for c in missed] == ["phase 8 (landing)"]
    assert missed[0].name == "landed_altitude_ft" and missed[0].miss == pytest.approx(1.5, abs=1e-9)
    assert "NOT MET: landed_altitude_ft = 2 (<= 0.5 ft: on the gear, missed by 1.5), phase 8 (landing)" == \
        missed[0].line()


def test_a_phase_tolerance_is_the_phase_own(round_trip):
    """The round trip's second hover allows 30 ft (the altitude gained in cruise is given back there)."""
    sc, ds = round_trip
    ds = ds.copy(deep=True)
    hover = (ds.time.values >= 75.0) & (ds.time.values <= 81.0)
    ds["altitude_ft"].values[hover] += 25.0
    assert all(c.ok for c in criteria(ds, sc))
    ds["altitude_ft"].values[hover] += 10.0
    (c,) = [c for c in criteria(ds, sc) if not c.ok]
    assert c.phase == "phase 6 (hover)" and c.miss == pytest.approx(5.0, abs=1e-9)


def test_the_table1_criteria_keep_their_names():
    sc = load_scenario()
    names = [c.name for c in criteria(ideal(sc), sc)]
    for n in ("lift_off_s", "hover_altitude_error_ft", "conversion_altitude_error_ft",
              "tilt_at_conversion_end_deg", "final_speed_kt"):
        assert n in names
    assert math.isclose(ideal(sc).tilt.values[-1], 85.0)
