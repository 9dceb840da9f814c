"""The same tree in ABSOLUTE coordinates: Newton-Euler with joint constraints and Lagrange multipliers.

This is the formulation AIAA 92-0487 section 2.1.1 contrasts joint coordinates with (Nikravesh 1988,
*Computer-Aided Analysis of Mechanical Systems*, ch. 11-13): every body is free, with its own six velocities,
and the joints are algebraic constraints. It exists to check the joint-coordinate engine and to measure the
paper's efficiency claim (benchmarks/bench_absolute.py, docs/performance.md); the simulator does not use it.

Unknowns, per body i (world axes): vdot_i = (cddot_i, alpha_i), centre-of-mass acceleration and angular
acceleration, 6N in all. Positions, orientations and velocities (c_i, R_i, cdot_i, omega_i) are the state of
the absolute formulation; here they are taken from our forward kinematics (kernels.forward_kinematics), so both
formulations are evaluated at the same state.

    [ M    Phi^T ] [ vdot   ]   [ F       ]      M   = blockdiag(m_i I3, J_i)          (J_i in world axes)
    [ Phi  0     ] [ lambda ] = [ gamma_c ]      F_i = (f_i + m_i g,  n_i - omega_i x J_i omega_i)

Constraints of joint i between parent p (or ground) and body i, at the joint point P = o_i (fixed in body i;
for a revolute joint fixed in p too), u the world joint axis, s_i = P - c_i, s_p = P - c_p, w_rel = omega_i -
omega_p, v_rel = (cdot_i + omega_i x s_i) - (cdot_p + omega_p x s_p), and
dq = omega_i x (omega_i x s_i) - omega_p x (omega_p x s_p):

    translational row along e:  e.(cddot_i + alpha_i x s_i - cddot_p - alpha_p x s_p)
                                    = -e.dq - 2 (omega_p x e).v_rel           (2nd term only if e moves with p)
    rotational row along a:     a.(alpha_i - alpha_p) = -(omega_p x a).w_rel   (0 along the world axes)

    revolute  (5): translational along world X, Y, Z (point coincidence) + rotational along h1, h2 (normal
                   to u: no relative rotation except about u)
    prismatic (5): rotational along world X, Y, Z (no relative rotation) + translational along h1, h2
                   (no relative translation normal to u)
    driven    (+1): rotational (revolute) or translational (prismatic) row along u, right side + gamma_j

(h1, h2 any orthonormal pair normal to u: since w_rel and v_rel are parallel to u, the right-hand sides only
need h.u = 0.) Joint loads Q_joint act as an equal and opposite couple tau u (revolute) or force tau u at P
(prismatic) on body i and its parent.

Joint accelerations from the body accelerations (projection on the known axes):

    revolute:  qddot_j = u.(alpha_i - alpha_p)
    prismatic: qddot_j = u.(a_P,i - a_P,p)  (acceleration of P in i minus that of the coincident point of p)

Multipliers: the driving row of joint j enters the body equations as -Phi^T lambda, i.e. -lambda_j times the
unit actuator load, so the generalized actuator force of the joint-coordinate engine (positive pushing q_j
positive) is -lambda_j (the paper's sign, docs/multibody.md).

Two solvers of the same augmented system:

* ``absolute_solve_dense``: the system as written, assembled dense ((6N + 5N + n_driven)^2) and solved by LU
  with partial pivoting (allocation-free, compiled). M is singular (the massless carriage), so the textbook
  Schur complement Phi M^-1 Phi^T is not available without modifying the tree.
* ``absolute_solve_tree``: the sparse structure exploited. Each node = body i with the rows of its own joint
  i (6 + 5 or 6 unknowns, an 11x11 or 12x12 symmetric indefinite block); the nodes form the body tree, so
  eliminating leaves first (Baraff 1996, "Linear-time dynamics using Lagrange multipliers") produces no
  fill-in: each child adds Jp^T S^-1 Jp to its parent's 6x6 mass block. O(N). A node is eliminated through
  the Schur complement S = C A^-1 C^T (Cholesky of the 6x6 body block A and of the 5x5 or 6x6 S); when A is
  singular (the massless carriage) the whole node block is factored by LU with pivoting instead. Grouping
  body and joint keeps every node block invertible (the carriage is non-singular together with the rows of
  its ground joint), which the classic alternation of body-only and joint-only nodes is not.

Units SI throughout.
"""

