"""The kernels compiled without Numba's Python wrapper (tiltwing._jit.inner) are called only from compiled code.

Such a kernel has a null entry point: a call from Python would crash the interpreter, not raise. The oracle is
the syntax tree of every Python file of the package, the tests, the benchmarks and the scripts: each use of an
``inner`` kernel's name (a call, or the name passed on as a value) must lie inside the body of a function
decorated with ``njit`` or ``inner``."""

from __future__ import annotations

import ast
import importlib
from pathlib import Path

import tiltwing

PACKAGE = Path(tiltwing.__file__).resolve().parent
ROOT = PACKAGE.parents[1]
FOLDERS = [PACKAGE] + [ROOT / d for d in ("tests", "benchmarks", "scripts") if (ROOT / d).is_dir()]


def compiled(fn: ast.FunctionDef) -> bool:
    return any("njit" in ast.unparse(d) or ast.unparse(d) == "inner" for d in fn.decorator_list)


def inner_kernels() -> dict[str, list[str]]:
    """{module name: [the names of its functions decorated with ``inner``]}, from the package's sources."""
    out = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        names = [node.name for node in ast.walk(ast.parse(path.read_text()))
                 if isinstance(node, ast.FunctionDef) and any(ast.unparse(d) == "inner" for d in node.decorator_list)]
        if names:
            module = ".".join(("tiltwing",) + path.relative_to(PACKAGE).with_suffix("").parts)
            out[module] = names
    return out


def uses_from_python(tree: ast.AST, names: set[str]) -> list[tuple[int, str]]:
    """(line, name) of every use of one of ``names`` outside the bodies of compiled functions."""
    found = []

    def visit(node: ast.AST, in_kernel: bool) -> None:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            in_kernel = compiled(node)
        elif not in_kernel:
            name = node.id if isinstance(node, ast.Name) else node.attr if isinstance(node, ast.Attribute) else None
            if name in names and isinstance(node.ctx, ast.Load):
                found.append((node.lineno, name))
        for child in ast.iter_child_nodes(node):
            visit(child, in_kernel)

    visit(tree, False)
    return found


def test_inner_kernels_have_no_python_wrapper():
    kernels = inner_kernels()
    assert "tiltwing.plant" in kernels and "tiltwing.flight_control" in kernels
    for module, names in kernels.items():
        mod = importlib.import_module(module)
        for name in names:
            options = getattr(mod, name).targetoptions
            assert options.get("no_cpython_wrapper") and options.get("no_cfunc_wrapper"), (module, name)


def test_inner_kernels_are_not_called_from_python():
    names = {n for ns in inner_kernels().values() for n in ns}
    assert len(names) >= 20
    offenders = []
    for folder in FOLDERS:
        for path in sorted(folder.rglob("*.py")):
            for line, name in uses_from_python(ast.parse(path.read_text()), names):
                offenders.append(f"{path.relative_to(ROOT)}:{line}: {name}")
    assert not offenders, "inner kernels used from Python (they have no Python entry point):\n" + "\n".join(offenders)


def test_the_scan_finds_a_use_from_python():
    """The scan itself: a Python-level call and a kernel passed as a value are found, a call inside a compiled
    function is not."""
    code = ("from numba import njit\n"
            "@njit\n"
            "def k(m):\n"
            "    return hub_flow(m)\n"
            "def f(m):\n"
            "    g = plant.hub_flow\n"
            "    return hub_flow(m)\n")
    assert uses_from_python(ast.parse(code), {"hub_flow"}) == [(6, "hub_flow"), (7, "hub_flow")]
