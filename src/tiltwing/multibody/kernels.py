"""Compiled kernels of the joint-coordinate (velocity-transformation) method.

Notation (paper section 2.1.1; Nikravesh 1988, Kim & Vanderploeg 1986). For body i: R_i its orientation,
o_i its joint origin, c_i its centre of mass (world, m), omega_i its angular velocity (rad/s), m_i its mass,
J_i = R_i Jbody_i R_i^T its inertia about c_i in world axes (kg m^2). For joint j: u_j its world axis, s_j = o_j
its origin. The absolute velocities of all bodies follow from the joint rates through the velocity
transformation matrix B (6N x K):

    v = B(q) qdot,   v_i = (cdot_i, omega_i),
    revolute j, body i downstream of j:   cdot_i += u_j x (c_i - s_j) qdot_j,   omega_i += u_j qdot_j
    prismatic j, body i downstream of j:  cdot_i += u_j qdot_j

and vdot = B qddot + Bdot qdot. Newton-Euler for the free bodies, M vdot = F with M = blockdiag(m_i I, J_i)
and F_i = (f_i, n_i - omega_i x J_i omega_i), projected on the joint space (paper eqs. 4-5):

    Mhat qddot = Lhat,     Mhat = B^T M B,     Lhat = B^T (F - M Bdot qdot).

The products are not formed with the dense B: column j of B is non-zero only on the bodies downstream of j,
so both sums over bodies are accumulated outward-in over the subtree of each joint (composite bodies):

    m^c_j = sum m_i,  h^c_j = sum m_i c_i,  I^c_j = sum (J_i + m_i [c_i]x^T [c_i]x)       (about a point O)
    unit qddot_j produces on subtree(j) the force f_j and moment n_j (about O):
        revolute:  f_j = u_j x (h^c_j - m^c_j s_j),   n_j = I^c_j u_j - h^c_j x (u_j x s_j)
        prismatic: f_j = m^c_j u_j,                    n_j = h^c_j x u_j
    Mhat_kj = u_k . (n_j - s_k x f_j)  (revolute k)   or   u_k . f_j  (prismatic k),  k ancestor of j or j

    F*_i = f_i - m_i a0_i,  N*_i = n_i - omega_i x J_i omega_i - J_i alpha0_i + c_i x F*_i  (about O)
    Lhat_j = u_j . (N*^c_j - s_j x F*^c_j)  (revolute)   or   u_j . F*^c_j  (prismatic)

where (a0_i, alpha0_i) = (Bdot qdot)_i are the centre-of-mass and angular accelerations at qddot = 0.
All positions are taken relative to a reference point O near the aircraft (the mean joint origin) so that
the composite second moments do not lose precision far from the inertial origin.

Driving constraints (paper eqs. 6-8): a subset D of the coordinates has prescribed accelerations gamma. With
lambda_j the generalized actuator force on driven coordinate j (N or N m; positive pushes q_j positive),

    Mhat qddot = Lhat + E_D lambda,   qddot_D = gamma
    => Mhat_FF qddot_F = Lhat_F - Mhat_FD gamma,    lambda = Mhat_DF qddot_F + Mhat_DD gamma - Lhat_D.

(The paper writes the multiplier with the opposite sign, [Mhat Phi_q^T; Phi_q 0]; ours is the actuator load.)
Units: SI throughout (m, kg, s, rad, N, N m).
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

PRISMATIC = 1

# Mutable work block for one tree (MuJoCo's mjData): every intermediate of the kernels lives here.
TreeData = namedtuple(
    "TreeData",
    [
        "R", "o", "c", "u", "omega", "v_o", "v_c", "Jw",  # kinematics
        "alpha0", "a0_o", "a0_c",  # Bdot qdot
        "mc", "hc", "Ic", "Fc", "Nc",  # composites
        "Mhat", "Lhat", "ref",  # projected equations, reference point O
        "Mff", "rhs", "free_idx", "driven_idx",  # driven solve
    ],
)


def make_data(n: int) -> TreeData:
    """Allocate the work block for a tree of n bodies (done once, outside the hot path)."""
    z3 = lambda: np.zeros((n, 3))  # noqa: E731
    z33 = lambda: np.zeros((n, 3, 3))  # noqa: E731
    return TreeData(
        R=z33(), o=z3(), c=z3(), u=z3(), omega=z3(), v_o=z3(), v_c=z3(), Jw=z33(),
        alpha0=z3(), a0_o=z3(), a0_c=z3(),
        mc=np.zeros(n), hc=z3(), Ic=z33(), Fc=z3(), Nc=z3(),
        Mhat=np.zeros((n, n)), Lhat=np.zeros(n), ref=np.zeros(3),
        Mff=np.zeros((n, n)), rhs=np.zeros(n),
        free_idx=np.zeros(n, dtype=np.int64), driven_idx=np.zeros(n, dtype=np.int64),
    )


@njit(cache=True)
def _cross(a0, a1, a2, b0, b1, b2):
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


@njit(cache=True)
def forward_kinematics(tree, q, qdot, d):
    """Orientation R_i, joint origin o_i, centre of mass c_i, world axis u_i, omega_i, v_o and v_c of every
    body, and J_i in world axes (tree section of the module docstring)."""
    n = tree.parent.shape[0]
    for i in range(n):
        p = tree.parent[i]
        # joint frame Rj = R_p R0 (stored temporarily in R[i])
        for a in range(3):
            for b in range(3):
                s = 0.0
                for k in range(3):
                    rp = (1.0 if a == k else 0.0) if p < 0 else d.R[p, a, k]
                    s += rp * tree.rotation[i, k, b]
                d.R[i, a, b] = s
        ax0, ax1, ax2 = tree.axis[i, 0], tree.axis[i, 1], tree.axis[i, 2]
        u0 = d.R[i, 0, 0] * ax0 + d.R[i, 0, 1] * ax1 + d.R[i, 0, 2] * ax2
        u1 = d.R[i, 1, 0] * ax0 + d.R[i, 1, 1] * ax1 + d.R[i, 1, 2] * ax2
        u2 = d.R[i, 2, 0] * ax0 + d.R[i, 2, 1] * ax1 + d.R[i, 2, 2] * ax2
        d.u[i, 0], d.u[i, 1], d.u[i, 2] = u0, u1, u2
        # joint origin
        for a in range(3):
            if p < 0:
                d.o[i, a] = tree.origin[i, a]
            else:
                d.o[i, a] = d.o[p, a] + (d.R[p, a, 0] * tree.origin[i, 0] + d.R[p, a, 1] * tree.origin[i, 1]
                                         + d.R[p, a, 2] * tree.origin[i, 2])
        # parent angular velocity and joint-origin velocity of the point coincident with o_i
        if p < 0:
            wp0 = wp1 = wp2 = 0.0
            vx0 = vx1 = vx2 = 0.0
        else:
            wp0, wp1, wp2 = d.omega[p, 0], d.omega[p, 1], d.omega[p, 2]
            r0 = d.o[i, 0] - d.o[p, 0]
            r1 = d.o[i, 1] - d.o[p, 1]
            r2 = d.o[i, 2] - d.o[p, 2]
            c0, c1, c2 = _cross(wp0, wp1, wp2, r0, r1, r2)
            vx0, vx1, vx2 = d.v_o[p, 0] + c0, d.v_o[p, 1] + c1, d.v_o[p, 2] + c2
        qd = qdot[i]
        if tree.jtype[i] == PRISMATIC:
            d.o[i, 0] += u0 * q[i]
            d.o[i, 1] += u1 * q[i]
            d.o[i, 2] += u2 * q[i]
            # o_i moved along u by q: the parent's rotation carries that offset too
            c0, c1, c2 = _cross(wp0, wp1, wp2, u0 * q[i], u1 * q[i], u2 * q[i])
            d.v_o[i, 0] = vx0 + c0 + u0 * qd
            d.v_o[i, 1] = vx1 + c1 + u1 * qd
            d.v_o[i, 2] = vx2 + c2 + u2 * qd
            d.omega[i, 0], d.omega[i, 1], d.omega[i, 2] = wp0, wp1, wp2
        else:
            # R_i = Rj Rot(axis, q)  (Rodrigues, axis in the joint frame)
            cq, sq = math.cos(q[i]), math.sin(q[i])
            vq = 1.0 - cq
            rot = ((cq + ax0 * ax0 * vq, ax0 * ax1 * vq - ax2 * sq, ax0 * ax2 * vq + ax1 * sq),
                   (ax1 * ax0 * vq + ax2 * sq, cq + ax1 * ax1 * vq, ax1 * ax2 * vq - ax0 * sq),
                   (ax2 * ax0 * vq - ax1 * sq, ax2 * ax1 * vq + ax0 * sq, cq + ax2 * ax2 * vq))
            for a in range(3):
                j0, j1, j2 = d.R[i, a, 0], d.R[i, a, 1], d.R[i, a, 2]
                for b in range(3):
                    d.R[i, a, b] = j0 * rot[0][b] + j1 * rot[1][b] + j2 * rot[2][b]
            d.v_o[i, 0], d.v_o[i, 1], d.v_o[i, 2] = vx0, vx1, vx2
            d.omega[i, 0] = wp0 + u0 * qd
            d.omega[i, 1] = wp1 + u1 * qd
            d.omega[i, 2] = wp2 + u2 * qd
        # centre of mass, its velocity, inertia in world axes
        for a in range(3):
            d.c[i, a] = d.o[i, a] + (d.R[i, a, 0] * tree.com[i, 0] + d.R[i, a, 1] * tree.com[i, 1]
                                     + d.R[i, a, 2] * tree.com[i, 2])
        w0, w1, w2 = d.omega[i, 0], d.omega[i, 1], d.omega[i, 2]
        c0, c1, c2 = _cross(w0, w1, w2, d.c[i, 0] - d.o[i, 0], d.c[i, 1] - d.o[i, 1], d.c[i, 2] - d.o[i, 2])
        d.v_c[i, 0] = d.v_o[i, 0] + c0
        d.v_c[i, 1] = d.v_o[i, 1] + c1
        d.v_c[i, 2] = d.v_o[i, 2] + c2
        # J_i = R Jbody R^T, as (R Jbody) R^T: 54 multiplications instead of 81
        for a in range(3):
            t0 = d.R[i, a, 0] * tree.inertia[i, 0, 0] + d.R[i, a, 1] * tree.inertia[i, 1, 0] \
                + d.R[i, a, 2] * tree.inertia[i, 2, 0]
            t1 = d.R[i, a, 0] * tree.inertia[i, 0, 1] + d.R[i, a, 1] * tree.inertia[i, 1, 1] \
                + d.R[i, a, 2] * tree.inertia[i, 2, 1]
            t2 = d.R[i, a, 0] * tree.inertia[i, 0, 2] + d.R[i, a, 1] * tree.inertia[i, 1, 2] \
                + d.R[i, a, 2] * tree.inertia[i, 2, 2]
            for b in range(a, 3):
                v = t0 * d.R[i, b, 0] + t1 * d.R[i, b, 1] + t2 * d.R[i, b, 2]
                d.Jw[i, a, b] = v
                d.Jw[i, b, a] = v


@njit(cache=True)
def velocity_product_accelerations(tree, qdot, d):
    """(Bdot qdot)_i: the centre-of-mass acceleration a0_i and angular acceleration alpha0_i of every body at
    qddot = 0 (centripetal and Coriolis terms). Needs forward_kinematics first."""
    n = tree.parent.shape[0]
    for i in range(n):
        p = tree.parent[i]
        u0, u1, u2 = d.u[i, 0], d.u[i, 1], d.u[i, 2]
        qd = qdot[i]
        if p < 0:
            al0 = al1 = al2 = 0.0
            a0 = a1 = a2 = 0.0
            wp0 = wp1 = wp2 = 0.0
        else:
            wp0, wp1, wp2 = d.omega[p, 0], d.omega[p, 1], d.omega[p, 2]
            al0, al1, al2 = d.alpha0[p, 0], d.alpha0[p, 1], d.alpha0[p, 2]
            r0 = d.o[i, 0] - d.o[p, 0]
            r1 = d.o[i, 1] - d.o[p, 1]
            r2 = d.o[i, 2] - d.o[p, 2]
            t0, t1, t2 = _cross(al0, al1, al2, r0, r1, r2)
            w_r0, w_r1, w_r2 = _cross(wp0, wp1, wp2, r0, r1, r2)
            ww0, ww1, ww2 = _cross(wp0, wp1, wp2, w_r0, w_r1, w_r2)
            a0 = d.a0_o[p, 0] + t0 + ww0
            a1 = d.a0_o[p, 1] + t1 + ww1
            a2 = d.a0_o[p, 2] + t2 + ww2
        if tree.jtype[i] == PRISMATIC:
            # the slider's offset r = o_i - o_p already includes u q; add the Coriolis term 2 omega_p x u qdot
            k0, k1, k2 = _cross(wp0, wp1, wp2, u0 * qd, u1 * qd, u2 * qd)
            a0 += 2.0 * k0
            a1 += 2.0 * k1
            a2 += 2.0 * k2
            d.alpha0[i, 0], d.alpha0[i, 1], d.alpha0[i, 2] = al0, al1, al2
        else:
            k0, k1, k2 = _cross(wp0, wp1, wp2, u0 * qd, u1 * qd, u2 * qd)
            d.alpha0[i, 0], d.alpha0[i, 1], d.alpha0[i, 2] = al0 + k0, al1 + k1, al2 + k2
        d.a0_o[i, 0], d.a0_o[i, 1], d.a0_o[i, 2] = a0, a1, a2
        # centre of mass: a0_c = a0_o + alpha0 x r + omega x (omega x r)
        r0 = d.c[i, 0] - d.o[i, 0]
        r1 = d.c[i, 1] - d.o[i, 1]
        r2 = d.c[i, 2] - d.o[i, 2]
        w0, w1, w2 = d.omega[i, 0], d.omega[i, 1], d.omega[i, 2]
        t0, t1, t2 = _cross(d.alpha0[i, 0], d.alpha0[i, 1], d.alpha0[i, 2], r0, r1, r2)
        w_r0, w_r1, w_r2 = _cross(w0, w1, w2, r0, r1, r2)
        ww0, ww1, ww2 = _cross(w0, w1, w2, w_r0, w_r1, w_r2)
        d.a0_c[i, 0] = a0 + t0 + ww0
        d.a0_c[i, 1] = a1 + t1 + ww1
        d.a0_c[i, 2] = a2 + t2 + ww2


@njit(cache=True)
def generalized_mass_matrix(tree, d):
    """Mhat = B^T M B by composite bodies (module docstring). Needs forward_kinematics first."""
    n = tree.parent.shape[0]
    for a in range(n):
        for b in range(n):
            d.Mhat[a, b] = 0.0  # pairs on different branches stay zero
    # reference point O: mean joint origin
    for a in range(3):
        s = 0.0
        for i in range(n):
            s += d.o[i, a]
        d.ref[a] = s / n
    for i in range(n):
        m = tree.mass[i]
        x0 = d.c[i, 0] - d.ref[0]
        x1 = d.c[i, 1] - d.ref[1]
        x2 = d.c[i, 2] - d.ref[2]
        d.mc[i] = m
        d.hc[i, 0], d.hc[i, 1], d.hc[i, 2] = m * x0, m * x1, m * x2
        xx = x0 * x0 + x1 * x1 + x2 * x2
        for a in range(3):
            xa = x0 if a == 0 else (x1 if a == 1 else x2)
            for b in range(3):
                xb = x0 if b == 0 else (x1 if b == 1 else x2)
                d.Ic[i, a, b] = d.Jw[i, a, b] + m * ((xx if a == b else 0.0) - xa * xb)
    for i in range(n - 1, 0, -1):  # accumulate children into parents
        p = tree.parent[i]
        if p >= 0:
            d.mc[p] += d.mc[i]
            for a in range(3):
                d.hc[p, a] += d.hc[i, a]
                for b in range(3):
                    d.Ic[p, a, b] += d.Ic[i, a, b]
    for j in range(n):
        u0, u1, u2 = d.u[j, 0], d.u[j, 1], d.u[j, 2]
        s0, s1, s2 = d.o[j, 0] - d.ref[0], d.o[j, 1] - d.ref[1], d.o[j, 2] - d.ref[2]
        m, h0, h1, h2 = d.mc[j], d.hc[j, 0], d.hc[j, 1], d.hc[j, 2]
        if tree.jtype[j] == PRISMATIC:
            f0, f1, f2 = m * u0, m * u1, m * u2
            n0, n1, n2 = _cross(h0, h1, h2, u0, u1, u2)
        else:
            f0, f1, f2 = _cross(u0, u1, u2, h0 - m * s0, h1 - m * s1, h2 - m * s2)
            us0, us1, us2 = _cross(u0, u1, u2, s0, s1, s2)
            k0, k1, k2 = _cross(h0, h1, h2, us0, us1, us2)
            n0 = d.Ic[j, 0, 0] * u0 + d.Ic[j, 0, 1] * u1 + d.Ic[j, 0, 2] * u2 - k0
            n1 = d.Ic[j, 1, 0] * u0 + d.Ic[j, 1, 1] * u1 + d.Ic[j, 1, 2] * u2 - k1
            n2 = d.Ic[j, 2, 0] * u0 + d.Ic[j, 2, 1] * u1 + d.Ic[j, 2, 2] * u2 - k2
        k = j
        while k >= 0:  # j and its ancestors
            w0, w1, w2 = d.u[k, 0], d.u[k, 1], d.u[k, 2]
            if tree.jtype[k] == PRISMATIC:
                val = w0 * f0 + w1 * f1 + w2 * f2
            else:
                sk0, sk1, sk2 = d.o[k, 0] - d.ref[0], d.o[k, 1] - d.ref[1], d.o[k, 2] - d.ref[2]
                c0, c1, c2 = _cross(sk0, sk1, sk2, f0, f1, f2)
                val = w0 * (n0 - c0) + w1 * (n1 - c1) + w2 * (n2 - c2)
            d.Mhat[k, j] = val
            d.Mhat[j, k] = val
            k = tree.parent[k]


@njit(cache=True)
def generalized_forces(tree, d, f_app, n_app, gravity, q_joint):
    """Lhat = B^T (F - M Bdot qdot) + Q_joint.

    f_app (N,3): applied force at each body's centre of mass (world, N); n_app (N,3): applied couple (N m);
    gravity (3,): acceleration of gravity (m/s^2, e.g. (0, 0, -g)); q_joint (N,): generalized forces applied
    directly on the joint coordinates (springs, dampers, stops acting across a joint). Needs
    forward_kinematics, velocity_product_accelerations and generalized_mass_matrix (for the point O) first.
    """
    n = tree.parent.shape[0]
    for i in range(n):
        m = tree.mass[i]
        F0 = f_app[i, 0] + m * (gravity[0] - d.a0_c[i, 0])
        F1 = f_app[i, 1] + m * (gravity[1] - d.a0_c[i, 1])
        F2 = f_app[i, 2] + m * (gravity[2] - d.a0_c[i, 2])
        w0, w1, w2 = d.omega[i, 0], d.omega[i, 1], d.omega[i, 2]
        Jw0 = d.Jw[i, 0, 0] * w0 + d.Jw[i, 0, 1] * w1 + d.Jw[i, 0, 2] * w2
        Jw1 = d.Jw[i, 1, 0] * w0 + d.Jw[i, 1, 1] * w1 + d.Jw[i, 1, 2] * w2
        Jw2 = d.Jw[i, 2, 0] * w0 + d.Jw[i, 2, 1] * w1 + d.Jw[i, 2, 2] * w2
        g0, g1, g2 = _cross(w0, w1, w2, Jw0, Jw1, Jw2)
        al0, al1, al2 = d.alpha0[i, 0], d.alpha0[i, 1], d.alpha0[i, 2]
        Ja0 = d.Jw[i, 0, 0] * al0 + d.Jw[i, 0, 1] * al1 + d.Jw[i, 0, 2] * al2
        Ja1 = d.Jw[i, 1, 0] * al0 + d.Jw[i, 1, 1] * al1 + d.Jw[i, 1, 2] * al2
        Ja2 = d.Jw[i, 2, 0] * al0 + d.Jw[i, 2, 1] * al1 + d.Jw[i, 2, 2] * al2
        x0, x1, x2 = d.c[i, 0] - d.ref[0], d.c[i, 1] - d.ref[1], d.c[i, 2] - d.ref[2]
        cf0, cf1, cf2 = _cross(x0, x1, x2, F0, F1, F2)
        d.Fc[i, 0], d.Fc[i, 1], d.Fc[i, 2] = F0, F1, F2
        d.Nc[i, 0] = n_app[i, 0] - g0 - Ja0 + cf0
        d.Nc[i, 1] = n_app[i, 1] - g1 - Ja1 + cf1
        d.Nc[i, 2] = n_app[i, 2] - g2 - Ja2 + cf2
    for i in range(n - 1, 0, -1):
        p = tree.parent[i]
        if p >= 0:
            for a in range(3):
                d.Fc[p, a] += d.Fc[i, a]
                d.Nc[p, a] += d.Nc[i, a]
    for j in range(n):
        u0, u1, u2 = d.u[j, 0], d.u[j, 1], d.u[j, 2]
        F0, F1, F2 = d.Fc[j, 0], d.Fc[j, 1], d.Fc[j, 2]
        if tree.jtype[j] == PRISMATIC:
            val = u0 * F0 + u1 * F1 + u2 * F2
        else:
            s0, s1, s2 = d.o[j, 0] - d.ref[0], d.o[j, 1] - d.ref[1], d.o[j, 2] - d.ref[2]
            c0, c1, c2 = _cross(s0, s1, s2, F0, F1, F2)
            val = u0 * (d.Nc[j, 0] - c0) + u1 * (d.Nc[j, 1] - c1) + u2 * (d.Nc[j, 2] - c2)
        d.Lhat[j] = val + q_joint[j]


@njit(cache=True)
def driven_solve(d, driven, gamma, qddot, lam):
    """Solve Mhat qddot = Lhat + E_D lambda with qddot_D = gamma (module docstring).

    driven (K,) int64: 1 where the coordinate is driven; gamma (K,): its prescribed acceleration (ignored
    elsewhere). Writes qddot (K,) and lam (K,) (zero on free coordinates). Cholesky on the free block.
    """
    n = d.Lhat.shape[0]
    nf = 0
    nd = 0
    for j in range(n):
        if driven[j]:
            d.driven_idx[nd] = j
            nd += 1
        else:
            d.free_idx[nf] = j
            nf += 1
    # rhs_F = Lhat_F - Mhat_FD gamma
    for a in range(nf):
        i = d.free_idx[a]
        s = d.Lhat[i]
        for b in range(nd):
            j = d.driven_idx[b]
            s -= d.Mhat[i, j] * gamma[j]
        d.rhs[a] = s
        for b in range(a + 1):
            d.Mff[a, b] = d.Mhat[i, d.free_idx[b]]
    # Cholesky in place (lower triangle of Mff)
    for a in range(nf):
        s = d.Mff[a, a]
        for k in range(a):
            s -= d.Mff[a, k] * d.Mff[a, k]
        if s <= 0.0:
            s = 1e-300  # singular free block: caller sees non-finite accelerations
        s = math.sqrt(s)
        d.Mff[a, a] = s
        for b in range(a + 1, nf):
            t = d.Mhat[d.free_idx[b], d.free_idx[a]]
            for k in range(a):
                t -= d.Mff[b, k] * d.Mff[a, k]
            d.Mff[b, a] = t / s
    # forward and back substitution
    for a in range(nf):
        s = d.rhs[a]
        for k in range(a):
            s -= d.Mff[a, k] * d.rhs[k]
        d.rhs[a] = s / d.Mff[a, a]
    for a in range(nf - 1, -1, -1):
        s = d.rhs[a]
        for k in range(a + 1, nf):
            s -= d.Mff[k, a] * d.rhs[k]
        d.rhs[a] = s / d.Mff[a, a]
    for a in range(nf):
        qddot[d.free_idx[a]] = d.rhs[a]
        lam[d.free_idx[a]] = 0.0
    for b in range(nd):
        qddot[d.driven_idx[b]] = gamma[d.driven_idx[b]]
    for b in range(nd):
        j = d.driven_idx[b]
        s = -d.Lhat[j]
        for k in range(n):
            s += d.Mhat[j, k] * qddot[k]
        lam[j] = s


@njit(cache=True)
def velocity_transformation_matrix(tree, d, B):
    """The dense B (6N x K) of the module docstring, rows (cdot_i, omega_i) per body: the literal form, for
    inspection and tests (the hot path never forms it). Needs forward_kinematics first."""
    n = tree.parent.shape[0]
    for r in range(6 * n):
        for j in range(n):
            B[r, j] = 0.0
    for i in range(n):
        j = i
        while j >= 0:
            u0, u1, u2 = d.u[j, 0], d.u[j, 1], d.u[j, 2]
            if tree.jtype[j] == PRISMATIC:
                B[6 * i, j], B[6 * i + 1, j], B[6 * i + 2, j] = u0, u1, u2
            else:
                c0, c1, c2 = _cross(u0, u1, u2, d.c[i, 0] - d.o[j, 0], d.c[i, 1] - d.o[j, 1], d.c[i, 2] - d.o[j, 2])
                B[6 * i, j], B[6 * i + 1, j], B[6 * i + 2, j] = c0, c1, c2
                B[6 * i + 3, j], B[6 * i + 4, j], B[6 * i + 5, j] = u0, u1, u2
            j = tree.parent[j]


@njit(cache=True)
def point_velocity(d, body, r_world, out):
    """Velocity (world) of the body-fixed point at world position r_world: v_c + omega x (r - c)."""
    c0, c1, c2 = _cross(d.omega[body, 0], d.omega[body, 1], d.omega[body, 2],
                        r_world[0] - d.c[body, 0], r_world[1] - d.c[body, 1], r_world[2] - d.c[body, 2])
    out[0] = d.v_c[body, 0] + c0
    out[1] = d.v_c[body, 1] + c1
    out[2] = d.v_c[body, 2] + c2


@njit(cache=True)
def kinetic_energy(tree, d):
    """T = sum 1/2 m v_c^2 + 1/2 omega . J omega (J)."""
    n = tree.parent.shape[0]
    t = 0.0
    for i in range(n):
        v2 = d.v_c[i, 0] ** 2 + d.v_c[i, 1] ** 2 + d.v_c[i, 2] ** 2
        w = d.omega[i]
        jw = 0.0
        for a in range(3):
            for b in range(3):
                jw += w[a] * d.Jw[i, a, b] * w[b]
        t += 0.5 * tree.mass[i] * v2 + 0.5 * jw
    return t


@njit(cache=True)
def potential_energy(tree, d, gravity):
    """V = - sum m_i g . c_i (J)."""
    n = tree.parent.shape[0]
    v = 0.0
    for i in range(n):
        v -= tree.mass[i] * (gravity[0] * d.c[i, 0] + gravity[1] * d.c[i, 1] + gravity[2] * d.c[i, 2])
    return v
