"""tiltwing.control: schedules, speed-command filter, commanded thrust, collective law (docs/control.md)."""

from .collective import (
    advance_ratio,
    CollectiveLaw,
    collective_accel,
    collective_thrust_slope,
    thrust_coefficient,
)
from .command_filter import speed_command_rate
from .guidance import (
    ThrustLaw,
    altitude_gains,
    blend_weight,
    soft_clip,
    thrust_altitude_hold,
    thrust_command,
    thrust_speed_hold,
    thrust_vertical,
)
from .schedules import altitude_command, ramp_constant_rate, smooth_step, spin_up_azimuth

__all__ = [
    "CollectiveLaw",
    "ThrustLaw",
    "advance_ratio",
    "altitude_command",
    "altitude_gains",
    "blend_weight",
    "collective_accel",
    "collective_thrust_slope",
    "ramp_constant_rate",
    "smooth_step",
    "soft_clip",
    "speed_command_rate",
    "spin_up_azimuth",
    "thrust_altitude_hold",
    "thrust_coefficient",
    "thrust_command",
    "thrust_speed_hold",
    "thrust_vertical",
]
