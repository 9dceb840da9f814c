"""tests/model: the assembled tilt-wing model (docs/model.md). Helpers in model_runs.py, oracle in steady_rotor.py."""

import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))


@pytest.fixture(scope="session")
def aircraft():
    from tiltwing.config import load_aircraft

    return load_aircraft()
