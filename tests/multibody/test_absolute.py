"""The tilt-wing tree in absolute coordinates (Newton-Euler + joint constraints + Lagrange multipliers,
src/tiltwing/multibody/absolute.py) against the joint-coordinate engine: same joint accelerations and the
same driving multipliers, for both solvers of the augmented system (dense LU, tree-ordered elimination)."""

import numpy as np
import pytest

from tiltwing.config import load_aircraft
from tiltwing.model import mass_geometry
from tiltwing.multibody import MultibodySystem, TiltwingMassGeometry, build_tiltwing_tree
from tiltwing.multibody.absolute import AbsoluteSystem
from tiltwing.multibody.tiltwing_tree import theta_index

# Two formulations agree to round-off amplified by the conditioning. Measured (both geometries): 4.7e-10 at
# the 20 random states (half of them 2 km from the origin, where absolute positions cost ~7 digits of the
# relative accelerations), 6.4e-13 for the free tree 100 m out, 7.3e-13 for 2 and 8 blades 50 m out.
RTOL = 2e-9  # 20 random states, up to 2 km out
RTOL_NEAR = 4e-12  # the other tests, <= 100 m out

# the builder's built-in defaults and the packaged aircraft as build_model maps it
GEOMETRIES = {"builtin": TiltwingMassGeometry, "shipped": lambda: mass_geometry(load_aircraft())}


def paper_driven(n_blades):
    """Tilt, rotor azimuth and every blade pitch driven, as in the paper."""
    drv = np.zeros(4 + 3 * n_blades, np.int64)
    drv[[2, 3] + [theta_index(k) for k in range(n_blades)]] = 1
    return drv


def random_state(rng, n, far):
    q = rng.uniform(-np.pi, np.pi, n)
    q[:2] = rng.uniform(-far, far, 2)  # up to 2 km from the origin, as in cruise
    qd = rng.uniform(-3.0, 3.0, n)
    qd[3] = rng.uniform(35.0, 45.0)  # rotor speed ~40 rad/s
    return q, qd


def rel(a, b):
    return np.abs(a - b).max() / np.abs(b).max()


@pytest.fixture(scope="module", params=list(GEOMETRIES))
def systems(request):
    tree = build_tiltwing_tree(GEOMETRIES[request.param]())
    return MultibodySystem(tree), AbsoluteSystem(tree)


def test_absolute_matches_joint_coordinates_at_20_random_states(systems):
    ours, ab = systems
    n = ours.n
    rng = np.random.default_rng(920487)
    drv = paper_driven(4)
    worst = dict(qdd=0.0, lam=0.0, dense_tree=0.0)
    for k in range(20):
        q, qd = random_state(rng, n, 2000.0 if k % 2 else 5.0)
        gam = rng.uniform(-5.0, 5.0, n)
        loads = dict(f_app=rng.normal(0.0, 500.0, (n, 3)), n_app=rng.normal(0.0, 200.0, (n, 3)),
                     q_joint=rng.normal(0.0, 100.0, n)) if k % 4 == 3 else {}
        qdd, lam = ours.accelerations(q, qd, drv, gam, **loads)
        tree_sol = ab.solve(q, qd, drv, gam, method="tree", **loads)
        dense_sol = ab.solve(q, qd, drv, gam, method="dense", **loads)
        for sol in (tree_sol, dense_sol):
            worst["qdd"] = max(worst["qdd"], rel(sol["qddot"], qdd))
            worst["lam"] = max(worst["lam"], rel(sol["lam"], lam))
            assert np.all(sol["lam"][drv == 0] == 0.0)
        worst["dense_tree"] = max(worst["dense_tree"], rel(tree_sol["vdot"], dense_sol["vdot"]))
        # the driven coordinates follow gamma in the absolute solution too
        assert np.abs(tree_sol["qddot"][drv == 1] - gam[drv == 1]).max() <= RTOL * np.abs(gam).max()
    assert worst["qdd"] <= RTOL, worst
    assert worst["lam"] <= RTOL, worst
    assert worst["dense_tree"] <= RTOL, worst


def test_free_tree_and_constraint_consistency(systems):
    """No driven coordinate; the body velocities of the forward kinematics satisfy Phi v = 0 and the
    solution satisfies Phi vdot = gamma_c."""
    ours, ab = systems
    n = ours.n
    rng = np.random.default_rng(7)
    for _ in range(3):
        q, qd = random_state(rng, n, 100.0)
        qdd, _ = ours.accelerations(q, qd)
        sol = ab.solve(q, qd)
        assert rel(sol["qddot"], qdd) <= RTOL_NEAR
        Phi, gam_c = ab.constraint_matrix()
        assert Phi.shape == (5 * n, 6 * n)
        d = ab.data
        v = np.hstack([d.v_c, d.omega]).ravel()
        # measured 6.5e-17 and 1.9e-13; tolerances 5e-16 and 1e-12
        assert np.abs(Phi @ v).max() <= 5e-16 * np.abs(v).max() * (1.0 + np.abs(d.o - d.c).max())
        assert np.abs(Phi @ sol["vdot"].ravel() - gam_c).max() <= 1e-12 * np.abs(gam_c).max()


@pytest.mark.parametrize("n_blades", [2, 8])
def test_other_blade_counts(n_blades):
    tree = build_tiltwing_tree(TiltwingMassGeometry(n_blades=n_blades))
    ours, ab = MultibodySystem(tree), AbsoluteSystem(tree)
    n = ours.n
    rng = np.random.default_rng(n_blades)
    drv = paper_driven(n_blades)
    for _ in range(3):
        q, qd = random_state(rng, n, 50.0)
        gam = rng.uniform(-5.0, 5.0, n)
        qdd, lam = ours.accelerations(q, qd, drv, gam)
        for method in ("tree", "dense"):
            sol = ab.solve(q, qd, drv, gam, method=method)
            assert rel(sol["qddot"], qdd) <= RTOL_NEAR
            assert rel(sol["lam"], lam) <= RTOL_NEAR
