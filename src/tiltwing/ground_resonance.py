"""Ground resonance: the regressing lag mode against the fuselage on its gear (glue and reference solution).

Reference solution (written here from Coleman & Feingold, NACA TR-1351, 1958, in the multiblade form of
Johnson, Helicopter Theory, 1980, sec. 12.4). The hub translates along x on the gear (mass M of the whole
aircraft, spring k_x, damper c_x); n_b >= 3 rigid blades lag about hinges at radius e (first and second mass
moments S, I about the hinge; lag spring k, damper c; zeta > 0 back). With zeta_k = zeta_1c cos psi_k +
zeta_1s sin psi_k (the other multiblade components do not couple with the hub), the linear equations are

    M x'' + c_x x' + k_x x + (n_b / 2) S zeta_1s'' = 0
    I (zeta_1c'' + 2 Omega zeta_1s' - Omega^2 zeta_1c) + c (zeta_1c' + Omega zeta_1s) + I nu^2 zeta_1c = 0
    I (zeta_1s'' - 2 Omega zeta_1c' - Omega^2 zeta_1s) + c (zeta_1s' - Omega zeta_1c) + I nu^2 zeta_1s + S x'' = 0
    I nu^2 = e S Omega^2 + k                                                     (rotating lag frequency)

(the blade element at rho from the hinge sits at x + e cos psi + rho cos(psi - zeta); the hub's acceleration
is a uniform inertial field on the blade). The fixed-frame regressing lag mode has frequency |Omega - nu|;
where it meets the body frequency sqrt(k_x/M) the two can coalesce into an unstable pair unless both are
damped enough (Coleman's criterion). The stability boundary is where the largest real part of the six
eigenvalues crosses zero.

The model's boundary comes from the full tilt-wing model on its gear in vacuum (periodic.make_rig with
ground=True and nothing clamped), linearised over its free coordinates about the undeflected rotor at each
rotor speed (linear.py) and put in multiblade coordinates; the mode's growth is the largest real part among its lag and fuselage-x modes
(modes.py names them). ``time_response`` flies the same rig nonlinear from a cyclic lag kick.
Units: SI (kg, m, N, s, rad).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import xarray as xr
from scipy.optimize import brentq

from . import periodic
from .linear import linearize, structural_state_index, to_multiblade
from .modes import mode_names


GROWTH_TOL = 1e-6  # 1/s: growth below this is neutral (round-off of the finite-difference Jacobian)


@dataclass(frozen=True)
class ColemanRotor:
    """The Coleman-Feingold model's data (SI)."""

    M: float  #: mass on the gear, kg
    k_x: float  #: N/m
    c_x: float  #: N s/m
    n_b: int
    e: float  #: lag hinge radius, m
    S: float  #: first mass moment about the lag hinge, kg m
    I: float  #: second mass moment about the lag hinge, kg m^2
    k: float  #: lag spring, N m/rad
    c: float  #: lag damper, N m s/rad

    @classmethod
    def from_aircraft(cls, ac) -> "ColemanRotor":
        g, r = ac.landing_gear, ac.rotor
        return cls(M=ac.total_mass_kg, k_x=g.stiffness_x_N_per_m, c_x=g.damping_x_N_s_per_m, n_b=r.blades,
                   e=r.lag_hinge_m, S=ac.lag_first_moment_kg_m, I=ac.lag_inertia_kg_m2,
                   k=r.lag_spring_N_m_per_rad, c=r.lag_damper_N_m_s_per_rad)


def coleman_matrix(p: ColemanRotor, omega: float) -> np.ndarray:
    """The first-order system matrix of (x, zeta_1c, zeta_1s) and their rates (module docstring)."""
    Mm = np.array([[p.M, 0.0, 0.5 * p.n_b * p.S], [0.0, p.I, 0.0], [p.S, 0.0, p.I]])
    stiff = p.e * p.S * omega**2 + p.k - p.I * omega**2
    K = np.array([[p.k_x, 0.0, 0.0], [0.0, stiff, p.c * omega], [0.0, -p.c * omega, stiff]])
    C = np.array([[p.c_x, 0.0, 0.0], [0.0, p.c, 2.0 * p.I * omega], [0.0, -2.0 * p.I * omega, p.c]])
    Mi = np.linalg.inv(Mm)
    return np.block([[np.zeros((3, 3)), np.eye(3)], [-Mi @ K, -Mi @ C]])


def coleman_growth(p: ColemanRotor, omega: float) -> float:
    """Largest real part of the reference's eigenvalues (1/s; > 0 unstable)."""
    return float(np.linalg.eigvals(coleman_matrix(p, omega)).real.max())


