"""The rotor's periodic steady state at a fixed flight condition: the wind-tunnel rig of trim and modes (glue).

The fuselage translations x and z are clamped at a prescribed velocity (xdot = V forward, zdot = V_c up; the
aircraft flies through still air), the wing tilt delta, every blade pitch theta_k and the rotor azimuth psi
are driven at constant rate (inputs u = 0, ``collective='external'``), and the plant's free states -- flap and
lag of every blade, their rates, the section states and the inflow -- are marched by the model's own compiled
RK4 loop (timeloop.advance) over whole revolutions, with the step 2 pi / (N Omega) so that one revolution is
exactly N steps. The clamps' multipliers lambda_x, lambda_z (N) are the force the rig must apply to hold the
aircraft; averaged over one revolution they give the trim residuals

    a_x = -<lambda_x> / M,   a_z = -<lambda_z> / M                                   (m/s^2)

(the whole aircraft's momentum balance: with the clamps off, its centre of mass would accelerate at a on
average). The periodicity residual of the free states over the last revolution says whether the rotor has
reached its periodic steady state (Peters & Hohenemser's "time-marching" or "periodic shooting by
integration", Johnson, Rotorcraft Aeromechanics, 2013, sec. 18.4).
Units: SI (m, s, rad, N).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .assembly import make_work
from .config import scenario_from_dict
from .layout import OUT, Layout
from .linear import free_state_index
from .model import build_model
from .timeloop import STATUS_OK, advance

ALTITUDE_M = 1000.0  # z of the rig: far above the gear (no ground contact)
MAX_STEP_S = 1e-3  # the model's default step (docs/model.md "Integrator"): the rev is split into N >= 2 pi/(Omega h)


@dataclass
class Rig:
    """A compiled model with x and z clamped (or free), inputs u = 0, and its work block."""

    model: object
    layout: Layout
    work: object
    omega: float  #: rotor speed, rad/s
    n_per_rev: int  #: integration steps per revolution
    mass: float  #: total mass, kg
    periodic_tol: float = 1e-5  #: rad, m/s: the state repeats after one revolution (trim's convergence test)
    max_rev: int = 80  #: revolutions marched at most per periodic state

    @property
    def h(self) -> float:
        return 2.0 * math.pi / (self.omega * self.n_per_rev)


def make_rig(aircraft, omega: float, vacuum: bool = False, clamp=("x", "z"), ground: bool = False,
             max_step: float = MAX_STEP_S, **tolerances) -> Rig:
    """The rig at rotor speed omega (rad/s); clamp=() gives the free aircraft (for time simulation).
    max_step (s): at most the model's stability limit (config MAX_STEP_S, 2 ms); the periodic state is the
    same at any stable step (docs/model.md "Integrator"). tolerances: Rig.periodic_tol, Rig.max_rev."""
    sc = scenario_from_dict({"spin_up": {"rotor_speed_rad_s": omega},
                             "rig": {"rotor_speed": "held", "vacuum": bool(vacuum), "controller_enabled": False}})
    m, lay = build_model(aircraft, sc, collective="external")
    lay = Layout.build(lay.bodies, lay.coordinates, lay.n_blades, lay.n_points, clamped=tuple(clamp),
                       section_radii=lay.section_radii, static_z=lay.static_z if ground else 0.0)
    m = m._replace(addr=lay.addr)
    n = max(8, int(math.ceil(2.0 * math.pi / (omega * max_step))))
    return Rig(model=m, layout=lay, work=make_work(m, lay.n_diag), omega=float(omega), n_per_rev=n,
               mass=aircraft.total_mass_kg, **tolerances)


def flight_state(rig: Rig, speed: float, climb: float, tilt: float, collective: float, v0: float) -> np.ndarray:
    """A state of the rig: flying at speed (m/s, +X) and climb rate (m/s, +Z), tilt and collective (rad),
    rotor at rig.omega, blades undeflected, inflow v0 (m/s)."""
    lay, a = rig.layout, rig.layout.addr
    y = np.zeros(lay.n_y)
    q, qd = y[lay.blocks["q"]], y[lay.blocks["qdot"]]
    q[a.z] = ALTITUDE_M if lay.static_z == 0.0 else lay.static_z
    q[a.tilt] = tilt
    q[a.pitch] = collective
    qd[a.x], qd[a.z], qd[a.azimuth] = speed, climb, rig.omega
    y[a.inflow] = v0
    return y


def set_collective(rig: Rig, y: np.ndarray, collective: float) -> None:
    y[rig.layout.addr.q + rig.layout.addr.pitch] = collective


def set_tilt(rig: Rig, y: np.ndarray, tilt: float) -> None:
    y[rig.layout.addr.q + rig.layout.addr.tilt] = tilt


def march(rig: Rig, y: np.ndarray, n_rev: int, record: bool = False):
    """Advance y in place by n_rev revolutions; with record, return the states at the N steps of the last one
    (N, n_y) and the outputs (N, n_diag). Raises FloatingPointError if the state becomes non-finite."""
    m, w, h, n = rig.model, rig.work, rig.h, rig.n_per_rev
    lay = rig.layout
    empty = (np.zeros(0), np.zeros((0, lay.n_y)), np.zeros((0, lay.n_diag)),
             np.zeros((0, lay.n_blades, lay.n_points, 8)))
    if n_rev > 1 or not record:
        n_steps = n * (n_rev - 1 if record else n_rev)
        _, _, status = advance(m, w, y, h, n_steps, 1, 0, np.zeros(0), *empty, 0)  # no breaks: a steady rig
        _check(status)
    if not record:
        return None
    rec = (np.zeros(n), np.zeros((n, lay.n_y)), np.zeros((n, lay.n_diag)),
           np.zeros((n, lay.n_blades, lay.n_points, 8)))
    _, _, status = advance(m, w, y, h, n, 1, 0, np.zeros(0), *rec, 0)
    _check(status)
    return rec[1], rec[2]


def _check(status: int) -> None:
    if status != STATUS_OK:
        raise FloatingPointError("the state became non-finite while marching the rotor to its periodic state")


@dataclass
class RevolutionMean:
    """Means over one revolution of the rig's outputs (SI) and the periodicity residual of its free states."""

    accel_x: float  #: m/s^2, -<lambda_x>/M
    accel_z: float  #: m/s^2, -<lambda_z>/M
    diag: np.ndarray  #: mean of every output (layout.output_names())
    diag_rev: np.ndarray  #: (N, n_diag) the outputs over the revolution
    states: np.ndarray  #: (N, n_y) states over the revolution
    periodicity: float  #: max |y(T) - y(0)| over flap and lag (rad) and inflow (m/s)


