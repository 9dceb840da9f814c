"""Airfoil coefficient tables: container, readers (CSV, C81), writer (C81), full-circle look-up kernel.

What a table holds
------------------
Static section coefficients cl, cd, cm (cm about the quarter chord, nose-up positive) on a grid of angle of
attack alpha (rad, ascending, spanning -pi..pi) and Mach number (ascending, >= 1 entry), stored as arrays of
shape (n_mach, n_alpha).  Angles are degrees in the files, radians inside.

Look-up kernel (``table_lookup``)
---------------------------------
    alpha_w = alpha wrapped to [alpha_0, alpha_0 + 2 pi)           (alpha_0 = first grid angle, about -pi)
    c(alpha, M) = linear in alpha between the bracketing grid angles (periodic: the interval from the last
                  grid angle to alpha_0 + 2 pi uses the first column, and alpha = +pi reads the -pi column),
                  linear in Mach between bracketing rows, Mach clamped to [mach_0, mach_last].

Moment model for the packaged NACA 0012 table (``flat_plate_cm``) [ours]
-----------------------------------------------------------------------
Sheldahl & Klimas give no moment.  We use a flat-plate centre of pressure x_cp (fraction of chord from the
geometric leading edge) acting on the table's own normal-force coefficient C_N = cl cos a + cd sin a:

    x_cp(a) = 1/4 + 1/4 |sin a|          |a| <= 90 deg   (1/4 attached, 1/2 broadside)
    x_cp(a) = 3/4 - 1/4 |sin a|          |a| >  90 deg   (reverse flow: the 'quarter chord' of the reversed
                                                          airfoil is the 3/4-chord point)
    cm(a)   = -C_N(a) (x_cp(a) - 1/4) h(a)

with h = 0 for |a| <= 10 deg (thin-airfoil theory: cm about c/4 is zero for a symmetric section in attached
flow), h rising C1-smoothly (3t^2 - 2t^3) to 1 at |a| = 20 deg (past stall), h = 1 beyond (and in reverse flow).
Values: cm(20 deg) = -0.07, cm(30 deg) = -0.14, cm(90 deg) = -0.45, cm(+-170 deg) = -+0.39, cm(180) = 0;
compare the NACA 0012 180-degree measurements (Critzos, Heyson & Boswinkle 1955, NACA TN 3361: about -0.5 at
90 deg and +-0.4..0.5 near reverse flow), which this reproduces in size and sign.  The form follows the
flat-plate centre of pressure suggested in theory.md 3.5; the 10-20 deg fade is our choice.

File formats
------------
CSV: '#' comment lines; a header line naming the columns ``alpha_deg, cl, cd`` and optionally ``cm`` (any
order); one row per angle.  A missing cm column gives cm = 0 (``naca0012`` adds the model above).

C81 (classic fixed width): line 1 = title (A30) + 6 counts (6I2): NML, NAL (Mach and alpha counts of the CL
table), NMD, NAD (CD), NMM, NAM (CM).  Each of the three tables is: a Mach line (7 blank characters, then up to
9 Mach numbers in 7-character fields, continuing on further lines of 7 blanks + 9 fields), then for each alpha a
line with alpha (7 characters) and up to 9 coefficients (7 characters each), continued on lines of 7 blanks + 9
fields.  Fields may run together (e.g. '-0.1234-0.5678'); whitespace-separated files (wider fields, or a
header whose counts are separated by blanks, needed when a count exceeds 99) are accepted too.  If the three
tables have different grids, all are interpolated (linearly, as ``table_lookup`` would) onto the union of
their alpha and Mach grids.

Errors in a file raise ``TableError`` (a ValueError) naming the file, the line number and the column.

Units: alpha rad (degrees in files), Mach dimensionless, coefficients dimensionless.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

import numba
import numpy as np

__all__ = [
    "AirfoilTable",
    "TableError",
    "load_csv",
    "load_c81",
    "write_c81",
    "naca0012",
    "flat_plate_cm",
    "table_lookup",
    "packaged_table",
]

_TWO_PI = 2.0 * math.pi
_ALPHA_SPAN_TOL = 1e-6  # rad: how close the grid ends must come to -pi and +pi


class TableError(ValueError):
    """A malformed airfoil table; the message names the file, the line number and the column."""


@dataclass(frozen=True)
class AirfoilTable:
    """Static airfoil coefficients on an (alpha, Mach) grid.

    alpha: (n_alpha,) rad, strictly ascending, from -pi to +pi (within 1e-6 rad).
    mach:  (n_mach,) strictly ascending, n_mach >= 1.
    cl, cd, cm: (n_mach, n_alpha); cm about the quarter chord, nose-up positive.
    """

    name: str
    alpha: np.ndarray
    mach: np.ndarray
    cl: np.ndarray
    cd: np.ndarray
    cm: np.ndarray
    source: str = ""
    path: str = field(default="", compare=False)
    """the file the table was read from ("" for a table built in memory)"""
    lines: np.ndarray | None = field(default=None, repr=False, compare=False)
    """(3, n_mach, n_alpha) int: file line of each cl, cd, cm value (0 where unknown), or None"""
    arrays: tuple = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        alpha = np.ascontiguousarray(np.asarray(self.alpha, dtype=np.float64).reshape(-1))
        mach = np.ascontiguousarray(np.atleast_1d(np.asarray(self.mach, dtype=np.float64)).reshape(-1))
        na, nm = alpha.size, mach.size
        if na < 2:
            raise ValueError(f"AirfoilTable {self.name!r}: need at least 2 angles, got {na}")
        if nm < 1:
            raise ValueError(f"AirfoilTable {self.name!r}: need at least 1 Mach number")
        if not np.all(np.isfinite(alpha)) or not np.all(np.diff(alpha) > 0.0):
            raise ValueError(f"AirfoilTable {self.name!r}: alpha must be finite and strictly ascending")
        if alpha[0] > -math.pi + _ALPHA_SPAN_TOL or alpha[-1] < math.pi - _ALPHA_SPAN_TOL:
            raise ValueError(
                f"AirfoilTable {self.name!r}: alpha must span -180..180 deg, got "
                f"{math.degrees(alpha[0]):.6g}..{math.degrees(alpha[-1]):.6g} deg"
            )
        if alpha[-1] - alpha[0] > _TWO_PI + _ALPHA_SPAN_TOL:
            raise ValueError(f"AirfoilTable {self.name!r}: alpha spans more than 360 deg")
        if not np.all(np.isfinite(mach)) or (nm > 1 and not np.all(np.diff(mach) > 0.0)):
            raise ValueError(f"AirfoilTable {self.name!r}: mach must be finite and strictly ascending")
        coefs = []
        for nm_, arr in (("cl", self.cl), ("cd", self.cd), ("cm", self.cm)):
            a = np.asarray(arr, dtype=np.float64)
            if a.ndim == 1 and nm == 1:
                a = a.reshape(1, -1)
            if a.shape != (nm, na):
                raise ValueError(f"AirfoilTable {self.name!r}: {nm_} has shape {a.shape}, expected {(nm, na)}")
            if not np.all(np.isfinite(a)):
                raise ValueError(f"AirfoilTable {self.name!r}: {nm_} has non-finite values")
            coefs.append(np.ascontiguousarray(a))
        object.__setattr__(self, "alpha", alpha)
        object.__setattr__(self, "mach", mach)
        object.__setattr__(self, "cl", coefs[0])
        object.__setattr__(self, "cd", coefs[1])
        object.__setattr__(self, "cm", coefs[2])
        object.__setattr__(self, "arrays", (alpha, mach, coefs[0], coefs[1], coefs[2]))
        if self.lines is not None:
            lines = np.asarray(self.lines, dtype=np.int64)
            if lines.shape != (3, nm, na):
                raise ValueError(f"AirfoilTable {self.name!r}: lines has shape {lines.shape}, expected {(3, nm, na)}")
            object.__setattr__(self, "lines", lines)

    def line_of(self, coef: int, mach_row: int, alpha_index: int) -> int | None:
        """File line of a value (coef 0 = cl, 1 = cd, 2 = cm), or None when unknown."""
        if self.lines is None:
            return None
        n = int(self.lines[coef, mach_row, alpha_index])
        return n if n > 0 else None

    def lookup(self, alpha: float, mach: float = 0.0) -> tuple[float, float, float]:
        """(cl, cd, cm) at alpha (rad) and Mach, by ``table_lookup``."""
        return table_lookup(float(alpha), float(mach), *self.arrays)


# ----------------------------------------------------------------------------------------------------------
# look-up kernel
# ----------------------------------------------------------------------------------------------------------


@numba.njit(cache=True, _nrt=False)
def _bisect(grid, x):
    """Index lo with grid[lo] <= x < grid[lo + 1], for grid[0] <= x < grid[-1] (ascending grid)."""
    lo = 0
    hi = grid.shape[0] - 1
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        if grid[mid] <= x:
            lo = mid
        else:
            hi = mid
    return lo


@numba.njit(cache=True, _nrt=False)
def table_lookup(alpha, mach, tab_alpha, tab_mach, tab_cl, tab_cd, tab_cm):
    """(cl, cd, cm) at (alpha rad, Mach): periodic linear interpolation in alpha, linear in Mach (clamped)."""
    na = tab_alpha.shape[0]
    a0 = tab_alpha[0]
    # wrap to [a0, a0 + 2 pi)
    aw = alpha - a0
    if aw < 0.0 or aw >= _TWO_PI:
        aw = aw - _TWO_PI * math.floor(aw / _TWO_PI)
        if aw >= _TWO_PI:  # rounding of floor for aw just below a multiple of 2 pi
            aw = 0.0
    aw = aw + a0
    if aw >= tab_alpha[na - 1]:
        # periodic gap: last grid angle .. a0 + 2 pi (zero length for a table ending at +pi: handled)
        i0 = na - 1
        i1 = 0
        gap = a0 + _TWO_PI - tab_alpha[na - 1]
        if gap > 0.0:
            ta = (aw - tab_alpha[na - 1]) / gap
        else:
            ta = 0.0
    else:
        lo = _bisect(tab_alpha, aw)
        i0 = lo
        i1 = lo + 1
        ta = (aw - tab_alpha[lo]) / (tab_alpha[lo + 1] - tab_alpha[lo])
    nm = tab_mach.shape[0]
    if nm == 1 or mach <= tab_mach[0]:
        m0 = 0
        m1 = 0
        tm = 0.0
    elif mach >= tab_mach[nm - 1]:
        m0 = nm - 1
        m1 = nm - 1
        tm = 0.0
    else:
        lo = _bisect(tab_mach, mach)
        m0 = lo
        m1 = lo + 1
        tm = (mach - tab_mach[lo]) / (tab_mach[lo + 1] - tab_mach[lo])
    sa = 1.0 - ta
    sm = 1.0 - tm
    cl = sm * (sa * tab_cl[m0, i0] + ta * tab_cl[m0, i1]) + tm * (sa * tab_cl[m1, i0] + ta * tab_cl[m1, i1])
    cd = sm * (sa * tab_cd[m0, i0] + ta * tab_cd[m0, i1]) + tm * (sa * tab_cd[m1, i0] + ta * tab_cd[m1, i1])
    cm = sm * (sa * tab_cm[m0, i0] + ta * tab_cm[m0, i1]) + tm * (sa * tab_cm[m1, i0] + ta * tab_cm[m1, i1])
    return cl, cd, cm


# ----------------------------------------------------------------------------------------------------------
# moment model
# ----------------------------------------------------------------------------------------------------------


def flat_plate_cm(alpha, cl, cd, fade_start_deg: float = 10.0, fade_end_deg: float = 20.0):
    """Quarter-chord moment from a flat-plate centre of pressure (module docstring), numpy, alpha in rad."""
    a = np.asarray(alpha, dtype=np.float64)
    cl = np.asarray(cl, dtype=np.float64)
    cd = np.asarray(cd, dtype=np.float64)
    cn = cl * np.cos(a) + cd * np.sin(a)
    aa = np.abs(a)
    s = np.abs(np.sin(a))
    xcp = np.where(aa <= 0.5 * math.pi, 0.25 + 0.25 * s, 0.75 - 0.25 * s)
    t = np.clip((np.degrees(aa) - fade_start_deg) / (fade_end_deg - fade_start_deg), 0.0, 1.0)
    h = np.where(aa <= 0.5 * math.pi, t * t * (3.0 - 2.0 * t), 1.0)
    return -cn * (xcp - 0.25) * h


# ----------------------------------------------------------------------------------------------------------
# readers and writer
# ----------------------------------------------------------------------------------------------------------


def _parse_float(text: str, path, lineno: int, col: str) -> float:
    s = text.strip()
    if not s:
        raise TableError(f"{path}: line {lineno}: {col}: empty field")
    try:
        v = float(s.replace("D", "E").replace("d", "e"))
    except ValueError:
        raise TableError(f"{path}: line {lineno}: {col}: not a number: {s!r}") from None
    if not math.isfinite(v):
        raise TableError(f"{path}: line {lineno}: {col}: not finite: {s!r}")
    return v


def load_csv(path, mach: float = 0.0, name: str | None = None) -> AirfoilTable:
    """Read a CSV table (columns alpha_deg, cl, cd[, cm]; '#' comments) at one Mach number."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise TableError(f"{path}: cannot read: {e}") from None
    comments: list[str] = []
    header = None
    rows: list[tuple[int, list[str]]] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line:
            continue
        if line.startswith("#"):
            comments.append(line.lstrip("#").strip())
            continue
        if header is None:
            header = (lineno, [h.strip().lower() for h in line.split(",")])
            continue
        rows.append((lineno, line.split(",")))
    if header is None:
        raise TableError(f"{path}: line 1: column 1: no header line (expected alpha_deg,cl,cd[,cm])")
    hline, names = header
    for required in ("alpha_deg", "cl", "cd"):
        if required not in names:
            raise TableError(
                f"{path}: line {hline}: header: missing column {required!r} (got {','.join(names)})"
            )
    for j, nm_ in enumerate(names):
        if nm_ not in ("alpha_deg", "cl", "cd", "cm"):
            raise TableError(f"{path}: line {hline}: column {j + 1}: unknown column name {nm_!r}")
        if names.count(nm_) > 1:
            raise TableError(f"{path}: line {hline}: column {j + 1}: duplicate column name {nm_!r}")
    idx = {nm_: j for j, nm_ in enumerate(names)}
    if not rows:
        raise TableError(f"{path}: line {hline}: no data rows after the header")
    data = {k: [] for k in idx}
    prev = None
    row_lines = [lineno for lineno, _ in rows]
    for lineno, fields in rows:
        if len(fields) != len(names):
            raise TableError(
                f"{path}: line {lineno}: column {min(len(fields), len(names)) + 1}: expected {len(names)} "
                f"fields ({','.join(names)}), got {len(fields)}"
            )
        for k, j in idx.items():
            data[k].append(_parse_float(fields[j], path, lineno, f"column {j + 1} ({k!r})"))
        a = data["alpha_deg"][-1]
        if prev is not None and not a > prev:
            raise TableError(
                f"{path}: line {lineno}: column {idx['alpha_deg'] + 1} ('alpha_deg'): alpha {a:g} deg is not "
                f"greater than the previous {prev:g} deg (must be strictly ascending)"
            )
        prev = a
    alpha = np.radians(np.array(data["alpha_deg"]))
    first, last = rows[0][0], rows[-1][0]
    col_a = f"column {idx['alpha_deg'] + 1} ('alpha_deg')"
    if alpha[0] > -math.pi + _ALPHA_SPAN_TOL:
        raise TableError(f"{path}: line {first}: {col_a}: table must start at -180 deg, starts at "
                         f"{data['alpha_deg'][0]:g}")
    if alpha[-1] < math.pi - _ALPHA_SPAN_TOL:
        raise TableError(f"{path}: line {last}: {col_a}: table must end at +180 deg, ends at "
                         f"{data['alpha_deg'][-1]:g}")
    cm = np.array(data["cm"]) if "cm" in data else np.zeros_like(alpha)
    src = "; ".join(comments) if comments else str(path)
    lines = np.broadcast_to(np.array(row_lines), (3, 1, len(row_lines)))
    return AirfoilTable(
        name=name or path.stem, alpha=alpha, mach=np.array([float(mach)]),
        cl=np.array(data["cl"])[None, :], cd=np.array(data["cd"])[None, :], cm=cm[None, :], source=src,
        path=str(path), lines=lines,
    )


