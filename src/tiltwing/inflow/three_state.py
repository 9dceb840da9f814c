"""Three-state Pitt-Peters dynamic inflow, dimensional form (valid through Omega = 0).

Equations (docs/inflow.md, docs/theory.md section 5.2; Pitt & Peters 1981, Vertica 5(1); Peters & HaQuang
1988, JAHS 33(4); Chen 1989, NASA TM 102219)
----------------------------------------------------------------------------------------------------------
Induced velocity over the disk, positive along -n (downwash), r from the hub, psi the blade azimuth:

    v(r, psi) = v0 + (r/R) (v1c cos psi + v1s sin psi)                                   (m/s)

The nondimensional model M dlambda/dpsi + V L^-1 lambda = (C_T, C_Mc, C_Ls), multiplied by rho A (Omega R)^2
with lambda = v / (Omega R), becomes (Omega drops out, as in the uniform model of pitt_peters.py):

    rho A [ R M dv/dt + V L^-1 v ] = ( T, M_c / R, L_s / R )

    M    = diag(M11, 16/(45 pi), 16/(45 pi))         apparent masses; M11 as in the uniform model
    a    = V_ax + v0                                  axial flow through the disk (m/s)
    V_T  = sqrt(V_ip^2 + a^2)                         mass-flow velocity of the mean state (m/s)
    V_m  = (V_ip^2 + a (a + v0)) / V_T               mass-flow velocity of the harmonic states (m/s)
    chi  = atan(V_ip / |a|)                           wake skew angle from the shaft, in [0, 90 deg]
    k    = (15 pi / 64) tan(chi / 2),   tan(chi/2) = V_ip / (V_T + |a|)
    L    = [[1/2, -k, 0], [k, 4 cos chi / (1 + cos chi), 0], [0, 0, 4 / (1 + cos chi)]]
    T    = thrust along n (N); M_c = sum dT r cos psi, L_s = sum dT r sin psi (N m): the first moments of the
           thrust distribution, i.e. the aerodynamic hub pitch and roll moments (positive when the thrust is
           larger at psi = 0 and at psi = 90 deg)

L, the forcing and the harmonics are written in wind axes (psi measured from the downstream direction of the
in-plane flow). The states are kept in shaft axes (psi from the rotor's azimuth origin), and rotated into
wind axes by the azimuth psi_w of the downstream direction: (v1c_w, v1s_w) = rot(-psi_w) (v1c, v1s).

Properties (tests/inflow/test_inflow_three_state.py):
* Axial flow and hover (V_ip = 0, chi = 0, k = 0): the v0 row is the uniform model, 2 V_T v0 = T / (rho A).
* Edgewise flow with no hub moment: steady v1c_w / v0 = 2 k = (15 pi / 32) tan(chi / 2), the Pitt-Peters
  longitudinal gradient (Glauert's form v = v0 (1 + k_x (r/R) cos psi) with k_x = (15 pi / 32) tan(chi / 2)).
* Hover, harmonic states: V_m = 2 v0, L_ss = L_cc = 2: v1s = L_s / (rho A R v0), the local momentum theory
  of a linearly varying loading.
* det of the (0, c) block, L_cc / 2 + k^2 > 0: never singular. chi uses |a|, so the reversed flow of the
  windmill brake state is the mirror image of the normal state (as the uniform model).
* V_T = 0 (at rest): V_m = 0, k = 0; every rate is finite.

Units: SI (m, m/s, N, N m, kg/m^3, s).
"""

from __future__ import annotations

import math

import numba

M_HARMONIC = 16.0 / (45.0 * math.pi)
"""Apparent mass of the first-harmonic states, 16/(45 pi) = 0.1132 (Pitt & Peters 1981)."""

SKEW_COUPLING = 15.0 * math.pi / 64.0
"""Wake-skew coupling factor 15 pi / 64 of the Pitt-Peters L matrix (times tan(chi/2))."""


@numba.njit(cache=True)
def wake_skew(v0, V_ax, V_ip):
    """(V_T, V_m, cos chi, tan(chi/2)) of the disk flow (m/s, m/s, 1, 1); finite at V_T = 0."""
    a = V_ax + v0
    VT = math.sqrt(V_ip * V_ip + a * a)
    if VT <= 0.0:
        return 0.0, 0.0, 1.0, 0.0
    Vm = (V_ip * V_ip + a * (a + v0)) / VT
    cos_chi = abs(a) / VT
    tan_half = V_ip / (VT + abs(a))
    return VT, Vm, cos_chi, tan_half


@numba.njit(cache=True)
def three_state_rate(v, T, M_c, L_s, V_ax, V_ip, cos_w, sin_w, rho, R, M11, vdot):
    """dv/dt (m/s^2) of the three-state model into vdot (3,), v = (v0, v1c, v1s) in shaft axes (m/s).

    (T, M_c, L_s): thrust (N) and the first moments of the thrust distribution in shaft axes (N m);
    (cos_w, sin_w): the shaft-axes azimuth of the downstream in-plane flow direction (module docstring).
    """
    VT, Vm, cchi, th = wake_skew(v[0], V_ax, V_ip)
    k = SKEW_COUPLING * th
    Lcc = 4.0 * cchi / (1.0 + cchi)
    det = 0.5 * Lcc + k * k
    # states and forcing into wind axes
    vc = v[1] * cos_w + v[2] * sin_w
    vs = -v[1] * sin_w + v[2] * cos_w
    rhoA = rho * math.pi * R * R
    fc = (M_c * cos_w + L_s * sin_w) / (rhoA * R)
    fs = (-M_c * sin_w + L_s * cos_w) / (rhoA * R)
    r0 = (T / rhoA - VT * (Lcc * v[0] + k * vc) / det) / (M11 * R)
    rc = (fc - Vm * (-k * v[0] + 0.5 * vc) / det) / (M_HARMONIC * R)
    rs = (fs - Vm * vs * (1.0 + cchi) / 4.0) / (M_HARMONIC * R)
    vdot[0] = r0
    vdot[1] = rc * cos_w - rs * sin_w
    vdot[2] = rc * sin_w + rs * cos_w


def pitt_peters_gradient(chi: float) -> float:
    """k_x = (15 pi / 32) tan(chi / 2): the steady v1c / v0 in wind axes with no hub moment (chi in rad)."""
    return 2.0 * SKEW_COUPLING * math.tan(0.5 * chi)
