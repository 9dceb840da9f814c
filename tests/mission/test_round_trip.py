"""The packaged round trip (data/round_trip.toml: take-off, climb, hover, conversion, cruise, back-conversion to
hover, descent, landing) flown from the command line and from Python meets every phase's targets
(mission.criteria), and ends at rest on its gear (docs/mission.md, "The round trip"), with the packaged aircraft.

The landing gear's brake spring is anchored where the wheels touch (structure.py: the anchor state x_a, carried
with the fuselage in the air, frozen under load): landing 3 km from the take-off point meets a relaxed spring."""

import numpy as np
import pytest
import xarray as xr

from tiltwing import simulate
from tiltwing.cli import main as cli
from tiltwing.config import KT, load_scenario
from tiltwing.mission import criteria

@pytest.fixture(scope="module")
def flown(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("round_trip")
    code = cli(["fly", "--scenario", "round_trip", "--out", str(tmp), "--quiet",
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
    ds = simulate(scenario="round_trip")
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


def test_the_brakes_hold_it_where_it_touched_down(flown):
    """The brake spring is anchored at touchdown, kilometres from the take-off point: after touchdown the
    aircraft moves by less than its touchdown speed times the brake's time constant c_x / k_x (0.1 s) plus the
    spring's stretch under the largest horizontal gear force, and that force stays a small part of the weight."""
    _, ds = flown
    on = np.flatnonzero(ds.gear_force_z.values > 0.0)
    td = on[np.flatnonzero(np.diff(on) > 1)[-1] + 1] if np.any(np.diff(on) > 1) else on[0]
    x_td = float(ds.x[td])
    assert x_td > 1000.0  # far from where it took off
    V_td = abs(float(ds.speed_kt[td])) * KT
    Fx = float(np.abs(ds.gear_force_x[td:]).max())
    k_x, c_x = 4.0e5, 4.0e4  # the packaged gear (data/reference_aircraft.toml)
    assert float(np.abs(ds.x[td:] - x_td).max()) <= V_td * c_x / k_x + Fx / k_x + 0.01
    assert Fx < 0.2 * ds.attrs["weight_N"]
