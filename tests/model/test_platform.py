"""The model as a platform: nothing depends on the tree's body order, the blade count comes from the
configuration alone, and the plant's inputs u can come from Python instead of the flight controller."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tiltwing import simulate
from tiltwing.config import aircraft_from_dict, load_aircraft, load_scenario, scenario_from_dict
from tiltwing.layout import OUTPUTS, OUT
from tiltwing.mission import criteria
from tiltwing.timeloop import Simulation, run_records


@pytest.fixture(scope="module")
def both_orders():
    # at 1 ms: the contact switches are located to 1e-3 nudge (timeloop.ROOT_TOL), which grows as h^3, and the
    # two orders' round-off moves them within it (at 5 ms the flap rates then differ by 2.4e-10 rad/s)
    ac, sc = load_aircraft(), scenario_from_dict({"solver": {"step_s": 1e-3}})
    return run_records(ac, sc), run_records(ac, sc, order="by_joint")


def test_body_order_changes_the_layout(both_orders):
    a, b = both_orders
    assert a.layout.coordinates != b.layout.coordinates  # really another order
    assert set(a.layout.coordinates) == set(b.layout.coordinates)
    assert a.layout.coordinate("beta_1") != b.layout.coordinate("beta_1")


def test_the_flight_does_not_depend_on_body_order(both_orders):
    """The whole 30 s flight, tree built blade by blade and joint by joint: the same to round-off.

    Measured: states within 1e-13 (m, rad; rates 1e-13), outputs within 1e-9 N of 68 kN."""
    a, b = both_orders
    for name in a.layout.coordinates:
        scale = 1.0 + np.abs(a.q(name)).max()
        assert np.abs(a.q(name) - b.q(name)).max() < 1e-11 * scale, name
        assert np.abs(a.qdot(name) - b.qdot(name)).max() < 1e-11 * (1.0 + np.abs(a.qdot(name)).max()), name
    for name in OUTPUTS:
        i = getattr(OUT, name)
        x, y = a.diag[:, i], b.diag[:, i]
        if name == "wing_alpha":  # +-pi at the same flow direction in the vertical climb
            x, y = np.cos(x), np.cos(y)
        if name == "rotor_H":  # sqrt of a cancellation: compare its square
            x, y = x**2, y**2
            assert np.abs(x - y).max() < 1e-9 * (a.diag[:, OUT.thrust] ** 2).max(), name
            continue
        assert np.abs(x - y).max() <= 1e-11 * (1.0 + np.abs(x).max()), name
    assert np.array_equal(a.t, b.t)
    np.testing.assert_allclose(a.sec, b.sec, rtol=0, atol=1e-9 * np.abs(a.sec).max())


@pytest.fixture(scope="module")
def five_blades():
    return simulate(aircraft_from_dict({"rotor": {"blades": 5}}), load_scenario())


@pytest.fixture(scope="module")
def three_blades():
    return simulate(aircraft_from_dict({"rotor": {"blades": 3}}), load_scenario(), check=False)  # misses the climb


def test_five_blades_fly_the_mission(five_blades):
    """Only rotor.blades = 5 changed: every Table 1 criterion holds (solidity up 25 %)."""
    ds = five_blades
    assert ds.sizes["blade"] == 5 and ds.attrs["status"] == "ok"
    failed = [c.line() for c in criteria(ds, load_scenario()) if not c.ok]
    assert not failed, failed


def test_three_blades_miss_only_the_climb(three_blades):
    """Only rotor.blades = 3 changed: solidity drops by 25 %, so does the thrust limit (C_T/sigma = 0.16,
    52.9 kN), below what the 4 s climb asks at its start (2.79 weights = 53.5 kN): the thrust command is held
    at its limit, the climb lags and the hover misses 200 ft by more than 3 ft. The rest of the mission holds
    (docs/model.md, "Blade count")."""
    ds = three_blades
    assert ds.sizes["blade"] == 3 and ds.attrs["status"] == "ok"
    result = {c.name: c for c in criteria(ds, load_scenario())}
    assert not result["hover_altitude_error_ft"].ok
    assert "thrust command held at its upper limit" in ds.attrs["warnings"]
    for name in ("lift_off_s", "conversion_altitude_error_ft", "tilt_at_conversion_end_deg", "final_speed_kt"):
        assert result[name].ok, result[name].line()
    limit = 0.16 * load_scenario().spin_up.rotor_speed_rad_s ** 2  # C_T/sigma at 40 rad/s, per sigma rho A R^2
    ac = aircraft_from_dict({"rotor": {"blades": 3}})
    T_max = limit * ac.rotor.solidity * ac.air.density_kg_m3 * math.pi * ac.rotor.radius_m ** 4
    assert ds.thrust_command.max().item() == pytest.approx(T_max, rel=1e-6)


def test_external_inputs_drive_the_plant():
    """u from Python: on the whirl tower with the rotor held, a collective acceleration set from outside moves
    every blade's pitch as theta(t) = theta0 + a t^2 / 2 (the driving constraint integrates u exactly with
    RK4: a quadratic)."""
    sc = scenario_from_dict({"solver": {"end_time_s": 0.5, "output_step_s": 0.01},
                             "rig": {"mode": "whirl_tower", "rotor_speed": "held"}})
    sim = Simulation(load_aircraft(), sc, collective="external")
    sim.set_input(collective=0.4, tilt=0.0, rotor=0.0)
    sim.run_chunk(sim.n_steps)
    sim.finish()
    rec = sim.records()
    theta = rec.q("theta")
    np.testing.assert_allclose(theta, (0.5 * 0.4 * rec.t**2)[:, None] * np.ones(sim.layout.n_blades),
                               atol=1e-12)
    np.testing.assert_allclose(rec.qdot("psi"), sc.spin_up.rotor_speed_rad_s, atol=1e-12)
    assert np.all(rec.q("delta") == 0.0)
    with pytest.raises(KeyError, match="collective, tilt, rotor"):
        sim.set_input(cyclic=1.0)
