"""The airfoil of a section model: packaged tables, loading, checking, and Beddoes-Leishman constants from the table.

What the kernels take
---------------------
``Airfoil(bl, alpha, mach, cl, cd, cm)``: ``bl`` the Beddoes-Leishman constants (bl_constants layout, one row per
Mach point, ascending), the others the static table exactly as ``table_lookup`` takes them (alpha rad,
coefficients (n_mach, n_alpha)).  ``airfoil_model(table, constants)`` builds it:

    constants = "naca0012": the tabulated Leishman-Crouse NACA 0012 set (``make_bl_table()``), whatever the table
    constants = "fit":      ``fit_bl_constants(table)`` below
    constants = "auto":     "naca0012" for the packaged NACA 0012 tables (so the flight does not change), "fit"
                            for any other table (default)
    constants = an array:   that (n, N_COLS) table as it is

Constants from the airfoil table (``fit_bl_constants``)
------------------------------------------------------
One row per Mach row of the table, Mach column = the table's Mach number M, beta = sqrt(1 - min(M, 0.95)^2).
Angles in rad (degrees below for readability), coefficients dimensionless.  Sources: Leishman & Beddoes 1989,
"A semi-empirical model for dynamic stall", J. AHS 34(3) (the Kirchhoff separation point, its exponential fit,
the moment form); Leishman & Nguyen 1990, "State-space representation of unsteady airfoil behavior", AIAA J.
28(5) (the attached-flow model and its constants); Leishman, Principles of Helicopter Aerodynamics, 2nd ed.
(2006), ch. 8 (zero-lift angle of cambered sections, identification of the constants from static data).

1. Zero-lift angle and lift slope (linear range).  Near zero lift the static lift is linear:
       cl = C_La (alpha - alpha0)                                    (Leishman 2006, ch. 8)
   alpha0: the upward zero crossing of cl nearest 0 within +-20 deg; then least squares of cl against alpha over
   the table angles within +-6 deg of alpha0 (iterated until alpha0 moves by < 1e-12 rad).  The kernel uses
   C_Na = C_Na0 / beta (Prandtl-Glauert), so the stored slope is the incompressible equivalent
       C_Na0 = C_La beta    (/rad).
2. Kirchhoff separation point (Leishman & Beddoes 1989).  The steady model's normal force is
       C_N = C_Na ((1 + sqrt f)/2)^2 (alpha - alpha0) + C_D0 sin alpha,
   so each table angle with 1 deg <= alpha - alpha0 <= 25 deg gives
       k = [cl cos alpha + (cd - C_D0) sin alpha] / [C_La (alpha - alpha0)],   k clipped to [1/4, 1],
       f = (2 sqrt k - 1)^2
   (the table's normal force cl cos a + cd sin a less the profile-drag part the kernel adds itself; the
   difference, (cd - C_D0) sin a, is 0.002 at 15 deg for the NACA 0012).  alpha1, S1, S2 (rad) minimise
   sum (f - f_m)^2 with the exponential form, x = alpha - alpha0,
       f_m = 1 - 0.3 exp((x - alpha1)/S1)  (x <= alpha1),    0.04 + 0.66 exp((alpha1 - x)/S2)  (x > alpha1)
   by nested grids (alpha1 to 0.00025 deg, S1 and S2 to 0.01 %).  The model is symmetric in alpha - alpha0:
   the negative branch mirrors the positive one, which is fitted (lifting sections work there).
3. C_D0 = cd(alpha0), C_M0 = cm(alpha0) (table interpolation).
4. Moment constants (Leishman & Beddoes 1989): over the same angles,
       cm - C_M0 = [K0 + K1 (1 - f_m) + K2 sin(pi f_m^2)] C_N^f,   C_N^f = C_La ((1 + sqrt f_m)/2)^2 (alpha - alpha0),
   linear least squares in (K0, K1, K2) when the three columns are well-conditioned (condition number of the
   column-normalised matrix <= 1000; about 5 for the NACA 0012).  Otherwise -- e.g. a column is zero because
   f_m stays 1 -- the NACA 0012 values at that Mach number are kept.  A table without a cm column (cm = 0) gives
   K0 = K1 = K2 = 0 and C_M0 = 0: the moment of the section is then the table's, zero.
5. Not fitted (they do not depend on the airfoil in this model): eta (the NACA 0012 value at that Mach number,
   0.965 at M <= 0.3) and the indicial constants A1, b1, A2, b2 (Beddoes' A1 = 0.3, b1 = 0.14, A2 = 0.7,
   b2 = 0.53; Leishman & Nguyen 1990).

On the packaged Sheldahl-Klimas NACA 0012 (Re = 5e6, one Mach row M = 0) this gives C_Na0 = 6.3025 /rad,
alpha0 = 0, alpha1 = 14.56 deg, S1 = 2.69 deg, S2 = 1.92 deg (tabulated at M = 0.3: 6.3025, 0, 15.25, 3.0, 2.3),
K0 = 0.0023, K1 = -0.098, K2 = 0.006 (tabulated 0.0025, -0.135, 0.04), C_D0 = 0.0064, C_M0 = 0 (-0.0037);
``bl_fit_report`` returns these numbers and the residuals for any table.

Refusal rules (``check_airfoil``, run by ``load_airfoil`` and by the configuration) -- ``AirfoilTableError``
(a ``TableError``, so a ``ValueError``) naming the file, the line (when the value came from a file line) and,
in the reason, the Mach row and the angle:
    * a negative drag coefficient anywhere on the circle;
    * angles or Mach numbers not strictly ascending;
    * no upward zero crossing of cl within +-20 deg, or a lift slope <= 0 near alpha0;
    * fewer than 3 table angles within +-6 deg of alpha0, or a linear fit whose RMS deviation exceeds 5 % of
      C_La x 6 deg (the lift is not linear there; 0 for the NACA 0012);
    * fewer than 6 table angles in the separation range, or fewer than 2 on either side of the fitted alpha1,
      or alpha1 at the end of the range (no stall within alpha0 + 25 deg);
    * a separation fit whose normal force C_Na ((1 + sqrt f_m)/2)^2 (alpha - alpha0) misses the table's by more
      than 0.1 RMS over the separation range (0.025 and 0.030 for the packaged Re = 5e6 and 2e6 tables).

Units: SI, angles in rad (degrees in files and messages).
"""

