"""Time loop: fixed-step fourth-order Runge-Kutta on the assembled right-hand side, compiled end to end.

    y_{n+1} = y_n + h/6 (k1 + 2 k2 + 2 k3 + k4),   k1 = f(t, y), k2 = f(t + h/2, y + h/2 k1), ...

for every state but the blade sections' two impulsive states x3, eta4 (time constants of about 1 ms, which
limited classical RK4 to h <= 2.785 |T| = 2.3 ms): those are linear with a diagonal decay rate,
x' = lambda x + N, and are stepped by the exponential RK4 of Cox and Matthews (2002, "Exponential time
differencing for stiff systems", J. Comput. Phys. 176) with lambda frozen at the step's start (_rk4): exact for
a constant N, fourth order, stable for every h (docs/performance.md, "The step"). The stiffest explicit modes
are then a blade on its flap stop (RK4 limit 8.1 ms) and the outer sections' circulatory state xi2 (9 ms).

Steps end on every break time known in advance (breaks.py) and on every state-dependent switch of the laws (the
flap stops, the gear: plant.contact_functions), the latter located inside the step by re-stepping from its
start (the Illinois method on the contact function), so that no step straddles a switch.

``advance`` runs whole chunks of steps in compiled code and records every ``rec_every`` steps; Python only sees
the chunk boundaries. ``run`` is the one run loop, for ``simulate()`` and the command line alike: after every
chunk it calls the health monitor, the sink that keeps or writes the records, and the progress display.

``simulate`` (tiltwing.api) is a pure function of picklable inputs (aircraft, scenario): no global state.
"""

from __future__ import annotations

import contextlib
import math
import time as _time

import numpy as np
from numba import njit

from .assembly import make_work, rhs
from .plant import contact_functions
from .breaks import break_times
from .config import Aircraft, Scenario
from .model import build_model, initial_state
from .records import Records

STATUS_OK, STATUS_NONFINITE, STATUS_CHATTER = 0, 1, 2
#: contact switches one step may hold: each contact function crosses zero at most a few times in a resolved
#: step; more means a contact law switching faster than the step can follow (chattering on a stop whose
#: stiffness the step does not resolve: the located switches would then shrink the step without end)
SWITCHES_PER_CONTACT = 4
STATUS_TEXT = {STATUS_OK: "ok", STATUS_NONFINITE: "non-finite state", STATUS_CHATTER: "contact chattering"}


@njit(cache=True, _nrt=False)
def _record(m, w, t, y, i, rec_t, rec_y, rec_diag, rec_sec):
    rhs(m, w, t, y)
    rec_t[i] = t
    for k in range(y.shape[0]):  # element loops: a slice assignment may allocate (overlap check), and no NRT here
        rec_y[i, k] = y[k]
    for k in range(w.diag.shape[0]):
        rec_diag[i, k] = w.diag[k]
    sec = w.blade_loads.sec
    for b in range(sec.shape[0]):
        for p in range(sec.shape[1]):
            for c in range(sec.shape[2]):
                rec_sec[i, b, p, c] = sec[b, p, c]


#: two instants closer than this (s) are one (a break computed as 6.0 against the grid time 6000 x 1 ms)
SAME_TIME_S = 1e-13
#: a stage on a break is evaluated nudge = max(NUDGE_MIN_S, NUDGE_H3 h^3) inside its own side of it, in time
#: and in state (_rk4). A law switched on a state (the speed law at the driven tilt's delta_a) must see the
#: stage's state on that side: nudge x 0.1 rad/s = 1e-9 rad at 1 ms, against the O(h^3) error of an RK4 stage
#: state (h^3 |d3 tilt/dt3| / 12, about 1e-12 rad at the knee) and 1e-13 rad of round-off (the floor). The
#: nudge costs h x nudge x |df/dt| once per break: O(h^4), so it keeps the order.
NUDGE_MIN_S, NUDGE_H3 = 1e-10, 10.0


