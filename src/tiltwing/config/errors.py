"""Configuration errors: a list of problems, each naming the file, the field, the value and the expectation."""

from __future__ import annotations

import difflib
import inspect
import types
import typing
import re
from dataclasses import dataclass
from typing import Any

from pydantic import BaseModel, ValidationError
from pydantic.fields import FieldInfo

from ._common import CHECK

class _NoValue:
    """Marks a problem without a value (a missing file, bad syntax); a singleton that survives pickling."""

    _instance: _NoValue | None = None

    def __new__(cls) -> _NoValue:
        if cls._instance is None:
            cls._instance = super().__new__(cls)
        return cls._instance

    def __reduce__(self) -> tuple:
        return (_NoValue, ())

    def __repr__(self) -> str:
        return "<no value>"


_NO_VALUE = _NoValue()


def toml_repr(v: Any) -> str:
    """A value as it would be written in TOML."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_repr(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k} = {toml_repr(x)}" for k, x in v.items()) + "}"
    if v is None:
        return "(none)"
    return repr(v)


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a configuration.

    file: the TOML file (or the ``source`` label of a dict); path: dotted field path (``rotor.radius_m``, list
    elements as ``wind_m_s[1]``; empty for the whole file); value: the value given (absent for a missing file or
    bad syntax); expected: the limit or expectation; suggestions: near names for an unknown key or choice;
    line, column: where in the file, when known.
    """

    file: str
    path: str
    expected: str
    value: Any = _NO_VALUE
    suggestions: tuple[str, ...] = ()
    line: int | None = None
    column: int | None = None
    kind: str = "value"  #: value | type | unknown_key | choice | syntax | file | compatibility

    @property
    def has_value(self) -> bool:
        return self.value is not _NO_VALUE

    def describe(self) -> str:
        """The problem on one line, without the file name."""
        where = ""
        if self.line is not None:
            where = f"line {self.line}" + (f", column {self.column}" if self.column is not None else "")
        if self.path:
            head = self.path
            if self.has_value and self.kind != "unknown_key":
                head += f" = {toml_repr(self.value)}"
            if where:
                head += f" ({where})"
        else:
            head = where or "file"
        if self.kind == "unknown_key":
            text = f"{head}: unknown key"
            if self.expected:
                text += f" ({self.expected})"
        else:
            text = f"{head}: expected {self.expected}" if self.kind not in ("syntax", "file") else \
                f"{head}: {self.expected}"
        if self.suggestions:
            text += "; did you mean " + " or ".join(f"'{s}'" for s in self.suggestions) + "?"
        return text

    def __str__(self) -> str:
        return f"{self.file}: {self.describe()}"


class ConfigError(Exception):
    """Invalid configuration. ``problems`` lists every problem found; ``str()`` is a readable report."""

    def __init__(self, problems: list[Problem], what: str = "configuration") -> None:
        super().__init__(problems, what)
        self.problems = list(problems)
        self.what = what

    def __str__(self) -> str:
        n = len(self.problems)
        files = list(dict.fromkeys(p.file for p in self.problems))
        plural = "problem" if n == 1 else "problems"
        if len(files) == 1:
            lines = [f"Invalid {self.what}: {n} {plural} in {files[0]}"]
            lines += [f"  - {p.describe()}" for p in self.problems]
        else:
            lines = [f"Invalid {self.what}: {n} {plural}"]
            for f in files:
                lines.append(f"  in {f}:")
                lines += [f"    - {p.describe()}" for p in self.problems if p.file == f]
        return "\n".join(lines)


# ---------------------------------------------------------------------------------------------------------
# from pydantic's errors to problems

_TYPE_NAMES = {bool: "a boolean", int: "an integer", float: "a float", str: "a string", list: "an array",
               tuple: "an array", dict: "a table"}

_EXPECTED_TYPE = {
    "float_type": "a number", "float_parsing": "a number", "int_type": "an integer", "int_parsing": "an integer",
    "int_from_float": "an integer", "bool_type": "true or false", "bool_parsing": "true or false",
    "string_type": "a string", "tuple_type": "an array", "list_type": "an array", "dict_type": "a table",
    "model_type": "a table", "model_attributes_type": "a table", "finite_number": "a finite number",
}

_LIMITS = {"greater_than": ("gt", ">"), "greater_than_equal": ("ge", ">="), "less_than": ("lt", "<"),
           "less_than_equal": ("le", "<=")}


def _type_name(v: Any) -> str:
    for t, name in _TYPE_NAMES.items():
        if type(v) is t:
            return name
    return type(v).__name__


