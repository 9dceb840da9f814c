"""Numerical health of a run, checked by the run loop at every chunk boundary (docs/reliability.md).

The compiled ``advance`` stops on a non-finite state (status 1). After each chunk the ``Monitor`` scans the
records the chunk wrote (every output step, not only the boundary state) for

failures (the run stops, exit code 3 in the CLI):
  - a non-finite value in the state, the diagnostics or the section records;
  - driving-constraint drift (tilt_drift, azimuth_drift, pitch_drift of the dataset) beyond ``drift_rad``;
  - a blade beyond its droop or up stop by more than ``flap_margin_deg``;
  - the fuselage below its static position on the gear by more than ``ground_margin_m`` (through the ground);

warnings (the run goes on; each names when and how long):
  - the collective held at a limit by the controller (diagnostic ``coll_limit`` nonzero);
  - the thrust command held at its limit (``thrust_cmd`` equal to T_min or T_max).

The checks use the same formulas as results.build_dataset, so a failure names a quantity one can look up in
the results file, at a time one can find there (the file holds the data up to and including that record).

Also here: ``preflight`` (the run size, before anything is allocated) and ``fly``, the run loop of the CLI
(chunks, health checks, streaming to a results.ResultsWriter, deferred signals).
"""

from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass, field

import numpy as np

from .assembly import COLL_CONTROLLER, DIAG_NAMES, D, N_DIAG, flight_phase
from .results import PHASES  # names of the assembly.flight_phase codes

RAD2DEG = 180.0 / math.pi


@dataclass(frozen=True)
class Limits:
    """Thresholds of the health checks."""

    drift_rad: float = 1e-8  #: driving-constraint drift (tilt, azimuth, pitch of each blade from blade 0)
    flap_margin_deg: float = 2.0  #: how far beyond a flap stop a blade may go
    ground_margin_m: float = 0.2  #: how far below its static position on the gear the fuselage may go
    warning_gap_s: float = 0.05  #: limit episodes closer than this are reported as one
    max_reported: int = 5  #: episodes of one kind reported as they happen (all are kept in the results file)


@dataclass(frozen=True)
class Failure:
    """Why a run stopped: when, in which phase, which quantity, its value and the limit it broke."""

    time_s: float
    phase: str
    quantity: str
    value: float
    limit: str
    detail: str
    record: int | None = None  #: index of the failing record; None when the state after the last record failed

    def message(self) -> str:
        return f"at t = {self.time_s:.3f} s (phase {self.phase}): {self.quantity}: {self.detail}"

    def attrs(self) -> dict:
        return dict(failure_time_s=float(self.time_s), failure_phase=self.phase, failure_quantity=self.quantity,
                    failure_value=float(self.value) if np.isfinite(self.value) else str(self.value),
                    failure_limit=self.limit)


@dataclass
class HealthWarning:
    """A limit held for a while: ``kind`` (collective_upper, collective_lower, thrust_upper, thrust_lower)."""

    kind: str
    what: str
    start_s: float
    end_s: float
    phase: str
    open_at_end: bool = False

    @property
    def duration_s(self) -> float:
        return self.end_s - self.start_s

    def message(self) -> str:
        tail = " (still held when the run stopped)" if self.open_at_end else ""
        return (f"{self.what} from t = {self.start_s:.2f} s to {self.end_s:.2f} s ({self.duration_s:.2f} s, "
                f"phase {self.phase}){tail}")


def phase_name(code: float) -> str:
    i = int(code) if np.isfinite(code) else -1
    return PHASES[i] if 0 <= i < len(PHASES) else f"unknown ({code})"


def state_names(info) -> list[str]:
    """A readable name for every component of the state vector y (layout of timeloop.py)."""
    q = list(info.coordinates)
    names = q + [f"{c}_dot" for c in q]
    for k in range(info.n_blades):
        for j in range(info.n_points):
            names += [f"aero state {s} of blade {k} at point {j}" for s in range(4)]
    names += ["induced velocity v0", "speed command U_c", "speed command rate U_c_dot"]
    return names


