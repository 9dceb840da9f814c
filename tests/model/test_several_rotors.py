"""Several rotors on the wing (docs/multibody.md, "Several rotors"): a counter-rotating pair in hover cancels
its roll moment and its yaw torque on the airframe; each rotor of an n-rotor model carries the single rotor's
loads at the same state; bad rotor placements are refused naming the field and the limit."""

from __future__ import annotations

import numpy as np
import pytest

from model_runs import OMEGA, RIG_STEP_S, last_revolutions
from tiltwing.config import ConfigError, aircraft_from_dict, load_aircraft, scenario_from_dict
from tiltwing.layout import OUT, ROTOR_OUTPUTS
from tiltwing.multibody.tiltwing_tree import rotor_name
from tiltwing.plant import plant_derivatives
from tiltwing.timeloop import Simulation, run_records

STATION = 6.0  # m: two 5 m rotors 12 m apart on a 24 m wing
WIDE_WING = {"span_m": 24.0, "chord_m": 1.25, "area_m2": 30.0}


def aircraft(*rotors, span_m=24.0):
    """The packaged aircraft on a wing of span_m (24 m) with the given (station m, rotation) rotors."""
    wing = {"span_m": span_m, "chord_m": 1.25, "area_m2": 1.25 * span_m}
    return aircraft_from_dict({"wing": wing, "rotors": [{"station_m": y, "rotation": s} for y, s in rotors]})


def hover(ac, end_time_s=2.0):
    """Whirl tower, rotors held at 40 rad/s, collective 8 deg fixed."""
    sc = scenario_from_dict({
        "solver": {"end_time_s": end_time_s, "output_step_s": 0.002, "step_s": RIG_STEP_S},
        "spin_up": {"rotor_speed_rad_s": OMEGA},
        "rig": {"mode": "whirl_tower", "rotor_speed": "held", "collective": "fixed", "fixed_collective_deg": 8.0},
    })
    return run_records(ac, sc)


def rotor_out(rec, r, name):
    return rec.diag[:, rec.layout.rotor_output(r, name)]


@pytest.fixture(scope="module")
def counter_rotating():
    return hover(aircraft((STATION, "ccw"), (-STATION, "cw")))


@pytest.fixture(scope="module")
def co_rotating():
    return hover(aircraft((STATION, "ccw"), (-STATION, "ccw")))


def test_counter_rotating_pair_has_no_net_roll_moment_or_yaw_torque_in_hover(counter_rotating):
    rec = counter_rotating
    m = last_revolutions(rec.t, 4)
    T0 = rotor_out(rec, 0, "thrust")[m]
    roll_0 = rotor_out(rec, 0, "Mx")[m]  # about the pivot, world X: the thrust at 6 m
    # each rotor rolls the aircraft by T y_r (no in-plane force in axisymmetric hover): measured 6e-16
    assert np.abs(roll_0 / (T0 * STATION) - 1.0).max() < 1e-9
    Q0 = rotor_out(rec, 0, "Qz")[m]  # the drive's reaction torque on the wing, world Z
    assert np.abs(Q0).min() > 0.01 * T0.mean() * STATION  # a real torque, not round-off
    roll = sum(rotor_out(rec, r, "Mx") for r in range(2))[m]
    yaw = sum(rotor_out(rec, r, "Mz") + rotor_out(rec, r, "Qz") for r in range(2))[m]
    # mirror images: round-off of the two rotors' arithmetic only (measured 1.6e-15 and 3.4e-15 of T y_r, against
    # a torque of 6 % of T y_r per rotor); tolerance 1e-13
    scale = np.abs(T0 * STATION).max()
    assert np.abs(roll).max() < 1e-13 * scale
    assert np.abs(yaw).max() < 1e-13 * scale
    # equal thrust and shaft torque, mirrored flap and lag
    np.testing.assert_allclose(rotor_out(rec, 1, "thrust"), rotor_out(rec, 0, "thrust"), rtol=1e-10, atol=1e-6)
    np.testing.assert_allclose(rotor_out(rec, 1, "shaft_torque"), rotor_out(rec, 0, "shaft_torque"), rtol=1e-10,
                               atol=1e-6)
    beta = rec.q("beta")
    np.testing.assert_allclose(beta[:, 4:], beta[:, :4], atol=1e-11)