def _model_class(annotation: Any) -> type[BaseModel] | None:
    """The section model of a field: the class itself, unwrapped from Optional[...] and tuple[M, ...]."""
    origin = typing.get_origin(annotation)
    if origin is typing.Union or origin is types.UnionType or origin is tuple:
        args = [a for a in typing.get_args(annotation) if a is not type(None) and a is not Ellipsis]
        return _model_class(args[0]) if len(args) == 1 else None
    if inspect.isclass(annotation) and issubclass(annotation, BaseModel):
        return annotation
    return None


def _field_info(model_cls: type[BaseModel], loc: tuple) -> FieldInfo | None:
    """The FieldInfo of the last key of ``loc`` (list indices skipped); None when ``loc`` leaves the schema."""
    cls: type[BaseModel] | None = model_cls
    info: FieldInfo | None = None
    for part in loc:
        if isinstance(part, int):
            continue
        if cls is None or part not in cls.model_fields:
            return None
        info = cls.model_fields[part]
        cls = _model_class(info.annotation)
    return info


def dotted(loc: tuple) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


def _with_unit(limit: Any, info: FieldInfo | None, upper: bool) -> str:
    extra = (info.json_schema_extra or {}) if info is not None else {}
    unit = extra.get("unit", "") if isinstance(extra, dict) else ""
    text = extra.get("text", "") if isinstance(extra, dict) else ""
    why = (extra.get("why" if upper else "why_min", "") if isinstance(extra, dict) else "")
    out = f"{limit:g}" if isinstance(limit, float) else str(limit)
    if unit and unit not in ("-", "fraction of R"):
        out += f" {unit}"
    if why:
        out += f" ({why})"
    if text:
        out += f" -- {text}"
    return out


def problems_from_validation_error(err: ValidationError, model_cls: type[BaseModel], file: str,
                                   key_lines: dict[tuple[str, ...], int] | None = None) -> list[Problem]:
    """Translate a pydantic ValidationError into problems (with line numbers when ``key_lines`` is given)."""
    key_lines = key_lines or {}

    def line_of(path_loc: tuple) -> int | None:
        keys = tuple(p for p in path_loc if isinstance(p, str))
        while keys:
            if keys in key_lines:
                return key_lines[keys]
            keys = keys[:-1]
        return None

    out: list[Problem] = []
    for e in err.errors(include_url=False):
        loc, typ, ctx, value = tuple(e["loc"]), e["type"], e.get("ctx") or {}, e.get("input", _NO_VALUE)
        info = _field_info(model_cls, loc)
        if typ == CHECK:
            for rel, v, expected in ctx["problems"]:
                rel_loc = tuple(rel.split(".")) if rel else ()
                full = loc + rel_loc
                out.append(Problem(file, dotted(full), expected, v, line=line_of(full)))
            continue
        path = dotted(loc)
        line = line_of(loc)
        if typ == "extra_forbidden":
            parent = _section_class(model_cls, loc[:-1])
            names = list(parent.model_fields) if parent is not None else []
            near = tuple(difflib.get_close_matches(str(loc[-1]), names, n=3, cutoff=0.6))
            known = f"known keys here: {', '.join(names)}" if names and not near else ""
            out.append(Problem(file, path, known, value, near, line, kind="unknown_key"))
        elif typ == "literal_error":
            choices = re.findall(r"'([^']*)'", str(ctx.get("expected", "")))
            near = tuple(difflib.get_close_matches(str(value), choices, n=2, cutoff=0.4)) \
                if isinstance(value, str) else ()
            out.append(Problem(file, path, "one of " + ", ".join(f"'{c}'" for c in choices), value, near, line,
                               kind="choice"))
        elif typ in _LIMITS:
            key, op = _LIMITS[typ]
            limit = _with_unit(ctx.get(key), info, upper=op.startswith("<"))
            out.append(Problem(file, path, f"{op} {limit}", value, line=line))
        elif typ in _EXPECTED_TYPE:
            exp = _EXPECTED_TYPE[typ]
            if typ in ("model_type", "dict_type") and loc:
                exp = f"a table [{path}]"
            got = "" if typ == "finite_number" else f", got {_type_name(value)}"
            out.append(Problem(file, path, exp + got, value, line=line, kind="type"))
        elif typ == "missing":
            out.append(Problem(file, path, "a value (required)", line=line, kind="type"))
        else:
            out.append(Problem(file, path, e["msg"], value, line=line))
    return out


def _section_class(model_cls: type[BaseModel], loc: tuple) -> type[BaseModel] | None:
    cls: type[BaseModel] | None = model_cls
    for part in loc:
        if isinstance(part, int):
            continue
        if cls is None or part not in cls.model_fields:
            return None
        cls = _model_class(cls.model_fields[part].annotation)
    return cls


__all__ = ["ConfigError", "Problem", "problems_from_validation_error", "toml_repr", "dotted"]
