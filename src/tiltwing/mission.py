"""Did the flight do what its scenario asked? The criteria of AIAA 92-0487's Table 1 flight, from the results.

Each criterion compares a measured value with the scenario's target and a tolerance (ft, kt, deg, s):

    lift_off        the aircraft leaves the gear (altitude > 1 cm) after the climb starts, within 0.5 s
    climb_altitude  |altitude - climb.altitude_ft| <= 3 ft over the hover phase (hover.start_s..end_s)
    altitude_hold   |altitude - climb.altitude_ft| <= 20 ft while the tilt is below altitude_hold_until_deg
    final_tilt      |tilt - conversion.tilt_deg| <= 0.01 deg at conversion.end_s
    cruise_speed    |speed - cruise.speed_kt| <= 3 kt at the end of the run (if it reaches cruise.end_s)

A criterion is judged only when the run reached its phase (a 3 s test flight is judged on nothing). The
command line exits with code 4 (EXIT_MISSED) when one is not met, and ``tiltwing.simulate`` raises
``tiltwing.ManoeuvreMissed`` (docs/reliability.md).

Before flying, ``feasibility`` refuses (config.ConfigError, exit code 2) what cannot be flown whatever the
controller does, from the thrust limit T_max (controller.thrust_max_N, or the default C_T/sigma = 0.16 at the
rotor speed), the weight W = m g and the air density:

    lift            T_max > W                                            (explicit or default limit)
    climb           h - 3 ft <= (1/2) a t^2, a = (k T_max - W) / m,      t = hover.start_s - climb.start_s
    cruise          (1/2) rho V^2 f_x <= k T_max                          (fuselage flat-plate drag alone)

with k = THRUST_MARGIN = 1.2 for the transient overshoot of the thrust over its command (the paper's flight:
68.07 kN peak under T_max = 70.6 kN). Drag, download and the wing's lift are left out, so each bound is
optimistic: a refused scenario can never be flown; an accepted one may still miss, which the end-of-run check
reports.

The tolerances are this project's reading of the paper's text ("climbs to 200 ft", "holds altitude through
the first 75 deg", "200 knots"); docs/mission.md shows the flight against them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

HOVER_TOL_FT = 3.0
HOLD_TOL_FT = 20.0
TILT_TOL_DEG = 0.01
SPEED_TOL_KT = 3.0
LIFT_OFF_WINDOW_S = 0.5
LIFT_OFF_ALTITUDE_M = 0.01
THRUST_MARGIN = 1.2  #: thrust over its limited command, bound of the transient overshoot (feasibility)


@dataclass(frozen=True)
class Criterion:
    name: str
    value: float
    target: str
    ok: bool

    def line(self) -> str:
        return f"{'met' if self.ok else 'NOT MET'}: {self.name} = {self.value:.6g} ({self.target})"


def criteria(ds, scenario) -> list[Criterion]:
    """The Table 1 criteria (module docstring) of a results dataset flown with ``scenario``."""
    t = ds.time.values
    alt_ft, tilt = ds.altitude_ft.values, ds.tilt.values
    sc, h = scenario, scenario.climb.altitude_ft
    out = []
    if t[-1] < sc.climb.start_s + LIFT_OFF_WINDOW_S:  # the climb was not reached: nothing to judge yet
        return out
    up = t[np.argmax(ds.altitude.values > LIFT_OFF_ALTITUDE_M)] if np.any(ds.altitude.values > LIFT_OFF_ALTITUDE_M) else np.inf
    out.append(Criterion("lift_off_s", float(up), f"in [{sc.climb.start_s:g}, {sc.climb.start_s + LIFT_OFF_WINDOW_S:g}] s",
                         sc.climb.start_s <= up <= sc.climb.start_s + LIFT_OFF_WINDOW_S))
    hover = (t >= sc.hover.start_s) & (t <= sc.hover.end_s)
    if hover.any():
        dev = float(np.abs(alt_ft[hover] - h).max())
        out.append(Criterion("hover_altitude_error_ft", dev, f"<= {HOVER_TOL_FT:g} ft from {h:g} ft",
                             dev <= HOVER_TOL_FT))
    hold = (t >= sc.conversion.start_s) & (tilt <= sc.conversion.altitude_hold_until_deg)
    if hold.any():
        dev = float(np.abs(alt_ft[hold] - h).max())
        out.append(Criterion("conversion_altitude_error_ft", dev, f"<= {HOLD_TOL_FT:g} ft from {h:g} ft while "
                             f"tilt <= {sc.conversion.altitude_hold_until_deg:g} deg", dev <= HOLD_TOL_FT))
    if t[-1] >= sc.conversion.end_s:
        d = float(np.interp(sc.conversion.end_s, t, tilt))
        out.append(Criterion("tilt_at_conversion_end_deg", d, f"{sc.conversion.tilt_deg:g} +- {TILT_TOL_DEG:g} deg",
                             abs(d - sc.conversion.tilt_deg) <= TILT_TOL_DEG))
    if t[-1] >= sc.cruise.end_s - 1e-9:
        v = float(ds.speed_kt.values[-1])
        out.append(Criterion("final_speed_kt", v, f"{sc.cruise.speed_kt:g} +- {SPEED_TOL_KT:g} kt",
                             abs(v - sc.cruise.speed_kt) <= SPEED_TOL_KT))
    return out


def missed_message(missed: list[Criterion]) -> str:
    return "; ".join(c.line() for c in missed)


def feasibility(aircraft, scenario, aircraft_source: str = "<aircraft>", scenario_source: str = "<scenario>"):
    """Refuse a free flight the thrust limit cannot fly (module docstring): raises config.ConfigError naming the
    field, its value and the bound. Other rigs and collective sources are not checked."""
    from .config import FT, KT, ConfigError, Problem
    from .config.loading import thrust_limit_N

    rig = scenario.rig
    if rig.mode != "free" or rig.collective != "controller" or not rig.controller_enabled:
        return
    m, w = aircraft.total_mass_kg, aircraft.weight_N
    t_max = thrust_limit_N(aircraft, scenario)
    rho = aircraft.air.density_kg_m3
    src = f"{aircraft_source}, {scenario_source}"
    explicit = scenario.controller.thrust_max_N is not None
    what = ("controller.thrust_max_N" if explicit else
            f"the default limit C_T/sigma = 0.16 at spin_up.rotor_speed_rad_s = "
            f"{scenario.spin_up.rotor_speed_rad_s:g} rad/s with air.density_kg_m3 = {rho:g} kg/m^3")
    weight = f"the weight W = {w:.0f} N (total mass {m:.6g} kg, air.gravity_m_s2 = {aircraft.air.gravity_m_s2:g})"
    problems = []
    if t_max <= w:  # an explicit limit below the weight is check_compatible's
        if explicit:
            return
        raise ConfigError([Problem(src, "controller.thrust_max_N", f"a thrust limit above {weight}: {what} gives "
                                   f"T_max = {t_max:.4g} N, so the aircraft cannot leave the ground; lighten it, "
                                   "raise the density or the rotor speed, or set controller.thrust_max_N",
                                   "(default)", kind="compatibility")], "flight (not flyable)")
    a = (THRUST_MARGIN * t_max - w) / m
    window = scenario.hover.start_s - scenario.climb.start_s
    h = scenario.climb.altitude_ft * FT
    reach = 0.5 * a * window ** 2 + HOVER_TOL_FT * FT
    if window > 0 and h > reach:
        problems.append(Problem(src, "climb.altitude_ft", f"<= {reach / FT:.0f} ft: the fastest climb the thrust "
                                f"limit allows ({THRUST_MARGIN:g} T_max = {THRUST_MARGIN * t_max:.4g} N from {what}, "
                                f"against {weight}, no drag) rises {reach / FT:.0f} ft in the {window:g} s from "
                                "climb.start_s to hover.start_s", scenario.climb.altitude_ft, kind="compatibility"))
    f_x = aircraft.fuselage.flat_plate_area_x_m2
    v = scenario.cruise.speed_m_s
    if f_x > 0 and 0.5 * rho * v * v * f_x > THRUST_MARGIN * t_max:
        v_max = (2 * THRUST_MARGIN * t_max / (rho * f_x)) ** 0.5
        problems.append(Problem(src, "cruise.speed_kt", f"<= {v_max / KT:.0f} kt: there the fuselage drag alone "
                                f"(fuselage.flat_plate_area_x_m2 = {f_x:g} m^2) equals {THRUST_MARGIN:g} T_max = "
                                f"{THRUST_MARGIN * t_max:.4g} N", scenario.cruise.speed_kt, kind="compatibility"))
    if problems:
        raise ConfigError(problems, "flight (not flyable)")