def test_co_rotating_pair_adds_its_torques(co_rotating, counter_rotating):
    """The contrast: two rotors turning the same way put twice one rotor's torque on the airframe, and the
    same thrust and torque per rotor as the counter-rotating pair (the sense of rotation alone differs)."""
    rec = co_rotating
    m = last_revolutions(rec.t, 4)
    yaw = sum(rotor_out(rec, r, "Mz") + rotor_out(rec, r, "Qz") for r in range(2))[m]
    one = (rotor_out(rec, 0, "Mz") + rotor_out(rec, 0, "Qz"))[m]
    np.testing.assert_allclose(yaw, 2.0 * one, rtol=1e-12)  # measured 1.4e-14
    np.testing.assert_allclose(rotor_out(rec, 0, "thrust"), rotor_out(counter_rotating, 0, "thrust"), rtol=1e-10)
    np.testing.assert_allclose(rotor_out(rec, 0, "Qz"), -rotor_out(counter_rotating, 1, "Qz"), rtol=1e-10)


def copy_rotor_state(single, multi, y1):
    """The n-rotor state y whose every rotor is in the single rotor's state y1 (coordinates, rates, section and
    inflow states); x, z and delta copied."""
    ls, lm = single.layout, multi.layout
    y = np.zeros(lm.n_y)
    q1, qm = ls.blocks["q"].start, lm.blocks["q"].start
    d1, dm = ls.blocks["qdot"].start, lm.blocks["qdot"].start
    for name in ("x", "z", "delta"):
        y[qm + lm.coordinate(name)] = y1[q1 + ls.coordinate(name)]
        y[dm + lm.coordinate(name)] = y1[d1 + ls.coordinate(name)]
    nb, nr = ls.n_blades, lm.n_rotors
    for r in range(nr):
        for base in ["psi"] + [f"{j}_{k}" for j in ("beta", "theta", "zeta") for k in range(nb)]:
            parts = base.split("_")
            name = rotor_name(parts[0], r, nr, int(parts[1]) if len(parts) > 1 else None)
            y[qm + lm.coordinate(name)] = y1[q1 + ls.coordinate(base)]
            y[dm + lm.coordinate(name)] = y1[d1 + ls.coordinate(base)]
    a1, am = ls.blocks["aero"], lm.blocks["aero"]
    y[am] = np.tile(y1[a1], nr)
    i1, im = ls.blocks["inflow"], lm.blocks["inflow"]
    y[im] = np.tile(y1[i1], nr)
    return y


