"""Trim: steady flight of the whole model with the rotor in its periodic steady state (glue).

The fuselage has two translations (x forward, z up) and no pitch, so a steady flight has two force balances,
averaged over one rotor revolution in its periodic steady state (periodic.py):

    a_z(theta_0, delta) = <F_z,rotor + F_z,wing + F_z,fuselage> / M - g = 0      (vertical)
    a_x(theta_0, delta) = <F_x,rotor + F_x,wing + F_x,fuselage> / M             (horizontal)

Hover and vertical climb (delta = 0, V = 0, climb rate V_c): one unknown, the collective theta_0 (pitch at
0.75 R, where the twist is zero), from a_z = 0. Level flight at speed V: either the tilt delta is given and
a_x is what is left, the acceleration available at that tilt (steadily accelerating flight), or delta is
also unknown and a_x = 0 (steady level flight). The roots are found by the secant method (one unknown) or
Newton's method with a forward-difference Jacobian (two); every residual evaluation marches the rotor to its
periodic state from the last one (Peters & Hohenemser's time-marching trim; Johnson, Rotorcraft
Aeromechanics, 2013, sec. 18.4). The initial collective is blade-element momentum theory, theta_0.75 =
6 C_T / (sigma a) + 3/2 lambda (Johnson, Helicopter Theory, 1980, eq. 2.48).

A trim that does not converge raises TrimError naming the residual, its value and its limit; it is never
returned as a result. Units: SI inside; the report (trim_dataset) in SI with deg and kt copies labelled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import periodic
from .config import DEG, FT, KT

ACCEL_TOL = 1e-3  # m/s^2: trimmed force balance (1e-4 g)
MAX_ITER = 20


class TrimError(ValueError):
    """A trim that cannot exist or did not converge: which residual, its value and its limit."""

    def __init__(self, message: str, residual: str = "", value: float = float("nan"), limit: float = float("nan")):
        super().__init__(message)
        self.residual, self.value, self.limit = residual, value, limit


@dataclass
class Condition:
    """What to trim: speed (m/s, +X), climb rate (m/s), tilt (rad; None: solve it), rotor speed (rad/s)."""

    speed: float = 0.0
    climb: float = 0.0
    tilt: float | None = 0.0
    omega: float = 40.0


@dataclass
class Trim:
    """A converged trim: the unknowns, the revolution mean and the rig's periodic state."""

    condition: Condition
    collective: float  #: rad
    tilt: float  #: rad
    mean: periodic.RevolutionMean
    state: np.ndarray  #: the periodic state at the start of the revolution (rig layout)
    rig: periodic.Rig
    iterations: int
    extra: dict = field(default_factory=dict)


def check_condition(aircraft, cond: Condition) -> None:
    """Bad input as TrimError naming the field and its limit (the CLI turns it into exit code 2)."""
    if cond.tilt is not None and not 0.0 <= cond.tilt <= math.pi / 2 + 1e-12:
        raise TrimError(f"tilt_deg = {cond.tilt / DEG:g}: the wing tilt must be within [0, 90] deg", "tilt_deg",
                        cond.tilt / DEG, 90.0)
    if not cond.omega > 0.0 or cond.omega > 1.5 * aircraft_omega(aircraft):
        raise TrimError(f"rotor_speed_rad_s = {cond.omega:g}: must be in (0, {1.5 * aircraft_omega(aircraft):g}] "
                        "rad/s (1.5 x the nominal)", "rotor_speed_rad_s", cond.omega, 1.5 * aircraft_omega(aircraft))
    if cond.speed < 0.0:
        raise TrimError(f"speed_kt = {cond.speed / KT:g}: must be >= 0 kt", "speed_kt", cond.speed / KT, 0.0)
    a, R = aircraft.air.speed_of_sound_m_s, aircraft.rotor.radius_m
    tip = (cond.omega * R + cond.speed) / a
    if tip >= 1.0:
        top = (a - cond.omega * R) / KT
        raise TrimError(f"speed_kt = {cond.speed / KT:g}: the advancing blade tip would reach Mach {tip:.2f}; "
                        f"the rotor cannot fly above {top:.0f} kt at {cond.omega:g} rad/s (tip Mach 1)",
                        "speed_kt", cond.speed / KT, top)
    if abs(cond.climb) > 0.5 * cond.omega * R:
        raise TrimError(f"climb_ft_s = {cond.climb / FT:g}: beyond half the tip speed", "climb_ft_s",
                        cond.climb / FT, 0.5 * cond.omega * R / FT)