from __future__ import annotations

import functools
import math
from collections import namedtuple
from pathlib import Path

import numpy as np

from .bl_constants import (
    COL_ALPHA0, COL_ALPHA1, COL_CD0, COL_CM0, COL_CNA0, COL_K0, COL_K1, COL_K2, COL_MACH, COL_S1, COL_S2, N_COLS,
    make_bl_table, tabulated_row,
)
from .tables import AirfoilTable, TableError, load_c81, load_csv, packaged_table

__all__ = [
    "Airfoil", "AirfoilTableError", "PACKAGED_AIRFOILS", "packaged_airfoil_path", "load_airfoil", "check_airfoil",
    "is_packaged_naca0012", "fit_bl_constants", "bl_fit_report", "airfoil_model", "lift_slope",
    "separation_points", "fit_separation", "fit_moment",
]

Airfoil = namedtuple("Airfoil", ["bl", "alpha", "mach", "cl", "cd", "cm"])
"""What the section, blade-element and wing kernels take: Beddoes-Leishman constants ``bl`` (rows = Mach points)
and the static table (alpha (n_alpha,) rad, mach (n_mach,), cl, cd, cm (n_mach, n_alpha)); C-contiguous float64."""

#: packaged airfoil tables, by the name an ``airfoil`` key may give instead of a path (file in tiltwing/data/airfoils).
#: "naca0012" is the Re = 5e6 table: the rotor at 0.75 R in hover runs at Re ~ 4e6, the wing in cruise ~ 9e6.
PACKAGED_AIRFOILS: dict[str, str] = {
    "naca0012": "naca0012_sheldahl_klimas_re5e6.csv",
    "naca0012_re5e6": "naca0012_sheldahl_klimas_re5e6.csv",
    "naca0012_re2e6": "naca0012_sheldahl_klimas_re2e6.csv",
}

_DEG = math.pi / 180.0
_M_MAX = 0.95               # the kernel's Mach clamp (section.M_MAX)
ZERO_SEARCH = 20.0 * _DEG   # rad: where the zero-lift crossing is looked for
LINEAR_HALF_WIDTH = 6.0 * _DEG  # rad: the linear range about alpha0
MIN_LINEAR_POINTS = 3
LINEAR_RMS_LIMIT = 0.05     # of C_La * LINEAR_HALF_WIDTH
SEPARATION_RANGE = (1.0 * _DEG, 25.0 * _DEG)  # rad from alpha0: the angles of the separation and moment fits
MIN_SEPARATION_POINTS = 6
CN_RMS_LIMIT = 0.1
K_CONDITION_LIMIT = 1e3