@njit(cache=True, _nrt=False)
def next_segment(a, te, breaks, j):
    """The RK4 segment from a toward the step's end te: (b, b is a break, j). A break strictly inside (a, te)
    ends the segment there; breaks[j] is the first break later than a (j advanced past the breaks used)."""
    nb = breaks.shape[0]
    if j < nb and breaks[j] < te - SAME_TIME_S:
        return breaks[j], True, j + 1
    if j < nb and breaks[j] <= te + SAME_TIME_S:
        return te, True, j + 1
    return te, False, j


@njit(cache=True, _nrt=False)
def first_break_after(breaks, t):
    """(index of the first break later than t, whether t is itself a break)."""
    j = 0
    while j < breaks.shape[0] and breaks[j] <= t + SAME_TIME_S:
        j += 1
    return j, j > 0 and breaks[j - 1] >= t - SAME_TIME_S


@njit(cache=True, _nrt=False)
def break_nudge(h):
    """The offset (s) of a stage on a break into its side, for the step h (s)."""
    return max(NUDGE_MIN_S, NUDGE_H3 * h * h * h)


@njit(cache=True, _nrt=False)
def stage_times(a, b, a_break, b_break, nudge):
    """The times of the first and last RK4 stages of the segment [a, b]: moved by nudge into the segment
    where a or b is a break, so that each side of a jump is evaluated with its own law."""
    return a + nudge if a_break else a, b - nudge if b_break else b


#: |z| below which phi3 is summed as its Taylor series sum_n z^n / (n + 3)! (PHI3_SERIES, 15 terms: 5e-17 at
#: |z| = 0.5), phi2 and phi1 then by phi_k = 1/k! + z phi_(k+1); above, the closed forms (their cancellation
#: costs at most eps / |z|^3 ~ 1e-14 there)
PHI_SERIES = 0.5
PHI3_SERIES = tuple(1.0 / math.factorial(n + 3) for n in range(15))


@njit(cache=True, _nrt=False)
def phi3_series(z):
    """phi3(z) by its Taylor series (Horner, constant coefficients: no division)."""
    s = 0.0
    for n in range(len(PHI3_SERIES) - 1, -1, -1):
        s = s * z + PHI3_SERIES[n]
    return s


@njit(cache=True, _nrt=False)
def exponential_weights(lam, h, ex, i):
    """The weights of state i's exponential RK4 step (Cox and Matthews 2002) for the decay rate lam (1/s) over
    h (s), z = lam h: ex[0, i] = (e^{z/2} - 1) / lam (the half-step stages), ex[1, i] = e^z and the weights of
    N_1, N_a + N_b, N_c: h (phi1 - 3 phi2 + 4 phi3), 2 h (phi2 - 2 phi3), h (4 phi3 - phi2), with
    phi1 = (e^z - 1) / z, phi2 = (phi1 - 1) / z, phi3 = (phi2 - 1/2) / z."""
    z = lam * h
    em = math.expm1(0.5 * z)  # e^{z/2} - 1 without cancellation
    e2 = em + 1.0
    ex[0, i] = em / lam
    ex[1, i] = e2 * e2
    if abs(z) < PHI_SERIES:
        p3 = phi3_series(z)
        p2 = 0.5 + z * p3
        p1 = 1.0 + z * p2
    else:
        p1 = em * (e2 + 1.0) / z
        p2 = (p1 - 1.0) / z
        p3 = (p2 - 0.5) / z
    ex[2, i] = h * (p1 - 3.0 * p2 + 4.0 * p3)
    ex[3, i] = 2.0 * h * (p2 - 2.0 * p3)
    ex[4, i] = h * (4.0 * p3 - p2)


