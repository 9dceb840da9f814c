"""The several-rotor tilt-wing trees (multibody/tiltwing_tree.py, "Several rotors"): Mhat and the velocity terms
against Pinocchio, energy conservation of the free tree, and the clockwise rotor as the exact mirror image of
the counter-clockwise one."""

import numpy as np
import pytest

from test_mechanics import integrate
from tiltwing.multibody import MultibodySystem, TiltwingMassGeometry, build_tiltwing_tree
from tiltwing.multibody.tiltwing_tree import RotorPlace, tiltwing_tree

PAIR = (RotorPlace(6.0, 1, 4), RotorPlace(-6.0, -1, 4))
TREES = {
    "pair": TiltwingMassGeometry(rotors=PAIR),
    "four_mixed": TiltwingMassGeometry(rotors=(RotorPlace(-9.0, 1, 3), RotorPlace(-3.0, -1, 4),
                                               RotorPlace(3.0, 1, 4), RotorPlace(9.0, -1, 5))),
}


def random_state(n, rng, psi):
    q = rng.uniform(-np.pi, np.pi, n)
    q[:2] = rng.uniform(-2000.0, 2000.0, 2)
    qd = rng.uniform(-3.0, 3.0, n)
    qd[psi] = rng.uniform(0.0, 45.0, len(psi))
    return q, qd


@pytest.mark.parametrize("name", list(TREES))
def test_several_rotor_tree_matches_pinocchio(name):
    pin = pytest.importorskip("pinocchio")
    from pinocchio_oracle import to_pinocchio

    tree = tiltwing_tree(TREES[name])
    psi = [i for i, c in enumerate(tree.coordinate_names) if c.startswith("psi")]
    compiled = tree.compile()
    ours, model = MultibodySystem(compiled), to_pinocchio(compiled)
    data = model.createData()
    rng = np.random.default_rng(11)
    n = len(compiled.parent)
    for _ in range(10):
        q, qd = random_state(n, rng, psi)
        M = pin.crba(model, data, q)
        M = np.triu(M) + np.triu(M, 1).T
        nle = pin.nonLinearEffects(model, data, q, qd)
        # round-off as on the single-rotor tree (tests/multibody/test_pinocchio_oracle.py): tolerance 3e-12
        assert np.abs(ours.mass_matrix(q) - M).max() <= 3e-12 * np.abs(M).max()
        assert np.abs(-ours.generalized_forces(q, qd) - nle).max() <= 3e-12 * np.abs(nle).max()


def energy_drift(g, seed, head):
    """|T + V - E0| / T0 of the free tree of ``g`` after 5 s (DOP853, rtol 1e-10): no loads, every rotor
    spinning at 40 rad/s, the first coordinates at ``head``, small random joint angles and rates elsewhere."""
    tree = tiltwing_tree(g)
    sys_ = MultibodySystem(tree.compile())
    names = tree.coordinate_names
    n = len(names)
    rng = np.random.default_rng(seed)
    q0 = rng.uniform(-0.05, 0.05, n)
    q0[:len(head)] = head
    qd0 = rng.uniform(-0.2, 0.2, n)
    qd0[[i for i, c in enumerate(names) if c.startswith("psi")]] = 40.0
    E0 = sum(sys_.energy(q0, qd0))
    sol = integrate(sys_, q0, qd0, 5.0, rtol=1e-10, atol=1e-10)
    T1, V1 = sys_.energy(sol.y[:n, -1], sol.y[n:, -1])
    return abs(T1 + V1 - E0) / sys_.energy(q0, qd0)[0]


def test_free_two_rotor_tree_conserves_energy_over_5_s():
    """No aerodynamics, damping or driving: the 29-coordinate counter-rotating pair, spinning and flapping,
    keeps T + V (DOP853, rtol 1e-10; the single-rotor tree measures 3.8e-12 of T over 10 s); tolerance 2e-11."""
    assert energy_drift(TREES["pair"], 5, (0.0, 0.0, 0.3)) < 2e-11


