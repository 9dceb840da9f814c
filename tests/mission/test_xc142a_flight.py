"""The XC-142A-class aircraft (data/xc142a_aircraft.toml, four propellers) flies its own scenario
(data/xc142a_flight.toml): take-off and climb to 50 ft, hover, conversion to 85 deg, 200 kt cruise; its hover
power and cruise against momentum theory and the published figures of its class (docs/model.md, "The XC-142A-
class aircraft")."""

from importlib.resources import files

import numpy as np
import pytest

from tiltwing.config import load_aircraft, load_scenario
from tiltwing.timeloop import simulate

DATA = files("tiltwing") / "data"
HP = 745.7  # W per shaft horsepower
INSTALLED_W = 4 * 2850.0 * HP  # four T64-GE-1 of 2,850 shp (Jane's 1966-67): 8.50 MW


@pytest.fixture(scope="module")
def xc142a():
    ac = load_aircraft(DATA / "xc142a_aircraft.toml")
    return ac, simulate(ac, load_scenario(DATA / "xc142a_flight.toml"))


def window(ds, t0, t1):
    t = ds.time.values
    return (t >= t0) & (t <= t1)


def test_the_flight_meets_its_scenario(xc142a):
    _, ds = xc142a
    assert ds.attrs["complete"] == 1
    assert np.abs(ds.altitude.values[window(ds, 0.0, 5.9)]).max() < 0.01  # on the gear through the spin-up
    hover = window(ds, 17.0, 20.0)
    assert np.abs(ds.altitude_ft.values[hover] - 50.0).max() < 1.0  # measured 0.33 ft
    assert float(np.interp(52.0, ds.time.values, ds.tilt.values)) == pytest.approx(85.0, abs=1e-6)
    assert np.abs(ds.speed_kt.values[window(ds, 65.0, 70.0)] - 200.0).max() < 1.0  # measured 0.05 kt
    after = ds.altitude_ft.values[window(ds, 20.0, 70.0)]
    assert after.min() > 35.0 and after.max() < 90.0  # measured 42.3 and 72.0 ft: the speed law's excursion


def test_hover_power_between_momentum_theory_and_the_installed_power(xc142a):
    """Hover at 50 ft: thrust = weight, shaft power of the four propellers above the ideal induced power
    T sqrt(T / (2 rho A)) (A the four disks) and below the 8.5 MW installed. Measured 5.65 MW against 5.21 MW
    ideal: figure of merit 0.92 (uniform inflow: no tip loss, no swirl; real propellers reach 0.7-0.8)."""
    ac, ds = xc142a
    h = window(ds, 17.0, 20.0)
    T, P = ds.thrust.values[h].mean(), ds.rotor_power.values[h].mean()
    assert T == pytest.approx(ac.weight_N, rel=5e-3)
    ideal = T * np.sqrt(T / (2.0 * ac.air.density_kg_m3 * ac.n_rotors * ac.disk_area_m2))
    assert 0.85 < ideal / P < 0.95
    assert P < 0.7 * INSTALLED_W


def test_the_mirror_symmetric_aircraft_keeps_no_roll_or_yaw_moment_in_flight(xc142a):
    """Left pair counter-clockwise, right pair clockwise: the rotors' roll and yaw moments about the pivot and
    their drives' torques cancel through the whole flight (measured 1.4e-13 and 3.9e-13 of T y_outboard)."""
    _, ds = xc142a
    scale = np.abs(ds.rotor_thrust.values[:, 0] * 7.9).max()
    roll = ds.rotor_roll_moment.values.sum(axis=1)
    yaw = (ds.rotor_yaw_moment.values + ds.rotor_drive_torque_z.values).sum(axis=1)
    assert np.abs(roll).max() < 1e-11 * scale
    assert np.abs(yaw).max() < 1e-11 * scale