class _Lines:
    """Line cursor over a file that skips nothing and reports line numbers (1-based)."""

    def __init__(self, path, text):
        self.path = path
        self.lines = text.splitlines()
        self.i = 0

    def next(self, what: str) -> tuple[int, str]:
        while self.i < len(self.lines):
            line = self.lines[self.i]
            self.i += 1
            if line.strip():
                return self.i, line
        raise TableError(f"{self.path}: line {len(self.lines) + 1}: column 1: unexpected end of file, "
                         f"expected {what}")


def _c81_fields(line: str, offset: int, n: int, path, lineno: int, what: str) -> list[float]:
    """Parse n values from a C81 line: whitespace-separated if that gives exactly n numbers, else fixed width.

    The fixed-width fields are 7 characters each starting at character ``offset`` (0 for a row that starts
    with its alpha field, 7 for a Mach line or a continuation line, whose first 7 characters are blank).
    Columns in messages are field numbers (1 = characters 1-7) and character ranges.
    """
    toks = line.split()
    if len(toks) == n:
        try:
            vals = [float(t.replace("D", "E").replace("d", "e")) for t in toks]
            if all(math.isfinite(v) for v in vals):
                return vals
        except ValueError:
            pass
    if offset and line[:offset].strip():
        raise TableError(f"{path}: line {lineno}: column 1 (characters 1-{offset}, {what}): expected "
                         f"{offset} blanks, got {line[:offset]!r}")
    vals = []
    pos = offset
    for k in range(n):
        a, b = pos, pos + 7
        pos = b
        col = f"column {a // 7 + 1} (characters {a + 1}-{b}, {what})"
        vals.append(_parse_float(line[a:b], path, lineno, col))
    rest = line[pos:].strip()
    if rest:
        raise TableError(f"{path}: line {lineno}: column {pos // 7 + 1} (characters {pos + 1}-{len(line)}, "
                         f"{what}): unexpected extra text {rest!r}")
    return vals


