"""tiltwing.aero: airfoil tables, Beddoes-Leishman section, blade element, wing, fuselage (numpy, numba only).

Public API
----------
tables:        AirfoilTable, TableError, load_csv, load_c81, write_c81, naca0012, flat_plate_cm, table_lookup
airfoil:       Airfoil, airfoil_model, load_airfoil, check_airfoil, fit_bl_constants, bl_fit_report, lift_slope,
               AirfoilTableError, PACKAGED_AIRFOILS
bl_constants:  bl_table, make_bl_table, bl_at_mach, DEFAULT_TIME_CONSTANT_FACTOR, C_NA0_NACA0012
section:       section_loads, section_state_coefficients, effective_angle, SectionOptions
blade_element: gauss_points, blade_element_loads, RotorSections, BladeKinematics, BladeAir, BladeLoads
wing:          wing_loads
fuselage:      fuselage_drag
driver:        run_section, run_section_uv, harmonic_pitch, SectionHistory, HarmonicPitch

Equations, sources and sign conventions: docs/aerodynamics.md and each module's docstring.  SI units inside.
Importing compiles nothing; the kernels compile (or load from Numba's on-disk cache) on first call.
"""

from .airfoil import (
    PACKAGED_AIRFOILS, Airfoil, AirfoilTableError, airfoil_model, bl_fit_report, check_airfoil, fit_bl_constants,
    lift_slope, load_airfoil,
)
from .bl_constants import C_NA0_NACA0012, DEFAULT_TIME_CONSTANT_FACTOR, bl_at_mach, bl_table, make_bl_table
from .blade_element import BladeAir, BladeKinematics, BladeLoads, RotorSections, blade_element_loads, gauss_points
from .driver import HarmonicPitch, SectionHistory, harmonic_pitch, run_section, run_section_uv
from .fuselage import fuselage_drag
from .section import (
    DEFAULT_BLEND_HI, DEFAULT_BLEND_LO, DEFAULT_FADE_SPEED, DEFAULT_SECTION_OPTIONS, SectionOptions,
    effective_angle, section_loads, section_state_coefficients,
)
from .tables import AirfoilTable, TableError, flat_plate_cm, load_c81, load_csv, naca0012, table_lookup, write_c81
from .wing import wing_loads

__all__ = [
    "AirfoilTable", "TableError", "load_csv", "load_c81", "write_c81", "naca0012", "flat_plate_cm", "table_lookup",
    "Airfoil", "AirfoilTableError", "PACKAGED_AIRFOILS", "airfoil_model", "load_airfoil", "check_airfoil",
    "fit_bl_constants", "bl_fit_report", "lift_slope",
    "bl_table", "make_bl_table", "bl_at_mach", "DEFAULT_TIME_CONSTANT_FACTOR", "C_NA0_NACA0012",
    "section_loads", "section_state_coefficients", "effective_angle", "SectionOptions", "DEFAULT_SECTION_OPTIONS",
    "DEFAULT_FADE_SPEED", "DEFAULT_BLEND_LO", "DEFAULT_BLEND_HI",
    "gauss_points", "blade_element_loads", "RotorSections", "BladeKinematics", "BladeLoads", "wing_loads",
    "fuselage_drag", "run_section", "run_section_uv", "harmonic_pitch", "SectionHistory", "HarmonicPitch",
]
