"""The sweep file (TOML): base configuration, cases, metrics; validated before anything runs.

::

    [base]                      # optional; default: the packaged aircraft and the paper's flight
    aircraft = "my_aircraft.toml"   # a path (relative to the sweep file) or an inline table of overrides
    scenario = { solver = { end_time_s = 30.0 } }

    [grid]                      # cartesian product over dotted configuration fields ...
    "scenario.conversion.end_s" = [22.0, 24.0, 26.0]
    "aircraft.fuselage.mass_kg" = [1400.0, 1490.0]

    # ... or an explicit list:  [[case]]  "scenario.conversion.end_s" = 22.0
    # ... or seeded samples:    [random] seed = 1, n = 16
    #                           [random.fields."scenario.conversion.end_s"]
    #                           distribution = "uniform", low = 20.0, high = 26.0
    #                           (or "normal", mean, std, optional low/high bounds: resampled until inside)

    [metrics]
    names = ["peak_thrust_N", "peak_power_W"]   # default: metrics.DEFAULT_METRICS
    keep_histories = false      # true: every case's full time history in histories.zarr

    [run]
    timeout_s = 600.0           # wall-clock limit of one case (after its kernels are loaded)
    invalid_cases = "refuse"    # "refuse": a case the configuration checks refuse refuses the whole file;
                                # "record": such a case is recorded with status "refused" and not flown

Every problem is reported at once as a ``ConfigError`` naming the file, the field and the reason, the same
way as a bad aircraft or scenario file (exit code 2 in the command line).
"""

from __future__ import annotations

import copy
import difflib
import hashlib
import itertools
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..config import ConfigError, Problem, aircraft_from_dict, check_compatible, load_aircraft, load_scenario, \
    scenario_from_dict
from ..config.errors import toml_repr
from ..config.loading import _parse, _read
from .metrics import DEFAULT_METRICS, METRICS

WHAT = "sweep file"
ROOTS = ("aircraft", "scenario")
TOP_KEYS = ("base", "grid", "case", "random", "metrics", "run")
INVALID_CASES = ("refuse", "record")
DISTRIBUTIONS = ("uniform", "normal")
#: most cases one file may ask for (a typo such as 10 fields x 10 values is refused, not queued)
MAX_CASES = 100_000


@dataclass
class Case:
    """One flight of a sweep: its index, the swept values (dotted field -> value) and the validated aircraft
    and scenario; ``refused`` holds the configuration checks' message when they refused it."""

    index: int
    values: dict[str, Any]
    aircraft: Any = None
    scenario: Any = None
    refused: str = ""
    key: str = ""  #: hash of what is flown and collected: a rerun reuses a stored result only when it matches


@dataclass
class SweepSpec:
    source: str
    fields: list[str]
    cases: list[Case]
    metrics: list[str]
    keep_histories: bool = False
    timeout_s: float | None = None
    invalid_cases: str = "refuse"
    mode: str = "grid"
    base_aircraft: Any = None
    base_scenario: Any = None
    extra: dict = field(default_factory=dict)

    @property
    def n(self) -> int:
        return len(self.cases)


# ---------------------------------------------------------------------------------------------------------
def _leaves(d: dict, prefix: str = "") -> list[str]:
    out = []
    for k, v in d.items():
        p = f"{prefix}.{k}" if prefix else k
        if isinstance(v, dict):
            out += _leaves(v, p)
        else:
            out.append(p)
    return out


def _flatten(d: dict, leaf, prefix: str = "") -> dict[str, Any]:
    """Nested tables to dotted keys: ``scenario.conversion.end_s = [..]`` written unquoted is a nested table."""
    out = {}
    for k, v in d.items():
        p = f"{prefix}.{k}" if prefix else str(k)
        if isinstance(v, dict) and not leaf(v):
            out.update(_flatten(v, leaf, p))
        else:
            out[p] = v
    return out


def _set(d: dict, dotted: str, value: Any) -> None:
    parts = dotted.split(".")
    for p in parts[:-1]:
        d = d[p]
    d[parts[-1]] = value


