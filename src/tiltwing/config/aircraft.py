"""The aircraft: pydantic models of every part, defaults = the reference aircraft (docs/model.md,
"The reference aircraft").

Frames (docs/architecture.md): fuselage X forward, Y left, Z up. The wing frame is the fuselage frame at
delta = 0 (helicopter mode: shaft along +Z, chord vertical, leading edge up) and turns with the wing about +Y.
Blade frame: e1 radial (out), e2 chordwise toward the leading edge, e3 normal (along the shaft).
"""

from __future__ import annotations

import math
from functools import cached_property
from pathlib import Path
from typing import Annotated, Literal, Optional

from pydantic import AfterValidator, ValidationInfo, model_validator

import numpy as np

from ..aero.airfoil import PACKAGED_AIRFOILS, load_airfoil, packaged_airfoil_path
from ..aero.tables import TableError
from ..multibody.tiltwing_tree import HingeMoments, TiltwingMassGeometry, hinge_moments
from ..multibody.tiltwing_tree import RotorPlace as TreeRotorPlace
from ._common import (
    DEG,
    EACH_WIND,
    G0,
    Bool,
    MAX_AREA_M2,
    MAX_DAMPING,
    MAX_DENSITY_KG_M3,
    MAX_GRAVITY_M_S2,
    MAX_INERTIA_KG_M2,
    MAX_LENGTH_M,
    MAX_MASS_KG,
    MAX_SPEED_OF_SOUND_M_S,
    MAX_STIFFNESS,
    WHY_AREA,
    WHY_DAMPING,
    WHY_DENSITY,
    WHY_GRAVITY,
    WHY_INERTIA,
    WHY_LENGTH,
    WHY_MASS,
    WHY_SPEED_OF_SOUND,
    WHY_STIFFNESS,
    WHY_WIND,
    Bool,
    ConfigModel,
    F,
    Float,
    Int,
    LengthVec3,
    Mat3,
    Principal3,
    Str,
    WindVec3,
    fail,
    si,
)

#: keyword arguments of F for each kind of bounded quantity (upper limit and its reason)
_MASS = dict(le=MAX_MASS_KG, why=WHY_MASS)
_LENGTH = dict(le=MAX_LENGTH_M, why=WHY_LENGTH)
_AREA = dict(le=MAX_AREA_M2, why=WHY_AREA)
_INERTIA = dict(le=MAX_INERTIA_KG_M2, why=WHY_INERTIA)
_STIFFNESS = dict(le=MAX_STIFFNESS, why=WHY_STIFFNESS)
_DAMPING = dict(le=MAX_DAMPING, why=WHY_DAMPING)
#: the reference-table text of the element bounds of vectors and tensors
_EACH_LENGTH = f"each within +-{MAX_LENGTH_M:g} m"
_EACH_INERTIA = f"each element within +-{MAX_INERTIA_KG_M2:g} kg m^2"

#: what the inertia tensor checks require (for the reference tables)
INERTIA_CHECK = "symmetric, positive definite, I1 + I2 >= I3"

#: lift-curve slope used by the Lock number (thin-airfoil theory), 1/rad
LIFT_SLOPE_PER_RAD = 2.0 * math.pi


def airfoil_table_path(airfoil: str) -> Path:
    """The table file an ``airfoil`` value names: a packaged name (``tiltwing.aero.PACKAGED_AIRFOILS``) or an
    (already resolved) file path."""
    if airfoil in PACKAGED_AIRFOILS:
        return packaged_airfoil_path(airfoil)
    return Path(airfoil)


def _resolve_airfoil(v: str, info: ValidationInfo) -> str:
    """Keep a packaged name; resolve a path against the TOML file's folder (context ``base_dir``, else the
    working directory) and store it absolute, so the model no longer depends on where it was read.  The file
    must be a table the section model can use (``tiltwing.aero.load_airfoil``: readable, no negative drag,
    Beddoes-Leishman constants can be fitted); the problem names the file, the line and the reason."""
    if v in PACKAGED_AIRFOILS:
        return v
    base = Path((info.context or {}).get("base_dir") or Path.cwd())
    p = Path(v).expanduser()
    if not p.is_absolute():
        p = base / p
    p = p.resolve()
    if p.is_dir():
        raise fail(("", v, f"an airfoil table file, not a folder ({p} is a folder)"))
    if not p.is_file():
        names = ", ".join(f"'{n}'" for n in PACKAGED_AIRFOILS)
        raise fail(("", v, f"an existing airfoil table file (looked for {p}) or a packaged name: {names}"))
    try:
        load_airfoil(p)
    except TableError as e:
        raise fail(("", v, f"an airfoil table the section model can use ({e})")) from None
    return str(p)


#: an ``airfoil`` value: packaged name kept, path resolved and checked
AirfoilName = Annotated[Str, AfterValidator(_resolve_airfoil)]


