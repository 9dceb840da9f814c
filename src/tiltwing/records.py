"""The raw records of a run (numpy arrays, SI) as the time loop keeps them, and the layout that names them.

Their own module, imported by the compiled time loop's file: its kernels' cache key covers the files it imports
(_cache.py), and the results' file (results.py: names, units, the netCDF writer) changes without them.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class Records:
    """Raw records of a run (numpy): times (n,), states (n, n_y), outputs (n, n_diag), sections
    (n, n_b, n_p, 8), the layout that names them, and how the run went (meta)."""

    t: np.ndarray
    y: np.ndarray
    diag: np.ndarray
    sec: np.ndarray
    layout: object
    meta: dict = field(default_factory=dict)

    def q(self, name: str) -> np.ndarray:
        """Coordinate ``name`` over time (n,), or a blade joint 'beta', 'theta', 'zeta' (n, n_b) (SI)."""
        return self.y[:, self.layout.blocks["q"].start + self.layout.q_index(name)]

    def qdot(self, name: str) -> np.ndarray:
        """Rate of coordinate ``name`` over time, as ``q``."""
        return self.y[:, self.layout.qdot_index(name)]

    @classmethod
    def empty(cls, layout) -> "Records":
        return cls(t=np.zeros(0), y=np.zeros((0, layout.n_y)), diag=np.zeros((0, layout.n_diag)),
                   sec=np.zeros((0, layout.n_blades, layout.n_points, 8)), layout=layout)