def _read_c81_block(cur: _Lines, nmach: int, nalpha: int, label: str):
    path = cur.path
    # Mach line(s): 7 blanks + up to 9 values per line
    machs: list[float] = []
    while len(machs) < nmach:
        lineno, line = cur.next(f"{label} Mach numbers")
        k = min(9, nmach - len(machs))
        machs.extend(_c81_fields(line, 7, k, path, lineno, f"{label} Mach line"))
    for j in range(1, len(machs)):
        if not machs[j] > machs[j - 1]:
            raise TableError(f"{path}: line {lineno}: column {j + 1} ({label} Mach): Mach numbers must be "
                             f"strictly ascending")
    alphas: list[float] = []
    vals2d = np.empty((nalpha, nmach))
    lines2d = np.empty((nalpha, nmach), dtype=np.int64)
    for ia in range(nalpha):
        lineno, line = cur.next(f"{label} row {ia + 1} of {nalpha}")
        k = min(9, nmach)
        row = _c81_fields(line, 0, k + 1, path, lineno, f"{label} row of alpha {ia + 1}")
        a = row[0]
        got = row[1:]
        lines2d[ia, :k] = lineno
        while len(got) < nmach:
            lineno2, line2 = cur.next(f"{label} continuation of row {ia + 1}")
            k2 = min(9, nmach - len(got))
            lines2d[ia, len(got):len(got) + k2] = lineno2
            got.extend(_c81_fields(line2, 7, k2, path, lineno2, f"{label} continuation of row {ia + 1}"))
        if alphas and not a > alphas[-1]:
            raise TableError(f"{path}: line {lineno}: column 1 (characters 1-7, {label} alpha): alpha {a:g} deg "
                             f"is not greater than the previous {alphas[-1]:g} deg")
        alphas.append(a)
        vals2d[ia, :] = got
    alpha = np.radians(np.array(alphas))
    if alpha[0] > -math.pi + _ALPHA_SPAN_TOL or alpha[-1] < math.pi - _ALPHA_SPAN_TOL:
        raise TableError(f"{path}: line {lineno}: column 1 ({label} alpha): the {label} table must span "
                         f"-180..180 deg, spans {alphas[0]:g}..{alphas[-1]:g}")
    return np.array(machs), alpha, vals2d.T.copy(), lines2d.T.copy()  # (nmach, nalpha) each