class AirfoilTableError(TableError):
    """An airfoil table the section model cannot use: ``path``, ``line`` (None when not from a file line) and
    ``reason`` (naming the Mach row and the angle)."""

    def __init__(self, path, line, reason):
        self.path = str(path)
        self.line = line
        self.reason = reason
        where = f"{self.path}: " if self.path else ""
        if line is not None:
            where += f"line {line}: "
        super().__init__(where + reason)

    def __reduce__(self):
        return (type(self), (self.path, self.line, self.reason))


# ----------------------------------------------------------------------------------------------------------
# packaged tables and loading
# ----------------------------------------------------------------------------------------------------------


def packaged_airfoil_path(name: str) -> Path:
    """The file of a packaged airfoil name."""
    return Path(__file__).resolve().parents[1] / "data" / "airfoils" / PACKAGED_AIRFOILS[name]


@functools.lru_cache(maxsize=None)
def _packaged(filename: str) -> AirfoilTable:
    return packaged_table(filename, filename)


def load_airfoil(name_or_path, check: bool = True) -> AirfoilTable:
    """A packaged table by name (``PACKAGED_AIRFOILS``) or a file: ``.c81`` -> ``load_c81``, else ``load_csv``.

    check: run ``check_airfoil`` (raises ``AirfoilTableError``).  Malformed files raise ``TableError``.
    """
    key = str(name_or_path)
    if key in PACKAGED_AIRFOILS:
        table = packaged_table(PACKAGED_AIRFOILS[key], key)
    else:
        p = Path(name_or_path).expanduser()
        table = load_c81(p) if p.suffix.lower() == ".c81" else load_csv(p)
    if check:
        check_airfoil(table)
    return table


def is_packaged_naca0012(table: AirfoilTable) -> bool:
    """True when the table's angles, Mach numbers, cl and cd are those of a packaged NACA 0012 file."""
    for filename in sorted(set(PACKAGED_AIRFOILS.values())):
        ref = _packaged(filename)
        if all(a.shape == b.shape and np.array_equal(a, b) for a, b in
               ((table.alpha, ref.alpha), (table.mach, ref.mach), (table.cl, ref.cl), (table.cd, ref.cd))):
            return True
    return False


# ----------------------------------------------------------------------------------------------------------
# the fit (module docstring)
# ----------------------------------------------------------------------------------------------------------


def _label(table: AirfoilTable) -> str:
    return table.path or f"airfoil table {table.name!r}"


def _refuse(table: AirfoilTable, m: int, j: int | None, reason: str, coef: int = 0):
    """AirfoilTableError at Mach row m and (if j is given) table angle j, line from the table when known."""
    where = f"Mach row {m + 1} (M = {table.mach[m]:g})"
    if j is not None:
        where += f", alpha = {math.degrees(table.alpha[j]):g} deg"
    line = table.line_of(coef, m, j) if j is not None else None
    return AirfoilTableError(_label(table), line, f"{where}: {reason}")


def _nearest(table: AirfoilTable, angle: float) -> int:
    return int(np.argmin(np.abs(table.alpha - angle)))


def _check_grid(table: AirfoilTable) -> None:
    a = table.alpha
    bad = np.flatnonzero(~(np.diff(a) > 0.0))
    if bad.size:
        j = int(bad[0]) + 1
        raise _refuse(table, 0, j, f"angles not strictly ascending (the previous is "
                      f"{math.degrees(a[j - 1]):g} deg)")
    if table.mach.size > 1 and not np.all(np.diff(table.mach) > 0.0):
        m = int(np.flatnonzero(~(np.diff(table.mach) > 0.0))[0]) + 1
        raise _refuse(table, m, None, "Mach numbers not strictly ascending")
    neg = np.argwhere(table.cd < 0.0)
    if neg.size:
        m, j = (int(v) for v in neg[0])
        raise _refuse(table, m, j, f"negative drag cd = {table.cd[m, j]:g} (drag cannot be negative)", coef=1)


