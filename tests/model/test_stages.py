"""Each stage of the right-hand side alone (plant.py, flight_control.py), on a state set by name, against an
independent reference: rigid-body kinematics, the static table and flat-plate drag, the gear at rest, the
rotor's inertia about the shaft, the scheduled references, the thrust law of eq. 14 and the slaved command."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tiltwing.aero.airfoil import load_airfoil
from tiltwing.config import load_aircraft, load_scenario, scenario_from_dict
from tiltwing.flight_control import controller_output, controller_rates, references
from tiltwing.layout import IN, OUT
from tiltwing.plant import (
    fuselage_stage, kinematics, plant_accelerations, plant_loads, rotor_loads, structure_stage, wing_stage,
)
from tiltwing.timeloop import Simulation

AC = load_aircraft()
RHO = AC.air.density_kg_m3


def sim_at(scenario=None, **coords):
    """A Simulation whose state is zero but for the named coordinates and rates (name or name_dot)."""
    sim = Simulation(AC, scenario or load_scenario())
    lay = sim.layout
    sim.y[:] = 0.0
    for name, value in coords.items():
        if name.endswith("_dot"):
            sim.y[lay.qdot_index(name[:-4])] = value
        else:
            sim.y[lay.blocks["q"].start + lay.q_index(name)] = value
    return sim


def test_kinematics_blade_cm_moves_on_its_circle():
    """Rotor at Omega with all joints at zero: each blade CM at radius r_cm moves at Omega r_cm, tangentially."""
    om = 40.0
    sim = sim_at(psi=0.3, psi_dot=om)
    kinematics(sim.model, sim.work, sim.y)
    d, a = sim.work.tree_data, sim.layout.addr
    hub = d.o[a.hub]
    for b in a.blade:
        r = d.c[b] - hub
        assert np.linalg.norm(r) == pytest.approx(AC.blade_cm_radius_m, rel=1e-12)
        np.testing.assert_allclose(d.v_c[b], np.cross([0.0, 0.0, om], r), atol=1e-12)


def test_wing_stage_is_the_static_table():
    """Tilt 80 deg, flying forward at 60 m/s: the wing sees alpha = 10 deg; lift and drag are 1/2 rho V^2 S
    times the table's cl and cd at 10 deg (the table read here by numpy interpolation)."""
    U, delta = 60.0, math.radians(80.0)
    sim = sim_at(delta=delta, x_dot=U)
    kinematics(sim.model, sim.work, sim.y)
    wing_stage(sim.model, sim.work, sim.y)
    g = sim.work.diag
    tab = load_airfoil(AC.wing.airfoil)
    a = math.radians(10.0)
    cl, cd = np.interp(a, tab.alpha, tab.cl[0]), np.interp(a, tab.alpha, tab.cd[0])
    q = 0.5 * RHO * U**2 * AC.wing.area_m2
    assert math.degrees(g[OUT.wing_alpha]) == pytest.approx(10.0, abs=1e-9)
    assert g[OUT.wing_lift] == pytest.approx(q * cl, rel=1e-9)
    assert g[OUT.wing_drag] == pytest.approx(q * cd, rel=1e-9)
    assert g[OUT.wing_V] == pytest.approx(U, rel=1e-12)


def test_fuselage_stage_is_flat_plate_drag():
    U = 50.0
    sim = sim_at(x_dot=U)
    kinematics(sim.model, sim.work, sim.y)
    fuselage_stage(sim.model, sim.work)
    g = sim.work.diag
    assert g[OUT.fus_Fx] == pytest.approx(-0.5 * RHO * U**2 * AC.fuselage.flat_plate_area_x_m2, rel=1e-12)
    assert g[OUT.fus_Fz] == 0.0


def test_structure_stage_gear_carries_the_weight_at_rest():
    sim = Simulation(AC, load_scenario())  # the initial state: at rest on the gear, blades on the droop stops
    kinematics(sim.model, sim.work, sim.y)
    structure_stage(sim.model, sim.work, sim.y)
    g, a = sim.work.diag, sim.layout.addr
    assert g[OUT.gear_Fz] == pytest.approx(AC.weight_N, rel=1e-12)
    assert g[OUT.gear_Fx] == 0.0
    # the droop stop pushes each blade up with the blade's weight moment about the flap hinge
    stop = sim.work.q_joint[a.flap]
    assert np.all(stop > 0.0)


def test_rotor_stage_still_air_rotor_at_rest_gives_no_load():
    sim = sim_at()
    kinematics(sim.model, sim.work, sim.y)
    xadot = sim.work.ydot[sim.layout.blocks["aero"]]
    rotor_loads(sim.model, sim.work, sim.y, xadot)
    assert sim.work.diag[OUT.thrust] == 0.0 and np.all(sim.work.blade_loads.F == 0.0)


