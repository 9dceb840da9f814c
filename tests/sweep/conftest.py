"""Fixtures of the sweep tests: the serial reference of the small sweep."""

from __future__ import annotations

import pytest

from _sweep_helpers import small_spec


@pytest.fixture(scope="session")
def serial_reference():
    """simulate() of each case of SMALL in this process, in series: (spec, [dataset], [metrics])."""
    from tiltwing import simulate
    from tiltwing.sweep.metrics import compute

    spec = small_spec()
    runs = [simulate(c.aircraft, c.scenario) for c in spec.cases]
    return spec, runs, [compute(spec.metrics, ds, c.scenario) for ds, c in zip(runs, spec.cases)]


