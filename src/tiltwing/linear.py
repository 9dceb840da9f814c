"""Linearisation of the plant about an operating point: dx/dt = A dx + B du over the free states (glue).

The plant (plant.py) is dx/dt = f(x, u) with x = (q, qdot, aero, inflow) and u the accelerations of the driving
constraints (layout.INPUTS, rad/s^2). Driven and clamped coordinates follow their inputs exactly, so they are
removed: the free states are the free coordinates and their rates, every section state and the inflow. By
central differences of f (the compiled ``plant_derivatives``, nothing re-derived):

    A[:, j] = (f(x + e_j h_j, u) - f(x - e_j h_j, u)) / (2 h_j),   h_j = step (1 + |x_j|)
    B[:, i] = (f(x, u + e_i k) - f(x, u - e_i k)) / (2 k),          k = step (1 + |u_i|)

The truncation error is O(h^2) and the round-off O(eps |f| / h): ``step`` = 1e-6 balances them for states of
order one; ``step_study`` reports the change of A between two steps. Eigenvalues s = sigma + i omega give the
modal frequency |s| (rad/s) and damping ratio -sigma / |s|.

C and D of chosen outputs (``output_matrices``) are the same differences of the plant's outputs w.diag.

Multiblade (Coleman) coordinates (Johnson, Helicopter Theory, 12.3): each group of per-blade states x_k
(k = 0 .. n_b - 1, blade k at psi_k = psi + 2 pi k / n_b) becomes x_k = x_0 + sum_m (x_mc cos m psi_k +
x_ms sin m psi_k) + x_d (-1)^k, i.e. x_rot = T(psi) x_mbc, and then A_mbc = T^-1 (A T - Omega dT/dpsi). For an
isotropic rotor in axial flow A_mbc is constant and its eigenvalues are the fixed-frame modes.
Units: SI (the states' own).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from .assembly import make_work
from .layout import DRIVE_FREE, INPUTS
from .plant import plant_derivatives


@dataclass(frozen=True)
class Linearization:
    A: np.ndarray  #: (n, n) over the free states, 1/s
    B: np.ndarray  #: (n, n_u), per input (rad/s^2)
    states: tuple  #: names of the free states (rows and columns of A)
    inputs: tuple  #: names of the inputs (columns of B)
    index: np.ndarray  #: positions of the free states in the full state vector y

    def eigen(self):
        """(eigenvalues, frequency |s| rad/s, damping ratio -Re s / |s|), sorted by frequency."""
        s = np.linalg.eigvals(self.A)
        s = s[np.argsort(np.abs(s))]
        mag = np.abs(s)
        with np.errstate(invalid="ignore", divide="ignore"):
            zeta = np.where(mag > 0.0, -s.real / mag, 0.0)
        return s, mag, zeta


def structural_state_index(layout) -> np.ndarray:
    """Positions in y of the free coordinates and their rates only."""
    free = np.flatnonzero(layout.addr.drive == DRIVE_FREE)
    return np.concatenate([layout.blocks["q"].start + free, layout.blocks["qdot"].start + free])


def free_state_index(layout) -> np.ndarray:
    """Positions in y of the plant's free states: free coordinates and their rates, aero, inflow."""
    free = np.flatnonzero(layout.addr.drive == DRIVE_FREE)
    b = layout.blocks
    return np.concatenate([b["q"].start + free, b["qdot"].start + free,
                           np.arange(b["aero"].start, b["aero"].stop), np.arange(b["inflow"].start, b["inflow"].stop)])


def linearize(sim, y=None, u=None, step: float = 1e-6, index=None) -> Linearization:
    """A and B of the plant of ``sim`` (a timeloop.Simulation, or anything with ``model`` and ``layout``)
    about state y (default: its current state) and inputs u (default: zero accelerations, i.e. the drives at
    constant rate). ``index``: a subset of the free states (default: all of them), e.g. the structural ones
    in vacuum, where the frozen section states couple to nothing."""
    m, lay = sim.model, sim.layout
    y0 = np.array(sim.y if y is None else y, float)
    u0 = np.zeros(len(INPUTS)) if u is None else np.asarray(u, float)
    w = make_work(m, lay.n_diag)
    idx = free_state_index(lay) if index is None else np.asarray(index, np.int64)

    def f(y, u):
        plant_derivatives(m, w, y, u)
        return w.ydot[idx].copy()

    n = len(idx)
    A = np.zeros((n, n))
    for j, k in enumerate(idx):
        h = step * (1.0 + abs(y0[k]))
        yp, ym = y0.copy(), y0.copy()
        yp[k] += h
        ym[k] -= h
        A[:, j] = (f(yp, u0) - f(ym, u0)) / (2.0 * h)
    B = np.zeros((n, len(u0)))
    for i in range(len(u0)):
        k = step * (1.0 + abs(u0[i]))
        up, um = u0.copy(), u0.copy()
        up[i] += k
        um[i] -= k
        B[:, i] = (f(y0, up) - f(y0, um)) / (2.0 * k)
    names = lay.state_names()
    return Linearization(A=A, B=B, states=tuple(names[k] for k in idx), inputs=INPUTS, index=idx)


