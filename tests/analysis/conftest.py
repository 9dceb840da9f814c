"""tests/analysis: trim, modes, ground resonance, corridor (issue 11; docs/stability.md)."""

import pytest


@pytest.fixture(scope="session")
def aircraft():
    from tiltwing.config import load_aircraft

    return load_aircraft()


@pytest.fixture(scope="session")
def hover(aircraft):
    """The trimmed hover of the reference aircraft at the nominal rotor speed."""
    from tiltwing.trim import trim

    return trim(aircraft)