from __future__ import annotations

from collections import namedtuple

import numpy as np
from numba import njit

from . import kernels as K
from .kernels import _cross
from .tree import STANDARD_GRAVITY, TreeModel

PRISMATIC = 1

AbsoluteData = namedtuple(
    "AbsoluteData",
    [
        "nrow", "Jc", "Jp", "gc", "F",  # constraint blocks (rows of joint i on body i / on its parent), forces
        "Kb", "piv", "XT", "y",  # tree solve: node blocks, pivots, X^T = (K^-1 [0; Jp])^T, solved rhs
        "L", "S", "V", "W",  # tree solve: scratch of the per-node Schur complement
        "vdot", "lam",  # results: body accelerations (cddot, alpha), multipliers per joint row
        "off", "A", "b", "pivd",  # dense solve
    ],
)


def make_absolute_data(n: int, dense: bool = True) -> AbsoluteData:
    """Work block for a tree of n bodies (allocated once). The dense matrix is (12 n)^2 when ``dense``."""
    nmax = 12 * n if dense else 1
    return AbsoluteData(
        nrow=np.zeros(n, np.int64), Jc=np.zeros((n, 6, 6)), Jp=np.zeros((n, 6, 6)), gc=np.zeros((n, 6)),
        F=np.zeros((n, 6)),
        Kb=np.zeros((n, 12, 12)), piv=np.zeros((n, 12), np.int64), XT=np.zeros((n, 6, 12)), y=np.zeros((n, 12)),
        L=np.zeros((6, 6)), S=np.zeros((6, 6)), V=np.zeros((6, 7)), W=np.zeros((6, 7)),
        vdot=np.zeros((n, 6)), lam=np.zeros((n, 6)),
        off=np.zeros(n, np.int64), A=np.zeros((nmax, nmax)), b=np.zeros(nmax), pivd=np.zeros(nmax, np.int64),
    )


@njit(cache=True)
def _perp_pair(u0, u1, u2):
    """An orthonormal pair normal to the unit vector u."""
    if abs(u0) < 0.9:
        a0, a1, a2 = _cross(u0, u1, u2, 1.0, 0.0, 0.0)
    else:
        a0, a1, a2 = _cross(u0, u1, u2, 0.0, 1.0, 0.0)
    s = 1.0 / (a0 * a0 + a1 * a1 + a2 * a2) ** 0.5
    a0, a1, a2 = a0 * s, a1 * s, a2 * s
    b0, b1, b2 = _cross(u0, u1, u2, a0, a1, a2)
    return a0, a1, a2, b0, b1, b2


@njit(cache=True)
def _trans_row(Jc, Jp, gc, i, r, e0, e1, e2, s_i, s_p, dq, vr, wp, moving):
    """Translational constraint row r of joint i along e (module docstring)."""
    Jc[i, r, 0], Jc[i, r, 1], Jc[i, r, 2] = e0, e1, e2
    Jc[i, r, 3], Jc[i, r, 4], Jc[i, r, 5] = _cross(s_i[0], s_i[1], s_i[2], e0, e1, e2)
    Jp[i, r, 0], Jp[i, r, 1], Jp[i, r, 2] = -e0, -e1, -e2
    c0, c1, c2 = _cross(s_p[0], s_p[1], s_p[2], e0, e1, e2)
    Jp[i, r, 3], Jp[i, r, 4], Jp[i, r, 5] = -c0, -c1, -c2
    g = -(e0 * dq[0] + e1 * dq[1] + e2 * dq[2])
    if moving:
        k0, k1, k2 = _cross(wp[0], wp[1], wp[2], e0, e1, e2)
        g -= 2.0 * (k0 * vr[0] + k1 * vr[1] + k2 * vr[2])
    gc[i, r] = g


@njit(cache=True)
def _rot_row(Jc, Jp, gc, i, r, a0, a1, a2, wr, wp, moving):
    """Rotational constraint row r of joint i along a (module docstring)."""
    Jc[i, r, 3], Jc[i, r, 4], Jc[i, r, 5] = a0, a1, a2
    Jp[i, r, 3], Jp[i, r, 4], Jp[i, r, 5] = -a0, -a1, -a2
    g = 0.0
    if moving:
        k0, k1, k2 = _cross(wp[0], wp[1], wp[2], a0, a1, a2)
        g = -(k0 * wr[0] + k1 * wr[1] + k2 * wr[2])
    gc[i, r] = g


