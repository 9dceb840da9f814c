"""Unsteady section loads: Leishman-Nguyen 4-state attached flow + Kirchhoff static stall + full-circle table.

Inputs (docs/architecture.md, section frame): U_T (m/s, > 0 when the air comes from the leading edge), U_P (m/s,
> 0 when it comes from below), pitch_rate (rad/s, section rotation rate about +e1, nose-up > 0), chord c (m),
rho (kg/m^3), a (speed of sound, m/s); ``airfoil`` (``tiltwing.aero.airfoil.Airfoil``: the Beddoes-Leishman
constants ``bl`` by Mach and the static table) and ``opts`` (``SectionOptions``: tc_factor, fade_speed,
blend_lo, blend_hi).  alpha = atan2(U_P, U_T) in (-pi, pi], V = sqrt(U_T^2 + U_P^2),
M = min(V/a, 0.95), beta^2 = 1 - M^2.  Outputs per unit span, about the quarter chord: F_N (N/m, along +n_s),
F_C (N/m, along +c, toward the leading edge), M (N m/m, about +e1, nose-up).

1. Input seen by the linear model [ours] (docs/theory.md 3.5: the linear model sees an attached-range angle)
    |alpha| <= blend_hi:          a_in = alpha,                                            tau = 1
    blend_hi < |alpha| < pi/2:    a_in = sign(alpha) [(1 - S(u)) |alpha| + S(u) blend_hi] tau,
                                  u = (|alpha| - blend_hi)/SATURATION_WIDTH (10 deg),
                                  tau = 1 - S((|alpha| - blend_hi)/(pi/2 - blend_hi))
    |alpha| >= pi/2 (reverse):    a_in = 0,                                                tau = 0
    r_in = tau * pitch_rate,  S(t) = 35 t^4 - 84 t^5 + 70 t^6 - 20 t^7 on [0, 1] (c3_step: C3, S' = 140 t^3
    (1 - t)^3).  The angle saturates at blend_hi over 10 deg (its peak, 34.8 deg at |alpha| = 36 deg by default)
    and fades to 0 at 90 deg, both C3; continuous over the whole circle (no jump at +-pi).  Outside
    |alpha| <= blend_hi the unsteady model has zero weight (item 5), so a_in only shapes the memory with which a
    section re-enters the attached range; the steady loads at every angle do not depend on this choice.

2. States (Leishman & Nguyen 1990 / theory.md 3.3, written for a variable speed) [states scaled: ours]
    xi1' = -(2V/c) b1 beta^2 xi1 + (2V/c) a_in + r_in
    xi2' = -(2V/c) b2 beta^2 xi2 + (2V/c) a_in + r_in
    x3'  = -x3 / T_a + a_in,            T_a = k_tc K_a T_I,   K_a = 1/[(1-M) + pi beta M^2 (A1 b1 + A2 b2)]
    eta4'= -eta4 / T_q + r_in,          T_q = k_tc K_q T_I,   K_q = 1/[(1-M) + 2 pi beta M^2 (A1 b1 + A2 b2)]
    T_I = c/a, k_tc = tc_factor (0.75 default, see bl_constants).
   At constant V these are exactly theory.md's x1..x4 with xi_j = (2V/c) x_j (j = 1, 2) and eta4 = (V/c) x4
   (the q/2 input becomes (2V/c)(q/2) = pitch_rate).  The scaling makes the states dimensionless angles that stay
   bounded as V -> 0 and gives the reduced-time (Wagner-consistent) form when V varies: theory.md's x1 ~ 1/V
   would amplify its lift as V grows (d(V x1)/dt contains (dV/dt) x1).  Steady state: xi_j = alpha/(b_j beta^2).

3. Attached-flow normal force, moment and effective angle
    alpha_E = A0 (a_in + r_in c/(2V)) + beta^2 (A1 b1 xi1 + A2 b2 xi2),   A0 = 1 - A1 - A2 (0 for Beddoes' fit)
    C_N^C   = C_Na (alpha_E - alpha0),  C_Na = C_Na0 / beta
   alpha0 (rad, column COL_ALPHA0 of the constants) is the zero-lift angle of a cambered section, negative for
   positive camber (Leishman, Principles of Helicopter Aerodynamics, 2nd ed., ch. 8); 0 for the symmetric
   NACA 0012, for which every formula below reduces to the symmetric one exactly.  The states still see the
   geometric angle: the lag acts on alpha_E, the camber only shifts where the circulation is zero.
    impulsive, in force units (= 1/2 rho V^2 c times theory.md's (4/M) x3' + (1/M) x4', times K_I):
    F_N^Ia  = 2 rho a V c x3' K_I        F_N^Iq = (1/2) rho a c^2 eta4' K_I
    K_I (column COL_KI, bl_constants.py) is 1 at M >= 0.3 (piston theory) and pi/6 in the low-Mach row, so that
    as M -> 0 the impulsive lift is Theodorsen's apparent mass (with k_tc = 0.75), not 1.91 times it.

4. Static-stall (Kirchhoff) correction at f = f(|alpha_E - alpha0|) (theory.md 3.4, Leishman & Beddoes 1989)
    f = f1 = 1 - 0.3 exp((|alpha_E - alpha0| - alpha1)/S1)   (|alpha_E - alpha0| <= alpha1),
        f2 = 0.04 + 0.66 exp((alpha1 - |alpha_E - alpha0|)/S2)   (beyond; alpha1 is measured from alpha0)
    with the break rounded [ours]: f = (f1 + f2)/2 - w P((f1 - f2)/w) where |f1 - f2| < w (below f1 - f2's peak),
    P(x) = (5 + 15 x^2 - 5 x^4 + x^6)/32, w = min(1 deg x (0.66/S2 - 0.3/S1), 0.75 max(f1 - f2)): a smooth
    minimum of the two branches (near alpha1 the published f is min(f1, f2)), C3 (P = |x|/2 with three
    derivatives at |x| = 1), monotone (a convex weighting of two falling branches), the published f outside
    about -0.4 .. +0.7 deg around alpha1 and below it by at most 5 w/32 at alpha1 itself (0.014 at M = 0.3,
    0.037 at M = 0.5: 0.9 % and 2.4 % of C_N there).  dynamic_stall.kirchhoff_separation_point, the one home
    of f (the separated-flow states of item 4b read it too).
    C_N^f = C_Na ((1 + sqrt f)/2)^2 (alpha_E - alpha0)
    C_C^f = eta C_Na (alpha_E - alpha0) alpha_E sqrt f      (= eta C_N^C tan alpha_E to first order: the potential
            lift is normal to the flow, so its chordwise part is C_N tan alpha; zero at alpha_E = alpha0, where
            the steady lift vanishes; eta C_Na alpha_E^2 sqrt f for alpha0 = 0)
    C_M^f = [K0 + K1 (1 - f) + K2 sin(pi f^2)] C_N^f + C_M0              [C_N^f here, see docs/aerodynamics.md]
    profile drag C_D0 along the relative wind (C_D = C_N sin a - C_C cos a + C_D0 of theory.md 3.4):
    F_N^bl = q_c (C_N^f + C_D0 sin a) + F_N^Ia + F_N^Iq,     q_c = (1/2) rho V^2 c
    F_C^bl = q_c (C_C^f - C_D0 cos a)
    M^bl   = q_c c C_M^f - q_c c (A3 b3 + A4 b4) K_aM (c/V) x3'/T_a - (7/12) c F_N^Iq - rho V c^3 C_Na r_in / 32
   The last three terms are the pitching moments the 4 states can carry:
   * impulsive, angle of attack: Leishman & Beddoes (1989) use C_M^I = -(1/M) [A3 e^{-t/(b3 K_aM T_I)} + A4
     e^{-t/(b4 K_aM T_I)}] dalpha, A3 = 1.5, A4 = -0.5, b3 = 0.25, b4 = 0.1, K_aM = 1/(1 - M), i.e. two more states.
     We keep its quasi-steady (ramp) value -(A3 b3 + A4 b4) K_aM q_alpha = -0.325 K_aM alpha_dot c / V, with
     alpha_dot = x3'/T_a from the existing state.  The pitch damping -(0.325 + C_Na/16) q = -0.72 q at low Mach
     is then within 8 % of Theodorsen's -pi/4 q about c/4; the initial moment after a step is about half of the
     piston value -dalpha/M (it lasts ~1 ms; the normal force keeps the exact 4 dalpha/M).
   * impulsive, pitch rate: piston theory C_M^I_q = -(7/12) C_N^I_q (Leishman & Nguyen 1990) with the x4 state.
   * circulatory pitch damping -C_Na q/16 (Leishman & Beddoes 1989), quasi-steady (no lag state).

4b. Dynamic stall (opts.dynamic_stall = 1; Leishman & Beddoes 1989, aero/dynamic_stall.py): four more states,
    C_N' (pressure lag T_p), 1 - f'' (separation lag T_f), C_N^v (vortex lift, T_v, T_vl) and tau_v (vortex
    age), forced by C_N^P = C_N^C + C_N^I and by alpha_E' = A0 alpha_dot + beta^2 (A1 b1 xi1' + A2 b2 xi2').
    Item 4 then uses f'' in place of f(alpha_E), adds C_N^v to C_N and -x_v C_N^v to C_M, and multiplies the
    chord force by f''^{D_f (|C_N'| - C_N1)/2} once |C_N'| > C_N1.  With dynamic_stall = 0 these four states
    are held at 0 (xdot = 0) and the loads are the four-state model's, bit for bit.

5. Blend to the full-range static table (theory.md 3.5) [ours]
    w = S((|alpha| - blend_lo)/(blend_hi - blend_lo)),  S of item 1 (C3), defaults 22 / 32 deg
    C_N^t = cl cos a + cd sin a,  C_C^t = cl sin a - cd cos a,  C_M^t = cm,  (cl, cd, cm) = table(alpha, M)
    F = (1 - w) F^bl + w q_c C^t   (for F_N, F_C; M likewise with q_c c)

   Why C3 (items 1, 4, 5) [ours]: the outer blade sections cross the blend, the Kirchhoff break and a_in's
   saturation twice a revolution.  A jump in the k-th alpha-derivative of the right-hand side costs a classical
   RK4 step that straddles it a local error O(h^(k+1)); the crossings per second do not fall with h, so the
   global order is min(4, k + 1): the former C1 weight (k = 2) and the kinks of a_in and f (k = 1) made the
   30 s flight second order (docs/performance.md, "Order of convergence"); C3 (k = 4) keeps it fourth order.

6. Low speed (theory.md 3.6) [ours]
    w_f = s(V / fade_speed), w_h = s(V / (1e-3 fade_speed)) (both 1 when fade_speed <= 0).  The loads are
    multiplied by w_f; the circulatory state derivatives by w_f (xi_j' = w_f xi_j'(model)), the impulsive ones by
    w_h.  So below fade_speed the loads fade C1-smoothly to zero and the slow circulatory states slow down with
    them; the fast impulsive states (time constant ~ c/a, independent of V) keep tracking the input down to
    1 mm/s, so that their derivative -- which sets the impulsive load -- does not linger; all states freeze at
    V = 0.  Every load is formed in force units and bounded as V -> 0 (circulatory ~ V^2, impulsive ~ V or
    finite, all faded).
    V <= 1e-9 m/s: every output is 0 (alpha = 0) and xdot = 0; never NaN (a NaN input gives NaN outputs).
   Coefficients returned: C = F / q_c (0 when V <= 1e-9), i.e. those of the faded, blended loads.

Units: SI (m, s, rad, N, kg/m^3).
"""