def test_plant_accelerations_follow_u_and_the_shaft_torque_is_the_rotor_inertia():
    """Vacuum, rotor at rest, wing clamped on the whirl tower: the driven coordinates accelerate exactly at
    their inputs, and the shaft torque is u times the rotor's inertia about the shaft with the lag hinges free:
    hub, links (parallel axis) and, per blade, the 2-DOF reduction I_s - I_c^2 / I_l of the blade's inertia
    about the shaft I_s = m r^2 + I_zz, about its lag hinge I_l = m d^2 + I_zz, coupled by I_c = m d r + I_zz
    (r, d: CM from the shaft and from the lag hinge). The flap and pitch axes are normal to the shaft."""
    sc = scenario_from_dict({"rig": {"mode": "whirl_tower", "vacuum": True}})
    sim = sim_at(sc)
    m, w = sim.model, sim.work
    plant_loads(m, w, sim.y)
    u = np.zeros(3)
    u[IN.rotor], u[IN.collective], u[IN.tilt] = 2.0, 0.5, 0.7
    plant_accelerations(m, w, sim.y, u)
    a = sim.layout.addr
    assert w.qddot[a.azimuth] == 2.0 and np.all(w.qddot[a.pitch] == 0.5)
    assert w.qddot[a.tilt] == 0.0 and w.qddot[a.x] == 0.0 and w.qddot[a.z] == 0.0  # clamped by the rig
    b, mb = AC.blade, AC.blade.mass_kg
    links = (b.flap_link_mass_kg * AC.flap_link_cm_radius_m**2 + b.pitch_link_mass_kg * AC.pitch_link_cm_radius_m**2
             + 2 * b.link_inertia_kg_m2)
    r, Izz = AC.blade_cm_radius_m, AC.blade_inertia_kg_m2[2]
    d = r - AC.rotor.lag_hinge_m
    blade = (mb * r * r + Izz) - (mb * d * r + Izz) ** 2 / (mb * d * d + Izz)
    I_shaft = AC.hub.polar_inertia_kg_m2 + AC.rotor.blades * (links + blade)
    assert w.diag[OUT.shaft_torque] == pytest.approx(I_shaft * 2.0, rel=1e-9)


def test_references_at_the_schedule_times():
    sc = load_scenario()
    sch = Simulation(AC, sc).model.schedule
    r = references(sch, sc.conversion.end_s + 0.5)
    assert r.tilt == pytest.approx(math.radians(sc.conversion.tilt_deg), abs=1e-12)
    assert abs(r.tilt_rate) < 1e-15
    assert r.rotor_speed == pytest.approx(sc.spin_up.rotor_speed_rad_s, abs=1e-12) and r.rotor_acc == 0.0
    assert r.yc == pytest.approx(sc.climb.altitude_m, abs=1e-12) and r.yc_rate == 0.0
    assert [references(sch, t).phase for t in (0.5, 7.0, 11.0, 13.0, 27.0)] == [0, 1, 2, 3, 4]
    assert references(sch, 0.5).rotor_speed == 0.0 and references(sch, 0.5).tilt == 0.0


def test_controller_hover_at_the_commanded_altitude_asks_for_the_weight():
    """At 200 ft, at rest, after the climb (phase hover), no aero force: T* = M g (eq. 14, trimmed hover);
    with the measured C_T equal to C_T* and no collective rate, the collective law asks for no acceleration."""
    sc = load_scenario()
    sim = sim_at(z=sc.climb.altitude_m, psi_dot=40.0)  # the altitude law acts on z itself
    m, w = sim.model, sim.work
    r = references(m.schedule, 11.0)
    w.diag[:] = 0.0
    T = AC.total_mass_kg * AC.air.gravity_m_s2
    w.diag[OUT.thrust] = T
    w.diag[OUT.CT] = T / (RHO * math.pi * AC.rotor.radius_m**2 * (40.0 * AC.rotor.radius_m) ** 2)
    controller_output(m, w, 11.0, sim.y, r)
    assert w.diag[OUT.thrust_cmd] == pytest.approx(T, rel=1e-12)
    assert w.u[IN.collective] == pytest.approx(0.0, abs=1e-9)
    assert w.u[IN.rotor] == r.rotor_acc and w.u[IN.tilt] == r.tilt_acc


def test_controller_rates_slave_the_speed_command():
    """Before the speed law, U_c follows the flight speed: with U_c = u and U_c_dot = the acceleration, both
    rates are those of a command riding on the flight (dU_c = xddot, dU_c_dot = 0)."""
    sim = sim_at(x_dot=30.0)
    m, w = sim.model, sim.work
    a = sim.layout.addr
    w.qddot[a.x] = 1.5
    sim.y[a.control], sim.y[a.control + 1] = 30.0, 1.5
    controller_rates(m, w, sim.y, references(m.schedule, 11.0))  # hover: before the speed law
    assert w.ydot[a.control] == pytest.approx(1.5, rel=1e-15) and w.ydot[a.control + 1] == 0.0

