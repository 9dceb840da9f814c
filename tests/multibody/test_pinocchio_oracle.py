"""Mhat and the velocity-dependent terms of the tilt-wing tree against Pinocchio (crba, nonLinearEffects)."""

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

from pinocchio_oracle import to_pinocchio  # noqa: E402
from tiltwing.config import load_aircraft  # noqa: E402
from tiltwing.model import mass_geometry  # noqa: E402
from tiltwing.multibody import MultibodySystem, TiltwingMassGeometry, build_tiltwing_tree  # noqa: E402

# the builder's built-in defaults and the packaged aircraft as build_model maps it
GEOMETRIES = {"builtin": TiltwingMassGeometry, "shipped": lambda: mass_geometry(load_aircraft())}


@pytest.fixture(scope="module", params=list(GEOMETRIES))
def pair(request):
    tree = build_tiltwing_tree(GEOMETRIES[request.param]())
    model = to_pinocchio(tree)
    return MultibodySystem(tree), model, model.createData()


def test_mass_matrix_and_nonlinear_effects_match_pinocchio(pair):
    ours, model, data = pair
    rng = np.random.default_rng(2024)
    for _ in range(25):
        q = rng.uniform(-np.pi, np.pi, 16)
        q[:2] = rng.uniform(-2000.0, 2000.0, 2)  # far from the origin, as in cruise
        qd = rng.uniform(-3.0, 3.0, 16)
        qd[3] = rng.uniform(0.0, 45.0)  # rotor speed
        M = pin.crba(model, data, q)
        M = np.triu(M) + np.triu(M, 1).T
        nle = pin.nonLinearEffects(model, data, q, qd)  # C(q, qd) qd + g(q)
        Mhat = ours.mass_matrix(q)
        Lhat = ours.generalized_forces(q, qd)  # = -(C qd + g) with no applied loads
        # measured <= 5.1e-13 and 5.5e-13 (both geometries; q up to 2 km); tolerance 3e-12
        assert np.abs(Mhat - M).max() <= 3e-12 * np.abs(M).max()
        assert np.abs(-Lhat - nle).max() <= 3e-12 * np.abs(nle).max()
        # velocity terms alone (gravity off) against Pinocchio's Coriolis/centrifugal vector
        model.gravity.linear[:] = 0.0
        cv = pin.nonLinearEffects(model, data, q, qd)
        model.gravity.linear[:] = (0.0, 0.0, -9.80665)
        Lv = ours.generalized_forces(q, qd, gravity=np.zeros(3))
        assert np.abs(-Lv - cv).max() <= 3e-12 * np.abs(cv).max()  # measured <= 4.5e-13


def test_recursive_products_equal_literal_velocity_transformation(pair):
    """Mhat = B^T M B and Lhat = B^T (F - M Bdot qdot) with the dense B (paper eqs. 4-5)."""
    ours, _, _ = pair
    rng = np.random.default_rng(7)
    q = rng.uniform(-1, 1, 16)
    qd = rng.uniform(-2, 2, 16)
    B = ours.velocity_transformation(q)
    M = ours.body_mass_matrix(q)
    # round-off only: measured 1.1e-16 and 1.9e-16 of the largest entry; tolerance 1e-15
    assert np.abs(ours.mass_matrix(q) - B.T @ M @ B).max() <= 1e-15 * np.abs(M).max()
    bq = ours.bdot_qdot(q, qd)
    d = ours.data
    F = np.zeros(96)
    for i in range(16):
        F[6 * i:6 * i + 3] = ours.tree.mass[i] * ours.gravity
        F[6 * i + 3:6 * i + 6] = -np.cross(d.omega[i], d.Jw[i] @ d.omega[i])
    L = ours.generalized_forces(q, qd)
    assert np.abs(L - B.T @ (F - M @ bq)).max() <= 1e-15 * np.abs(L).max()
    # Bdot qdot is the time derivative of B(q) qdot along qdot (central difference, O(eps^2)): measured
    # 2.86e-10 at eps = 1e-5 and 2.89e-8 at 1e-4 (the eps^2 law); tolerance 1.5e-9
    eps = 1e-5
    fd = (ours.velocity_transformation(q + eps * qd) - ours.velocity_transformation(q - eps * qd)) / (2 * eps)
    assert np.abs(fd @ qd - bq).max() < 1.5e-9 * max(1.0, np.abs(bq).max())


def test_tree_export_round_trip(pair):
    import json
    from tiltwing.multibody import export_tree, import_tree

    ours, _, _ = pair
    data = json.loads(json.dumps(export_tree(ours.tree)))
    tree2 = import_tree(data)
    for a, b in zip(ours.tree, tree2):
        assert np.array_equal(a, b)