from __future__ import annotations

import math
from collections import namedtuple

import numba

from .bl_constants import (
    COL_A1, COL_A2, COL_ALPHA0, COL_ALPHA1, COL_B1, COL_B2, COL_CD0, COL_CM0, COL_CN1, COL_CNA0, COL_DALPHA1, COL_DF,
    COL_ETA, COL_K0, COL_K1, COL_K2, COL_KI, COL_S1, COL_S2, COL_TF, COL_TP, COL_TV, COL_TVL,
    DEFAULT_TIME_CONSTANT_FACTOR, bl_bracket,
)
from .dynamic_stall import (
    N_SEPARATED_STATES, kirchhoff_separation_point, separated_flow, separated_flow_decay_rates,
)
from .tables import table_lookup

__all__ = [
    "M_MAX", "V_EPS", "DEFAULT_FADE_SPEED", "DEFAULT_BLEND_LO", "DEFAULT_BLEND_HI", "SectionOptions",
    "DEFAULT_SECTION_OPTIONS", "section_loads", "section_state_coefficients", "effective_angle",
    "kirchhoff_separation_point", "smoothstep", "c3_step", "attached_range_input", "SATURATION_WIDTH",
    "leishman_nguyen_time_constants", "N_SECTION_STATES", "N_ATTACHED_STATES", "separated_flow_coefficients",
]

