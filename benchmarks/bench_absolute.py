"""Joint versus absolute coordinates: one evaluation of the accelerations at a given state, in the same run.

    .venv/bin/python benchmarks/bench_absolute.py

(a) ours, joint coordinates: forward_kinematics + velocity_product_accelerations + generalized_mass_matrix +
    generalized_forces + driven_solve (as benchmarks/bench_multibody.py).
(b) absolute coordinates (src/tiltwing/multibody/absolute.py): forward_kinematics (positions, orientations,
    velocities and world inertias, the state an absolute code carries) + constraint Jacobian, its velocity
    terms and the body forces + the solve of [M Phi^T; Phi 0], either
      tree:  leaves-first block elimination of (body + own joint) nodes, O(N), the sparsity exploited;
      dense: the augmented system assembled dense, LU with partial pivoting (compiled, allocation-free);
    plus, for reference, LAPACK's dgesv (numpy.linalg.solve) on the already assembled dense matrix alone.
The conversion of body accelerations back to joint accelerations is not timed (it is only for comparing).
All compiled loops run on one core; median of 7 batches. Driven: tilt, azimuth and every blade pitch.
"""

import os

for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import time  # noqa: E402

import numpy as np  # noqa: E402
from numba import njit  # noqa: E402

from tiltwing.multibody import TiltwingMassGeometry, build_tiltwing_tree  # noqa: E402
from tiltwing.multibody import absolute as A  # noqa: E402
from tiltwing.multibody import kernels as K  # noqa: E402
from tiltwing.multibody.tiltwing_tree import theta_index  # noqa: E402


from bench_multibody import _loop as _loop_ours  # noqa: E402  (the same timed loop as the Pinocchio benchmark)


@njit(cache=True)
def _loop_fk(tree, d, q, qd, reps):
    for _ in range(reps):
        K.forward_kinematics(tree, q, qd, d)


@njit(cache=True)
def _loop_abs_build(tree, d, ad, q, qd, f, n, g, qj, driven, gamma, reps):
    for _ in range(reps):
        K.forward_kinematics(tree, q, qd, d)
        A.absolute_constraints(tree, d, driven, gamma, f, n, g, qj, ad)


@njit(cache=True)
def _loop_abs_tree(tree, d, ad, q, qd, f, n, g, qj, driven, gamma, reps):
    for _ in range(reps):
        K.forward_kinematics(tree, q, qd, d)
        A.absolute_constraints(tree, d, driven, gamma, f, n, g, qj, ad)
        A.absolute_solve_tree(tree, d, ad)


@njit(cache=True)
def _loop_abs_dense(tree, d, ad, q, qd, f, n, g, qj, driven, gamma, reps):
    for _ in range(reps):
        K.forward_kinematics(tree, q, qd, d)
        A.absolute_constraints(tree, d, driven, gamma, f, n, g, qj, ad)
        A.absolute_solve_dense(tree, d, ad)


@njit(cache=True)
def _assemble(tree, d, ad, q, qd, f, n, g, qj, driven, gamma):
    K.forward_kinematics(tree, q, qd, d)
    A.absolute_constraints(tree, d, driven, gamma, f, n, g, qj, ad)
    return A.absolute_assemble_dense(tree, d, ad)


def interleaved(fns, batch_s=0.05, repeats=7):
    """Median time per call of each function (name -> fn(reps)), with the batch size chosen so a batch
    lasts about batch_s seconds, the 7 batches of all functions interleaved (the machine is shared, so
    a load change hits every candidate alike)."""
    reps = {}
    for k, fn in fns.items():
        fn(1)
        t0 = time.perf_counter()
        fn(10)
        reps[k] = max(1, int(batch_s / max((time.perf_counter() - t0) / 10, 1e-9)))
    ts = {k: [] for k in fns}
    for _ in range(repeats):
        for k, fn in fns.items():
            t0 = time.perf_counter()
            fn(reps[k])
            ts[k].append((time.perf_counter() - t0) / reps[k])
    return {k: float(np.median(v)) for k, v in ts.items()}


