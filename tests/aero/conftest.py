"""Fixtures of the aero tests."""

import pytest

from tiltwing.aero import bl_table, naca0012
from tiltwing.aero.section import DEFAULT_BLEND_HI, DEFAULT_BLEND_LO


@pytest.fixture(scope="session")
def table():
    return naca0012()


@pytest.fixture(scope="session")
def kernel_args(table):
    """Trailing arrays and settings of section_loads: (bl_table, 5 table arrays) and (tc, fade, lo, hi)."""
    return (bl_table, *table.arrays), (0.75, 1.0, DEFAULT_BLEND_LO, DEFAULT_BLEND_HI)
