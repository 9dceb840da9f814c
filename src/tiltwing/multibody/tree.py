"""Kinematic tree of rigid bodies, described in Python and compiled into flat arrays.

A tree of N rigid bodies, each joined to its parent (or to ground, parent -1) by one single-degree-of-freedom
joint, so the tree has K = N joint coordinates q (paper section 2.1.1: "joint coordinates"). Body i's joint is
joint i and coordinate i; bodies are stored parents-first.

Frames. Every body carries a frame. The frame of body i is obtained from its parent's frame by

    1. a fixed placement: translation ``origin`` (m, in the parent frame) and rotation ``rotation`` R0,
       giving the joint frame J_i;
    2. the joint motion about/along the unit ``axis`` u (given in J_i): a rotation Rot(u, q_i) for a revolute
       joint (rad), a translation u q_i for a prismatic joint (m).

So R_i = R_p R0_i Rot(u_i, q_i) and o_i = o_p + R_p origin_i (+ R_p R0_i u_i q_i for a prismatic joint).
This is the same convention as Pinocchio's ``jointPlacement`` followed by the joint transform, which is why
the two can be compared body by body.

Mass properties: mass m_i (kg), centre of mass ``com`` (m, in the body frame) and inertia tensor about the
centre of mass ``inertia`` (kg m^2, in the body frame). A massless body (the intermediate body of two stacked
prismatic joints) is allowed.
"""

from __future__ import annotations

from collections import namedtuple
from dataclasses import dataclass, field

import numpy as np

REVOLUTE = 0
PRISMATIC = 1
STANDARD_GRAVITY = (0.0, 0.0, -9.80665)
"""m/s^2, inertial Z up: the default gravity of the Python-side systems (the model takes the aircraft's)."""
JOINT_TYPES = {"revolute": REVOLUTE, "prismatic": PRISMATIC}

# The compiled tree: flat float64/int64 arrays, passed as one tuple to the Numba kernels.
TreeModel = namedtuple(
    "TreeModel",
    ["parent", "jtype", "axis", "origin", "rotation", "mass", "com", "inertia"],
)


@dataclass
class Body:
    """One rigid body and the joint that connects it to its parent."""

    name: str
    parent: int  # index of the parent body, -1 for ground
    joint: str  # "revolute" or "prismatic"
    axis: tuple  # unit axis in the joint frame
    origin: tuple = (0.0, 0.0, 0.0)  # joint frame origin in the parent frame (m)
    rotation: np.ndarray = field(default_factory=lambda: np.eye(3))  # joint frame orientation in parent
    mass: float = 0.0  # kg
    com: tuple = (0.0, 0.0, 0.0)  # centre of mass in the body frame (m)
    inertia: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))  # about com, body frame (kg m^2)
    coordinate: str = ""  # name of the joint coordinate that moves this body ("" = the body's name)


class Tree:
    """A kinematic tree under construction. ``add`` bodies parents-first, then ``compile``."""

    def __init__(self) -> None:
        self.bodies: list[Body] = []
        self.names: dict[str, int] = {}

    def add(self, body: Body) -> int:
        if body.name in self.names:
            raise ValueError(f"body name {body.name!r} is used twice")
        if not -1 <= body.parent < len(self.bodies):
            raise ValueError(f"body {body.name!r}: parent {body.parent} must be an earlier body or -1")
        if body.joint not in JOINT_TYPES:
            raise ValueError(f"body {body.name!r}: joint must be 'revolute' or 'prismatic', got {body.joint!r}")
        axis = np.asarray(body.axis, float)
        if abs(np.linalg.norm(axis) - 1.0) > 1e-12:
            raise ValueError(f"body {body.name!r}: joint axis {axis} is not a unit vector")
        rot = np.asarray(body.rotation, float)
        if np.abs(rot.T @ rot - np.eye(3)).max() > 1e-12 or np.linalg.det(rot) < 0:
            raise ValueError(f"body {body.name!r}: placement rotation is not a proper rotation matrix")
        if body.mass < 0:
            raise ValueError(f"body {body.name!r}: mass {body.mass} kg is negative")
        inertia = np.asarray(body.inertia, float)
        if np.abs(inertia - inertia.T).max() > 1e-9 * max(1.0, np.abs(inertia).max()):
            raise ValueError(f"body {body.name!r}: inertia tensor is not symmetric")
        if np.linalg.eigvalsh(inertia).min() < -1e-12:
            raise ValueError(f"body {body.name!r}: inertia tensor is not positive semi-definite")
        self.names[body.name] = len(self.bodies)
        self.bodies.append(body)
        return len(self.bodies) - 1

    @property
    def body_names(self) -> list[str]:
        return [b.name for b in self.bodies]

    @property
    def coordinate_names(self) -> list[str]:
        """Name of coordinate i (the joint of body i)."""
        return [b.coordinate or b.name for b in self.bodies]

    def compile(self) -> TreeModel:
        b = self.bodies
        return TreeModel(
            parent=np.array([x.parent for x in b], dtype=np.int64),
            jtype=np.array([JOINT_TYPES[x.joint] for x in b], dtype=np.int64),
            axis=np.array([x.axis for x in b], dtype=np.float64).reshape(-1, 3),
            origin=np.array([x.origin for x in b], dtype=np.float64).reshape(-1, 3),
            rotation=np.array([x.rotation for x in b], dtype=np.float64).reshape(-1, 3, 3),
            mass=np.array([x.mass for x in b], dtype=np.float64),
            com=np.array([x.com for x in b], dtype=np.float64).reshape(-1, 3),
            inertia=np.array([x.inertia for x in b], dtype=np.float64).reshape(-1, 3, 3),
        )


def export_tree(tree: TreeModel, names: list[str] | None = None) -> dict:
    """The compiled tree as plain data (lists), in the documented layout of docs/multibody.md.

    Keys: ``bodies`` (list of dicts with name, parent, joint, axis, origin, rotation, mass, com, inertia),
    ``units`` and ``convention``. ``json.dumps`` of the result rebuilds the tree in another tool.
    """
    n = len(tree.parent)
    names = names or [f"body{i}" for i in range(n)]
    inv = {v: k for k, v in JOINT_TYPES.items()}
    bodies = []
    for i in range(n):
        bodies.append(
            dict(
                name=names[i],
                parent=int(tree.parent[i]),
                joint=inv[int(tree.jtype[i])],
                axis=tree.axis[i].tolist(),
                origin=tree.origin[i].tolist(),
                rotation=tree.rotation[i].tolist(),
                mass=float(tree.mass[i]),
                com=tree.com[i].tolist(),
                inertia=tree.inertia[i].tolist(),
            )
        )
    return dict(
        bodies=bodies,
        units=dict(length="m", mass="kg", inertia="kg m^2", angle="rad"),
        convention="child frame = parent frame * (origin, rotation) * joint motion about/along axis; "
        "inertia about the centre of mass in the body frame",
    )


def import_tree(data: dict) -> TreeModel:
    """Rebuild a compiled tree from ``export_tree`` output."""
    t = Tree()
    for b in data["bodies"]:
        t.add(
            Body(
                name=b["name"], parent=b["parent"], joint=b["joint"], axis=tuple(b["axis"]),
                origin=tuple(b["origin"]), rotation=np.array(b["rotation"]), mass=b["mass"],
                com=tuple(b["com"]), inertia=np.array(b["inertia"]),
            )
        )
    return t.compile()