N_ATTACHED_STATES = 4
"""xi1, xi2, x3, eta4 (item 2)."""
N_SECTION_STATES = N_ATTACHED_STATES + N_SEPARATED_STATES
"""States per section, the count the layout reads: the attached four, then dynamic_stall.py's four (held at 0
when ``SectionOptions.dynamic_stall`` is 0)."""

M_MAX = 0.95
"""Mach clamp for beta_M and the compressibility factors."""
V_EPS = 1e-9
"""m/s: at or below this speed the kernel returns zeros and holds the states."""
DEFAULT_FADE_SPEED = 1.0
HOLD_FRACTION = 1e-3
"""The impulsive states are held below HOLD_FRACTION * fade_speed (1 mm/s by default), the circulatory ones fade
with the loads (module docstring, item 6)."""
DEFAULT_BLEND_LO = math.radians(22.0)
DEFAULT_BLEND_HI = math.radians(32.0)
SATURATION_WIDTH = math.radians(10.0)
"""rad: the width beyond blend_hi over which a_in saturates at blend_hi (item 1)."""

SectionOptions = namedtuple("SectionOptions", ["tc_factor", "fade_speed", "blend_lo", "blend_hi", "dynamic_stall"],
                            defaults=(0.0,))
"""Model settings of the section kernels (floats): tc_factor (factor on K_a T_I and K_q T_I), fade_speed (m/s),
blend_lo, blend_hi (rad), dynamic_stall (0: the four-state model with static Kirchhoff stall, the paper's;
1: Leishman-Beddoes 1989 separated flow and vortex, item 4b).  Module docstring, items 1, 2, 4, 5 and 6."""