def _linear_fit(table: AirfoilTable, m: int):
    """(C_La /rad, alpha0 rad, selection, RMS deviation) of the linear range of Mach row m (docstring item 1)."""
    a, cl = table.alpha, table.cl[m]
    near = (np.abs(a[:-1]) <= ZERO_SEARCH) & (np.abs(a[1:]) <= ZERO_SEARCH)
    up = np.flatnonzero(near & (cl[:-1] <= 0.0) & (cl[1:] > 0.0))
    if up.size == 0:
        raise _refuse(table, m, _nearest(table, 0.0), "no positive lift slope near the zero-lift angle: cl does "
                      f"not cross zero upward within +-{math.degrees(ZERO_SEARCH):g} deg")
    j = int(up[np.argmin(np.abs(a[up]))])
    a0 = a[j] - cl[j] * (a[j + 1] - a[j]) / (cl[j + 1] - cl[j])
    for _ in range(20):
        sel = np.abs(a - a0) <= LINEAR_HALF_WIDTH + 1e-12
        n = int(sel.sum())
        if n < MIN_LINEAR_POINTS:
            raise _refuse(table, m, _nearest(table, a0), f"too few points in the linear range: {n} table angles "
                          f"within +-{math.degrees(LINEAR_HALF_WIDTH):g} deg of the zero-lift angle "
                          f"{math.degrees(a0):.3g} deg (need {MIN_LINEAR_POINTS})")
        slope, icpt = np.polyfit(a[sel], cl[sel], 1)
        if not slope > 0.0:
            raise _refuse(table, m, _nearest(table, a0), f"no positive lift slope near the zero-lift angle "
                          f"(least-squares slope {slope * _DEG:.4g} /deg over +-"
                          f"{math.degrees(LINEAR_HALF_WIDTH):g} deg)")
        a0_new = -icpt / slope
        done = abs(a0_new - a0) < 1e-12
        a0 = a0_new
        if done:
            break
    dev = cl[sel] - slope * (a[sel] - a0)
    rms = float(np.sqrt(np.mean(dev * dev)))
    limit = LINEAR_RMS_LIMIT * slope * LINEAR_HALF_WIDTH
    if rms > limit:
        worst = int(np.flatnonzero(sel)[np.argmax(np.abs(dev))])
        raise _refuse(table, m, worst, f"the lift is not linear near the zero-lift angle: RMS deviation {rms:.3g} "
                      f"from the least-squares line over +-{math.degrees(LINEAR_HALF_WIDTH):g} deg (limit "
                      f"{limit:.3g}), largest here")
    return float(slope), float(a0), sel, rms


def _f_model(x, alpha1, S1, S2):
    with np.errstate(over="ignore"):
        return np.where(x <= alpha1, 1.0 - 0.3 * np.exp((x - alpha1) / S1), 0.04 + 0.66 * np.exp((alpha1 - x) / S2))


def _kirchhoff(f):
    """k = ((1 + sqrt f)/2)^2."""
    s = np.sqrt(f)
    return 0.25 * (1.0 + s) * (1.0 + s)


def _grid_fit(x, f, a1_grid, s1_grid, s2_grid):
    """Best (alpha1, S1, S2) on the grids: for each alpha1 the two branches are independent least squares."""
    X = x[None, None, :]
    A1 = a1_grid[:, None, None]
    below = X <= A1
    with np.errstate(over="ignore"):
        e1 = np.where(below, (1.0 - 0.3 * np.exp((X - A1) / s1_grid[None, :, None]) - f) ** 2, 0.0).sum(axis=2)
        e2 = np.where(below, 0.0, (0.04 + 0.66 * np.exp((A1 - X) / s2_grid[None, :, None]) - f) ** 2).sum(axis=2)
    i1 = np.argmin(e1, axis=1)
    i2 = np.argmin(e2, axis=1)
    rows = np.arange(a1_grid.size)
    i = int(np.argmin(e1[rows, i1] + e2[rows, i2]))
    return float(a1_grid[i]), float(s1_grid[i1[i]]), float(s2_grid[i2[i]])


def separation_points(x, c_n, c_na):
    """f = (2 sqrt k - 1)^2, k = c_n / (c_na x) clipped to [1/4, 1] (docstring item 2): the separation point of
    each normal force c_n (profile-drag part removed) at x = alpha - alpha0 (rad) with the lift slope c_na."""
    k = np.clip(np.asarray(c_n) / (c_na * np.asarray(x)), 0.25, 1.0)
    return (2.0 * np.sqrt(k) - 1.0) ** 2