@njit(cache=True, _nrt=False, inline="always")  # one call level less in the hot loop
def _rk4(m, w, y, a, b, a_break, b_break, nudge, k1_ready):
    """One RK4 step of y in place over [a, b]; False if the new state is not finite. ``k1_ready``: w.ydot and
    w.decay already hold f(a, y) (the record at a, not a break, evaluated it), so the first stage is not
    evaluated again.

    Classical RK4 for every state whose decay rate (w.decay, written by the section kernels) is 0; for the others
    (the sections' impulsive states, x' = lam x + N) the exponential RK4 of Cox and Matthews (2002, ETDRK4) with
    lam frozen at the step's start (w.decay0) and N = f - lam x explicit:
        a_n = e^{z/2} x + (e^{z/2} - 1)/lam N_1,   b_n = e^{z/2} x + (e^{z/2} - 1)/lam N_a,
        c_n = e^{z/2} a_n + (e^{z/2} - 1)/lam (2 N_b - N_1),
        x_{n+1} = e^z x + h [(phi1 - 3 phi2 + 4 phi3) N_1 + 2 (phi2 - 2 phi3)(N_a + N_b) + (4 phi3 - phi2) N_c]
    (z = lam h; written as a_n = x + (e^{z/2} - 1)/lam (lam x + N_1), ...). It is exact for a constant N, of
    order 4 like RK4 (to which it reduces as lam -> 0), and stable for any lam h <= 0.

    A stage on a break is moved by ``nudge`` into the segment in its state as well as its time, so that a law
    switched on a state (the tilt's delta_a) sees the side it is on: the first stage at (a + nudge,
    y + nudge f(a + nudge, y)) (one more evaluation, once per break), the last at (b - nudge, its state moved
    back by nudge f). Each costs O(h nudge) = O(h^4) once per break.
    """
    ny = y.shape[0]
    h = b - a
    ta, tb = stage_times(a, b, a_break, b_break, nudge)
    L, ex = w.decay0, w.ex
    if not k1_ready:
        rhs(m, w, ta, y)
    for i in range(ny):
        L[i] = w.decay[i]
        if L[i] != 0.0:
            exponential_weights(L[i], h, ex, i)
    if a_break:
        for i in range(ny):
            w.ytmp[i] = y[i] + nudge * w.ydot[i]
        rhs(m, w, ta, w.ytmp)
    for i in range(ny):
        k = w.ydot[i]
        if L[i] == 0.0:
            w.k1[i] = k
            w.ytmp[i] = y[i] + 0.5 * h * k
        else:
            n1 = k - L[i] * (w.ytmp[i] if a_break else y[i])
            w.k1[i] = n1
            w.ya[i] = y[i] + ex[0, i] * (L[i] * y[i] + n1)
            w.ytmp[i] = w.ya[i]
    rhs(m, w, a + 0.5 * h, w.ytmp)
    for i in range(ny):
        k = w.ydot[i]
        if L[i] == 0.0:
            w.k2[i] = k
            w.ytmp[i] = y[i] + 0.5 * h * k
        else:
            n2 = k - L[i] * w.ya[i]
            w.k2[i] = n2
            w.ytmp[i] = y[i] + ex[0, i] * (L[i] * y[i] + n2)
    rhs(m, w, a + 0.5 * h, w.ytmp)
    h4 = tb - a
    for i in range(ny):
        k = w.ydot[i]
        if L[i] == 0.0:
            w.k3[i] = k
            w.ytmp[i] = y[i] + h4 * k
        else:
            n3 = k - L[i] * w.ytmp[i]
            w.k3[i] = n3
            yc = w.ya[i] + ex[0, i] * (L[i] * w.ya[i] + 2.0 * n3 - w.k1[i])
            w.ytmp[i] = yc - nudge * k if b_break else yc
    rhs(m, w, tb, w.ytmp)
    ok = True
    for i in range(ny):
        if L[i] == 0.0:
            y[i] += h / 6.0 * (w.k1[i] + 2.0 * w.k2[i] + 2.0 * w.k3[i] + w.ydot[i])
        else:
            n4 = w.ydot[i] - L[i] * w.ytmp[i]
            y[i] = ex[1, i] * y[i] + ex[2, i] * w.k1[i] + ex[3, i] * (w.k2[i] + w.k3[i]) + ex[4, i] * n4
        if not np.isfinite(y[i]):
            ok = False
    return ok


