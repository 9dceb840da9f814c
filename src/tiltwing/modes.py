"""Modes: eigen-analysis with mode names, Floquet analysis over one revolution, the Campbell diagram (glue).

Eigen-analysis of dx/dt = A x (linear.py): s = sigma + i omega_d, frequency |s| (rad/s), damping ratio
-sigma/|s|. Each mode is named after the state family that carries most of its eigenvector's coordinate part
(|v_i|^2 summed over the family; fuselage translations divided by the rotor radius): flap, lag, fuselage x or
z, and in multiblade coordinates flap/lag collective, cyclic (1c, 1s) or reactionless (d); the section states
and the inflow when they dominate.

Floquet (Floquet 1883; Peters & Hohenemser, J. AHS 16(2), 1971; Friedmann, Hammond & Woo, Int. J. Num.
Meth. Eng. 11, 1977): where the rotor sees edgewise flow the linearised system is periodic, A(t + T) = A(t),
T = 2 pi / Omega. Its monodromy matrix Phi = dx(T)/dx(0) (the one-revolution map of the model itself,
central differences of periodic.march) has eigenvalues mu_j, and the characteristic exponents

    s_j = ln(mu_j) / T = ln|mu_j| / T + i (arg mu_j + 2 pi k) / T

have an unambiguous real part (the damping, 1/s) and a frequency known modulo Omega (principal value here).
In hover A is constant and s_j are its eigenvalues modulo i Omega.

Campbell (fan) diagram: the modal frequencies and damping against rotor speed, in vacuum (about the
undeflected rotor) and with aerodynamics (about the periodic hover state at a fixed collective), in the
rotating frame (A) and the fixed frame (A in multiblade coordinates, linear.to_multiblade): fixed-frame
cyclic modes at |nu -+ 1| per rev (Johnson, Helicopter Theory, 1980, sec. 12.3). Units: SI, per-rev labelled.
"""

from __future__ import annotations

import math
import re

import numpy as np
import xarray as xr

from . import periodic
from .linear import linearize, structural_state_index, to_multiblade

COORDINATE_SHARE = 0.04**2  # on |v|^2: the largest coordinate >= 4 % of the largest section state
_MBC = {"0": "collective", "1c": "cyclic", "1s": "cyclic", "d": "reactionless"}


def state_family(name: str) -> str | None:
    """The family of a state name (rates and coordinates alike), or None for states that name no mode."""
    base = name[:-4] if name.endswith("_dot") else name
    base = base.replace("_dot [", " [")
    if base in ("x", "z"):
        return f"fuselage {base}"
    m = re.fullmatch(r"(beta|zeta|theta)(?:_\d+| \[(\w+)\])", base)
    if m:
        joint = {"beta": "flap", "zeta": "lag", "theta": "pitch"}[m.group(1)]
        return joint if m.group(2) is None else f"{joint} {_MBC.get(m.group(2), m.group(2))}"
    if base.startswith("aero state"):
        return "section states"
    if "induced velocity" in base:
        return "inflow"
    return None


def mode_names(lin, vectors: np.ndarray, radius: float) -> list[str]:
    """The name of each eigenvector (columns of ``vectors``): its dominant family (module docstring). The
    coordinates name the mode when their largest component is at least 4 % of the largest section state (in
    the hover flap modes the lift-deficiency states move 12 times as much as beta, in the pure section-state
    modes the coordinates move less than 2 %); rates are left out: they are the coordinates times s."""
    fam = [state_family(n) for n in lin.states]
    coord = np.array([f is not None and not n.endswith("_dot") and "_dot [" not in n
                      and f not in ("section states", "inflow") for n, f in zip(lin.states, fam)])
    scale = np.array([1.0 / radius if f and f.startswith("fuselage") else 1.0 for f in fam])
    names = []
    for v in vectors.T:
        w = np.abs(v * scale) ** 2
        other = np.array([f in ("section states", "inflow") for f in fam])
        big_coord = w[coord].max() if coord.any() else 0.0
        use = coord if big_coord >= COORDINATE_SHARE * (w[other].max() if other.any() else 0.0) else other
        totals: dict = {}
        for i in np.flatnonzero(use):
            totals[fam[i]] = totals.get(fam[i], 0.0) + w[i]
        names.append(max(totals, key=totals.get) if totals else "other")
    return names


def eigen_dataset(lin, radius: float, omega: float | None = None) -> xr.Dataset:
    """Every eigenvalue of lin.A with its name, frequency (rad/s, and per rev when omega is given) and
    damping ratio, sorted by frequency."""
    s, V = np.linalg.eig(lin.A)
    order = np.argsort(np.abs(s))
    s, V = s[order], V[:, order]
    return _mode_table(s, mode_names(lin, V, radius), omega)


def _mode_table(s, names, omega):
    mag = np.abs(s)
    with np.errstate(invalid="ignore", divide="ignore"):
        zeta = np.where(mag > 0.0, -s.real / mag, 0.0)
    ds = xr.Dataset({
        "real_1_per_s": ("mode", s.real, {"units": "1/s", "long_name": "real part sigma (growth > 0)"}),
        "imag_rad_s": ("mode", s.imag, {"units": "rad/s", "long_name": "damped frequency"}),
        "frequency_rad_s": ("mode", mag, {"units": "rad/s", "long_name": "modal frequency |s|"}),
        "damping_ratio": ("mode", zeta, {"units": "1", "long_name": "-sigma / |s|"}),
        "name": ("mode", np.array(names, dtype=object), {"long_name": "dominant state family"}),
    })
    if omega:
        ds["frequency_per_rev"] = ("mode", mag / omega, {"units": "1/rev", "long_name": "|s| / Omega"})
    return ds


