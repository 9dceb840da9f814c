"""The Python API's flight: ``simulate()``, with failures one cannot miss (docs/reliability.md, section 7).

``simulate`` runs the checks and the run loop of ``tiltwing fly`` (config, cross-file, run size, feasibility,
then timeloop.run with the health.Monitor) and returns the results Dataset (results.build_dataset) when the
run reached its end time and flew its manoeuvre. Otherwise it raises, with the partial Dataset attached:

    FlightFailed       a numerical failure (exit code 3 in the CLI); ``.dataset`` ends at the failing record
    ManoeuvreMissed    (a FlightFailed) the run completed but missed a mission criterion (mission.criteria;
                       exit code 4 in the CLI); ``.dataset`` is the whole run, ``.missed`` the criteria
    FlightInterrupted  (a KeyboardInterrupt) Ctrl-C or another stop signal; ``.dataset`` holds the chunks done
    config.ConfigError bad input, before anything is flown (exit code 2)

``check=False`` returns the Dataset in every case instead; its attributes then say how the run went:
``status`` ("ok", "numerical failure", "interrupted"), ``complete``, ``reason``, ``failure*``, ``manoeuvre``
("flown" or "missed", for a complete run) and ``manoeuvre_missed`` (what was missed and by how much), and the
health warnings in ``warnings`` / ``n_warnings``.
"""

from __future__ import annotations

from pathlib import Path


class FlightFailed(RuntimeError):
    """The run did not do what was asked; ``dataset`` is what it did (xarray Dataset, attributes say why)."""

    def __init__(self, message: str, dataset):
        super().__init__(message)
        self.dataset = dataset


class ManoeuvreMissed(FlightFailed):
    """The run reached its end time but missed mission criteria; ``missed``: the mission.Criterion not met."""

    def __init__(self, message: str, dataset, missed):
        super().__init__(message, dataset)
        self.missed = list(missed)


class FlightInterrupted(KeyboardInterrupt):
    """Ctrl-C (or SIGTERM, SIGHUP, SIGQUIT) during ``simulate``; ``dataset``: the records of the chunks done."""

    def __init__(self, message: str, dataset):
        super().__init__(message)
        self.dataset = dataset


_EXPECTED = ("an {kind} (tiltwing.load_{kind}()), a dict of its TOML tables (as in tiltwing.{kind}_from_dict), "
             "the path of a TOML file (str or pathlib.Path), or None for the packaged default")


def as_config(value, kind: str):
    """An Aircraft or Scenario from what the caller gave (see _EXPECTED); TypeError for anything else."""
    from . import config

    cls = config.Aircraft if kind == "aircraft" else config.Scenario
    load = config.load_aircraft if kind == "aircraft" else config.load_scenario
    from_dict = config.aircraft_from_dict if kind == "aircraft" else config.scenario_from_dict
    if value is None:
        return load()
    if isinstance(value, cls):
        return value
    if isinstance(value, (str, Path)):
        return load(value)
    if isinstance(value, dict):
        return from_dict(value)
    raise TypeError(f"simulate(): {kind} must be {_EXPECTED.format(kind=kind)}; got {type(value).__name__}")


def check_inputs(aircraft, scenario, aircraft_source: str = "<aircraft>", scenario_source: str = "<scenario>"):
    """The command line's checks of the pair before flying (config.ConfigError on the first stage that fails)."""
    from .config import check_compatible
    from .health import preflight
    from .mission import feasibility

    check_compatible(aircraft, scenario, aircraft_source=aircraft_source, scenario_source=scenario_source)
    preflight(aircraft, scenario, scenario_source=scenario_source)
    feasibility(aircraft, scenario, aircraft_source=aircraft_source, scenario_source=scenario_source)


def judge(ds, scenario) -> list:
    """The mission criteria not met by a complete free flight flown by the controller (mission.criteria)."""
    rig = scenario.rig
    if rig.mode != "free" or rig.collective != "controller" or not rig.controller_enabled:
        return []
    from .mission import criteria

    return [c for c in criteria(ds, scenario) if not c.ok]


def simulate(aircraft=None, scenario=None, *, progress=None, check: bool = True, chunk_s: float = 1.0):
    """Fly ``scenario`` with ``aircraft`` (each: an object, a dict, a TOML path or None for the packaged one) and
    return the results Dataset; raises FlightFailed / ManoeuvreMissed / FlightInterrupted with the partial
    Dataset (module docstring), or with ``check=False`` returns it with its ``status``. ``progress``, if given,
    is called with the Simulation after every chunk of ``chunk_s`` simulated seconds."""
    from .health import Monitor
    from .mission import missed_message
    from .results import build_dataset
    from .signals import SignalGuard
    from .timeloop import Simulation, run, run_attributes

    aircraft, scenario = as_config(aircraft, "aircraft"), as_config(scenario, "scenario")
    check_inputs(aircraft, scenario)
    sim = Simulation(aircraft, scenario)
    monitor = Monitor(sim.model, sim.layout, scenario.solver.output_step_s)
    stopped = failure = None
    with SignalGuard() as guard:
        try:
            failure = run(sim, chunk_s=chunk_s, progress=progress, monitor=monitor, guard=guard)
        except KeyboardInterrupt as e:
            stopped = getattr(e, "reason", "interrupted (KeyboardInterrupt)")
    warnings = monitor.finish()
    n = failure.record + 1 if failure is not None and failure.record is not None else sim.n_rec
    rec = sim.records(0, n)
    attrs = run_attributes(aircraft, scenario, rec)
    attrs.update(n_warnings=len(warnings), warnings=monitor.summary(), reason="completed")
    if stopped is not None:
        attrs.update(status="interrupted", complete=0, reason=stopped)
    elif failure is not None:
        attrs.update(status="numerical failure", complete=0, reason=f"numerical failure: {failure.message()}",
                     failure=failure.message(), **failure.attrs())
    ds = build_dataset(rec, attrs=attrs)
    if stopped is not None:
        if check:
            t = float(rec.t[-1]) if len(rec.t) else 0.0
            raise FlightInterrupted(f"{stopped}; the records up to t = {t:.2f} s are in .dataset", ds) from None
        return ds
    if failure is not None:
        if check:
            raise FlightFailed(f"numerical failure {failure.message()}", ds)
        return ds
    missed = judge(ds, scenario)
    ds.attrs.update(manoeuvre="missed" if missed else "flown", manoeuvre_missed=missed_message(missed))
    if missed and check:
        raise ManoeuvreMissed(f"the run missed {len(missed)} mission criteria: {missed_message(missed)}",
                              ds, missed)
    return ds
