"""The plant: the tilt-wing's equations of motion with an explicit input vector u (glue, compiled).

    plant_loads(m, w, y)            kinematics, rotor, airframe, structure, generalized forces, inflow rate
    plant_accelerations(m, w, y, u) the driven solve with u, qdot and qddot into w.ydot, the drive outputs

Together they are dx/dt = f(t, x, u) of the plant's states x = (q, qdot, aero, inflow, wing_aero) (layout.py), u the
accelerations of the driving constraints (rad/s^2). The plant outputs (thrust, wing and fuselage loads, the
Lagrange multipliers, ...) are written into w.diag at their OUT address; the controller reads them there.
Each stage below is one step of the evaluation; every stage is a short compiled function:

 1. kinematics: forward kinematics, Bdot qdot, Mhat (multibody/kernels.py; Nikravesh 1988 ch. 7-8 as used
    by AIAA 92-0487 section 2);
 2. rotor: air along each blade wind - v(r, psi_k) n, v = v0 (uniform inflow along the shaft n) or
    v0 + (r/R)(v1c cos psi_k + v1s sin psi_k) (three-state inflow, psi_k from the blade's radial axis on the
    disk axes e_0 = wing -x, e_90 = n x e_0), blade-element loads at each blade's CM (aero/blade_element.py),
    thrust T = sum_k F_k . n, the hub moments M_c, L_s of the thrust distribution, hub flow V_ax = v_hub . n,
    V_ip = |v_hub - V_ax n| (v_hub relative to the air) and the azimuth of its downstream direction;
 3. airframe (3c with fuselage pitch: the horizontal tail and the tail rotor, aero/tail.py, tail_stage):
    wing at its aerodynamic centre (aero/wing.py) with chord c = wing +z, normal n = wing -x, in two
    parts when the slipstream is on: the immersed fraction f of the span (aero/slipstream.py) in the flight's
    wind plus the slipstream velocity -v_s n, the rest in the flight's wind; each part the static table, or with
    wing.dynamic_stall an unsteady section (aero/wing.py wing_section_loads) with its states in the wing_aero
    block and the nose-up pitch rate -d(delta)/dt; the fuselage flat plate (aero/fuselage.py) at its CM;
 4. structure: lag dampers and springs, flap stops, landing gear (structure.py), as joint forces;
 5. generalized forces Lhat with gravity (multibody/kernels.py) and the inflow rates (inflow/pitt_peters.py,
    uniform; inflow/three_state.py, forced by T, M_c, L_s);
 6. driven solve: Mhat qddot = Lhat + E_D lambda with qddot_D from u (layout.Addresses.drive); the pitch of
    blade k follows the collective acceleration plus the cyclic tracking law (cyclic_pitch_drive).

Units: SI (m, s, kg, rad, N, N m).
"""

from __future__ import annotations

import math
from collections import namedtuple

from numba import njit

from ._jit import inner
from .aero.blade_element import BladeAir, BladeKinematics, BladeLoads, blade_element_loads
from .aero.fuselage import fuselage_drag
from .aero.slipstream import immersed_fraction, slipstream_velocity
from .aero.section import N_SECTION_STATES
from .aero.tail import downwash_velocity, elevator_rate, tail_rotor_thrust_rate, tail_surface_force
from .aero.wing import wing_loads, wing_section_loads
from .control.collective import advance_ratio, thrust_coefficient
from .inflow.pitt_peters import inflow_rate
from .inflow.three_state import three_state_rate
from .layout import AERO_STATES_PER_POINT as NS, IN, N_ROTOR_OUT, OUT, PITCH_LINK_OUT, ROUT
from .multibody import kernels as mb
from .structure import (
    N_GEAR_CONTACTS, N_STOP_CONTACTS, brake_anchor_rate, flap_stop_moment, gear_contacts, gear_forces,
    lag_damper_moment, stop_contacts,
)

NO_FLOW_M_S = 1e-6  # m/s: below this in-plane flow the wake skew and its direction are zero (round-off only)

# ---- parameter groups of the plant (built by model.py; SI) ----------------------------------------------
Air = namedtuple("Air", ["rho", "a_sound", "gravity", "wind", "vacuum"])
"""density (kg/m^3), speed of sound (m/s), gravity vector (3,) and wind (3,) (m/s^2, m/s, inertial);
vacuum: no aerodynamic loads at all (a rig)."""
Rotor = namedtuple("Rotor", ["radius", "solidity", "lift_slope", "sections", "airfoil", "section_options",
                             "apparent_mass", "cm_radius", "cyclic_omega", "spin", "differential",
                             "sections_cw"])
"""radius R (m), solidity, lift-curve slope (1/rad), aero.RotorSections, aero.Airfoil, aero.SectionOptions,
Pitt-Peters apparent-mass factor M11 (inflow), blade CM radius (m), natural frequency of the cyclic pitch
tracking law (rad/s; 0: no cyclic, every blade follows the collective alone, the paper's pitch drive); per rotor
(n_r,): spin s_r (+1 counter-clockwise seen from +n, -1 clockwise) and the gain of the differential collective;
the sections of a clockwise rotor's blades (its blade frame has e1 = -r: the radial positions negated). Every
rotor has the same blade design."""
Wing = namedtuple("Wing", ["ac", "area", "chord", "airfoil", "slipstream", "span", "rotor_station",
                           "slip_distance", "slip_lever", "dynamic_stall", "section_options"])
