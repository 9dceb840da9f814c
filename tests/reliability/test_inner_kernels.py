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


def compiled(fn: ast.FunctionDef, interpreted: frozenset = frozenset()) -> bool:
    """Whether fn's body runs compiled: decorated with njit or inner, and never run as Python through its
    ``.py_func`` (names in ``interpreted``), whose calls of inner kernels would then be calls from Python."""
    if fn.name in interpreted:
        return False
    return any("njit" in ast.unparse(d) or ast.unparse(d) == "inner" for d in fn.decorator_list)


def py_func_uses(tree: ast.AST) -> set[str]:
    """The names of the kernels whose ``.py_func`` is taken (their body then runs in the interpreter)."""
    return {node.value.id if isinstance(node.value, ast.Name) else node.value.attr
            for node in ast.walk(tree) if isinstance(node, ast.Attribute) and node.attr == "py_func"
            and isinstance(node.value, (ast.Name, ast.Attribute))}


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


def uses_from_python(tree: ast.AST, names: set[str], interpreted: frozenset = frozenset()) -> list[tuple[int, str]]:
    """(line, name) of every use of one of ``names`` outside the bodies of compiled functions."""
    found = []

    def visit(node: ast.AST, in_kernel: bool) -> None:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            in_kernel = compiled(node, interpreted)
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
    files = [path for folder in FOLDERS for path in sorted(folder.rglob("*.py"))]
    trees = {path: ast.parse(path.read_text()) for path in files}
    interpreted = frozenset().union(*(py_func_uses(t) for t in trees.values()))
    offenders = []
    for path, tree in trees.items():
        for line, name in uses_from_python(tree, names, interpreted):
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


def test_a_kernel_run_through_py_func_counts_as_python():
    """A kernel whose ``.py_func`` is taken anywhere runs its body in the interpreter: an inner kernel it calls
    is then called from Python (the crash test_phase_table's references.py_func met with _altitude inner)."""
    code = ("from numba import njit\n"
            "@njit\n"
            "def k(m):\n"
            "    return hub_flow(m)\n")
    tree = ast.parse(code)
    assert uses_from_python(tree, {"hub_flow"}) == []
    user = ast.parse("ref = plant.k.py_func\n")
    assert uses_from_python(tree, {"hub_flow"}, frozenset(py_func_uses(user))) == [(4, "hub_flow")]
