"""Compile a validated aircraft and scenario into the frozen model (assembly.Model) and its layout.

This is where configuration units end: everything in the model is SI (m, kg, s, rad, N). One builder per
parameter group; the mapping from each configuration field to the model is listed in docs/model.md.
"""

from __future__ import annotations

import math

import numpy as np

from .aero.airfoil import airfoil_model, lift_slope, load_airfoil
from .aero.blade_element import RotorSections, gauss_points
from .aero.section import SectionOptions
from .aero.tail import Tail
from .assembly import Model
from .config.phases import LAW_BLEND_DEG, PHASE_KINDS
from .config import DEG, Aircraft, Scenario, check_compatible, effective_wind_m_s, thrust_limit_N
from .control.collective import CollectiveLaw
from .control.guidance import ThrustLaw, altitude_gains
from .control.pitch import PitchLaw
from .flight_control import MODE_EXTERNAL, MODE_FIXED, MODE_FLIGHT, MODE_SCHEDULED, Control, Schedule
from .inflow.pitt_peters import apparent_mass
from .layout import Layout
from .multibody.tiltwing_tree import tiltwing_tree
from .plant import Air, Fuselage, Gear, Rotor, Structure, Wing

CLIMB_TRANSITION_S = 0.25  # s: start and end acceleration transitions of the climb's double-S profile
CLIMB_REVERSAL_S = 0.6  # s: half the duration of its mid-climb reversal from +A to -A
TILT_OMEGA = 2.0  # rad/s: the tilt's tracking law when it holds the speed (flight_control.tilt_demand)
WING_ALT_OMEGA = 0.7  # rad/s: the wing-borne altitude hold through the tilt, critically damped, below TILT_OMEGA
WING_TILT_MAX_DEG = 30.0  # deg: its largest correction of the scheduled tilt
HOLD_OMEGA = 30.0  # rad/s: the stiff law that holds a fixed or scheduled collective
SLAVE_RATE = 20.0  # 1/s: how fast the speed command follows the flight speed before the speed law
SPEED_FILTER_OMEGA, SPEED_FILTER_ZETA = 2.0, 1.0  # rad/s, 1: the cruise speed-command filter
T_MIN_OVER_WEIGHT = 1.5  # the thrust command may go down to -1.5 weight (braking the climb)
T_BAND_OVER_T_MAX = 0.05  # soft band of the thrust limits
GEAR_FADE_M = 0.005  # m: brake fade-out over the last 5 mm of gear extension
GEAR_ANCHOR_S = 0.1  # s: the brake anchor catches up with the fuselage while the gear is partly loaded
CYCLIC_OMEGA = 60.0  # rad/s: the cyclic pitch tracking law (plant.cyclic_pitch_drive), 1.5 x the rotor speed
INFLOW_STATE_COUNT = {"uniform": 1, "three_state": 3}
COLLECTIVE_MODES = {"controller": MODE_FLIGHT, "fixed": MODE_FIXED, "scheduled": MODE_SCHEDULED,
                    "external": MODE_EXTERNAL}


mass_geometry = Aircraft.mass_geometry  # the tree's plain data (config/aircraft.py)


def build_model(ac: Aircraft, sc: Scenario, order: str = "by_blade", collective: str | None = None
                ) -> tuple[Model, Layout]:
    """The frozen Model of the assembled tilt-wing and its Layout.

    order: the tree's body order (multibody/tiltwing_tree.ORDERS); nothing depends on it but the layout.
    collective: overrides the scenario's rig.collective ('external': u set from Python, Simulation.set_input).
    """
    check_compatible(ac, sc)
    tree = tiltwing_tree(mass_geometry(ac), order)
    layout = _layout(tree, ac, sc)
    compiled = tree.compile()
    mode = collective or sc.rig.collective
    cyclic_on = mode == "external" or sc.rig.theta1c_deg != 0.0 or sc.rig.theta1s_deg != 0.0
    rotor = rotor_group(ac, CYCLIC_OMEGA if cyclic_on else 0.0)
    m = Model(addr=layout.addr, tree=compiled, air=air_group(ac, sc), rotor=rotor, wing=wing_group(ac),
              fuselage=Fuselage(f_x=ac.fuselage.flat_plate_area_x_m2, f_z=ac.fuselage.flat_plate_area_z_m2),
              structure=structure_group(ac), gear=gear_group(ac), schedule=schedule_group(sc),
              control=control_group(ac, sc, rotor, collective), tail=tail_group(ac),
              pitch=pitch_group(ac, compiled, layout))
    return m, layout