"""aerodynamic centre from the pivot in the wing frame (3,) (m), area (m^2), chord (m), aero.Airfoil; the
slipstream on the wing (bool), span (m), spanwise station of each rotor (n_r,) (m), distance along the shaft
from the disk to the aerodynamic centre (m), spanwise offset (n_r,) of each rotor's hub from the aerodynamic
centre (wing y, m): where its immersed part's force acts; dynamic_stall (bool: each part an unsteady section
with its states in the wing_aero block, aero/wing.py ``wing_section_loads``; false: the static table, the
paper's) and its aero.SectionOptions."""
Fuselage = namedtuple("Fuselage", ["f_x", "f_z"])
"""flat-plate areas along X and Z (m^2)."""
Structure = namedtuple("Structure", ["c_lag", "k_lag", "beta_droop", "beta_up", "k_stop", "c_stop"])
"""lag damper (N m s/rad) and spring (N m/rad); droop and up stop angles (rad), stiffness and damping."""
Gear = namedtuple("Gear", ["k_z", "c_z", "k_x", "c_x", "p_ref", "tau_anchor", "pitch_arm"])
"""gear stiffness and damping along Z and X (N/m, N s/m), brake fade length (m), time constant of the brake
anchor's catch-up while partly loaded (s; the anchor itself is the state block ``gear``, structure.py); with
fuselage pitch, the distance of its two contacts ahead of and behind the CM (m)."""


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


@inner
def disk_axes(m, w, r):
    """Rotor r's shaft n = s_r u_hub (u_hub its hub's joint axis, s_r its spin) and its disk's non-rotating
    azimuth axes into w.disk[r] rows 0-2: e_0 (psi = 0: the wing's -x, aft in helicopter mode) and
    e_90 = n x e_0 (psi = 90 deg, the advancing side of a counter-clockwise rotor in forward flight). The same
    geometric axes serve a clockwise rotor: the inflow and the hub moments are those of a non-rotating disk."""
    d, e = w.tree_data, w.disk[r]
    s = m.rotor.spin[r]
    u, Rw = d.u[m.addr.hubs[r]], d.R[m.addr.wing]
    for c in range(3):
        e[0, c] = s * u[c]
        e[1, c] = -Rw[c, 0]
    n = e[0]
    e[2, 0] = n[1] * e[1, 2] - n[2] * e[1, 1]
    e[2, 1] = n[2] * e[1, 0] - n[0] * e[1, 2]
    e[2, 2] = n[0] * e[1, 1] - n[1] * e[1, 0]


@inner
def blade_air(m, w, y, r):
    """The air along rotor r's blades into w.air: wind - v(r, psi_k) n with v = v0 + (r/R)(v1c cos psi_k + v1s
    sin psi_k) (inflow/three_state.py); the uniform model has v1c = v1s = 0 and dv = 0. A clockwise rotor's
    blade frame has e1 = -r, so its radial axis and its outboard gradient carry the spin s_r."""
    a, d, e = m.addr, w.tree_data, w.disk[r]
    s = m.rotor.spin[r]
    i0 = a.inflow + r * a.n_inflow
    v0 = y[i0]
    v1c = y[i0 + 1] if a.n_inflow == 3 else 0.0
    v1s = y[i0 + 2] if a.n_inflow == 3 else 0.0
    for k in range(a.rotor_blade[r], a.rotor_blade[r + 1]):
        slope = 0.0
        if a.n_inflow == 3:  # the blade's azimuth from its radial axis projected on the disk
            R = d.R[a.blade[k]]
            cx = s * (R[0, 0] * e[1, 0] + R[1, 0] * e[1, 1] + R[2, 0] * e[1, 2])
            sx = s * (R[0, 0] * e[2, 0] + R[1, 0] * e[2, 1] + R[2, 0] * e[2, 2])
            h = math.sqrt(cx * cx + sx * sx)
            if h > 0.0:
                slope = (v1c * cx + v1s * sx) / (h * m.rotor.radius)
        vk = v0 + slope * m.rotor.cm_radius
        ds = s * slope
        for c in range(3):
            w.air.v[k, c] = m.air.wind[c] - vk * e[0, c]
            w.air.dv[k, c] = -ds * e[0, c]


@inner
def hub_flow(m, w, r):
    """(V_ax, V_ip, cos psi_w, sin psi_w) of rotor r: its hub velocity relative to the air along n and in the
    disk plane (m/s), and the azimuth psi_w of the in-plane flow's downstream direction (psi_w = 0 without
    in-plane flow)."""
    a, d, e = m.addr, w.tree_data, w.disk[r]
    h = a.hubs[r]
    vh0 = d.v_o[h, 0] - m.air.wind[0]
    vh1 = d.v_o[h, 1] - m.air.wind[1]
    vh2 = d.v_o[h, 2] - m.air.wind[2]
    V_ax = vh0 * e[0, 0] + vh1 * e[0, 1] + vh2 * e[0, 2]
    ip0, ip1, ip2 = vh0 - V_ax * e[0, 0], vh1 - V_ax * e[0, 1], vh2 - V_ax * e[0, 2]
    V_ip = math.sqrt(ip0 * ip0 + ip1 * ip1 + ip2 * ip2)
    if V_ip <= NO_FLOW_M_S:
        return V_ax, V_ip, 1.0, 0.0
    # the air moves along -ip relative to the hub: downstream
    cw = -(ip0 * e[1, 0] + ip1 * e[1, 1] + ip2 * e[1, 2]) / V_ip
    sw = -(ip0 * e[2, 0] + ip1 * e[2, 1] + ip2 * e[2, 2]) / V_ip
    return V_ax, V_ip, cw, sw


