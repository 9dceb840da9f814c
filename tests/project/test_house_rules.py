"""House rules that can be checked mechanically: short functions, and documentation that cites only files the
repository contains."""

from __future__ import annotations

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "src" / "tiltwing"
MAX_LINES = 80
#: compiled kernels that unroll vector algebra (allowed to be longer: splitting them costs speed)
UNROLLED_KERNELS = {
    ("aero/blade_element.py", "blade_element_loads"), ("aero/section.py", "section_loads"),
    ("multibody/absolute.py", "absolute_constraints"), ("multibody/kernels.py", "forward_kinematics"),
}


def test_no_long_functions():
    long = []
    for p in sorted(SRC.rglob("*.py")):
        rel = p.relative_to(SRC).as_posix()
        for node in ast.walk(ast.parse(p.read_text(encoding="utf-8"))):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = node.end_lineno - node.lineno + 1
                if n > MAX_LINES and (rel, node.name) not in UNROLLED_KERNELS:
                    long.append(f"{rel}:{node.name} ({n} lines)")
    assert not long, long


def test_documents_cite_only_files_the_repository_has():
    """Every docs/... or *.md file named in docs/, README.md, src/ and the packaged data exists here."""
    texts = list((ROOT / "docs").glob("*.md")) + [ROOT / "README.md"] + list(SRC.rglob("*.py")) + \
        list((SRC / "data").glob("*.toml"))
    missing = []
    for p in texts:
        for m in re.finditer(r"(?<![\w/.-])((?:docs/)?[\w-]+\.md)\b", p.read_text(encoding="utf-8")):
            name = m.group(1)
            if not ((ROOT / name).exists() or (ROOT / "docs" / name).exists()):
                missing.append(f"{p.relative_to(ROOT)}: {name}")
    assert not missing, missing