def case(n_blades, seed=0, lapack=False):
    tree = build_tiltwing_tree(TiltwingMassGeometry(n_blades=n_blades))
    nb = len(tree.parent)
    d = K.make_data(nb)
    ad = A.make_absolute_data(nb)
    rng = np.random.default_rng(seed)
    q, qd = rng.uniform(-1, 1, nb), rng.uniform(-1, 1, nb)
    qd[3] = 40.0
    f, n, qj = np.zeros((nb, 3)), np.zeros((nb, 3)), np.zeros(nb)
    g = np.array([0.0, 0.0, -9.80665])
    driven = np.zeros(nb, np.int64)
    driven[[2, 3] + [theta_index(k) for k in range(n_blades)]] = 1
    gamma, qdd, lam = np.zeros(nb), np.zeros(nb), np.zeros(nb)
    nd = int(driven.sum())
    out = dict(n_blades=n_blades, N=nb, K=nb, n_driven=nd, body_velocities=6 * nb, constraints=5 * nb + nd,
               augmented=11 * nb + nd)
    fns = {
        "ours_us": lambda r: _loop_ours(tree, d, q, qd, f, n, g, qj, driven, gamma, qdd, lam, r),
        "fk_us": lambda r: _loop_fk(tree, d, q, qd, r),
        "abs_fk_constraints_us": lambda r: _loop_abs_build(tree, d, ad, q, qd, f, n, g, qj, driven, gamma, r),
        "abs_tree_us": lambda r: _loop_abs_tree(tree, d, ad, q, qd, f, n, g, qj, driven, gamma, r),
        "abs_dense_us": lambda r: _loop_abs_dense(tree, d, ad, q, qd, f, n, g, qj, driven, gamma, r),
    }
    if lapack:
        na = _assemble(tree, d, ad, q, qd, f, n, g, qj, driven, gamma)
        Ad, bd = ad.A[:na, :na].copy(), ad.b[:na].copy()

        def lap(r):
            for _ in range(r):
                np.linalg.solve(Ad, bd)

        fns["lapack_dense_solve_only_us"] = lap
    out.update({k: 1e6 * v for k, v in interleaved(fns).items()})
    # same answer (not timed)
    A.absolute_joint_accelerations(tree, d, ad, np.zeros(nb), np.zeros(nb))
    return out


def run():
    main = case(4, lapack=True)
    main["ratio_abs_tree_to_ours"] = main["abs_tree_us"] / main["ours_us"]
    main["ratio_abs_dense_to_ours"] = main["abs_dense_us"] / main["ours_us"]
    scaling = [main if nb == 4 else case(nb) for nb in (2, 3, 4, 6, 8)]
    return main, scaling


if __name__ == "__main__":
    main, scaling = run()
    print("4-blade tree (K = 16, 6 driven):")
    for k, v in main.items():
        print(f"  {k:32s} {v:12.3f}" if isinstance(v, float) else f"  {k:32s} {v:12d}")
    print()
    print("| blades | K = N | driven | absolute unknowns 6N + 5N + driven | ours (us) | absolute, tree (us) "
          "| absolute, dense (us) | tree / ours | dense / ours |")
    print("|---|---|---|---|---|---|---|---|---|")
    for s in scaling:
        print(f"| {s['n_blades']} | {s['N']} | {s['n_driven']} | {s['body_velocities']} + {5 * s['N']} + "
              f"{s['n_driven']} = {s['augmented']} | {s['ours_us']:.2f} | {s['abs_tree_us']:.1f} | "
              f"{s['abs_dense_us']:.0f} | {s['abs_tree_us'] / s['ours_us']:.1f} | "
              f"{s['abs_dense_us'] / s['ours_us']:.0f} |")
