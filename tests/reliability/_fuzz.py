"""Perturbed configurations for the property tests (test_property_configs.py): helpers and strategies."""

from __future__ import annotations

import copy
import json
import math

import numpy as np
from hypothesis import strategies as st

from tiltwing.config import (
    ConfigError,
    aircraft_from_dict,
    check_compatible,
    load_aircraft,
    load_scenario,
    scenario_from_dict,
)

SHORT_RUN_S = 0.05  # simulated time of the short run of an accepted configuration
MAX_STEPS = 200  # at most this many integrator steps in that run


def _plain(model) -> dict:
    return json.loads(json.dumps(model.model_dump(mode="json", exclude_none=True)))


AIRCRAFT0 = _plain(load_aircraft())
SCENARIO0 = _plain(load_scenario())
SCENARIO0["solver"]["end_time_s"] = SHORT_RUN_S


def leaf_paths(d, prefix=()):
    """Every path to a value (keys of tables, indices of arrays), sections included."""
    out = []
    if isinstance(d, dict):
        for k, v in d.items():
            out.append(prefix + (k,))
            out += leaf_paths(v, prefix + (k,))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            out.append(prefix + (i,))
            out += leaf_paths(v, prefix + (i,))
    return out


def table_paths(d, prefix=()):
    out = [prefix] if isinstance(d, dict) else []
    if isinstance(d, dict):
        for k, v in d.items():
            out += table_paths(v, prefix + (k,))
    return out


def get(d, path):
    for p in path:
        d = d[p]
    return d


scalars = st.one_of(
    st.none(), st.booleans(), st.integers(min_value=-(10**30), max_value=10**30),
    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=8),
    st.sampled_from([0, 1, -1, 0.0, -0.0, 1e-300, 1e300, 2**63, float("nan"), float("inf"), "", "naca0012"]),
)
values = st.one_of(scalars, st.lists(scalars, max_size=5),
                   st.lists(st.lists(st.floats(allow_nan=False, width=32), min_size=2, max_size=3), max_size=4),
                   st.dictionaries(st.text(max_size=6), scalars, max_size=3))
FACTORS = [-1.0, 0.0, 1e-6, 0.01, 0.5, 0.8, 0.9, 0.95, 1.05, 1.1, 1.25, 2.0, 10.0, 1e3, 1e6]


@st.composite
def mutation(draw, base):
    """One change to a copy of ``base``: (kind, path, value)."""
    kind = draw(st.sampled_from(["scale"] * 6 + ["set"] * 2 + ["unknown", "drop"]))
    paths = leaf_paths(base)
    if kind == "unknown":
        t = draw(st.sampled_from(table_paths(base)))
        key = draw(st.one_of(st.text(min_size=1, max_size=10), st.sampled_from(
            [k + "x" for k in get(base, t)] or ["x"])))
        return kind, t + (key,), draw(values)
    path = draw(st.sampled_from(paths))
    if kind == "drop":
        return kind, path, None
    if kind == "scale":
        v = get(base, path)
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            return "set", path, draw(values)
        f = draw(st.sampled_from(FACTORS))
        return kind, path, (int(v * f) if isinstance(v, int) and draw(st.booleans()) else float(v) * f)
    return kind, path, draw(values)


def apply(base, muts):
    d = copy.deepcopy(base)
    for kind, path, value in muts:
        try:
            parent = get(d, path[:-1])
        except (KeyError, IndexError, TypeError):
            continue  # an earlier change removed or replaced the parent
        key = path[-1]
        if kind == "drop":
            if isinstance(parent, dict):
                parent.pop(key, None)
            elif isinstance(parent, list) and isinstance(key, int) and key < len(parent):
                parent.pop(key)
        elif isinstance(parent, dict) and not isinstance(key, int):
            parent[key] = value
        elif isinstance(parent, list) and isinstance(key, int) and key < len(parent):
            parent[key] = value
    return d


configs = st.one_of(
    # one change to one file (mostly accepted values: the model gets built and flown)
    st.tuples(st.lists(mutation(AIRCRAFT0), min_size=1, max_size=1), st.just([])),
    st.tuples(st.just([]), st.lists(mutation(SCENARIO0), min_size=1, max_size=1)),
    # a few changes to both
    st.tuples(st.lists(mutation(AIRCRAFT0), max_size=3), st.lists(mutation(SCENARIO0), max_size=3)),
)


def accept_or_refuse(a: dict, s: dict):
    """Validate as the CLI does; None when refused with ConfigError, else (aircraft, scenario). Any other
    exception escapes."""
    from tiltwing.health import preflight

    try:
        ac = aircraft_from_dict(a, source="<aircraft>")
        sc = scenario_from_dict(s, source="<scenario>")
        check_compatible(ac, sc)
        preflight(ac, sc)  # the run-size check the CLI adds
    except ConfigError:
        return None
    return ac, sc


def short_run(ac, sc):
    """Build the model and fly min(SHORT_RUN_S, end time) (at most MAX_STEPS steps); return the Simulation."""
    from tiltwing.model import build_model
    from tiltwing.timeloop import Simulation

    build_model(ac, sc)
    sim = Simulation(ac, sc)
    n = min(sim.n_steps, max(1, math.ceil(SHORT_RUN_S / sim.h)), MAX_STEPS)
    sim.run_chunk(n)
    return sim


def finite_run(sim) -> bool:
    n = sim.n_rec
    return (sim.status == 0 and bool(np.all(np.isfinite(sim.y))) and n > 0
            and bool(np.all(np.isfinite(sim.rec_y[:n]))) and bool(np.all(np.isfinite(sim.rec_diag[:n])))
            and bool(np.all(np.isfinite(sim.rec_sec[:n]))))
