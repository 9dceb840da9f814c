"""The assembled tilt-wing model's right-hand side: the one compiled place that wires the physics modules.

State vector (docs/model.md, "State layout"), with K = 4 + 3 n_b joint coordinates, n_b blades, n_p points:

    y = [ q (K) | qdot (K) | x_aero (n_b n_p 4) | v0 (1) | U_c, U_c_dot (2) ]

One evaluation, in order:
 1. schedules: wing tilt delta(t), rotor azimuth psi(t) (driven), desired altitude y_c(t);
 2. multibody kinematics, Bdot qdot, Mhat (multibody/kernels.py);
 3. air velocity at the rotor v_air = wind - v0 n (uniform Pitt-Peters inflow along the shaft n);
    blade loads (aero/blade_element.py) -> a force and couple at each blade's centre of mass;
    rotor thrust T = sum_k F_k . n;
 4. wing (table look-up at its aerodynamic centre) and fuselage (flat plate) loads;
 5. structural forces (structure.py): lag dampers, flap stops, landing gear; gravity;
 6. Lhat; Pitt-Peters rate dv0/dt (inflow/pitt_peters.py);
 7. control: commanded thrust T* (control/guidance.py), collective acceleration (control/collective.py);
    speed-command filter (control/command_filter.py);
 8. driven solve: qddot and the multipliers lambda (tilt torque, shaft torque, pitch-link moments).

The diagnostics of the evaluation are written into ``w.diag`` (layout DIAG_NAMES) for the recorder.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from .aero.blade_element import blade_element_loads
from .aero.fuselage import fuselage_drag
from .aero.wing import wing_loads
from .control.collective import advance_ratio, collective_accel, thrust_coefficient
from .control.command_filter import speed_command_rate
from .control.guidance import thrust_command
from .control.schedules import altitude_command_double_s, ramp_two_rate, spin_up_azimuth
from .inflow.pitt_peters import inflow_rate
from .multibody import kernels as mb
from .structure import flap_stop_moment, gear_forces, lag_damper_moment

# rig and collective modes (model.py maps the configuration strings to these)
RIG_FREE, RIG_WHIRL = 0, 1
SLAVE_RATE = 20.0  # 1/s: how fast the speed command follows the flight speed before the speed law
COLL_CONTROLLER, COLL_FIXED, COLL_SCHEDULED = 0, 1, 2

# Frozen parameters of the assembled model (MuJoCo's mjModel): built once by model.py.
Params = namedtuple(
    "Params",
    [
        "tree", "nb", "npts", "nq",
        # air
        "rho", "a_sound", "gravity", "wind", "vacuum",
        # rotor aerodynamics
        "radius", "chord", "pt_r", "pt_twist", "pt_weight", "bl_table", "tab_alpha", "tab_mach", "tab_cl",
        "tab_cd", "tab_cm", "tc_factor", "fade_speed", "blend_lo", "blend_hi", "sigma", "a_lift", "M11",
        # wing and fuselage
        "wing_ac", "wing_area", "wing_chord", "wtab_alpha", "wtab_mach", "wtab_cl", "wtab_cd", "wtab_cm",
        "fus_fx", "fus_fz",
        # structure
        "c_lag", "k_lag", "beta_droop", "beta_up", "k_stop", "c_stop", "gear_kz", "gear_cz", "gear_kx",
        "gear_cx", "gear_pref", "x0",
        # schedules
        "t_spin0", "t_spin1", "omega_f", "rotor_held", "t_climb0", "t_climb1", "h_climb", "climb_r", "climb_rm", "t_conv0", "t_conv1",
        "delta_f", "tilt_blend", "t_knee", "delta_knee", "delta_hold", "delta_speed", "t_cruise0", "U_target", "a_max", "u_filter_omega",
        "u_filter_zeta",
        # controller
        "rig", "coll_mode", "theta_fixed", "coll_table", "tau", "K", "theta_min", "theta_max", "theta_ground",
        "K_p", "K_v", "K_u", "T_min", "T_max", "T_band", "M_total", "hold_omega",
    ],
)

# Mutable work block (MuJoCo's mjData).
Work = namedtuple(
    "Work",
    ["tree_data", "f_app", "n_app", "q_joint", "driven", "gamma", "qddot", "lam", "F_bl", "M_bl", "sec",
     "R_bl", "p_bl", "v_bl", "w_bl", "v_air", "ydot", "diag", "tmp",
     "k1", "k2", "k3", "k4", "ytmp"],
)

DIAG_NAMES = [
    "thrust", "thrust_cmd", "thrust_raw", "CT", "CT_cmd", "v0", "mu", "V_ax", "V_ip",
    "wing_lift", "wing_drag", "wing_alpha", "wing_Fx", "wing_Fz", "fus_Fx", "fus_Fz", "gear_Fx", "gear_Fz",
    "tilt_torque", "shaft_torque", "rotor_power", "speed_weight", "coll_limit", "theta0_ddot", "yc", "yc_dot",
    "rotor_Fx", "rotor_Fz", "rotor_H", "delta_sched", "psi_sched", "omega_sched", "phase", "wing_V",
]
D = {name: i for i, name in enumerate(DIAG_NAMES)}
N_DIAG = len(DIAG_NAMES)
# per-blade diagnostics follow the scalars: pitch-link moment of each blade
DIAG_PITCH_LINK = N_DIAG


def state_size(nb: int, npts: int) -> int:
    nq = 4 + 3 * nb
    return 2 * nq + 4 * nb * npts + 1 + 2


def make_work(p: Params) -> Work:
    nb, npts, nq = p.nb, p.npts, p.nq
    ny = state_size(nb, npts)
    return Work(
        tree_data=mb.make_data(nq), f_app=np.zeros((nq, 3)), n_app=np.zeros((nq, 3)), q_joint=np.zeros(nq),
        driven=np.zeros(nq, np.int64), gamma=np.zeros(nq), qddot=np.zeros(nq), lam=np.zeros(nq),
        F_bl=np.zeros((nb, 3)), M_bl=np.zeros((nb, 3)), sec=np.zeros((nb, npts, 8)),
        R_bl=np.zeros((nb, 3, 3)), p_bl=np.zeros((nb, 3)), v_bl=np.zeros((nb, 3)), w_bl=np.zeros((nb, 3)),
        v_air=np.zeros(3), ydot=np.zeros(ny), diag=np.zeros(N_DIAG + nb), tmp=np.zeros((6, 3)),
        k1=np.zeros(ny), k2=np.zeros(ny), k3=np.zeros(ny), k4=np.zeros(ny), ytmp=np.zeros(ny),
    )


@njit(cache=True)
def tilt_schedule(p, t):
    """delta(t) (rad): from 0 to delta_f over [t_conv0, t_conv1], at two constant rates joined smoothly at the
    knee (t_knee, delta_knee); t_knee <= t_conv0 means a single constant rate with smooth ends."""
    return ramp_two_rate(t, p.t_conv0, p.t_knee, p.t_conv1, 0.0, p.delta_knee, p.delta_f, p.tilt_blend)


@njit(cache=True)
def azimuth_schedule(p, t):
    if p.rotor_held:
        return p.omega_f * t, p.omega_f, 0.0
    return spin_up_azimuth(t, p.t_spin0, p.t_spin1, p.omega_f, 0.0)


@njit(cache=True)
def collective_reference(p, t):
    """Scheduled collective (rad), piecewise linear in the table (rig option)."""
    tab = p.coll_table
    n = tab.shape[0]
    if t <= tab[0, 0]:
        return tab[0, 1]
    for i in range(1, n):
        if t <= tab[i, 0]:
            s = (t - tab[i - 1, 0]) / (tab[i, 0] - tab[i - 1, 0])
            return tab[i - 1, 1] + s * (tab[i, 1] - tab[i - 1, 1])
    return tab[n - 1, 1]


@njit(cache=True)
def flight_phase(p, t):
    """0 ground/spin-up, 1 climb, 2 hover, 3 conversion, 4 cruise."""
    if t < p.t_climb0:
        return 0
    if t < p.t_climb1:
        return 1
    if t < p.t_conv0:
        return 2
    if t < p.t_cruise0:
        return 3
    return 4


@njit(cache=True)
def rhs(p, w, t, y):
    """dy/dt of the assembled model into w.ydot; diagnostics into w.diag."""
    nq, nb, npts = p.nq, p.nb, p.npts
    d = w.tree_data
    q = y[:nq]
    qd = y[nq:2 * nq]
    na = nb * npts * 4
    xa = y[2 * nq:2 * nq + na].reshape((nb, npts, 4))
    v0 = y[2 * nq + na]
    U_c = y[2 * nq + na + 1]
    U_c_dot = y[2 * nq + na + 2]
    xadot = w.ydot[2 * nq:2 * nq + na].reshape((nb, npts, 4))

    # 1. schedules
    if p.rig == RIG_WHIRL:
        delta_s, delta_s_d, delta_s_dd = 0.0, 0.0, 0.0
    else:
        delta_s, delta_s_d, delta_s_dd = tilt_schedule(p, t)
    psi_s, omega_s, omega_s_d = azimuth_schedule(p, t)
    yc, yc_d, yc_dd = altitude_command_double_s(t, p.t_climb0, p.t_climb1, p.h_climb, p.climb_r, p.climb_rm)

    # 2. kinematics
    mb.forward_kinematics(p.tree, q, qd, d)
    mb.velocity_product_accelerations(p.tree, qd, d)
    mb.generalized_mass_matrix(p.tree, d)
    for i in range(nq):
        for a in range(3):
            w.f_app[i, a] = 0.0
            w.n_app[i, a] = 0.0
        w.q_joint[i] = 0.0

    # 3. rotor: air velocity at the disk, blade loads, thrust
    n0, n1, n2 = d.u[3, 0], d.u[3, 1], d.u[3, 2]
    for a in range(3):
        w.v_air[a] = p.wind[a] - v0 * d.u[3, a]
    for k in range(nb):
        b = 6 + 3 * k
        for a in range(3):
            w.p_bl[k, a] = d.c[b, a]
            w.v_bl[k, a] = d.v_c[b, a]
            w.w_bl[k, a] = d.omega[b, a]
            for c in range(3):
                w.R_bl[k, a, c] = d.R[b, a, c]
    thrust = 0.0
    rFx = 0.0
    rFz = 0.0
    if p.vacuum:
        for k in range(nb):
            for j in range(npts):
                for s in range(4):
                    xadot[k, j, s] = 0.0
    else:
        blade_element_loads(w.R_bl, w.p_bl, w.v_bl, w.w_bl, w.v_air, p.pt_r, p.pt_twist, p.pt_weight, p.chord,
                            p.rho, p.a_sound, p.bl_table, p.tab_alpha, p.tab_mach, p.tab_cl, p.tab_cd, p.tab_cm,
                            p.tc_factor, p.fade_speed, p.blend_lo, p.blend_hi, xa, xadot, w.F_bl, w.M_bl, w.sec)
        for k in range(nb):
            b = 6 + 3 * k
            for a in range(3):
                w.f_app[b, a] += w.F_bl[k, a]
                w.n_app[b, a] += w.M_bl[k, a]
            thrust += w.F_bl[k, 0] * n0 + w.F_bl[k, 1] * n1 + w.F_bl[k, 2] * n2
            rFx += w.F_bl[k, 0]
            rFz += w.F_bl[k, 2]
    # hub velocity relative to the air, split along and across the shaft
    vh0 = d.v_o[3, 0] - p.wind[0]
    vh1 = d.v_o[3, 1] - p.wind[1]
    vh2 = d.v_o[3, 2] - p.wind[2]
    V_ax = vh0 * n0 + vh1 * n1 + vh2 * n2
    ip0, ip1, ip2 = vh0 - V_ax * n0, vh1 - V_ax * n1, vh2 - V_ax * n2
    V_ip = math.sqrt(ip0 * ip0 + ip1 * ip1 + ip2 * ip2)

    # 4. wing at its aerodynamic centre, fuselage at its centre of mass
    wl = wd = walpha = Vw = 0.0
    wFx = wFz = fFx = fFz = 0.0
    if not p.vacuum:
        Rw = d.R[2]
        ac0 = d.o[2, 0] + Rw[0, 0] * p.wing_ac[0] + Rw[0, 1] * p.wing_ac[1] + Rw[0, 2] * p.wing_ac[2]
        ac1 = d.o[2, 1] + Rw[1, 0] * p.wing_ac[0] + Rw[1, 1] * p.wing_ac[1] + Rw[1, 2] * p.wing_ac[2]
        ac2 = d.o[2, 2] + Rw[2, 0] * p.wing_ac[0] + Rw[2, 1] * p.wing_ac[1] + Rw[2, 2] * p.wing_ac[2]
        om = d.omega[2]
        r0, r1, r2 = ac0 - d.c[2, 0], ac1 - d.c[2, 1], ac2 - d.c[2, 2]
        va0 = d.v_c[2, 0] + om[1] * r2 - om[2] * r1
        va1 = d.v_c[2, 1] + om[2] * r0 - om[0] * r2
        va2 = d.v_c[2, 2] + om[0] * r1 - om[1] * r0
        W, c_hat, n_hat, Fw, Mw = w.tmp[0], w.tmp[1], w.tmp[2], w.tmp[3], w.tmp[4]
        W[0], W[1], W[2] = p.wind[0] - va0, p.wind[1] - va1, p.wind[2] - va2
        # chord toward the leading edge = wing +z (up in hover); normal = wing -x (lift up in cruise)
        for a in range(3):
            c_hat[a] = Rw[a, 2]
            n_hat[a] = -Rw[a, 0]
        walpha, _, wcl, wcd = wing_loads(c_hat, n_hat, W, p.rho, p.wing_area, p.wing_chord, p.wtab_alpha,
                                         p.wtab_mach, p.wtab_cl, p.wtab_cd, p.wtab_cm, Fw, Mw)
        for a in range(3):
            w.f_app[2, a] += Fw[a]
        w.n_app[2, 0] += Mw[0] + r1 * Fw[2] - r2 * Fw[1]
        w.n_app[2, 1] += Mw[1] + r2 * Fw[0] - r0 * Fw[2]
        w.n_app[2, 2] += Mw[2] + r0 * Fw[1] - r1 * Fw[0]
        wFx, wFz = Fw[0], Fw[2]
        Vw = math.sqrt(W[0] * W[0] + W[1] * W[1] + W[2] * W[2])
        if Vw > 1e-9:
            wd = (Fw[0] * W[0] + Fw[1] * W[1] + Fw[2] * W[2]) / Vw  # drag acts along W (air-relative flow)
            l0, l1, l2 = Fw[0] - wd * W[0] / Vw, Fw[1] - wd * W[1] / Vw, Fw[2] - wd * W[2] / Vw
            wl = math.sqrt(l0 * l0 + l1 * l1 + l2 * l2)
            if l2 < 0.0:
                wl = -wl
        Ff = w.tmp[5]
        W[0], W[1], W[2] = p.wind[0] - d.v_c[1, 0], p.wind[1] - d.v_c[1, 1], p.wind[2] - d.v_c[1, 2]
        fuselage_drag(W, p.rho, p.fus_fx, p.fus_fz, Ff)
        for a in range(3):
            w.f_app[1, a] += Ff[a]
        fFx, fFz = Ff[0], Ff[2]

    # 5. structure
    for k in range(nb):
        ib, iz = 4 + 3 * k, 6 + 3 * k
        w.q_joint[iz] += lag_damper_moment(q[iz], qd[iz], p.c_lag, p.k_lag)
        w.q_joint[ib] += flap_stop_moment(q[ib], qd[ib], p.beta_droop, p.beta_up, p.k_stop, p.c_stop)
    gFx, gFz = gear_forces(q[0], q[1], qd[0], qd[1], p.x0, p.gear_kz, p.gear_cz, p.gear_kx, p.gear_cx,
                           p.gear_pref)
    w.q_joint[0] += gFx
    w.q_joint[1] += gFz

    # 6. generalized forces and inflow
    mb.generalized_forces(p.tree, d, w.f_app, w.n_app, p.gravity, w.q_joint)
    if p.vacuum:
        v0dot = 0.0
    else:
        v0dot = inflow_rate(v0, thrust, V_ax, V_ip, p.rho, p.radius, p.M11)

    # 7. control
    phase = flight_phase(p, t)
    Omega = qd[3]
    CT = thrust_coefficient(thrust, p.rho, p.radius, Omega)
    mu = advance_ratio(V_ip, Omega, p.radius)
    u = qd[0]
    delta = q[2]
    if phase >= 2:
        yc_d = 0.0
        yc_dd = 0.0
    T_cmd, T_raw, wspd = thrust_command(p.M_total, -p.gravity[2], delta, yc, yc_d, yc_dd, q[1], qd[1], p.K_p,
                                        p.K_v, U_c, U_c_dot, u, p.K_u, wFx + fFx, wFz + fFz, p.delta_hold,
                                        p.delta_speed, p.T_min, p.T_max, p.T_band)
    CT_cmd = thrust_coefficient(T_cmd, p.rho, p.radius, Omega)
    theta0 = q[5]
    theta0_d = qd[5]
    flag = 0
    if p.coll_mode == COLL_CONTROLLER and phase >= 1:
        th_dd, flag = collective_accel(theta0, theta0_d, CT, CT_cmd, mu, Omega, p.sigma, p.a_lift, p.K, p.tau,
                                       p.theta_min, p.theta_max)
    else:
        if p.coll_mode == COLL_SCHEDULED:
            ref = collective_reference(p, t)
        elif p.coll_mode == COLL_FIXED:
            ref = p.theta_fixed
        else:
            ref = p.theta_ground
        # hold/track the reference with a stiff critically damped second-order law (exact when on it)
        wn = p.hold_omega
        th_dd = wn * wn * (ref - theta0) - 2.0 * wn * theta0_d

    # 8. driven solve
    for i in range(nq):
        w.driven[i] = 0
        w.gamma[i] = 0.0
    w.driven[2] = 1
    w.gamma[2] = delta_s_dd
    w.driven[3] = 1
    w.gamma[3] = omega_s_d
    for k in range(nb):
        w.driven[5 + 3 * k] = 1
        w.gamma[5 + 3 * k] = th_dd
    if p.rig == RIG_WHIRL:  # fuselage and wing clamped
        w.driven[0] = 1
        w.driven[1] = 1
        w.gamma[2] = 0.0
    mb.driven_solve(d, w.driven, w.gamma, w.qddot, w.lam)

    # speed command: slaved to the flight speed and acceleration until the speed law takes over at
    # delta_hold (so it starts there without a jump), then the rate-limited filter to the cruise target
    if delta >= p.delta_hold:
        dU_c, dU_c_dot = speed_command_rate(U_c, U_c_dot, p.U_target, p.u_filter_omega, p.u_filter_zeta,
                                            p.a_max)
    else:
        acc = min(max(w.qddot[0], -p.a_max), p.a_max)
        dU_c = w.qddot[0] + SLAVE_RATE * (u - U_c)
        dU_c_dot = SLAVE_RATE * (acc - U_c_dot)

    for i in range(nq):
        w.ydot[i] = qd[i]
        w.ydot[nq + i] = w.qddot[i]
    w.ydot[2 * nq + na] = v0dot
    w.ydot[2 * nq + na + 1] = dU_c
    w.ydot[2 * nq + na + 2] = dU_c_dot

    g = w.diag
    g[0] = thrust
    g[1] = T_cmd
    g[2] = T_raw
    g[3] = CT
    g[4] = CT_cmd
    g[5] = v0
    g[6] = mu
    g[7] = V_ax
    g[8] = V_ip
    g[9] = wl
    g[10] = wd
    g[11] = walpha
    g[12] = wFx
    g[13] = wFz
    g[14] = fFx
    g[15] = fFz
    g[16] = gFx
    g[17] = gFz
    g[18] = w.lam[2]
    g[19] = w.lam[3]
    g[20] = w.lam[3] * Omega
    g[21] = wspd
    g[22] = flag
    g[23] = th_dd
    g[24] = yc
    g[25] = yc_d
    g[26] = rFx
    g[27] = rFz
    g[28] = math.sqrt(max(0.0, rFx * rFx + rFz * rFz - thrust * thrust))
    g[29] = delta_s
    g[30] = psi_s
    g[31] = omega_s
    g[32] = phase
    g[33] = Vw
    for k in range(nb):
        g[N_DIAG + k] = w.lam[5 + 3 * k]
