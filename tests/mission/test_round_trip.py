"""The packaged round trip (data/round_trip.toml: take-off, climb, hover, conversion, cruise, back-conversion to
hover, descent, landing) flown from the command line and from Python meets every phase's targets
(mission.criteria), and ends at rest on its gear (docs/mission.md, "The round trip").

The landing gear's brake spring is anchored at the take-off point (structure.py: Q_x = -s k_x (x - x_0); the
plant assumes the aircraft does not land again), so a landing 3 km further on would meet a 1e9 N spring: the
flight here uses the packaged aircraft with that spring made negligible (1e-3 N/m, the brakes a damper alone)."""

import numpy as np
import pytest
import xarray as xr

from tiltwing import simulate
from tiltwing.cli import main as cli
from tiltwing.config import aircraft_from_dict, load_scenario
from tiltwing.mission import criteria

GEAR = {"landing_gear": {"stiffness_x_N_per_m": 1e-3}}


@pytest.fixture(scope="module")
def flown(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("round_trip")
    ac = tmp / "aircraft.toml"
    ac.write_text("[landing_gear]\nstiffness_x_N_per_m = 1e-3\n")
    code = cli(["fly", "--scenario", "round_trip", "--aircraft", str(ac), "--out", str(tmp), "--quiet",
                "--no-plots", "--overwrite"])
    with xr.open_dataset(tmp / "results.nc") as ds:
        return code, ds.load()


def test_the_command_line_flies_it_and_meets_every_phase(flown, capsys):
    code, ds = flown
    assert code == 0
    got = criteria(ds, load_scenario("round_trip"))
    assert all(c.ok for c in got), [c.line() for c in got if not c.ok]
    kinds = {c.phase.split("(")[1].rstrip(")") for c in got}
    assert kinds == {"spin_up", "climb", "hover", "conversion", "cruise", "back_conversion", "descent", "landing"}


def test_python_flies_the_same_flight(flown):
    """tiltwing.simulate(scenario="round_trip") from Python: the same records as the command line, bit for bit."""
    _, cli_ds = flown
    ds = simulate(aircraft_from_dict(GEAR), "round_trip")
    assert np.array_equal(ds.altitude.values, cli_ds.altitude.values)
    assert np.array_equal(ds.speed_kt.values, cli_ds.speed_kt.values)


def test_it_ends_at_rest_on_its_gear(flown):
    """After the collective is down: at rest (speed, climb rate ~0) and the vertical forces in balance, gear +
    rotor + wing + fuselage = weight, within 1 % (the aircraft is still: no acceleration)."""
    _, ds = flown
    end = ds.isel(time=slice(-20, None))
    W = ds.attrs["weight_N"]
    assert float(np.abs(end.speed_kt).max()) < 0.5 and float(np.abs(end.w).max()) < 0.01
    up = (end.gear_force_z + end.rotor_force_z + end.wing_force_z + end.fuselage_force_z).values
    assert np.abs(up / W - 1.0).max() < 0.01
    assert float(end.gear_force_z.min()) > 0.5 * W  # the gear, not the rotor, carries it