def aircraft_omega(aircraft) -> float:
    """The nominal rotor speed: the scenario default spin-up speed (rad/s)."""
    from .config import load_scenario

    return load_scenario().spin_up.rotor_speed_rad_s


def initial_collective(aircraft, cond: Condition, tilt: float) -> float:
    """theta_0.75 = 6 C_T/(sigma a) + 3/2 lambda, with C_T for the weight's share along the shaft."""
    r = aircraft.rotor
    vt = cond.omega * r.radius_m
    rho, A = aircraft.air.density_kg_m3, aircraft.disk_area_m2
    C_T = max(0.002, aircraft.weight_N * math.cos(tilt) / (rho * A * vt * vt))
    lam = (cond.speed * math.sin(tilt) + cond.climb * math.cos(tilt)) / vt + math.sqrt(C_T / 2.0)
    return 6.0 * C_T / (aircraft.solidity * 2.0 * math.pi) + 1.5 * lam


def _evaluate(rig, y, collective, tilt, tol):
    periodic.set_collective(rig, y, collective)
    periodic.set_tilt(rig, y, tilt)
    mean, _ = periodic.periodic_state(rig, y, tol=0.1 * tol)
    return mean


def _limits(sc_controller):
    return sc_controller.collective_min_deg * DEG, sc_controller.collective_max_deg * DEG


def solve_collective(aircraft, cond: Condition, rig=None, y=None, tilt=None, tol: float = ACCEL_TOL) -> Trim:
    """Trim the collective for |a_z| < tol (m/s^2) at the given tilt (cond.tilt or ``tilt``): hover, climb,
    or level flight at a given tilt (a_x is then the acceleration available). y: a warm start (rig layout)."""
    from .config import load_scenario

    check_condition(aircraft, cond)
    tilt = cond.tilt if tilt is None else tilt
    rig = rig or periodic.make_rig(aircraft, cond.omega)
    lo, hi = _limits(load_scenario().controller)
    th0 = float(np.clip(initial_collective(aircraft, cond, tilt), lo, hi))
    if y is None:
        v0 = math.sqrt(aircraft.weight_N / (2 * aircraft.air.density_kg_m3 * aircraft.disk_area_m2))
        y = periodic.flight_state(rig, cond.speed, cond.climb, tilt, th0, v0 if tilt < 1.0 else 1.0)
    else:
        th0 = float(y[rig.layout.addr.q + rig.layout.addr.pitch[0]])
    theta, mean, n = _secant(rig, y, th0, tilt, lo, hi, tol)
    return _converged(cond, theta, tilt, mean, y, rig, n)


def _secant(rig, y, th0, tilt, lo, hi, tol):
    """Secant iterations on a_z(theta) with the collective limits as walls."""
    th_a, f_a = th0, _evaluate(rig, y, th0, tilt, tol)
    if abs(f_a.accel_z) < tol:
        return th_a, f_a, 1
    th_b = float(np.clip(th0 + (1.0 if f_a.accel_z < 0 else -1.0) * DEG, lo, hi))
    f_b = _evaluate(rig, y, th_b, tilt, tol)
    for n in range(MAX_ITER):
        if abs(f_b.accel_z) < tol:
            return th_b, f_b, n + 2
        slope = (f_b.accel_z - f_a.accel_z) / (th_b - th_a) if th_b != th_a else float("nan")
        # thrust no longer rises with collective (stall, the wrong side of the thrust peak), or so little that
        # the root lies beyond the whole collective range (a thrust that cannot hold the weight)
        if not slope > 0.0 or abs(f_b.accel_z / slope) > hi - lo:
            raise TrimError(f"no trim: a_z = {f_b.accel_z:.3g} m/s^2 (limit {tol:g}) and the vertical force no "
                            f"longer rises with collective at {th_b / DEG:.2f} deg (rotor stall, or a thrust that "
                            "cannot hold the weight at this tilt and speed)", "accel_z", f_b.accel_z, tol)
        step = float(np.clip(-f_b.accel_z / slope, -10 * DEG, 10 * DEG))
        th_new = float(np.clip(th_b + step, lo, hi))
        if th_new == th_b:
            side = "maximum" if th_b == hi else "minimum"
            raise TrimError(f"trim cannot exist: a_z = {f_b.accel_z:.3g} m/s^2 (limit {tol:g}) at the "
                            f"{side} collective {th_b / DEG:g} deg (controller.collective_{side[:3]}_deg)",
                            "collective_deg", th_b / DEG, th_b / DEG)
        th_a, f_a = th_b, f_b
        th_b, f_b = th_new, _evaluate(rig, y, th_new, tilt, tol)
    raise TrimError(f"trim did not converge in {MAX_ITER} iterations: a_z = {f_b.accel_z:.3g} m/s^2 "
                    f"(limit {tol:g})", "accel_z", f_b.accel_z, tol)