DEFAULT_SECTION_OPTIONS = SectionOptions(DEFAULT_TIME_CONSTANT_FACTOR, DEFAULT_FADE_SPEED, DEFAULT_BLEND_LO,
                                         DEFAULT_BLEND_HI, 0.0)

_HALF_PI = 0.5 * math.pi
_AB34 = 1.5 * 0.25 - 0.5 * 0.1
"""A3 b3 + A4 b4 = 0.325 of Leishman & Beddoes' (1989) impulsive moment function (A3 = 1.5, A4 = -0.5,
b3 = 0.25, b4 = 0.1)."""


@numba.njit(cache=True, _nrt=False)
def smoothstep(t):
    """C1 ramp s(t) = 3t^2 - 2t^3 on [0, 1], 0 below, 1 above."""
    if t <= 0.0:
        return 0.0
    if t >= 1.0:
        return 1.0
    return t * t * (3.0 - 2.0 * t)


@numba.njit(cache=True, _nrt=False)
def c3_step(t):
    """C3 ramp S(t) = 35 t^4 - 84 t^5 + 70 t^6 - 20 t^7 on [0, 1], 0 below, 1 above (items 1 and 5)."""
    if t <= 0.0:
        return 0.0
    if t >= 1.0:
        return 1.0
    t2 = t * t
    return t2 * t2 * (35.0 + t * (-84.0 + t * (70.0 - 20.0 * t)))


@numba.njit(cache=True, _nrt=False)
def leishman_nguyen_time_constants(M, A1, b1, A2, b2, chord, a_sound, tc_factor):
    """(T_a, T_q) = tc_factor (K_a, K_q) c / a  (Leishman & Nguyen 1990; theory.md 3.3)."""
    beta = math.sqrt(1.0 - M * M)
    s = A1 * b1 + A2 * b2
    Ka = 1.0 / ((1.0 - M) + math.pi * beta * M * M * s)
    Kq = 1.0 / ((1.0 - M) + 2.0 * math.pi * beta * M * M * s)
    TI = chord / a_sound
    return tc_factor * Ka * TI, tc_factor * Kq * TI