class _Problems:
    def __init__(self, file: str):
        self.file, self.items = file, []

    def add(self, path: str, expected: str, value: Any = Problem.__dataclass_fields__["value"].default,
            kind: str = "value", suggestions: tuple[str, ...] = ()) -> None:
        self.items.append(Problem(self.file, path, expected, value, suggestions=suggestions, kind=kind))

    def raise_if_any(self) -> None:
        if self.items:
            raise ConfigError(self.items, WHAT)


def _unknown_keys(p: _Problems, table: dict, allowed: tuple[str, ...], where: str) -> None:
    for k in table:
        if k not in allowed:
            near = tuple(difflib.get_close_matches(k, allowed, n=2))
            p.add(f"{where}.{k}" if where else k, f"one of {', '.join(allowed)}", kind="unknown_key",
                  suggestions=near)


def _base(p: _Problems, raw: Any, kind: str, base_dir: Path):
    """The base aircraft or scenario: packaged default, a file, or an inline table."""
    loader = load_aircraft if kind == "aircraft" else load_scenario
    if raw is None:
        return loader()
    if isinstance(raw, str):
        path = Path(raw).expanduser()
        if not path.is_absolute():
            path = base_dir / path
        try:
            return loader(path)
        except ConfigError as e:
            p.add(f"base.{kind}", f"a valid {kind} file: {e}", raw)
            return None
    if isinstance(raw, dict):
        try:
            if kind == "aircraft":
                return aircraft_from_dict(raw, source=f"{p.file} [base.aircraft]", base_dir=base_dir)
            return scenario_from_dict(raw, source=f"{p.file} [base.scenario]")
        except ConfigError as e:
            for q in e.problems:
                p.items.append(Problem(p.file, f"base.{kind}.{q.path}" if q.path else f"base.{kind}", q.expected,
                                       q.value, q.suggestions, kind=q.kind))
            return None
    p.add(f"base.{kind}", "a file path (string) or an inline table", raw, kind="type")
    return None


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _check_field(p: _Problems, where: str, name: str, known: list[str]) -> bool:
    if name in known:
        return True
    root = name.split(".", 1)[0]
    if root not in ROOTS:
        p.add(where, "a configuration field named 'aircraft.<table>.<key>' or 'scenario.<table>.<key>'",
              kind="unknown_key", suggestions=tuple(difflib.get_close_matches(name, known, n=2)))
    else:
        p.add(where, f"a field of the {root} configuration (docs/configuration.md)", kind="unknown_key",
              suggestions=tuple(difflib.get_close_matches(name, known, n=2, cutoff=0.6)))
    return False


def _grid(p: _Problems, raw: Any, known: list[str]) -> tuple[list[str], list[dict]]:
    if not isinstance(raw, dict):
        p.add("grid", "a table of dotted field names, each with a list of values", raw, kind="type")
        return [], []
    flat = _flatten(raw, leaf=lambda v: False)
    if not flat:
        p.add("grid", "at least one field with a non-empty list of values (the grid is empty)", {})
        return [], []
    fields, lists = [], []
    for name, vals in flat.items():
        where = f"grid.{name}"
        ok = _check_field(p, where, name, known)
        if not isinstance(vals, list):
            p.add(where, "a list of values", vals, kind="type")
            ok = False
        elif not vals:
            p.add(where, "a non-empty list of values (an empty list gives no case)", vals)
            ok = False
        if ok:
            fields.append(name)
            lists.append(vals)
    if p.items:
        return fields, []
    n = math.prod(len(v) for v in lists)
    if n > MAX_CASES:
        p.add("grid", f"at most {MAX_CASES} cases (the product of the list lengths is {n})")
        return fields, []
    return fields, [dict(zip(fields, combo)) for combo in itertools.product(*lists)]


