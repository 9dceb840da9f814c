"""Standalone airfoil driver: time histories of the motion in, section coefficients out (same section kernel).

Integration (exact exponential update, first-order hold)
--------------------------------------------------------
The section's state equation is diagonal and linear in the states: xdot_i = l_i(t) x_i + g_i(t), where l_i and
g_i depend only on the inputs (U_T, U_P, pitch rate) -- ``section.section_state_coefficients`` returns them,
fade included.  Over a step h from t_n to t_n+1 the driver takes l_i constant at the mean of its end values and
g_i linear between its end values (first-order hold) and integrates exactly:

    z = l h,   E = e^z
    x(t_n+1) = E x(t_n) + g_n (E - 1)/l + (g_n+1 - g_n) (E - 1 - z)/(l z)       (series for |z| < 1e-6)

Exact for constant speed and piecewise-linear inputs, second order otherwise, and unconditionally stable:
the impulsive states' time constant K_a T_I (about 1 ms) need not be resolved.  The outputs at every sample are
then ``section_loads`` evaluated with the updated states.  The time grid may be non-uniform.

Conventions: alpha in rad, V in m/s (the section sees U_T = V cos alpha, U_P = V sin alpha), pitch rate in
rad/s (default: d alpha / dt of the unwrapped alpha by second-order differences, i.e. a pitching airfoil; pass
0 for a pure plunge-equivalent angle change).  C_L = C_N cos a + C_C sin a, C_D = C_N sin a - C_C cos a.

Units: SI.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from .airfoil import airfoil_model
from .bl_constants import DEFAULT_TIME_CONSTANT_FACTOR
from .section import (
    DEFAULT_BLEND_HI, DEFAULT_BLEND_LO, DEFAULT_FADE_SPEED, N_ATTACHED_STATES, N_SECTION_STATES, SectionOptions,
    effective_angle, section_loads, section_state_coefficients, separated_flow_coefficients,
)
from .tables import AirfoilTable, naca0012

__all__ = ["SectionHistory", "HarmonicPitch", "run_section", "run_section_uv", "harmonic_pitch",
           "integrate_section_history"]


@numba.njit(cache=True)
def _exponential_step(x0, lam0, lam1, g0, g1, h):
    """x(t + h) of x' = lam x + g, lam at the mean of its end values, g linear between g0 and g1 (docstring)."""
    lam = 0.5 * (lam0 + lam1)
    z = lam * h
    if abs(z) < 1e-6:
        E = 1.0 + z * (1.0 + 0.5 * z)
        phi1 = h * (1.0 + z * (0.5 + z / 6.0))
        phi2 = h * (0.5 + z * (1.0 / 6.0 + z / 24.0))
    else:
        E = math.exp(z)
        phi1 = (E - 1.0) / lam
        phi2 = (E - 1.0 - z) / (lam * z)
    return E * x0 + g0 * phi1 + (g1 - g0) * phi2


@numba.njit(cache=True)
def _separated_forcing(U_T, U_P, rate, chord, rho, a_sound, airfoil, opts, x, lam, g, xdot):
    """lam[4:8] and g[4:8] = xdot - lam x of the separated-flow states at the states x."""
    section_loads(U_T, U_P, rate, chord, rho, a_sound, airfoil, opts, x, xdot)
    separated_flow_coefficients(U_T, U_P, rate, chord, a_sound, airfoil, opts, x, lam)
    for k in range(N_ATTACHED_STATES, N_SECTION_STATES):
        g[k] = xdot[k] - lam[k] * x[k]


