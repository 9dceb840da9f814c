"""Time loop: fixed-step classical Runge-Kutta (RK4) on the assembled right-hand side, compiled end to end.

    y_{n+1} = y_n + h/6 (k1 + 2 k2 + 2 k3 + k4),   k1 = f(t, y), k2 = f(t + h/2, y + h/2 k1), ...

The step h is set by accuracy (docs/model.md "Integrator"): the rotor period at 40 rad/s is 157 ms, the
impulsive section states relax in about 1 ms (K_a T_I), the flap stops and the gear are sized not to set the
step. ``advance`` runs whole chunks of steps in compiled code and records every ``rec_every`` steps; Python
only sees the chunk boundaries (progress, writing to disk, health checks).

``simulate`` is a pure function of picklable inputs (aircraft, scenario): no global state.
"""

from __future__ import annotations

import time as _time
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from .assembly import DIAG_NAMES, make_work, rhs
from .config import Aircraft, Scenario
from .model import ModelInfo, blade_weight_moment, build_model, flap_static_droop, initial_state

STATUS_OK, STATUS_NONFINITE = 0, 1


@njit(cache=True)
def _record(p, w, t, y, i, rec_t, rec_y, rec_diag, rec_sec):
    rhs(p, w, t, y)
    rec_t[i] = t
    rec_y[i, :] = y
    rec_diag[i, :] = w.diag
    rec_sec[i] = w.sec


@njit(cache=True)
def advance(p, w, y, h, n_steps, rec_every, step0, rec_t, rec_y, rec_diag, rec_sec, rec0):
    """Advance y in place by n_steps RK4 steps from step step0 (time step0 h); record at the global steps that
    are multiples of rec_every. Returns (steps done, records written, status).
    """
    ny = y.shape[0]
    nrec = rec0
    for n in range(n_steps):
        t = (step0 + n) * h  # from the global step index: the same times whatever the chunking
        if (step0 + n) % rec_every == 0 and nrec < rec_t.shape[0]:
            _record(p, w, t, y, nrec, rec_t, rec_y, rec_diag, rec_sec)
            nrec += 1
        rhs(p, w, t, y)
        for i in range(ny):
            w.k1[i] = w.ydot[i]
            w.ytmp[i] = y[i] + 0.5 * h * w.ydot[i]
        rhs(p, w, t + 0.5 * h, w.ytmp)
        for i in range(ny):
            w.k2[i] = w.ydot[i]
            w.ytmp[i] = y[i] + 0.5 * h * w.ydot[i]
        rhs(p, w, t + 0.5 * h, w.ytmp)
        for i in range(ny):
            w.k3[i] = w.ydot[i]
            w.ytmp[i] = y[i] + h * w.ydot[i]
        rhs(p, w, t + h, w.ytmp)
        ok = True
        for i in range(ny):
            y[i] += h / 6.0 * (w.k1[i] + 2.0 * w.k2[i] + 2.0 * w.k3[i] + w.ydot[i])
            if not np.isfinite(y[i]):
                ok = False
        if not ok:
            return n + 1, nrec - rec0, STATUS_NONFINITE
    return n_steps, nrec - rec0, STATUS_OK


@dataclass
class Records:
    """Raw records of a run (numpy), turned into a dataset by results.py."""

    t: np.ndarray
    y: np.ndarray
    diag: np.ndarray
    sec: np.ndarray
    info: ModelInfo
    meta: dict = field(default_factory=dict)