def _explicit(p: _Problems, raw: Any, known: list[str]) -> tuple[list[str], list[dict]]:
    if not isinstance(raw, list) or not all(isinstance(c, dict) for c in raw):
        p.add("case", "an array of tables ([[case]]), each setting dotted fields", raw, kind="type")
        return [], []
    if not raw:
        p.add("case", "at least one [[case]] (the list is empty)", [])
        return [], []
    cases, fields = [], []
    for i, c in enumerate(raw):
        flat = _flatten(c, leaf=lambda v: False)
        if not flat:
            p.add(f"case[{i}]", "at least one field (the case sets nothing)", {})
        for name in flat:
            if _check_field(p, f"case[{i}].{name}", name, known) and name not in fields:
                fields.append(name)
        cases.append(flat)
    return fields, cases


def _random(p: _Problems, raw: Any, known: list[str]) -> tuple[list[str], list[dict], dict]:
    if not isinstance(raw, dict):
        p.add("random", "a table with seed, n and fields", raw, kind="type")
        return [], [], {}
    _unknown_keys(p, raw, ("seed", "n", "fields"), "random")
    seed, n, spec = raw.get("seed"), raw.get("n"), raw.get("fields", {})
    if seed is None:
        p.add("random.seed", "an integer seed (the samples are reproducible from it)", kind="value")
    elif not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
        p.add("random.seed", "an integer >= 0", seed, kind="type")
    if n is None:
        p.add("random.n", "the number of samples, an integer >= 1")
    elif not isinstance(n, int) or isinstance(n, bool):
        p.add("random.n", "an integer >= 1", n, kind="type")
    elif n < 1:
        p.add("random.n", "an integer >= 1 (no sample would be drawn)", n)
    elif n > MAX_CASES:
        p.add("random.n", f"at most {MAX_CASES}", n)
    flat = _flatten(spec, leaf=lambda v: "distribution" in v) if isinstance(spec, dict) else {}
    if not isinstance(spec, dict) or not flat:
        p.add("random.fields", "at least one field with its distribution", spec)
    dists = {}
    for name, d in flat.items():
        where = f"random.fields.{name}"
        ok = _check_field(p, where, name, known)
        if not isinstance(d, dict):
            p.add(where, "a table {distribution = \"uniform\", low, high} or {distribution = \"normal\", mean, std}",
                  d, kind="type")
            continue
        kind = d.get("distribution")
        if kind not in DISTRIBUTIONS:
            p.add(f"{where}.distribution", f"one of {', '.join(DISTRIBUTIONS)}", kind, kind="choice",
                  suggestions=tuple(difflib.get_close_matches(str(kind), DISTRIBUTIONS, n=1)))
            continue
        need = ("low", "high") if kind == "uniform" else ("mean", "std")
        allowed = ("distribution",) + (need if kind == "uniform" else need + ("low", "high"))
        _unknown_keys(p, d, allowed, where)
        for k in need:
            if k not in d:
                p.add(f"{where}.{k}", f"a number (required by the {kind} distribution)")
                ok = False
        for k in ("low", "high", "mean", "std"):
            if k in d and not (_is_number(d[k]) and math.isfinite(d[k])):
                p.add(f"{where}.{k}", "a finite number", d[k], kind="type")
                ok = False
        if not ok:
            continue
        lo, hi = d.get("low", -math.inf), d.get("high", math.inf)
        if kind == "uniform" and not lo < hi:
            p.add(f"{where}.high", f"> low = {lo:g}", hi)
            continue
        if kind == "normal":
            if not d["std"] > 0:
                p.add(f"{where}.std", "> 0", d["std"])
                continue
            if not lo < hi:
                p.add(f"{where}.high", f"> low = {lo:g}", hi)
                continue
        dists[name] = dict(d)
    if p.items:
        return list(flat), [], {}
    fields, cols = _draw(p, dists, seed, n)
    if cols is None:
        return fields, [], {}
    cases = [{name: float(cols[name][i]) for name in fields} for i in range(n)]
    return fields, cases, {"seed": seed, "n": n}


