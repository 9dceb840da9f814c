"""Compile a validated aircraft and scenario into the frozen model of the assembled tilt-wing (assembly.Params).

This is where configuration units end: everything in Params is SI (m, kg, s, rad, N). The mapping from each
configuration field to the model is listed in docs/model.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .aero.bl_constants import make_bl_table
from .aero.blade_element import gauss_points
from .aero.tables import AirfoilTable, load_c81, load_csv, naca0012
from .assembly import COLL_CONTROLLER, COLL_FIXED, COLL_SCHEDULED, RIG_FREE, RIG_WHIRL, Params, state_size
from .config import DEG, Aircraft, Scenario, check_compatible, effective_wind_m_s, thrust_limit_N
from .control.guidance import altitude_gains
from .inflow.pitt_peters import apparent_mass
from .multibody.tiltwing_tree import TiltwingMassGeometry, build_tiltwing_tree, coordinate_names

PACKAGED_TABLES = {"naca0012": "5e6", "naca0012_re5e6": "5e6", "naca0012_re2e6": "2e6"}
CLIMB_TRANSITION_S = 0.25  # s: start and end acceleration transitions of the climb's double-S profile
CLIMB_REVERSAL_S = 0.6  # s: half the duration of its mid-climb reversal from +A to -A
LAW_BLEND_DEG = 4.0  # deg of tilt over which the thrust law passes from altitude hold to speed hold
HOLD_OMEGA = 30.0
T_MIN_OVER_WEIGHT = 1.5  # the thrust command may go down to -1.5 weight (braking the climb)
GEAR_FADE_M = 0.005  # m: brake fade-out over the last 5 mm of gear extension


def load_airfoil(name_or_path: str, path: Path | None) -> AirfoilTable:
    if name_or_path in PACKAGED_TABLES:
        return naca0012(reynolds=PACKAGED_TABLES[name_or_path])
    p = Path(path if path is not None else name_or_path)
    if p.suffix.lower() == ".c81":
        return load_c81(p)
    return load_csv(p)


def mass_geometry(ac: Aircraft) -> TiltwingMassGeometry:
    r, b, w, h = ac.rotor, ac.blade, ac.wing, ac.hub
    return TiltwingMassGeometry(
        n_blades=r.blades,
        fuselage_mass=ac.fuselage.mass_kg, fuselage_inertia=np.array(ac.fuselage.inertia_kg_m2, float),
        wing_mass=w.mass_kg, wing_inertia=np.array(w.inertia_kg_m2, float), wing_cm=tuple(w.cm_offset_m),
        pivot_height=w.pivot_height_m,
        hub_mass=h.mass_kg, hub_polar_inertia=h.polar_inertia_kg_m2,
        hub_transverse_inertia=h.transverse_inertia_kg_m2, hub_distance=h.distance_from_pivot_m,
        flap_hinge=r.flap_hinge_m, pitch_bearing=r.pitch_bearing_m, lag_hinge=r.lag_hinge_m,
        flap_link_mass=b.flap_link_mass_kg, pitch_link_mass=b.pitch_link_mass_kg,
        link_inertia=b.link_inertia_kg_m2, blade_mass=b.mass_kg, blade_cm_radius=ac.blade_cm_radius_m,
        blade_inertia=tuple(ac.blade_inertia_kg_m2),
    )


@dataclass(frozen=True)
class ModelInfo:
    """Python-side description of the compiled model: names, sizes and the state layout."""

    n_blades: int
    n_points: int
    n_q: int
    n_y: int
    coordinates: list
    radii: np.ndarray  # Gauss point radii (m)
    weights: np.ndarray  # Gauss weights (m)
    static_z: float  # initial gear deflection z (m)

    @property
    def slices(self) -> dict:
        nq, na = self.n_q, 4 * self.n_blades * self.n_points
        return dict(q=slice(0, nq), qdot=slice(nq, 2 * nq), aero=slice(2 * nq, 2 * nq + na),
                    v0=2 * nq + na, U_c=2 * nq + na + 1, U_c_dot=2 * nq + na + 2)


def build_model(ac: Aircraft, sc: Scenario) -> tuple[Params, ModelInfo]:
    """The frozen Params of the assembled model and its ModelInfo."""
    check_compatible(ac, sc)
    r, ctl, rig = ac.rotor, sc.controller, sc.rig
    geo = mass_geometry(ac)
    tree = build_tiltwing_tree(geo)
    nb, npts = r.blades, r.gauss_points
    nq = 4 + 3 * nb
    radii, weights = gauss_points(r.root_cutout_m, r.radius_m, npts)
    cm = ac.blade_cm_radius_m
    pt_r = np.zeros((npts, 3))
    pt_r[:, 0] = radii - cm
    pt_twist = np.array([r.twist_at_rad(x) for x in radii])
    rtab = load_airfoil(r.airfoil, r.airfoil_path)
    wtab = load_airfoil(ac.wing.airfoil, ac.wing.airfoil_path)
    Kp, Kv = altitude_gains(ctl.altitude_omega_rad_s, ctl.altitude_damping)
    M_total = ac.total_mass_kg
    g = ac.air.gravity_m_s2
    T_max = thrust_limit_N(ac, sc)
    sched = np.array([[t, d * DEG] for t, d in rig.collective_schedule], float).reshape(-1, 2)
    if sched.shape[0] == 0:
        sched = np.zeros((1, 2))
    coll_mode = {"controller": COLL_CONTROLLER, "fixed": COLL_FIXED, "scheduled": COLL_SCHEDULED}[rig.collective]
    if not rig.controller_enabled and coll_mode == COLL_CONTROLLER:
        coll_mode = COLL_FIXED
        theta_fixed = ctl.ground_collective_deg * DEG
    else:
        theta_fixed = rig.fixed_collective_deg * DEG
    bl = np.ascontiguousarray(make_bl_table(), float)
    p = Params(
        tree=tree, nb=nb, npts=npts, nq=nq,
        rho=ac.air.density_kg_m3, a_sound=ac.air.speed_of_sound_m_s, gravity=np.array([0.0, 0.0, -g]),
        wind=np.array(effective_wind_m_s(ac, sc), float), vacuum=bool(rig.vacuum),
        radius=r.radius_m, chord=r.chord_m, pt_r=pt_r, pt_twist=pt_twist, pt_weight=np.asarray(weights, float),
        bl_table=bl, tab_alpha=rtab.alpha, tab_mach=rtab.mach, tab_cl=rtab.cl, tab_cd=rtab.cd, tab_cm=rtab.cm,
        tc_factor=r.bl_time_constant_factor, fade_speed=r.low_speed_fade_m_s, blend_lo=r.blend_start_deg * DEG,
        blend_hi=r.blend_end_deg * DEG, sigma=r.solidity, a_lift=_lift_slope(rtab), M11=apparent_mass(r.apparent_mass),
        wing_ac=np.array(ac.wing.aero_centre_offset_m, float), wing_area=ac.wing.area_m2,
        wing_chord=ac.wing.chord_m, wtab_alpha=wtab.alpha, wtab_mach=wtab.mach, wtab_cl=wtab.cl, wtab_cd=wtab.cd,
        wtab_cm=wtab.cm, fus_fx=ac.fuselage.flat_plate_area_x_m2, fus_fz=ac.fuselage.flat_plate_area_z_m2,
        c_lag=r.lag_damper_N_m_s_per_rad, k_lag=r.lag_spring_N_m_per_rad, beta_droop=r.droop_stop_deg * DEG,
        beta_up=r.up_stop_deg * DEG, k_stop=r.stop_stiffness_N_m_per_rad, c_stop=r.stop_damping_N_m_s_per_rad,
        gear_kz=ac.landing_gear.stiffness_z_N_per_m, gear_cz=ac.landing_gear.damping_z_N_s_per_m,
        gear_kx=ac.landing_gear.stiffness_x_N_per_m, gear_cx=ac.landing_gear.damping_x_N_s_per_m,
        gear_pref=GEAR_FADE_M, x0=0.0,
        t_spin0=sc.spin_up.start_s, t_spin1=sc.spin_up.end_s, omega_f=sc.spin_up.rotor_speed_rad_s,
        rotor_held=rig.rotor_speed == "held",
        t_climb0=sc.climb.start_s, t_climb1=sc.climb.end_s, h_climb=sc.climb.altitude_m,
        climb_r=CLIMB_TRANSITION_S, climb_rm=CLIMB_REVERSAL_S,
        t_conv0=sc.conversion.start_s, t_conv1=sc.conversion.end_s, delta_f=sc.conversion.tilt_deg * DEG,
        tilt_blend=sc.conversion.ramp_blend_s,
        t_knee=sc.conversion.knee_s if sc.conversion.knee_s is not None else -1.0,
        delta_knee=sc.conversion.knee_tilt_rad, delta_hold=sc.conversion.altitude_hold_until_deg * DEG,
        delta_speed=min(sc.conversion.altitude_hold_until_deg + LAW_BLEND_DEG, sc.conversion.tilt_deg) * DEG,
        t_cruise0=sc.cruise.start_s, U_target=sc.cruise.speed_m_s,
        a_max=sc.cruise.max_acceleration_m_s2, u_filter_omega=2.0, u_filter_zeta=1.0,
        rig=RIG_WHIRL if rig.mode == "whirl_tower" else RIG_FREE, coll_mode=coll_mode, theta_fixed=theta_fixed,
        coll_table=sched, tau=ctl.tau_s, K=ctl.gain, theta_min=ctl.collective_min_deg * DEG,
        theta_max=ctl.collective_max_deg * DEG, theta_ground=ctl.ground_collective_deg * DEG,
        K_p=Kp, K_v=Kv, K_u=ctl.speed_gain_per_s, T_min=-T_MIN_OVER_WEIGHT * M_total * g, T_max=T_max, T_band=0.05 * T_max,
        M_total=M_total, hold_omega=HOLD_OMEGA,
    )
    static_z = 0.0 if rig.mode == "whirl_tower" else -M_total * g / ac.landing_gear.stiffness_z_N_per_m
    info = ModelInfo(n_blades=nb, n_points=npts, n_q=nq, n_y=state_size(nb, npts),
                     coordinates=coordinate_names(nb), radii=np.asarray(radii), weights=np.asarray(weights),
                     static_z=static_z)
    return p, info


def _lift_slope(tab: AirfoilTable) -> float:
    """Lift-curve slope of the table at low Mach from +-2 deg (per rad), for the controller's J(mu)."""
    a = np.deg2rad([-2.0, 2.0])
    cl = np.interp(a, tab.alpha, tab.cl[0])
    return float((cl[1] - cl[0]) / (a[1] - a[0]))