class Air(ConfigModel):
    """Ambient air and gravity (ISA sea level)."""

    density_kg_m3: Float = F(1.225, "air density rho; ISA sea level", "kg/m^3", gt=0, le=MAX_DENSITY_KG_M3,
                             why=WHY_DENSITY)
    speed_of_sound_m_s: Float = F(340.3, "speed of sound a; ISA sea level", "m/s", gt=0,
                                  le=MAX_SPEED_OF_SOUND_M_S, why=WHY_SPEED_OF_SOUND)
    gravity_m_s2: Float = F(G0, "gravitational acceleration g (along -Z)", "m/s^2", ge=0, le=MAX_GRAVITY_M_S2,
                            why=WHY_GRAVITY)
    wind_m_s: WindVec3 = F((0.0, 0.0, 0.0), "steady wind velocity [X forward, Y left, Z up] in the inertial frame",
                           "m/s", why=WHY_WIND, why_min=WHY_WIND, check=EACH_WIND)


class Fuselage(ConfigModel):
    """Fuselage body L: translates in X and Z (the paper's); with ``pitch`` it also pitches about its CM."""

    mass_kg: Float = F(1490.0, "fuselage mass: the rest of the 2000 kg total after wing, hub and blades", "kg",
                       gt=0, **_MASS)
    inertia_kg_m2: Mat3 = F(((1100.0, 0.0, 0.0), (0.0, 17000.0, 0.0), (0.0, 0.0, 17000.0)),
                            "inertia tensor about the fuselage centre of mass, fuselage frame (its Y-Y entry "
                            "is the pitch inertia when pitch = true; otherwise only translations are free and it "
                            "does not enter the motion; still positive definite)",
                            "kg m^2", why=WHY_INERTIA, check=f"{INERTIA_CHECK}, {_EACH_INERTIA}")
    flat_plate_area_x_m2: Float = F(1.0, "flat-plate drag area f for flow along X (D = rho/2 |V| V f)", "m^2",
                                    ge=0, **_AREA)
    flat_plate_area_z_m2: Float = F(4.0, "flat-plate drag area f for flow along Z", "m^2", ge=0, **_AREA)
    pitch: Bool = F(False, "the fuselage pitches about its centre of mass (coordinate attitude, nose up; needs a "
                    "[tail]); false: it only translates (the paper's model)")


class Wing(ConfigModel):
    """Tilting wing H, pivoting about the fuselage's Y axis; carries the rotor shaft."""

    mass_kg: Float = F(250.0, "wing mass (with the tilt mechanism)", "kg", gt=0, **_MASS)
    inertia_kg_m2: Mat3 = F(((1366.0, 0.0, 0.0), (0.0, 33.0, 0.0), (0.0, 0.0, 1334.0)),
                            "inertia tensor about the wing centre of mass in the wing frame", "kg m^2",
                            why=WHY_INERTIA, check=f"{INERTIA_CHECK}, {_EACH_INERTIA}")
    pivot_height_m: Float = F(1.2, "height of the tilt pivot above the fuselage centre of mass", "m",
                              ge=-MAX_LENGTH_M, why_min=WHY_LENGTH, **_LENGTH)
    cm_offset_m: LengthVec3 = F((0.0, 0.0, 0.0), "wing centre of mass from the pivot, wing frame [x, y, z]", "m",
                                why=WHY_LENGTH, why_min=WHY_LENGTH, check=_EACH_LENGTH)
    aero_centre_offset_m: LengthVec3 = F((0.0, 0.0, 0.125),
                                         "wing aerodynamic centre (quarter chord) from the pivot, wing frame "
                                         "[x, y, z]", "m", why=WHY_LENGTH, why_min=WHY_LENGTH, check=_EACH_LENGTH)
    area_m2: Float = F(10.0, "wing reference area S (= span x chord)", "m^2", gt=0, **_AREA,
                       check="= span_m x chord_m within 1 %")
    span_m: Float = F(8.0, "wing span b", "m", gt=0, **_LENGTH)
    chord_m: Float = F(1.25, "wing chord c", "m", gt=0, **_LENGTH)
    airfoil: AirfoilName = F("naca0012", "airfoil table: a packaged name (naca0012, naca0012_re2e6, "
                             "naca0012_re5e6) or a CSV path relative to the TOML file",
                             check="packaged name or existing file")
    tilt_min_deg: Float = F(-10.0, "lowest wing tilt the joint allows (0 = helicopter mode)", "deg", ge=-90, le=0)
    tilt_max_deg: Float = F(100.0, "highest wing tilt the joint allows (90 = airplane mode)", "deg", gt=0, le=180)
    slipstream: Bool = F(False, "the rotor's slipstream on the wing (momentum theory, docs/aerodynamics.md); "
                         "false: the wing sees the flight speed only (the paper's model)")
    rotor_station_m: Float = F(0.0, "spanwise station of the rotor hub on the wing, from mid-span (sets the "
                               "immersed fraction of the span with the slipstream radius)", "m",
                               check="within +-span_m / 2")
    dynamic_stall: Bool = F(False, "each wing part an unsteady section (Leishman-Nguyen attached flow with the "
                            "Leishman-Beddoes 1989 separated flow and vortex, the blades' section kernel, 8 states "
                            "per part); off: the static full-circle table (the paper's wing)")

    tilt_min_rad = si("tilt_min_deg", DEG, "rad")
    tilt_max_rad = si("tilt_max_deg", DEG, "rad")

    @property
    def airfoil_path(self) -> Path:
        """The airfoil table file."""
        return airfoil_table_path(self.airfoil)

    @model_validator(mode="after")
    def _check(self) -> Wing:
        if abs(self.area_m2 - self.span_m * self.chord_m) > 0.01 * self.area_m2:
            raise fail(("area_m2", self.area_m2,
                        f"span_m x chord_m = {self.span_m * self.chord_m:.6g} m^2 within 1 % (rectangular wing)"))
        if abs(self.rotor_station_m) > 0.5 * self.span_m:
            raise fail(("rotor_station_m", self.rotor_station_m,
                        f"within +-span_m / 2 = +-{0.5 * self.span_m:g} m (the rotor sits on the wing)"))
        return self


