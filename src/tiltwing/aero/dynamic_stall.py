"""Separated flow and the leading-edge vortex: the Leishman-Beddoes (1989) dynamic-stall states, continuous in time.

Source: J.G. Leishman & T.S. Beddoes, "A semi-empirical model for dynamic stall", J. AHS 34(3), 1989 (the
indicial form, written with discrete recursions there); the same equations as first-order ODEs as in
Leishman & Crouse (1989, AIAA 89-0022) and in the state-space forms of OpenFAST UnsteadyAero; constants per
Mach row in bl_constants.py.  Called by section.py, which supplies the attached-flow quantities.

Reduced time s = 2 V t / c (semichords), s_dot = 2 V / c (1/s).  Four states per section (dimensionless,
all 0 for attached flow at rest, so a zero initial state is a valid one):

    x5 = C_N'    lagged potential normal force      x5' = s_dot (C_N^P - x5) / T_p
    x6 = 1 - f'' separated fraction (lagged)         x6' = s_dot ((1 - f') - x6) / T_f'
    x7 = C_N^v   vortex normal force                 x7' = G dC_V/dt - s_dot x7 / T_v'
    x8 = tau_v   vortex age (semichords)             x8' = s_dot (stalled),  -s_dot x8 (not stalled)

    C_N^P = C_N^C + C_N^I     the attached (potential) normal force: circulatory + impulsive (section.py)
    alpha_f = x5 / C_Na       the angle that the lagged pressure corresponds to (from the zero-lift angle)
    f' = f(|alpha_f|)         Kirchhoff separation point, exponential fit (alpha1, S1, S2; its break at alpha1
                              rounded C3 over about 1 deg, section.py item 4); while the flow
                              reattaches (f(|alpha_f|) > f'') while |alpha_E| falls,
                              f' = max(f(|alpha_f|; alpha1 - dalpha1), f''): the break angle lowered by dalpha1
                              (Leishman & Beddoes 1989), so the reattachment starts later on the way down; at a
                              held angle the steady state is the static f
    stalled: |x5| > C_N1      leading-edge separation criterion (Beddoes' critical C_N')
    vortex phase u = x8 mod 2 T_vl: while the section stays stalled a new vortex is shed every 2 T_vl
              (secondary vortices, Leishman & Beddoes 1989; the period as in public Beddoes-Leishman codes)
    vortex passed: u > T_vl
    T_f' = T_f / 2 separating while stalled, T_f separating otherwise; reattaching: 4 T_f while stalled with the
           vortex on the airfoil, T_f stalled after it, 2 T_f below C_N1 (slower reattachment; the modifications
           of Leishman & Beddoes 1989 and Leishman 2006 ch. 9, in the form of public Beddoes-Leishman codes)
    C_V = C_N^C (1 - K_N),  K_N = ((1 + sqrt f'')/2)^2     the circulation the separation no longer carries
    dC_V/dt = C_Na [alpha_E' (1 - K_N) - (alpha_E - alpha0) dK_N/dt],  dK_N/dt = -(1 + sqrt f'')/(4 sqrt f'') x6'
    G = 1 while stalled, u <= T_vl and |alpha_E| rising (the vortex builds up while it sits on the airfoil)
    T_v' = T_v until the vortex passes the trailing edge, T_v / 2 after it
    The vortex ODE is the continuous form of Leishman & Beddoes' recursion C_v(n) = C_v(n-1) e^{-ds/T_v} +
    (C_V(n) - C_V(n-1)) e^{-ds/(2 T_v)}: a Duhamel integral of dC_V with exponential decay.

Loads that section.py forms from these (coefficients; circulatory part with f'' in place of the static f):

    C_N = C_Na K_N (alpha_E - alpha0) + C_N^I + C_N^v                 (+ C_D0 sin alpha, section.py)
    C_C = eta C_Na (alpha_E - alpha0) alpha_E sqrt f'' phi,  phi = f''^{D_f (|C_N'| - C_N1)/2} once stalled, else 1
          (the leading-edge suction lost after leading-edge separation; Leishman & Beddoes 1989's D_f)
    C_M = [K0 + K1 (1 - f'') + K2 sin(pi f''^2)] C_Na K_N (alpha_E - alpha0) + C_M0 - x_v C_N^v
          x_v = 0.20 (1 - cos(pi min(u / T_vl, 1)))   vortex centre of pressure aft of c/4 (L & B 1989)

Units: SI (s, rad); the states are dimensionless.
"""