@numba.njit(cache=True)
def integrate_section_history(t, U_T, U_P, pitch_rate, chord, rho, a_sound, x0, airfoil, opts, work, states_out,
                              sec_out, alpha_E_out):
    """Exponential (first-order-hold) integration of the section states over the samples t (module docstring).

    airfoil: ``Airfoil``; opts: ``SectionOptions``; work (5, N_SECTION_STATES) scratch; states_out
    (n, N_SECTION_STATES); sec_out (n, 8) = (F_N, F_C, M, alpha, V, C_N, C_C, C_M); alpha_E_out (n,).
    """
    n = t.shape[0]
    lam0 = work[0]
    g0 = work[1]
    lam1 = work[2]
    g1 = work[3]
    xdot = work[4]
    for k in range(N_SECTION_STATES):
        states_out[0, k] = x0[k]
    section_state_coefficients(U_T[0], U_P[0], pitch_rate[0], chord, a_sound, airfoil, opts, lam0, g0)
    _separated_forcing(U_T[0], U_P[0], pitch_rate[0], chord, rho, a_sound, airfoil, opts, states_out[0], lam0, g0,
                       xdot)
    r = section_loads(U_T[0], U_P[0], pitch_rate[0], chord, rho, a_sound, airfoil, opts, states_out[0], xdot)
    for m in range(8):
        sec_out[0, m] = r[m]
    alpha_E_out[0] = effective_angle(U_T[0], U_P[0], pitch_rate[0], chord, a_sound, airfoil, opts, states_out[0])
    for i in range(n - 1):
        h = t[i + 1] - t[i]
        x = states_out[i + 1]
        for k in range(N_SECTION_STATES):
            x[k] = states_out[i, k]
        section_state_coefficients(U_T[i + 1], U_P[i + 1], pitch_rate[i + 1], chord, a_sound, airfoil, opts, lam1,
                                   g1)
        for k in range(N_ATTACHED_STATES):
            x[k] = _exponential_step(states_out[i, k], lam0[k], lam1[k], g0[k], g1[k], h)
        # the separated-flow states in cascade, each forced by the states already advanced (dynamic_stall.py):
        # C_N' and tau_v by the attached ones, then 1 - f'' by C_N', then the vortex lift by f''
        if opts.dynamic_stall > 0.0:
            for group in range(3):
                _separated_forcing(U_T[i + 1], U_P[i + 1], pitch_rate[i + 1], chord, rho, a_sound, airfoil, opts, x,
                                   lam1, g1, xdot)
                for k in ((4, 7), (5, 5), (6, 6))[group]:
                    x[k] = _exponential_step(states_out[i, k], lam0[k], lam1[k], g0[k], g1[k], h)
            _separated_forcing(U_T[i + 1], U_P[i + 1], pitch_rate[i + 1], chord, rho, a_sound, airfoil, opts, x,
                               lam1, g1, xdot)
        for k in range(N_SECTION_STATES):
            lam0[k] = lam1[k]
            g0[k] = g1[k]
        r = section_loads(U_T[i + 1], U_P[i + 1], pitch_rate[i + 1], chord, rho, a_sound, airfoil, opts, x, xdot)
        for m in range(8):
            sec_out[i + 1, m] = r[m]
        alpha_E_out[i + 1] = effective_angle(U_T[i + 1], U_P[i + 1], pitch_rate[i + 1], chord, a_sound, airfoil,
                                             opts, x)


@dataclass(frozen=True)
class SectionHistory:
    """Driver output, one entry per time sample (SI; angles in rad; loads per unit span)."""

    t: np.ndarray
    alpha: np.ndarray
    V: np.ndarray
    C_N: np.ndarray
    C_C: np.ndarray
    C_M: np.ndarray
    C_L: np.ndarray
    C_D: np.ndarray
    alpha_E: np.ndarray
    states: np.ndarray  # (n, 8): xi1, xi2, x3, eta4 (section.py), C_N', 1 - f'', C_N^v, tau_v (dynamic_stall.py)
    F_N: np.ndarray
    F_C: np.ndarray
    M: np.ndarray


@dataclass(frozen=True)
class HarmonicPitch:
    """alpha(t) = mean + amplitude sin(omega t), omega = 2 V k / c, at constant V = mach a (SI, rad)."""

    t: np.ndarray
    alpha: np.ndarray
    pitch_rate: np.ndarray
    V: float
    omega: float
    k: float
    mach: float
    points_per_cycle: int


def harmonic_pitch(mean, amplitude, k, mach, chord, cycles=6, points_per_cycle=400, a_sound=340.3) -> HarmonicPitch:
    """Sinusoidal pitch about the quarter chord: mean, amplitude in rad, reduced frequency k = omega c / (2 V)."""
    V = float(mach) * float(a_sound)
    if not (V > 0 and k > 0 and chord > 0 and cycles >= 1 and points_per_cycle >= 8):
        raise ValueError("harmonic_pitch: need mach, k, chord > 0, cycles >= 1, points_per_cycle >= 8")
    omega = 2.0 * V * float(k) / float(chord)
    n = int(cycles) * int(points_per_cycle) + 1
    t = np.linspace(0.0, int(cycles) * 2.0 * math.pi / omega, n)
    alpha = mean + amplitude * np.sin(omega * t)
    rate = amplitude * omega * np.cos(omega * t)
    return HarmonicPitch(t=t, alpha=alpha, pitch_rate=rate, V=V, omega=omega, k=float(k), mach=float(mach),
                         points_per_cycle=int(points_per_cycle))


