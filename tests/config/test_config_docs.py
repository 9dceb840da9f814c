"""docs/configuration.md documents every field, as generated from the models."""

from __future__ import annotations

import re
from pathlib import Path

from tiltwing.config import Aircraft, Scenario, config_reference_markdown
from tiltwing.config.reference import BEGIN, END, section_class

DOC = Path(__file__).resolve().parents[2] / "docs" / "configuration.md"


def test_docs_reference_is_current():
    text = DOC.read_text(encoding="utf-8")
    generated = text.split(BEGIN, 1)[1].split(END, 1)[0].strip()
    assert generated == config_reference_markdown().strip(), (
        "docs/configuration.md is stale: run .venv/bin/python -m tiltwing.config docs/configuration.md")


def test_reference_lists_every_field_with_unit_default_and_meaning():
    md = config_reference_markdown()
    for top in (Aircraft, Scenario):
        for section, info in top.model_fields.items():
            cls, array = section_class(info.annotation)
            head = f"### [[{section}]]\n" if array else f"### [{section}]\n"
            block = md.split(head, 1)[1].split("\n### ", 1)[0]
            for name in cls.model_fields:
                row = next(ln for ln in block.splitlines() if ln.startswith(f"| `{name}` |"))
                cells = [c.strip() for c in re.split(r"(?<!\\)\|", row.strip("|"))]
                assert len(cells) == 6 and all(cells[i] for i in (1, 2, 4)), row  # unit, default, meaning
    assert "| `radius_m` | m | 5 | > 0, <= 1000 |" in md
    assert "`twist_rad` (rad)" in md and "`speed_m_s` (m/s)" in md