def revolution_mean(rig: Rig, rec, y_end: np.ndarray) -> RevolutionMean:
    """Average the outputs over one revolution of records (states, outputs); the clamp forces from the
    momentum balance: over one period of a periodic motion the mean of d(momentum)/dt is zero, so
    <lambda> = -<sum of the external forces>: rotor, wing and fuselage aerodynamics, gear, gravity."""
    states, diag = rec
    a = rig.layout.addr
    d = diag.mean(axis=0)
    Fx = d[OUT.rotor_Fx] + d[OUT.wing_Fx] + d[OUT.fus_Fx] + d[OUT.gear_Fx]
    Fz = d[OUT.rotor_Fz] + d[OUT.wing_Fz] + d[OUT.fus_Fz] + d[OUT.gear_Fz]
    g = -rig.model.air.gravity[2]
    keep = np.concatenate([a.q + a.flap, a.q + a.lag, [a.inflow]])
    return RevolutionMean(accel_x=Fx / rig.mass, accel_z=Fz / rig.mass - g, diag=d, diag_rev=diag,
                          states=states, periodicity=float(np.abs(y_end[keep] - states[0][keep]).max()))


def periodic_state(rig: Rig, y: np.ndarray, tol: float = 1e-4, periodic_tol: float | None = None,
                   max_rev: int | None = None, min_rev: int = 2):
    """March y (in place) until one revolution's mean accelerations change by less than tol (m/s^2) from the
    last and the state repeats within periodic_tol (rad, m/s); returns (RevolutionMean, revolutions marched)."""
    periodic_tol = rig.periodic_tol if periodic_tol is None else periodic_tol
    max_rev = rig.max_rev if max_rev is None else max_rev
    march(rig, y, min_rev)
    last = None
    for n in range(1, max_rev + 1):
        mean = revolution_mean(rig, march(rig, y, 1, record=True), y)
        if last is not None and abs(mean.accel_z - last.accel_z) < tol and abs(mean.accel_x - last.accel_x) < tol \
                and mean.periodicity < periodic_tol:
            return mean, n + min_rev
        last = mean
    return mean, max_rev + min_rev


def free_index(rig: Rig) -> np.ndarray:
    """The rig's free states (linear.free_state_index of its layout)."""
    return free_state_index(rig.layout)
