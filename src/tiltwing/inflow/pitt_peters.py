"""Pitt-Peters uniform dynamic inflow, dimensional form (valid through Omega = 0).

Equation (docs/theory.md section 5; Pitt & Peters 1981; Peters & HaQuang 1988, JAHS 33(4))
-----------------------------------------------------------------------------------------
The nondimensional uniform equation in rotor time, M11 dlambda0/dpsi + 2 V_T lambda0 = C_T, is multiplied by
rho A (Omega R)^2 and rewritten with the induced velocity v0 = lambda0 Omega R (m/s) as the state. Omega then
drops out, so the same equation holds during the spin-up from rest:

    rho A [ M11 R dv0/dt + 2 VT v0 ] = T,        VT = sqrt( V_ip^2 + (V_ax + v0)^2 ),   A = pi R^2

    T     rotor thrust along the shaft n (N), from the blade loads
    V_ax  component along n of the hub velocity relative to the air (m/s); climb / propeller mode > 0
    V_ip  magnitude of the in-plane part of that velocity (m/s), >= 0
    v0    uniform induced velocity (m/s), positive along -n (the hover downwash is positive);
          the mass flow through the disk is rho A VT and the axial flow through it is V_ax + v0
    M11   apparent-mass coefficient (dimensionless): 8/(3 pi) (Peters, the disk's apparent mass) or
          128/(75 pi) (MBDyn's "corrected" value).  Default: 8/(3 pi).

Steady state = momentum theory: 2 VT v0 = T / (rho A).  Hover: v_h = sqrt(T / (2 rho A)).
Linearised about hover: M11 R d(dv)/dt = -4 v_h dv, i.e. time constant tau_h = M11 R / (4 v_h).

What the uniform model does outside the normal working state (no fix is applied; this is the model)
------------------------------------------------------------------------------------------------------
* The equation is odd under (T, V_ax, v0) -> (-T, -V_ax, -v0).  A negative thrust (windmilling or braking
  propeller, V_ax > 0, T < 0) is the mirror image of a helicopter descent with positive thrust.
* Axial descent with T > 0 (V_ip = 0), x = v0 / v_h, a = V_ax / v_h:
    - a >= 0 (climb, hover):   one root, x = -a/2 + sqrt(a^2/4 + 1) (normal working state).
    - -2 < a < 0 (vortex-ring region):   momentum theory has no consistent stream tube; the uniform equation
      still has one steady root, the continuation of the normal branch above (x grows to 1 + sqrt 2 at
      a = -2).  It is smooth and stable; the thrust and power fluctuations and the empirical induced-velocity
      hump of the vortex-ring state are NOT represented.
    - a <= -2 (windmill brake state):   three roots.  The one nearest zero, x = -a/2 - sqrt(a^2/4 - 1)
      (V_ax + 2 v0 <= 0, the momentum-theory windmill-brake solution), is stable; the middle one is unstable;
      the largest (normal-branch continuation) is stable too.  Started from v0 = 0 the ODE reaches the
      physical windmill-brake root.
  By the mirror symmetry, a propeller windmilling at V_ax > 2 v_h(|T|) has the physical root
  v0 = -(V_ax/2 - sqrt(V_ax^2/4 - v_h^2)), reached from any start with V_ax + 2 v0 > 0 (e.g. from v0 = 0 or
  from the positive-thrust branch); for 0 < V_ax < 2 v_h(|T|) with T < 0 (mirror vortex ring) only the
  reversed-flow root exists.
* Edgewise flow (V_ip > 0) removes the degeneracy: VT >= V_ip > 0 and the root is unique and smooth for
  mu large enough (high mu: v0 ~ T / (2 rho A V)).
* At T = 0, v0 = 0, V = 0 the right-hand side is 0 (finite); near it, v0 decays like 1/t rather than
  exponentially, since the damping 2 VT vanishes with v0.

Units: SI (m, m/s, N, kg/m^3, s).
"""

from __future__ import annotations

import math

import numba
import numpy as np

M11_PETERS = 8.0 / (3.0 * math.pi)
"""Apparent-mass coefficient of the uniform inflow state, 8/(3 pi) = 0.8488 (Pitt & Peters)."""

M11_CORRECTED = 128.0 / (75.0 * math.pi)
"""'Corrected' apparent-mass coefficient, 128/(75 pi) = 0.5432 (as used by MBDyn's uniform inflow)."""

_APPARENT_MASS = {"peters": M11_PETERS, "corrected": M11_CORRECTED}


def apparent_mass(name: str) -> float:
    """M11 for a named setting: "peters" (8/(3 pi), default choice) or "corrected" (128/(75 pi))."""
    key = str(name).strip().lower()
    try:
        return _APPARENT_MASS[key]
    except KeyError:
        raise ValueError(
            f"unknown inflow apparent mass {name!r}: expected one of {sorted(_APPARENT_MASS)}"
        ) from None


