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
    tuple[Vec3, Vec3, Vec3],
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


Principal3 = Annotated[Vec3, AfterValidator(_check_principal)]


def F(default: Any, text: str, unit: str = "", *, why: str = "", check: str = "", **limits: Any) -> Any:
    """A field with its default, its meaning ``text``, its ``unit`` and physical ``limits`` (gt, ge, lt, le).

    ``why`` is a reason appended to the error message of an upper limit (le, lt); ``check`` describes, for the
    reference tables, a check the limits do not show (done by a validator).
    """
    desc = f"{text} [{unit}]" if unit else text
    extra = {"unit": unit, "text": text}
    if why:
        extra["why"] = why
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