@njit(cache=True)
def absolute_constraints(tree, d, driven, gamma, f_app, n_app, gravity, q_joint, ad):
    """Body forces F, constraint Jacobian blocks and their velocity terms gamma_c, for the state in d (after
    kernels.forward_kinematics). Arguments as kernels.generalized_forces / driven_solve."""
    n = tree.parent.shape[0]
    Jc, Jp, gc = ad.Jc, ad.Jp, ad.gc
    for i in range(n):
        m = tree.mass[i]
        w0, w1, w2 = d.omega[i, 0], d.omega[i, 1], d.omega[i, 2]
        h0 = d.Jw[i, 0, 0] * w0 + d.Jw[i, 0, 1] * w1 + d.Jw[i, 0, 2] * w2
        h1 = d.Jw[i, 1, 0] * w0 + d.Jw[i, 1, 1] * w1 + d.Jw[i, 1, 2] * w2
        h2 = d.Jw[i, 2, 0] * w0 + d.Jw[i, 2, 1] * w1 + d.Jw[i, 2, 2] * w2
        g0, g1, g2 = _cross(w0, w1, w2, h0, h1, h2)
        for a in range(3):
            ad.F[i, a] = f_app[i, a] + m * gravity[a]
        ad.F[i, 3] = n_app[i, 0] - g0
        ad.F[i, 4] = n_app[i, 1] - g1
        ad.F[i, 5] = n_app[i, 2] - g2
    for i in range(n):
        p = tree.parent[i]
        u0, u1, u2 = d.u[i, 0], d.u[i, 1], d.u[i, 2]
        P0, P1, P2 = d.o[i, 0], d.o[i, 1], d.o[i, 2]
        si = (P0 - d.c[i, 0], P1 - d.c[i, 1], P2 - d.c[i, 2])
        wi = (d.omega[i, 0], d.omega[i, 1], d.omega[i, 2])
        k0, k1, k2 = _cross(wi[0], wi[1], wi[2], si[0], si[1], si[2])
        vPi = (d.v_c[i, 0] + k0, d.v_c[i, 1] + k1, d.v_c[i, 2] + k2)
        qi = _cross(wi[0], wi[1], wi[2], k0, k1, k2)
        if p >= 0:
            sp = (P0 - d.c[p, 0], P1 - d.c[p, 1], P2 - d.c[p, 2])
            wp = (d.omega[p, 0], d.omega[p, 1], d.omega[p, 2])
            k0, k1, k2 = _cross(wp[0], wp[1], wp[2], sp[0], sp[1], sp[2])
            vPp = (d.v_c[p, 0] + k0, d.v_c[p, 1] + k1, d.v_c[p, 2] + k2)
            qp = _cross(wp[0], wp[1], wp[2], k0, k1, k2)
        else:
            sp = (0.0, 0.0, 0.0)
            wp = (0.0, 0.0, 0.0)
            vPp = (0.0, 0.0, 0.0)
            qp = (0.0, 0.0, 0.0)
        wr = (wi[0] - wp[0], wi[1] - wp[1], wi[2] - wp[2])
        vr = (vPi[0] - vPp[0], vPi[1] - vPp[1], vPi[2] - vPp[2])
        dq = (qi[0] - qp[0], qi[1] - qp[1], qi[2] - qp[2])
        for r in range(6):
            for b in range(6):
                ad.Jc[i, r, b] = 0.0
                ad.Jp[i, r, b] = 0.0
        a0, a1, a2, b0, b1, b2 = _perp_pair(u0, u1, u2)
        if tree.jtype[i] == PRISMATIC:
            _rot_row(Jc, Jp, gc, i, 0, 1.0, 0.0, 0.0, wr, wp, False)
            _rot_row(Jc, Jp, gc, i, 1, 0.0, 1.0, 0.0, wr, wp, False)
            _rot_row(Jc, Jp, gc, i, 2, 0.0, 0.0, 1.0, wr, wp, False)
            _trans_row(Jc, Jp, gc, i, 3, a0, a1, a2, si, sp, dq, vr, wp, True)
            _trans_row(Jc, Jp, gc, i, 4, b0, b1, b2, si, sp, dq, vr, wp, True)
            if driven[i]:
                _trans_row(Jc, Jp, gc, i, 5, u0, u1, u2, si, sp, dq, vr, wp, True)
        else:
            _trans_row(Jc, Jp, gc, i, 0, 1.0, 0.0, 0.0, si, sp, dq, vr, wp, False)
            _trans_row(Jc, Jp, gc, i, 1, 0.0, 1.0, 0.0, si, sp, dq, vr, wp, False)
            _trans_row(Jc, Jp, gc, i, 2, 0.0, 0.0, 1.0, si, sp, dq, vr, wp, False)
            _rot_row(Jc, Jp, gc, i, 3, a0, a1, a2, wr, wp, True)
            _rot_row(Jc, Jp, gc, i, 4, b0, b1, b2, wr, wp, True)
            if driven[i]:
                _rot_row(Jc, Jp, gc, i, 5, u0, u1, u2, wr, wp, True)
        if driven[i]:
            ad.gc[i, 5] += gamma[i]
            ad.nrow[i] = 6
        else:
            ad.nrow[i] = 5
        # loads across the joint: +tau on body i, -tau on the parent
        tau = q_joint[i]
        if tau != 0.0:
            t0, t1, t2 = tau * u0, tau * u1, tau * u2
            if tree.jtype[i] == PRISMATIC:
                c0, c1, c2 = _cross(si[0], si[1], si[2], t0, t1, t2)
                ad.F[i, 0] += t0
                ad.F[i, 1] += t1
                ad.F[i, 2] += t2
                ad.F[i, 3] += c0
                ad.F[i, 4] += c1
                ad.F[i, 5] += c2
                if p >= 0:
                    c0, c1, c2 = _cross(sp[0], sp[1], sp[2], t0, t1, t2)
                    ad.F[p, 0] -= t0
                    ad.F[p, 1] -= t1
                    ad.F[p, 2] -= t2
                    ad.F[p, 3] -= c0
                    ad.F[p, 4] -= c1
                    ad.F[p, 5] -= c2
            else:
                ad.F[i, 3] += t0
                ad.F[i, 4] += t1
                ad.F[i, 5] += t2
                if p >= 0:
                    ad.F[p, 3] -= t0
                    ad.F[p, 4] -= t1
                    ad.F[p, 5] -= t2