class _Episode:
    """Track one warning condition across chunks: consecutive records (gaps < gap_s merged)."""

    def __init__(self, kind: str, what: str, gap: float, dt: float):
        self.kind, self.what, self.gap, self.dt = kind, what, gap, dt
        self.start: float | None = None
        self.last = 0.0
        self.phase = ""

    def feed(self, t: np.ndarray, cond: np.ndarray, phase: np.ndarray) -> list[HealthWarning]:
        out = []
        for i in np.flatnonzero(cond):
            ti = float(t[i])
            if self.start is not None and ti - self.last > self.gap + 0.5 * self.dt:
                out.append(self._close())
            if self.start is None:
                self.start, self.phase = ti, phase_name(phase[i])
            self.last = ti
        if self.start is not None and len(t) and float(t[-1]) - self.last > self.gap + 0.5 * self.dt:
            out.append(self._close())
        return out

    def _close(self, open_at_end: bool = False) -> HealthWarning:
        w = HealthWarning(self.kind, self.what, self.start, self.last + self.dt, self.phase, open_at_end)
        self.start = None
        return w

    def finish(self) -> list[HealthWarning]:
        return [self._close(open_at_end=True)] if self.start is not None else []


@dataclass
class Monitor:
    """Health checks of a Simulation; ``check`` after every chunk, ``finish`` at the end of the run.

    ``on_warning`` (optional) is called with the message of each HealthWarning as soon as its episode ends
    (the first ``limits.max_reported`` of each kind; ``warnings`` keeps them all).
    """

    params: object
    info: object
    output_step_s: float
    limits: Limits = field(default_factory=Limits)
    on_warning: object = None
    warnings: list = field(default_factory=list)

    def __post_init__(self):
        p, lim = self.params, self.limits
        dt, gap = self.output_step_s, self.limits.warning_gap_s
        self._names = state_names(self.info)
        m = math.radians(lim.flap_margin_deg)
        self._beta_lo, self._beta_hi = p.beta_droop - m, p.beta_up + m
        self._z_lo = self.info.static_z - lim.ground_margin_m
        self._episodes = [
            _Episode("collective_upper", f"collective held at its upper limit (controller.collective_max_deg = "
                     f"{p.theta_max * RAD2DEG:g} deg)", gap, dt),
            _Episode("collective_lower", f"collective held at its lower limit (controller.collective_min_deg = "
                     f"{p.theta_min * RAD2DEG:g} deg)", gap, dt),
            _Episode("thrust_upper", f"thrust command held at its upper limit T_max = {p.T_max:.0f} N", gap, dt),
            _Episode("thrust_lower", f"thrust command held at its lower limit T_min = {p.T_min:.0f} N", gap, dt),
        ]

    # ---- failures -------------------------------------------------------------------------------------
    def _replay(self, sim, max_steps: int):
        """Re-run from the last record, one step at a time, to the step where the state went non-finite.
        Returns (last finite state, its time, steps) or None. Diagnosis only: not part of the results."""
        from .assembly import make_work
        from .timeloop import advance

        if sim.n_rec == 0:
            return None
        i = sim.n_rec - 1
        y = sim.rec_y[i].copy()
        t0 = float(sim.rec_t[i])
        step_rec = i * sim.rec_every  # global step index of that record
        if not np.all(np.isfinite(y)):
            return None
        p, info = self.params, self.info
        w = make_work(p)
        e_t, e_y = np.zeros(0), np.zeros((0, info.n_y))
        e_d, e_s = np.zeros((0, sim.rec_diag.shape[1])), np.zeros((0, info.n_blades, info.n_points, 8))
        prev = y.copy()
        for n in range(max_steps):
            prev[:] = y
            _, _, status = advance(p, w, y, sim.h, 1, 1, step_rec + n, e_t, e_y, e_d, e_s, 0)
            if status != 0:
                return prev, t0 + n * sim.h, n
        return None

    def _nonfinite_state(self, sim) -> Failure:
        bad = np.flatnonzero(~np.isfinite(sim.y))
        names = [self._names[i] for i in bad[:4]]
        more = f" and {len(bad) - 4} more" if len(bad) > 4 else ""
        t = sim.t
        phase = phase_name(flight_phase.py_func(self.params, t))
        detail = (f"non-finite state after the step to this time ({len(bad)} of {len(sim.y)} components: "
                  f"{', '.join(names)}{more})")
        quantity, value = "state", float("nan")
        r = None
        try:
            r = self._replay(sim, max_steps=4 * sim.rec_every + 4)
        except Exception:  # the diagnosis must never hide the failure itself
            r = None
        if r is not None:
            prev, t_prev, n = r
            y0 = sim.rec_y[sim.n_rec - 1]
            growth = np.abs(prev) / (np.abs(y0) + 1e-6)
            j = int(np.argmax(growth))
            quantity, value = self._names[j], float(prev[j])
            detail += (f"; fastest growth: {quantity} from {y0[j]:.4g} at t = {sim.rec_t[sim.n_rec - 1]:.3f} s "
                       f"to {prev[j]:.4g} at t = {t_prev:.3f} s ({n} steps)")
        if sim.n_rec:
            detail += f"; last finite record at t = {sim.rec_t[sim.n_rec - 1]:.3f} s"
        return Failure(t, phase, quantity, value, "finite", detail)

    def _scan(self, sim, i0: int, i1: int) -> Failure | None:
        """The first failing record in [i0, i1), or None."""
        if i1 <= i0:
            return None
        nq, nb = self.info.n_q, self.info.n_blades
        t = sim.rec_t[i0:i1]
        y = sim.rec_y[i0:i1]
        g = sim.rec_diag[i0:i1]
        q = y[:, :nq]
        beta = q[:, 4:4 + 3 * nb:3]
        theta = q[:, 5:5 + 3 * nb:3]
        lim = self.limits
        checks = []  # (first index, Failure builder)

        def first(mask):
            idx = np.flatnonzero(mask)
            return int(idx[0]) if idx.size else None

        # non-finite records
        bad_y = ~np.isfinite(y)
        bad_g = ~np.isfinite(g)
        bad_s = ~np.isfinite(sim.rec_sec[i0:i1]).reshape(i1 - i0, -1)
        i = first(bad_y.any(1) | bad_g.any(1) | bad_s.any(1))
        if i is not None:
            def nonfinite(i=i):
                if bad_y[i].any():
                    what = [self._names[j] for j in np.flatnonzero(bad_y[i])[:4]]
                elif bad_g[i].any():
                    js = np.flatnonzero(bad_g[i])[:4]
                    what = [DIAG_NAMES[j] if j < N_DIAG else f"pitch_link_moment[{j - N_DIAG}]" for j in js]
                else:
                    what = ["section records"]
                return "record", float("nan"), "finite", f"non-finite value of {', '.join(what)}"
            checks.append((i, nonfinite))
        with np.errstate(invalid="ignore"):
            drifts = [("tilt_drift", np.abs(q[:, 2] - g[:, D["delta_sched"]]), "wing tilt"),
                      ("azimuth_drift", np.abs(q[:, 3] - g[:, D["psi_sched"]]), "rotor azimuth")]
            for k in range(1, nb):
                drifts.append((f"pitch_drift[blade {k}]", np.abs(theta[:, k] - theta[:, 0]), f"pitch of blade {k}"))
            for name, a, what in drifts:
                i = first(a > lim.drift_rad)
                if i is not None:
                    checks.append((i, lambda i=i, a=a, name=name, what=what: (
                        name, float(a[i]), f"{lim.drift_rad:g} rad",
                        f"driving-constraint drift of the {what} = {a[i]:.3g} rad exceeds {lim.drift_rad:g} rad")))
            p = self.params
            for k in range(nb):
                b = beta[:, k]
                i = first(b < self._beta_lo)
                if i is not None:
                    checks.append((i, lambda i=i, b=b, k=k: (
                        f"flap[blade {k}]", float(b[i] * RAD2DEG), f"droop stop - {lim.flap_margin_deg:g} deg",
                        f"blade {k} flap = {b[i] * RAD2DEG:.2f} deg is {(p.beta_droop - b[i]) * RAD2DEG:.2f} deg "
                        f"below its droop stop rotor.droop_stop_deg = {p.beta_droop * RAD2DEG:g} deg "
                        f"(limit {lim.flap_margin_deg:g} deg beyond the stop)")))
                i = first(b > self._beta_hi)
                if i is not None:
                    checks.append((i, lambda i=i, b=b, k=k: (
                        f"flap[blade {k}]", float(b[i] * RAD2DEG), f"up stop + {lim.flap_margin_deg:g} deg",
                        f"blade {k} flap = {b[i] * RAD2DEG:.2f} deg is {(b[i] - p.beta_up) * RAD2DEG:.2f} deg "
                        f"above its up stop rotor.up_stop_deg = {p.beta_up * RAD2DEG:g} deg "
                        f"(limit {lim.flap_margin_deg:g} deg beyond the stop)")))
            z = q[:, 1]
            i = first(z < self._z_lo)
            if i is not None:
                sz = self.info.static_z
                checks.append((i, lambda i=i: (
                    "altitude", float(z[i] - sz), f"-{lim.ground_margin_m:g} m",
                    f"fuselage through the ground: altitude = {z[i] - sz:.3f} m, {sz - z[i]:.3f} m below its static "
                    f"position on the gear (limit {lim.ground_margin_m:g} m)")))
        if not checks:
            return None
        i, build = min(checks, key=lambda c: c[0])
        quantity, value, limit, detail = build()
        return Failure(float(t[i]), phase_name(g[i, D["phase"]]), quantity, value, limit, detail, record=i0 + i)

    # ---- warnings ------------------------------------------------------------------------------------
    def _warn(self, sim, i0: int, i1: int) -> None:
        if i1 <= i0:
            return
        t = sim.rec_t[i0:i1]
        g = sim.rec_diag[i0:i1]
        phase = g[:, D["phase"]]
        flag, tc = g[:, D["coll_limit"]], g[:, D["thrust_cmd"]]
        p = self.params
        # the thrust command acts only through the collective controller, from the climb on
        used = (phase >= 1) & (p.coll_mode == COLL_CONTROLLER)
        conds = [flag > 0, flag < 0, used & (tc >= p.T_max), used & (tc <= p.T_min)]
        for ep, c in zip(self._episodes, conds):
            for w in ep.feed(t, c, phase):
                self._emit(w)

    def _emit(self, w: HealthWarning) -> None:
        self.warnings.append(w)
        n = sum(1 for x in self.warnings if x.kind == w.kind)
        if self.on_warning is not None and n <= self.limits.max_reported:
            text = w.message()
            if n == self.limits.max_reported:
                text += f" [further '{w.kind}' episodes not shown; all are in the results file]"
            self.on_warning(text)

    # ---- the run loop's entry points -----------------------------------------------------------------
    def check(self, sim, i0: int, i1: int, status: int) -> Failure | None:
        """Check the records [i0, i1) a chunk wrote and the advance status. Returns the first failure."""
        f = self._scan(sim, i0, i1)
        if f is not None:
            self._warn(sim, i0, f.record + 1)
            return f
        self._warn(sim, i0, i1)
        if status != 0 or not np.all(np.isfinite(sim.y)):
            return self._nonfinite_state(sim)
        return None

    def finish(self) -> list[HealthWarning]:
        """Close the limit episodes still open; returns every warning of the run."""
        for ep in self._episodes:
            for w in ep.finish():
                self._emit(w)
        return self.warnings

    def totals(self) -> dict:
        """kind -> (episodes, total time held, s)."""
        out: dict = {}
        for w in self.warnings:
            n, d = out.get(w.kind, (0, 0.0))
            out[w.kind] = (n + 1, d + w.duration_s)
        return out

    def summary(self, max_lines: int = 200) -> str:
        """The warnings, one a line (for the results file); totals per kind first."""
        lines = [f"{kind}: {n} episode(s), {d:.2f} s in total" for kind, (n, d) in self.totals().items()]
        lines += [w.message() for w in self.warnings[:max_lines]]
        if len(self.warnings) > max_lines:
            lines.append(f"... and {len(self.warnings) - max_lines} more episodes")
        return "\n".join(lines)


