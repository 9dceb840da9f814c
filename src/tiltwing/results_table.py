"""The results of a run in memory without xarray: the variables, dimensions and attributes of the results
Dataset (results.py), read the way the command's own readers read a Dataset.

``tiltwing fly`` prints its summary, judges the manoeuvre, writes the CSV and draws the figures from the
records it has just written; importing xarray (with pandas) for that costs more than the rest of the command
outside the flight. A ``Table`` answers what those readers ask of a Dataset -- ``ds.name`` and ``ds["name"]``
(a ``Column`` with ``.values``, ``.dims``, ``.attrs``), ``ds.attrs``, ``ds.sizes``, ``ds.dims``,
``ds.variables``, ``ds.data_vars``, ``name in ds`` -- and nothing else; ``results.build_dataset`` makes the
xarray Dataset from the same columns (the Python API returns that one). No units or equations here: the
columns carry the attributes results.py gives them.
"""

from __future__ import annotations

import numpy as np


class Column:
    """One variable: its dimension names, its values (numpy) and its attributes (units, long_name, ...)."""

    __slots__ = ("dims", "values", "attrs")

    def __init__(self, dims: tuple, values, attrs: dict):
        self.dims, self.values, self.attrs = tuple(dims), np.asarray(values), dict(attrs)

    @property
    def shape(self) -> tuple:
        return self.values.shape

    @property
    def dtype(self):
        return self.values.dtype

    def max(self):
        return self.values.max()

    def __len__(self) -> int:
        return len(self.values)

    def __getitem__(self, key):
        return self.values[key]

    def __array__(self, dtype=None, copy=None):
        return self.values if dtype is None else self.values.astype(dtype)


class Table:
    """Coordinates and data variables (name -> Column, in order) and the global attributes of a run's results."""

    def __init__(self, coords: dict, data_vars: dict, attrs: dict | None = None):
        self.coords, self.data_vars = dict(coords), dict(data_vars)
        self.attrs = dict(attrs or {})

    @property
    def variables(self) -> dict:
        return {**self.coords, **self.data_vars}

    @property
    def sizes(self) -> dict:
        """Each dimension's length, in the order the variables name them."""
        out = {}
        for v in self.variables.values():
            for d, n in zip(v.dims, v.shape):
                out.setdefault(d, n)
        return out

    dims = sizes

    def __getitem__(self, name: str) -> Column:
        return self.variables[name]

    def __getattr__(self, name: str) -> Column:
        d = self.__dict__
        if name.startswith("__") or "coords" not in d:
            raise AttributeError(name)
        try:
            return d["coords"][name] if name in d["coords"] else d["data_vars"][name]
        except KeyError:
            raise AttributeError(f"the results have no variable {name!r}") from None

    def __contains__(self, name) -> bool:
        return name in self.coords or name in self.data_vars

    def __iter__(self):
        return iter(self.data_vars)