def monodromy(rig, y0: np.ndarray, index: np.ndarray, step: float = 1e-6) -> np.ndarray:
    """Phi[:, j] = (x(T; y0 + h e_j) - x(T; y0 - h e_j)) / (2 h) over the states ``index`` (rig layout)."""
    n = len(index)
    Phi = np.zeros((n, n))
    for j, k in enumerate(index):
        h = step * (1.0 + abs(y0[k]))
        out = []
        for sgn in (1.0, -1.0):
            y = y0.copy()
            y[k] += sgn * h
            periodic.march(rig, y, 1)
            out.append(y[index])
        Phi[:, j] = (out[0] - out[1]) / (2.0 * h)
    return Phi


def floquet(rig, y0: np.ndarray, index=None, radius: float = 1.0) -> xr.Dataset:
    """Characteristic exponents of the periodic orbit through y0 (a periodic state of ``rig``), over the
    states ``index`` (default: the free coordinates, their rates and the inflow; the section states relax
    within a few milliseconds and are left to follow)."""
    from .linear import Linearization

    lay = rig.layout
    if index is None:
        index = np.concatenate([structural_state_index(lay), [lay.addr.inflow]])
    T = 2.0 * math.pi / rig.omega
    mu, V = np.linalg.eig(monodromy(rig, y0, index))
    s = np.log(mu.astype(complex)) / T
    order = np.argsort(np.abs(s))
    names_all = lay.state_names()
    lin = Linearization(A=np.zeros((1, 1)), B=np.zeros((1, 1)), states=tuple(names_all[k] for k in index),
                        inputs=(), index=np.asarray(index))
    ds = _mode_table(s[order], mode_names(lin, V[:, order], radius), rig.omega)
    ds["multiplier_abs"] = ("mode", np.abs(mu[order]), {"units": "1", "long_name": "|mu| per revolution"})
    ds.attrs["note"] = "frequencies are principal values, known modulo Omega"
    return ds


def linear_modes(rig, y: np.ndarray, vacuum: bool, fixed_frame: bool) -> xr.Dataset:
    """The rig's modes about state y, in the rotating frame or (multiblade) the fixed frame."""
    index = structural_state_index(rig.layout) if vacuum else None
    lin = linearize(rig, y=y, index=index)
    if fixed_frame:
        a = rig.layout.addr
        lin = to_multiblade(lin, rig.layout, float(y[a.q + a.azimuth]), rig.omega)
    R = float(rig.model.rotor.radius)
    return eigen_dataset(lin, R, rig.omega)


def campbell(aircraft, rotor_speeds, aero: bool = False, collective_deg: float = 6.0, fixed_frame: bool = False,
             families=("flap", "lag"), max_per_rev: float = 3.0) -> xr.Dataset:
    """The Campbell diagram: modes of the whirl-tower rig (x, z clamped, tilt 0, still air) at each rotor speed
    (rad/s), in vacuum about the undeflected rotor, or with aerodynamics about the periodic hover state at
    ``collective_deg``. Keeps the modes (one of each conjugate pair) of the named families up to max_per_rev."""
    rows = []
    for om in rotor_speeds:
        rig = periodic.make_rig(aircraft, float(om), vacuum=not aero)
        y = periodic.flight_state(rig, 0.0, 0.0, 0.0, collective_deg * math.pi / 180 if aero else 0.0,
                                  0.0 if not aero else 5.0)
        if aero:
            periodic.periodic_state(rig, y, tol=1e-4, periodic_tol=1e-4)
        ds = linear_modes(rig, y, vacuum=not aero, fixed_frame=fixed_frame)
        named = np.array([any(str(n).startswith(f) for f in families) for n in ds.name.values])
        keep = (ds.imag_rad_s.values >= 0.0) & (ds.frequency_rad_s.values <= max_per_rev * om) & named
        rows.append(ds.isel(mode=np.flatnonzero(keep)))
    return _finish(_stack(rows, np.asarray(rotor_speeds, float)), aero, fixed_frame, collective_deg)


def _stack(rows, speeds) -> xr.Dataset:
    """Stack per-speed mode tables of different lengths into (rotor_speed, mode), NaN-padded."""
    n = max(len(r.mode) for r in rows)
    data = {}
    for v in ("real_1_per_s", "imag_rad_s", "frequency_rad_s", "damping_ratio"):
        a = np.full((len(rows), n), np.nan)
        for i, r in enumerate(rows):
            a[i, :len(r.mode)] = r[v].values
        data[v] = (("rotor_speed_rad_s", "mode"), a, rows[0][v].attrs)
    names = np.full((len(rows), n), "", dtype=object)
    for i, r in enumerate(rows):
        names[i, :len(r.mode)] = r["name"].values
    data["name"] = (("rotor_speed_rad_s", "mode"), names, {"long_name": "dominant state family"})
    out = xr.Dataset(data, coords={"rotor_speed_rad_s": ("rotor_speed_rad_s", speeds, {"units": "rad/s"})})
    out["frequency_per_rev"] = out.frequency_rad_s / out.rotor_speed_rad_s
    out.frequency_per_rev.attrs["units"] = "1/rev"
    return out


def _finish(out, aero, fixed_frame, collective_deg):
    out.attrs.update(frame="fixed (multiblade)" if fixed_frame else "rotating",
                     aerodynamics="on" if aero else "vacuum", collective_deg=collective_deg if aero else 0.0)
    return out