def fit_separation(x, f, hi=SEPARATION_RANGE[1]):
    """(alpha1, S1, S2) (rad) of the exponential separation-point form that fits the points (x rad, f) by
    least squares (docstring item 2: nested grids, alpha1 in [2 deg, hi])."""
    x, f = np.asarray(x, float), np.asarray(f, float)
    h, q = 0.25 * _DEG, math.log(200.0) / 80  # alpha1 step (rad), log step of S1, S2 (0.1 .. 20 deg)
    s_grid = 0.1 * _DEG * np.exp(np.arange(81) * q)
    a1, s1, s2 = _grid_fit(x, f, np.arange(2.0 * _DEG, hi + 1e-9, h), s_grid, s_grid)
    zoom = np.arange(-20, 21)
    for _ in range(3):  # +-2 steps of the previous grid in 41 points
        h, q = 0.1 * h, 0.1 * q
        a1, s1, s2 = _grid_fit(x, f, np.clip(a1 + zoom * h, 2.0 * _DEG, hi), s1 * np.exp(zoom * q),
                               s2 * np.exp(zoom * q))
    return a1, s1, s2


def fit_moment(x, f_m, c_na, dcm):
    """((K0, K1, K2) or None, condition number): the moment constants of docstring item 4 fitted by linear least
    squares to dcm = cm - C_M0 at x = alpha - alpha0 (rad), separation points f_m and lift slope c_na (/rad);
    None when the column-normalised matrix is ill-conditioned (condition number > K_CONDITION_LIMIT)."""
    f_m = np.asarray(f_m, float)
    cnf = c_na * _kirchhoff(f_m) * np.asarray(x, float)
    A = np.column_stack([cnf, (1.0 - f_m) * cnf, np.sin(math.pi * f_m * f_m) * cnf])
    norms = np.linalg.norm(A, axis=0)
    cond = float(np.linalg.cond(A / norms)) if np.all(norms > 0.0) else math.inf
    if cond > K_CONDITION_LIMIT:
        return None, cond
    return tuple(float(v) for v in np.linalg.lstsq(A, np.asarray(dcm, float), rcond=None)[0]), cond


def _separation_fit(table: AirfoilTable, m: int, slope: float, a0: float, cd0: float):
    """(alpha1, S1, S2, selection, f_m, C_N RMS misfit) of Mach row m (docstring item 2)."""
    a, cl, cd = table.alpha, table.cl[m], table.cd[m]
    lo, hi = SEPARATION_RANGE
    sel = (a - a0 >= lo - 1e-12) & (a - a0 <= hi + 1e-12)
    n = int(sel.sum())
    if n < MIN_SEPARATION_POINTS:
        raise _refuse(table, m, _nearest(table, a0 + hi), f"too few points for the separation fit: {n} table "
                      f"angles between alpha0 + {math.degrees(lo):g} and alpha0 + {math.degrees(hi):g} deg "
                      f"(need {MIN_SEPARATION_POINTS})")
    x = a[sel] - a0
    target = cl[sel] * np.cos(a[sel]) + (cd[sel] - cd0) * np.sin(a[sel])
    f = separation_points(x, target, slope)
    a1, s1, s2 = fit_separation(x, f, hi)
    n_below = int(np.sum(x <= a1))
    if a1 >= hi - 0.5 * _DEG or n - n_below < 2:
        raise _refuse(table, m, _nearest(table, a0 + hi), f"no stall within alpha0 + {math.degrees(hi):g} deg: "
                      f"the separation point cannot be fitted (alpha1 = {math.degrees(a1):.3g} deg)")
    if n_below < 2:
        raise _refuse(table, m, _nearest(table, a0 + a1), f"too few points below the stall angle alpha1 = "
                      f"alpha0 + {math.degrees(a1):.3g} deg for the separation fit")
    fm = _f_model(x, a1, s1, s2)
    miss = slope * _kirchhoff(fm) * x - target
    rms = float(np.sqrt(np.mean(miss * miss)))
    if rms > CN_RMS_LIMIT:
        worst = int(np.flatnonzero(sel)[np.argmax(np.abs(miss))])
        raise _refuse(table, m, worst, f"the Kirchhoff separation fit misses the table's normal force by RMS "
                      f"{rms:.3g} (limit {CN_RMS_LIMIT:g}) between alpha0 + {math.degrees(lo):g} and alpha0 + "
                      f"{math.degrees(hi):g} deg, most here ({miss[np.argmax(np.abs(miss))]:+.3g})")
    return a1, s1, s2, sel, fm, rms