def _draw(p: _Problems, dists: dict, seed: int, n: int):
    """The samples of every field, in file order from one stream: they depend only on the seed and the file."""
    import numpy as np

    rng = np.random.default_rng(seed)
    fields = list(dists)
    cols = {}
    for name in fields:  # in file order, one stream: the samples depend only on the seed and the file
        d = dists[name]
        if d["distribution"] == "uniform":
            cols[name] = rng.uniform(d["low"], d["high"], n)
        else:
            lo, hi = d.get("low", -math.inf), d.get("high", math.inf)
            out = np.empty(n)
            for i in range(n):
                for _ in range(10_000):
                    x = rng.normal(d["mean"], d["std"])
                    if lo <= x <= hi:
                        break
                else:
                    p.add(f"random.fields.{name}", f"bounds [low, high] = [{lo:g}, {hi:g}] that hold a "
                          "reasonable part of the normal distribution (10000 draws fell outside)")
                    return fields, None
                out[i] = x
            cols[name] = out
    return fields, cols


def _case_key(aircraft, scenario, metrics: list[str], keep: bool) -> str:
    from .._cache import source_hash

    blob = json.dumps([aircraft.model_dump(mode="json"), scenario.model_dump(mode="json"), metrics, keep,
                       source_hash()], sort_keys=True, default=str)
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


def _value_label(values: dict[str, Any]) -> str:
    return ", ".join(f"{k} = {toml_repr(v)}" for k, v in values.items())


def _options(p: _Problems, data: dict):
    """[metrics] and [run]: metric names, keep_histories, timeout_s, invalid_cases."""
    metrics_t = data.get("metrics", {})
    if not isinstance(metrics_t, dict):
        p.add("metrics", "a table with names and keep_histories", metrics_t, kind="type")
        metrics_t = {}
    _unknown_keys(p, metrics_t, ("names", "keep_histories"), "metrics")
    names = metrics_t.get("names", list(DEFAULT_METRICS))
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        p.add("metrics.names", "a list of metric names", names, kind="type")
        names = []
    elif not names:
        p.add("metrics.names", "at least one metric name (the list is empty)", names)
    for i, n in enumerate(names):
        if n not in METRICS:
            p.add(f"metrics.names[{i}]", f"a metric of the registry ({', '.join(METRICS)})", n, kind="choice",
                  suggestions=tuple(difflib.get_close_matches(n, list(METRICS), n=2)))
    if len(set(names)) != len(names):
        p.add("metrics.names", "each metric once", names)
    keep = metrics_t.get("keep_histories", False)
    if not isinstance(keep, bool):
        p.add("metrics.keep_histories", "true or false", keep, kind="type")
        keep = False

    run_t = data.get("run", {})
    if not isinstance(run_t, dict):
        p.add("run", "a table with timeout_s and invalid_cases", run_t, kind="type")
        run_t = {}
    _unknown_keys(p, run_t, ("timeout_s", "invalid_cases"), "run")
    timeout = run_t.get("timeout_s")
    if timeout is not None and not (_is_number(timeout) and timeout > 0 and math.isfinite(timeout)):
        p.add("run.timeout_s", "a number of seconds > 0", timeout)
        timeout = None
    invalid = run_t.get("invalid_cases", "refuse")
    if invalid not in INVALID_CASES:
        p.add("run.invalid_cases", f"one of {', '.join(INVALID_CASES)}", invalid, kind="choice",
              suggestions=tuple(difflib.get_close_matches(str(invalid), INVALID_CASES, n=1)))
        invalid = "refuse"

    return names, keep, timeout, invalid


