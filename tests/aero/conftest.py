"""Fixtures of the aero tests."""

import pytest

from tiltwing.aero import DEFAULT_SECTION_OPTIONS, airfoil_model, naca0012


@pytest.fixture(scope="session")
def table():
    return naca0012()


@pytest.fixture(scope="session")
def kernel_args(table):
    """(Airfoil, SectionOptions) of section_loads: the packaged table with its tabulated constants, defaults
    (tc 0.75, fade 1 m/s, blend 22 / 32 deg)."""
    return airfoil_model(table), DEFAULT_SECTION_OPTIONS