@inner
def thrust_moments(m, w, r):
    """(M_c, L_s) (N m) of rotor r: the first moments of the thrust distribution, sum dT r cos psi and
    sum dT r sin psi, from the aerodynamic moment about the hub M_h = sum_k M_k + (c_k - o_hub) x F_k:
    M_c = -M_h . e_90, L_s = M_h . e_0 (a thrust dT at r e_r gives r e_r x n dT)."""
    a, d, e = m.addr, w.tree_data, w.disk[r]
    F, M = w.blade_loads.F, w.blade_loads.M
    h0 = h1 = h2 = 0.0
    o = d.o[a.hubs[r]]
    for k in range(a.rotor_blade[r], a.rotor_blade[r + 1]):
        b = a.blade[k]
        r0, r1, r2 = d.c[b, 0] - o[0], d.c[b, 1] - o[1], d.c[b, 2] - o[2]
        h0 += M[k, 0] + r1 * F[k, 2] - r2 * F[k, 1]
        h1 += M[k, 1] + r2 * F[k, 0] - r0 * F[k, 2]
        h2 += M[k, 2] + r0 * F[k, 1] - r1 * F[k, 0]
    return -(h0 * e[2, 0] + h1 * e[2, 1] + h2 * e[2, 2]), h0 * e[1, 0] + h1 * e[1, 1] + h2 * e[1, 2]


@inner
def apply_blade_loads(m, w, y, xadot, r):
    """Blade-element loads of rotor r at its blade CMs into the applied loads (a clockwise rotor with the
    mirrored sections, Rotor.sections_cw); returns its (thrust, Fx, Fz) (N)."""
    a, d = m.addr, w.tree_data
    b0, b1 = a.rotor_blade[r], a.rotor_blade[r + 1]
    nb, npts = b1 - b0, m.rotor.sections.weight.shape[0]
    n = w.disk[r, 0]
    for k in range(b0, b1):
        b = a.blade[k]
        for c in range(3):
            w.blades.v[k, c] = d.v_c[b, c]
            w.blades.w[k, c] = d.omega[b, c]
            for e in range(3):
                w.blades.R[k, c, e] = d.R[b, c, e]
    o0, o1 = a.aero + NS * npts * b0, a.aero + NS * npts * b1
    xa = y[o0:o1].reshape((nb, npts, NS))
    xd = xadot[NS * npts * b0:NS * npts * b1].reshape((nb, npts, NS))
    kin = BladeKinematics(w.blades.R[b0:b1], w.blades.v[b0:b1], w.blades.w[b0:b1])
    air = BladeAir(w.air.v[b0:b1], w.air.dv[b0:b1])
    loads = BladeLoads(w.blade_loads.F[b0:b1], w.blade_loads.M[b0:b1], w.blade_loads.sec[b0:b1])
    sections = m.rotor.sections if m.rotor.spin[r] > 0.0 else m.rotor.sections_cw
    lam = w.decay[o0:o1].reshape((nb, npts, NS))  # the section states' decay rates (the loop's exponential RK4)
    blade_element_loads(kin, air, sections, m.rotor.airfoil, m.rotor.section_options, m.air.rho,
                        m.air.a_sound, xa, xd, loads, lam)
    F = w.blade_loads.F
    thrust = rFx = rFz = 0.0
    for k in range(b0, b1):
        b = a.blade[k]
        for c in range(3):
            w.f_app[b, c] += F[k, c]
            w.n_app[b, c] += w.blade_loads.M[k, c]
        thrust += F[k, 0] * n[0] + F[k, 1] * n[1] + F[k, 2] * n[2]
        rFx += F[k, 0]
        rFz += F[k, 2]
    return thrust, rFx, rFz


@inner
def rotor_wrench(m, w, r, o):
    """Rotor r's aerodynamic force (N) and its moment about the wing pivot (N m), world, into w.diag[o + ROUT.Fx
    ...]: F = sum_k F_k, M = sum_k M_k + (c_k - o_pivot) x F_k."""
    a, d, g = m.addr, w.tree_data, w.diag
    F, M = w.blade_loads.F, w.blade_loads.M
    p = d.o[a.wing]
    f0 = f1 = f2 = h0 = h1 = h2 = 0.0
    for k in range(a.rotor_blade[r], a.rotor_blade[r + 1]):
        b = a.blade[k]
        r0, r1, r2 = d.c[b, 0] - p[0], d.c[b, 1] - p[1], d.c[b, 2] - p[2]
        f0 += F[k, 0]
        f1 += F[k, 1]
        f2 += F[k, 2]
        h0 += M[k, 0] + r1 * F[k, 2] - r2 * F[k, 1]
        h1 += M[k, 1] + r2 * F[k, 0] - r0 * F[k, 2]
        h2 += M[k, 2] + r0 * F[k, 1] - r1 * F[k, 0]
    g[o + ROUT.Fx] = f0
    g[o + ROUT.Fy] = f1
    g[o + ROUT.Fz] = f2
    g[o + ROUT.Mx] = h0
    g[o + ROUT.My] = h1
    g[o + ROUT.Mz] = h2