#: a contact's switch is located to ROOT_TOL x nudge (s): its step ends on the near side of it, within that
#: of the switch (the far side's law is then straddled by less than the nudge that moves the stages into it)
ROOT_TOL, ROOT_ITERATIONS = 1e-3, 60


@njit(cache=True, _nrt=False)
def first_crossing(g0, g1, skip):
    """The first contact function (index) that changes sign from g0 to g1, other than skip; -1 if none."""
    for k in range(g0.shape[0]):
        if k != skip and (g0[k] > 0.0) != (g1[k] > 0.0):
            return k
    return -1


@njit(cache=True, _nrt=False)
def locate_switch(m, w, k, a, b, a_break, nudge, g_lo, g_hi, tol):
    """The time (s) in (a, b] on the near side of contact function k's zero, within tol: the Illinois method
    (regula falsi with the retained end's value halved) on g_k(y(a + tau)), y(a + tau) one RK4 step of length
    tau from w.y0 (the segment's start state). g_lo, g_hi: g_k at a and at b.

    A zero within 2 nudge of a is returned as a itself: the segment's first stage, nudged past a break at a,
    already sees the far side of it (the step over it costs O(h nudge), as every nudge), and a shorter segment
    would put its nudged stages out of order. So the near-simultaneous switches of a mirror image's contacts
    (their zeros apart by round-off) are taken in one segment, as one switch, whatever their order."""
    lo, hi = 0.0, b - a
    last = 0
    if hi <= 2.0 * nudge:
        return a
    for i in range(w.y0.shape[0]):
        w.ytrial[i] = w.y0[i]
    _rk4(m, w, w.ytrial, a, a + 2.0 * nudge, a_break, True, nudge, False)
    contact_functions(m, w.ytrial, w.evt)
    if (w.evt[k] > 0.0) != (g_lo > 0.0):
        return a
    lo, g_lo = 2.0 * nudge, w.evt[k]
    for _ in range(ROOT_ITERATIONS):
        if hi - lo <= tol:
            break
        tau = (lo * g_hi - hi * g_lo) / (g_hi - g_lo)
        if not (lo < tau < hi):
            tau = 0.5 * (lo + hi)
        for i in range(w.y0.shape[0]):
            w.ytrial[i] = w.y0[i]
        _rk4(m, w, w.ytrial, a, a + tau, a_break, True, nudge, False)
        contact_functions(m, w.ytrial, w.evt)
        g = w.evt[k]
        if (g > 0.0) == (g_lo > 0.0):
            lo, g_lo = tau, g
            if last == -1:
                g_hi *= 0.5
            last = -1
        else:
            hi, g_hi = tau, g
            if last == 1:
                g_lo *= 0.5
            last = 1
    return a + lo


@njit(cache=True, _nrt=False, inline="always")
def _segment(m, w, y, a, b, a_break, b_break, nudge, skip, k1_ready):
    """Step y over [a, b], or to the first contact switch inside it (plant.contact_functions, none but skip at
    a): (end time, ok, the switch's function or -1). w.ev0 holds the functions at a; on return w.ev1 at the end.
    k1_ready: w.ydot, w.decay hold f(a, y) (_rk4); the re-steps to a switch evaluate it again."""
    ny = y.shape[0]
    for i in range(ny):
        w.y0[i] = y[i]
    ok = _rk4(m, w, y, a, b, a_break, b_break, nudge, k1_ready)
    contact_functions(m, y, w.ev1)
    k = first_crossing(w.ev0, w.ev1, skip)
    r, k_end = b, -1
    tol = ROOT_TOL * nudge
    for _ in range(w.ev0.shape[0]):  # each pass ends the segment on an earlier switch
        if k < 0 or not ok:
            break
        rk = locate_switch(m, w, k, a, r, a_break, nudge, w.ev0[k], w.ev1[k], tol)
        if rk <= a + SAME_TIME_S:
            break  # on the segment's start (within 2 nudge, locate_switch): stepped over as it is
        r, k_end = rk, k
        for i in range(ny):
            y[i] = w.y0[i]
        ok = _rk4(m, w, y, a, r, a_break, True, nudge, False)
        contact_functions(m, y, w.ev1)
        k = first_crossing(w.ev0, w.ev1, k)  # another switch earlier than this one
    return r, ok, k_end