def build_layout(ac: Aircraft, sc: Scenario, order: str = "by_blade") -> Layout:
    """The layout alone (names, sizes, offsets), without compiling the model."""
    return _layout(tiltwing_tree(mass_geometry(ac), order), ac, sc)


def _layout(tree, ac: Aircraft, sc: Scenario) -> Layout:
    clamped = ("x", "z", "delta") if sc.rig.mode == "whirl_tower" else ()
    radii, _ = gauss_points(ac.rotor.root_cutout_m, ac.rotor.radius_m, ac.rotor.gauss_points)
    counts = ac.rotor_blade_counts
    return Layout.build(tree.body_names, tree.coordinate_names, sum(counts), ac.rotor.gauss_points,
                        clamped=clamped, section_radii=radii, static_z=static_deflection_m(ac, sc),
                        n_inflow=INFLOW_STATE_COUNT[ac.rotor.inflow], rotor_blades=counts,
                        pitch=ac.fuselage.pitch)


def air_group(ac: Aircraft, sc: Scenario) -> Air:
    return Air(rho=ac.air.density_kg_m3, a_sound=ac.air.speed_of_sound_m_s,
               gravity=np.array([0.0, 0.0, -ac.air.gravity_m_s2]),
               wind=np.array(effective_wind_m_s(ac, sc), float), vacuum=bool(sc.rig.vacuum))


def rotor_group(ac: Aircraft, cyclic_omega: float = 0.0) -> Rotor:
    r = ac.rotor
    radii, weights = gauss_points(r.root_cutout_m, r.radius_m, r.gauss_points)
    pos = np.zeros((r.gauss_points, 3))
    pos[:, 0] = radii - ac.blade_cm_radius_m  # on the pitch axis, from the blade CM
    sections = RotorSections(chord=r.chord_m, r=pos, twist=np.array([r.twist_at_rad(x) for x in radii]),
                             weight=np.ascontiguousarray(weights, float))
    # a clockwise rotor's blade frame has e1 = -r (multibody/tiltwing_tree.py): its sections lie along -e1
    sections_cw = sections._replace(r=np.ascontiguousarray(-pos))
    airfoil = airfoil_model(load_airfoil(r.airfoil))
    opts = SectionOptions(tc_factor=r.bl_time_constant_factor, fade_speed=r.low_speed_fade_m_s,
                          blend_lo=r.blend_start_deg * DEG, blend_hi=r.blend_end_deg * DEG,
                          dynamic_stall=1.0 if r.dynamic_stall else 0.0)
    return Rotor(radius=r.radius_m, solidity=r.solidity, lift_slope=lift_slope(airfoil), sections=sections,
                 airfoil=airfoil, section_options=opts, apparent_mass=apparent_mass(r.apparent_mass),
                 cm_radius=ac.blade_cm_radius_m, cyclic_omega=float(cyclic_omega),
                 spin=np.array([p.spin for p in ac.rotor_places] or [1], float),
                 differential=np.array(ac.rotor_differentials, float), sections_cw=sections_cw)


def wing_group(ac: Aircraft) -> Wing:
    w, r = ac.wing, ac.rotor
    # the wing's unsteady section takes the blade sections' model settings (one home: rotor.*), its own switch
    opts = SectionOptions(tc_factor=r.bl_time_constant_factor, fade_speed=r.low_speed_fade_m_s,
                          blend_lo=r.blend_start_deg * DEG, blend_hi=r.blend_end_deg * DEG, dynamic_stall=1.0)
    return Wing(ac=np.array(w.aero_centre_offset_m, float), area=w.area_m2, chord=w.chord_m,
                airfoil=airfoil_model(load_airfoil(w.airfoil)), slipstream=bool(w.slipstream), span=w.span_m,
                rotor_station=np.array(ac.rotor_stations_m, float), slip_distance=ac.slipstream_distance_m,
                slip_lever=np.array([p.station for p in ac.rotor_places] or [0.0], float) - w.aero_centre_offset_m[1],
                dynamic_stall=bool(w.dynamic_stall), section_options=opts)