class Hub(ConfigModel):
    """Mast and hub (bodies F, C), turning about the shaft."""

    mass_kg: Float = F(80.0, "hub + mast mass", "kg", gt=0, **_MASS)
    polar_inertia_kg_m2: Float = F(20.0, "hub inertia about the shaft", "kg m^2", gt=0, **_INERTIA,
                                   check="<= 2 x transverse_inertia_kg_m2")
    transverse_inertia_kg_m2: Float = F(10.0, "hub inertia about an axis normal to the shaft through its centre of "
                                        "mass", "kg m^2", gt=0, **_INERTIA)
    distance_from_pivot_m: Float = F(1.6, "hub centre from the tilt pivot along the shaft", "m", gt=0, **_LENGTH)

    @model_validator(mode="after")
    def _check(self) -> Hub:
        if self.polar_inertia_kg_m2 > 2.0 * self.transverse_inertia_kg_m2 * (1.0 + 1e-9):
            raise fail(("polar_inertia_kg_m2", self.polar_inertia_kg_m2,
                        f"<= 2 x transverse_inertia_kg_m2 = {2.0 * self.transverse_inertia_kg_m2:.6g} kg m^2 "
                        "(triangle inequality of a real body)"))
        return self


class Rotor(ConfigModel):
    """Rotor geometry, hinges, structural and aerodynamic model settings."""

    blades: Int = F(4, "number of blades", ge=2, le=12)
    radius_m: Float = F(5.0, "tip radius R", "m", gt=0, **_LENGTH)
    chord_m: Float = F(0.45, "blade chord c (rectangular blade)", "m", gt=0, **_LENGTH)
    root_cutout: Float = F(0.15, "root cut-out as a fraction of R (aerodynamic span from root_cutout*R to R)",
                           "fraction of R", ge=0, lt=1, check="root_cutout x radius_m > lag_hinge_m")
    twist_deg: Float = F(-10.0, "linear twist, root to tip: theta_tw(r) = twist (r/R - 0.75), collective at 0.75 R",
                         "deg", ge=-45, le=45)
    flap_hinge_m: Float = F(0.25, "flap hinge radius e_f (first joint from the hub)", "m", ge=0,
                            check="<= pitch_bearing_m, < radius_m")
    pitch_bearing_m: Float = F(0.30, "pitch bearing radius e_p (second joint)", "m", ge=0,
                               check="in [flap_hinge_m, lag_hinge_m]")
    lag_hinge_m: Float = F(0.35, "lag hinge radius e_l (third joint)", "m", ge=0,
                           check=">= pitch_bearing_m, < root_cutout x radius_m")
    gauss_points: Int = F(8, "Gauss-Legendre points over the aerodynamic span", ge=1, le=64)
    airfoil: AirfoilName = F("naca0012", "blade airfoil table: a packaged name or a CSV path relative to the "
                             "TOML file", check="packaged name or existing file")
    lag_damper_N_m_s_per_rad: Float = F(2500.0, "lag damper at each lag hinge, M = -c zeta_dot", "N m s/rad", ge=0,
                                        **_DAMPING, check="<= I_zeta / solver.step_s")
    lag_spring_N_m_per_rad: Float = F(5.0e4, "lag spring at each lag hinge, M = -k zeta", "N m/rad", ge=0,
                                      **_STIFFNESS, check="<= I_zeta / solver.step_s^2")
    droop_stop_deg: Float = F(-2.0, "droop stop: one-sided spring below this flap angle", "deg", gt=-45, lt=0)
    up_stop_deg: Float = F(25.0, "up stop: one-sided spring above this flap angle", "deg", gt=0, lt=90)
    stop_stiffness_N_m_per_rad: Float = F(3.0e7, "stiffness of the droop and up stops", "N m/rad", gt=0,
                                          **_STIFFNESS, check="<= I_beta / solver.step_s^2")
    stop_damping_N_m_s_per_rad: Float = F(1.0e5, "damping of the droop and up stops (while in contact)",
                                          "N m s/rad", ge=0, **_DAMPING, check="<= I_beta / solver.step_s")
    apparent_mass: Literal["peters", "corrected"] = F("peters", "Pitt-Peters apparent mass M11: 'peters' = "
                                                      "8/(3 pi), 'corrected' = 128/(75 pi)")
    inflow: Literal["uniform", "three_state"] = F("uniform", "inflow model: 'uniform' Pitt-Peters (the paper's), "
                                                  "or 'three_state' Pitt-Peters (v0, v1c, v1s with the wake-skew "
                                                  "coupling; docs/inflow.md)")
    bl_time_constant_factor: Float = F(0.75, "factor on K_a T_I and K_q T_I of the Leishman-Nguyen impulsive "
                                       "states (0.75 as in OpenFAST; 1.0 = the paper's form)", gt=0, le=2)
    low_speed_fade_m_s: Float = F(1.0, "section speed below which the aerodynamic loads fade smoothly to zero",
                                  "m/s", gt=0)
    dynamic_stall: Bool = F(False, "blade sections with the Leishman-Beddoes (1989) separated flow and vortex "
                            "(8 states); off: the paper's four-state model with static Kirchhoff stall")
    blend_start_deg: Float = F(22.0, "|alpha| where the blend from the unsteady model to the static table starts",
                               "deg", gt=0, lt=90)
    blend_end_deg: Float = F(32.0, "|alpha| beyond which only the static full-range table is used", "deg",
                             gt=0, le=90, check="> blend_start_deg")

    twist_rad = si("twist_deg", DEG, "rad")
    droop_stop_rad = si("droop_stop_deg", DEG, "rad")
    up_stop_rad = si("up_stop_deg", DEG, "rad")
    blend_start_rad = si("blend_start_deg", DEG, "rad")
    blend_end_rad = si("blend_end_deg", DEG, "rad")

    @property
    def airfoil_path(self) -> Path:
        """The blade airfoil table file."""
        return airfoil_table_path(self.airfoil)

    @property
    def root_cutout_m(self) -> float:
        """Root cut-out radius, m."""
        return self.root_cutout * self.radius_m

    @property
    def solidity(self) -> float:
        """Rotor solidity sigma = N c / (pi R)."""
        return self.blades * self.chord_m / (math.pi * self.radius_m)

    @property
    def disk_area_m2(self) -> float:
        """Disk area A = pi R^2, m^2."""
        return math.pi * self.radius_m**2

    def tip_speed(self, omega_rad_s: float) -> float:
        """Tip speed Omega R, m/s."""
        return omega_rad_s * self.radius_m

    def twist_at_rad(self, r_m: float) -> float:
        """Built-in twist theta_tw(r) = twist (r/R - 0.75), rad."""
        return self.twist_rad * (r_m / self.radius_m - 0.75)

    @model_validator(mode="after")
    def _check(self) -> Rotor:
        problems = []
        R, rc = self.radius_m, self.root_cutout_m
        hinges = (("flap_hinge_m", self.flap_hinge_m), ("pitch_bearing_m", self.pitch_bearing_m),
                  ("lag_hinge_m", self.lag_hinge_m))
        for name, value in hinges:
            if value >= R:
                problems.append((name, value, f"< radius_m = {R:g} m (hinge inside the blade)"))
        for (n0, v0), (n1, v1) in zip(hinges, hinges[1:]):
            if v1 < v0:
                problems.append((n1, v1, f">= {n0} = {v0:g} m (order flap <= pitch <= lag from the hub)"))
        if not problems and self.lag_hinge_m >= rc:
            problems.append(("lag_hinge_m", self.lag_hinge_m,
                             f"< root cut-out radius root_cutout x radius_m = {rc:g} m (the hinges lie inboard "
                             "of the aerodynamic span)"))
        if self.blend_end_deg <= self.blend_start_deg:
            problems.append(("blend_end_deg", self.blend_end_deg,
                             f"> blend_start_deg = {self.blend_start_deg:g} deg"))
        if problems:
            raise fail(*problems)
        return self