@njit(cache=True, _nrt=False)  # no reference counting of the model's and work block's arrays at every stage call
def advance(m, w, y, h, n_steps, rec_every, step0, breaks, rec_t, rec_y, rec_diag, rec_sec, rec0):
    """Advance y in place by n_steps RK4 steps from step step0 (time step0 h); record at the global steps that
    are multiples of rec_every. A step containing break times (sorted, s; breaks.py) is split at each, so no
    stage straddles a jump; a step in which a contact function changes sign (a flap stop, the gear) is split at
    its zero, found by re-stepping (_segment), the switch then treated as a break. Returns (steps done, records
    written, status): STATUS_NONFINITE on a non-finite state, STATUS_CHATTER when one step holds more than
    SWITCHES_PER_CONTACT switches per contact function (the state is then part-way through that step).
    """
    nrec = rec0
    nudge = break_nudge(h)
    j, a_break = first_break_after(breaks, step0 * h)
    contact_functions(m, y, w.ev0)
    skip = -1
    for n in range(n_steps):
        t = (step0 + n) * h  # from the global step index: the same times whatever the chunking
        te = (step0 + n + 1) * h
        k1_ready = False
        if (step0 + n) % rec_every == 0 and nrec < rec_t.shape[0]:
            _record(m, w, t, y, nrec, rec_t, rec_y, rec_diag, rec_sec)
            nrec += 1
            k1_ready = not a_break  # the record's f(t, y) is the first stage's, unless it is nudged off a break
        a = t
        ok = True
        switches = 0
        while True:
            j0 = j
            b, b_break, j = next_segment(a, te, breaks, j)
            r, ok_s, skip = _segment(m, w, y, a, b, a_break, b_break, nudge, skip, k1_ready)
            k1_ready = False
            ok = ok_s and ok
            if skip >= 0:  # ended on a contact's switch: the rest of the segment next, the switch a break
                b, b_break, j = r, True, j0
                switches += 1
                if switches > SWITCHES_PER_CONTACT * w.ev0.shape[0]:
                    return n + 1, nrec - rec0, STATUS_CHATTER
            for i in range(w.ev0.shape[0]):
                w.ev0[i] = w.ev1[i]
            a, a_break = b, b_break
            if b == te:
                break
        if not ok:
            return n + 1, nrec - rec0, STATUS_NONFINITE
    return n_steps, nrec - rec0, STATUS_OK