from __future__ import annotations

import math

import numba

__all__ = ["kirchhoff_separation_point", "separated_flow", "separated_flow_decay_rates", "N_SEPARATED_STATES",
           "VORTEX_CP_TRAVEL", "KIRCHHOFF_ROUNDING"]

N_SEPARATED_STATES = 4
"""x5..x8 of the module docstring, after section.py's four attached-flow states."""
VORTEX_CP_TRAVEL = 0.20
"""Fraction of chord the vortex centre of pressure travels aft of c/4, times 2 (Leishman & Beddoes 1989)."""
UNLOADING_RATE = 1e-6
"""rad per semichord: |alpha_E| falls faster than this for the reattachment offset dalpha1 (not round-off)."""
KIRCHHOFF_ROUNDING = math.radians(1.0)
"""rad: the nominal half-width in alpha of the C3 rounding of the Kirchhoff break at alpha1 (section.py item 4: a
kink there would cost the RK4 step its order at every crossing)."""
_F_MIN = 1e-3
"""Floor on f'' for sqrt and its inverse (the Kirchhoff fit's own floor is 0.04)."""


@numba.njit(cache=True, _nrt=False)
def kirchhoff_separation_point(a_abs, alpha1, S1, S2):
    """Separation point f(|alpha|) of theory.md 3.4 (Leishman & Beddoes 1989 exponential fit), its break at
    alpha1 rounded C3 (section.py, item 4): with g = |alpha| - alpha1, f1 = 1 - 0.3 e^(g/S1), f2 = 0.04 +
    0.66 e^(-g/S2) and d = f1 - f2, where |d| < w and g < g_m the smooth minimum (f1 + f2)/2 - w P(d/w),
    P(x) = (5 + 15 x^2 - 5 x^4 + x^6)/32 (= |x|/2 with three derivatives at |x| = 1); elsewhere the published
    branches.  g_m = ln(r)/(1/S1 + 1/S2), r = 0.66 S1/(0.3 S2), is where d peaks (d_max) on g > 0, and
    w = min(KIRCHHOFF_ROUNDING (0.66/S2 - 0.3/S1), 0.75 d_max): the slope jump times the half-width, kept below
    d_max so that the rounding ends before f1 turns back toward f2.  No rounding when r <= 1 (no such break)."""
    g = a_abs - alpha1
    r = 0.66 * S1 / (0.3 * S2)
    if r > 1.0 and g > -(S1 + S2):
        g_m = math.log(r) / (1.0 / S1 + 1.0 / S2)
        if g < g_m:
            f1 = 1.0 - 0.3 * math.exp(g / S1)
            f2 = 0.04 + 0.66 * math.exp(-g / S2)
            d_max = 0.96 - 0.3 * math.exp(g_m / S1) - 0.66 * math.exp(-g_m / S2)
            w = min(KIRCHHOFF_ROUNDING * (0.66 / S2 - 0.3 / S1), 0.75 * d_max)
            x = (f1 - f2) / w
            if abs(x) < 1.0:
                x2 = x * x
                return 0.5 * (f1 + f2) - w * (5.0 + x2 * (15.0 + x2 * (-5.0 + x2))) * (1.0 / 32.0)
            return f1 if g <= 0.0 else f2
    if g <= 0.0:
        return 1.0 - 0.3 * math.exp(g / S1)
    return 0.04 + 0.66 * math.exp(-g / S2)


