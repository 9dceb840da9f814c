"""The registry of sweep metrics: named summary quantities of one flight, each with its unit.

A metric is a function ``(ds, scenario) -> float`` of a results dataset (``tiltwing.simulate``) and the scenario
it was flown with. NaN when the flight has no record where the metric is defined (a failed run that stopped
before the hover, a speed target never reached).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np


@dataclass(frozen=True)
class Metric:
    name: str
    unit: str
    description: str
    fn: Callable


METRICS: dict[str, Metric] = {}


def _metric(name: str, unit: str, description: str):
    def deco(fn):
        METRICS[name] = Metric(name, unit, description, fn)
        return fn
    return deco


def _values(ds, name) -> np.ndarray:
    return np.asarray(ds[name].values, dtype=float) if name in ds and ds.sizes.get("time", 0) else np.empty(0)


def _max(a: np.ndarray) -> float:
    return float(np.max(a)) if a.size else math.nan


@_metric("peak_thrust_N", "N", "largest rotor thrust along the shaft")
def peak_thrust(ds, scenario) -> float:
    return _max(_values(ds, "thrust"))


@_metric("peak_power_W", "W", "largest shaft power")
def peak_power(ds, scenario) -> float:
    return _max(_values(ds, "rotor_power"))


@_metric("peak_tilt_torque_N_m", "N m", "largest |tilt actuator torque|")
def peak_tilt_torque(ds, scenario) -> float:
    return _max(np.abs(_values(ds, "tilt_torque")))


@_metric("peak_collective_deg", "deg", "largest collective pitch at 0.75 R")
def peak_collective(ds, scenario) -> float:
    return _max(_values(ds, "collective"))


@_metric("altitude_error_ft", "ft", "largest |altitude - commanded altitude| in the hover phase")
def altitude_error(ds, scenario) -> float:
    t = _values(ds, "time") if "time" in ds.coords else np.empty(0)
    if not t.size:
        return math.nan
    hover = (t >= scenario.hover.start_s) & (t <= scenario.hover.end_s)
    if not hover.any():
        return math.nan
    alt, cmd = _values(ds, "altitude_ft"), _values(ds, "altitude_command_ft")
    return float(np.max(np.abs(alt[hover] - cmd[hover])))


@_metric("time_to_cruise_speed_s", "s", "first time the speed is within 1 % of cruise.speed_kt")
def time_to_cruise_speed(ds, scenario) -> float:
    v = _values(ds, "speed_kt")
    if not v.size:
        return math.nan
    target = scenario.cruise.speed_kt
    hit = np.abs(v - target) <= 0.01 * abs(target)
    return float(ds.time.values[np.argmax(hit)]) if hit.any() else math.nan


@_metric("peak_flap_deg", "deg", "largest |flap angle| of any blade")
def peak_flap(ds, scenario) -> float:
    return _max(np.abs(_values(ds, "flap")))


@_metric("peak_lag_deg", "deg", "largest |lag angle| of any blade")
def peak_lag(ds, scenario) -> float:
    return _max(np.abs(_values(ds, "lag")))


@_metric("peak_section_alpha_deg", "deg", "largest |section angle of attack| over blades and sections, "
         "after the spin-up (where the rotor turns at its flight speed)")
def peak_section_alpha(ds, scenario) -> float:
    if "section_alpha" not in ds or not ds.sizes.get("time", 0):
        return math.nan
    t = ds.time.values
    keep = t >= scenario.spin_up.end_s
    if not keep.any():
        return math.nan
    return float(np.max(np.abs(ds.section_alpha.values[keep])))


def _final(name):
    def fn(ds, scenario) -> float:
        v = _values(ds, name)
        return float(v[-1]) if v.size else math.nan
    return fn


for _name, _var, _unit, _what in (("final_speed_kt", "speed_kt", "kt", "forward speed"),
                                  ("final_altitude_ft", "altitude_ft", "ft", "altitude"),
                                  ("final_tilt_deg", "tilt", "deg", "wing tilt")):
    METRICS[_name] = Metric(_name, _unit, f"{_what} at the last record", _final(_var))


@_metric("max_altitude_ft", "ft", "highest altitude")
def max_altitude(ds, scenario) -> float:
    return _max(_values(ds, "altitude_ft"))


@_metric("criteria_missed", "1", "number of the paper's Table 1 criteria not met (tiltwing.mission; NaN for "
         "a failed run)")
def criteria_missed(ds, scenario) -> float:
    if ds.attrs.get("status", "ok") != "ok" or not ds.sizes.get("time", 0):
        return math.nan
    from ..mission import criteria

    return float(sum(not c.ok for c in criteria(ds, scenario)))


@_metric("simulated_time_s", "s", "time of the last record (the end time, or where a failed run stopped)")
def simulated_time(ds, scenario) -> float:
    return float(ds.time.values[-1]) if ds.sizes.get("time", 0) else math.nan


DEFAULT_METRICS = ("peak_thrust_N", "peak_power_W", "altitude_error_ft", "time_to_cruise_speed_s",
                   "peak_flap_deg", "final_speed_kt", "final_altitude_ft")


def compute(names, ds, scenario) -> dict[str, float]:
    return {n: float(METRICS[n].fn(ds, scenario)) for n in names}


def metrics_table() -> str:
    """The registry as a markdown table (docs/sweep.md)."""
    lines = ["| metric | unit | meaning |", "|---|---|---|"]
    lines += [f"| {m.name} | {m.unit} | {m.description} |" for m in METRICS.values()]
    return "\n".join(lines)