class RotorPlace(ConfigModel):
    """One rotor on the wing ([[rotors]]): its hub's spanwise station, its direction of rotation, its blades.
    Every rotor has the [rotor] blade design, the [hub] and the [blade] masses."""

    station_m: Float = F(0.0, "spanwise station of the hub on the wing, from mid-span (+Y left)", "m",
                         check="within +-wing.span_m / 2; disks apart by >= 2 rotor.radius_m")
    rotation: Literal["ccw", "cw"] = F("ccw", "direction of rotation seen from the shaft's +n (above the disk in "
                                       "helicopter mode): 'ccw' (the paper's) or 'cw' (the mirror image)")
    blades: Optional[Int] = F(None, "number of blades (optional; default rotor.blades)", ge=2, le=12)
    differential: Optional[Float] = F(None, "gain of the differential collective on this rotor's blades "
                                      "(optional; default the sign of station_m: +1 left, -1 right, 0 centre)",
                                      ge=-1, le=1)

    @property
    def spin(self) -> int:
        """+1 counter-clockwise seen from +n, -1 clockwise."""
        return 1 if self.rotation == "ccw" else -1


#: most rotors one aircraft may carry (the Vahana has eight)
MAX_ROTORS = 12


class Blade(ConfigModel):
    """Blade T (rigid, outboard of the lag hinge) and the two links between the hinges."""

    mass_kg: Float = F(40.0, "blade mass, uniform from the lag hinge to the tip", "kg", gt=0, **_MASS)
    cm_radius_m: Optional[Float] = F(None, "blade centre of mass radius on the pitch axis (optional; default "
                                     "(lag_hinge_m + radius_m)/2, a uniform blade)", "m", gt=0,
                                     check="in (rotor.lag_hinge_m, rotor.radius_m)")
    inertia_kg_m2: Optional[Principal3] = F(None, "principal inertia [I_span, I_chord, I_normal] about the blade "
                                            "centre of mass, blade frame (optional; default a uniform slender "
                                            "rod from the lag hinge to the tip, see Aircraft.blade_inertia_kg_m2)",
                                            "kg m^2", why=WHY_INERTIA,
                                            check=f"each > 0 and <= {MAX_INERTIA_KG_M2:g} kg m^2, I1 + I2 >= I3")
    flap_link_mass_kg: Float = F(2.0, "flap link mass (between flap hinge and pitch bearing)", "kg", gt=0, **_MASS)
    pitch_link_mass_kg: Float = F(3.0, "pitch link mass (between pitch bearing and lag hinge)", "kg", gt=0, **_MASS)
    link_inertia_kg_m2: Float = F(0.01, "inertia of each link about any axis through its centre (isotropic)",
                                  "kg m^2", gt=0, **_INERTIA)