class Simulation:
    """A run in progress: the compiled model, its layout, work block and state, and the records so far.

    ``collective='external'`` makes the plant's inputs u come from ``set_input`` (held until changed)
    instead of the flight controller; ``order`` is the tree's body order (for tests of the layout).
    """

    def __init__(self, aircraft: Aircraft, scenario: Scenario, order: str = "by_blade",
                 collective: str | None = None):
        self.aircraft, self.scenario = aircraft, scenario
        self.model, self.layout = build_model(aircraft, scenario, order=order, collective=collective)
        self.work = make_work(self.model, self.layout.n_diag)
        self.y = initial_state(self.model, self.layout, aircraft, scenario)
        sol = scenario.solver
        self.h = sol.step_s
        self.rec_every = int(round(sol.output_step_s / sol.step_s))
        self.n_steps = int(round(sol.end_time_s / sol.step_s))
        self.breaks = break_times(self.model)
        n_rec = self.n_steps // self.rec_every + 1
        lay = self.layout
        self.rec_t = np.zeros(n_rec)
        self.rec_y = np.zeros((n_rec, lay.n_y))
        self.rec_diag = np.zeros((n_rec, lay.n_diag))
        self.rec_sec = np.zeros((n_rec, lay.n_blades, lay.n_points, 8))
        self.step = 0
        self.n_rec = 0
        self.status = STATUS_OK
        self.wall = 0.0

    @property
    def t(self) -> float:
        return self.step * self.h

    def set_input(self, **u: float) -> None:
        """Set the plant inputs used in 'external' mode, by name: collective, tilt, rotor (accelerations,
        rad/s^2), cyclic_c, cyclic_s (the swashplate's theta1c, theta1s, rad)."""
        from .layout import INPUTS

        for name, value in u.items():
            if name not in INPUTS:
                raise KeyError(f"no input named {name!r}; the plant's inputs are {', '.join(INPUTS)}")
            self.work.u_external[INPUTS.index(name)] = float(value)

    def run_chunk(self, n_steps: int) -> int:
        n_steps = min(n_steps, self.n_steps - self.step)
        t0 = _time.perf_counter()
        done, nrec, status = advance(self.model, self.work, self.y, self.h, n_steps, self.rec_every,
                                     self.step, self.breaks, self.rec_t, self.rec_y, self.rec_diag, self.rec_sec,
                                     self.n_rec)
        self.wall += _time.perf_counter() - t0
        self.step += done
        self.n_rec += nrec
        self.status = status
        return status

    def finish(self) -> None:
        """Record the final state (the step count is a multiple of the output step)."""
        if self.step == self.n_steps and self.n_steps % self.rec_every == 0 and self.n_rec < len(self.rec_t):
            _record(self.model, self.work, self.t, self.y, self.n_rec, self.rec_t, self.rec_y, self.rec_diag,
                    self.rec_sec)
            self.n_rec += 1

    def warm_up(self) -> None:
        """Compile (or load from the on-disk cache) the kernels without advancing the run: a zero-step
        ``advance`` and a ``_record`` into the next record slot, which the first chunk overwrites."""
        advance(self.model, self.work, self.y, self.h, 0, self.rec_every, self.step, self.breaks, self.rec_t,
                self.rec_y, self.rec_diag, self.rec_sec, self.n_rec)
        if self.n_rec < len(self.rec_t):
            _record(self.model, self.work, self.t, self.y.copy(), self.n_rec, self.rec_t, self.rec_y,
                    self.rec_diag, self.rec_sec)

    def replay_to_failure(self, max_steps: int):
        """Re-run from the last record one step at a time to the step where the state went non-finite.
        Returns (last finite state, its time, steps) or None. Diagnosis only: not part of the results."""
        if self.n_rec == 0:
            return None
        i = self.n_rec - 1
        y = self.rec_y[i].copy()
        if not np.all(np.isfinite(y)):
            return None
        w = make_work(self.model, self.layout.n_diag)
        w.u_external[:] = self.work.u_external
        lay = self.layout
        e_t, e_y = np.zeros(0), np.zeros((0, lay.n_y))
        e_d, e_s = np.zeros((0, lay.n_diag)), np.zeros((0, lay.n_blades, lay.n_points, 8))
        prev = y.copy()
        for n in range(max_steps):
            prev[:] = y
            _, _, status = advance(self.model, w, y, self.h, 1, 1, i * self.rec_every + n, self.breaks, e_t, e_y,
                                   e_d, e_s, 0)
            if status != STATUS_OK:
                return prev, float(self.rec_t[i]) + n * self.h, n
        return None

    def records(self, i0: int = 0, i1: int | None = None) -> Records:
        """Records [i0, i1) (copies)."""
        i1 = self.n_rec if i1 is None else i1
        return Records(t=self.rec_t[i0:i1].copy(), y=self.rec_y[i0:i1].copy(), diag=self.rec_diag[i0:i1].copy(),
                       sec=self.rec_sec[i0:i1].copy(), layout=self.layout,
                       meta=dict(wall_time_s=self.wall, step_s=self.h, status=self.status))