def structure_group(ac: Aircraft) -> Structure:
    r = ac.rotor
    return Structure(c_lag=r.lag_damper_N_m_s_per_rad, k_lag=r.lag_spring_N_m_per_rad,
                     beta_droop=r.droop_stop_deg * DEG, beta_up=r.up_stop_deg * DEG,
                     k_stop=r.stop_stiffness_N_m_per_rad, c_stop=r.stop_damping_N_m_s_per_rad)


def gear_group(ac: Aircraft) -> Gear:
    g = ac.landing_gear
    return Gear(k_z=g.stiffness_z_N_per_m, c_z=g.damping_z_N_s_per_m, k_x=g.stiffness_x_N_per_m,
                c_x=g.damping_x_N_s_per_m, p_ref=GEAR_FADE_M, tau_anchor=GEAR_ANCHOR_S,
                pitch_arm=g.pitch_arm_m)


def tail_group(ac: Aircraft) -> Tail:
    """The horizontal tail, elevator and tail rotor (aero/tail.py); the plant uses it only with fuselage pitch."""
    t = ac.tail
    return Tail(area=t.area_m2, arm=t.arm_m, height=t.height_m,
                lift_slope=t.lift_slope_per_rad, tau=t.elevator_tau, incidence=t.incidence_rad,
                alpha_max=t.stall_rad, elevator_max=t.elevator_max_rad, wing_span=ac.wing.span_m,
                rotor_T_max=t.rotor_thrust_max_N, rotor_tau=t.rotor_time_constant_s,
                elevator_tau=t.elevator_time_constant_s)


def pitch_inertia(compiled_tree, layout: Layout) -> float:
    """The whole aircraft's pitch inertia about the fuselage CM (kg m^2): the attitude-attitude entry of the
    mass matrix at the start (every joint at zero); 0 without fuselage pitch."""
    if not layout.pitch:
        return 0.0
    from .multibody.system import MultibodySystem

    M = MultibodySystem(compiled_tree, gravity=(0.0, 0.0, 0.0)).mass_matrix(np.zeros(layout.n_q))
    i = layout.coordinate("attitude")
    return float(M[i, i])


def pitch_group(ac: Aircraft, compiled_tree, layout: Layout) -> PitchLaw:
    """The pitch attitude controller (control/pitch.py), its loop shaped on the aircraft's pitch inertia."""
    p, t = ac.pitch_control, ac.tail
    # without a tail surface the tail rotor trims at every speed (the elevator's share never starts)
    q_lo, q_hi = (p.blend_start_Pa, p.blend_end_Pa) if t.area_m2 > 0.0 else (math.inf, math.inf)
    return PitchLaw(inertia=pitch_inertia(compiled_tree, layout),
                    omega=p.omega_rad_s, zeta=p.damping, k_i=p.integral_per_s3, arm=t.arm_m,
                    q_lo=q_lo, q_hi=q_hi,
                    elevator_area_slope=max(t.area_m2 * t.lift_slope_per_rad * t.elevator_tau, 1e-12),
                    elevator_max=t.elevator_max_rad, attitude_cmd=p.attitude_rad)


def schedule_group(sc: Scenario) -> Schedule:
    """The phase table of the scenario's resolved phases (config/phases.Segment -> flight_control.Schedule)."""
    seg = sc.segments
    spin = seg[0]
    col = lambda f, dt=float: np.array([f(s) for s in seg], dt)  # noqa: E731
    last, src = -1, []
    for s in seg:
        last = s.index if s.kind in ("conversion", "back_conversion") else last
        src.append(last)
    return Schedule(
        t_spin0=spin.t0, t_spin1=spin.t_ramp, omega_f=spin.omega, rotor_held=sc.rig.rotor_speed == "held",
        climb_r=CLIMB_TRANSITION_S, climb_rm=CLIMB_REVERSAL_S, tilt_locked=sc.rig.mode == "whirl_tower",
        delta_hold=sc.altitude_hold_until_deg * DEG,
        kind=col(lambda s: PHASE_KINDS.index(s.kind), np.int64), t0=col(lambda s: s.t0), t1=col(lambda s: s.t1),
        h0=col(lambda s: s.h0), h1=col(lambda s: s.h1), d0=col(lambda s: s.d0), d1=col(lambda s: s.d1),
        t_knee=col(lambda s: s.t_knee), d_knee=col(lambda s: s.d_knee), blend=col(lambda s: s.blend),
        speed=col(lambda s: s.speed), a_max=col(lambda s: s.a_max), flying=col(lambda s: float(s.flying)),
        speed_by_tilt=col(lambda s: float(s.speed_by_tilt)), t_contact=col(lambda s: s.t_contact),
        t_down=col(lambda s: s.t_down), tilt_src=np.array(src, np.int64))