class LandingGear(ConfigModel):
    """One-sided spring-damper under the fuselage (Z), with a spring-damper in X while in contact (brakes)."""

    stiffness_z_N_per_m: Float = F(8.0e5, "vertical stiffness", "N/m", gt=0, **_STIFFNESS,
                                   check="<= total mass / solver.step_s^2")
    damping_z_N_s_per_m: Float = F(4.0e4, "vertical damping", "N s/m", ge=0, **_DAMPING,
                                   check="<= total mass / solver.step_s")
    stiffness_x_N_per_m: Float = F(4.0e5, "horizontal stiffness while in contact", "N/m", gt=0, **_STIFFNESS,
                                   check="<= total mass / solver.step_s^2")
    damping_x_N_s_per_m: Float = F(4.0e4, "horizontal damping while in contact", "N s/m", ge=0, **_DAMPING,
                                   check="<= total mass / solver.step_s")
    pitch_arm_m: Float = F(2.0, "with fuselage.pitch: the gear's two contacts lie this far ahead of and behind "
                           "the centre of mass, at its height, each with half the stiffness and damping", "m",
                           gt=0, **_LENGTH)


class Tail(ConfigModel):
    """Horizontal tail with an elevator and a tail rotor behind the fuselage CM (aero/tail.py); used only
    with fuselage.pitch = true. Area 0: no tail surface (the tail rotor alone)."""

    area_m2: Float = F(0.0, "horizontal tail area S_t", "m^2", ge=0, **_AREA)
    arm_m: Float = F(8.0, "tail arm l_t: the tail's aerodynamic centre and the tail rotor behind the fuselage CM",
                     "m", gt=0, **_LENGTH)
    height_m: Float = F(1.0, "height of the tail above the fuselage CM", "m", ge=-MAX_LENGTH_M,
                        why_min=WHY_LENGTH, **_LENGTH)
    lift_slope_per_rad: Float = F(4.0, "tail lift-curve slope a_t (finite span)", "1/rad", gt=0, le=2.0 * math.pi,
                                  why="thin-airfoil theory's 2 pi bounds a finite surface's slope")
    elevator_tau: Float = F(0.5, "elevator effectiveness tau = d alpha / d delta_e (flap theory)", "1", gt=0,
                            le=1, why="a flap cannot turn the flow more than the whole surface")
    incidence_deg: Float = F(0.0, "tail incidence i_t to the fuselage axis", "deg", ge=-15, le=15)
    stall_deg: Float = F(15.0, "tail angle of attack (with the elevator) beyond which its lift stays constant",
                         "deg", gt=0, le=30)
    elevator_max_deg: Float = F(25.0, "elevator travel, each way", "deg", gt=0, le=45)
    rotor_thrust_max_N: Float = F(1.0e4, "tail rotor thrust limit, each way (thrust along the fuselage's Z)", "N",
                                  gt=0, le=1e7, why="a tail rotor of any aircraft this model flies")
    rotor_time_constant_s: Float = F(0.1, "tail rotor thrust lag tau_t (first order)", "s", gt=0, le=10)
    elevator_time_constant_s: Float = F(0.05, "elevator servo lag tau_e (first order)", "s", gt=0, le=10)

    incidence_rad = si("incidence_deg", DEG, "rad")
    stall_rad = si("stall_deg", DEG, "rad")
    elevator_max_rad = si("elevator_max_deg", DEG, "rad")