def _converged(cond, theta, tilt, mean, y, rig, n) -> Trim:
    if mean.periodicity > rig.periodic_tol:
        raise TrimError(f"trim did not converge: the rotor is not periodic, |y(T) - y(0)| = {mean.periodicity:.3g}"
                        f" (limit {rig.periodic_tol:g} rad, m/s)", "periodicity", mean.periodicity, rig.periodic_tol)
    return Trim(condition=cond, collective=theta, tilt=tilt, mean=mean, state=mean.states[0].copy(), rig=rig,
                iterations=n)


def solve_level(aircraft, cond: Condition, tilt_guess: float | None = None) -> Trim:
    """Steady level flight at cond.speed: tilt and collective for a_x = a_z = 0 (the secant method on the
    tilt, the collective re-trimmed at each tilt by solve_collective, warm-started from the last)."""
    check_condition(aircraft, cond)
    rig = periodic.make_rig(aircraft, cond.omega)
    d = tilt_guess if tilt_guess is not None else _tilt_guess(aircraft, cond)
    prev = solve_collective(aircraft, cond, rig=rig, tilt=d)
    t = solve_collective(aircraft, cond, rig=rig, y=prev.state.copy(), tilt=_other_tilt(d))
    for n in range(MAX_ITER):
        if abs(t.mean.accel_x) < ACCEL_TOL:
            t.iterations = n
            t.condition = Condition(cond.speed, cond.climb, t.tilt, cond.omega)
            return t
        slope = (t.mean.accel_x - prev.mean.accel_x) / (t.tilt - prev.tilt)
        if slope == 0.0 or not np.isfinite(slope):
            break
        d = float(np.clip(t.tilt - t.mean.accel_x / slope, 0.0, math.pi / 2))
        if d == t.tilt:
            break
        prev, t = t, solve_collective(aircraft, cond, rig=rig, y=t.state.copy(), tilt=d)
    raise TrimError(f"level-flight trim did not converge: a_x = {t.mean.accel_x:.3g} m/s^2 (limit {ACCEL_TOL:g}) "
                    f"at tilt {t.tilt / DEG:.2f} deg", "accel_x", t.mean.accel_x, ACCEL_TOL)


def _other_tilt(d: float) -> float:
    """The second secant point: 2 deg away, inside [0, 90] deg."""
    return d + 2 * DEG if d + 2 * DEG <= math.pi / 2 else d - 2 * DEG


def _tilt_guess(aircraft, cond: Condition) -> float:
    """The tilt at which a flat-plate airframe and the wing share the weight: 90 deg above ~1.5x the wing's
    stall speed, rising from 0 in hover."""
    v_ref = 60.0  # m/s: about where the wing carries the weight at a moderate angle
    return float(np.clip(math.pi / 2 * cond.speed / v_ref, 0.0, 85 * DEG))


def trim(aircraft=None, speed_kt: float = 0.0, climb_ft_s: float = 0.0, tilt_deg: float | None = 0.0,
         rotor_speed_rad_s: float | None = None) -> Trim:
    """Trim the aircraft (packaged default when None). tilt_deg None: steady level flight, tilt solved."""
    from .config import load_aircraft

    aircraft = aircraft or load_aircraft()
    omega = rotor_speed_rad_s if rotor_speed_rad_s is not None else aircraft_omega(aircraft)
    cond = Condition(speed=speed_kt * KT, climb=climb_ft_s * FT,
                     tilt=None if tilt_deg is None else tilt_deg * DEG, omega=omega)
    if cond.tilt is None:
        return solve_level(aircraft, cond)
    return solve_collective(aircraft, cond)


def flap_harmonics(t: Trim, blade: int = 0):
    """(beta_0, beta_1c, beta_1s) of one blade over the revolution, rad: beta = beta_0 + beta_1c cos psi_k +
    beta_1s sin psi_k + ..., psi_k = psi + 2 pi k / n_b."""
    a = t.rig.layout.addr
    X = t.mean.states
    psi = X[:, a.q + a.azimuth] + 2.0 * math.pi * blade / len(a.flap)
    b = X[:, a.q + a.flap[blade]]
    return float(b.mean()), float(2 * np.mean(b * np.cos(psi))), float(2 * np.mean(b * np.sin(psi)))
