"""Beddoes-Leishman constants of the NACA 0012 as Mach tables, packed in one flat float64 array.

Source
------
docs/theory.md 3.3-3.4; Leishman & Nguyen 1990 (AIAA J. 28(5)) for the indicial constants; Leishman & Crouse 1989
(AIAA 89-0022) NACA 0012 separation and moment constants as transcribed in public Beddoes-Leishman codes
(e.g. L. Pancini's input_NACA0012, L. Pla Olea's BL state-space scripts):

    M        0.3     0.4     0.5     0.6     0.7
    alpha1   15.25   12.5    10.5    8.5     5.6     deg   (angle where f = 0.7)
    S1       3.0     3.25    3.5     4.0     4.5     deg
    S2       2.3     1.6     1.2     0.7     0.5     deg
    K0       0.0025  0.006   0.02    0.038   0.03          (aerodynamic centre ahead of c/4, fraction of c)
    K1      -0.135  -0.135  -0.125  -0.12   -0.09
    K2       0.04    0.05    0.04    0.04    0.15
    eta      0.965   0.96    0.96    0.96    0.96          (0.3/0.4 from theory.md; held at 0.96 above)
    C_D0     0.0064 at every Mach [ours: the packaged Sheldahl-Klimas cd(0) at Re = 5e6, inside theory.md's
             0.005-0.012 band; it makes the steady drag at alpha = 0 equal the static table's]
    C_M0    -0.0037 at every Mach

Separated flow and vortex (Leishman & Beddoes 1989, J. AHS 34(3); Leishman & Crouse 1989, as transcribed in the
same public codes), time constants in semichords s = 2 V t / c:

    M        0.3     0.4     0.5     0.6     0.7
    T_p      1.7     1.8     2.0     2.5     3.0     leading-edge pressure lag
    T_f      3.0     2.5     2.2     2.0     2.0     separation-point (boundary-layer) lag
    C_N1     1.45    1.2     1.05    0.92    0.68    critical lagged normal force: leading-edge separation onset
    T_v      6.0     6.0     6.0     6.0     6.0     vortex-lift decay
    T_vl     7.0     9.0     9.0     9.0     9.0     vortex passage over the chord
    D_f      8.0     7.75    6.2     6.0     5.9     chord-force loss once the leading edge separates
    dalpha1  2.1     2.0     1.45    1.0     0.8     deg: alpha1 lowered by this while the flow reattaches

A low-Mach row at M = 0 [ours] (docs/aerodynamics.md 4.2): everything as at M = 0.3 except the indicial
constants, R.T. Jones' Wagner fit, and the impulsive-load factor K_I = pi/(8 * 0.75) = pi/6; between 0 and 0.3
the kernel interpolates linearly.  At M = 0.3 and above K_I = 1 (piston theory, Leishman & Nguyen 1990).  Why:
as M -> 0 the compressible indicial response tends to the incompressible one -- Wagner's function (phi(0) = 1/2)
and Theodorsen's apparent mass.  The impulsive lift K_I (4/M) x3' has the quasi-steady value
K_I (4/M) T_a alpha_dot = 4 K_I k_tc K_a (c/V) alpha_dot; with K_I k_tc = pi/8 and K_a -> 1 it is Theodorsen's
(pi/2)(c/V) alpha_dot (likewise the pitch-rate term, (pi/8) c^2 q_dot / V^2).  With K_I = 1 it is 1.91 times
that.  K_I scales the impulsive loads, not their time constant: as M -> 0 the impulse is what matters (the
piston value 4/M of the first instant lasts ~ c/a), and the states keep their stiffness (the RK4 step limit of
config/loading.py is unchanged).
Below M = 0 nothing; above M = 0.7 the values are held (the kernel clamps the Mach number to the table's ends).

Indicial constants (Leishman & Nguyen 1990; theory.md 3.3) in the rows M >= 0.3:
    A1 = 0.3, b1 = 0.14, A2 = 0.7, b2 = 0.53 (Beddoes' compressible fit, phi(0) = 1 - A1 - A2 = 0);
in the M = 0 row R.T. Jones' (1938) Wagner fit A1 = 0.165, b1 = 0.0455, A2 = 0.335, b2 = 0.3 (phi(0) = 1/2).
Option ``indicial="jones"``: the Jones fit in every row.  Its circulatory frequency response is within 2.1 % and
1.3 deg of Theodorsen's C(k) for 0.01 <= k <= 2; the Beddoes fit is not (see docs/aerodynamics.md).

Lift slope: C_Na(M) = C_Na0 / beta_M, beta_M = sqrt(1 - M^2).  C_Na0 = 6.3025 /rad = 0.110 /deg, the slope of the
packaged Sheldahl-Klimas Re = 5e6 table, which is exactly linear (cl = 0.110 alpha_deg) for |alpha| <= 10 deg
(thin-airfoil theory's 2 pi = 6.283 is 0.3 % lower).  Zero-lift angle alpha0 = 0 (symmetric section).
``tiltwing.aero.airfoil.fit_bl_constants`` builds the same table from another airfoil's static coefficients.

Time-constant factor (argument ``tc_factor`` of the section kernel, not in this table): multiplies K_a T_I and
K_q T_I.  Default 0.75 as in OpenFAST UnsteadyAero (and in Leishman's later papers); 1.0 is the original
Leishman-Nguyen 1990 value.  It changes only the decay rate of the impulsive (non-circulatory) loads, not their
initial value 4 dalpha / M.

Layout of ``bl_table`` (rows = Mach points, ascending; columns by the COL_* indices below):
    0 M, 1 alpha1 (rad, measured from alpha0), 2 S1 (rad), 3 S2 (rad), 4 K0, 5 K1, 6 K2, 7 eta, 8 C_D0, 9 C_M0,
    10 C_Na0 (/rad), 11 A1, 12 b1, 13 A2, 14 b2, 15 alpha0 (rad, zero-lift angle), 16 T_p, 17 T_f,
    18 C_N1, 19 T_v, 20 T_vl (semichords), 21 D_f, 22 K_I (factor on the impulsive loads), 23 dalpha1 (rad)
Units: SI (angles in rad).
"""