class PitchControl(ConfigModel):
    """The pitch attitude controller (control/pitch.py): attitude, rate and integral feedback, split between the
    tail rotor (low dynamic pressure) and the elevator (high)."""

    omega_rad_s: Float = F(6.0, "natural frequency w_n of the attitude loop", "rad/s", gt=0, le=20,
                           why="well below the rotor and tail-rotor lag dynamics")
    damping: Float = F(0.8, "damping ratio zeta of the attitude loop", "1", gt=0, le=3)
    integral_per_s3: Float = F(40.0, "integral gain k_i (M_c = -I (w_n^2 e + 2 zeta w_n de/dt + k_i int e))",
                               "1/s^3", ge=0, le=100, check="< 2 damping omega_rad_s^3 (Routh)")
    blend_start_Pa: Float = F(400.0, "tail dynamic pressure where the elevator starts to take over", "Pa", ge=0,
                              le=1e5)
    blend_end_Pa: Float = F(2000.0, "tail dynamic pressure above which the elevator alone trims", "Pa", gt=0,
                            le=1e5, check="> blend_start_Pa")
    attitude_deg: Float = F(0.0, "commanded pitch attitude, nose up", "deg", ge=-30, le=30)

    attitude_rad = si("attitude_deg", DEG, "rad")

    @model_validator(mode="after")
    def _check(self) -> PitchControl:
        problems = []
        if self.blend_end_Pa <= self.blend_start_Pa:
            problems.append(("blend_end_Pa", self.blend_end_Pa, f"> blend_start_Pa = {self.blend_start_Pa:g} Pa"))
        k_max = 2.0 * self.damping * self.omega_rad_s ** 3  # Routh: s^3 + 2 zeta w s^2 + w^2 s + k_i stable
        if self.integral_per_s3 >= k_max:
            problems.append(("integral_per_s3", self.integral_per_s3,
                             f"< 2 damping omega_rad_s^3 = {k_max:.4g} 1/s^3 (Routh: the attitude loop is unstable "
                             "beyond it)"))
        if problems:
            raise fail(*problems)
        return self


#: thickness/chord used for the small section terms of the default blade inertia (NACA 0012)
BLADE_THICKNESS_RATIO = 0.12