def test_clockwise_rotor_is_the_mirror_image():
    """Rotor 1 (clockwise, at -y) in the joint angles of rotor 0 (counter-clockwise, at +y): every body's centre
    of mass and velocity are rotor 0's mirrored through the X-Z plane, its angular velocity the mirrored
    pseudovector (-M omega), for random angles and rates (round-off: measured 2e-15 m)."""
    tree = tiltwing_tree(TREES["pair"])
    names, bodies = tree.coordinate_names, tree.body_names
    sys_ = MultibodySystem(tree.compile())
    rng = np.random.default_rng(1)
    n = len(names)
    q, qd = np.zeros(n), np.zeros(n)
    q[:3], qd[:3] = (1.0, 2.0, 0.3), (3.0, 1.0, 0.2)
    for i, c in enumerate(names):
        if c == "psi_0" or c.split("_")[1:2] == ["0"] and c.count("_") == 2:
            j = names.index(c.replace("_0", "_1", 1))
            q[i] = q[j] = rng.uniform(-0.5, 0.5)
            qd[i] = qd[j] = rng.uniform(-3.0, 3.0)
    d = sys_.kinematics(q, qd)
    M = np.diag([1.0, -1.0, 1.0])
    checked = 0
    for i, b in enumerate(bodies):
        if b == "hub_0" or b.count("_") >= 2 and b.rsplit("_", 2)[1] == "0":
            base, _, k = b.rpartition("_0_") if b != "hub_0" else ("hub", "", "")
            j = bodies.index(f"{base}_1_{k}" if k else "hub_1")
            assert np.abs(M @ d["c"][i] - d["c"][j]).max() < 1e-13
            assert np.abs(M @ d["v_c"][i] - d["v_c"][j]).max() < 1e-12
            assert np.abs(-M @ d["omega"][i] - d["omega"][j]).max() < 1e-13
            checked += 1
    assert checked == 13  # the hub and 4 x (flap link, pitch link, blade)


def test_single_rotor_tree_is_the_papers():
    """One rotor keeps the paper's names and arrays: the tree with rotors=() and with the one rotor on the centre
    line are equal, array for array."""
    a = build_tiltwing_tree(TiltwingMassGeometry())
    b = build_tiltwing_tree(TiltwingMassGeometry(rotors=(RotorPlace(0.0, 1, 4),)))
    for x, y in zip(a, b):
        assert np.array_equal(x, y)
    assert tiltwing_tree(TiltwingMassGeometry()).coordinate_names[3:5] == ["psi", "beta_0"]


def test_fuselage_pitch_tree_matches_pinocchio_and_locked_is_the_papers():
    """The pitching fuselage (heave body + revolute attitude) with two rotors: Mhat and -Lhat against Pinocchio;
    with the attitude locked at 0 the other rows and columns of Mhat are the translating fuselage's tree's,
    and its own diagonal is the pitch inertia of the whole aircraft about the fuselage CM (Pinocchio's CRBA)."""
    pin = pytest.importorskip("pinocchio")
    from dataclasses import replace

    from pinocchio_oracle import to_pinocchio

    g = replace(TREES["pair"], fuselage_pitch=True)
    tree = tiltwing_tree(g)
    names = tree.coordinate_names
    assert names[:4] == ["x", "z", "attitude", "delta"]
    compiled = tree.compile()
    ours, model = MultibodySystem(compiled), to_pinocchio(compiled)
    data = model.createData()
    psi = [i for i, c in enumerate(names) if c.startswith("psi")]
    rng = np.random.default_rng(21)
    for _ in range(10):
        q, qd = random_state(len(names), rng, psi)
        M = pin.crba(model, data, q)
        M = np.triu(M) + np.triu(M, 1).T
        nle = pin.nonLinearEffects(model, data, q, qd)
        assert np.abs(ours.mass_matrix(q) - M).max() <= 3e-12 * np.abs(M).max()
        assert np.abs(-ours.generalized_forces(q, qd) - nle).max() <= 3e-12 * np.abs(nle).max()
    paper = MultibodySystem(build_tiltwing_tree(TREES["pair"]))
    q, _ = random_state(len(names), rng, psi)
    q[2] = 0.0
    keep = [i for i in range(len(names)) if i != 2]
    M = ours.mass_matrix(q)
    M0 = paper.mass_matrix(q[keep])
    assert np.abs(M[np.ix_(keep, keep)] - M0).max() <= 1e-12 * np.abs(M0).max()
    assert M[2, 2] > g.fuselage_inertia[1][1]  # the wing and rotors add to the fuselage's own pitch inertia


def test_free_pitching_tree_conserves_energy_over_5_s():
    """The pitching fuselage with the counter-rotating pair, no loads: T + V kept (tolerance as above)."""
    from dataclasses import replace

    assert energy_drift(replace(TREES["pair"], fuselage_pitch=True), 8, (0.0, 0.0, 0.1, 0.3)) < 2e-11
