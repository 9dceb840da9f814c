"""Independent steady hover trim of one rigid articulated blade on a whirl tower (test oracle).

Written from the frames of docs/architecture.md and the equations of docs/model.md ("Steady hover trim"), in
plain numpy: it shares no code with the compiled model, only the configuration values and the aerodynamic
constants of the NACA 0012 (the table of tiltwing.aero.bl_constants and its Mach interpolation bl_at_mach).

Unknowns: the uniform induced velocity v0, the flap angle beta and the lag angle zeta (all blades alike).
Equations:
    momentum theory      v0 = sqrt(T / (2 rho A)),  T = N_b sum_j w_j F_j . n
    flap equilibrium     Q_beta,aero - dV/dbeta = 0
    lag equilibrium      Q_zeta,aero - dV/dzeta = 0
with the rotating-frame potential V = g sum_i m_i z_i - (1/2) Omega^2 J_nn(beta, zeta) + (1/2) k_zeta zeta^2
(gravity, centrifugal, lag spring) and the aerodynamic generalized forces by virtual work,
Q_q = sum_j w_j F_j . dP_j/dq (finite differences of the exact positions).

Section model: the steady limit of the attached-flow Beddoes-Leishman section (docs/model.md): with Beddoes'
indicial constants (A1 + A2 = 1) the effective angle is alpha_E = alpha + q c / (2 V) where q = omega . e1 is the
section pitch rate (on a coned blade q = Omega sin(beta_blade), the blade's rotation about its own span);
C_N = C_Na0 / sqrt(1 - M^2) * kirchhoff * alpha_E + C_D0 sin(alpha),
C_C = eta C_Na alpha_E^2 sqrt(f) - C_D0 cos(alpha), kirchhoff = ((1 + sqrt f)/2)^2,
f = 1 - 0.3 exp((|alpha_E| - alpha1)/S1). Switches turn the Kirchhoff factor, the leading-edge suction
efficiency and the pitch-rate term off (linear C_N = C_Na alpha on the exact coned and lagged blade), to show
what each term is worth; textbook_bem_thrust is the classical flat-disk BEM (C_l = C_Na alpha, C_d = C_D0).
No tip loss, uniform inflow, no blend to the static table (valid for |alpha| < blend_start_deg, checked).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import fsolve

from tiltwing.aero.bl_constants import (
    C_NA0_NACA0012, COL_ALPHA1, COL_CD0, COL_ETA, COL_S1, COL_S2, N_COLS, bl_at_mach, bl_table,
)

X, Y, Z = np.eye(3)


def rot(axis, angle):
    """Rotation matrix about a unit axis (Rodrigues)."""
    a = np.asarray(axis, float)
    K = np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])
    return np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * (K @ K)


@dataclass
class SteadyHover:
    thrust: float  # N, whole rotor
    v0: float  # m/s
    beta: float  # rad
    zeta: float  # rad
    flap_moment: float  # N m, aerodynamic generalized force on beta (one blade)
    lag_moment: float  # N m, aerodynamic generalized force on zeta (one blade)
    alpha: np.ndarray  # rad, section angles of attack
    mach: np.ndarray


class BladeModel:
    """One blade of an Aircraft on a whirl tower at rotor speed omega, collective theta0 (rad)."""

    def __init__(self, ac, omega, theta0, radii, weights, kirchhoff=True, suction=True, pitch_rate=True):
        r, b = ac.rotor, ac.blade
        self.ac, self.omega, self.theta0 = ac, float(omega), float(theta0)
        self.radii, self.weights = np.asarray(radii, float), np.asarray(weights, float)
        self.twist = np.array([r.twist_at_rad(x) for x in self.radii])
        self.nb, self.R, self.c = r.blades, r.radius_m, r.chord_m
        self.e_f, self.e_p, self.e_l = r.flap_hinge_m, r.pitch_bearing_m, r.lag_hinge_m
        self.cm = ac.blade_cm_radius_m
        self.rho, self.a, self.g = ac.air.density_kg_m3, ac.air.speed_of_sound_m_s, ac.air.gravity_m_s2
        self.k_lag = r.lag_spring_N_m_per_rad
        li = b.link_inertia_kg_m2
        self.bodies = [  # (mass, inertia about the body's centre of mass in its own frame)
            (b.flap_link_mass_kg, li * np.eye(3)),
            (b.pitch_link_mass_kg, li * np.eye(3)),
            (b.mass_kg, np.diag(ac.blade_inertia_kg_m2)),
        ]
        self.kirchhoff, self.suction, self.pitch_rate = kirchhoff, suction, pitch_rate

    # ---- kinematics --------------------------------------------------------------------------------
    def frames(self, beta, zeta):
        """Rotations (flap link, pitch link, blade) and joint points, hub frame (r, t, n) = (X, Y, Z)."""
        Rf = rot(-Y, beta)  # flap: tip toward +n about -t
        Rp = Rf @ rot(X, self.theta0)  # pitch about +r
        Rb = Rp @ rot(-Z, zeta)  # lag about -n (of the pitched frame: the lag hinge is outboard)
        Pf = self.e_f * X
        Pp = Pf + (self.e_p - self.e_f) * (Rf @ X)
        Pl = Pp + (self.e_l - self.e_p) * (Rp @ X)
        return Rf, Rp, Rb, Pf, Pp, Pl

    def body_cms(self, beta, zeta):
        Rf, Rp, Rb, Pf, Pp, Pl = self.frames(beta, zeta)
        ac = self.ac
        return [(Rf, Pf + (ac.flap_link_cm_radius_m - self.e_f) * (Rf @ X)),
                (Rp, Pp + (ac.pitch_link_cm_radius_m - self.e_p) * (Rp @ X)),
                (Rb, Pl + (self.cm - self.e_l) * (Rb @ X))]

    def points(self, beta, zeta):
        Rf, Rp, Rb, Pf, Pp, Pl = self.frames(beta, zeta)
        return Rb, Pl[None, :] + (self.radii - self.e_l)[:, None] * (Rb @ X)[None, :]

    def potential(self, beta, zeta):
        """Gravity + centrifugal (rotating frame) + lag spring, J."""
        J = 0.0
        Vg = 0.0
        for (m, I), (Rk, p) in zip(self.bodies, self.body_cms(beta, zeta)):
            J += m * (p[0] ** 2 + p[1] ** 2) + Z @ Rk @ I @ Rk.T @ Z
            Vg += m * self.g * p[2]
        return Vg - 0.5 * self.omega ** 2 * J + 0.5 * self.k_lag * zeta ** 2

    # ---- aerodynamics ------------------------------------------------------------------------------
    def section_forces(self, v0, beta, zeta):
        """Section force per unit span (N/m, hub frame) at each point, with alpha and Mach."""
        Rb, P = self.points(beta, zeta)
        Om = self.omega * Z
        q = self.omega * (Rb @ X)[2]  # section pitch rate omega . e1 (Omega sin of the blade's coning)
        row = np.empty(N_COLS)
        F = np.zeros((len(self.radii), 3))
        alphas, machs = np.zeros(len(self.radii)), np.zeros(len(self.radii))
        for j, (p, tw) in enumerate(zip(P, self.twist)):
            Rs = Rb @ rot(X, tw)
            c_hat, n_hat = Rs @ Y, Rs @ Z
            W = -v0 * Z - np.cross(Om, p)
            UT, UP = -W @ c_hat, W @ n_hat
            V = math.hypot(UT, UP)
            alpha = math.atan2(UP, UT)
            M = V / self.a
            bl_at_mach(M, bl_table, row)
            cna = C_NA0_NACA0012 / math.sqrt(1.0 - M * M)
            aE = alpha + (q * self.c / (2.0 * V) if self.pitch_rate else 0.0)
            if self.kirchhoff:
                f = (1.0 - 0.3 * math.exp((abs(aE) - row[COL_ALPHA1]) / row[COL_S1]) if abs(aE) <= row[COL_ALPHA1]
                     else 0.04 + 0.66 * math.exp((row[COL_ALPHA1] - abs(aE)) / row[COL_S2]))
            else:
                f = 1.0
            kf = 0.25 * (1.0 + math.sqrt(f)) ** 2
            eta = row[COL_ETA] if self.suction else 1.0
            cd0 = row[COL_CD0]
            CN = cna * kf * aE + cd0 * math.sin(alpha)
            CC = eta * cna * aE * aE * math.sqrt(f) - cd0 * math.cos(alpha)
            qc = 0.5 * self.rho * V * V * self.c
            F[j] = qc * (CN * n_hat + CC * c_hat)
            alphas[j], machs[j] = alpha, M
        return F, P, alphas, machs

    def loads(self, v0, beta, zeta, h=1e-6):
        F, P, alphas, machs = self.section_forces(v0, beta, zeta)
        w = self.weights
        T = self.nb * float(np.sum(w * F[:, 2]))
        dPb = (self.points(beta + h, zeta)[1] - self.points(beta - h, zeta)[1]) / (2 * h)
        dPz = (self.points(beta, zeta + h)[1] - self.points(beta, zeta - h)[1]) / (2 * h)
        Qb = float(np.sum(w * np.einsum("ij,ij->i", F, dPb)))
        Qz = float(np.sum(w * np.einsum("ij,ij->i", F, dPz)))
        return T, Qb, Qz, alphas, machs

    # ---- trim --------------------------------------------------------------------------------------
    def residual(self, x, h=1e-4):
        v0, beta, zeta = x
        T, Qb, Qz, _, _ = self.loads(v0, beta, zeta)
        dVb = (self.potential(beta + h, zeta) - self.potential(beta - h, zeta)) / (2 * h)
        dVz = (self.potential(beta, zeta + h) - self.potential(beta, zeta - h)) / (2 * h)
        A = math.pi * self.R ** 2
        return [v0 - math.sqrt(max(T, 0.0) / (2.0 * self.rho * A)), (Qb - dVb) / 1e3, (Qz - dVz) / 1e3]

    def trim(self, guess=(8.0, 0.03, 0.01)) -> SteadyHover:
        x, info, ier, msg = fsolve(self.residual, guess, full_output=True, xtol=1e-10, epsfcn=1e-10)
        assert ier == 1, msg
        v0, beta, zeta = x
        T, Qb, Qz, alphas, machs = self.loads(v0, beta, zeta)
        return SteadyHover(T, v0, beta, zeta, Qb, Qz, alphas, machs)


def linear_coning(ac, omega, theta0, flap_moment, lag_moment):
    """(beta0, zeta0) (rad) from the linearised flap and lag moment balances about the hinges (docs/model.md,
    "Coning and lag in hover"), given the aerodynamic generalized forces on beta and zeta (N m, one blade):

        I_b nu_b^2 Omega^2 beta - Omega^2 K zeta                   = Q_beta - g S_beta
        -Omega^2 K beta + (k_zeta + Omega^2 K_zz) zeta             = Q_zeta + g m_b x_c sin(theta0)

    nu_b^2 = (C - A + e_f S_beta)/I_b about the flap hinge; K = sin(theta0) (m_b x_c r_cm + I_c - I_s) couples
    flap and lag because the lag hinge, outboard of the pitch bearing, turns about the pitched normal;
    K_zz = e_l S_zeta + sin^2(theta0) (m_b x_c^2 + I_c - I_s).
    """
    r, b = ac.rotor, ac.blade
    g = ac.air.gravity_m_s2
    I_s, I_c, I_n = ac.blade_inertia_kg_m2
    li = b.link_inertia_kg_m2
    I_b, S_b = ac.flap_inertia_kg_m2, ac.flap_first_moment_kg_m
    A = 2.0 * li + I_s  # inertia about the span axis (links + blade)
    C = I_b - (2.0 * li + I_c) + (2.0 * li + I_n)  # about the normal: swap the chordwise for the normal moments
    nu2 = (C - A + r.flap_hinge_m * S_b) / I_b
    m, x_c, r_cm = b.mass_kg, ac.blade_cm_radius_m - r.lag_hinge_m, ac.blade_cm_radius_m
    st = math.sin(theta0)
    K = st * (m * x_c * r_cm + I_c - I_s)
    K_zz = r.lag_hinge_m * ac.lag_first_moment_kg_m + st * st * (m * x_c * x_c + I_c - I_s)
    W2 = omega * omega
    mat = np.array([[I_b * nu2 * W2, -W2 * K], [-W2 * K, r.lag_spring_N_m_per_rad + W2 * K_zz]])
    rhs = np.array([flap_moment - g * S_b, lag_moment + g * m * x_c * st])
    beta0, zeta0 = np.linalg.solve(mat, rhs)
    return float(beta0), float(zeta0), nu2


def textbook_bem_thrust(ac, omega, theta0, radii, weights):
    """Classical blade-element-momentum hover thrust (N): flat disk (no coning or lag), U_T = Omega r,
    U_P = v0, C_l = C_Na0 / sqrt(1 - M^2) alpha, C_d = C_D0, dT = N q c (C_l cos phi - C_d sin phi), no tip
    loss, uniform v0 from momentum theory. Returns (thrust, v0)."""
    from scipy.optimize import brentq

    from tiltwing.aero.bl_constants import CD0_NACA0012

    r = ac.rotor
    rho, a, c, R = ac.air.density_kg_m3, ac.air.speed_of_sound_m_s, r.chord_m, r.radius_m
    x, w = np.asarray(radii), np.asarray(weights)
    tw = np.array([r.twist_at_rad(xi) for xi in x])

    def thrust(v0):
        UT, UP = omega * x, v0
        phi = np.arctan2(UP, UT)
        V2 = UT * UT + UP * UP
        M = np.sqrt(V2) / a
        cl = C_NA0_NACA0012 / np.sqrt(1.0 - M * M) * (theta0 + tw - phi)
        return r.blades * float(np.sum(w * 0.5 * rho * V2 * c * (cl * np.cos(phi) - CD0_NACA0012 * np.sin(phi))))

    A = math.pi * R * R
    v0 = brentq(lambda v: v - math.sqrt(max(thrust(v), 0.0) / (2.0 * rho * A)), 1e-3, 0.5 * omega * R)
    return thrust(v0), v0
