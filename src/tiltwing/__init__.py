"""tiltwing: tilt-wing rotorcraft dynamics in joint coordinates (after AIAA 92-0487).

Importing the package compiles nothing; Numba kernels compile (or load from the on-disk cache) on first call.
"""

__version__ = "0.1.0"
