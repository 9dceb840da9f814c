"""The plant: the tilt-wing's equations of motion with an explicit input vector u (glue, compiled).

    plant_loads(m, w, y)            kinematics, rotor, airframe, structure, generalized forces, inflow rate
    plant_accelerations(m, w, y, u) the driven solve with u, qdot and qddot into w.ydot, the drive outputs

Together they are dx/dt = f(t, x, u) of the plant's states x = (q, qdot, aero, inflow) (layout.py), u the
accelerations of the driving constraints (rad/s^2). The plant outputs (thrust, wing and fuselage loads, the
Lagrange multipliers, ...) are written into w.diag at their OUT address; the controller reads them there.
Each stage below is one step of the evaluation; every stage is a short compiled function:

 1. kinematics: forward kinematics, Bdot qdot, Mhat (multibody/kernels.py; Nikravesh 1988 ch. 7-8 as used
    by AIAA 92-0487 section 2);
 2. rotor: air at the disk v_air = wind - v0 n (uniform inflow along the shaft n), blade-element loads at
    each blade's CM (aero/blade_element.py), thrust T = sum_k F_k . n, hub flow V_ax = v_hub . n and
    V_ip = |v_hub - V_ax n| (v_hub relative to the air);
 3. airframe: wing at its aerodynamic centre (aero/wing.py) with chord c = wing +z, normal n = wing -x, and
    the fuselage flat plate (aero/fuselage.py) at its CM;
 4. structure: lag dampers and springs, flap stops, landing gear (structure.py), as joint forces;
 5. generalized forces Lhat with gravity (multibody/kernels.py) and the inflow rate dv0/dt
    (inflow/pitt_peters.py);
 6. driven solve: Mhat qddot = Lhat + E_D lambda with qddot_D from u (layout.Addresses.drive).

Units: SI (m, s, kg, rad, N, N m).
"""

from __future__ import annotations

import math
from collections import namedtuple

from numba import njit

from .aero.blade_element import blade_element_loads
from .aero.fuselage import fuselage_drag
from .aero.wing import wing_loads
from .control.collective import advance_ratio, thrust_coefficient
from .inflow.pitt_peters import inflow_rate
from .layout import AERO_STATES_PER_POINT as NS, OUT, PITCH_LINK_OUT
from .multibody import kernels as mb
from .structure import flap_stop_moment, gear_forces, lag_damper_moment

# ---- parameter groups of the plant (built by model.py; SI) ----------------------------------------------
Air = namedtuple("Air", ["rho", "a_sound", "gravity", "wind", "vacuum"])
"""density (kg/m^3), speed of sound (m/s), gravity vector (3,) and wind (3,) (m/s^2, m/s, inertial);
vacuum: no aerodynamic loads at all (a rig)."""
Rotor = namedtuple("Rotor", ["radius", "solidity", "lift_slope", "sections", "airfoil", "section_options",
                             "apparent_mass"])
"""radius R (m), solidity, lift-curve slope (1/rad), aero.RotorSections, aero.Airfoil, aero.SectionOptions,
Pitt-Peters apparent-mass factor M11 (inflow)."""
Wing = namedtuple("Wing", ["ac", "area", "chord", "airfoil"])
"""aerodynamic centre from the pivot in the wing frame (3,) (m), area (m^2), chord (m), aero.Airfoil."""
Fuselage = namedtuple("Fuselage", ["f_x", "f_z"])
"""flat-plate areas along X and Z (m^2)."""
Structure = namedtuple("Structure", ["c_lag", "k_lag", "beta_droop", "beta_up", "k_stop", "c_stop"])
"""lag damper (N m s/rad) and spring (N m/rad); droop and up stop angles (rad), stiffness and damping."""
Gear = namedtuple("Gear", ["k_z", "c_z", "k_x", "c_x", "p_ref", "x0"])
"""gear stiffness and damping along Z and X (N/m, N s/m), brake fade length (m), brake anchor x (m)."""


@njit(cache=True, _nrt=False)
def kinematics(m, w, y):
    """Stage 1: positions, velocities, Bdot qdot and Mhat of every body; applied loads cleared."""
    a = m.addr
    nq = len(a.drive)
    q = y[a.q:a.q + nq]
    qd = y[a.qdot:a.qdot + nq]
    d = w.tree_data
    mb.forward_kinematics(m.tree, q, qd, d)
    mb.velocity_product_accelerations(m.tree, qd, d)
    mb.generalized_mass_matrix(m.tree, d)
    for i in range(nq):
        for c in range(3):
            w.f_app[i, c] = 0.0
            w.n_app[i, c] = 0.0
        w.q_joint[i] = 0.0


@njit(cache=True, _nrt=False)
def rotor_loads(m, w, y, xadot):
    """Stage 2: blade loads applied at the blade CMs; thrust, hub flow and rotor forces into w.diag."""
    a, d, g = m.addr, w.tree_data, w.diag
    nb, npts = len(a.blade), m.rotor.sections.weight.shape[0]
    n = d.u[a.hub]  # shaft axis
    v0 = y[a.inflow]
    for c in range(3):
        w.v_air[c] = m.air.wind[c] - v0 * n[c]
    thrust = rFx = rFz = 0.0
    if m.air.vacuum:
        for i in range(xadot.shape[0]):
            xadot[i] = 0.0
    else:
        for k in range(nb):
            b = a.blade[k]
            for c in range(3):
                w.blades.v[k, c] = d.v_c[b, c]
                w.blades.w[k, c] = d.omega[b, c]
                for e in range(3):
                    w.blades.R[k, c, e] = d.R[b, c, e]
        xa = y[a.aero:a.aero + NS * nb * npts].reshape((nb, npts, NS))
        blade_element_loads(w.blades, w.v_air, m.rotor.sections, m.rotor.airfoil, m.rotor.section_options,
                            m.air.rho, m.air.a_sound, xa, xadot.reshape((nb, npts, NS)), w.blade_loads)
        F = w.blade_loads.F
        for k in range(nb):
            b = a.blade[k]
            for c in range(3):
                w.f_app[b, c] += F[k, c]
                w.n_app[b, c] += w.blade_loads.M[k, c]
            thrust += F[k, 0] * n[0] + F[k, 1] * n[1] + F[k, 2] * n[2]
            rFx += F[k, 0]
            rFz += F[k, 2]
    vh0 = d.v_o[a.hub, 0] - m.air.wind[0]
    vh1 = d.v_o[a.hub, 1] - m.air.wind[1]
    vh2 = d.v_o[a.hub, 2] - m.air.wind[2]
    V_ax = vh0 * n[0] + vh1 * n[1] + vh2 * n[2]
    ip0, ip1, ip2 = vh0 - V_ax * n[0], vh1 - V_ax * n[1], vh2 - V_ax * n[2]
    V_ip = math.sqrt(ip0 * ip0 + ip1 * ip1 + ip2 * ip2)
    Omega = y[a.qdot + a.azimuth]
    g[OUT.thrust] = thrust
    g[OUT.CT] = thrust_coefficient(thrust, m.air.rho, m.rotor.radius, Omega)
    g[OUT.mu] = advance_ratio(V_ip, Omega, m.rotor.radius)
    g[OUT.v0] = v0
    g[OUT.V_ax] = V_ax
    g[OUT.V_ip] = V_ip
    g[OUT.rotor_Fx] = rFx
    g[OUT.rotor_Fz] = rFz
    g[OUT.rotor_H] = math.sqrt(max(0.0, rFx * rFx + rFz * rFz - thrust * thrust))


@njit(cache=True, _nrt=False)
def wing_stage(m, w):
    """Stage 3a: wing loads at the aerodynamic centre, applied to the wing body; lift, drag, alpha into diag."""
    a, d, g = m.addr, w.tree_data, w.diag
    i = a.wing
    Rw, ac = d.R[i], m.wing.ac
    W, c_hat, n_hat, Fw, Mw, r = w.tmp[0], w.tmp[1], w.tmp[2], w.tmp[3], w.tmp[4], w.tmp[5]
    for c in range(3):  # r: from the wing CM to the aerodynamic centre
        r[c] = d.o[i, c] + Rw[c, 0] * ac[0] + Rw[c, 1] * ac[1] + Rw[c, 2] * ac[2] - d.c[i, c]
    om = d.omega[i]
    W[0] = m.air.wind[0] - (d.v_c[i, 0] + om[1] * r[2] - om[2] * r[1])
    W[1] = m.air.wind[1] - (d.v_c[i, 1] + om[2] * r[0] - om[0] * r[2])
    W[2] = m.air.wind[2] - (d.v_c[i, 2] + om[0] * r[1] - om[1] * r[0])
    # chord toward the leading edge = wing +z (up in hover); normal = wing -x (lift up in cruise)
    for c in range(3):
        c_hat[c] = Rw[c, 2]
        n_hat[c] = -Rw[c, 0]
    alpha, _, _, _ = wing_loads(c_hat, n_hat, W, m.air.rho, m.wing.area, m.wing.chord, m.wing.airfoil, Fw, Mw)
    for c in range(3):
        w.f_app[i, c] += Fw[c]
    w.n_app[i, 0] += Mw[0] + r[1] * Fw[2] - r[2] * Fw[1]
    w.n_app[i, 1] += Mw[1] + r[2] * Fw[0] - r[0] * Fw[2]
    w.n_app[i, 2] += Mw[2] + r[0] * Fw[1] - r[1] * Fw[0]
    V = math.sqrt(W[0] * W[0] + W[1] * W[1] + W[2] * W[2])
    lift = drag = 0.0
    if V > 1e-9:
        drag = (Fw[0] * W[0] + Fw[1] * W[1] + Fw[2] * W[2]) / V  # drag acts along W (air-relative flow)
        l0, l1, l2 = Fw[0] - drag * W[0] / V, Fw[1] - drag * W[1] / V, Fw[2] - drag * W[2] / V
        lift = math.sqrt(l0 * l0 + l1 * l1 + l2 * l2)
        if l2 < 0.0:  # the sign of its vertical part
            lift = -lift
    g[OUT.wing_lift] = lift
    g[OUT.wing_drag] = drag
    g[OUT.wing_alpha] = alpha
    g[OUT.wing_V] = V
    g[OUT.wing_Fx] = Fw[0]
    g[OUT.wing_Fz] = Fw[2]


