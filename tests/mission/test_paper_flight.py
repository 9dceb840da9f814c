"""The paper's flight (AIAA 92-0487 Table 1) end to end on the packaged defaults: what issue 'The paper's
flight' asks to be shown, against the numbers of the paper's text (docs/mission.md)."""

import numpy as np
import pytest

from tiltwing.config import load_aircraft, load_scenario, scenario_from_dict
from tiltwing.timeloop import simulate

FT = 0.3048


@pytest.fixture(scope="module")
def flight():
    return simulate(load_aircraft(), load_scenario())


@pytest.fixture(scope="module")
def flight_half_step():
    sc = load_scenario()
    d = sc.model_dump()
    d["solver"]["step_s"] = sc.solver.step_s / 2
    d["conversion"]["knee_s"] = sc.conversion.knee_s
    return simulate(load_aircraft(), scenario_from_dict(d))


def at(ds, name, t):
    return float(np.interp(t, ds.time.values, ds[name].values))


def test_regression_anchor(flight):
    """The project's regression anchor (docs/mission.md): the packaged flight's numbers as they were before
    the platform refactor, within 0.1 % (measured: equal to 1e-13)."""
    ds = flight
    assert at(ds, "altitude_ft", 12.0) == pytest.approx(200.09, rel=1e-3)
    assert at(ds, "speed_kt", 30.0) == pytest.approx(199.41, rel=1e-3)
    assert at(ds, "altitude_ft", 30.0) == pytest.approx(262.3, rel=1e-3)
    assert float(ds.thrust.max()) / 1e3 == pytest.approx(68.07, rel=1e-3)


def test_spin_up_on_the_ground_and_lift_off_after_6_s(flight):
    ds = flight
    t = ds.time.values
    # the driven speed's truncation error from the steps around the blades' located departures from their droop
    # stops (2.49 s), O(h^4): measured 6.6e-9 rad/s at the packaged 5 ms (1e-11 at 1 ms)
    assert at(ds, "rotor_speed", 5.0) == pytest.approx(40.0, abs=2e-8)
    on_ground = t <= 6.0
    assert np.abs(ds.altitude.values[on_ground]).max() < 0.01  # m: the gear holds it through the spin-up
    lift_off = t[np.argmax(ds.altitude.values > 0.01)]
    assert 6.0 < lift_off < 6.5


def test_altitude_200_ft_from_10_to_12_s(flight):
    ds = flight
    t = ds.time.values
    hover = (t >= 10.0) & (t <= 12.0)
    assert at(ds, "altitude_ft", 12.0) == pytest.approx(200.0, abs=3.0)
    assert np.abs(ds.altitude_ft.values[hover] - 200.0).max() <= 3.0


def test_altitude_held_through_the_first_75_deg_of_tilt_and_tilt_85_at_26_s(flight):
    ds = flight
    t = ds.time.values
    hold = (t >= 12.0) & (ds.tilt.values <= 75.0)
    assert hold.sum() > 500
    assert np.abs(ds.altitude_ft.values[hold] - 200.0).max() <= 20.0
    assert at(ds, "tilt", 26.0) == pytest.approx(85.0, abs=1e-6)


def test_200_knots_at_30_s(flight):
    assert at(flight, "speed_kt", 30.0) == pytest.approx(200.0, abs=3.0)


def test_flap_has_a_1_per_rev_oscillation_growing_with_speed(flight):
    ds = flight
    t = ds.time.values
    flap = ds.flap.values[:, 0]
    dt = t[1] - t[0]
    cruise = t >= 26.0
    x = flap[cruise] - flap[cruise].mean()
    spec = np.abs(np.fft.rfft(x * np.hanning(x.size)))
    f = np.fft.rfftfreq(x.size, dt)
    f_rev = 40.0 / (2 * np.pi)
    peak = f[np.argmax(spec[1:]) + 1]
    assert peak == pytest.approx(f_rev, abs=f[1] - f[0])  # within one frequency bin of 1/rev

    def amplitude(t0, t1):
        m = (t >= t0) & (t < t1)
        return 0.5 * (flap[m].max() - flap[m].min())

    # the 1/rev grows with forward speed during the conversion's acceleration
    a = [amplitude(14.0, 15.0), amplitude(16.0, 17.0), amplitude(18.0, 19.0)]
    assert a[0] < a[1] < a[2]
    assert a[2] > 2.0 * a[0]


def test_flap_mean_rises_with_thrust(flight):
    """Coning follows thrust: windowed means of flap and thrust at full rotor speed correlate."""
    ds = flight
    t = ds.time.values
    means_f, means_T = [], []
    for t0 in np.arange(5.0, 12.0, 0.157):  # one revolution per window, rotor at 40 rad/s, no tilt
        m = (t >= t0) & (t < t0 + 0.157)
        means_f.append(ds.flap.values[m].mean())
        means_T.append(ds.thrust.values[m].mean())
    r = np.corrcoef(means_f, means_T)[0, 1]
    assert r > 0.9


def test_no_nan_and_driving_constraints_hold(flight):
    ds = flight
    for name, v in ds.data_vars.items():
        if np.issubdtype(v.dtype, np.floating):
            assert np.isfinite(v.values).all(), name
    assert np.abs(ds.tilt_drift.values).max() < 1e-8
    # the speed error above integrated to 30 s: measured 1.9e-7 rad at 5 ms (the health check's limit grows as h^4)
    assert np.abs(ds.azimuth_drift.values).max() < 6e-7
    assert np.abs(ds.pitch_drift.values).max() < 1e-8


def test_halving_the_step_changes_little(flight, flight_half_step):
    a, b = flight, flight_half_step
    assert abs(at(a, "altitude_ft", 30.0) - at(b, "altitude_ft", 30.0)) < 0.5
    assert abs(at(a, "speed_kt", 30.0) - at(b, "speed_kt", 30.0)) < 0.5
