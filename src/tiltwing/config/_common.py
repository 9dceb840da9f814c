"""Shared building blocks of the configuration models: field helper, strict types, SI properties, checks.

Conventions (see docs/configuration.md):

- Every TOML key that is a quantity ends in its unit (``radius_m``, ``twist_deg``, ``speed_kt``).
- Fields hold the values as written in the file (degrees, feet, knots allowed). For every field whose unit is
  not SI there is a read-only property with the SI suffix instead: ``twist_deg`` -> ``twist_rad``,
  ``altitude_ft`` -> ``altitude_m``, ``speed_kt`` -> ``speed_m_s``, ``max_acceleration_g`` ->
  ``max_acceleration_m_s2``. Fields already in SI (``radius_m``) are used as they are.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Annotated, Any

import numpy as np
from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Field, Strict
from pydantic_core import PydanticCustomError

# ---------------------------------------------------------------------------------------------------------
# unit conversions (exact definitions)
DEG = math.pi / 180.0  #: rad per degree
FT = 0.3048  #: m per international foot
KT = 1852.0 / 3600.0  #: m/s per knot
G0 = 9.80665  #: m/s^2 per standard g (unit of ``max_acceleration_g``)

#: error type used by every check written here; its context carries ``problems``:
#: a list of ``(relative field path or "", value, expectation)``.
CHECK = "config_check"


class ConfigModel(BaseModel):
    """Base of all configuration models: frozen, unknown keys rejected, no NaN/inf."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


# ---------------------------------------------------------------------------------------------------------
# physical bounds of the inputs: generous (far beyond any rotorcraft, never the packaged reference aircraft),
# but finite enough that the explicit model cannot overflow (the property test found 1e300 masses, offsets and
# winds that made the first steps non-finite). Each is the ``why`` of its fields' error messages.

#: heaviest part, kg: 50 x the whole reference aircraft (2000 kg), about twice the heaviest helicopter built
#: (Mi-26, 56 t)
MAX_MASS_KG = 1.0e5
WHY_MASS = "MAX_MASS_KG: 50 x the reference aircraft, twice the heaviest helicopter built"
#: longest length or largest offset, m: 100 x a 10 m rotor diameter (a length of 1e300 m overflows the model)
MAX_LENGTH_M = 1.0e3
WHY_LENGTH = "MAX_LENGTH_M: 100 x the reference rotor diameter"
#: largest area, m^2: (MAX_LENGTH_M)^2
MAX_AREA_M2 = MAX_LENGTH_M**2
WHY_AREA = "MAX_AREA_M2 = MAX_LENGTH_M^2"
#: largest moment of inertia, kg m^2: MAX_MASS_KG at 10 m, 600 x the reference fuselage (17000 kg m^2)
MAX_INERTIA_KG_M2 = 1.0e7
WHY_INERTIA = "MAX_INERTIA_KG_M2: MAX_MASS_KG at 10 m, 600 x the reference fuselage"
#: largest wind component, m/s: above the strongest gust ever measured (113 m/s, Barrow Island 1996)
MAX_WIND_M_S = 150.0
WHY_WIND = "MAX_WIND_M_S: above the strongest gust ever measured, 113 m/s"
EACH_WIND = f"each within +-{MAX_WIND_M_S:g} m/s"
#: strongest gravity, m/s^2: about 10 g (Jupiter's cloud tops: 24.8 m/s^2)
MAX_GRAVITY_M_S2 = 100.0
WHY_GRAVITY = "MAX_GRAVITY_M_S2: about 10 g, 4 x Jupiter's"
#: densest air, kg/m^3: 8 x ISA sea level (air at about 8 bar)
MAX_DENSITY_KG_M3 = 10.0
WHY_DENSITY = "MAX_DENSITY_KG_M3: 8 x ISA sea level"
#: fastest speed of sound, m/s: above hydrogen's at room temperature (1310 m/s), 6 x the air's
MAX_SPEED_OF_SOUND_M_S = 2000.0
WHY_SPEED_OF_SOUND = "MAX_SPEED_OF_SOUND_M_S: above hydrogen's 1310 m/s, 6 x the air's"
#: stiffest spring (N/m or N m/rad): 300 x the reference flap stops, 1.25e4 x the reference gear
MAX_STIFFNESS = 1.0e10
WHY_STIFFNESS = "MAX_STIFFNESS: 300 x the reference flap stops; check_compatible bounds it against solver.step_s"
#: strongest damper (N s/m or N m s/rad): above critical damping of MAX_STIFFNESS on MAX_MASS_KG (6.3e7),
#: 1000 x the reference flap stops
MAX_DAMPING = 1.0e8
WHY_DAMPING = ("MAX_DAMPING: above critical damping of MAX_STIFFNESS on MAX_MASS_KG; check_compatible bounds it "
               "against solver.step_s")

# ---------------------------------------------------------------------------------------------------------
# strict scalar types: no "5" -> 5.0, no true -> 1 coercion (ints are accepted for floats)
Float = Annotated[float, Strict()]
Int = Annotated[int, Strict()]
Bool = Annotated[bool, Strict()]
Str = Annotated[str, Strict()]