from __future__ import annotations

import math

import numba
import numpy as np

__all__ = [
    "MACH_POINTS", "DEFAULT_TIME_CONSTANT_FACTOR", "C_NA0_NACA0012", "N_COLS",
    "COL_MACH", "COL_ALPHA1", "COL_S1", "COL_S2", "COL_K0", "COL_K1", "COL_K2", "COL_ETA", "COL_CD0", "COL_CM0",
    "COL_CNA0", "COL_A1", "COL_B1", "COL_A2", "COL_B2", "COL_ALPHA0", "COL_TP", "COL_TF", "COL_CN1", "COL_TV",
    "COL_TVL", "COL_DF", "COL_KI", "COL_DALPHA1",
    "make_bl_table", "bl_table", "bl_at_mach", "bl_bracket", "tabulated_row",
]

COL_MACH, COL_ALPHA1, COL_S1, COL_S2, COL_K0, COL_K1, COL_K2, COL_ETA, COL_CD0, COL_CM0 = range(10)
COL_CNA0, COL_A1, COL_B1, COL_A2, COL_B2, COL_ALPHA0 = range(10, 16)
COL_TP, COL_TF, COL_CN1, COL_TV, COL_TVL, COL_DF, COL_KI, COL_DALPHA1 = range(16, 24)
N_COLS = 24

# rows: the low-Mach row (M = 0, docstring) repeats the M = 0.3 values except the indicial set and K_I
MACH_POINTS = (0.0, 0.3, 0.4, 0.5, 0.6, 0.7)
_ALPHA1_DEG = (15.25, 15.25, 12.5, 10.5, 8.5, 5.6)
_S1_DEG = (3.0, 3.0, 3.25, 3.5, 4.0, 4.5)
_S2_DEG = (2.3, 2.3, 1.6, 1.2, 0.7, 0.5)
_K0 = (0.0025, 0.0025, 0.006, 0.02, 0.038, 0.03)
_K1 = (-0.135, -0.135, -0.135, -0.125, -0.12, -0.09)
_K2 = (0.04, 0.04, 0.05, 0.04, 0.04, 0.15)
_ETA = (0.965, 0.965, 0.96, 0.96, 0.96, 0.96)
_TP = (1.7, 1.7, 1.8, 2.0, 2.5, 3.0)
_TF = (3.0, 3.0, 2.5, 2.2, 2.0, 2.0)
_CN1 = (1.45, 1.45, 1.2, 1.05, 0.92, 0.68)
_TV = (6.0, 6.0, 6.0, 6.0, 6.0, 6.0)
_TVL = (7.0, 7.0, 9.0, 9.0, 9.0, 9.0)
_DF = (8.0, 8.0, 7.75, 6.2, 6.0, 5.9)
_DALPHA1_DEG = (2.1, 2.1, 2.0, 1.45, 1.0, 0.8)
LOW_MACH_IMPULSIVE_FACTOR = math.pi / 6.0
"""K_I of the M = 0 row: k_tc K_I = pi/8 with the default k_tc = 0.75 (Theodorsen's apparent mass; docstring)."""

DEFAULT_TIME_CONSTANT_FACTOR = 0.75
"""Factor on K_a T_I and K_q T_I (OpenFAST UnsteadyAero uses 0.75; Leishman & Nguyen 1990: 1.0)."""

C_NA0_NACA0012 = 0.11 * 180.0 / math.pi
"""6.3025 /rad: incompressible lift slope of the packaged Sheldahl-Klimas NACA 0012 table."""

CD0_NACA0012 = 0.0064
CM0_NACA0012 = -0.0037