def initial_state(p: Params, info: ModelInfo, sc: Scenario) -> np.ndarray:
    """At rest: gear at its static deflection, blades at the given flap/lag angles (default: on the droop
    stops under their weight), collective at the ground (or fixed) setting, inflow zero."""
    y = np.zeros(info.n_y)
    s = info.slices
    q = y[s["q"]]
    q[1] = info.static_z
    rig = sc.rig
    theta = p.theta_fixed if p.coll_mode != COLL_CONTROLLER else p.theta_ground
    if p.coll_mode == COLL_SCHEDULED:
        theta = float(p.coll_table[0, 1])
    for k in range(p.nb):
        q[4 + 3 * k] = rig.initial_flap_deg[k] * DEG
        q[5 + 3 * k] = theta
        q[6 + 3 * k] = rig.initial_lag_deg[k] * DEG
    if p.rotor_held:
        y[s["qdot"]][3] = p.omega_f
    return y


def flap_static_droop(p: Params, info: ModelInfo, y: np.ndarray, blade_weight_moment: float) -> None:
    """Put each blade on its droop stop: beta = beta_droop - (weight moment about the hinge)/k_stop."""
    for k in range(p.nb):
        if y[4 + 3 * k] == 0.0:
            y[4 + 3 * k] = p.beta_droop - blade_weight_moment / p.k_stop


def blade_weight_moment(ac: Aircraft) -> float:
    """Gravity moment of everything outboard of the flap hinge about it, blade horizontal (N m)."""
    return ac.air.gravity_m_s2 * ac.flap_first_moment_kg_m * math.cos(ac.rotor.droop_stop_deg * DEG)
