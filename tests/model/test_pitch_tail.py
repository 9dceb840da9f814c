"""The pitching fuselage with a horizontal tail, an elevator and a tail rotor (aero/tail.py, control/pitch.py).

The reference aircraft with fuselage.pitch = true and a tail flies the paper's flight (extended to a steady
cruise). Checked against things the code does not compute that way:

* pitch trim by a hand moment balance about the fuselage CM: at rest on the gear and in steady flight (averaged over a rotor
  revolution) the tail's moment (its surface force and the tail rotor's thrust at the tail point) equals minus
  the sum of the others -- each rotor's aerodynamic force and moment (moved from the wing pivot), the wing's
  force at its aerodynamic centre and its moment, the gravity of every body and the d'Alembert force of the
  fuselage CM's acceleration, summed here from the bodies' masses and centres (r x F, y components), and on the
  ground the gear's moment -- within the residual of the unsteady terms;
* the attitude held within 2 deg through the conversion, the paper's flight otherwise kept (altitude, speed);
* the elevator trims in cruise and the tail rotor in hover (the blend by dynamic pressure);
* bad input: the fields named with their limits.
"""

from __future__ import annotations

import numpy as np
import pytest

from tiltwing.config import DEG, FT, KT, ConfigError, aircraft_from_dict, load_aircraft, load_scenario, scenario_from_dict
from tiltwing.flight_control import K_CONVERSION, K_CRUISE
from tiltwing.layout import OUT
from tiltwing.multibody.system import MultibodySystem
from tiltwing.timeloop import Simulation, run

TAIL = dict(area_m2=3.0, arm_m=6.0, height_m=1.0, lift_slope_per_rad=4.0, elevator_tau=0.5,
            rotor_thrust_max_N=5000.0)
HOLD_S = 8.0  # s: the paper's hover held this much longer (a steady hover), the later phases delayed by it
END_S = 48.0  # s: and the cruise at 200 kt held to here (a steady cruise)
GROUND, HOVER, CRUISE = (0.8, 1.0), (16.0, 20.0), (44.0, 48.0)  # s: the trim windows (ground: before spin-up)


def pitched_aircraft_dict():
    d = load_aircraft().model_dump(mode="json")
    d["fuselage"]["pitch"] = True
    d["tail"].update(TAIL)
    d["wing"]["cm_offset_m"] = [0.2, 0.0, 0.0]  # the wing's CM 0.2 m ahead of its pivot: a moment to trim in hover
    return d


@pytest.fixture(scope="module")
def flight():
    ac = aircraft_from_dict(pitched_aircraft_dict())
    d = load_scenario().model_dump(mode="json")
    d["hover"]["end_s"] += HOLD_S
    for k in ("start_s", "end_s", "knee_s"):
        d["conversion"][k] += HOLD_S
    d["cruise"]["start_s"] += HOLD_S
    d["solver"]["end_time_s"] = d["cruise"]["end_s"] = END_S
    sim = Simulation(ac, scenario_from_dict(d))
    assert run(sim) is None
    return ac, sim, sim.records(0, sim.n_rec)


def moments_about_cm(ac, sim, rec, i, a_f):
    """(tail moment, the other moments) about the fuselage CM along world Y (N m) at record i, by hand; a_f =
    (a_x, a_z), the fuselage CM's acceleration: in its frame every body's weight carries -m a_f (d'Alembert)."""
    m, lay = sim.model, sim.layout
    q, g = rec.y[i, lay.blocks["q"]], rec.diag[i]
    kin = MultibodySystem(m.tree).kinematics(q)
    c_f, R_f = kin["c"][lay.body("fuselage")], kin["R"][lay.body("fuselage")]

    def my(r, fx, fz):  # (r x F)_y of a force in the X-Z plane
        return r[2] * fx - r[0] * fz

    # gravity and the frame's acceleration: every body's weight and -m a_f at its centre
    grav = sum(my(kin["c"][b] - c_f, -m.tree.mass[b] * a_f[0], -m.tree.mass[b] * (ac.air.gravity_m_s2 + a_f[1]))
               for b in range(len(q)))
    # rotors: force and moment about the wing pivot, moved to the CM
    pivot = kin["o"][lay.body("wing")]
    rot = 0.0
    for r in range(lay.n_rotors):
        F = [g[lay.rotor_output(r, n)] for n in ("Fx", "Fy", "Fz")]
        rot += g[lay.rotor_output(r, "My")] + my(pivot - c_f, F[0], F[2])
    # wing: force at its aerodynamic centre, plus its moment there
    ac_pt = pivot + kin["R"][lay.body("wing")] @ np.array(ac.wing.aero_centre_offset_m)
    wing = my(ac_pt - c_f, g[OUT.wing_Fx], g[OUT.wing_Fz]) + g[OUT.wing_My]
    # tail: surface force and tail rotor thrust (along the fuselage's Z) at the tail point
    r_t = R_f @ np.array([-ac.tail.arm_m, 0.0, ac.tail.height_m])
    T = rec.y[i, lay.blocks["tail"].start]
    tail = my(r_t, g[OUT.tail_Fx] + T * R_f[0, 2], g[OUT.tail_Fz] + T * R_f[2, 2])
    # the gear's pitch moment (nose up = -Y), from its two contacts (plant.pitched_gear)
    return tail, grav + rot + wing - g[OUT.gear_My]