@inner
def one_rotor_loads(m, w, y, xadot, r):
    """Rotor r's loads applied at its blade CMs; its outputs (ROTOR_OUTPUTS) into w.diag; returns its
    (thrust, Fx, Fz) (N)."""
    a, g = m.addr, w.diag
    o = a.rotor_out + N_ROTOR_OUT * r
    disk_axes(m, w, r)
    blade_air(m, w, y, r)
    thrust = rFx = rFz = M_c = L_s = 0.0
    if not m.air.vacuum:
        thrust, rFx, rFz = apply_blade_loads(m, w, y, xadot, r)
        M_c, L_s = thrust_moments(m, w, r)
        rotor_wrench(m, w, r, o)
    else:
        for j in range(ROUT.Fx, ROUT.Mz + 1):
            g[o + j] = 0.0
    V_ax, V_ip, cw, sw = hub_flow(m, w, r)
    Omega = y[a.qdot + a.azimuths[r]]
    g[o + ROUT.thrust] = thrust
    g[o + ROUT.CT] = thrust_coefficient(thrust, m.air.rho, m.rotor.radius, Omega)
    g[o + ROUT.v0] = y[a.inflow + r * a.n_inflow]
    g[o + ROUT.V_ax] = V_ax
    g[o + ROUT.V_ip] = V_ip
    g[o + ROUT.hub_Mc] = M_c
    g[o + ROUT.hub_Ls] = L_s
    g[o + ROUT.wake_azimuth] = math.atan2(sw, cw)
    return thrust, rFx, rFz


@njit(cache=True, _nrt=False)
def rotor_loads(m, w, y, xadot):
    """Stage 2: every rotor's blade loads applied at the blade CMs; per-rotor outputs, and the totals (thrust,
    forces), the mean rotor's C_T and mu and rotor 0's inflow, hub flow and hub moments into w.diag."""
    a, g = m.addr, w.diag
    nr = len(a.hubs)
    if m.air.vacuum:
        for i in range(xadot.shape[0]):
            xadot[i] = 0.0
    thrust = rFx = rFz = mu = 0.0
    for r in range(nr):
        T_r, Fx_r, Fz_r = one_rotor_loads(m, w, y, xadot, r)
        thrust += T_r
        rFx += Fx_r
        rFz += Fz_r
        o = a.rotor_out + N_ROTOR_OUT * r
        mu += advance_ratio(g[o + ROUT.V_ip], y[a.qdot + a.azimuths[r]], m.rotor.radius)
    o = a.rotor_out  # rotor 0
    Omega = y[a.qdot + a.azimuth]
    v0, V_ax, V_ip = g[o + ROUT.v0], g[o + ROUT.V_ax], g[o + ROUT.V_ip]
    g[OUT.thrust] = thrust
    g[OUT.CT] = thrust_coefficient(thrust / nr, m.air.rho, m.rotor.radius, Omega)
    g[OUT.mu] = mu / nr
    g[OUT.v0] = v0
    g[OUT.V_ax] = V_ax
    g[OUT.V_ip] = V_ip
    g[OUT.rotor_Fx] = rFx
    g[OUT.rotor_Fz] = rFz
    g[OUT.rotor_H] = math.sqrt(max(0.0, rFx * rFx + rFz * rFz - thrust * thrust))
    g[OUT.v1c] = y[a.inflow + 1] if a.n_inflow == 3 else 0.0
    g[OUT.v1s] = y[a.inflow + 2] if a.n_inflow == 3 else 0.0
    g[OUT.wake_skew] = math.atan2(V_ip, abs(V_ax + v0)) if V_ip > NO_FLOW_M_S else 0.0
    g[OUT.wake_azimuth] = g[o + ROUT.wake_azimuth]
    g[OUT.hub_Mc] = g[o + ROUT.hub_Mc]
    g[OUT.hub_Ls] = g[o + ROUT.hub_Ls]


@inner
def wing_point_flow(m, w, W, r):
    """The flight's relative wind at the wing's aerodynamic centre into W (3,) (m/s, world) and the lever r (3,)
    from the wing CM to the aerodynamic centre (m): W = wind - (v_cm + omega x r)."""
    d, i = w.tree_data, m.addr.wing
    Rw, ac = d.R[i], m.wing.ac
    for c in range(3):
        r[c] = d.o[i, c] + Rw[c, 0] * ac[0] + Rw[c, 1] * ac[1] + Rw[c, 2] * ac[2] - d.c[i, c]
    om = d.omega[i]
    W[0] = m.air.wind[0] - (d.v_c[i, 0] + om[1] * r[2] - om[2] * r[1])
    W[1] = m.air.wind[1] - (d.v_c[i, 1] + om[2] * r[0] - om[0] * r[2])
    W[2] = m.air.wind[2] - (d.v_c[i, 2] + om[0] * r[1] - om[1] * r[0])