class Aircraft(ConfigModel):
    """The whole aircraft. Defaults: the reference aircraft (docs/model.md)."""

    air: Air = F(Air, "ambient air")
    fuselage: Fuselage = F(Fuselage, "fuselage")
    wing: Wing = F(Wing, "tilting wing")
    hub: Hub = F(Hub, "mast and hub")
    rotor: Rotor = F(Rotor, "rotor")
    blade: Blade = F(Blade, "blade and links")
    landing_gear: LandingGear = F(LandingGear, "landing gear")
    tail: Tail = F(Tail, "horizontal tail, elevator and tail rotor (with fuselage.pitch)")
    pitch_control: PitchControl = F(PitchControl, "pitch attitude controller (with fuselage.pitch)")
    rotors: tuple[RotorPlace, ...] = F((), "the rotors along the wing ([[rotors]] tables); none: the paper's "
                                       "single rotor on the wing's centre line", check=f"at most {MAX_ROTORS}")

    @model_validator(mode="after")
    def _check(self) -> Aircraft:
        self._check_rotors()
        cm = self.blade.cm_radius_m
        if cm is not None and not (self.rotor.lag_hinge_m < cm < self.rotor.radius_m):
            raise fail(("blade.cm_radius_m", cm,
                        f"between rotor.lag_hinge_m = {self.rotor.lag_hinge_m:g} m and rotor.radius_m = "
                        f"{self.rotor.radius_m:g} m (the blade lies outboard of the lag hinge)"))
        return self

    def _check_rotors(self) -> None:
        rs, half, D = self.rotors, 0.5 * self.wing.span_m, 2.0 * self.rotor.radius_m
        problems = []
        if len(rs) > MAX_ROTORS:
            problems.append(("rotors", len(rs), f"at most {MAX_ROTORS} rotors"))
        for i, p in enumerate(rs):
            if abs(p.station_m) > half:
                problems.append((f"rotors[{i}].station_m", p.station_m,
                                 f"within +-wing.span_m / 2 = +-{half:g} m (the rotor sits on the wing)"))
            for j in range(i):
                gap = abs(p.station_m - rs[j].station_m)
                if gap < D * (1.0 - 1e-9):
                    problems.append((f"rotors[{i}].station_m", p.station_m,
                                     f"at least 2 rotor.radius_m = {D:g} m from rotors[{j}].station_m = "
                                     f"{rs[j].station_m:g} m (the disks would overlap)"))
        if problems:
            raise fail(*problems)

    # ---- rotors ----------------------------------------------------------------------------------------
    @property
    def rotor_places(self) -> tuple:
        """The tree's RotorPlace per rotor (station m, spin, blades); () = the paper's single rotor."""
        return tuple(TreeRotorPlace(p.station_m, p.spin, p.blades or self.rotor.blades) for p in self.rotors)

    @property
    def n_rotors(self) -> int:
        return max(1, len(self.rotors))

    @property
    def rotor_blade_counts(self) -> tuple[int, ...]:
        """Blades of each rotor."""
        return tuple(p.n_blades for p in self.rotor_places) or (self.rotor.blades,)

    @property
    def rotor_stations_m(self) -> tuple[float, ...]:
        """Spanwise station of each rotor for its slipstream on the wing (the single rotor: wing.rotor_station_m)."""
        return tuple(p.station_m for p in self.rotors) or (self.wing.rotor_station_m,)

    @property
    def rotor_differentials(self) -> tuple[float, ...]:
        """Gain of the differential collective on each rotor (the single rotor: 0)."""
        return tuple(p.differential if p.differential is not None else float(np.sign(p.station_m))
                     for p in self.rotors) or (0.0,)

    # ---- masses ----------------------------------------------------------------------------------------
    @property
    def total_mass_kg(self) -> float:
        """fuselage + wing + per rotor: hub + blades x (blade + flap link + pitch link), kg."""
        b = self.blade
        per_blade = b.mass_kg + b.flap_link_mass_kg + b.pitch_link_mass_kg
        return (self.fuselage.mass_kg + self.wing.mass_kg + self.n_rotors * self.hub.mass_kg
                + sum(self.rotor_blade_counts) * per_blade)

    @property
    def weight_N(self) -> float:
        """total mass x g, N."""
        return self.total_mass_kg * self.air.gravity_m_s2

    @property
    def blade_cm_radius_m(self) -> float:
        """Blade centre of mass radius (given, or the uniform blade's (e_l + R)/2), m."""
        if self.blade.cm_radius_m is not None:
            return self.blade.cm_radius_m
        return 0.5 * (self.rotor.lag_hinge_m + self.rotor.radius_m)

    @property
    def blade_inertia_kg_m2(self) -> tuple[float, float, float]:
        """Principal blade inertia [I_span, I_chord, I_normal] about its centre of mass, kg m^2.

        Default: uniform bar of length L = R - e_l, chord c, thickness t = 0.12 c:
        I_span = m (c^2 + t^2)/12, I_chord = m (L^2 + t^2)/12, I_normal = m (L^2 + c^2)/12.
        """
        if self.blade.inertia_kg_m2 is not None:
            return self.blade.inertia_kg_m2
        m, L, c = self.blade.mass_kg, self.rotor.radius_m - self.rotor.lag_hinge_m, self.rotor.chord_m
        t = BLADE_THICKNESS_RATIO * c
        return (m * (c * c + t * t) / 12.0, m * (L * L + t * t) / 12.0, m * (L * L + c * c) / 12.0)

    @property
    def flap_link_cm_radius_m(self) -> float:
        """Flap link centre, midway between flap hinge and pitch bearing, m."""
        return 0.5 * (self.rotor.flap_hinge_m + self.rotor.pitch_bearing_m)

    @property
    def pitch_link_cm_radius_m(self) -> float:
        """Pitch link centre, midway between pitch bearing and lag hinge, m."""
        return 0.5 * (self.rotor.pitch_bearing_m + self.rotor.lag_hinge_m)

    def mass_geometry(self) -> TiltwingMassGeometry:
        """The plain mass and geometry data the tilt-wing tree is built from (SI)."""
        r, b, w, h = self.rotor, self.blade, self.wing, self.hub
        return TiltwingMassGeometry(
            n_blades=r.blades,
            fuselage_mass=self.fuselage.mass_kg, fuselage_inertia=np.array(self.fuselage.inertia_kg_m2, float),
            wing_mass=w.mass_kg, wing_inertia=np.array(w.inertia_kg_m2, float), wing_cm=tuple(w.cm_offset_m),
            pivot_height=w.pivot_height_m,
            hub_mass=h.mass_kg, hub_polar_inertia=h.polar_inertia_kg_m2,
            hub_transverse_inertia=h.transverse_inertia_kg_m2, hub_distance=h.distance_from_pivot_m,
            flap_hinge=r.flap_hinge_m, pitch_bearing=r.pitch_bearing_m, lag_hinge=r.lag_hinge_m,
            flap_link_mass=b.flap_link_mass_kg, pitch_link_mass=b.pitch_link_mass_kg,
            link_inertia=b.link_inertia_kg_m2, blade_mass=b.mass_kg, blade_cm_radius=self.blade_cm_radius_m,
            blade_inertia=tuple(self.blade_inertia_kg_m2), rotors=self.rotor_places,
            fuselage_pitch=bool(self.fuselage.pitch),
        )

    @property
    def slipstream_distance_m(self) -> float:
        """Distance along the shaft from the rotor disk to the wing's aerodynamic centre, m (wing frame z)."""
        return self.hub.distance_from_pivot_m - self.wing.aero_centre_offset_m[2]

    @cached_property
    def _hinges(self) -> HingeMoments:
        return hinge_moments(self.mass_geometry())

    @property
    def flap_first_moment_kg_m(self) -> float:
        """S_beta: first mass moment of links + blade about the flap hinge, kg m (from the tree)."""
        return float(self._hinges.S_beta)

    @property
    def flap_inertia_kg_m2(self) -> float:
        """I_beta: second mass moment of links + blade about the flap hinge, kg m^2 (from the tree)."""
        return float(self._hinges.I_beta)

    @property
    def lag_first_moment_kg_m(self) -> float:
        """S_zeta: first mass moment of the blade about the lag hinge, kg m (from the tree)."""
        return float(self._hinges.S_zeta)

    @property
    def lag_inertia_kg_m2(self) -> float:
        """I_zeta: blade inertia about the lag hinge, kg m^2 (from the tree)."""
        return float(self._hinges.I_zeta)

    # ---- rotor numbers ---------------------------------------------------------------------------------
    @property
    def solidity(self) -> float:
        """sigma = N c / (pi R)."""
        return self.rotor.solidity

    @property
    def disk_area_m2(self) -> float:
        """pi R^2, m^2."""
        return self.rotor.disk_area_m2

    def tip_speed(self, omega_rad_s: float) -> float:
        """Omega R, m/s."""
        return self.rotor.tip_speed(omega_rad_s)

    @property
    def lock_number(self) -> float:
        """gamma = rho a c R^4 / I_beta with a = 2 pi and I_beta about the flap hinge."""
        r = self.rotor
        return self.air.density_kg_m3 * LIFT_SLOPE_PER_RAD * r.chord_m * r.radius_m**4 / self.flap_inertia_kg_m2

    @property
    def flap_frequency_per_rev(self) -> float:
        """Rotating flap frequency nu_beta = sqrt(1 + e_f S_beta / I_beta), per rev (stops and springs off)."""
        return math.sqrt(1.0 + self.rotor.flap_hinge_m * self.flap_first_moment_kg_m / self.flap_inertia_kg_m2)

    @property
    def lag_frequency_per_rev(self) -> float:
        """Rotating lag frequency nu_zeta = sqrt(e_l S_zeta / I_zeta), per rev (lag spring off)."""
        return math.sqrt(self.rotor.lag_hinge_m * self.lag_first_moment_kg_m / self.lag_inertia_kg_m2)

    def lag_frequency_rad_s(self, omega_rad_s: float) -> float:
        """Rotating lag frequency with the lag spring: w^2 = Omega^2 e_l S_zeta / I_zeta + k_zeta / I_zeta."""
        return math.sqrt((omega_rad_s * self.lag_frequency_per_rev) ** 2
                         + self.rotor.lag_spring_N_m_per_rad / self.lag_inertia_kg_m2)

    def lag_damping_ratio(self, omega_rad_s: float) -> float:
        """Lag damper as a fraction of critical on the rotating lag mode (spring included) at ``omega_rad_s``."""
        w = self.lag_frequency_rad_s(omega_rad_s)
        return self.rotor.lag_damper_N_m_s_per_rad / (2.0 * self.lag_inertia_kg_m2 * w)

    @property
    def stop_frequency_rad_s(self) -> float:
        """Frequency of a blade on a flap stop, sqrt(k_stop / I_beta), rad/s."""
        return math.sqrt(self.rotor.stop_stiffness_N_m_per_rad / self.flap_inertia_kg_m2)

    def thrust_at_N(self, ct_over_sigma: float, omega_rad_s: float) -> float:
        """Thrust of every rotor together at a blade loading C_T/sigma and rotor speed:
        n_r (C_T/sigma) sigma rho A (Omega R)^2, N."""
        return self.n_rotors * (ct_over_sigma * self.solidity * self.air.density_kg_m3 * self.disk_area_m2
                                * self.tip_speed(omega_rad_s) ** 2)
