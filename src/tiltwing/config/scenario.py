"""The scenario: solver settings, the flight (an ordered list of phases, config/phases.py), controller, test rig,
output.

Two forms of the flight: ``[[phases]]`` (any list, config/phases.py), or the fixed sections of the paper's
Table 1 (``[spin_up]``, ``[climb]``, ``[hover]``, ``[conversion]``, ``[cruise]``; the packaged paper_flight.toml),
converted to the list by ``table1_phases``. Either way ``Scenario.flight`` is the list and ``Scenario.segments``
the resolved, checked phases."""

from __future__ import annotations

from typing import Annotated, Any, Literal, Optional

from pydantic import BeforeValidator, PrivateAttr, model_validator

from ._common import (
    DEG,
    EACH_WIND,
    FT,
    G0,
    KT,
    WHY_WIND,
    Bool,
    ConfigModel,
    F,
    Float,
    WindVec3,
    ascending,
    fail,
    length_check,
    si,
)
from .phases import Phase, Segment, segments

#: largest integrator step the model allows, s: 31 steps a revolution at 40 rad/s, the default step (chosen by
#: the convergence study of the mission outputs, docs/performance.md "The step") and the largest divisor of the
#: default output step (10 ms) below the explicit modes' RK4 limits: the flap stops' 8.1 ms and the outer
#: sections' circulatory state xi2's 9.0 ms (measured). The impulsive unsteady-aerodynamic states (time constant
#: about 1 ms) do not limit it: the time loop integrates them exactly (exponential RK4, timeloop.py). The stiff
#: springs and dampers of a given aircraft are bounded against the step by check_compatible (MAX_STEP_X_RATE).
MAX_STEP_S = 5.0e-3

#: shortest integrator step, s: 5000 x finer than the default, already 3e7 steps for the paper's 30 s flight
#: (hours of wall time); much shorter steps lose the time's precision (t + h rounds to t) and overflow the step
#: count (the property test found an OverflowError at 1.6e-28 s).
MIN_STEP_S = 1.0e-6

#: blade loading C_T/sigma of the default thrust limit (docs/control.md: 3.6 x the weight at 40 rad/s)
DEFAULT_CT_OVER_SIGMA_MAX = 0.16

#: relative tolerance of "output step is an integer multiple of the integrator step"
_MULTIPLE_RTOL = 1e-6

AngleList = Annotated[tuple[Float, ...], BeforeValidator(length_check(None, "angles (one per blade)", 0))]
SchedulePoint = Annotated[tuple[Float, Float], BeforeValidator(length_check(2, "numbers [t_s, deg]"))]


class Solver(ConfigModel):
    """Time integration and recording."""

    step_s: Float = F(0.005, "integrator step (RK4); 5 ms is 31 steps a revolution at 40 rad/s, chosen by the "
                      "convergence study (docs/performance.md)", "s",
                      ge=MIN_STEP_S, le=MAX_STEP_S, why="MAX_STEP_S: below the RK4 limits of the flap stops "
                      "(8.1 ms) and of the sections' circulatory states (9 ms)", why_min="MIN_STEP_S: 3e7 steps for a 30 s flight already; shorter steps lose "
                      "the precision of the time", check="stiff springs and dampers resolved (check_compatible)")
    output_step_s: Float = F(0.01, "recording interval; an integer multiple of step_s", "s", gt=0,
                             check=">= step_s, integer multiple of step_s, <= end_time_s")
    end_time_s: Float = F(30.0, "simulated time (the end of the cruise phase)", "s", gt=0, check="<= cruise.end_s")

    @model_validator(mode="after")
    def _check(self) -> Solver:
        problems = []
        ratio = self.output_step_s / self.step_s
        if self.output_step_s < self.step_s:
            problems.append(("output_step_s", self.output_step_s, f">= step_s = {self.step_s:g} s"))
        elif abs(ratio - round(ratio)) > _MULTIPLE_RTOL * ratio:
            problems.append(("output_step_s", self.output_step_s,
                             f"an integer multiple of step_s = {self.step_s:g} s (got {ratio:.6g} steps)"))
        if self.output_step_s > self.end_time_s:
            problems.append(("output_step_s", self.output_step_s, f"<= end_time_s = {self.end_time_s:g} s"))
        if problems:
            raise fail(*problems)
        return self