@inner
def slipstream_flow(m, w, r, W, W_slip):
    """Rotor r's immersed part's flow W_slip = W - v_s n (m/s, world); returns (immersed fraction f, v_s (m/s))
    (aero/slipstream.py). f = 0 and W_slip = W when the slipstream is off."""
    g, n = w.diag, w.disk[r, 0]
    o = m.addr.rotor_out + N_ROTOR_OUT * r
    f = v_s = 0.0
    if m.wing.slipstream:
        v_s, R_s = slipstream_velocity(g[o + ROUT.v0], g[o + ROUT.V_ax], m.wing.slip_distance, m.rotor.radius)
        if v_s > 0.0:
            f = immersed_fraction(R_s, m.wing.rotor_station[r], m.wing.span)
    for c in range(3):
        W_slip[c] = W[c] - v_s * n[c]
    return f, v_s


@inner
def wing_part(m, w, y, part, W, pitch_rate, area, F, M):
    """Loads F, M (world, about the aerodynamic centre) of one wing part of the given area in the flow W; with
    m.wing.dynamic_stall its section states y[wing_aero + part block] and their rates into w.ydot, else the
    static table and zero rates. Returns (alpha, V)."""
    wg = m.wing
    c_hat, n_hat = w.tmp[1], w.tmp[2]
    k0 = m.addr.wing_aero + part * N_SECTION_STATES
    x, xdot = y[k0:k0 + N_SECTION_STATES], w.ydot[k0:k0 + N_SECTION_STATES]
    if wg.dynamic_stall:
        alpha, V, _, _, _ = wing_section_loads(c_hat, n_hat, W, pitch_rate, m.air.rho, m.air.a_sound, area,
                                               wg.chord, wg.airfoil, wg.section_options, x, xdot, F, M)
        return alpha, V
    for k in range(N_SECTION_STATES):
        xdot[k] = 0.0
    alpha, V, _, _ = wing_loads(c_hat, n_hat, W, m.air.rho, area, wg.chord, wg.airfoil, F, M)
    return alpha, V


@njit(cache=True, _nrt=False)
def wing_stage(m, w, y):
    """Stage 3a: wing loads at the aerodynamic centre, the free part in the flight's wind and each rotor's
    immersed part in its slipstream (f = 0: the paper's wing), applied to the wing body, an immersed part's
    force at its rotor's spanwise station (Wing.slip_lever); lift, drag, alpha into diag (the slipstream's
    alpha, speed and velocity: rotor 0's; the immersed fraction: the sum over the rotors); the wing's
    section-state rates into w.ydot (part 0 free, part 1 + r rotor r's; zero unless wing.dynamic_stall)."""
    a, d, g = m.addr, w.tree_data, w.diag
    i = a.wing
    Rw = d.R[i]
    W, c_hat, n_hat, Fw, Mw, r = w.tmp[0], w.tmp[1], w.tmp[2], w.tmp[3], w.tmp[4], w.tmp[5]
    F_s, M_s = w.tmp[7], w.tmp[8]
    wing_point_flow(m, w, W, r)
    # chord toward the leading edge = wing +z (up in hover); normal = wing -x (lift up in cruise)
    for c in range(3):
        c_hat[c] = Rw[c, 2]
        n_hat[c] = -Rw[c, 0]
    # nose-up pitch rate omega . s, s = c x n = -(wing +y): minus the tilt rate (aero/wing.py)
    om = d.omega[i]
    pitch_rate = -(om[0] * Rw[0, 1] + om[1] * Rw[1, 1] + om[2] * Rw[2, 1])
    nr = len(a.hubs)
    f = 0.0
    for k in range(nr):  # each rotor's immersed flow kept in w.slip[k, 2:5] for its part below
        f_k, v_k = slipstream_flow(m, w, k, W, w.slip[k, 2:5])
        w.slip[k, 0] = f_k
        w.slip[k, 1] = v_k
        f += f_k
    S = m.wing.area
    alpha, _ = wing_part(m, w, y, 0, W, pitch_rate, S * (1.0 - f) if f > 0.0 else S, Fw, Mw)
    for c in range(3):  # the part in the flight's wind: its lift sets the downwash at the tail (tail_stage)
        w.tmp[9, c] = Fw[c]
    alpha_s, V_s = 0.0, 0.0
    for k in range(nr):
        if w.slip[k, 0] > 0.0:
            al, V = wing_part(m, w, y, 1 + k, w.slip[k, 2:5], pitch_rate, S * w.slip[k, 0], F_s, M_s)
            if k == 0:
                alpha_s, V_s = al, V
            lever = m.wing.slip_lever[k]
            for c in range(3):
                Fw[c] += F_s[c]
                Mw[c] += M_s[c]
                w.n_app[i, c] += lever * (Rw[(c + 1) % 3, 1] * F_s[(c + 2) % 3] - Rw[(c + 2) % 3, 1] * F_s[(c + 1) % 3])
        else:  # no immersed part: its states decay with the flight's flow (zero area, no load)
            wing_part(m, w, y, 1 + k, W, pitch_rate, 0.0, F_s, M_s)
    for c in range(3):
        w.f_app[i, c] += Fw[c]
    w.n_app[i, 0] += Mw[0] + r[1] * Fw[2] - r[2] * Fw[1]
    w.n_app[i, 1] += Mw[1] + r[2] * Fw[0] - r[0] * Fw[2]
    w.n_app[i, 2] += Mw[2] + r[0] * Fw[1] - r[1] * Fw[0]
    wing_outputs(g, W, Fw, alpha)
    g[OUT.wing_My] = Mw[1]
    g[OUT.wing_alpha_slip] = alpha_s
    g[OUT.wing_V_slip] = V_s
    g[OUT.wing_immersed] = f
    g[OUT.slip_velocity] = w.slip[0, 1]


