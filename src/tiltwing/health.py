"""Numerical health of a run, checked by the run loop at every chunk boundary (docs/reliability.md).

The compiled ``advance`` stops on a non-finite state (status 1) and on contact chattering (status 2: more
contact switches in one step than the step can resolve, timeloop.SWITCHES_PER_CONTACT per contact function).
After each chunk the ``Monitor`` scans the records the chunk wrote (every output step, not only the boundary
state) for

failures (the run stops, exit code 3 in the CLI):
  - contact chattering (status 2 of the chunk);
  - a non-finite value in the state, the diagnostics or the section records;
  - driving-constraint drift (tilt_drift, azimuth_drift, pitch_drift of the dataset) beyond ``drift_rad``
    (the azimuth of every rotor, the pitch of every blade against its own rotor's first);
  - a blade beyond its droop or up stop by more than ``flap_margin_deg``;
  - the fuselage below its static position on the gear by more than ``ground_margin_m`` (through the ground);

warnings (the run goes on; each names when and how long):
  - the collective held at a limit by the controller (diagnostic ``coll_limit`` nonzero);
  - the thrust command held at its limit (``thrust_cmd`` equal to T_min or T_max).

The checks use the same formulas as results.build_dataset, so a failure names a quantity one can look up in
the results file, at a time one can find there (the file holds the data up to and including that record).

Also here: ``preflight`` (the run size, before anything is allocated). The monitor is a callback of the one
run loop, timeloop.run.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .flight_control import MODE_FLIGHT, PHASES, flight_phase
from .layout import IN, OUT
from .timeloop import STATUS_CHATTER, SWITCHES_PER_CONTACT

D = OUT._asdict()

RAD2DEG = 180.0 / math.pi


@dataclass(frozen=True)
class Limits:
    """Thresholds of the health checks."""

    drift_rad: float = 1e-8  #: driving-constraint drift (tilt, azimuth, pitch of each blade from blade 0)
    #: and, on the azimuth, this much of its value on top: the azimuth grows without bound (9000 rad after 75 s
    #: at 120 rad/s) and its round-off with it (an ulp there is 1.8e-12 rad; measured drift 1e-8 rad then)
    azimuth_drift_rel: float = 1e-11
    #: and the azimuth's limit is multiplied by max(1, (h / drift_step_ref_s)^4) for a step h: the driven azimuth
    #: is integrated open loop from its scheduled acceleration, so the truncation error of the steps around a
    #: located switch (the blades leaving their droop stops at 2.49 s) stays in its speed for the rest of the
    #: flight. Measured at 30 s of the paper's flight: 2.7e-10, 6.8e-9 and 1.9e-7 rad at 1, 2.5 and 5 ms (about
    #: h^4; a speed error of 6.6e-9 rad/s at 5 ms); the limit there is 6e-6 to 1.4e-5 rad.
    drift_step_ref_s: float = 1e-3
    flap_margin_deg: float = 2.0  #: how far beyond a flap stop a blade may go
    ground_margin_m: float = 0.2  #: how far below its static position on the gear the fuselage may go
    warning_gap_s: float = 0.05  #: limit episodes closer than this (or than one output step) are reported as one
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


class _Episode:
    """Track one warning condition across chunks: consecutive records (gaps < gap_s merged)."""

    def __init__(self, kind: str, what: str, gap: float, dt: float):
        # consecutive records always belong to one episode: with a coarse output step (dt > gap) a gap of one
        # output step is no gap (it made one held limit into an episode per record)
        self.kind, self.what, self.gap, self.dt = kind, what, max(gap, dt), dt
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

    model: object  #: assembly.Model
    layout: object  #: layout.Layout
    output_step_s: float
    limits: Limits = field(default_factory=Limits)
    on_warning: object = None
    warnings: list = field(default_factory=list)

    def __post_init__(self):
        s, lim = self.model.structure, self.limits
        coll, law = self.model.control.collective_law, self.model.control.thrust_law
        dt, gap = self.output_step_s, self.limits.warning_gap_s
        self._names = self.layout.state_names()
        m = math.radians(lim.flap_margin_deg)
        self._beta_lo, self._beta_hi = s.beta_droop - m, s.beta_up + m
        self._z_lo = self.layout.static_z - lim.ground_margin_m
        self._episodes = [
            _Episode("collective_upper", f"collective held at its upper limit (controller.collective_max_deg = "
                     f"{coll.theta_max * RAD2DEG:g} deg)", gap, dt),
            _Episode("collective_lower", f"collective held at its lower limit (controller.collective_min_deg = "
                     f"{coll.theta_min * RAD2DEG:g} deg)", gap, dt),
            _Episode("thrust_upper", f"thrust command held at its upper limit T_max = {law.T_max:.0f} N", gap, dt),
            _Episode("thrust_lower", f"thrust command held at its lower limit T_min = {law.T_min:.0f} N", gap, dt),
        ]

    # ---- failures -------------------------------------------------------------------------------------
    def _chattering(self, sim) -> Failure:
        n_contacts = sim.work.ev0.shape[0]
        limit = SWITCHES_PER_CONTACT * n_contacts
        t = sim.t
        phase = phase_name(flight_phase.py_func(self.model.schedule, t))
        detail = (f"the contact laws (flap stops, gear) switched more than {limit} times within one step of "
                  f"{sim.h:g} s ({SWITCHES_PER_CONTACT} per contact function): a contact stiffer than the step "
                  "resolves, chattering; a shorter solver.step_s or a softer stop or gear")
        if sim.n_rec:
            detail += f"; last record at t = {sim.rec_t[sim.n_rec - 1]:.3f} s"
        return Failure(t, phase, "contact_switches", float(limit + 1), f"<= {limit} a step", detail)

    def _nonfinite_state(self, sim) -> Failure:
        bad = np.flatnonzero(~np.isfinite(sim.y))
        names = [self._names[i] for i in bad[:4]]
        more = f" and {len(bad) - 4} more" if len(bad) > 4 else ""
        t = sim.t
        phase = phase_name(flight_phase.py_func(self.model.schedule, t))
        detail = (f"non-finite state after the step to this time ({len(bad)} of {len(sim.y)} components: "
                  f"{', '.join(names)}{more})")
        quantity, value = "state", float("nan")
        r = None
        try:
            r = sim.replay_to_failure(max_steps=4 * sim.rec_every + 4)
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
        lay = self.layout
        ad, nb = lay.addr, lay.n_blades
        t = sim.rec_t[i0:i1]
        y = sim.rec_y[i0:i1]
        g = sim.rec_diag[i0:i1]
        q = y[:, lay.blocks["q"]]
        beta, theta = q[:, ad.flap], q[:, ad.pitch]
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
                    what = [lay.output_names()[j] for j in js]
                else:
                    what = ["section records"]
                return "record", float("nan"), "finite", f"non-finite value of {', '.join(what)}"
            checks.append((i, nonfinite))
        with np.errstate(invalid="ignore"):
            step_factor = max(1.0, (sim.h / lim.drift_step_ref_s) ** 4)
            psi_tol = (lim.drift_rad + lim.azimuth_drift_rel * np.abs(g[:, D["psi_sched"]])) * step_factor
            drifts = [("tilt_drift", np.abs(q[:, ad.tilt] - g[:, D["delta_sched"]]), "wing tilt", lim.drift_rad)]
            drifts += azimuth_drifts(ad, q, g[:, D["psi_sched"]], psi_tol)
            cyclic = self.model.rotor.cyclic_omega > 0.0
            tol = max(lim.drift_rad, CYCLIC_TRACKING_RAD * step_factor) if cyclic else lim.drift_rad
            drifts += pitch_drifts(ad, theta, q, sim.work.u, cyclic, tol)
            for name, a, what, tol in drifts:
                i = first(a > tol)
                if i is not None:
                    t_i = float(np.broadcast_to(tol, a.shape)[i])  # the azimuth's limit grows with it
                    checks.append((i, lambda i=i, a=a, name=name, what=what, t_i=t_i: (
                        name, float(a[i]), f"{t_i:g} rad",
                        f"driving-constraint drift of the {what} = {a[i]:.3g} rad exceeds {t_i:g} rad")))
            p = self.model.structure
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
            z = q[:, ad.z]
            i = first(z < self._z_lo)
            if i is not None:
                sz = lay.static_z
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
        law = self.model.control.thrust_law
        # the thrust command acts only through the collective controller, from the climb on
        used = (phase >= 1) & (self.model.control.mode == MODE_FLIGHT)
        conds = [flag > 0, flag < 0, used & (tc >= law.T_max), used & (tc <= law.T_min)]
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
        if status == STATUS_CHATTER:
            return self._chattering(sim)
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
    from .config import ConfigError, Problem
    from .model import build_layout

    sol = scenario.solver
    problems = []
    n_steps = sol.end_time_s / sol.step_s
    if not n_steps <= MAX_STEPS:
        problems.append(Problem(scenario_source, "solver.step_s", f">= end_time_s / {MAX_STEPS:.0e} = "
                                f"{sol.end_time_s / MAX_STEPS:.3g} s (at most {MAX_STEPS:.0e} steps a run; got "
                                f"{n_steps:.3g})", sol.step_s))
    n_rec = sol.end_time_s / sol.output_step_s + 1
    lay = build_layout(aircraft, scenario)
    per_rec = 8 * (lay.n_y + lay.n_diag + lay.n_blades * lay.n_points * 8)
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


#: rad: how far a blade may stray from the swashplate's cyclic reference at a 1 ms step (the tracking law of
#: plant.cyclic_pitch_drive integrates it with the RK4 step: measured 1e-8 rad at 3 deg of cyclic, 1 ms step;
#: 3.8e-6 rad at 5 ms, about h^4, so it is scaled as the azimuth's limit, Limits.drift_step_ref_s)
CYCLIC_TRACKING_RAD = 1e-6


def azimuth_drifts(ad, q: np.ndarray, psi_sched: np.ndarray, tol) -> list[tuple]:
    """(name, drift (n,), what, tol) of every rotor's azimuth against the one schedule that drives them all
    (the rotors are geared together): ``azimuth_drift`` for the first rotor (the results' variable),
    ``azimuth_drift[rotor r]`` for the others."""
    out = []
    for r, j in enumerate(ad.azimuths):
        name, what = ("azimuth_drift", "rotor azimuth") if r == 0 else (f"azimuth_drift[rotor {r}]",
                                                                         f"azimuth of rotor {r}")
        out.append((name, np.abs(q[:, int(j)] - psi_sched), what, tol))
    return out


def pitch_drifts(ad, theta: np.ndarray, q: np.ndarray, u: np.ndarray, cyclic: bool, tol: float) -> list[tuple]:
    """(name, drift (n,), what, tol) of every blade against its own rotor's first blade, on its rotor's azimuth."""
    out, rb = [], ad.rotor_blade
    for r in range(len(ad.azimuths)):
        b0, b1 = int(rb[r]), int(rb[r + 1])
        spread = pitch_spread(theta[:, b0:b1], q[:, ad.azimuths[r]], u, cyclic)
        for k in range(b0 + 1, b1):
            drift = np.abs(spread[:, k - b0] - spread[:, 0])
            out.append((f"pitch_drift[blade {k}]", drift, f"pitch of blade {k}", tol))
    return out


def pitch_spread(theta: np.ndarray, psi: np.ndarray, u: np.ndarray, cyclic: bool) -> np.ndarray:
    """The blade pitches (n, n_b) less the swashplate's cyclic reference theta1c cos psi_k + theta1s sin psi_k
    (plant.cyclic_pitch_drive) when the cyclic drive is on: what is left of one blade against another is the
    driving constraints' drift."""
    if not cyclic:
        return theta
    nb = theta.shape[1]
    psi_k = psi[:, None] + 2.0 * np.pi * np.arange(nb)[None, :] / nb
    return theta - (u[IN.cyclic_c] * np.cos(psi_k) + u[IN.cyclic_s] * np.sin(psi_k))
