"""The free aircraft on its landing gear: at rest with the rotor stopped, and the paper's spin-up (1-5 s, 0 to
40 rad/s) at the ground collective with the default lag damper and spring (docs/model.md, "Verification")."""

from __future__ import annotations

import math

import numpy as np
import pytest

from model_runs import ground_scenario
from tiltwing.layout import OUT
from tiltwing.config import aircraft_from_dict, scenario_from_dict
from tiltwing.model import blade_weight_moment
from tiltwing.timeloop import Simulation, run_records

LAG_BOUND_DEG = 10.0  # the reference aircraft's design bound for the spin-up lag angle (measured 5.9 deg)


def stopped_rotor_scenario(end_time_s=10.0):
    """Every phase moved beyond the end of the run: the rotor stays at rest (spin-up from 20 s)."""
    return scenario_from_dict({
        "solver": {"end_time_s": end_time_s, "output_step_s": 0.01},
        "spin_up": {"start_s": 20.0, "end_s": 24.0},
        "climb": {"start_s": 25.0, "end_s": 29.0},
        "hover": {"start_s": 29.0, "end_s": 31.0},
        "conversion": {"start_s": 31.0, "end_s": 45.0, "knee_s": 40.0},
        "cruise": {"start_s": 45.0, "end_s": 49.0},
    })


def cyclic_lag_deg(rec):
    """Magnitude of the cyclic (whirling) lag component |zeta_1c + i zeta_1s| (deg): the one that moves the
    rotor's centre of mass off the shaft and couples with the hub on its gear (ground resonance)."""
    nb = rec.layout.n_blades
    zeta = rec.q("zeta")
    psi = rec.q("psi")[:, None] + 2 * math.pi * np.arange(nb) / nb
    zc = 2.0 / nb * np.sum(zeta * np.cos(psi), axis=1)
    zs = 2.0 / nb * np.sum(zeta * np.sin(psi), axis=1)
    return np.degrees(np.hypot(zc, zs))


def test_at_rest_on_the_gear_with_the_rotor_stopped(aircraft):
    rec = run_records(aircraft, stopped_rotor_scenario())
    assert rec.meta["status"] == 0 and rec.t[-1] == pytest.approx(10.0)
    x, z = rec.q("x"), rec.q("z")
    assert np.all(rec.qdot("psi") == 0.0)  # rotor stopped
    assert np.max(np.abs(x - x[0])) < 1e-3  # x drift (measured 2e-29 m)
    assert np.max(np.abs(z - z[0])) < 1e-3  # z drift (measured 7e-12 m)
    # the start is the static equilibrium: gear deflection M g / k_z, gear force = weight
    assert z[0] == pytest.approx(-aircraft.weight_N / aircraft.landing_gear.stiffness_z_N_per_m, rel=1e-12)
    assert np.allclose(rec.diag[:, OUT.gear_Fz], aircraft.weight_N, rtol=1e-6)
    # blades on their droop stops, sunk by the weight moment over the stop stiffness (3e-5 rad)
    beta = rec.q("beta")
    r = aircraft.rotor
    sink = blade_weight_moment(aircraft) / r.stop_stiffness_N_m_per_rad
    assert np.max(np.abs(beta - (r.droop_stop_rad - sink))) < 1e-6
    assert np.max(np.abs(beta - r.droop_stop_rad)) < 1e-4
    assert np.max(np.abs(rec.q("zeta"))) < 1e-9  # no lag


@pytest.fixture(scope="module")
def spin_up(aircraft):
    """0 to 40 rad/s over 1-5 s on the gear, ground collective, then 5 s at full speed; at 6 s a cyclic lag
    perturbation of 2 deg (zeta_k += 2 deg cos psi_k) excites the ground-resonance mode."""
    sim = Simulation(aircraft, ground_scenario(10.0))
    sim.run_chunk(int(round(6.0 / sim.h)))
    lay = sim.layout
    psi = sim.y[lay.coordinate("psi")]
    for k in range(lay.n_blades):
        sim.y[lay.coordinate(f"zeta_{k}")] += math.radians(2.0) * math.cos(psi + 2 * k * math.pi / lay.n_blades)
    sim.run_chunk(sim.n_steps)
    sim.finish()
    return sim.records()