@inner
def wing_outputs(g, W, Fw, alpha):
    """Lift and drag of the wing's total force relative to the flight's wind W, alpha, V, forces into g."""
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
    x_a = y[a.gear]  # the brake anchor (structure.py)
    if a.attitude >= 0:
        Fx, Fz, load = pitched_gear(m, w, y, x_a)
    else:
        Fx, Fz, load = gear_forces(q[a.x], q[a.z], qd[a.x], qd[a.z], x_a, gr.k_z, gr.c_z, gr.k_x, gr.c_x,
                                   gr.p_ref)
    w.ydot[a.gear] = brake_anchor_rate(q[a.x], qd[a.x], x_a, load, gr.tau_anchor)
    w.q_joint[a.x] += Fx
    w.q_joint[a.z] += Fz
    w.diag[OUT.gear_Fx] = Fx
    w.diag[OUT.gear_Fz] = Fz


def n_contacts(addr) -> int:
    """How many contact functions contact_functions writes (build time)."""
    return N_STOP_CONTACTS * len(addr.flap) + N_GEAR_CONTACTS * (2 if addr.attitude >= 0 else 1)


@inner
def contact_functions(m, y, g):
    """The state-dependent switches of stage 4 as contact functions into g (structure.py; zero on a switch): the
    flap stops of every blade, the gear (the pitching fuselage's two contacts). For the time loop's events."""
    a, s, gr = m.addr, m.structure, m.gear
    q, qd = y[a.q:], y[a.qdot:]
    nf = len(a.flap)
    for k in range(nf):
        ib = a.flap[k]
        stop_contacts(q[ib], qd[ib], s.beta_droop, s.beta_up, s.k_stop, s.c_stop, g, N_STOP_CONTACTS * k)
    o = N_STOP_CONTACTS * nf
    if a.attitude >= 0:
        th, thd = q[a.attitude], qd[a.attitude]
        for side in range(2):
            l = (1.0 - 2.0 * side) * gr.pitch_arm
            gear_contacts(q[a.z] + l * math.sin(th), qd[a.z] + l * math.cos(th) * thd, gr.k_z, gr.c_z, gr.p_ref,
                          g, o + N_GEAR_CONTACTS * side)
    else:
        gear_contacts(q[a.z], qd[a.z], gr.k_z, gr.c_z, gr.p_ref, g, o)


@inner
def pitched_gear(m, w, y, x_a):
    """The gear of a pitching fuselage: two contacts at x_f = +-l (Gear.pitch_arm) on the fuselage's axis at the
    CM's height, each the paper's one-sided spring-damper and brake (structure.gear_forces) with half the
    stiffness and damping. Contact i is at height z + l_i sin(theta) and forward position x + l_i (cos(theta) - 1)
    from where it touches; its forces do virtual work through those, so Q_theta = sum_i l_i (fz_i cos(theta) -
    fx_i sin(theta)) (into q_joint, gear_My); both brakes anchored at x_a (the state block gear). Returns (Q_x,
    Q_z, the larger contact's load fraction s); at theta = 0 they are the paper's gear's."""
    a, gr = m.addr, m.gear
    q, qd = y[a.q:], y[a.qdot:]
    th, thd = q[a.attitude], qd[a.attitude]
    c, s = math.cos(th), math.sin(th)
    Qx = Qz = Qt = load = 0.0
    for side in (1.0, -1.0):
        l = side * gr.pitch_arm
        fx, fz, load_i = gear_forces(q[a.x] + l * (c - 1.0), q[a.z] + l * s, qd[a.x] - l * s * thd,
                                     qd[a.z] + l * c * thd, x_a, 0.5 * gr.k_z, 0.5 * gr.c_z, 0.5 * gr.k_x,
                                     0.5 * gr.c_x, gr.p_ref)
        load = max(load, load_i)
        Qx += fx
        Qz += fz
        Qt += l * (fz * c - fx * s)
    w.q_joint[a.attitude] += Qt
    w.diag[OUT.gear_My] = Qt
    return Qx, Qz, load


