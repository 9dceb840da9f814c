"""One evaluation of Mhat, Lhat and the driven solve for the 16-coordinate tree, against Pinocchio's
crba + nonLinearEffects on the same tree, in the same run.

    .venv/bin/python benchmarks/bench_multibody.py

Ours is timed inside a compiled loop (as the time loop calls it); Pinocchio through its Python bindings
(crba + nonLinearEffects, its fastest path from Python), and also its per-call binding overhead measured on
a trivial call, so the ratio can be read both ways.
"""

import sys
import time

import numpy as np
from numba import njit

sys.path.insert(0, "tests/multibody")

from tiltwing.multibody import TiltwingMassGeometry, build_tiltwing_tree  # noqa: E402
from tiltwing.multibody import kernels as K  # noqa: E402


@njit(cache=True)
def _loop(tree, d, q, qd, f, n, g, qj, driven, gamma, qdd, lam, reps):
    for _ in range(reps):
        K.forward_kinematics(tree, q, qd, d)
        K.velocity_product_accelerations(tree, qd, d)
        K.generalized_mass_matrix(tree, d)
        K.generalized_forces(tree, d, f, n, g, qj)
        K.driven_solve(d, driven, gamma, qdd, lam)


@njit(cache=True)
def _loop_mass_nle(tree, d, q, qd, f, n, g, qj, reps):
    for _ in range(reps):
        K.forward_kinematics(tree, q, qd, d)
        K.velocity_product_accelerations(tree, qd, d)
        K.generalized_mass_matrix(tree, d)
        K.generalized_forces(tree, d, f, n, g, qj)


def median_time(fn, reps, repeats=7):
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn(reps)
        ts.append((time.perf_counter() - t0) / reps)
    return float(np.median(ts))


def run():
    tree = build_tiltwing_tree(TiltwingMassGeometry())
    d = K.make_data(16)
    rng = np.random.default_rng(0)
    q, qd = rng.uniform(-1, 1, 16), rng.uniform(-1, 1, 16)
    qd[3] = 40.0
    f, n, qj = np.zeros((16, 3)), np.zeros((16, 3)), np.zeros(16)
    g = np.array([0, 0, -9.80665])
    driven = np.zeros(16, np.int64)
    driven[[2, 3, 5, 8, 11, 14]] = 1
    gamma, qdd, lam = np.zeros(16), np.zeros(16), np.zeros(16)
    _loop(tree, d, q, qd, f, n, g, qj, driven, gamma, qdd, lam, 10)
    _loop_mass_nle(tree, d, q, qd, f, n, g, qj, 10)
    ours_full = median_time(lambda r: _loop(tree, d, q, qd, f, n, g, qj, driven, gamma, qdd, lam, r), 20000)
    ours_mn = median_time(lambda r: _loop_mass_nle(tree, d, q, qd, f, n, g, qj, r), 20000)
    out = {"ours_mhat_lhat_solve_us": ours_full * 1e6, "ours_mhat_lhat_us": ours_mn * 1e6}
    try:
        import pinocchio as pin
        from pinocchio_oracle import to_pinocchio

        model = to_pinocchio(tree)
        data = model.createData()

        def pin_loop(r):
            for _ in range(r):
                pin.crba(model, data, q)
                pin.nonLinearEffects(model, data, q, qd)

        def pin_overhead(r):
            for _ in range(r):
                pin.neutral(model)
                pin.neutral(model)

        out["pinocchio_crba_nle_us"] = median_time(pin_loop, 5000) * 1e6
        out["pinocchio_binding_overhead_us"] = median_time(pin_overhead, 5000) * 1e6
        out["ratio_ours_solve_to_pinocchio"] = out["ours_mhat_lhat_solve_us"] / out["pinocchio_crba_nle_us"]
        out["ratio_ours_to_pinocchio"] = out["ours_mhat_lhat_us"] / out["pinocchio_crba_nle_us"]
    except ImportError:
        pass
    return out


if __name__ == "__main__":
    for k, v in run().items():
        print(f"{k:40s} {v:10.3f}")