def _fit_row(table: AirfoilTable, m: int):
    """(bl row (N_COLS,), report dict) of Mach row m."""
    M = float(table.mach[m])
    slope, a0, lin_sel, lin_rms = _linear_fit(table, m)
    a = table.alpha
    cd0 = float(np.interp(a0, a, table.cd[m]))
    cm0 = float(np.interp(a0, a, table.cm[m]))
    a1, s1, s2, sel, fm, cn_rms = _separation_fit(table, m, slope, a0, cd0)
    K, cond = fit_moment(a[sel] - a0, fm, slope, table.cm[m, sel] - cm0)
    row = tabulated_row(M)
    k_fitted = K is not None
    if k_fitted:
        row[[COL_K0, COL_K1, COL_K2]] = K
    beta = math.sqrt(1.0 - min(M, _M_MAX) ** 2)
    row[COL_MACH] = M
    row[COL_CNA0] = slope * beta
    row[COL_ALPHA0] = a0
    row[COL_ALPHA1] = a1
    row[COL_S1] = s1
    row[COL_S2] = s2
    row[COL_CD0] = cd0
    row[COL_CM0] = cm0
    report = dict(mach=M, c_na0=slope * beta, lift_slope=slope, alpha0=a0, alpha1=a1, S1=s1, S2=s2,
                  K=tuple(float(v) for v in row[[COL_K0, COL_K1, COL_K2]]), K_fitted=k_fitted, K_condition=cond,
                  cd0=cd0, cm0=cm0, n_linear=int(lin_sel.sum()), linear_rms=lin_rms, n_separation=int(sel.sum()),
                  cn_rms=cn_rms)
    return row, report


def _fit_rows(table: AirfoilTable):
    _check_grid(table)
    return [_fit_row(table, m) for m in range(table.mach.size)]


def fit_bl_constants(table: AirfoilTable) -> np.ndarray:
    """Beddoes-Leishman constants (n_mach, N_COLS) fitted to the table (module docstring); raises
    ``AirfoilTableError`` for a table that cannot be fitted or is unphysical."""
    return np.ascontiguousarray(np.array([row for row, _ in _fit_rows(table)]))


def bl_fit_report(table: AirfoilTable) -> list[dict]:
    """Per Mach row: the fitted values (rad, /rad) and the residuals of ``fit_bl_constants``."""
    return [rep for _, rep in _fit_rows(table)]


def check_airfoil(table: AirfoilTable) -> None:
    """Refuse (``AirfoilTableError``) a table the section model cannot use (module docstring, refusal rules)."""
    _fit_rows(table)


# ----------------------------------------------------------------------------------------------------------
# the kernels' argument
# ----------------------------------------------------------------------------------------------------------


def airfoil_model(table, constants="auto") -> Airfoil:
    """The ``Airfoil`` of a table (an ``AirfoilTable``, or a packaged name or path for ``load_airfoil``).

    constants: "auto" (tabulated NACA 0012 set for the packaged NACA 0012 tables, fitted otherwise), "naca0012"
    (``make_bl_table()``), "fit" (``fit_bl_constants``) or an (n, N_COLS) array used as it is.
    """
    if not isinstance(table, AirfoilTable):
        table = load_airfoil(table, check=False)
    if isinstance(constants, str):
        if constants == "auto":
            constants = "naca0012" if is_packaged_naca0012(table) else "fit"
        if constants == "naca0012":
            bl = make_bl_table()
        elif constants == "fit":
            bl = fit_bl_constants(table)
        else:
            raise ValueError(f"constants must be 'auto', 'naca0012', 'fit' or an array, got {constants!r}")
    else:
        bl = np.ascontiguousarray(constants, dtype=np.float64)
        if bl.ndim != 2 or bl.shape[0] < 1 or bl.shape[1] != N_COLS or not np.all(np.isfinite(bl)):
            raise ValueError(f"constants: expected a finite (n, {N_COLS}) array, got shape {bl.shape}")
        if bl.shape[0] > 1 and not np.all(np.diff(bl[:, COL_MACH]) > 0.0):
            raise ValueError("constants: Mach column not strictly ascending")
    return Airfoil(bl, *table.arrays)


def lift_slope(airfoil_or_table) -> float:
    """Lift-curve slope at low Mach, /rad: C_Na0 of the lowest Mach row (of the Airfoil's constants, or fitted
    to the table's linear range as in ``fit_bl_constants``, incompressible equivalent)."""
    if isinstance(airfoil_or_table, Airfoil):
        return float(airfoil_or_table.bl[0, COL_CNA0])
    table = airfoil_or_table
    slope = _linear_fit(table, 0)[0]
    return slope * math.sqrt(1.0 - min(float(table.mach[0]), _M_MAX) ** 2)