def control_group(ac: Aircraft, sc: Scenario, rotor: Rotor, collective: str | None = None) -> Control:
    ctl, rig = sc.controller, sc.rig
    mode = COLLECTIVE_MODES[collective or rig.collective]
    if not rig.controller_enabled and mode == MODE_FLIGHT:
        mode, theta_fixed = MODE_FIXED, ctl.ground_collective_deg * DEG
    else:
        theta_fixed = rig.fixed_collective_deg * DEG
    K_p, K_v = altitude_gains(ctl.altitude_omega_rad_s, ctl.altitude_damping)
    M, g = ac.total_mass_kg, ac.air.gravity_m_s2
    T_max = thrust_limit_N(ac, sc)
    hold = sc.altitude_hold_until_deg
    law = ThrustLaw(M_total=M, g=g, K_p=K_p, K_v=K_v, K_u=ctl.speed_gain_per_s, delta_a=hold * DEG,
                    delta_b=min(hold + LAW_BLEND_DEG, sc.max_tilt_deg) * DEG,
                    T_min=-T_MIN_OVER_WEIGHT * M * g, T_max=T_max, T_band=T_BAND_OVER_T_MAX * T_max)
    coll = CollectiveLaw(sigma=rotor.solidity, a_lift=rotor.lift_slope, K=ctl.gain, tau=ctl.tau_s,
                         theta_min=ctl.collective_min_deg * DEG, theta_max=ctl.collective_max_deg * DEG)
    sched = np.array([[t, d * DEG] for t, d in rig.collective_schedule], float).reshape(-1, 2)
    return Control(mode=mode, thrust_law=law, collective_law=coll, speed_filter_omega=SPEED_FILTER_OMEGA,
                   speed_filter_zeta=SPEED_FILTER_ZETA, slave_rate=SLAVE_RATE,
                   theta_ground=ctl.ground_collective_deg * DEG, theta_fixed=theta_fixed,
                   schedule=sched if len(sched) else np.zeros((1, 2)), hold_omega=HOLD_OMEGA,
                   cyclic_c=rig.theta1c_rad, cyclic_s=rig.theta1s_rad, tilt_min=ac.wing.tilt_min_deg * DEG,
                   tilt_omega=TILT_OMEGA,
                   wing_lift_slope_area=ac.wing.area_m2 * lift_slope(load_airfoil(ac.wing.airfoil)),
                   wing_kp=WING_ALT_OMEGA ** 2, wing_kv=2.0 * WING_ALT_OMEGA, wing_tilt_max=WING_TILT_MAX_DEG * DEG)


def static_deflection_m(ac: Aircraft, sc: Scenario) -> float:
    """z of the fuselage at rest on its gear (m, < 0); 0 on the whirl tower (clamped)."""
    if sc.rig.mode == "whirl_tower":
        return 0.0
    return -ac.total_mass_kg * ac.air.gravity_m_s2 / ac.landing_gear.stiffness_z_N_per_m


def initial_collective(m: Model) -> float:
    c = m.control
    if c.mode == MODE_SCHEDULED:
        return float(c.schedule[0, 1])
    return c.theta_fixed if c.mode == MODE_FIXED else c.theta_ground