@njit(cache=True)
def _lu_factor(A, n, piv):
    """In-place LU with partial pivoting of A[:n, :n] (row interchanges in piv, LAPACK getrf order)."""
    for k in range(n):
        p = k
        amax = abs(A[k, k])
        for r in range(k + 1, n):
            v = abs(A[r, k])
            if v > amax:
                amax = v
                p = r
        piv[k] = p
        if p != k:
            for c in range(n):
                t = A[k, c]
                A[k, c] = A[p, c]
                A[p, c] = t
        akk = A[k, k]
        if akk == 0.0:
            akk = 1e-300  # singular: caller sees non-finite results
            A[k, k] = akk
        inv = 1.0 / akk
        for r in range(k + 1, n):
            lrk = A[r, k] * inv
            A[r, k] = lrk
            for c in range(k + 1, n):
                A[r, c] -= lrk * A[k, c]


@njit(cache=True)
def _lu_solve(A, n, piv, b):
    """Solve with the factors of _lu_factor, b[:n] overwritten."""
    for k in range(n):
        p = piv[k]
        if p != k:
            t = b[k]
            b[k] = b[p]
            b[p] = t
    for r in range(n):
        s = b[r]
        for c in range(r):
            s -= A[r, c] * b[c]
        b[r] = s
    for r in range(n - 1, -1, -1):
        s = b[r]
        for c in range(r + 1, n):
            s -= A[r, c] * b[c]
        b[r] = s / A[r, r]


@njit(cache=True)
def _chol(A, n, tol):
    """In-place Cholesky (lower) of A[:n, :n], the diagonal holding the reciprocals of L's diagonal; False
    if a pivot falls below tol times the largest diagonal entry."""
    dmax = 0.0
    for a in range(n):
        dmax = max(dmax, A[a, a])
    if dmax <= 0.0:
        return False
    for a in range(n):
        s = A[a, a]
        for k in range(a):
            s -= A[a, k] * A[a, k]
        if s <= tol * dmax:
            return False
        s = 1.0 / s ** 0.5
        A[a, a] = s
        for b in range(a + 1, n):
            t = A[b, a]
            for k in range(a):
                t -= A[b, k] * A[a, k]
            A[b, a] = t * s
    return True