def test_spin_up_lag_bounded_and_aircraft_stays_on_the_ground(aircraft, spin_up):
    rec = spin_up
    t = rec.t
    assert rec.meta["status"] == 0
    # the driven speed's truncation error through the blades' located departures from the droop stops, O(h^4):
    # measured 1.6e-10 of 40 rad/s at the default 5 ms (round-off at 1 ms)
    assert rec.qdot("psi")[-1] == pytest.approx(40.0, rel=5e-10)
    zeta = np.degrees(rec.q("zeta"))
    during = (t >= 1.0) & (t < 6.0)
    assert np.max(np.abs(zeta[during])) < LAG_BOUND_DEG  # measured 5.9 deg at 2.8 s (Omega = 15.7 rad/s)
    assert np.max(zeta[during]) > 3.0  # the spin-up torque does lag the blades back
    # after the spin-up the lag settles to its steady drag-and-spring value (0.23 deg), no growth
    late = (t >= 5.0) & (t < 6.0)
    assert np.ptp(zeta[late & (t > 5.5)]) < 0.1 * np.ptp(zeta[(t >= 4.5) & (t < 5.0)])
    # on the ground throughout: gear force > 0, altitude within 2 mm of the start, no sliding
    alt = rec.q("z") - rec.layout.static_z
    assert np.min(rec.diag[:, OUT.gear_Fz]) > 0.9 * aircraft.weight_N  # measured 0.987 W
    assert np.max(np.abs(alt)) < 2e-3  # measured 0.66 mm
    assert np.max(np.abs(rec.q("x"))) < 1e-2  # x (the 6 s kick moves the rotor's mass centre 5.5 mm)


def test_no_ground_resonance_at_full_speed(aircraft, spin_up):
    """The kicked cyclic lag mode decays at about the isolated blade's rate c / (2 I_zeta) = 4.3 1/s
    (measured 4.1 1/s), and so does the hub's motion on the gear: no ground resonance at 40 rad/s."""
    rec = spin_up
    t = rec.t
    cyc = cyclic_lag_deg(rec)
    assert np.max(cyc[(t > 5.5) & (t < 6.0)]) < 1e-6  # the axisymmetric spin-up excites no cyclic lag
    m = (t > 6.2) & (t < 8.0)
    rate = -np.polyfit(t[m], np.log(cyc[m]), 1)[0]
    isolated = aircraft.rotor.lag_damper_N_m_s_per_rad / (2 * aircraft.lag_inertia_kg_m2)
    assert 0.7 * isolated < rate < 1.3 * isolated, (rate, isolated)
    windows = [np.max(cyc[(t >= a) & (t < a + 0.5)]) for a in (6.0, 7.0, 8.0, 9.0)]
    assert all(b < 0.1 * a for a, b in zip(windows, windows[1:])), windows
    x = rec.q("x")
    assert np.ptp(x[t > 9.0]) < 1e-3 * np.ptp(x[(t > 6.0) & (t < 7.0)])


def test_without_lag_spring_the_spin_up_lag_is_large():
    """The reason for the 5e4 N m/rad lag spring: without it the spin-up torque, resisted only by the damper
    and the small centrifugal stiffness at low speed, lags the blades by about 65 deg (measured 65.2)."""
    ac = aircraft_from_dict({"rotor": {"lag_spring_N_m_per_rad": 0.0}})
    rec = run_records(ac, ground_scenario(6.0))
    zeta = np.degrees(rec.q("zeta"))
    assert 45.0 < np.max(zeta) < 85.0