@njit(cache=True, _nrt=False)
def fuselage_stage(m, w):
    """Stage 3b: flat-plate fuselage drag at the fuselage CM."""
    a, d = m.addr, w.tree_data
    i = a.fuselage
    W, Ff = w.tmp[0], w.tmp[1]
    for c in range(3):
        W[c] = m.air.wind[c] - d.v_c[i, c]
    fuselage_drag(W, m.air.rho, m.fuselage.f_x, m.fuselage.f_z, Ff)
    for c in range(3):
        w.f_app[i, c] += Ff[c]
    w.diag[OUT.fus_Fx] = Ff[0]
    w.diag[OUT.fus_Fz] = Ff[2]


@njit(cache=True, _nrt=False)
def structure_stage(m, w, y):
    """Stage 4: lag dampers and springs, flap stops, landing gear, as generalized joint forces."""
    a, s, gr = m.addr, m.structure, m.gear
    q, qd = y[a.q:], y[a.qdot:]
    for k in range(len(a.lag)):
        iz, ib = a.lag[k], a.flap[k]
        w.q_joint[iz] += lag_damper_moment(q[iz], qd[iz], s.c_lag, s.k_lag)
        w.q_joint[ib] += flap_stop_moment(q[ib], qd[ib], s.beta_droop, s.beta_up, s.k_stop, s.c_stop)
    Fx, Fz = gear_forces(q[a.x], q[a.z], qd[a.x], qd[a.z], gr.x0, gr.k_z, gr.c_z, gr.k_x, gr.c_x, gr.p_ref)
    w.q_joint[a.x] += Fx
    w.q_joint[a.z] += Fz
    w.diag[OUT.gear_Fx] = Fx
    w.diag[OUT.gear_Fz] = Fz


@njit(cache=True, _nrt=False)
def plant_loads(m, w, y):
    """Stages 1-5: everything of dx/dt that does not depend on u; outputs into w.diag."""
    a = m.addr
    na = a.inflow - a.aero
    xadot = w.ydot[a.aero:a.aero + na]
    kinematics(m, w, y)
    rotor_loads(m, w, y, xadot)
    g = w.diag
    if m.air.vacuum:
        for o in (OUT.wing_lift, OUT.wing_drag, OUT.wing_alpha, OUT.wing_V, OUT.wing_Fx, OUT.wing_Fz,
                  OUT.fus_Fx, OUT.fus_Fz):
            g[o] = 0.0
    else:
        wing_stage(m, w)
        fuselage_stage(m, w)
    structure_stage(m, w, y)
    mb.generalized_forces(m.tree, w.tree_data, w.f_app, w.n_app, m.air.gravity, w.q_joint)
    if m.air.vacuum:
        w.ydot[a.inflow] = 0.0
    else:
        w.ydot[a.inflow] = inflow_rate(y[a.inflow], g[OUT.thrust], g[OUT.V_ax], g[OUT.V_ip], m.air.rho,
                                       m.rotor.radius, m.rotor.apparent_mass)


@njit(cache=True, _nrt=False)
def plant_accelerations(m, w, y, u):
    """Stage 6: qddot and the multipliers from the driven solve with inputs u; qdot, qddot into w.ydot."""
    a = m.addr
    nq = len(a.drive)
    for i in range(nq):
        j = a.drive[i]
        w.gamma[i] = u[j] if j >= 0 else 0.0  # free: ignored; clamped: held at rest
    mb.driven_solve(w.tree_data, a.driven, w.gamma, w.qddot, w.lam)
    for i in range(nq):
        w.ydot[a.q + i] = y[a.qdot + i]
        w.ydot[a.qdot + i] = w.qddot[i]
    g = w.diag
    g[OUT.tilt_torque] = w.lam[a.tilt]
    g[OUT.shaft_torque] = w.lam[a.azimuth]
    g[OUT.rotor_power] = w.lam[a.azimuth] * y[a.qdot + a.azimuth]
    for k in range(len(a.pitch)):
        g[PITCH_LINK_OUT + k] = w.lam[a.pitch[k]]


@njit(cache=True, _nrt=False)
def plant_derivatives(m, w, y, u):
    """dx/dt = f(x, u) of the plant into w.ydot (the controller's block of w.ydot is left untouched)."""
    plant_loads(m, w, y)
    plant_accelerations(m, w, y, u)


__all__ = ["Air", "Rotor", "Wing", "Fuselage", "Structure", "Gear", "kinematics", "rotor_loads", "wing_stage",
           "fuselage_stage", "structure_stage", "plant_loads", "plant_accelerations", "plant_derivatives"]