@njit(cache=True)
def _chol_solve(L, n, X, m):
    """Solve L L^T Y = X[:n, :m] in place for m right-hand sides at once (L from _chol)."""
    for a in range(n):
        for k in range(a):
            lak = L[a, k]
            for j in range(m):
                X[a, j] -= lak * X[k, j]
        da = L[a, a]
        for j in range(m):
            X[a, j] *= da
    for a in range(n - 1, -1, -1):
        for k in range(a + 1, n):
            lka = L[k, a]
            for j in range(m):
                X[a, j] -= lka * X[k, j]
        da = L[a, a]
        for j in range(m):
            X[a, j] *= da


@njit(cache=True)
def _node_schur(Kb, Jc, Jp, y, XT, L, S, V, W, i, c, p):
    """Eliminate node i = [A C^T; C 0] (A its 6x6 body block with the children's updates, C = Jc) through
    the Schur complement S = C A^-1 C^T: y_lam = S^-1 (C A^-1 F - g), y_v = A^-1 F - G y_lam with
    G = A^-1 C^T, and X = K^-1 [0; Jp] = [G W; -W], W = S^-1 Jp. False (nothing written) when A is not
    safely positive definite; the caller then uses LU on the whole block."""
    for a in range(6):
        for b in range(a + 1):
            L[a, b] = Kb[i, a, b]
    if not _chol(L, 6, 1e-10):
        return False
    # V = A^-1 [C^T | F] = [G | t]
    for a in range(6):
        for r in range(c):
            V[a, r] = Jc[i, r, a]
        V[a, c] = y[i, a]
    _chol_solve(L, 6, V, c + 1)
    # S = C G;  S^-1 [C t - g | Jp] = [y_lam | W]  (the W part only below a parent)
    for r1 in range(c):
        for r2 in range(r1 + 1):
            v = 0.0
            for a in range(6):
                v += Jc[i, r1, a] * V[a, r2]
            S[r1, r2] = v
        v = -y[i, 6 + r1]
        for a in range(6):
            v += Jc[i, r1, a] * V[a, c]
        W[r1, 0] = v
        for b in range(6):
            W[r1, 1 + b] = Jp[i, r1, b]
    if not _chol(S, c, 1e-14):
        return False
    _chol_solve(S, c, W, 7 if p >= 0 else 1)
    for a in range(6):
        v = V[a, c]
        for r in range(c):
            v -= V[a, r] * W[r, 0]
        y[i, a] = v
    for r in range(c):
        y[i, 6 + r] = W[r, 0]
    if p >= 0:
        for b in range(6):
            for r in range(c):
                XT[i, b, 6 + r] = -W[r, 1 + b]
            for a in range(6):
                v = 0.0
                for r in range(c):
                    v += V[a, r] * W[r, 1 + b]
                XT[i, b, a] = v
    return True