def _resample(mach_src, alpha_src, vals, mach_dst, alpha_dst):
    """Linear in alpha (inside the grid, no wrap), then linear in Mach clamped at the ends."""
    va = np.array([np.interp(alpha_dst, alpha_src, row) for row in vals])  # (n_mach_src, n_alpha_dst)
    out = np.empty((mach_dst.size, alpha_dst.size))
    for j in range(alpha_dst.size):
        out[:, j] = np.interp(mach_dst, mach_src, va[:, j])
    return out


def load_c81(path, name: str | None = None) -> AirfoilTable:
    """Read a C81 airfoil table (module docstring); alpha in degrees in the file."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise TableError(f"{path}: cannot read: {e}") from None
    cur = _Lines(path, text)
    lineno, head = cur.next("the C81 header (title + 6 counts)")
    counts = None
    title = head[:30].strip()
    tail = head[30:].rstrip()
    if len(tail) <= 12:
        try:
            counts = [int(tail.ljust(12)[2 * k:2 * k + 2]) for k in range(6)]
        except ValueError:
            counts = None
    if counts is None:
        mt = re.match(r"^(.*?)\s*" + r"\s+".join([r"(\d+)"] * 6) + r"\s*$", head)
        if mt is None:
            raise TableError(f"{path}: line {lineno}: columns 31-42 (counts): expected 6 integers "
                             f"NML NAL NMD NAD NMM NAM after the 30-character title, got {head[30:]!r}")
        title = mt.group(1).strip()
        counts = [int(mt.group(k)) for k in range(2, 8)]
    for k, (c, nm_) in enumerate(zip(counts, ("NML", "NAL", "NMD", "NAD", "NMM", "NAM"))):
        if c < (1 if k % 2 == 0 else 2):
            raise TableError(f"{path}: line {lineno}: column {31 + 2 * k}-{32 + 2 * k} ({nm_}): count {c} too "
                             f"small")
    blocks = []
    for label, (nm_, na_) in zip(("CL", "CD", "CM"), (counts[0:2], counts[2:4], counts[4:6])):
        blocks.append(_read_c81_block(cur, nm_, na_, label))
    # anything left must be blank
    if cur.i < len(cur.lines) and any(ln.strip() for ln in cur.lines[cur.i:]):
        extra = next(k for k in range(cur.i, len(cur.lines)) if cur.lines[k].strip())
        raise TableError(f"{path}: line {extra + 1}: column 1: unexpected text after the CM table")
    same = all(np.array_equal(b[0], blocks[0][0]) and np.array_equal(b[1], blocks[0][1]) for b in blocks)
    if same:
        mach, alpha = blocks[0][0], blocks[0][1]
        cl, cd, cm = (b[2] for b in blocks)
        lines = np.stack([b[3] for b in blocks])
    else:  # interpolated values have no line of their own
        mach = np.unique(np.concatenate([b[0] for b in blocks]))
        alpha = np.unique(np.concatenate([b[1] for b in blocks]))
        cl, cd, cm = (_resample(b[0], b[1], b[2], mach, alpha) for b in blocks)
        lines = None
    return AirfoilTable(name=name or title or path.stem, alpha=alpha, mach=mach, cl=cl, cd=cd, cm=cm,
                        source=f"C81 file {path.name}: {title}", path=str(path), lines=lines)


def _f7(v: float) -> str:
    """A 7-character Fortran-F-like field with as many decimals as fit."""
    for dec in (4, 3, 2, 1, 0):
        s = f"{v:7.{dec}f}"
        if len(s) <= 7:
            if float(s) == 0.0:
                s = f"{0.0:7.{dec}f}"  # no '-0.0000'
            return s
    raise ValueError(f"value {v} does not fit a 7-character C81 field")


def write_c81(table: AirfoilTable, path) -> None:
    """Write ``table`` as a classic fixed-width C81 file (4 decimals where they fit in 7 characters).

    The header uses the 6I2 count fields when every count is <= 99; otherwise the counts are written
    blank-separated after the 30-character title (read back by ``load_c81``; classic readers limited to I2
    cannot hold such tables anyway).
    """
    path = Path(path)
    nm, na = table.mach.size, table.alpha.size
    title = (table.name or "airfoil")[:30].ljust(30)
    counts = [nm, na, nm, na, nm, na]
    if max(counts) <= 99:
        head = title + "".join(f"{c:2d}" for c in counts)
    else:
        head = title + " " + " ".join(str(c) for c in counts)
    out = [head]
    alpha_deg = np.degrees(table.alpha)
    for coef in (table.cl, table.cd, table.cm):
        for k0 in range(0, nm, 9):
            out.append(" " * 7 + "".join(_f7(m) for m in table.mach[k0:k0 + 9]))
        for j in range(na):
            vals = coef[:, j]
            out.append(_f7(round(alpha_deg[j], 2)) + "".join(_f7(v) for v in vals[:9]))
            for k0 in range(9, nm, 9):
                out.append(" " * 7 + "".join(_f7(v) for v in vals[k0:k0 + 9]))
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text("\n".join(out) + "\n")
    os.replace(tmp, path)


# ----------------------------------------------------------------------------------------------------------
# packaged NACA 0012
# ----------------------------------------------------------------------------------------------------------

def packaged_table(filename: str, name: str) -> AirfoilTable:
    """A packaged NACA 0012 file (Sheldahl & Klimas 1981, SAND80-2114) with the ``flat_plate_cm`` moment."""
    path = Path(__file__).resolve().parents[1] / "data" / "airfoils" / filename
    t = load_csv(path, mach=0.0, name=name)
    cm = flat_plate_cm(t.alpha, t.cl[0], t.cd[0])
    return AirfoilTable(
        name=t.name, alpha=t.alpha, mach=t.mach, cl=t.cl, cd=t.cd, cm=cm[None, :],
        source=t.source + "; cm: flat-plate centre of pressure model (tiltwing.aero.tables.flat_plate_cm)",
        path=t.path, lines=t.lines,
    )


def naca0012(reynolds: str = "5e6") -> AirfoilTable:
    """Packaged NACA 0012 table (Sheldahl & Klimas 1981, SAND80-2114), -180..180 deg, one Mach row (M = 0).

    reynolds: "5e6" (default) or "2e6" (the packaged names ``naca0012_re<reynolds>`` of
    ``tiltwing.aero.airfoil.PACKAGED_AIRFOILS``).  cm from ``flat_plate_cm`` (the source has no moment).
    """
    from .airfoil import PACKAGED_AIRFOILS  # the one registry of packaged tables (imports this module)

    key = str(reynolds).lower().replace("+", "")
    known = sorted(n[len("naca0012_re"):] for n in PACKAGED_AIRFOILS if n.startswith("naca0012_re"))
    if key not in known:
        raise ValueError(f"naca0012: reynolds must be one of {known}, got {reynolds!r}")
    return packaged_table(PACKAGED_AIRFOILS[f"naca0012_re{key}"], f"NACA 0012 Re={key}")
