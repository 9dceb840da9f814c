"""One right-hand-side evaluation of the assembled model, stage by stage, at a mid-conversion state of the
paper's flight (t = 20 s).

    .venv/bin/python benchmarks/bench_rhs.py

Each stage of assembly.rhs (plant.py, flight_control.py) timed alone in a compiled loop on the same state,
median of 7 batches of 20000 (CPU time of the process); "whole" is rhs itself, so the sum of the stages shows
the cost of the wiring.
The rotor stage is split into its parts (plant.one_rotor_loads), and one step of the time loop
(timeloop.advance, 200 steps at the packaged step from the same state, no records, median of 15) is set beside
4 evaluations, its RK4 stages, with one RK4 step (timeloop._rk4) repeated at the same state, the exponential
weights of a step and the contact functions alone: the rest is the loop's own work.
"""

import time

import numpy as np
from numba import njit

from tiltwing.assembly import rhs
from tiltwing.config import load_aircraft, load_scenario
from tiltwing.flight_control import controller_output, controller_rates, references
from tiltwing.plant import (
    apply_blade_loads, blade_air, contact_functions, disk_axes, fuselage_stage, hub_flow, kinematics,
    plant_accelerations, plant_loads, rotor_loads, rotor_wrench, structure_stage, thrust_moments, wing_stage,
)
from tiltwing.timeloop import Simulation, _rk4, advance, break_nudge, exponential_weights


@njit(cache=True, _nrt=False)
def _whole(m, w, t, y, reps):
    for _ in range(reps):
        rhs(m, w, t, y)


@njit(cache=True, _nrt=False)
def _kinematics(m, w, t, y, reps):
    for _ in range(reps):
        kinematics(m, w, y)


@njit(cache=True, _nrt=False)
def _rotor(m, w, t, y, reps):
    a = m.addr
    xadot = w.ydot[a.aero:a.inflow]
    for _ in range(reps):
        rotor_loads(m, w, y, xadot)


@njit(cache=True, _nrt=False)
def _rotor_air(m, w, t, y, reps):
    for _ in range(reps):
        for r in range(len(m.addr.hubs)):
            disk_axes(m, w, r)
            blade_air(m, w, y, r)


@njit(cache=True, _nrt=False)
def _rotor_blade_elements(m, w, t, y, reps):
    a = m.addr
    xadot = w.ydot[a.aero:a.inflow]
    for _ in range(reps):
        for r in range(len(a.hubs)):
            apply_blade_loads(m, w, y, xadot, r)


@njit(cache=True, _nrt=False)
def _rotor_hub(m, w, t, y, reps):
    a = m.addr
    for _ in range(reps):
        for r in range(len(a.hubs)):
            thrust_moments(m, w, r)
            rotor_wrench(m, w, r, a.rotor_out)
            hub_flow(m, w, r)


@njit(cache=True, _nrt=False)
def _airframe_structure(m, w, t, y, reps):
    for _ in range(reps):
        wing_stage(m, w, y)
        fuselage_stage(m, w)
        structure_stage(m, w, y)


@njit(cache=True, _nrt=False)
def _plant_loads(m, w, t, y, reps):
    for _ in range(reps):
        plant_loads(m, w, y)


@njit(cache=True, _nrt=False)
def _controller(m, w, t, y, reps):
    for _ in range(reps):
        r = references(m.schedule, t)
        controller_output(m, w, t, y, r)
        controller_rates(m, w, y, r)


@njit(cache=True, _nrt=False)
def _solve(m, w, t, y, reps):
    for _ in range(reps):
        plant_accelerations(m, w, y, w.u)


@njit(cache=True, _nrt=False)
def _rk4_step(m, w, t, y, reps, h):
    nudge = break_nudge(h)
    for _ in range(reps):
        for i in range(y.shape[0]):
            w.ytrial[i] = y[i]
        _rk4(m, w, w.ytrial, t, t + h, False, False, nudge, False)


@njit(cache=True, _nrt=False)
def _weights(m, w, t, y, reps, h):
    for _ in range(reps):
        for i in range(y.shape[0]):
            if w.decay[i] != 0.0:
                exponential_weights(w.decay[i], h, w.ex, i)


@njit(cache=True, _nrt=False)
def _contacts(m, w, t, y, reps):
    for _ in range(reps):
        contact_functions(m, y, w.ev1)


def median_us(loop, m, w, t, y, reps=20000, repeats=7, extra=()):
    loop(m, w, t, y, 10, *extra)
    ts = []
    for _ in range(repeats):
        c0 = time.process_time()  # CPU time: the machine is shared
        loop(m, w, t, y, reps, *extra)
        ts.append((time.process_time() - c0) / reps)
    return float(np.median(ts)) * 1e6


def loop_step_us(sim, y, steps=200, repeats=15):
    """One step of the compiled time loop (us), from the state y at the simulation's step, no records."""
    lay, empty = sim.layout, np.zeros(0)
    rec = (empty, np.zeros((0, lay.n_y)), np.zeros((0, lay.n_diag)), np.zeros((0, lay.n_blades, lay.n_points, 8)))
    ts = []
    for _ in range(repeats):
        yy = y.copy()
        c0 = time.process_time()
        advance(sim.model, sim.work, yy, sim.h, steps, steps + 1, sim.step, sim.breaks, *rec, 0)
        ts.append((time.process_time() - c0) / steps)
    return float(np.median(ts)) * 1e6


def run():
    sim = Simulation(load_aircraft(), load_scenario())
    sim.run_chunk(int(round(20.0 / sim.h)))  # a mid-conversion state
    m, w, y, t = sim.model, sim.work, sim.y.copy(), sim.t
    rhs(m, w, t, y)
    out = {name: median_us(loop, m, w, t, y) for name, loop in [
        ("rhs_whole_us", _whole), ("kinematics_us", _kinematics), ("rotor_blade_loads_us", _rotor),
        ("rotor_disk_axes_and_air_us", _rotor_air), ("rotor_blade_elements_us", _rotor_blade_elements),
        ("rotor_hub_moments_wrench_flow_us", _rotor_hub),
        ("wing_fuselage_structure_us", _airframe_structure), ("plant_loads_all_us", _plant_loads),
        ("references_and_controller_us", _controller), ("driven_solve_us", _solve)]}
    out["generalized_forces_and_inflow_us"] = (out["plant_loads_all_us"] - out["kinematics_us"]
                                               - out["rotor_blade_loads_us"] - out["wing_fuselage_structure_us"])
    out["contact_functions_us"] = median_us(_contacts, m, w, t, y)
    rhs(m, w, t, y)
    out["exponential_weights_per_step_us"] = median_us(_weights, m, w, t, y, extra=(sim.h,))
    out["rk4_step_at_this_state_us"] = median_us(_rk4_step, m, w, t, y, reps=2000, extra=(sim.h,))
    rhs(m, w, t, y)
    out["loop_step_us"] = loop_step_us(sim, y)
    out["rk4_step_over_4_rhs"] = out["rk4_step_at_this_state_us"] / (4.0 * out["rhs_whole_us"])
    out["loop_step_over_4_rhs"] = out["loop_step_us"] / (4.0 * out["rhs_whole_us"])
    return out


if __name__ == "__main__":
    for k, v in run().items():
        print(f"{k:40s} {v:8.2f}")