def fail(*problems: tuple[str, Any, str]) -> PydanticCustomError:
    """Build the error raised by a check: each problem is (relative field path, value, expectation)."""
    text = "; ".join(f"{p or 'value'} = {v!r}: expected {e}" for p, v, e in problems)
    return PydanticCustomError(CHECK, "{text}", {"text": text, "problems": list(problems)})


def length_check(n: int | None, what: str, min_n: int = 0) -> Callable[[Any], Any]:
    def check(v: Any) -> Any:
        if isinstance(v, (list, tuple)):
            if n is not None and len(v) != n:
                raise fail(("", list(v), f"{n} {what} (got {len(v)})"))
            if len(v) < min_n:
                raise fail(("", list(v), f"at least {min_n} {what} (got {len(v)})"))
        return v

    return check


Vec3 = Annotated[tuple[Float, Float, Float], BeforeValidator(length_check(3, "numbers [x, y, z]"))]


def bounded_vec3(bound: float) -> Any:
    """Vec3 with each component in [-bound, bound] (the error names the component, ``offset_m[2]``)."""
    comp = Annotated[float, Strict(), Field(ge=-bound, le=bound)]
    return Annotated[tuple[comp, comp, comp], BeforeValidator(length_check(3, "numbers [x, y, z]"))]


#: a length vector (offsets) and a wind vector, each component within its bound
LengthVec3 = bounded_vec3(MAX_LENGTH_M)
WindVec3 = bounded_vec3(MAX_WIND_M_S)
#: a row of an inertia tensor: each element within +-MAX_INERTIA_KG_M2
InertiaVec3 = bounded_vec3(MAX_INERTIA_KG_M2)


def _check_inertia(m: tuple[tuple[float, ...], ...]) -> tuple[tuple[float, ...], ...]:
    a = np.array(m, dtype=float)
    scale = max(float(np.max(np.abs(a))), 1e-300)
    if np.max(np.abs(a - a.T)) > 1e-9 * scale:
        raise fail(("", [list(r) for r in m], "a symmetric 3x3 inertia tensor (I[i][j] == I[j][i])"))
    ev = np.linalg.eigvalsh(a)
    if ev[0] <= 0.0:
        raise fail(("", [list(r) for r in m],
                    f"a positive definite inertia tensor (eigenvalues {', '.join(f'{x:.6g}' for x in ev)})"))
    if ev[0] + ev[1] < ev[2] * (1.0 - 1e-9):
        raise fail(("", [list(r) for r in m],
                    "principal moments obeying the triangle inequality I1 + I2 >= I3 of a real body "
                    f"(eigenvalues {', '.join(f'{x:.6g}' for x in ev)})"))
    return m


Mat3 = Annotated[
    tuple[InertiaVec3, InertiaVec3, InertiaVec3],
    BeforeValidator(length_check(3, "rows of 3 numbers (a 3x3 matrix)")),
    AfterValidator(_check_inertia),
]


def _check_principal(v: tuple[float, float, float]) -> tuple[float, float, float]:
    if min(v) <= 0.0:
        raise fail(("", list(v), "three principal moments of inertia > 0 kg m^2"))
    s = sorted(v)
    if s[0] + s[1] < s[2] * (1.0 - 1e-9):
        raise fail(("", list(v), "principal moments obeying the triangle inequality I1 + I2 >= I3 of a real body"))
    return v


Principal3 = Annotated[InertiaVec3, AfterValidator(_check_principal)]


def F(default: Any, text: str, unit: str = "", *, why: str = "", why_min: str = "", check: str = "",
      **limits: Any) -> Any:
    """A field with its default, its meaning ``text``, its ``unit`` and physical ``limits`` (gt, ge, lt, le).

    ``why`` is a reason appended to the error message of an upper limit (le, lt), ``why_min`` that of a lower
    limit (gt, ge); ``check`` describes, for the reference tables, a check the limits do not show (done by a
    validator, or the bounds of each element of a vector).
    """
    desc = f"{text} [{unit}]" if unit else text
    extra = {"unit": unit, "text": text}
    if why:
        extra["why"] = why
    if why_min:
        extra["why_min"] = why_min
    if check:
        extra["check"] = check
    if callable(default) and not isinstance(default, (int, float, str, bool, tuple)):
        return Field(default_factory=default, description=desc, json_schema_extra=extra, **limits)
    return Field(default, description=desc, json_schema_extra=extra, **limits)


class SIProperty(property):
    """Read-only SI view of a field written in another unit (documented in the reference tables)."""

    field: str
    si_unit: str


def si(field: str, factor: float, si_unit: str) -> SIProperty:
    """Property returning ``field`` times ``factor`` (element-wise for sequences; for a table of
    ``[t, value]`` pairs only the values are converted)."""

    def get(self: BaseModel) -> Any:
        v = getattr(self, field)
        if isinstance(v, tuple):
            if v and isinstance(v[0], tuple):
                return tuple((row[0], row[1] * factor) for row in v)
            return tuple(x * factor for x in v)
        return v * factor

    p = SIProperty(get, doc=f"``{field}`` in {si_unit} (SI view).")
    p.field = field
    p.si_unit = si_unit
    return p


def ascending(seq: Sequence[float]) -> bool:
    return all(b > a for a, b in zip(seq, seq[1:]))