# ---------------------------------------------------------------------------------------------------------
# run size, checked before anything runs

MAX_STEPS = 10**9  #: integrator steps of one run (about 10 h of wall time at 40 us a step)
MAX_RECORDS = 10**7  #: records of one run
MAX_RECORD_BYTES = 4 * 2**30  #: memory of the records kept during the run (Simulation preallocates them)


def preflight(aircraft, scenario, scenario_source: str = "<scenario>") -> None:
    """Refuse a run too large to run: too many steps, too many records, too much memory for the records.
    Raises config.ConfigError naming the scenario field, its value and the limit (exit code 2 in the CLI)."""
    from .assembly import state_size
    from .config import ConfigError, Problem

    sol = scenario.solver
    problems = []
    n_steps = sol.end_time_s / sol.step_s
    if not n_steps <= MAX_STEPS:
        problems.append(Problem(scenario_source, "solver.step_s", f">= end_time_s / {MAX_STEPS:.0e} = "
                                f"{sol.end_time_s / MAX_STEPS:.3g} s (at most {MAX_STEPS:.0e} steps a run; got "
                                f"{n_steps:.3g})", sol.step_s))
    n_rec = sol.end_time_s / sol.output_step_s + 1
    nb, npts = aircraft.rotor.blades, aircraft.rotor.gauss_points
    per_rec = 8 * (state_size(nb, npts) + N_DIAG + nb + nb * npts * 8)
    if not n_rec <= MAX_RECORDS:
        problems.append(Problem(scenario_source, "solver.output_step_s", f">= end_time_s / {MAX_RECORDS:.0e} = "
                                f"{sol.end_time_s / MAX_RECORDS:.3g} s (at most {MAX_RECORDS:.0e} records a run; "
                                f"got {n_rec:.3g})", sol.output_step_s))
    elif n_rec * per_rec > MAX_RECORD_BYTES:
        problems.append(Problem(scenario_source, "solver.output_step_s", f">= {sol.end_time_s * per_rec / MAX_RECORD_BYTES:.3g} s: "
                                f"the records would take {n_rec * per_rec / 2**30:.1f} GiB (at most "
                                f"{MAX_RECORD_BYTES / 2**30:.0f} GiB)", sol.output_step_s))
    if problems:
        raise ConfigError(problems, "run size")


