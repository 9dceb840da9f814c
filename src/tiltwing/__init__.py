"""tiltwing: tilt-wing rotorcraft dynamics in joint coordinates (after AIAA 92-0487).

Python API::

    import tiltwing
    aircraft = tiltwing.load_aircraft()            # or load_aircraft("my_aircraft.toml")
    scenario = tiltwing.load_scenario()            # the paper's Table 1
    ds = tiltwing.simulate(aircraft, scenario)     # xarray Dataset, units on every variable

Importing the package compiles nothing; the Numba kernels compile (or load from the on-disk cache) on
first use.
"""

from ._cache import configure as _configure_cache

_configure_cache()  # before anything imports numba: a cache keyed by the sources (see _cache.py)
del _configure_cache

__version__ = "0.1.0"

__all__ = ["simulate", "load_aircraft", "load_scenario", "aircraft_from_dict", "scenario_from_dict",
           "write_figures", "__version__"]


def __getattr__(name):  # lazy: keep `import tiltwing` light
    if name == "simulate":
        from .simulate import simulate

        return simulate
    if name in ("load_aircraft", "load_scenario", "aircraft_from_dict", "scenario_from_dict"):
        from . import config

        return getattr(config, name)
    if name == "write_figures":
        from .plots import write_figures

        return write_figures
    raise AttributeError(f"module 'tiltwing' has no attribute {name!r}")