def _phase_order(model: ConfigModel, *, allow_empty: bool = False) -> None:
    start, end = model.start_s, model.end_s  # type: ignore[attr-defined]
    if end < start or (end == start and not allow_empty):
        op = ">=" if allow_empty else ">"
        raise fail(("end_s", end, f"{op} start_s = {start:g} s"))


class SpinUp(ConfigModel):
    """Phase 1: rotor spin-up from rest (driven rotor speed, a smooth ramp)."""

    start_s: Float = F(1.0, "spin-up start", "s", ge=0)
    end_s: Float = F(5.0, "spin-up end: full rotor speed", "s", gt=0, check="> start_s")
    rotor_speed_rad_s: Float = F(40.0, "rotor speed Omega after spin-up (the paper's 40 rad/s)", "rad/s", gt=0,
                                 check="tip Mach < MAX_TIP_MACH = 0.95")

    @model_validator(mode="after")
    def _check(self) -> SpinUp:
        _phase_order(self)
        return self


class Climb(ConfigModel):
    """Phase 2: vertical climb from the ground to the commanded altitude (smooth desired altitude)."""

    start_s: Float = F(6.0, "climb start: the controller takes over the collective", "s", ge=0,
                       check=">= spin_up.end_s")
    end_s: Float = F(10.0, "time the desired altitude reaches its final value", "s", gt=0, check="> start_s")
    altitude_ft: Float = F(200.0, "commanded altitude above the start (the paper's 200 ft)", "ft", gt=0)

    altitude_m = si("altitude_ft", FT, "m")

    @model_validator(mode="after")
    def _check(self) -> Climb:
        _phase_order(self)
        return self


class Hover(ConfigModel):
    """Phase 3: hover at the commanded altitude."""

    start_s: Float = F(10.0, "hover start", "s", ge=0, check=">= climb.end_s")
    end_s: Float = F(12.0, "hover end", "s", ge=0, check=">= start_s")

    @model_validator(mode="after")
    def _check(self) -> Hover:
        _phase_order(self, allow_empty=True)
        return self


class Conversion(ConfigModel):
    """Phase 4: wing tilt from 0 to tilt_deg at constant rate with smooth ends; altitude hold, then speed."""

    start_s: Float = F(12.0, "conversion start (tilt leaves 0)", "s", ge=0, check=">= hover.end_s")
    end_s: Float = F(26.0, "conversion end (tilt reaches tilt_deg)", "s", gt=0, check="> start_s")
    tilt_deg: Float = F(85.0, "final wing tilt (the paper's 85 deg: a 1/rev flap remains in cruise)", "deg", gt=0,
                        le=180, check="in [wing.tilt_min_deg, wing.tilt_max_deg]")
    altitude_hold_until_deg: Float = F(75.0, "tilt up to which the thrust holds altitude; beyond it, speed "
                                       "(the phase list: controller.altitude_hold_until_deg)", "deg", gt=0,
                                       check="< tilt_deg")
    ramp_blend_s: Float = F(2.0, "duration of each smooth end of the constant-rate tilt", "s", gt=0,
                            check="<= (end_s - start_s)/2")
    knee_s: Optional[Float] = F(21.0, "time the tilt reaches knee_tilt_deg: a faster first segment and a slower "
                                "second one (two constant rates with smooth joins); none = one constant rate", "s",
                                check="in (start_s, end_s)")
    knee_tilt_deg: Float = F(75.0, "tilt at the knee (default: the end of altitude hold)", "deg", gt=0,
                             check="< tilt_deg")

    tilt_rad = si("tilt_deg", DEG, "rad")
    altitude_hold_until_rad = si("altitude_hold_until_deg", DEG, "rad")
    knee_tilt_rad = si("knee_tilt_deg", DEG, "rad")

    @model_validator(mode="after")
    def _check(self) -> Conversion:
        _phase_order(self)
        problems = []
        if self.altitude_hold_until_deg >= self.tilt_deg:
            problems.append(("altitude_hold_until_deg", self.altitude_hold_until_deg,
                             f"< tilt_deg = {self.tilt_deg:g} deg"))
        duration = self.end_s - self.start_s
        if self.knee_s is not None:
            if not self.start_s < self.knee_s < self.end_s:
                problems.append(("knee_s", self.knee_s, f"between start_s = {self.start_s:g} s and end_s = "
                                 f"{self.end_s:g} s"))
            if not 0.0 < self.knee_tilt_deg < self.tilt_deg:
                problems.append(("knee_tilt_deg", self.knee_tilt_deg, f"in (0, tilt_deg = {self.tilt_deg:g}) deg"))
        if 2.0 * self.ramp_blend_s > duration:
            problems.append(("ramp_blend_s", self.ramp_blend_s,
                             f"<= half the conversion time (end_s - start_s)/2 = {duration / 2:g} s"))
        if problems:
            raise fail(*problems)
        return self


