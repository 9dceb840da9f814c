"""Helpers of the assembled-model tests (tests/model): cached runs of the compiled model, signal analysis."""

from __future__ import annotations

import functools
import math

import numpy as np

from tiltwing.config import Scenario, load_aircraft, scenario_from_dict
from tiltwing.timeloop import run_records

OMEGA = 40.0  # rad/s, the paper's rotor speed
STEP_S = Scenario().solver.step_s  # the project's default integrator step (5 ms)
OUTPUT_STEP_S = 2.0 * STEP_S  # s: record every second step
#: the step of the rigs that sample the periodic response at 2 ms (their tolerances were measured at it:
#: 157 steps a revolution at 40 rad/s); they set it explicitly, the default being coarser
RIG_STEP_S = 1e-3


@functools.lru_cache(maxsize=None)
def hover_run(collective_deg: float, end_time_s: float = 3.0):
    """Whirl tower, rotor held at 40 rad/s from t = 0, fixed collective: recorded time histories."""
    sc = scenario_from_dict({
        "solver": {"end_time_s": end_time_s, "output_step_s": OUTPUT_STEP_S},
        "spin_up": {"rotor_speed_rad_s": OMEGA},
        "rig": {"mode": "whirl_tower", "rotor_speed": "held", "collective": "fixed",
                "fixed_collective_deg": float(collective_deg)},
    })
    return run_records(load_aircraft(), sc)


def last_revolutions(t: np.ndarray, n_rev: int, omega: float = OMEGA) -> np.ndarray:
    """Boolean mask of the samples in the last n_rev whole revolutions before the last sample."""
    period = 2.0 * math.pi / omega
    t_end = t[-1]
    return (t > t_end - n_rev * period + 1e-12) & (t <= t_end + 1e-12)


def zero_crossing_period(t: np.ndarray, x: np.ndarray) -> tuple[float, int]:
    """Mean period of x (its mid-range removed) from linearly interpolated zero crossings, whole half-cycles
    only; returns (period, number of half-cycles)."""
    x = x - 0.5 * (x.max() + x.min())
    s = np.sign(x)
    idx = np.where(s[:-1] * s[1:] < 0)[0]
    tc = t[idx] - x[idx] * (t[idx + 1] - t[idx]) / (x[idx + 1] - x[idx])
    n = len(tc) - 1
    return 2.0 * (tc[-1] - tc[0]) / n, n


def ground_scenario(end_time_s: float, **rig):
    """Free aircraft on its gear, the paper's spin-up (1-5 s), controller off (collective at the ground setting)."""
    return scenario_from_dict({"solver": {"end_time_s": end_time_s, "output_step_s": 0.01},
                               "rig": {"controller_enabled": False, **rig}})


__all__ = ["OMEGA", "STEP_S", "OUTPUT_STEP_S", "RIG_STEP_S", "hover_run", "last_revolutions", "zero_crossing_period",
           "ground_scenario"]