@numba.njit(cache=True)
def inflow_rate(v0, T, V_ax, V_ip, rho, R, M11):
    """dv0/dt (m/s^2) of the dimensional Pitt-Peters uniform inflow.

    rho A [M11 R dv0/dt + 2 VT v0] = T,  VT = sqrt(V_ip^2 + (V_ax + v0)^2),  A = pi R^2.
    Finite for every finite input with rho, R, M11 > 0 (no Omega, no division by a flow speed).
    """
    a = V_ax + v0
    VT = math.sqrt(V_ip * V_ip + a * a)
    A = math.pi * R * R
    return (T / (rho * A) - 2.0 * VT * v0) / (M11 * R)


@numba.njit(cache=True)
def disk_flow_components(vx, vy, vz, nx, ny, nz):
    """(V_ax, V_ip) from the hub velocity relative to the air (vx, vy, vz) and the unit shaft vector n.

    V_ax = v . n (climb / propeller mode positive);  V_ip = |v - (v . n) n| (m/s).
    """
    V_ax = vx * nx + vy * ny + vz * nz
    px = vx - V_ax * nx
    py = vy - V_ax * ny
    pz = vz - V_ax * nz
    return V_ax, math.sqrt(px * px + py * py + pz * pz)


def hover_induced_velocity(T: float, rho: float, R: float) -> float:
    """v_h = sqrt(|T| / (2 rho A)) (m/s)."""
    return math.sqrt(abs(T) / (2.0 * rho * math.pi * R * R))


def hover_time_constant(T: float, rho: float, R: float, M11: float) -> float:
    """Time constant (s) of a small inflow perturbation about hover: M11 R / (4 v_h).  Needs T != 0."""
    v_h = hover_induced_velocity(T, rho, R)
    if v_h <= 0.0:
        raise ValueError("hover_time_constant needs a nonzero thrust (the hover linearisation is singular at T = 0)")
    return M11 * R / (4.0 * v_h)


def _steady_residual(x, a, b):
    """x sqrt(b^2 + (a + x)^2) - 1, the normalised steady equation for T > 0."""
    return x * math.sqrt(b * b + (a + x) ** 2) - 1.0


def momentum_v0(T: float, V_ax: float, V_ip: float, rho: float, R: float) -> float:
    """Steady uniform induced velocity v0 (m/s): the root of 2 VT v0 = T / (rho A).

    Returns the root with the sign of T nearest to zero, i.e. the one the dynamic equation reaches from
    v0 = 0.  That is momentum theory's solution wherever momentum theory has one: normal working state in
    hover, climb and forward flight; windmill-brake state in axial descent faster than 2 v_h (and the mirror
    cases for T < 0).  In the vortex-ring region it returns the uniform model's own steady root (see the
    module docstring), which is not a momentum-theory solution.

    Method: in units of v_h (x = v0/v_h, a = V_ax/v_h, b = V_ip/v_h, T > 0 after the mirror symmetry) the root
    solves the quartic x^4 + 2a x^3 + (a^2 + b^2) x^2 - 1 = 0 with x > 0 (squaring adds no roots since VT >= 0);
    all its roots come from numpy.roots, the smallest positive one is kept and polished by
    bisection of the unsquared equation in a bracket around it.
    """
    if not (rho > 0.0 and R > 0.0):
        raise ValueError("momentum_v0 needs rho > 0 and R > 0")
    if T == 0.0:
        return 0.0
    sgn = 1.0 if T > 0.0 else -1.0
    v_h = hover_induced_velocity(T, rho, R)
    a = sgn * V_ax / v_h
    b = abs(V_ip) / v_h
    roots = np.roots([1.0, 2.0 * a, a * a + b * b, 0.0, -1.0])
    scale = 1.0 + abs(a) + b
    real = [r.real for r in roots if abs(r.imag) <= 1e-7 * scale and r.real > 0.0]
    # The residual is -1 at x = 0 and +inf at x -> inf, so a positive root always exists.
    x = min(real) if real else 1.0 / max(1.0, math.sqrt(a * a + b * b))
    # Polish on the unsquared equation inside a bracket around that root.
    f0 = _steady_residual(x, a, b)
    if abs(f0) <= 1e-14:
        return sgn * x * v_h
    step = 1e-9 * x
    if f0 < 0.0:
        lo, hi = x, x + step
        while _steady_residual(hi, a, b) < 0.0:
            step *= 2.0
            hi = x + step
    else:
        lo, hi = max(x - step, 0.0), x
        while _steady_residual(lo, a, b) > 0.0:  # f(0) = -1 ends this loop
            step *= 2.0
            lo = max(x - step, 0.0)
    # bisection to round-off (f(lo) < 0 <= f(hi)); at most ~60 halvings of a bracket of width ~1e-9 x
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if not (lo < mid < hi):
            break
        if _steady_residual(mid, a, b) < 0.0:
            lo = mid
        else:
            hi = mid
    return sgn * 0.5 * (lo + hi) * v_h