def chunk_steps(sim: Simulation, chunk_s: float = 1.0) -> int:
    """Steps in a chunk of about chunk_s simulated seconds, a multiple of the output step (equal chunk_s give
    equal results bit for bit)."""
    return max(sim.rec_every, int(round(chunk_s / sim.h)) // sim.rec_every * sim.rec_every)


def run(sim: Simulation, chunk_s: float = 1.0, progress=None, monitor=None, sink=None, guard=None,
        written: int = 0):
    """Fly a Simulation to its end time in chunks; returns the health Failure that stopped it, or None.

    After every chunk: ``monitor.check(sim, i0, i1, status)`` (health.Monitor), ``sink(records)`` with the new
    records [i0, i1) (up to and including a failing record), ``progress(sim)``. ``guard.critical()``
    (optional context manager) wraps each chunk so that a signal handler can defer an interrupt to the chunk
    boundary and a file is never half-written. Without a monitor a non-finite state stops the run silently.
    """
    critical = guard.critical if guard is not None else contextlib.nullcontext
    chunk = chunk_steps(sim, chunk_s)
    if progress is not None and hasattr(progress, "warming"):
        progress.warming()
    sim.warm_up()
    if progress is not None and hasattr(progress, "start"):
        progress.start()
    failure = None
    while sim.step < sim.n_steps:
        with critical():
            status = sim.run_chunk(chunk)
            if status == STATUS_OK and sim.step == sim.n_steps:
                sim.finish()
            n_keep = sim.n_rec
            if monitor is not None:
                failure = monitor.check(sim, written, sim.n_rec, status)
                if failure is not None and failure.record is not None:
                    n_keep = failure.record + 1
            if sink is not None and n_keep > written:
                sink(sim.records(written, n_keep))
            written = n_keep
        if failure is not None or status != STATUS_OK:
            break
        if progress is not None:
            progress(sim)
    if sim.n_steps == 0:
        sim.finish()
    return failure


def run_records(aircraft: Aircraft, scenario: Scenario, chunk_s: float = 1.0, progress=None, **options) -> Records:
    """The raw records of a run by the same loop, without health checks (test rigs; options: Simulation's)."""
    sim = Simulation(aircraft, scenario, **options)
    run(sim, chunk_s=chunk_s, progress=progress)
    return sim.records()


def simulate(aircraft=None, scenario=None, **options):
    """Fly a scenario and return the results Dataset: ``tiltwing.api.simulate`` (the package API), re-exported
    here where it always lived; the run loop it uses is ``run`` above."""
    from .api import simulate as _simulate

    return _simulate(aircraft, scenario, **options)


def run_attributes(aircraft: Aircraft, scenario: Scenario, rec: Records) -> dict:
    """Global attributes of a results dataset: what was flown and how the run went."""
    from . import __version__
    from .config import dump_toml

    return dict(
        tiltwing_version=__version__, wall_time_s=rec.meta["wall_time_s"], step_s=rec.meta["step_s"],
        status=STATUS_TEXT.get(rec.meta["status"], "failed"),
        complete=int(rec.meta["status"] == STATUS_OK),
        total_mass_kg=aircraft.total_mass_kg, weight_N=aircraft.weight_N, cruise_speed_kt=scenario.cruise_speed_kt,
        aircraft_toml=dump_toml(aircraft), scenario_toml=dump_toml(scenario),
    )