class Cruise(ConfigModel):
    """Phase 5: hold the cruise speed. The speed command is rate-limited from the end of the altitude hold."""

    start_s: Float = F(26.0, "cruise start", "s", ge=0, check=">= conversion.end_s")
    end_s: Float = F(30.0, "cruise end (end of the scheduled mission)", "s", gt=0,
                     check="> start_s, >= solver.end_time_s")
    speed_kt: Float = F(200.0, "cruise speed (the paper's 200 knots)", "kt", gt=0,
                        check="helical tip Mach < MAX_TIP_MACH = 0.95")
    max_acceleration_g: Float = F(0.8, "rate limit of the speed command (a step in the command would spike the thrust)", "g",
                                  gt=0)

    speed_m_s = si("speed_kt", KT, "m/s")
    max_acceleration_m_s2 = si("max_acceleration_g", G0, "m/s^2")

    @model_validator(mode="after")
    def _check(self) -> Cruise:
        _phase_order(self)
        return self


class Controller(ConfigModel):
    """Collective law (docs/theory.md section 6.1) and commanded thrust (section 6.2)."""

    tau_s: Float = F(0.08, "time constant tau of the collective law", "s", gt=0)
    gain: Float = F(0.25, "gain K of the collective law", "-", gt=0)
    collective_min_deg: Float = F(-15.0, "lowest collective at 0.75 R", "deg", ge=-90, le=90)
    collective_max_deg: Float = F(50.0, "highest collective at 0.75 R (propeller mode needs ~36-40 deg)", "deg",
                                  ge=-90, le=90, check="> collective_min_deg")
    ground_collective_deg: Float = F(0.0, "collective held until the climb starts", "deg", ge=-90, le=90,
                                     check="in [collective_min_deg, collective_max_deg]")
    altitude_omega_rad_s: Float = F(3.5, "natural frequency of the altitude loop (K_p = w^2)", "rad/s", gt=0)
    altitude_damping: Float = F(1.0, "damping ratio of the altitude loop (K_v = 2 zeta w)", "-", gt=0)
    speed_gain_per_s: Float = F(1.0, "speed-loop gain K_u", "1/s", gt=0)
    altitude_hold_until_deg: Optional[Float] = F(None, "tilt up to which the thrust holds altitude; beyond it "
                                                 "(plus 4 deg of blend), the speed (default 75; the Table 1 form: "
                                                 "conversion.altitude_hold_until_deg)", "deg", gt=0, lt=90)
    thrust_max_N: Optional[Float] = F(None, "thrust command limit (optional; default C_T/sigma = 0.16 at the "
                                      "spin-up rotor speed, see tiltwing.config.thrust_limit_N)", "N", gt=0,
                                      check="> weight (free flight)")

    collective_min_rad = si("collective_min_deg", DEG, "rad")
    collective_max_rad = si("collective_max_deg", DEG, "rad")
    ground_collective_rad = si("ground_collective_deg", DEG, "rad")

    @property
    def altitude_kp_per_s2(self) -> float:
        """K_p = w^2, 1/s^2."""
        return self.altitude_omega_rad_s**2

    @property
    def altitude_kv_per_s(self) -> float:
        """K_v = 2 zeta w, 1/s."""
        return 2.0 * self.altitude_damping * self.altitude_omega_rad_s

    @model_validator(mode="after")
    def _check(self) -> Controller:
        lo, hi = self.collective_min_deg, self.collective_max_deg
        if hi <= lo:
            raise fail(("collective_max_deg", hi, f"> collective_min_deg = {lo:g} deg"))
        if not lo <= self.ground_collective_deg <= hi:
            raise fail(("ground_collective_deg", self.ground_collective_deg,
                        f"within [collective_min_deg, collective_max_deg] = [{lo:g}, {hi:g}] deg"))
        return self


