"""Break times (tiltwing.breaks) and the time loop's steps on them (timeloop.next_segment, stage_times).

* An ODE with a jump of f at a time off the step grid, another on it, and a third switched on a driven state
  at a known time: RK4 stepped as timeloop.advance steps it (its segment and stage-time kernels) converges at
  order 4 against the exact solution; without the breaks at order 1 (the defect the breaks remove); with the
  stage's time moved off the break but not its state, the switch on the state keeps an O(h) error.
* The paper's schedule: every jump of a derivative of the scheduled accelerations (a spike of the fourth
  difference on a 1 ms grid) and every phase change lies on a break time, and every break of the schedule
  (the tilt's crossings of the thrust-law blend apart, checked on the tilt itself) is such a point.
"""

import math

import numpy as np
import pytest

from tiltwing.breaks import break_times
from tiltwing.timeloop import break_nudge, first_break_after, next_segment, stage_times

T_OFF, T_ON, T_END = 0.3701, 0.5, 1.0  # a jump off the grid of every step below, and one on it
T_STATE = 0.7  # a jump switched on a driven state q = t (like the speed law on the driven tilt)


def f(t, y):
    """y = (q, x): q' = 1 (driven, q = t); x' = -x + 1 after T_OFF (t > T_OFF) + 2 from T_ON on (t >= T_ON)
    + 4 once the state q reaches T_STATE (q >= T_STATE): the conventions of a switch on time and on state."""
    q, x = y
    return np.array([1.0, -x + (1.0 if t > T_OFF else 0.0) + (2.0 if t >= T_ON else 0.0)
                     + (4.0 if q >= T_STATE else 0.0)])


def exact(t):
    return (math.exp(-t) + (1.0 - math.exp(-(t - T_OFF))) + 2.0 * (1.0 - math.exp(-(t - T_ON)))
            + 4.0 * (1.0 - math.exp(-(t - T_STATE))))


def integrate(h, breaks, state_offset=True):
    """RK4 as timeloop.advance/_rk4 steps it: segments between breaks, and a stage on a break moved by the
    nudge in time and (state_offset) in state."""
    y = np.array([0.0, 1.0])
    n = int(round(T_END / h))
    nudge = break_nudge(h)
    j, a_break = first_break_after(breaks, 0.0)
    for k in range(n):
        a, te = k * h, (k + 1) * h
        while True:
            b, b_break, j = next_segment(a, te, breaks, j)
            ta, tb = stage_times(a, b, a_break, b_break, nudge)
            hh = b - a
            k1 = f(ta, y)
            if a_break and state_offset:
                k1 = f(ta, y + nudge * k1)
            k2 = f(a + 0.5 * hh, y + 0.5 * hh * k1)
            k3 = f(a + 0.5 * hh, y + 0.5 * hh * k2)
            k4 = f(tb, y + ((tb - a) if state_offset else hh) * k3)
            y = y + hh / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
            a, a_break = b, b_break
            if b == te:
                break
    return y[1]


def observed_order(breaks, state_offset=True):
    errs = [abs(integrate(h, breaks, state_offset) - exact(T_END)) for h in (0.02, 0.01, 0.005)]
    return [math.log2(errs[i] / errs[i + 1]) for i in range(2)], errs


BREAKS = np.array([T_OFF, T_ON, T_STATE])


def test_rk4_with_breaks_is_fourth_order_through_jumps():
    p, errs = observed_order(BREAKS)
    assert min(p) > 3.8, (p, errs)  # 4.0 measured
    assert errs[-1] < 2e-8  # 4.5e-9 measured at h = 5 ms


def test_rk4_without_breaks_is_first_order():
    p, errs = observed_order(np.zeros(0))
    assert max(p) < 1.5, (p, errs)  # the defect: a stage on the far side of the jump
    assert errs[-1] > 1e-4


def test_a_switch_on_a_state_needs_the_stage_state_moved_too():
    """The break at T_STATE with the stage's time moved but not its state: the last stage's q = t_b to
    round-off, so it lands on either side of the switch; an O(h) error remains at some steps."""
    p, errs = observed_order(BREAKS, state_offset=False)
    assert max(p) < 1.5 and errs[-1] > 1e-3, (p, errs)  # first order: 1.00, 2.5e-3 at 5 ms measured


def test_first_break_after_and_segments():
    br = np.array([0.25, 0.5])
    assert first_break_after(br, 0.0) == (0, False)
    assert first_break_after(br, 0.25) == (1, True)
    assert next_segment(0.2, 0.3, br, 0) == (0.25, True, 1)  # a break inside the step ends a segment
    assert next_segment(0.25, 0.3, br, 1) == (0.3, False, 1)
    assert next_segment(0.4, 0.5 + 1e-15, br, 1) == (0.5 + 1e-15, True, 2)  # on the grid, to round-off


@pytest.fixture(scope="module")
def paper_model():
    from tiltwing.config import load_aircraft, load_scenario
    from tiltwing.model import build_model

    return build_model(load_aircraft(), load_scenario())[0]


def test_breaks_are_the_kinks_of_the_paper_schedule(paper_model):
    from tiltwing.flight_control import references

    sch = paper_model.schedule
    h = 1e-3
    t = np.arange(0.0, 30.0 + h / 2, h)
    r = np.array([references(sch, ti) for ti in t])
    br = break_times(paper_model, t_end=30.0)  # the last phase ends with the flight
    found = set()
    k = 6
    for col in (2, 5, 8):  # tilt, rotor and altitude accelerations: a derivative of each jumps at its breaks
        x = r[:, col]
        d4 = np.abs(np.diff(x, 4))  # O(h^4) where smooth; O(h^3 J) around a jump J of the third derivative
        i = np.arange(k, len(d4) - k)
        spike = (d4[i] > 1e-10 * np.abs(x).max()) & (d4[i] > 20 * np.maximum(d4[i - k], d4[i + k]))
        found |= {round(t[j + 2], 3) for j in i[spike]}
    found |= {round(t[i + 1], 3) for i in np.nonzero(np.diff(r[:, 9]))[0]}  # phase changes (the laws switch)
    near = lambda s, x: np.min(np.abs(np.asarray(sorted(s)) - x)) <= 2 * h  # noqa: E731
    assert all(near(br, x) for x in found), sorted(x for x in found if not near(br, x))
    from tiltwing.breaks import tilt_crossings

    law = paper_model.control.thrust_law
    crossings = [tc for d in (law.delta_a, law.delta_b) for tc in tilt_crossings(sch, d)]
    assert len(crossings) == 2  # the paper's conversion passes both ends of the blend once
    for d, tc in zip((law.delta_a, law.delta_b), crossings):
        assert abs(references(sch, tc)[0] - d) < 1e-9
    schedule_breaks = [b for b in br if not any(abs(b - c) < 1e-9 for c in crossings)]
    assert all(near(found, b) for b in schedule_breaks), [b for b in schedule_breaks if not near(found, b)]