@njit(cache=True)
def absolute_solve_tree(tree, d, ad):
    """Solve the augmented system by leaves-first elimination of (body + own joint) nodes (module docstring).
    Writes ad.vdot and ad.lam. Needs absolute_constraints first."""
    n = tree.parent.shape[0]
    for i in range(n):
        c = ad.nrow[i]
        s = 6 + c
        Kb = ad.Kb[i]
        for a in range(s):
            for b in range(s):
                Kb[a, b] = 0.0
        m = tree.mass[i]
        Kb[0, 0] = m
        Kb[1, 1] = m
        Kb[2, 2] = m
        for a in range(3):
            for b in range(3):
                Kb[3 + a, 3 + b] = d.Jw[i, a, b]
        for r in range(c):
            for b in range(6):
                Kb[6 + r, b] = ad.Jc[i, r, b]
                Kb[b, 6 + r] = ad.Jc[i, r, b]
        for a in range(6):
            ad.y[i, a] = ad.F[i, a]
        for r in range(c):
            ad.y[i, 6 + r] = ad.gc[i, r]
    for i in range(n - 1, -1, -1):  # children before parents
        c = ad.nrow[i]
        s = 6 + c
        p = tree.parent[i]
        if not _node_schur(ad.Kb, ad.Jc, ad.Jp, ad.y, ad.XT, ad.L, ad.S, ad.V, ad.W, i, c, p):
            # body block not positive definite (the massless carriage): LU of the whole node block
            Kb = ad.Kb[i]
            piv = ad.piv[i]
            _lu_factor(Kb, s, piv)
            _lu_solve(Kb, s, piv, ad.y[i])
            if p >= 0:
                for b in range(6):
                    xt = ad.XT[i, b]
                    for a in range(6):
                        xt[a] = 0.0
                    for r in range(c):
                        xt[6 + r] = ad.Jp[i, r, b]
                    _lu_solve(Kb, s, piv, xt)
        if p >= 0:
            # parent's body block and right side: -= Jp^T X_lambda, Jp^T y_lambda
            for a in range(6):
                for b in range(6):
                    t = 0.0
                    for r in range(c):
                        t += ad.Jp[i, r, a] * ad.XT[i, b, 6 + r]
                    ad.Kb[p, a, b] -= t
                t = 0.0
                for r in range(c):
                    t += ad.Jp[i, r, a] * ad.y[i, 6 + r]
                ad.y[p, a] -= t
    for i in range(n):  # parents before children: x_i = y_i - X_i vdot_p
        c = ad.nrow[i]
        p = tree.parent[i]
        for k in range(6 + c):
            t = ad.y[i, k]
            if p >= 0:
                for b in range(6):
                    t -= ad.XT[i, b, k] * ad.vdot[p, b]
            if k < 6:
                ad.vdot[i, k] = t
            else:
                ad.lam[i, k - 6] = t


@njit(cache=True)
def absolute_assemble_dense(tree, d, ad):
    """Assemble [M Phi^T; Phi 0] in ad.A and [F; gamma_c] in ad.b; returns the order 6N + sum(nrow).
    Needs absolute_constraints first."""
    n = tree.parent.shape[0]
    na = 6 * n
    for i in range(n):
        ad.off[i] = na
        na += ad.nrow[i]
    A = ad.A
    b = ad.b
    for r in range(na):
        for c in range(na):
            A[r, c] = 0.0
    for i in range(n):
        m = tree.mass[i]
        A[6 * i, 6 * i] = m
        A[6 * i + 1, 6 * i + 1] = m
        A[6 * i + 2, 6 * i + 2] = m
        for a in range(3):
            for c in range(3):
                A[6 * i + 3 + a, 6 * i + 3 + c] = d.Jw[i, a, c]
        for a in range(6):
            b[6 * i + a] = ad.F[i, a]
    for i in range(n):
        p = tree.parent[i]
        for r in range(ad.nrow[i]):
            row = ad.off[i] + r
            b[row] = ad.gc[i, r]
            for c in range(6):
                A[row, 6 * i + c] = ad.Jc[i, r, c]
                A[6 * i + c, row] = ad.Jc[i, r, c]
                if p >= 0:
                    A[row, 6 * p + c] = ad.Jp[i, r, c]
                    A[6 * p + c, row] = ad.Jp[i, r, c]
    return na


@njit(cache=True)
def absolute_solve_dense(tree, d, ad):
    """Assemble the augmented system dense and solve it by LU with partial pivoting (no use of its
    sparsity). Writes ad.vdot and ad.lam. Needs absolute_constraints first."""
    n = tree.parent.shape[0]
    na = absolute_assemble_dense(tree, d, ad)
    b = ad.b
    _lu_factor(ad.A, na, ad.pivd)
    _lu_solve(ad.A, na, ad.pivd, b)
    for i in range(n):
        for a in range(6):
            ad.vdot[i, a] = b[6 * i + a]
        for r in range(ad.nrow[i]):
            ad.lam[i, r] = b[ad.off[i] + r]