#: largest cyclic pitch, deg: twice a helicopter swashplate's travel (about 10-15 deg)
MAX_CYCLIC_DEG = 30.0
WHY_CYCLIC = "MAX_CYCLIC_DEG: twice a swashplate's travel"


class Rig(ConfigModel):
    """Test rig and overrides: free flight or whirl tower, vacuum, how collective and rotor speed are set."""

    mode: Literal["free", "whirl_tower"] = F("free", "'free' flight, or 'whirl_tower': fuselage and wing clamped")
    vacuum: Bool = F(False, "no aerodynamic loads at all (structural and inertial checks)")
    wind_m_s: Optional[WindVec3] = F(
        None, "wind [X, Y, Z] replacing air.wind_m_s when given (optional)", "m/s", why=WHY_WIND, why_min=WHY_WIND,
        check=EACH_WIND)
    collective: Literal["controller", "fixed", "scheduled"] = F(
        "controller", "collective source: the flight 'controller', a 'fixed' value, or the 'scheduled' table")
    fixed_collective_deg: Float = F(0.0, "collective when collective = 'fixed'", "deg", ge=-90, le=90)
    collective_schedule: tuple[SchedulePoint, ...] = F(
        (), "collective table [[t_s, deg], ...], piecewise linear, times ascending (collective = 'scheduled')",
        "[s, deg]", check="times >= 0 and ascending; >= 2 points when scheduled")
    rotor_speed: Literal["scheduled", "held"] = F(
        "scheduled", "'scheduled': spin-up from rest as in [spin_up]; 'held': spin_up.rotor_speed_rad_s "
        "from t = 0")
    initial_flap_deg: AngleList = F((), "initial flap angle of each blade, one per blade; empty: 0 for every "
                                    "blade (on the droop stop at rest)", "deg",
                                    check="empty or one per blade, in [droop_stop_deg, up_stop_deg]")
    initial_lag_deg: AngleList = F((), "initial lag angle of each blade, one per blade; empty: 0 for every blade",
                                   "deg", check="empty or one per blade, in (-90, 90)")
    controller_enabled: Bool = F(True, "run the flight controller (off: collective stays at the ground setting "
                                 "unless collective is 'fixed' or 'scheduled')")
    theta1c_deg: Float = F(0.0, "swashplate cyclic: theta = theta0 + theta1c cos psi + theta1s sin psi (psi = 0 "
                           "blade aft); lateral cosine term", "deg", ge=-MAX_CYCLIC_DEG, le=MAX_CYCLIC_DEG,
                           why=WHY_CYCLIC, why_min=WHY_CYCLIC)
    theta1s_deg: Float = F(0.0, "swashplate cyclic: longitudinal sine term (negative tilts the disk forward)", "deg",
                           ge=-MAX_CYCLIC_DEG, le=MAX_CYCLIC_DEG, why=WHY_CYCLIC, why_min=WHY_CYCLIC)

    fixed_collective_rad = si("fixed_collective_deg", DEG, "rad")
    collective_schedule_rad = si("collective_schedule", DEG, "[s, rad]")
    initial_flap_rad = si("initial_flap_deg", DEG, "rad")
    initial_lag_rad = si("initial_lag_deg", DEG, "rad")
    theta1c_rad = si("theta1c_deg", DEG, "rad")
    theta1s_rad = si("theta1s_deg", DEG, "rad")

    @model_validator(mode="after")
    def _check(self) -> Rig:
        problems = []
        times = [p[0] for p in self.collective_schedule]
        if self.collective == "scheduled" and len(times) < 2:
            problems.append(("collective_schedule", [list(p) for p in self.collective_schedule],
                             "at least 2 points [[t_s, deg], ...] when collective = 'scheduled'"))
        if not ascending(times):
            problems.append(("collective_schedule", [list(p) for p in self.collective_schedule],
                             "times strictly ascending"))
        if times and times[0] < 0:
            problems.append(("collective_schedule", [list(p) for p in self.collective_schedule], "times >= 0 s"))
        for name in ("initial_flap_deg", "initial_lag_deg"):
            if any(abs(a) >= 90.0 for a in getattr(self, name)):
                problems.append((name, list(getattr(self, name)), "angles within (-90, 90) deg"))
        if problems:
            raise fail(*problems)
        return self


