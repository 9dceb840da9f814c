"""tiltwing: tilt-wing rotorcraft dynamics in joint coordinates (after AIAA 92-0487).

Python API::

    import tiltwing
    aircraft = tiltwing.load_aircraft()            # or load_aircraft("my_aircraft.toml")
    scenario = tiltwing.load_scenario()            # the paper's Table 1
    ds = tiltwing.simulate(aircraft, scenario)     # xarray Dataset, units on every variable
    ds = tiltwing.simulate("my_aircraft.toml", {"solver": {"end_time_s": 3.0}})  # paths and dicts too

A run that fails raises tiltwing.FlightFailed (tiltwing.ManoeuvreMissed when it completed but missed its
targets, tiltwing.FlightInterrupted on Ctrl-C), each carrying the partial Dataset as ``.dataset``;
``simulate(..., check=False)`` returns the Dataset instead, its ``status`` and ``manoeuvre`` attributes saying
how the run went (docs/reliability.md).

Importing the package compiles nothing (it imports Numba); the kernels compile (or load from the on-disk cache) on
first use.
"""

from ._cache import configure as _configure_cache

_configure_cache()  # before anything imports numba: a cache keyed by the sources (see _cache.py)
del _configure_cache

__version__ = "0.1.0"

__all__ = ["simulate", "load_aircraft", "load_scenario", "aircraft_from_dict", "scenario_from_dict",
           "FlightFailed", "ManoeuvreMissed", "FlightInterrupted", "ConfigError", "write_figures", "sweep",
           "__version__"]

from .api import FlightFailed, FlightInterrupted, ManoeuvreMissed  # noqa: E402
from .config import ConfigError, aircraft_from_dict, load_aircraft, load_scenario, scenario_from_dict  # noqa: E402

# the package API's flight: tiltwing.api (the run loop is tiltwing.timeloop.run)
from .api import simulate  # noqa: E402


def __getattr__(name):  # lazy: matplotlib only when figures are asked for
    if name == "write_figures":
        from .plots import write_figures

        return write_figures
    if name == "sweep":  # flight sweeps on Dask (imports Dask only when a sweep runs)
        import importlib

        return importlib.import_module(".sweep", __name__)
    raise AttributeError(f"module 'tiltwing' has no attribute {name!r}")