@numba.njit(cache=True, _nrt=False)
def attached_range_input(alpha, pitch_rate, blend_hi):
    """(a_in, r_in, tau): the angle and pitch rate fed to the linear model (module docstring, item 1)."""
    a_abs = abs(alpha)
    if a_abs <= blend_hi:
        return alpha, pitch_rate, 1.0
    if a_abs < _HALF_PI:
        tau = 1.0 - c3_step((a_abs - blend_hi) / (_HALF_PI - blend_hi))
        u = c3_step((a_abs - blend_hi) * (1.0 / SATURATION_WIDTH))
        return math.copysign(((1.0 - u) * a_abs + u * blend_hi) * tau, alpha), pitch_rate * tau, tau
    return 0.0, 0.0, 0.0


@numba.njit(cache=True, _nrt=False)
def _mach_interp(bl_table, i, t, col):
    n = bl_table.shape[0]
    if n == 1:
        return bl_table[0, col]
    return bl_table[i, col] + t * (bl_table[i + 1, col] - bl_table[i, col])


@numba.njit(cache=True, _nrt=False)
def _state_equation(U_T, U_P, pitch_rate, chord, a_sound, bl_table, tc_factor, fade_speed, blend_hi):
    """Shared first half of the kernel: kinematics, Mach constants, the linear state equation x_i' = l_i x_i + g_i.

    Returns (V, inv_V, alpha, M, beta2, beta, i, t, A1, b1, A2, b2, a_in, r_in, w_f, w_h, l1, l2, l3, l4, g12,
    inv_c);
    V > V_EPS assumed (g1 = g2 = g12, g3 = a_in, g4 = r_in).  Divisions are kept few: this runs 32 times per
    right-hand side.
    """
    V = math.sqrt(U_T * U_T + U_P * U_P)
    inv_V = 1.0 / V
    alpha = math.atan2(U_P, U_T)
    M = V / a_sound
    if M > M_MAX:
        M = M_MAX
    i, t = bl_bracket(M, bl_table)
    A1 = _mach_interp(bl_table, i, t, COL_A1)
    b1 = _mach_interp(bl_table, i, t, COL_B1)
    A2 = _mach_interp(bl_table, i, t, COL_A2)
    b2 = _mach_interp(bl_table, i, t, COL_B2)
    beta2 = 1.0 - M * M
    beta = math.sqrt(beta2)
    # 1/T_a = [(1-M) + pi beta M^2 (A1 b1 + A2 b2)] a / (k_tc c), likewise 1/T_q with 2 pi
    s = math.pi * beta * M * M * (A1 * b1 + A2 * b2)
    inv_c = 1.0 / chord
    inv_tcTI = a_sound * inv_c / tc_factor
    a_in, r_in, tau = attached_range_input(alpha, pitch_rate, blend_hi)
    if V < fade_speed:
        wf = smoothstep(V / fade_speed)
        wh = smoothstep(V / (HOLD_FRACTION * fade_speed))
    else:
        wf = 1.0
        wh = 1.0
    two_v_c = 2.0 * V * inv_c
    l1 = -two_v_c * b1 * beta2
    l2 = -two_v_c * b2 * beta2
    l3 = -((1.0 - M) + s) * inv_tcTI
    l4 = -((1.0 - M) + 2.0 * s) * inv_tcTI
    g12 = two_v_c * a_in + r_in
    return V, inv_V, alpha, M, beta2, beta, i, t, A1, b1, A2, b2, a_in, r_in, wf, wh, l1, l2, l3, l4, g12, inv_c