class Simulation:
    """A run in progress: the compiled model, its work block and state. ``run`` advances it in chunks."""

    def __init__(self, aircraft: Aircraft, scenario: Scenario):
        self.aircraft, self.scenario = aircraft, scenario
        self.params, self.info = build_model(aircraft, scenario)
        self.work = make_work(self.params)
        self.y = initial_state(self.params, self.info, scenario)
        if not self.params.rotor_held and self.params.rig == 0:
            flap_static_droop(self.params, self.info, self.y, blade_weight_moment(aircraft))
        sol = scenario.solver
        self.h = sol.step_s
        self.rec_every = int(round(sol.output_step_s / sol.step_s))
        self.n_steps = int(round(sol.end_time_s / sol.step_s))
        n_rec = self.n_steps // self.rec_every + 1
        nb, npts = self.info.n_blades, self.info.n_points
        self.rec_t = np.zeros(n_rec)
        self.rec_y = np.zeros((n_rec, self.info.n_y))
        self.rec_diag = np.zeros((n_rec, len(DIAG_NAMES) + nb))
        self.rec_sec = np.zeros((n_rec, nb, npts, 8))
        self.step = 0
        self.n_rec = 0
        self.status = STATUS_OK
        self.wall = 0.0

    @property
    def t(self) -> float:
        return self.step * self.h

    def run_chunk(self, n_steps: int) -> int:
        n_steps = min(n_steps, self.n_steps - self.step)
        t0 = _time.perf_counter()
        done, nrec, status = advance(self.params, self.work, self.y, self.h, n_steps, self.rec_every,
                                     self.step, self.rec_t, self.rec_y, self.rec_diag, self.rec_sec,
                                     self.n_rec)
        self.wall += _time.perf_counter() - t0
        self.step += done
        self.n_rec += nrec
        self.status = status
        return status

    def finish(self) -> None:
        """Record the final state (the step count is a multiple of the output step)."""
        if self.step == self.n_steps and self.n_steps % self.rec_every == 0 and self.n_rec < len(self.rec_t):
            _record(self.params, self.work, self.t, self.y, self.n_rec, self.rec_t, self.rec_y, self.rec_diag,
                    self.rec_sec)
            self.n_rec += 1

    def records(self) -> Records:
        n = self.n_rec
        return Records(t=self.rec_t[:n].copy(), y=self.rec_y[:n].copy(), diag=self.rec_diag[:n].copy(),
                       sec=self.rec_sec[:n].copy(), info=self.info,
                       meta=dict(wall_time_s=self.wall, step_s=self.h, status=self.status))


def run_records(aircraft: Aircraft, scenario: Scenario, chunk_s: float = 1.0, progress=None) -> Records:
    sim = Simulation(aircraft, scenario)
    chunk = max(sim.rec_every, int(round(chunk_s / sim.h)) // sim.rec_every * sim.rec_every)
    while sim.step < sim.n_steps:
        if sim.run_chunk(chunk) != STATUS_OK:
            break
        if progress is not None:
            progress(sim)
    sim.finish()
    return sim.records()


def simulate(aircraft: Aircraft | None = None, scenario: Scenario | None = None, progress=None):
    """Fly a scenario with an aircraft (packaged defaults when None) and return the results xarray Dataset.

    A pure function of its (picklable) inputs: run many side by side with multiprocessing or a cluster.
    ``progress``, if given, is called with the Simulation after every simulated second.
    """
    from .config import load_aircraft, load_scenario
    from .results import build_dataset

    aircraft = load_aircraft() if aircraft is None else aircraft
    scenario = load_scenario() if scenario is None else scenario
    rec = run_records(aircraft, scenario, progress=progress)
    return build_dataset(rec, attrs=run_attributes(aircraft, scenario, rec))


def run_attributes(aircraft: Aircraft, scenario: Scenario, rec: Records) -> dict:
    """Global attributes of a results dataset: what was flown and how the run went."""
    from . import __version__
    from .config import dump_toml

    return dict(
        tiltwing_version=__version__, wall_time_s=rec.meta["wall_time_s"], step_s=rec.meta["step_s"],
        status="ok" if rec.meta["status"] == STATUS_OK else "non-finite state",
        total_mass_kg=aircraft.total_mass_kg, cruise_speed_kt=scenario.cruise.speed_kt,
        aircraft_toml=dump_toml(aircraft), scenario_toml=dump_toml(scenario),
    )
