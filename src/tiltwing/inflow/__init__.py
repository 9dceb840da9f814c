"""tiltwing.inflow: Pitt-Peters dynamic inflow in dimensional form, uniform (pitt_peters.py, the paper's) and
three-state (three_state.py); docs/inflow.md."""

from .pitt_peters import (
    M11_CORRECTED,
    M11_PETERS,
    apparent_mass,
    disk_flow_components,
    hover_induced_velocity,
    hover_time_constant,
    inflow_rate,
    momentum_v0,
)
from .three_state import M_HARMONIC, SKEW_COUPLING, pitt_peters_gradient, three_state_rate, wake_skew

__all__ = [
    "M11_CORRECTED",
    "M11_PETERS",
    "apparent_mass",
    "disk_flow_components",
    "hover_induced_velocity",
    "hover_time_constant",
    "inflow_rate",
    "momentum_v0",
    "M_HARMONIC",
    "SKEW_COUPLING",
    "pitt_peters_gradient",
    "three_state_rate",
    "wake_skew",
]