def window(rec, t0, t1):
    return np.flatnonzero((rec.t >= t0) & (rec.t < t1))


@pytest.mark.parametrize("span, device", [(GROUND, "gear and tail rotor"), (HOVER, "tail rotor"),
                                          (CRUISE, "elevator")])
def test_pitch_trim_is_the_hand_moment_balance(flight, span, device):
    ac, sim, rec = flight
    idx = window(rec, *span)
    a_x, a_z = (np.gradient(rec.qdot(n), rec.t) for n in ("x", "z"))
    tail, other = np.array([moments_about_cm(ac, sim, rec, i, (a_x[i], a_z[i])) for i in idx]).T
    print(f"{device}: tail {tail.mean():.1f} N m, others {other.mean():.1f} N m")
    # measured: 0.8 N m of 147 on the ground (the gear's pitch mode, zeta 0.3, still ringing), 0.1 N m of 386
    # (hover), 0.2 N m of 7176 (cruise): the unsteady residual of a steady state
    assert abs(tail.mean() + other.mean()) < 1e-3 * abs(other.mean()) + 2.0
    assert np.abs(rec.q("attitude")[idx]).max() < 2.0 * DEG


def test_attitude_held_within_2_deg_through_the_conversion_and_the_flight_kept(flight):
    ac, sim, rec = flight
    lay = sim.layout
    att = rec.q("attitude")
    sch = sim.model.schedule
    kinds = list(sch.kind)
    conv = window(rec, sch.t0[kinds.index(K_CONVERSION)], sch.t0[kinds.index(K_CRUISE)] + 4.0)
    print("max |attitude| in the conversion (deg):", np.abs(att[conv]).max() / DEG)
    assert np.abs(att[conv]).max() < 2.0 * DEG
    z = rec.q("z") - lay.static_z
    i12, i_end = np.argmin(abs(rec.t - 12.0)), len(rec.t) - 1
    assert abs(z[i12] / FT - 200.09) < 5.0  # the paper's altitude within a few ft
    assert abs(rec.qdot("x")[i_end] / KT - 200.0) < 2.0


def test_tail_rotor_in_hover_elevator_in_cruise(flight):
    ac, sim, rec = flight
    g = rec.diag
    h, c = window(rec, *HOVER), window(rec, *CRUISE)
    assert np.all(g[h, OUT.elevator] == pytest.approx(0.0, abs=1e-9))  # below the blend: the tail rotor alone
    assert np.all(np.abs(g[c, OUT.tail_thrust_cmd]) < 1e-9)  # above it: the elevator alone
    assert g[c, OUT.tail_q].min() > ac.pitch_control.blend_end_Pa


def test_bad_tail_and_pitch_control_inputs_name_the_field_and_limit():
    d = pitched_aircraft_dict()
    d["tail"]["elevator_tau"] = 1.5
    d["pitch_control"]["blend_end_Pa"] = 100.0
    with pytest.raises(ConfigError) as e:
        aircraft_from_dict(d)
    text = str(e.value)
    assert "tail.elevator_tau" in text and "1" in text
    assert "pitch_control.blend_end_Pa" in text and "blend_start_Pa = 400" in text
    d = pitched_aircraft_dict()
    d["pitch_control"]["omega_rad_s"] = 2.0  # k_i = 40 beyond the Routh limit 2 x 0.8 x 8 = 12.8
    with pytest.raises(ConfigError) as e:
        aircraft_from_dict(d)
    assert "pitch_control.integral_per_s3" in str(e.value) and "12.8" in str(e.value)


def test_results_carry_the_attitude_in_degrees(flight):
    from tiltwing.results import build_dataset

    ac, sim, rec = flight
    ds = build_dataset(rec)
    assert ds.attitude.attrs["units"] == "degree" and ds.attitude_rate.attrs["units"] == "degree s-1"
    np.testing.assert_allclose(ds.attitude.values * DEG, rec.q("attitude"), rtol=1e-12, atol=0.0)
    np.testing.assert_allclose(ds.attitude_rate.values * DEG, rec.qdot("attitude"), rtol=1e-12, atol=0.0)
    assert "tail_rotor_thrust" in ds and "elevator" in ds