# ---------------------------------------------------------------------------------------------------------
# the run loop with health checks and streaming output (used by the CLI)

def chunk_steps(sim, chunk_s: float = 1.0) -> int:
    """Steps in a chunk of about chunk_s simulated seconds, a multiple of the output step: the same formula
    as timeloop.run_records, so that equal chunk_s give equal results bit for bit."""
    return max(sim.rec_every, int(round(chunk_s / sim.h)) // sim.rec_every * sim.rec_every)


def records(sim, i0: int, i1: int):
    """Records [i0, i1) of a Simulation (copies)."""
    from .timeloop import Records

    return Records(t=sim.rec_t[i0:i1].copy(), y=sim.rec_y[i0:i1].copy(), diag=sim.rec_diag[i0:i1].copy(),
                   sec=sim.rec_sec[i0:i1].copy(), info=sim.info,
                   meta=dict(wall_time_s=sim.wall, step_s=sim.h, status=sim.status))


def warm_up(sim) -> None:
    """Compile (or load from the on-disk cache) the kernels without advancing the run: a zero-step
    ``advance`` and a ``_record`` into the next record slot, which the first chunk overwrites. Done before
    the loop so that an interrupt during the compilation is not deferred by a critical section."""
    from .timeloop import _record, advance

    advance(sim.params, sim.work, sim.y, sim.h, 0, sim.rec_every, sim.step, sim.rec_t, sim.rec_y,
            sim.rec_diag, sim.rec_sec, sim.n_rec)
    if sim.n_rec < len(sim.rec_t):
        _record(sim.params, sim.work, sim.t, sim.y.copy(), sim.n_rec, sim.rec_t, sim.rec_y, sim.rec_diag,
                sim.rec_sec)


def fly(sim, chunk_s: float = 1.0, progress=None, monitor: Monitor | None = None, sink=None, guard=None,
        written: int = 0):
    """Fly a Simulation to its end time in chunks; after each chunk check its health and hand the new
    records to ``sink``. Returns the Failure that stopped it, or None.

    The chunks and the calls of the compiled kernels are those of timeloop.run_records for the same chunk_s,
    so the records are the same bit for bit. After every chunk: ``monitor.check(sim, i0, i1, status)``;
    ``sink(records)`` with the records [i0, i1) (up to and including a failing record); ``progress(sim)``.
    ``guard.critical()`` (optional context manager) wraps each chunk -- advance, checks, writing -- so that
    a signal handler can defer an interrupt to the chunk boundary and the file is never half-written.
    Without a monitor a non-finite state stops the run silently (as run_records).
    """
    from .timeloop import STATUS_OK

    critical = guard.critical if guard is not None else contextlib.nullcontext
    chunk = chunk_steps(sim, chunk_s)
    if progress is not None and hasattr(progress, "warming"):
        progress.warming()
    warm_up(sim)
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
                sink(records(sim, written, n_keep))
            written = n_keep
        if failure is not None or status != STATUS_OK:
            break
        if progress is not None:
            progress(sim)
    return failure