@inner
def tail_stage(m, w, y):
    """Stage 3c (fuselage pitch): the horizontal tail and the tail rotor at the tail point, (-l_t, 0, h_t) in the
    fuselage frame, on the fuselage body (aero/tail.py). The tail's local flow = the flight's wind - (v_cm +
    omega x r) + the wing's lifting-line downwash (from the lift of the wing's part in the flight's wind,
    w.tmp[9] of wing_stage); the rotors' slipstream is not on it (docs/model.md). Its elevator and the tail
    rotor's thrust are plant states (block tail)."""
    a, d, t, g = m.addr, w.tree_data, m.tail, w.diag
    i = a.fuselage
    R, om = d.R[i], d.omega[i]
    W, r, Fs, wd, Wwing, rw = w.tmp[0], w.tmp[1], w.tmp[2], w.tmp[3], w.tmp[4], w.tmp[5]
    wing_point_flow(m, w, Wwing, rw)
    Vw = math.sqrt(Wwing[0] ** 2 + Wwing[1] ** 2 + Wwing[2] ** 2)
    Ff = w.tmp[9]
    lift = w.tmp[6]
    if Vw > 0.0:
        fd = (Ff[0] * Wwing[0] + Ff[1] * Wwing[1] + Ff[2] * Wwing[2]) / (Vw * Vw)
        for c in range(3):
            lift[c] = Ff[c] - fd * Wwing[c]
    else:
        for c in range(3):
            lift[c] = 0.0
    downwash_velocity(lift, Vw, m.air.rho, t.wing_span, wd)
    for c in range(3):
        r[c] = -t.arm * R[c, 0] + t.height * R[c, 2]
    W[0] = m.air.wind[0] - (d.v_c[i, 0] + om[1] * r[2] - om[2] * r[1]) + wd[0]
    W[1] = m.air.wind[1] - (d.v_c[i, 1] + om[2] * r[0] - om[0] * r[2]) + wd[1]
    W[2] = m.air.wind[2] - (d.v_c[i, 2] + om[0] * r[1] - om[1] * r[0]) + wd[2]
    x_f, z_f = w.tmp[7], w.tmp[8]
    for c in range(3):
        x_f[c] = R[c, 0]
        z_f[c] = R[c, 2]
    T, delta = y[a.tail], y[a.tail + 1]
    alpha = tail_surface_force(t, W, x_f, z_f, m.air.rho, delta, Fs)
    F0, F1, F2 = Fs[0] + T * z_f[0], Fs[1] + T * z_f[1], Fs[2] + T * z_f[2]
    w.f_app[i, 0] += F0
    w.f_app[i, 1] += F1
    w.f_app[i, 2] += F2
    w.n_app[i, 0] += r[1] * F2 - r[2] * F1
    w.n_app[i, 1] += r[2] * F0 - r[0] * F2
    w.n_app[i, 2] += r[0] * F1 - r[1] * F0
    g[OUT.tail_Fx] = Fs[0]
    g[OUT.tail_Fz] = Fs[2]
    g[OUT.tail_alpha] = alpha
    g[OUT.tail_q] = 0.5 * m.air.rho * (W[0] * W[0] + W[1] * W[1] + W[2] * W[2])
    g[OUT.downwash] = math.sqrt(wd[0] * wd[0] + wd[1] * wd[1] + wd[2] * wd[2])
    g[OUT.tail_rotor_thrust] = T
    g[OUT.elevator] = delta


@inner
def tail_rates(m, w, y, u):
    """d/dt of the tail rotor's thrust and of the elevator toward their commands u (fuselage pitch)."""
    a = m.addr
    w.ydot[a.tail] = tail_rotor_thrust_rate(y[a.tail], u[IN.tail_thrust], m.tail)
    w.ydot[a.tail + 1] = elevator_rate(y[a.tail + 1], u[IN.elevator], m.tail)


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
                  OUT.fus_Fx, OUT.fus_Fz, OUT.wing_alpha_slip, OUT.wing_V_slip, OUT.wing_immersed,
                  OUT.slip_velocity):
            g[o] = 0.0
        for k in range(a.wing_aero, a.gear):  # the wing_aero block
            w.ydot[k] = 0.0
    else:
        wing_stage(m, w, y)
        fuselage_stage(m, w)
        if a.attitude >= 0:
            tail_stage(m, w, y)
    structure_stage(m, w, y)
    mb.generalized_forces(m.tree, w.tree_data, w.f_app, w.n_app, m.air.gravity, w.q_joint)
    inflow_rates(m, w, y)


@inner
def inflow_rates(m, w, y):
    """Stage 5b: d/dt of each rotor's inflow states (uniform: v0; three-state: v0, v1c, v1s), forced by its own
    thrust, hub moments and hub flow; zero in vacuum."""
    a, g = m.addr, w.diag
    ni = a.n_inflow
    for r in range(len(a.hubs)):
        i0 = a.inflow + r * ni
        o = a.rotor_out + N_ROTOR_OUT * r
        if m.air.vacuum:
            for i in range(ni):
                w.ydot[i0 + i] = 0.0
        elif ni == 3:
            psi_w = g[o + ROUT.wake_azimuth]
            three_state_rate(y[i0:i0 + 3], g[o + ROUT.thrust], g[o + ROUT.hub_Mc], g[o + ROUT.hub_Ls],
                             g[o + ROUT.V_ax], g[o + ROUT.V_ip], math.cos(psi_w), math.sin(psi_w), m.air.rho,
                             m.rotor.radius, m.rotor.apparent_mass, w.ydot[i0:i0 + 3])
        else:
            w.ydot[i0] = inflow_rate(y[i0], g[o + ROUT.thrust], g[o + ROUT.V_ax], g[o + ROUT.V_ip], m.air.rho,
                                     m.rotor.radius, m.rotor.apparent_mass)