@pytest.mark.parametrize("spins", [("ccw", "ccw", "ccw", "ccw"), ("ccw", "cw", "ccw", "cw")])
def test_each_rotor_of_an_n_rotor_model_carries_the_single_rotor_loads(spins):
    """Rotors at -16.5, -5.5, 5.5, 16.5 m on a 44 m wing in the single rotor's state (free aircraft climbing
    at 3 m/s, forward 20 m/s,
    tilting at 0.1 rad/s with the wing at 30 deg, rotor at 40 rad/s, inflow 8 m/s): each rotor's blade loads,
    thrust, hub moments and inflow rate equal the single rotor's (the wing only turns about Y, so a hub at y_r
    moves as the hub on the centre line; a clockwise rotor's loads are the mirror image)."""
    from tiltwing.config import load_scenario

    ac1 = aircraft(span_m=44.0)
    stations = (-16.5, -5.5, 5.5, 16.5)
    acn = aircraft(*zip(stations, spins), span_m=44.0)
    sc = load_scenario()
    s1, sn = Simulation(ac1, sc), Simulation(acn, sc)
    rng = np.random.default_rng(3)
    l1 = s1.layout
    y1 = np.zeros(l1.n_y)
    q, qd = l1.blocks["q"].start, l1.blocks["qdot"].start
    y1[q + l1.coordinate("delta")], y1[qd + l1.coordinate("delta")] = 0.5, 0.1
    y1[qd + l1.coordinate("x")], y1[qd + l1.coordinate("z")] = 20.0, 3.0
    y1[q + l1.coordinate("psi")], y1[qd + l1.coordinate("psi")] = 0.7, OMEGA
    for j, amp in (("beta", 0.05), ("theta", 0.15), ("zeta", 0.02)):
        y1[q + l1.q_index(j)] = rng.uniform(-amp, amp, l1.n_blades) + (0.1 if j == "theta" else 0.0)
        y1[qd + l1.q_index(j)] = rng.uniform(-2 * amp, 2 * amp, l1.n_blades)
    y1[l1.blocks["aero"]] = rng.uniform(-1e-3, 1e-3, l1.blocks["aero"].stop - l1.blocks["aero"].start)
    y1[l1.blocks["inflow"]] = 8.0
    yn = copy_rotor_state(s1, sn, y1)
    u = np.zeros(s1.work.u.shape[0])
    plant_derivatives(s1.model, s1.work, y1, u)
    plant_derivatives(sn.model, sn.work, yn, u)
    g1, gn = s1.work.diag, sn.work.diag
    nb = l1.n_blades
    # round-off only: measured <= 7e-15 relative (the rotors' positions differ, their arithmetic too)
    for r, spin in enumerate(spins):
        for name in ("thrust", "CT", "v0", "V_ax", "V_ip", "hub_Mc"):
            i1, i_n = l1.rotor_output(0, name), sn.layout.rotor_output(r, name)
            assert gn[i_n] == pytest.approx(g1[i1], rel=1e-13, abs=1e-9), (r, name)
        sign = 1.0 if spin == "ccw" else -1.0  # the lateral moment of a mirror image changes sign
        assert gn[sn.layout.rotor_output(r, "hub_Ls")] == pytest.approx(sign * g1[l1.rotor_output(0, "hub_Ls")],
                                                                        rel=1e-13)
        F1, Fn = s1.work.blade_loads.F[:nb], sn.work.blade_loads.F[r * nb:(r + 1) * nb]
        mirror = np.array([1.0, sign, 1.0])
        np.testing.assert_allclose(Fn, F1 * mirror, rtol=1e-13, atol=1e-13 * np.abs(F1).max())
        i1, i_n = l1.blocks["inflow"].start, sn.layout.blocks["inflow"].start + r
        assert sn.work.ydot[i_n] == pytest.approx(s1.work.ydot[i1], rel=1e-13)
    assert gn[OUT.thrust] == pytest.approx(len(spins) * g1[OUT.thrust], rel=1e-12)


def test_rotor_outputs_are_named():
    lay = Simulation(aircraft((STATION, "ccw"), (-STATION, "cw")), scenario_from_dict({})).layout
    names = lay.output_names()
    assert names[lay.rotor_output(1, "thrust")] == "rotor1_thrust"
    assert len(names) == lay.n_diag
    assert set(ROTOR_OUTPUTS) <= {n.split("_", 1)[1] for n in names if n.startswith("rotor1")}
    assert "psi_1" in lay.coordinates and "beta_1_3" in lay.coordinates and "hub_1" in lay.bodies


@pytest.mark.parametrize("rotors, field, limit", [
    ([{"station_m": 13.0}], "rotors[0].station_m", "+-12"),
    ([{"station_m": 2.0}, {"station_m": -2.0}], "rotors[1].station_m", "at least 2 rotor.radius_m = 10"),
    ([{"station_m": 0.0, "rotation": "up"}], "rotation", "ccw"),
    ([{"station_m": 0.0, "blades": 1}], "blades", "2"),
])
def test_bad_rotor_placement_names_the_field_and_the_limit(rotors, field, limit):
    with pytest.raises(ConfigError) as e:
        aircraft_from_dict({"wing": WIDE_WING, "rotors": rotors})
    text = str(e.value)
    assert field in text and limit in text, text