@numba.njit(cache=True, _nrt=False)
def separated_flow_decay_rates(s_dot, w_f, x, C_Na, alpha1, S1, S2, T_p, T_f, C_N1, T_v, T_vl):
    """(l5, l6, l7, l8, stalled, passed, f', separating): the decay rates (1/s, <= 0) of x5..x8 at the states x
    -- x_i' = l_i x_i + forcing -- the separation point f' = f(|alpha_f|) and whether the flow separates
    further (module docstring)."""
    x5 = x[4]
    stalled = abs(x5) > C_N1
    passed = _vortex_phase(x[7], T_vl) > T_vl  # secondary vortices: a new one every 2 T_vl while stalled
    f_lag = kirchhoff_separation_point(abs(x5) / C_Na, alpha1, S1, S2)
    rate = w_f * s_dot
    separating = (1.0 - f_lag) > x[5]
    if separating:  # faster once the leading edge has separated
        tf = 0.5 * T_f if stalled else T_f
    elif stalled:  # reattaching against a shed vortex: slower while it sits on the airfoil
        tf = T_f if passed else 4.0 * T_f
    else:  # reattaching below the critical C_N'
        tf = 2.0 * T_f
    return (-rate / T_p, -rate / tf, _vortex_decay(rate, T_v, passed), 0.0 if stalled else -rate, stalled, passed,
            f_lag, separating)


@numba.njit(cache=True, _nrt=False)
def _vortex_decay(rate, T_v, passed):
    """Decay rate of the vortex lift: T_v on the airfoil, T_v / 2 once past the trailing edge."""
    return -2.0 * rate / T_v if passed else -rate / T_v


@numba.njit(cache=True, _nrt=False)
def separated_flow(a_c, a_c_rate, C_NP, C_Na, s_dot, w_f, x, xdot, lam, alpha1, dalpha1, S1, S2, T_p, T_f, C_N1,
                   T_v, T_vl, D_f):
    """Write xdot[4:8] (module docstring) and, unless lam is None, their decay rates into lam[4:8] (the time
    loop's exponential step); return (f'', K_N, chord-force factor sqrt f'' phi, C_N^v, x_v).

    a_c = alpha_E - alpha0 (rad), a_c_rate its time derivative (rad/s), C_NP the potential normal force, C_Na
    the lift slope (/rad), s_dot = 2V/c (1/s), w_f the low-speed fade, x the section's states.
    """
    x5 = x[4]
    tau_v = x[7]
    l5, l6, l7, l8, stalled, passed, f_lag, separating = separated_flow_decay_rates(
        s_dot, w_f, x, C_Na, alpha1, S1, S2, T_p, T_f, C_N1, T_v, T_vl)
    if lam is not None:
        lam[4], lam[5], lam[6], lam[7] = l5, l6, l7, l8
    falling = -a_c_rate if a_c >= 0.0 else a_c_rate  # rate at which |alpha_E - alpha0| decreases
    if not separating and falling > UNLOADING_RATE * s_dot:
        # reattaching while the angle falls: toward the separation point of a break angle lowered by dalpha1,
        # never separating further (at a held angle the target is the static f again)
        f_lag = max(kirchhoff_separation_point(abs(x5) / C_Na, alpha1 - dalpha1, S1, S2), 1.0 - x[5])
    fpp = 1.0 - x[5]
    if fpp < _F_MIN:
        fpp = _F_MIN
    elif fpp > 1.0:
        fpp = 1.0
    sq = math.sqrt(fpp)
    K_N = 0.25 * (1.0 + sq) * (1.0 + sq)
    xdot[4] = l5 * (x5 - C_NP)
    d6 = l6 * (x[5] - (1.0 - f_lag))
    xdot[5] = d6
    d7 = l7 * x[6]
    if stalled and not passed and a_c * a_c_rate > 0.0:
        dK_N = -(1.0 + sq) / (4.0 * sq) * d6
        d7 += C_Na * (a_c_rate * (1.0 - K_N) - a_c * dK_N)
    xdot[6] = d7
    xdot[7] = w_f * s_dot if stalled else l8 * tau_v
    chord = sq
    if stalled:
        chord = sq * math.exp(0.5 * D_f * (abs(x5) - C_N1) * math.log(fpp))
    u = _vortex_phase(tau_v, T_vl) / T_vl
    if u > 1.0:
        u = 1.0
    x_v = VORTEX_CP_TRAVEL * (1.0 - math.cos(math.pi * u)) if tau_v > 0.0 else 0.0
    return fpp, K_N, chord, x[6], x_v


@numba.njit(cache=True, _nrt=False)
def _vortex_phase(tau_v, T_vl):
    """Age of the current vortex (semichords): tau_v modulo 2 T_vl."""
    period = 2.0 * T_vl
    return tau_v - period * math.floor(tau_v / period)
