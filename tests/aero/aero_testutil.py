"""Helpers shared by the aero tests (imported by name; kept out of conftest to avoid module-name clashes)."""

import functools
import math
from pathlib import Path

import numpy as np

from tiltwing.aero import bl_table


def first_harmonic(t, y, omega):
    """Complex amplitude Y of y ~ Re... : y(t) = mean + Im(Y e^{i omega t}) fitted over whole cycles."""
    e = np.exp(-1j * omega * t)
    return 2j * np.mean((y - y.mean()) * e)


def kirchhoff_cn(alpha, M, c_na0=0.11 * 180 / math.pi):
    """Expected steady normal force of the Beddoes-Leishman branch (held alpha), from the table constants."""
    from tiltwing.aero.bl_constants import N_COLS, bl_at_mach
    from tiltwing.aero.section import kirchhoff_separation_point

    row = np.empty(N_COLS)
    bl_at_mach(M, bl_table, row)
    f = kirchhoff_separation_point(abs(alpha), row[1], row[2], row[3])
    cna = row[10] / math.sqrt(1 - M * M)
    return cna * ((1 + math.sqrt(f)) / 2) ** 2 * alpha, f, cna, row


TM84245 = Path(__file__).resolve().parents[2] / "docs" / "data" / "nasa_tm84245"
"""The NASA TM-84245 oscillating-airfoil frames (docs/validation.md)."""


@functools.lru_cache(maxsize=None)
def tm84245_index():
    """{frame: (Mach, reduced frequency k, mean angle deg, amplitude deg)} from the frames' INDEX.txt."""
    rows = {}
    for line in (TM84245 / "INDEX.txt").read_text().splitlines()[1:]:
        f, M, k, mean, amp = line.split(",")
        rows[int(f)] = (float(M), float(k), float(mean), float(amp))
    return rows