@njit(cache=True, _nrt=False)
def plant_accelerations(m, w, y, u):
    """Stage 6: qddot and the multipliers from the driven solve with inputs u; qdot, qddot into w.ydot."""
    a = m.addr
    nq = len(a.drive)
    for i in range(nq):
        j = a.drive[i]
        w.gamma[i] = u[j] if j >= 0 else 0.0  # free: ignored; clamped: held at rest
    differential_collective(m, w, u)
    cyclic_pitch_drive(m, w, y, u)
    if a.attitude >= 0:
        tail_rates(m, w, y, u)
    mb.driven_solve(w.tree_data, a.driven, w.gamma, w.qddot, w.lam)
    for i in range(nq):
        w.ydot[a.q + i] = y[a.qdot + i]
        w.ydot[a.qdot + i] = w.qddot[i]
    g = w.diag
    g[OUT.tilt_torque] = w.lam[a.tilt]
    torque = power = 0.0
    for r in range(len(a.hubs)):
        j, o = a.azimuths[r], a.rotor_out + N_ROTOR_OUT * r
        u_hub = w.tree_data.u[a.hubs[r]]
        g[o + ROUT.shaft_torque] = w.lam[j]
        g[o + ROUT.power] = w.lam[j] * y[a.qdot + j]
        g[o + ROUT.Qx] = -w.lam[j] * u_hub[0]
        g[o + ROUT.Qy] = -w.lam[j] * u_hub[1]
        g[o + ROUT.Qz] = -w.lam[j] * u_hub[2]
        torque += g[o + ROUT.shaft_torque]
        power += g[o + ROUT.power]
    g[OUT.shaft_torque] = torque
    g[OUT.rotor_power] = power
    for k in range(len(a.pitch)):
        g[PITCH_LINK_OUT + k] = w.lam[a.pitch[k]]


@inner
def differential_collective(m, w, u):
    """Rotor r's blades' pitch accelerations get d_r u_collective_diff on top of the collective (Rotor.differential:
    +1 on one side, -1 on the other for a rolling moment; 0 for the paper's rotor)."""
    a = m.addr
    ud = u[IN.collective_diff]
    for r in range(len(a.hubs)):
        dr = m.rotor.differential[r]
        if dr != 0.0:
            for k in range(a.rotor_blade[r], a.rotor_blade[r + 1]):
                w.gamma[a.pitch[k]] += dr * ud


@inner
def rotor_mean_pitch(a, y, b0, b1):
    """(mean pitch, its rate) over blades b0 .. b1 - 1 (rad, rad/s)."""
    nb = b1 - b0
    th = thd = 0.0
    for k in range(b0, b1):
        th += y[a.q + a.pitch[k]] / nb
        thd += y[a.qdot + a.pitch[k]] / nb
    return th, thd


@inner
def mean_pitch(a, y):
    """(mean pitch, its rate) over every blade (rad, rad/s): the collective theta0 with a cyclic."""
    return rotor_mean_pitch(a, y, 0, len(a.pitch))


@inner
def cyclic_pitch_drive(m, w, y, u):
    """The swashplate's cyclic on top of the collective, rotor by rotor: theta_k = mean pitch + theta1c cos psi_k
    + theta1s sin psi_k, psi_k = psi_r + 2 pi k / n_b (the rotor's own azimuth and blades), tracked with the
    reference's acceleration fed forward,

        theta_k'' = u_collective + c_k'' - w_n^2 e_k - 2 w_n e_k',   e_k = theta_k - mean_j theta_j - c_k

    (c_k the cyclic reference; u_cyclic_c, u_cyclic_s held constant). The c_k and e_k sum to zero over the
    blades (n_b >= 2), so the mean pitch follows u_collective exactly. Off when m.rotor.cyclic_omega = 0."""
    a = m.addr
    wn = m.rotor.cyclic_omega
    if wn <= 0.0:
        return
    t1c, t1s, Om_d = u[IN.cyclic_c], u[IN.cyclic_s], u[IN.rotor]
    for r in range(len(a.hubs)):
        b0, b1 = a.rotor_blade[r], a.rotor_blade[r + 1]
        nb = b1 - b0
        psi, Om = y[a.q + a.azimuths[r]], y[a.qdot + a.azimuths[r]]
        mean, mean_d = rotor_mean_pitch(a, y, b0, b1)
        for k in range(nb):
            pk = psi + 2.0 * math.pi * k / nb
            ck, sk = math.cos(pk), math.sin(pk)
            ref, slope = t1c * ck + t1s * sk, -t1c * sk + t1s * ck  # c_k and dc_k/dpsi
            j = a.pitch[b0 + k]
            e = y[a.q + j] - mean - ref
            ed = y[a.qdot + j] - mean_d - Om * slope
            w.gamma[j] += -Om * Om * ref + Om_d * slope - wn * wn * e - 2.0 * wn * ed


@njit(cache=True, _nrt=False)
def plant_derivatives(m, w, y, u):
    """dx/dt = f(x, u) of the plant into w.ydot (the controller's block of w.ydot is left untouched)."""
    plant_loads(m, w, y)
    plant_accelerations(m, w, y, u)


__all__ = ["Air", "Rotor", "Wing", "Fuselage", "Structure", "Gear", "kinematics", "rotor_loads", "wing_part",
           "wing_stage", "fuselage_stage", "structure_stage", "tail_stage", "pitched_gear", "plant_loads",
           "n_contacts", "contact_functions",
           "inflow_rates", "plant_accelerations",
           "mean_pitch", "rotor_mean_pitch", "cyclic_pitch_drive", "differential_collective", "plant_derivatives"]