@numba.njit(cache=True, _nrt=False)
def section_state_coefficients(U_T, U_P, pitch_rate, chord, a_sound, airfoil, opts, lam, g):
    """Write lam (4,), g (4,) with xdot_i = lam_i x_i + g_i (the state equation section_loads integrates,
    fade included).  Both are 0 when V <= V_EPS.  Used by the driver's exact exponential update."""
    if not (U_T * U_T + U_P * U_P > V_EPS * V_EPS):
        for k in range(4):
            lam[k] = 0.0
            g[k] = 0.0
        return
    (V, inv_V, alpha, M, beta2, beta, i, t, A1, b1, A2, b2, a_in, r_in, wf, wh, l1, l2, l3, l4, g12,
     inv_c) = _state_equation(U_T, U_P, pitch_rate, chord, a_sound, airfoil.bl, opts.tc_factor, opts.fade_speed,
                              opts.blend_hi)
    lam[0] = wf * l1
    lam[1] = wf * l2
    lam[2] = wh * l3
    lam[3] = wh * l4
    g[0] = wf * g12
    g[1] = wf * g12
    g[2] = wh * a_in
    g[3] = wh * r_in


@numba.njit(cache=True, _nrt=False)
def effective_angle(U_T, U_P, pitch_rate, chord, a_sound, airfoil, opts, x):
    """alpha_E = A0 (a_in + r_in c/(2V)) + beta^2 (A1 b1 xi1 + A2 b2 xi2)  (rad; 0 when V <= V_EPS)."""
    if not (U_T * U_T + U_P * U_P > V_EPS * V_EPS):
        return 0.0
    (V, inv_V, alpha, M, beta2, beta, i, t, A1, b1, A2, b2, a_in, r_in, wf, wh, l1, l2, l3, l4, g12,
     inv_c) = _state_equation(U_T, U_P, pitch_rate, chord, a_sound, airfoil.bl, 1.0, 0.0, opts.blend_hi)
    return (1.0 - A1 - A2) * (a_in + 0.5 * r_in * chord * inv_V) + beta2 * (A1 * b1 * x[0] + A2 * b2 * x[1])


@numba.njit(cache=True, _nrt=False)
def _unsteady_loads(bl_table, i, t, chord, rho, a_sound, V, inv_V, inv_c, M, beta2, beta, A1, b1, A2, b2, a_in,
                    r_in, wf, l3, d3, d4, qc, ca, sa, dyn_stall, x, xdot, lam):
    """(F_N, F_C, M) of items 3, 4 (and 4b with dyn_stall): the Beddoes-Leishman branch before the blend.
    Writes xdot[4:8] when dyn_stall (separated-flow states, dynamic_stall.py), and their decay rates into
    lam[4:8] unless lam is None."""
    cna = _mach_interp(bl_table, i, t, COL_CNA0) / beta
    alpha1 = _mach_interp(bl_table, i, t, COL_ALPHA1)
    S1 = _mach_interp(bl_table, i, t, COL_S1)
    S2 = _mach_interp(bl_table, i, t, COL_S2)
    K0 = _mach_interp(bl_table, i, t, COL_K0)
    K1 = _mach_interp(bl_table, i, t, COL_K1)
    K2 = _mach_interp(bl_table, i, t, COL_K2)
    eta = _mach_interp(bl_table, i, t, COL_ETA)
    cd0 = _mach_interp(bl_table, i, t, COL_CD0)
    cm0 = _mach_interp(bl_table, i, t, COL_CM0)
    alpha0 = _mach_interp(bl_table, i, t, COL_ALPHA0)
    A0 = 1.0 - A1 - A2
    alpha_E = A0 * (a_in + 0.5 * r_in * chord * inv_V) + beta2 * (A1 * b1 * x[0] + A2 * b2 * x[1])
    a_c = alpha_E - alpha0  # circulatory angle, from zero lift (== alpha_E exactly when alpha0 = 0)
    KI = _mach_interp(bl_table, i, t, COL_KI)  # 1 at M >= 0.3 (piston theory); toward pi/6 as M -> 0
    FNa = 2.0 * rho * a_sound * V * chord * d3 * KI
    FNq = 0.5 * rho * a_sound * chord * chord * d4 * KI
    CNv = 0.0
    x_v = 0.0
    if dyn_stall:
        # alpha_E' from the states' rates; the direct part's alpha_dot ~ x3'/T_a (item 4, impulsive moment)
        a_rate = A0 * (-l3) * d3 + beta2 * (A1 * b1 * xdot[0] + A2 * b2 * xdot[1])
        f, kf, sf, CNv, x_v = separated_flow(
            a_c, a_rate, cna * a_c + (FNa + FNq) / qc, cna, 2.0 * V * inv_c, wf, x, xdot, lam, alpha1,
            _mach_interp(bl_table, i, t, COL_DALPHA1), S1, S2,
            _mach_interp(bl_table, i, t, COL_TP), _mach_interp(bl_table, i, t, COL_TF),
            _mach_interp(bl_table, i, t, COL_CN1), _mach_interp(bl_table, i, t, COL_TV),
            _mach_interp(bl_table, i, t, COL_TVL), _mach_interp(bl_table, i, t, COL_DF))
    else:
        f = kirchhoff_separation_point(abs(a_c), alpha1, S1, S2)
        sf = math.sqrt(f)
        kf = 0.25 * (1.0 + sf) * (1.0 + sf)
    CNf = cna * kf * a_c
    CCf = eta * cna * a_c * alpha_E * sf
    CMf = (K0 + K1 * (1.0 - f) + K2 * math.sin(math.pi * f * f)) * CNf + cm0 - x_v * CNv
    FN = qc * (CNf + CNv + cd0 * sa) + FNa + FNq
    FC = qc * (CCf - cd0 * ca)
    # impulsive alpha moment: quasi-steady value of Leishman & Beddoes' moment indicial function,
    # -(A3 b3 + A4 b4) K_aM (c/V) alpha_dot, with alpha_dot -> x3'/T_a (module docstring, item 4)
    KaM = 1.0 / (1.0 - M)
    c3 = chord * chord * chord
    MM = (qc * chord * CMf - 0.5 * _AB34 * rho * V * c3 * KaM * (-l3) * d3 - (7.0 / 12.0) * chord * FNq
          - rho * V * c3 * cna * r_in * (1.0 / 32.0))
    return FN, FC, MM


