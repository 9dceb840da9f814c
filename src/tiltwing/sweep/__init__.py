"""Flight sweeps on Dask distributed: grids, explicit lists and seeded random samples of flights.

::

    import tiltwing
    ds = tiltwing.sweep("study.toml", out="study")          # LocalCluster, one worker process per core
    ds = tiltwing.sweep(spec, client=distributed.Client("tcp://host:8786"))

``tiltwing.sweep`` is this module, and calling it calls :func:`sweep`. The sweep file format is in spec.py
and docs/sweep.md; metrics.py holds the registry of metrics; engine.py runs the cases. Importing this module
imports neither Dask nor the compiled kernels.
"""

from __future__ import annotations

import sys
import types
from pathlib import Path

from .metrics import DEFAULT_METRICS, METRICS, Metric
from .spec import Case, SweepSpec, load_sweep, loads_sweep, spec_from_dict

__all__ = ["sweep", "load_sweep", "loads_sweep", "spec_from_dict", "SweepSpec", "Case", "METRICS",
           "DEFAULT_METRICS", "Metric"]


def sweep(spec, client=None, workers: int | None = None, out=None, progress=None, scheduler: str | None = None,
          note=None):
    """Fly every case of a sweep on Dask and return an xarray Dataset with a ``case`` dimension.

    spec: a path to a sweep TOML file, a dict shaped like it, or a SweepSpec (validated before anything runs;
    a bad file raises ``tiltwing.config.ConfigError`` naming the field and the reason).
    client: a ``distributed.Client`` to use (left open); otherwise ``scheduler`` (an address,
    ``tcp://host:8786``) or a ``LocalCluster`` of ``workers`` processes (default: one per core), one thread
    each, closed at the end.
    out: folder for ``sweep.nc``, the per-case results ``cases/`` (a rerun into the same folder flies only the
    missing cases) and, with ``keep_histories``, ``histories.zarr``.
    progress: ``progress(done, total, n_not_ok)`` after each case. note: called with one-line messages.

    The Dataset: coordinates ``case`` and each swept field (dotted name, with its unit); one variable per
    metric (with ``units``), ``status`` ("ok", "failed", "refused", "timeout"), ``message``, ``wall_time_s``,
    ``worker``.
    """
    from .engine import run_sweep

    if isinstance(spec, (str, Path)):
        spec = load_sweep(spec)
    elif isinstance(spec, dict):
        spec = spec_from_dict(spec)
    return run_sweep(spec, client=client, workers=workers, out=out, progress=progress, scheduler=scheduler,
                     note=note)


class _CallableModule(types.ModuleType):
    def __call__(self, *args, **kwargs):
        return sweep(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule
