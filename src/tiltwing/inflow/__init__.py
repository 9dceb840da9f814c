"""tiltwing.inflow: Pitt-Peters uniform dynamic inflow in dimensional form (see pitt_peters.py, docs/inflow.md)."""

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

__all__ = [
    "M11_CORRECTED",
    "M11_PETERS",
    "apparent_mass",
    "disk_flow_components",
    "hover_induced_velocity",
    "hover_time_constant",
    "inflow_rate",
    "momentum_v0",
]