class Output(ConfigModel):
    """Files written by a run."""

    netcdf: Bool = F(True, "write the results as netCDF")
    csv: Bool = F(False, "write the results as CSV")


TABLE1 = ("spin_up", "climb", "hover", "conversion", "cruise")
DEFAULT_HOLD_UNTIL_DEG = 75.0


def table1_phases(spin_up: SpinUp, climb: Climb, hover: Hover, conversion: Conversion, cruise: Cruise
                  ) -> tuple[Phase, ...]:
    """The Table 1 sections as the phase list: spin-up to the climb start (the rotor ramp over spin_up's own
    times), climb, hover from the climb's end to the conversion start (as the schedules flew it), conversion,
    a hold where the conversion ends before the cruise starts, cruise."""
    cv, cr = conversion, cruise
    out = [Phase(kind="spin_up", start_s=spin_up.start_s, end_s=climb.start_s,
                 rotor_speed_rad_s=spin_up.rotor_speed_rad_s, ramp_s=spin_up.end_s - spin_up.start_s),
           Phase(kind="climb", start_s=climb.start_s, end_s=climb.end_s, altitude_ft=climb.altitude_ft)]
    if cv.start_s > climb.end_s:
        out.append(Phase(kind="hover", start_s=climb.end_s, end_s=cv.start_s))
    knee = {} if cv.knee_s is None else dict(knee_s=cv.knee_s, knee_tilt_deg=cv.knee_tilt_deg)
    out.append(Phase(kind="conversion", start_s=cv.start_s, end_s=cv.end_s, tilt_deg=cv.tilt_deg,
                     ramp_blend_s=cv.ramp_blend_s, speed_kt=cr.speed_kt, max_acceleration_g=cr.max_acceleration_g,
                     **knee))
    if cr.start_s > cv.end_s:
        out.append(Phase(kind="hold", start_s=cv.end_s, end_s=cr.start_s))
    out.append(Phase(kind="cruise", start_s=cr.start_s, end_s=cr.end_s, speed_kt=cr.speed_kt))
    return tuple(out)


