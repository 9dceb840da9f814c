"""Fixtures of the output tests: the session's layout, a synthetic run (_synthetic.py) and the packaged flight
written by ``tiltwing fly``."""

import pytest

from _synthetic import synthetic
from tiltwing.config import load_aircraft, load_scenario
from tiltwing.model import build_model


@pytest.fixture(scope="session")
def layout():
    return build_model(load_aircraft(), load_scenario())[1]


@pytest.fixture(scope="session")
def synthetic_ds(layout):
    return synthetic(layout)


@pytest.fixture(scope="session")
def packaged_flight(tmp_path_factory):
    """The folder where ``tiltwing fly`` wrote the packaged flight (results.nc; no figures)."""
    from tiltwing.cli import main

    out = tmp_path_factory.mktemp("packaged_flight")
    assert main(["fly", "--out", str(out), "--quiet", "--no-plots"]) == 0
    return out