INDICIAL = {
    "beddoes": (0.3, 0.14, 0.7, 0.53),   # Leishman & Nguyen 1990 (theory.md 3.3), phi(0) = 0
    "jones": (0.165, 0.0455, 0.335, 0.3),  # R.T. Jones (1938) Wagner fit, phi(0) = 1/2
}


def _indicial_rows(indicial, n):
    """(n, 4) indicial constants per row: "beddoes" (Jones in the M = 0 row, docstring), "jones", or a tuple."""
    if isinstance(indicial, str):
        if indicial not in INDICIAL:
            raise ValueError(f"indicial must be one of {sorted(INDICIAL)} or a tuple, got {indicial!r}")
        rows = np.array([INDICIAL[indicial]] * n)
        if indicial == "beddoes":
            rows[0] = INDICIAL["jones"]
    else:
        rows = np.array([[float(v) for v in indicial]] * n)
    A1, b1, A2, b2 = rows[-1]
    if not (b1 > 0 and b2 > 0 and A1 >= 0 and A2 >= 0 and A1 + A2 <= 1.0 + 1e-12):
        raise ValueError("indicial constants need b1, b2 > 0, A1, A2 >= 0, A1 + A2 <= 1")
    return rows


def make_bl_table(c_na0: float = C_NA0_NACA0012, cd0: float = CD0_NACA0012, cm0: float = CM0_NACA0012,
                  indicial: str | tuple = "beddoes") -> np.ndarray:
    """Build the (6, N_COLS) float64 NACA 0012 Beddoes-Leishman table (module docstring) -- build time, numpy.

    indicial: "beddoes" (default: A1=0.3 b1=0.14 A2=0.7 b2=0.53 at M >= 0.3, Jones' Wagner fit in the M = 0
    row), "jones" (every row), or a tuple (A1, b1, A2, b2) for every row.
    """
    ind = _indicial_rows(indicial, len(MACH_POINTS))
    if not c_na0 > 0:
        raise ValueError("c_na0 must be positive")
    n = len(MACH_POINTS)
    t = np.empty((n, N_COLS))
    for i in range(n):
        t[i, COL_MACH] = MACH_POINTS[i]
        t[i, COL_ALPHA1] = math.radians(_ALPHA1_DEG[i])
        t[i, COL_S1] = math.radians(_S1_DEG[i])
        t[i, COL_S2] = math.radians(_S2_DEG[i])
        t[i, COL_K0] = _K0[i]
        t[i, COL_K1] = _K1[i]
        t[i, COL_K2] = _K2[i]
        t[i, COL_ETA] = _ETA[i]
        t[i, COL_CD0] = cd0
        t[i, COL_CM0] = cm0
        t[i, COL_CNA0] = c_na0
        t[i, COL_A1:COL_B2 + 1] = ind[i]
        t[i, COL_ALPHA0] = 0.0
        t[i, COL_TP] = _TP[i]
        t[i, COL_TF] = _TF[i]
        t[i, COL_CN1] = _CN1[i]
        t[i, COL_TV] = _TV[i]
        t[i, COL_TVL] = _TVL[i]
        t[i, COL_DF] = _DF[i]
        t[i, COL_KI] = LOW_MACH_IMPULSIVE_FACTOR if MACH_POINTS[i] < 0.3 else 1.0
        t[i, COL_DALPHA1] = math.radians(_DALPHA1_DEG[i])
    return np.ascontiguousarray(t)


bl_table = make_bl_table()
"""The default table: NACA 0012, Beddoes indicial constants (Jones at M = 0), C_Na0 = 6.3025 /rad, C_D0 = 0.0064."""


def tabulated_row(M: float) -> np.ndarray:
    """The default table's row at Mach M (N_COLS,), linear in Mach and held beyond 0 / 0.7 as the kernel reads
    it (numpy, build time)."""
    row = np.array([np.interp(M, bl_table[:, COL_MACH], bl_table[:, c]) for c in range(N_COLS)])
    row[COL_MACH] = M
    return row


@numba.njit(cache=True, _nrt=False)
def bl_bracket(M, bl_table):
    """(i, t): row index and weight for linear interpolation in Mach, clamped at the table ends."""
    n = bl_table.shape[0]
    if n == 1 or M <= bl_table[0, 0]:
        return 0, 0.0
    if M >= bl_table[n - 1, 0]:
        return n - 2, 1.0
    i = 0
    while i < n - 2 and bl_table[i + 1, 0] <= M:
        i += 1
    return i, (M - bl_table[i, 0]) / (bl_table[i + 1, 0] - bl_table[i, 0])


@numba.njit(cache=True)
def bl_at_mach(M, bl_table, out):
    """Write the Beddoes-Leishman constants at Mach M (linear in Mach, clamped) into out (N_COLS,)."""
    i, t = bl_bracket(M, bl_table)
    n = bl_table.shape[0]
    j = i + 1 if n > 1 else i
    for c in range(bl_table.shape[1]):
        out[c] = (1.0 - t) * bl_table[i, c] + t * bl_table[j, c]
    out[0] = M
