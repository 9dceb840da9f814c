"""Did the flight do what its scenario asked? The criteria of AIAA 92-0487's Table 1 flight, from the results.

Each criterion compares a measured value with the scenario's target and a tolerance (ft, kt, deg, s):

    lift_off        the aircraft leaves the gear (altitude > 1 cm) after the climb starts, within 0.5 s
    climb_altitude  |altitude - climb.altitude_ft| <= 3 ft over the hover phase (hover.start_s..end_s)
    altitude_hold   |altitude - climb.altitude_ft| <= 20 ft while the tilt is below altitude_hold_until_deg
    final_tilt      |tilt - conversion.tilt_deg| <= 0.01 deg at conversion.end_s
    cruise_speed    |speed - cruise.speed_kt| <= 3 kt at the end of the run (if it reaches cruise.end_s)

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