class Scenario(ConfigModel):
    """A simulation: solver, the flight's phases (a list, or the paper's Table 1 sections), controller, rig,
    output."""

    solver: Solver = F(Solver, "time integration")
    phases: Optional[tuple[Phase, ...]] = F(None, "the flight: an ordered list of [[phases]] (config/phases.py); "
                                            "when given, the Table 1 sections below are left out")
    spin_up: Optional[SpinUp] = F(SpinUp, "Table 1 form, phase 1: rotor spin-up")
    climb: Optional[Climb] = F(Climb, "Table 1 form, phase 2: vertical climb")
    hover: Optional[Hover] = F(Hover, "Table 1 form, phase 3: hover")
    conversion: Optional[Conversion] = F(Conversion, "Table 1 form, phase 4: conversion")
    cruise: Optional[Cruise] = F(Cruise, "Table 1 form, phase 5: cruise")
    controller: Controller = F(Controller, "flight controller")
    rig: Rig = F(Rig, "test rig and overrides")
    output: Output = F(Output, "output files")

    _segments: tuple = PrivateAttr(default=())

    @model_validator(mode="before")
    @classmethod
    def _one_form(cls, data: Any) -> Any:
        if isinstance(data, dict) and data.get("phases") is not None:
            given = [k for k in TABLE1 if data.get(k) is not None]
            if given:
                raise fail(*[(k, data[k], "left out: [[phases]] is given (one form of the flight, not both)")
                             for k in given])
            data = {**data, **{k: None for k in TABLE1}}
        return data

    @property
    def table1(self) -> bool:
        """The flight is written as the paper's Table 1 sections."""
        return self.phases is None

    @property
    def flight(self) -> tuple[Phase, ...]:
        """The phases flown: the list given, or the Table 1 sections converted (table1_phases)."""
        if self.phases is not None:
            return self.phases
        return table1_phases(self.spin_up, self.climb, self.hover, self.conversion, self.cruise)

    @property
    def segments(self) -> tuple[Segment, ...]:
        """The phases resolved and checked (config/phases.segments)."""
        return self._segments

    @property
    def altitude_hold_until_deg(self) -> float:
        """The tilt up to which the thrust holds altitude (deg)."""
        if self.table1:
            return self.conversion.altitude_hold_until_deg
        c = self.controller.altitude_hold_until_deg
        return DEFAULT_HOLD_UNTIL_DEG if c is None else c

    @property
    def rotor_speed_rad_s(self) -> float:
        """The rotor speed of the spin-up (rad/s)."""
        return self.segments[0].omega

    @property
    def max_tilt_deg(self) -> float:
        """The highest tilt the phases ask for (deg; 0 when none tilts)."""
        return max([p.tilt_deg for p in self.flight if p.tilt_deg is not None], default=0.0)

    @property
    def cruise_speed_kt(self) -> float:
        """The highest speed target of the flight (kt)."""
        return max(s.speed for s in self.segments) / KT

    @property
    def end_s(self) -> float:
        """End of the last phase (s)."""
        return self.segments[-1].t1

    @model_validator(mode="after")
    def _check(self) -> Scenario:
        problems = []
        if self.table1:
            missing = [n for n in TABLE1 if getattr(self, n) is None]
            if missing:  # an explicit null: without [[phases]] every Table 1 section is flown
                raise fail(*[(n, None, "a section: [[phases]] is not given, so the Table 1 form needs all of "
                              + ", ".join(TABLE1)) for n in missing])
            chain = tuple((n, getattr(self, n)) for n in TABLE1)
            for (n0, p0), (n1, p1) in zip(chain, chain[1:]):
                if p1.start_s < p0.end_s:
                    problems.append((f"{n1}.start_s", p1.start_s,
                                     f">= {n0}.end_s = {p0.end_s:g} s (phases in order spin_up, climb, hover, "
                                     "conversion, cruise, not overlapping)"))
            c = self.controller.altitude_hold_until_deg
            if c is not None and c != self.conversion.altitude_hold_until_deg:
                problems.append(("controller.altitude_hold_until_deg", c, "left out or equal to "
                                 f"conversion.altitude_hold_until_deg = {self.conversion.altitude_hold_until_deg:g} "
                                 "deg (the Table 1 form sets it there)"))
            if problems:
                raise fail(*problems)
            if self.solver.end_time_s > self.cruise.end_s:
                raise fail(("solver.end_time_s", self.solver.end_time_s,
                            f"<= cruise.end_s = {self.cruise.end_s:g} s (the schedules end with the cruise)"))
        self._segments = tuple(segments(self.flight, self.altitude_hold_until_deg,
                                        self.rig.rotor_speed == "held"))
        if self.solver.end_time_s > self.end_s + 1e-9:
            raise fail(("solver.end_time_s", self.solver.end_time_s,
                        f"<= the end of the last phase, {self.end_s:g} s (the schedules end there)"))
        return self