def _options(options):
    opts = dict(tc_factor=DEFAULT_TIME_CONSTANT_FACTOR, fade_speed=DEFAULT_FADE_SPEED, blend_lo=DEFAULT_BLEND_LO,
                blend_hi=DEFAULT_BLEND_HI, dynamic_stall=False, bl_table=None, constants="auto", table=None,
                x0=None)
    if "time_constant_factor" in options:  # the long name of tc_factor
        if "tc_factor" in options:
            raise TypeError("give tc_factor or time_constant_factor, not both")
        options = dict(options)
        options["tc_factor"] = options.pop("time_constant_factor")
    unknown = set(options) - set(opts)
    if unknown:
        raise TypeError(f"unknown option(s) {sorted(unknown)}; known: {sorted(opts)}")
    opts.update(options)
    if opts["table"] is None:
        opts["table"] = naca0012()
    if not isinstance(opts["table"], AirfoilTable):
        raise TypeError("option 'table' must be an AirfoilTable")
    if opts["bl_table"] is not None:  # the older name of an explicit constants array
        opts["constants"] = opts["bl_table"]
    airfoil = airfoil_model(opts["table"], opts["constants"])
    section = SectionOptions(*(float(opts[k]) for k in SectionOptions._fields))
    return opts, airfoil, section


def run_section_uv(t, U_T, U_P, chord, a_sound=340.3, rho=1.225, pitch_rate=0.0, **options) -> SectionHistory:
    """General form: time histories of U_T, U_P (m/s) and the pitch rate (rad/s, array or scalar)."""
    t = np.ascontiguousarray(t, dtype=np.float64)
    n = t.size
    if n < 1 or t.ndim != 1 or (n > 1 and not np.all(np.diff(t) > 0)):
        raise ValueError("t must be a 1-D strictly increasing array")
    U_T = np.ascontiguousarray(np.broadcast_to(np.asarray(U_T, dtype=np.float64), (n,)))
    U_P = np.ascontiguousarray(np.broadcast_to(np.asarray(U_P, dtype=np.float64), (n,)))
    rate = np.ascontiguousarray(np.broadcast_to(np.asarray(pitch_rate, dtype=np.float64), (n,)))
    o, airfoil, section = _options(options)
    ns = N_SECTION_STATES
    x0 = np.zeros(ns)
    if o["x0"] is not None:  # the four attached states alone are accepted (the others then start at 0)
        given = np.ascontiguousarray(o["x0"], dtype=np.float64).ravel()
        if given.size not in (N_ATTACHED_STATES, ns):
            raise ValueError(f"x0: expected {N_ATTACHED_STATES} or {ns} states, got {given.size}")
        x0[:given.size] = given
    states = np.empty((n, ns))
    sec = np.empty((n, 8))
    aE = np.empty(n)
    work = np.zeros((5, ns))
    integrate_section_history(t, U_T, U_P, rate, float(chord), float(rho), float(a_sound), x0, airfoil, section,
                              work, states, sec, aE)
    alpha = sec[:, 3]
    CN, CC = sec[:, 5], sec[:, 6]
    ca, sa = np.cos(alpha), np.sin(alpha)
    return SectionHistory(t=t, alpha=alpha, V=sec[:, 4], C_N=CN, C_C=CC, C_M=sec[:, 7], C_L=CN * ca + CC * sa,
                          C_D=CN * sa - CC * ca, alpha_E=aE, states=states, F_N=sec[:, 0], F_C=sec[:, 1],
                          M=sec[:, 2])


def run_section(t, alpha, V, chord, a_sound=340.3, rho=1.225, pitch_rate=None, **options) -> SectionHistory:
    """Section response to a prescribed alpha(t) (rad) and speed V(t) (m/s, array or scalar).

    pitch_rate: rad/s (array or scalar); default d(alpha)/dt (pitching airfoil).  Options: tc_factor (0.75; also
    accepted as time_constant_factor),
    fade_speed (1 m/s), blend_lo / blend_hi (22 / 32 deg, in rad), table (AirfoilTable, default naca0012()),
    constants (Beddoes-Leishman constants for ``airfoil_model``: "auto" (default: the tabulated NACA 0012 set for
    the packaged tables, fitted to any other), "naca0012", "fit" or an array), bl_table (an array, same as
    constants=array), x0 (initial states, default 0).
    """
    t = np.asarray(t, dtype=np.float64)
    alpha = np.broadcast_to(np.asarray(alpha, dtype=np.float64), t.shape)
    V = np.broadcast_to(np.asarray(V, dtype=np.float64), t.shape)
    if pitch_rate is None:
        pitch_rate = np.gradient(np.unwrap(alpha), t) if t.size > 1 else 0.0
    return run_section_uv(t, V * np.cos(alpha), V * np.sin(alpha), chord, a_sound=a_sound, rho=rho,
                          pitch_rate=pitch_rate, **options)