def model_growth(rig) -> float:
    """Largest real part (1/s) among the lag and fuselage-x modes of the model on its gear (a vacuum ground
    rig from ``ground_rig``) about the undeflected rotor."""
    y = periodic.flight_state(rig, 0.0, 0.0, 0.0, 0.0, 0.0)
    lin = linearize(rig, y=y, index=structural_state_index(rig.layout))
    # the hub's x is a fixed-frame coordinate, the blades' lag rotating ones: only in multiblade
    # coordinates is the system time-invariant (A at one azimuth alone is not)
    a = rig.layout.addr
    lin = to_multiblade(lin, rig.layout, float(y[a.q + a.azimuth]), rig.omega)
    s, V = np.linalg.eig(lin.A)
    names = mode_names(lin, V, float(rig.model.rotor.radius))
    keep = np.array([n.startswith("lag") or n == "fuselage x" for n in names])
    return float(s.real[keep].max())


def ground_rig(aircraft, omega: float):
    """The aircraft on its gear in vacuum, rotor held at omega, nothing clamped."""
    return periodic.make_rig(aircraft, omega, vacuum=True, clamp=(), ground=True)


def unstable_ranges(growth, omegas, tol: float = GROWTH_TOL) -> list[tuple[float, float]]:
    """The rotor-speed intervals where growth(omega) > tol (1/s): sign changes on the grid ``omegas``,
    refined by Brent's method to 1e-4 rad/s; an interval open at the grid's end ends at that end. The
    tolerance keeps undamped modes (zero lag damper: Re s = 0 to round-off) out."""
    def f(o):
        return growth(o) - tol

    g = np.array([f(o) for o in omegas])
    out, lo = [], (omegas[0] if g[0] > 0 else None)
    for i in range(1, len(omegas)):
        if (g[i - 1] > 0) != (g[i] > 0):
            root = brentq(f, omegas[i - 1], omegas[i], xtol=1e-4)
            if g[i] > 0:
                lo = root
            else:
                out.append((lo, root))
                lo = None
    if lo is not None:
        out.append((lo, omegas[-1]))
    return out


def boundary(aircraft, dampers, omegas, use_model: bool = True) -> xr.Dataset:
    """The unstable rotor-speed interval (first one) of the reference and of the model for each lag damper
    (N m s/rad) on the grid ``omegas`` (rad/s); NaN where stable throughout."""
    ref = np.full((len(dampers), 2), np.nan)
    mod = np.full((len(dampers), 2), np.nan)
    for i, c in enumerate(dampers):
        p = replace(ColemanRotor.from_aircraft(aircraft), c=float(c))
        r = unstable_ranges(lambda o: coleman_growth(p, o), omegas)
        if r:
            ref[i] = r[0]
        if use_model:
            ac = with_lag_damper(aircraft, float(c))
            r = unstable_ranges(lambda o: model_growth(ground_rig(ac, o)), omegas)
            if r:
                mod[i] = r[0]
    return xr.Dataset({
        "reference_rad_s": (("lag_damper_N_m_s_per_rad", "bound"), ref,
                            {"units": "rad/s", "long_name": "Coleman-Feingold unstable rotor speeds"}),
        "model_rad_s": (("lag_damper_N_m_s_per_rad", "bound"), mod,
                        {"units": "rad/s", "long_name": "model unstable rotor speeds"}),
    }, coords={"lag_damper_N_m_s_per_rad": ("lag_damper_N_m_s_per_rad", np.asarray(dampers, float),
                                            {"units": "N m s/rad"}), "bound": ["lower", "upper"]},
        attrs={"lag_spring_N_m_per_rad": aircraft.rotor.lag_spring_N_m_per_rad,
               "gear_damping_x_N_s_per_m": aircraft.landing_gear.damping_x_N_s_per_m})


def with_lag_damper(aircraft, c: float):
    """A copy of the aircraft with lag damper c (N m s/rad)."""
    return aircraft.model_copy(update={"rotor": aircraft.rotor.model_copy(update={"lag_damper_N_m_s_per_rad": c})})


def time_response(aircraft, omega: float, seconds: float = 4.0, kick_deg: float = 1.0):
    """Fly the nonlinear model on its gear (vacuum, rotor held at omega) from a cyclic lag kick zeta_k =
    kick cos psi_k; returns (t, x) at the start of every revolution and the growth rate (1/s) of x's
    envelope, a least-squares line through log |x| over the revolution maxima of the second half."""
    rig = ground_rig(aircraft, omega)
    a = rig.layout.addr
    y = periodic.flight_state(rig, 0.0, 0.0, 0.0, 0.0, 0.0)
    nb = len(a.lag)
    y[a.q + a.lag] = kick_deg * math.pi / 180 * np.cos(2 * math.pi * np.arange(nb) / nb)
    n_rev = int(math.ceil(seconds * omega / (2 * math.pi)))
    peaks, times = [], []
    for n in range(n_rev):
        states, _ = periodic.march(rig, y, 1, record=True)
        peaks.append(np.abs(states[:, a.q + a.x]).max())
        times.append((n + 1) * 2 * math.pi / omega)
    t, pk = np.array(times), np.array(peaks)
    half = slice(len(t) // 2, None)
    rate = float(np.polyfit(t[half], np.log(pk[half]), 1)[0])
    return t, pk, rate