def test_differential_collective_drives_the_two_sides_apart():
    """u = (collective c, ..., collective_diff d): rotor r's blade pitches accelerate at c + d_r d, with d_r the
    sign of the station (+1 left, -1 right) by default; the rest of the drives as without it."""
    from tiltwing.layout import IN, INPUTS

    sim = Simulation(aircraft((STATION, "ccw"), (-STATION, "cw")), scenario_from_dict({}))
    lay = sim.layout
    y = sim.y.copy()
    y[lay.qdot_index("psi_0")] = y[lay.qdot_index("psi_1")] = OMEGA
    u = np.zeros(len(INPUTS))
    u[IN.collective], u[IN.collective_diff], u[IN.rotor] = 2.0, 0.5, 0.3
    plant_derivatives(sim.model, sim.work, y, u)
    qdd = sim.work.qddot
    np.testing.assert_array_equal(qdd[[lay.coordinate(f"theta_0_{k}") for k in range(4)]], 2.5)
    np.testing.assert_array_equal(qdd[[lay.coordinate(f"theta_1_{k}") for k in range(4)]], 1.5)
    np.testing.assert_array_equal(qdd[[lay.coordinate("psi_0"), lay.coordinate("psi_1")]], 0.3)


def test_docs_four_rotor_layout_is_current():
    from pathlib import Path

    from tiltwing.model import ROTORS_LAYOUT_DOC_BEGIN, ROTORS_LAYOUT_DOC_END, rotors_layout_doc

    text = (Path(__file__).resolve().parents[2] / "docs" / "model.md").read_text(encoding="utf-8")
    block = text.split(ROTORS_LAYOUT_DOC_BEGIN, 1)[1].split(ROTORS_LAYOUT_DOC_END, 1)[0]
    assert block.strip() == rotors_layout_doc().strip(), "regenerate with: python -m tiltwing.model docs/model.md"
    assert "`psi_3`" in block and "`zeta_3_3`" in block and "| `inflow` | `1134:1138` | 4 |" in block


def test_counter_rotating_pair_in_edgewise_flow_with_three_state_inflow():
    """The pair on the whirl tower in a 10 m/s wind along X (edgewise flow, wake skewed) with the three-state
    inflow: each rotor's own v0, v1c, v1s; the clockwise rotor's lateral gradient v1s and hub moment L_s are the
    mirror image (sign changed), its v0, v1c and thrust equal, and the roll and yaw moments still cancel
    (measured 1.5e-15 and 2.9e-15 of T y_r; tolerance 1e-13)."""
    ac = aircraft_from_dict({"wing": WIDE_WING, "rotor": {"inflow": "three_state"},
                             "rotors": [{"station_m": STATION, "rotation": "ccw"},
                                        {"station_m": -STATION, "rotation": "cw"}]})
    sc = scenario_from_dict({
        "solver": {"end_time_s": 2.0, "output_step_s": 0.002, "step_s": RIG_STEP_S},
        "spin_up": {"rotor_speed_rad_s": OMEGA},
        "rig": {"mode": "whirl_tower", "rotor_speed": "held", "collective": "fixed", "fixed_collective_deg": 8.0,
                "wind_m_s": [10.0, 0.0, 0.0]},
    })
    rec = run_records(ac, sc)
    m = last_revolutions(rec.t, 4)
    i = rec.layout.blocks["inflow"].start
    v = rec.y[m][:, i:i + 6]
    np.testing.assert_allclose(v[:, 3:], v[:, :3] * np.array([1.0, 1.0, -1.0]), rtol=1e-12, atol=1e-12)
    assert np.abs(v[:, 2]).min() > 0.1  # a real lateral gradient (m/s), not zero
    np.testing.assert_allclose(rotor_out(rec, 1, "hub_Ls"), -rotor_out(rec, 0, "hub_Ls"), rtol=1e-10, atol=1e-8)
    scale = np.abs(rotor_out(rec, 0, "thrust")[m] * STATION).max()
    roll = sum(rotor_out(rec, r, "Mx") for r in range(2))[m]
    yaw = sum(rotor_out(rec, r, "Mz") + rotor_out(rec, r, "Qz") for r in range(2))[m]
    assert np.abs(roll).max() < 1e-13 * scale and np.abs(yaw).max() < 1e-13 * scale
