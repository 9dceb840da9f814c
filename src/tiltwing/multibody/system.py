"""Thin Python API over the compiled kernels, for inspection and tests.

The time loop calls the kernels directly (kernels.py); this class allocates what it returns and is not meant
for the hot path. Units SI; lambda is the generalized actuator force on each driven coordinate (N or N m).
"""

from __future__ import annotations

import numpy as np

from . import kernels as K
from .tree import STANDARD_GRAVITY, TreeModel


class MultibodySystem:
    def __init__(self, tree: TreeModel, gravity=STANDARD_GRAVITY):
        self.tree = tree
        self.n = len(tree.parent)
        self.data = K.make_data(self.n)
        self.gravity = np.asarray(gravity, float)

    def _update(self, q, qdot):
        q = np.ascontiguousarray(q, float)
        qdot = np.ascontiguousarray(qdot, float)
        K.forward_kinematics(self.tree, q, qdot, self.data)
        K.velocity_product_accelerations(self.tree, qdot, self.data)
        K.generalized_mass_matrix(self.tree, self.data)

    def kinematics(self, q, qdot=None):
        """Dict of R, o (joint origins), c (centres of mass), omega, v_c per body (copies)."""
        qdot = np.zeros(self.n) if qdot is None else qdot
        self._update(q, qdot)
        d = self.data
        return dict(R=d.R.copy(), o=d.o.copy(), c=d.c.copy(), omega=d.omega.copy(), v_c=d.v_c.copy())

    def point_velocity(self, q, qdot, body, r_world):
        self._update(q, qdot)
        out = np.zeros(3)
        K.point_velocity(self.data, body, np.asarray(r_world, float), out)
        return out

    def mass_matrix(self, q):
        self._update(q, np.zeros(self.n))
        return self.data.Mhat.copy()

    def velocity_transformation(self, q):
        """Dense B (6N x K), rows (cdot_i, omega_i) per body."""
        self._update(q, np.zeros(self.n))
        B = np.zeros((6 * self.n, self.n))
        K.velocity_transformation_matrix(self.tree, self.data, B)
        return B

    def bdot_qdot(self, q, qdot):
        """(Bdot qdot) stacked as (a0_c, alpha0) per body, 6N."""
        self._update(q, qdot)
        d = self.data
        return np.hstack([d.a0_c, d.alpha0]).ravel()

    def body_mass_matrix(self, q):
        """M = blockdiag(m_i I3, J_i) in world axes, 6N x 6N."""
        self._update(q, np.zeros(self.n))
        M = np.zeros((6 * self.n, 6 * self.n))
        for i in range(self.n):
            M[6 * i:6 * i + 3, 6 * i:6 * i + 3] = self.tree.mass[i] * np.eye(3)
            M[6 * i + 3:6 * i + 6, 6 * i + 3:6 * i + 6] = self.data.Jw[i]
        return M

    def generalized_forces(self, q, qdot, f_app=None, n_app=None, q_joint=None, gravity=None):
        self._update(q, qdot)
        z = np.zeros((self.n, 3))
        K.generalized_forces(
            self.tree, self.data,
            z if f_app is None else np.asarray(f_app, float),
            z if n_app is None else np.asarray(n_app, float),
            self.gravity if gravity is None else np.asarray(gravity, float),
            np.zeros(self.n) if q_joint is None else np.asarray(q_joint, float),
        )
        return self.data.Lhat.copy()

    def accelerations(self, q, qdot, driven=None, gamma=None, **forces):
        """(qddot, lambda) with the driven coordinates (bool mask) at accelerations gamma."""
        L = self.generalized_forces(q, qdot, **forces)
        del L
        drv = np.zeros(self.n, np.int64) if driven is None else np.asarray(driven, np.int64)
        gam = np.zeros(self.n) if gamma is None else np.asarray(gamma, float)
        qddot = np.zeros(self.n)
        lam = np.zeros(self.n)
        K.driven_solve(self.data, drv, gam, qddot, lam)
        return qddot, lam

    def energy(self, q, qdot):
        """(kinetic, potential) energy in J, potential from gravity alone."""
        self._update(q, qdot)
        return (K.kinetic_energy(self.tree, self.data),
                K.potential_energy(self.tree, self.data, self.gravity))