@numba.njit(cache=True, _nrt=False)
def section_loads(U_T, U_P, pitch_rate, chord, rho, a_sound, airfoil, opts, x, xdot, lam=None):
    """Unsteady section loads (module docstring).  Writes xdot (N_SECTION_STATES,); returns
    (F_N [N/m], F_C [N/m], M [N m/m], alpha [rad], V [m/s], C_N, C_C, C_M).  With ``lam`` (N_SECTION_STATES,)
    also writes the decay rates (1/s) of the two impulsive states x3, eta4, xdot_k = lam_k x_k + g_k (item 2,
    fade included) and, with dynamic stall, of the separated-flow states x5..x8 (item 4b; 0 for the
    circulatory xi1, xi2, which stay explicit): the time loop integrates those exactly for lam frozen over a
    step (timeloop.py, exponential RK4). The separated-flow rates reach 2V/c (x8 while unstalled, about
    900 1/s at the tip): classical RK4 would limit the step to about 3 ms."""
    bl_table = airfoil.bl
    blend_lo = opts.blend_lo
    blend_hi = opts.blend_hi
    V2 = U_T * U_T + U_P * U_P
    if lam is not None:
        for k in range(N_SECTION_STATES):
            lam[k] = 0.0
    if not (V2 > V_EPS * V_EPS):
        held = 0.0 if V2 <= V_EPS * V_EPS else math.nan  # still air: zeros, states held; NaN in, NaN out
        for k in range(N_SECTION_STATES):
            xdot[k] = held
        return held, held, held, held, math.sqrt(V2) if held == 0.0 else held, held, held, held
    (V, inv_V, alpha, M, beta2, beta, i, t, A1, b1, A2, b2, a_in, r_in, wf, wh, l1, l2, l3, l4, g12,
     inv_c) = _state_equation(U_T, U_P, pitch_rate, chord, a_sound, bl_table, opts.tc_factor, opts.fade_speed,
                              blend_hi)
    if lam is not None:  # the impulsive states only: the circulatory ones (<= 2 V b2 / c) are slow for RK4
        lam[2] = wh * l3
        lam[3] = wh * l4
    d3 = l3 * x[2] + a_in
    d4 = l4 * x[3] + r_in
    xdot[0] = wf * (l1 * x[0] + g12)
    xdot[1] = wf * (l2 * x[1] + g12)
    xdot[2] = wh * d3
    xdot[3] = wh * d4
    dyn_stall = opts.dynamic_stall > 0.0
    if not dyn_stall:
        for k in range(N_ATTACHED_STATES, N_SECTION_STATES):
            xdot[k] = 0.0

    ca = U_T * inv_V
    sa = U_P * inv_V
    qc = 0.5 * rho * V * V * chord

    # blend weight toward the static table
    a_abs = abs(alpha)
    if a_abs <= blend_lo:
        w = 0.0
    elif blend_hi > blend_lo:
        w = c3_step((a_abs - blend_lo) / (blend_hi - blend_lo))
    else:
        w = 1.0

    FN = 0.0
    FC = 0.0
    MM = 0.0
    if w < 1.0 or dyn_stall:  # the separated-flow states evolve beyond the blend too
        FN, FC, MM = _unsteady_loads(bl_table, i, t, chord, rho, a_sound, V, inv_V, inv_c, M, beta2, beta, A1, b1,
                                     A2, b2, a_in, r_in, wf, l3, d3, d4, qc, ca, sa, dyn_stall, x, xdot, lam)
    if w > 0.0:
        cl, cd, cm = table_lookup(alpha, M, airfoil.alpha, airfoil.mach, airfoil.cl, airfoil.cd, airfoil.cm)
        FNt = qc * (cl * ca + cd * sa)
        FCt = qc * (cl * sa - cd * ca)
        Mt = qc * chord * cm
        FN = (1.0 - w) * FN + w * FNt
        FC = (1.0 - w) * FC + w * FCt
        MM = (1.0 - w) * MM + w * Mt
    FN *= wf
    FC *= wf
    MM *= wf
    inv_qc = 1.0 / qc
    return FN, FC, MM, alpha, V, FN * inv_qc, FC * inv_qc, MM * inv_qc * inv_c


