"""One right-hand-side evaluation of the assembled model, split into multibody, aerodynamics, inflow and
control, at a mid-conversion state of the paper's flight.

    .venv/bin/python benchmarks/bench_rhs.py
"""

import time

import numpy as np
from numba import njit

from tiltwing.aero.blade_element import blade_element_loads
from tiltwing.assembly import rhs
from tiltwing.config import load_aircraft, load_scenario
from tiltwing.control.collective import collective_accel
from tiltwing.control.guidance import thrust_command
from tiltwing.inflow.pitt_peters import inflow_rate
from tiltwing.multibody import kernels as mb
from tiltwing.timeloop import Simulation


@njit(cache=True)
def _rhs_loop(p, w, t, y, reps):
    for _ in range(reps):
        rhs(p, w, t, y)


@njit(cache=True)
def _mb_loop(p, w, y, reps):
    nq = p.nq
    q = y[:nq]
    qd = y[nq:2 * nq]
    d = w.tree_data
    for _ in range(reps):
        mb.forward_kinematics(p.tree, q, qd, d)
        mb.velocity_product_accelerations(p.tree, qd, d)
        mb.generalized_mass_matrix(p.tree, d)
        mb.generalized_forces(p.tree, d, w.f_app, w.n_app, p.gravity, w.q_joint)
        mb.driven_solve(d, w.driven, w.gamma, w.qddot, w.lam)


@njit(cache=True)
def _aero_loop(p, w, y, reps):
    nq, nb, npts = p.nq, p.nb, p.npts
    na = nb * npts * 4
    xa = y[2 * nq:2 * nq + na].reshape((nb, npts, 4))
    xadot = w.ydot[2 * nq:2 * nq + na].reshape((nb, npts, 4))
    for _ in range(reps):
        blade_element_loads(w.R_bl, w.p_bl, w.v_bl, w.w_bl, w.v_air, p.pt_r, p.pt_twist, p.pt_weight, p.chord,
                            p.rho, p.a_sound, p.bl_table, p.tab_alpha, p.tab_mach, p.tab_cl, p.tab_cd, p.tab_cm,
                            p.tc_factor, p.fade_speed, p.blend_lo, p.blend_hi, xa, xadot, w.F_bl, w.M_bl, w.sec)


@njit(cache=True)
def _inflow_control_loop(p, vals, reps):
    """Inputs read from an array, so that the compiler cannot hoist the calls out of the loop."""
    s = 0.0
    n = vals.shape[0]
    for i in range(reps):
        v = vals[i % n]
        s += inflow_rate(10.0 * v, 2e4 * v, 1.0, 50.0 * v, p.rho, p.radius, p.M11)
        a, _ = collective_accel(0.2 * v, 0.0, 0.005 * v, 0.0051, 0.1, 40.0, p.sigma, p.a_lift, p.K, p.tau,
                                p.theta_min, p.theta_max)
        T, _, _ = thrust_command(p.M_total, 9.80665, 1.0 * v, 60.0, 0.0, 0.0, 60.1 * v, 0.1, p.K_p, p.K_v, 50.0,
                                 2.0, 49.0 * v, p.K_u, -1000.0, 5000.0, p.delta_hold, p.delta_speed, p.T_min,
                                 p.T_max, p.T_band)
        s += a + T
    return s


def median_us(fn, reps, repeats=7):
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn(reps)
        ts.append((time.perf_counter() - t0) / reps)
    return float(np.median(ts)) * 1e6


def run():
    sim = Simulation(load_aircraft(), load_scenario())
    sim.run_chunk(int(round(20.0 / sim.h)))  # a mid-conversion state
    p, w, y, t = sim.params, sim.work, sim.y.copy(), sim.t
    rhs(p, w, t, y)
    _rhs_loop(p, w, t, y, 10)
    _mb_loop(p, w, y, 10)
    _aero_loop(p, w, y, 10)
    vals = np.linspace(0.9, 1.1, 97)
    _inflow_control_loop(p, vals, 10)
    out = {
        "rhs_total_us": median_us(lambda r: _rhs_loop(p, w, t, y, r), 20000),
        "multibody_us": median_us(lambda r: _mb_loop(p, w, y, r), 20000),
        "aerodynamics_blades_us": median_us(lambda r: _aero_loop(p, w, y, r), 20000),
        "inflow_and_control_us": median_us(lambda r: _inflow_control_loop(p, vals, r), 20000),
    }
    out["rest_wing_fuselage_structure_glue_us"] = (out["rhs_total_us"] - out["multibody_us"]
                                                   - out["aerodynamics_blades_us"] - out["inflow_and_control_us"])
    return out


if __name__ == "__main__":
    for k, v in run().items():
        print(f"{k:40s} {v:8.2f}")
