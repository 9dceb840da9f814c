"""The compiled-kernel cache is keyed per kernel file (tiltwing._cache.KernelLocator): by the file's path in the
package and a hash of its content and of the package files it imports, not by where the package lies.

Checked on copies of the package in real subprocesses, with three small kernel files: control/schedules.py,
control/guidance.py (which imports schedules) and control/collective.py (which imports neither). The oracle is
Numba's own count of cache hits and misses per dispatcher (``Dispatcher.stats``) and the index files on disk."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import tiltwing
from tiltwing import _cache

PROGRAM = """
import json
from tiltwing.control import collective, guidance, schedules
schedules.smooth_step(0.5, 0.0, 1.0)
guidance.altitude_gains(1.0, 0.7)
collective.collective_thrust_slope(0.1, 0.1, 5.7)
stats = {name: f.stats for name, f in (("schedules", schedules.smooth_step), ("guidance", guidance.altitude_gains),
                                       ("collective", collective.collective_thrust_slope))}
print(json.dumps({k: [sum(s.cache_hits.values()), sum(s.cache_misses.values())] for k, s in stats.items()}))
"""


def package_copy(where: Path) -> Path:
    src = Path(tiltwing.__file__).resolve().parent
    shutil.copytree(src, where / "tiltwing", ignore=shutil.ignore_patterns("__pycache__"))
    return where


def hits_and_misses(tree: Path, cache: Path) -> dict:
    env = dict(os.environ, PYTHONPATH=str(tree), NUMBA_CACHE_DIR=str(cache))
    r = subprocess.run([sys.executable, "-c", PROGRAM], env=env, capture_output=True, text=True, timeout=300,
                       cwd=tree)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout.strip().splitlines()[-1])


def index_files(cache: Path) -> dict[str, float]:
    return {p.relative_to(cache).as_posix(): p.stat().st_mtime_ns for p in cache.rglob("*.nbi")}


@pytest.fixture(scope="module")
def trees(tmp_path_factory):
    base = tmp_path_factory.mktemp("kernel_cache")
    return package_copy(base / "a"), package_copy(base / "elsewhere" / "b"), base / "cache"


def test_another_checkout_loads_the_cache_and_an_edit_recompiles_only_its_dependents(trees):
    a, b, cache = trees
    assert hits_and_misses(a, cache) == {"schedules": [0, 1], "guidance": [0, 1], "collective": [0, 1]}
    first = index_files(cache)
    # an index per kernel (smooth_step calls _quintic: two in schedules), in its file's folder
    assert sorted(k.split("-")[0] for k in first) == ["control/collective", "control/guidance", "control/schedules",
                                                      "control/schedules"]
    # the same sources at another path: every kernel from the cache, nothing written
    assert hits_and_misses(b, cache) == {"schedules": [1, 0], "guidance": [1, 0], "collective": [1, 0]}
    assert index_files(cache) == first
    # an edit of schedules.py: it and guidance.py (which imports it) compile again, collective.py does not
    with open(b / "tiltwing" / "control" / "schedules.py", "a") as f:
        f.write("\n# edited\n")
    assert hits_and_misses(b, cache) == {"schedules": [0, 1], "guidance": [0, 1], "collective": [1, 0]}
    after = index_files(cache)
    assert {k: v for k, v in after.items() if k in first} == first  # the old entries stay valid for tree a
    new = sorted(k.split("-")[0] for k in set(after) - set(first))
    assert new == ["control/guidance", "control/schedules", "control/schedules"]
    # and tree a, unchanged, still loads all three
    assert hits_and_misses(a, cache) == {"schedules": [1, 0], "guidance": [1, 0], "collective": [1, 0]}


def test_dependencies_follow_module_level_imports():
    root = _cache.ROOT
    deps = {p.relative_to(root).as_posix() for p in _cache.dependencies(root / "control" / "guidance.py")}
    assert {"control/guidance.py", "control/schedules.py"} <= deps and "control/collective.py" not in deps
    section = {p.relative_to(root).as_posix() for p in _cache.dependencies(root / "aero" / "section.py")}
    assert "aero/dynamic_stall.py" in section and "plant.py" not in section  # imports, not importers
    loop = {p.relative_to(root).as_posix() for p in _cache.dependencies(root / "timeloop.py")}
    assert {"assembly.py", "plant.py", "aero/section.py", "control/schedules.py", "layout.py"} <= loop


def test_import_forms(tmp_path, monkeypatch):
    """Relative, absolute and parenthesised imports, a submodule named in ``from . import``, aliases; an import
    inside a function is not followed (compiled code sees only module globals)."""
    root = tmp_path / "pkg"
    for f in ("a.py", "b.py", "c.py", "d.py", "sub/__init__.py", "sub/e.py", "sub/f.py"):
        (root / f).parent.mkdir(parents=True, exist_ok=True)
        (root / f).write_text("")
    monkeypatch.setattr(_cache, "ROOT", root)
    text = (b"from .b import x\nfrom tiltwing.c import y as z\nfrom .sub import (e,\n    f as g)\n"
            b"def h():\n    from .d import w\n")
    assert _cache.imported_files(root / "a.py", text) == {root / "b.py", root / "c.py", root / "sub/__init__.py",
                                                          root / "sub/e.py", root / "sub/f.py"}
    assert _cache.imported_files(root / "sub/e.py", b"from .. import d\nfrom . import f\n") == {
        root / "d.py", root / "sub/__init__.py", root / "sub/f.py"}


SCRIPT = """
import json, numba
from tiltwing.control import schedules

@numba.njit(cache=True)
def user_kernel(x):
    return schedules.smooth_step(x, 0.0, 1.0)[0]

v = user_kernel(0.25)
s = user_kernel.stats
print(json.dumps([v, sum(s.cache_hits.values()), sum(s.cache_misses.values())]))
"""


def test_a_kernel_outside_the_package_recompiles_when_the_package_changes(tmp_path):
    """A test's or user's own cached kernel that calls a package kernel: Numba's own key (the file's time stamp)
    would keep the package kernel's old body in its cached code; ExternalLocator keys it by the package too."""
    tree, cache = package_copy(tmp_path / "tree"), tmp_path / "cache"
    script = tmp_path / "user.py"
    script.write_text(SCRIPT)
    env = dict(os.environ, PYTHONPATH=str(tree), NUMBA_CACHE_DIR=str(cache))

    def run():
        r = subprocess.run([sys.executable, str(script)], env=env, capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stderr
        return json.loads(r.stdout.strip().splitlines()[-1])

    v0, hits, misses = run()
    assert (hits, misses) == (0, 1)
    assert run()[1:] == [1, 0]  # unchanged: from the cache
    assert list((cache / "external").glob("user-*/*.nbi"))  # in the package's cache folder, by its own key
    # the package kernel edited (redefined to return -1): the user's kernel must see the new body, not its
    # cached copy of the old one
    sched = tree / "tiltwing" / "control" / "schedules.py"
    text = sched.read_text()
    assert "def smooth_step(" in text
    sched.write_text(text.replace("def smooth_step(", "def _old_smooth_step(", 1) + (
        "\n\n@numba.njit(cache=True)\ndef smooth_step(t, t0, t1):\n    return -1.0, 0.0, 0.0\n"))
    v1, hits, misses = run()
    assert (v1, hits, misses) == (-1.0, 0, 1) and v0 != -1.0