@numba.njit(cache=True, _nrt=False)
def separated_flow_rates(bl, i, t, s_dot, wf, beta, x):
    """(l5, l6, l7, l8): the decay rates (1/s, <= 0) of the separated-flow states x5..x8 at the states x, the
    section's Mach row (i, t) and s_dot = 2V/c (dynamic_stall.separated_flow_decay_rates), for the driver
    (section_loads has them from separated_flow, which writes them into its lam)."""
    l5, l6, l7, l8, stalled, passed, f_lag, separating = separated_flow_decay_rates(
        s_dot, wf, x, _mach_interp(bl, i, t, COL_CNA0) / beta, _mach_interp(bl, i, t, COL_ALPHA1),
        _mach_interp(bl, i, t, COL_S1), _mach_interp(bl, i, t, COL_S2), _mach_interp(bl, i, t, COL_TP),
        _mach_interp(bl, i, t, COL_TF), _mach_interp(bl, i, t, COL_CN1), _mach_interp(bl, i, t, COL_TV),
        _mach_interp(bl, i, t, COL_TVL))
    return l5, l6, l7, l8


@numba.njit(cache=True, _nrt=False)
def separated_flow_coefficients(U_T, U_P, pitch_rate, chord, a_sound, airfoil, opts, x, lam):
    """Write lam[4:8], the decay rates (1/s) of the separated-flow states at the states x (0 when
    ``opts.dynamic_stall`` is 0 or V <= V_EPS): x_i' = lam_i x_i + g_i with g_i = xdot_i - lam_i x_i.  Used by the
    driver's exponential update of those states (aero/driver.py)."""
    for k in range(N_ATTACHED_STATES, N_SECTION_STATES):
        lam[k] = 0.0
    if not (U_T * U_T + U_P * U_P > V_EPS * V_EPS) or not opts.dynamic_stall > 0.0:
        return
    (V, inv_V, alpha, M, beta2, beta, i, t, A1, b1, A2, b2, a_in, r_in, wf, wh, l1, l2, l3, l4, g12,
     inv_c) = _state_equation(U_T, U_P, pitch_rate, chord, a_sound, airfoil.bl, opts.tc_factor, opts.fade_speed,
                              opts.blend_hi)
    lam[4], lam[5], lam[6], lam[7] = separated_flow_rates(airfoil.bl, i, t, 2.0 * V * inv_c, wf, beta, x)