def output_matrices(sim, outputs, y=None, u=None, step: float = 1e-6, index=None):
    """C and D of chosen plant outputs (names of Layout.output_names(), e.g. 'thrust', 'rotor_power'),
    dy_out = C dx + D du, by central differences like A and B, over the same free states. Returns
    (C (n_out, n), D (n_out, n_u), output names)."""
    m, lay = sim.model, sim.layout
    names = lay.output_names()
    missing = [o for o in outputs if o not in names]
    if missing:
        raise KeyError(f"no output named {missing[0]!r}; the outputs are {', '.join(names)}")
    rows = [names.index(o) for o in outputs]
    y0 = np.array(sim.y if y is None else y, float)
    u0 = np.zeros(len(INPUTS)) if u is None else np.asarray(u, float)
    w = make_work(m, lay.n_diag)
    idx = free_state_index(lay) if index is None else np.asarray(index, np.int64)

    def g(y, u):
        plant_derivatives(m, w, y, u)
        return w.diag[rows].copy()

    C = np.zeros((len(rows), len(idx)))
    for j, k in enumerate(idx):
        h = step * (1.0 + abs(y0[k]))
        yp, ym = y0.copy(), y0.copy()
        yp[k] += h
        ym[k] -= h
        C[:, j] = (g(yp, u0) - g(ym, u0)) / (2.0 * h)
    D = np.zeros((len(rows), len(u0)))
    for i in range(len(u0)):
        k = step * (1.0 + abs(u0[i]))
        up, um = u0.copy(), u0.copy()
        up[i] += k
        um[i] -= k
        D[:, i] = (g(y0, up) - g(y0, um)) / (2.0 * k)
    return C, D, tuple(outputs)


def linearize_record(sim, i: int, step: float = 1e-6) -> Linearization:
    """A and B about the i-th recorded instant of a Simulation run: its state, and the inputs u its controller
    produced there (one evaluation of assembly.rhs at the record's time)."""
    from .assembly import rhs

    y = sim.rec_y[i].copy()
    w = make_work(sim.model, sim.layout.n_diag)
    w.u_external[:] = sim.work.u_external
    rhs(sim.model, w, float(sim.rec_t[i]), y)
    return linearize(sim, y=y, u=w.u.copy(), step=step)


def step_study(sim, y=None, u=None, steps=(1e-5, 1e-6, 1e-7)) -> dict:
    """max |A(step) - A(next step)| / max |A| for successive steps: how well the differences have converged."""
    As = [linearize(sim, y, u, s).A for s in steps]
    scale = max(np.abs(As[-1]).max(), 1e-300)
    return {(a, b): float(np.abs(x - z).max() / scale) for (a, x), (b, z) in zip(zip(steps, As), zip(steps[1:], As[1:]))}


def multiblade_basis(n_blades: int, psi: float):
    """(T, dT/dpsi) of the multiblade (Coleman) transform x_k = sum_c T[k, c] x_c for the n_b blades at
    azimuths psi_k = psi + 2 pi k / n_b: columns collective 1, then cos(m psi_k), sin(m psi_k) for
    m = 1 .. (n_b - 1) // 2, then the reactionless (-1)^k when n_b is even (Johnson, Helicopter Theory, 12.3)."""
    n_b = n_blades
    k = np.arange(n_b)
    pk = psi + 2.0 * np.pi * k / n_b
    cols, dcols = [np.ones(n_b)], [np.zeros(n_b)]
    for m in range(1, (n_b - 1) // 2 + 1):
        cols += [np.cos(m * pk), np.sin(m * pk)]
        dcols += [-m * np.sin(m * pk), m * np.cos(m * pk)]
    if n_b % 2 == 0:
        cols.append((-1.0) ** k)
        dcols.append(np.zeros(n_b))
    return np.column_stack(cols), np.column_stack(dcols)


def multiblade_names(n_blades: int) -> list[str]:
    names = ["0"]
    for m in range(1, (n_blades - 1) // 2 + 1):
        names += [f"{m}c", f"{m}s"]
    return names + (["d"] if n_blades % 2 == 0 else [])


def to_multiblade(lin: Linearization, layout, psi: float, omega: float) -> Linearization:
    """The linearisation in multiblade coordinates at rotor azimuth psi and speed omega (rad, rad/s).

    Every group of per-blade states (one coordinate, or its rate, or one section state, of each blade) is
    replaced by its multiblade components, x_rot = T(psi) x_mbc; the others are kept. With dT/dt = omega
    dT/dpsi: A_mbc = T^-1 (A T - dT/dt), B_mbc = T^-1 B. For an isotropic rotor in axial flow A_mbc does not
    depend on psi, and its eigenvalues are the fixed-frame modes (cyclic ones at nu +- 1 per rev)."""
    nb = layout.n_blades
    groups: dict = {}
    for i, name in enumerate(lin.states):
        key, blade = _blade_group(name, nb)
        if key is not None:
            groups.setdefault(key, {})[blade] = i
    n = len(lin.states)
    T, Td = np.eye(n), np.zeros((n, n))
    Tb, dTb = multiblade_basis(nb, psi)
    names = list(lin.states)
    for key, members in groups.items():
        if len(members) != nb:
            continue
        rows = [members[k] for k in range(nb)]
        T[np.ix_(rows, rows)] = Tb
        Td[np.ix_(rows, rows)] = omega * dTb
        for r, c in zip(rows, multiblade_names(nb)):
            names[r] = f"{key} [{c}]"
    Ti = np.linalg.inv(T)
    return Linearization(A=Ti @ (lin.A @ T - Td), B=Ti @ lin.B, states=tuple(names), inputs=lin.inputs,
                         index=lin.index)


def _blade_group(name: str, n_blades: int):
    """(group key, blade) of a per-blade state name of Layout.state_names(), or (None, None)."""
    m = re.fullmatch(r"(beta|theta|zeta)_(\d+)(_dot)?", name)
    if m:
        return m.group(1) + (m.group(3) or ""), int(m.group(2))
    m = re.fullmatch(r"aero state (\d+) of blade (\d+) at point (\d+)", name)
    if m:
        return f"aero state {m.group(1)} at point {m.group(3)}", int(m.group(2))
    return None, None