def initial_state(m: Model, layout: Layout, ac: Aircraft, sc: Scenario) -> np.ndarray:
    """At rest: gear at its static deflection, collective at its initial setting, inflow zero, blades at the
    given flap and lag angles (zero for every blade when none are given); on the ground with the rotor at rest,
    a blade with zero flap starts on its droop stop under its weight."""
    y = np.zeros(layout.n_y)
    q, qd = y[layout.blocks["q"]], y[layout.blocks["qdot"]]
    a, rig = layout.addr, sc.rig
    q[a.z] = layout.static_z
    nr = layout.n_rotors  # the rig's angles are the first rotor's, repeated on every rotor
    flap = np.tile(np.array(rig.initial_flap_deg or [0.0] * layout.rotor_blades[0]) * DEG, nr)[:layout.n_blades]
    lag = np.tile(np.array(rig.initial_lag_deg or [0.0] * layout.rotor_blades[0]) * DEG, nr)[:layout.n_blades]
    q[a.flap], q[a.lag], q[a.pitch] = flap, lag, initial_collective(m)
    y[a.gear] = q[a.x]  # the brakes hold the aircraft where it stands
    if m.schedule.rotor_held:
        qd[a.azimuths] = m.schedule.omega_f
    # the cyclic reference of plant.cyclic_pitch_drive at psi = 0 (the blades start on it), rotor by rotor
    psi_k = np.concatenate([2.0 * np.pi * np.arange(n) / n for n in layout.rotor_blades])
    t1c, t1s = m.control.cyclic_c, m.control.cyclic_s
    if t1c != 0.0 or t1s != 0.0:
        q[a.pitch] += t1c * np.cos(psi_k) + t1s * np.sin(psi_k)
        qd[a.pitch] += qd[a.azimuth] * (-t1c * np.sin(psi_k) + t1s * np.cos(psi_k))
    elif rig.mode == "free":
        droop = m.structure.beta_droop - blade_weight_moment(ac) / m.structure.k_stop
        q[a.flap] = np.where(flap == 0.0, droop, flap)
    return y


def blade_weight_moment(ac: Aircraft) -> float:
    """Gravity moment of everything outboard of the flap hinge about it, blade horizontal (N m)."""
    return ac.air.gravity_m_s2 * ac.flap_first_moment_kg_m * math.cos(ac.rotor.droop_stop_deg * DEG)


LAYOUT_DOC_BEGIN, LAYOUT_DOC_END = "<!-- generated: layout begin -->", "<!-- generated: layout end -->"


def layout_doc() -> str:
    """docs/model.md's state-layout tables, generated from the packaged aircraft's layout."""
    from .config import load_aircraft, load_scenario
    from .layout import layout_markdown
    from .multibody.tiltwing_tree import COORDINATE_DOC

    return layout_markdown(build_layout(load_aircraft(), load_scenario()), COORDINATE_DOC)


ROTORS_LAYOUT_DOC_BEGIN = "<!-- generated: rotors layout begin -->"
ROTORS_LAYOUT_DOC_END = "<!-- generated: rotors layout end -->"


def rotors_layout_doc() -> str:
    """docs/model.md's layout tables of a several-rotor aircraft: the packaged XC-142A class, four rotors."""
    from importlib.resources import files

    from .config import load_aircraft, load_scenario
    from .layout import layout_markdown
    from .multibody.tiltwing_tree import COORDINATE_DOC

    data = files("tiltwing") / "data"
    ac, sc = load_aircraft(data / "xc142a_aircraft.toml"), load_scenario(data / "xc142a_flight.toml")
    return layout_markdown(build_layout(ac, sc), COORDINATE_DOC)


def write_layout_doc(path) -> None:
    """Replace the generated blocks of ``path`` (between the LAYOUT_DOC and ROTORS_LAYOUT_DOC markers) with
    ``layout_doc()`` and ``rotors_layout_doc()``."""
    replace_generated(path, LAYOUT_DOC_BEGIN, LAYOUT_DOC_END, layout_doc())
    replace_generated(path, ROTORS_LAYOUT_DOC_BEGIN, ROTORS_LAYOUT_DOC_END, rotors_layout_doc())


def replace_generated(path, begin: str, end: str, block: str) -> None:
    """Replace what lies between the lines ``begin`` and ``end`` of the file ``path`` with ``block``."""
    from pathlib import Path

    p = Path(path)
    text = p.read_text(encoding="utf-8")
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    p.write_text(f"{head}{begin}\n{block}{end}{tail}", encoding="utf-8")


if __name__ == "__main__":
    import sys

    write_layout_doc(sys.argv[1] if len(sys.argv) > 1 else "docs/model.md")