@njit(cache=True)
def absolute_joint_accelerations(tree, d, ad, qddot, lam):
    """Joint accelerations from the body accelerations (projection on the joint axes) and the actuator force
    of each driven joint in the joint-coordinate sign convention (-lambda of its driving row)."""
    n = tree.parent.shape[0]
    for i in range(n):
        p = tree.parent[i]
        u0, u1, u2 = d.u[i, 0], d.u[i, 1], d.u[i, 2]
        if tree.jtype[i] == PRISMATIC:
            # a_P = cddot + alpha x s + omega x (omega x s), body i minus parent, at P = o_i
            acc = 0.0
            for side in range(2):
                j = i if side == 0 else p
                if j < 0:
                    continue
                s0, s1, s2 = d.o[i, 0] - d.c[j, 0], d.o[i, 1] - d.c[j, 1], d.o[i, 2] - d.c[j, 2]
                w0, w1, w2 = d.omega[j, 0], d.omega[j, 1], d.omega[j, 2]
                t0, t1, t2 = _cross(ad.vdot[j, 3], ad.vdot[j, 4], ad.vdot[j, 5], s0, s1, s2)
                k0, k1, k2 = _cross(w0, w1, w2, s0, s1, s2)
                k0, k1, k2 = _cross(w0, w1, w2, k0, k1, k2)
                ap = (u0 * (ad.vdot[j, 0] + t0 + k0) + u1 * (ad.vdot[j, 1] + t1 + k1)
                      + u2 * (ad.vdot[j, 2] + t2 + k2))
                acc += ap if side == 0 else -ap
            qddot[i] = acc
        else:
            acc = u0 * ad.vdot[i, 3] + u1 * ad.vdot[i, 4] + u2 * ad.vdot[i, 5]
            if p >= 0:
                acc -= u0 * ad.vdot[p, 3] + u1 * ad.vdot[p, 4] + u2 * ad.vdot[p, 5]
            qddot[i] = acc
        lam[i] = -ad.lam[i, 5] if ad.nrow[i] == 6 else 0.0


class AbsoluteSystem:
    """Python API (allocating, for tests and inspection) of the absolute-coordinate formulation."""

    def __init__(self, tree: TreeModel, gravity=STANDARD_GRAVITY):
        self.tree = tree
        self.n = len(tree.parent)
        self.data = K.make_data(self.n)
        self.adata = make_absolute_data(self.n)
        self.gravity = np.asarray(gravity, float)

    def solve(self, q, qdot, driven=None, gamma=None, f_app=None, n_app=None, q_joint=None, method="tree"):
        """dict(qddot, lam (joint convention), vdot (N,6: cddot, alpha), lam_rows (N,6), nrow)."""
        n = self.n
        z = np.zeros((n, 3))
        K.forward_kinematics(self.tree, np.ascontiguousarray(q, float), np.ascontiguousarray(qdot, float),
                             self.data)
        drv = np.zeros(n, np.int64) if driven is None else np.asarray(driven, np.int64)
        gam = np.zeros(n) if gamma is None else np.asarray(gamma, float)
        absolute_constraints(self.tree, self.data, drv, gam,
                             z if f_app is None else np.asarray(f_app, float),
                             z if n_app is None else np.asarray(n_app, float), self.gravity,
                             np.zeros(n) if q_joint is None else np.asarray(q_joint, float), self.adata)
        if method == "tree":
            absolute_solve_tree(self.tree, self.data, self.adata)
        elif method == "dense":
            absolute_solve_dense(self.tree, self.data, self.adata)
        else:
            raise ValueError(f"method must be 'tree' or 'dense', got {method!r}")
        qdd, lam = np.zeros(n), np.zeros(n)
        absolute_joint_accelerations(self.tree, self.data, self.adata, qdd, lam)
        a = self.adata
        return dict(qddot=qdd, lam=lam, vdot=a.vdot.copy(), lam_rows=a.lam.copy(), nrow=a.nrow.copy())

    def constraint_matrix(self):
        """Dense Phi ((sum nrow) x 6N) and gamma_c of the last solve, for tests."""
        a, n = self.adata, self.n
        rows = int(a.nrow.sum())
        Phi, g = np.zeros((rows, 6 * n)), np.zeros(rows)
        r0 = 0
        for i in range(n):
            p = self.tree.parent[i]
            for r in range(a.nrow[i]):
                Phi[r0, 6 * i:6 * i + 6] = a.Jc[i, r]
                if p >= 0:
                    Phi[r0, 6 * p:6 * p + 6] = a.Jp[i, r]
                g[r0] = a.gc[i, r]
                r0 += 1
        return Phi, g