def _build_case(p: _Problems, i: int, values: dict, base_dicts: dict, mode: str, invalid: str, names: list,
                keep: bool, base_dir: Path, source: str) -> Case:
    """One case: the base with its values, through the configuration checks (refused: a problem, or recorded)."""
    case = Case(i, values)
    d = copy.deepcopy(base_dicts)
    for name, v in values.items():
        _set(d, name, v)
    label = f"case {i} ({_value_label(values)})"
    errs = []
    a = s = None
    try:
        a = aircraft_from_dict(d["aircraft"], source=f"{label} aircraft", base_dir=base_dir)
    except ConfigError as e:
        errs += [(f"aircraft.{q.path}", q) for q in e.problems]
    try:
        s = scenario_from_dict(d["scenario"], source=f"{label} scenario")
    except ConfigError as e:
        errs += [(f"scenario.{q.path}", q) for q in e.problems]
    if a is not None and s is not None:
        try:
            check_compatible(a, s, "the aircraft", "the scenario")
        except ConfigError as e:
            errs += [(f"{'aircraft' if q.file == 'the aircraft' else 'scenario'}.{q.path}", q)
                     for q in e.problems]
    if errs:
        msgs = []
        for dotted, q in errs:
            where = {"grid": f"grid.{dotted}", "case": f"case[{i}].{dotted}",
                     "random": f"random.fields.{dotted}"}[mode] if dotted in values else dotted
            value = values.get(dotted, q.value)
            msgs.append((where, value, q))
        case.refused = "; ".join(f"{dotted}: {q.describe()}" for dotted, q in errs)
        if invalid == "refuse":
            for where, value, q in msgs:
                p.items.append(Problem(source, where, f"{q.expected} (refused in case {i}: "
                                       f"{_value_label(values)})", value, q.suggestions,
                                       kind=q.kind if q.kind != "unknown_key" else "value"))
    else:
        case.aircraft, case.scenario = a, s
        case.key = _case_key(a, s, names, keep)
    if not case.key:
        case.key = hashlib.sha256(json.dumps([values, case.refused], default=str).encode()).hexdigest()[:20]
    return case


def spec_from_dict(data: dict, source: str = "<sweep>", base_dir: str | Path | None = None) -> SweepSpec:
    """Validate a dict shaped like the sweep TOML. Raises ConfigError listing every problem."""
    base_dir = Path(base_dir) if base_dir else Path.cwd()
    p = _Problems(source)
    if not isinstance(data, dict):
        p.add("", "a table", data, kind="type")
        p.raise_if_any()
    _unknown_keys(p, data, TOP_KEYS, "")

    base = data.get("base", {})
    if not isinstance(base, dict):
        p.add("base", "a table with aircraft and scenario", base, kind="type")
        base = {}
    _unknown_keys(p, base, ROOTS, "base")
    aircraft = _base(p, base.get("aircraft"), "aircraft", base_dir)
    scenario = _base(p, base.get("scenario"), "scenario", base_dir)

    names, keep, timeout, invalid = _options(p, data)
    modes = [k for k in ("grid", "case", "random") if k in data]
    if not modes:
        p.add("", "one of [grid], [[case]] or [random] to say which cases to fly", kind="value")
    elif len(modes) > 1:
        p.add(modes[1], f"only one of [grid], [[case]] or [random] (the file also has [{modes[0]}])")
    if aircraft is None or scenario is None or not modes or len(modes) > 1:
        p.raise_if_any()

    base_dicts = {"aircraft": aircraft.model_dump(mode="json"), "scenario": scenario.model_dump(mode="json")}
    known = [f"aircraft.{k}" for k in _leaves(base_dicts["aircraft"])] + \
            [f"scenario.{k}" for k in _leaves(base_dicts["scenario"])]
    mode, extra = modes[0], {}
    if mode == "grid":
        fields, raw_cases = _grid(p, data["grid"], known)
    elif mode == "case":
        fields, raw_cases = _explicit(p, data["case"], known)
    else:
        fields, raw_cases, extra = _random(p, data["random"], known)
    p.raise_if_any()

    cases = [_build_case(p, i, values, base_dicts, mode, invalid, names, keep, base_dir, source)
             for i, values in enumerate(raw_cases)]
    p.raise_if_any()
    return SweepSpec(source=source, fields=fields, cases=cases, metrics=list(names), keep_histories=keep,
                     timeout_s=timeout, invalid_cases=invalid, mode=mode, base_aircraft=aircraft,
                     base_scenario=scenario, extra=extra)


def load_sweep(path: str | Path) -> SweepSpec:
    """Read and validate a sweep TOML file. Raises ConfigError naming the file, the field and the reason."""
    data, _text, base_dir = _read(path, WHAT)
    return spec_from_dict(data, source=str(path), base_dir=base_dir)


def loads_sweep(text: str, source: str = "<sweep>", base_dir: str | Path | None = None) -> SweepSpec:
    return spec_from_dict(_parse(text, source, WHAT), source, base_dir)
