"""The field reference of docs/configuration.md, generated from the models' metadata."""

from __future__ import annotations

import inspect
import types
import typing
from pathlib import Path

import annotated_types as at
from pydantic import BaseModel
from pydantic.fields import FieldInfo

from ._common import SIProperty
from .aircraft import Aircraft
from .errors import toml_repr
from .scenario import Scenario

BEGIN = "<!-- BEGIN GENERATED: config_reference_markdown() -->"
END = "<!-- END GENERATED -->"

_OPS = ((at.Gt, "gt", ">"), (at.Ge, "ge", ">="), (at.Lt, "lt", "<"), (at.Le, "le", "<="))


def _limits(info: FieldInfo) -> str:
    parts = []
    for m in info.metadata:
        for cls, attr, op in _OPS:
            if isinstance(m, cls):
                parts.append(f"{op} {getattr(m, attr):g}")
    extra = info.json_schema_extra if isinstance(info.json_schema_extra, dict) else {}
    if extra.get("check"):
        parts.append(str(extra["check"]))
    ann = info.annotation
    if typing.get_origin(ann) is typing.Literal:
        parts.append(" \\| ".join(f'"{a}"' for a in typing.get_args(ann)))
    return ", ".join(parts)


def _num(v: object) -> str:
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, tuple):
        return "[" + ", ".join(_num(x) for x in v) + "]"
    return toml_repr(v)


def _default(info: FieldInfo) -> str:
    if info.default is None:
        return "(unset)"
    v = info.default
    if isinstance(v, tuple) and v and isinstance(v[0], tuple) and len(v) == 3:
        return "<br>".join(_num(row) for row in v)
    return _num(v).replace("|", "\\|")


def _si_properties(cls: type[BaseModel]) -> dict[str, str]:
    out = {}
    for name, obj in inspect.getmembers(cls):
        if isinstance(obj, SIProperty):
            out[obj.field] = f"`{name}` ({obj.si_unit})"
    return out


def section_class(annotation) -> tuple[type[BaseModel], bool]:
    """The section's model class (Optional unwrapped) and whether it is an array of tables (tuple[M, ...])."""
    if typing.get_origin(annotation) in (typing.Union, types.UnionType):
        annotation = next(a for a in typing.get_args(annotation) if a is not type(None))
    if typing.get_origin(annotation) is tuple:
        return typing.get_args(annotation)[0], True
    return annotation, False


def _section_table(prefix: str, cls: type[BaseModel], array: bool = False) -> list[str]:
    lines = [f"### [[{prefix}]]" if array else f"### [{prefix}]", "", (inspect.getdoc(cls) or "").splitlines()[0], "",
             "| key | unit | default | limits | meaning | SI property |", "|---|---|---|---|---|---|"]
    si = _si_properties(cls)
    for name, info in cls.model_fields.items():
        extra = info.json_schema_extra if isinstance(info.json_schema_extra, dict) else {}
        unit = str(extra.get("unit", "")) or "-"
        text = str(extra.get("text", info.description or "")).replace("|", "\\|")
        lines.append(f"| `{name}` | {unit} | {_default(info)} | {_limits(info)} | {text} | {si.get(name, '')} |")
    lines.append("")
    return lines


def config_reference_markdown() -> str:
    """Markdown tables of every key of the aircraft and scenario files: unit, default, limits, meaning."""
    lines: list[str] = []
    for title, top in (("Aircraft file", Aircraft), ("Scenario file", Scenario)):
        lines += [f"## {title} ({top.__name__})", ""]
        for name, info in top.model_fields.items():
            sub, array = section_class(info.annotation)
            assert inspect.isclass(sub) and issubclass(sub, BaseModel)
            lines += _section_table(name, sub, array)
    return "\n".join(lines).rstrip() + "\n"


def update_reference_doc(path: str | Path) -> bool:
    """Rewrite the generated block of docs/configuration.md in place; True when it changed."""
    p = Path(path)
    text = p.read_text(encoding="utf-8")
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    new = f"{head}{BEGIN}\n\n{config_reference_markdown()}\n{END}{tail}"
    if new != text:
        p.write_text(new, encoding="utf-8")
        return True
    return False
