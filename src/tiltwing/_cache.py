"""Where the compiled kernels are cached on disk.

Numba's on-disk cache checks only the source file of the function it caches, not the files of the kernels it
calls: after an edit or an upgrade of, say, aero/section.py, the cached right-hand side in assembly.py would
still run the old section model. So the cache lives in a folder named after a hash of every source file of
the package that define compiled kernels (the files that mention njit): any change to them gives a fresh
cache, and a second run with unchanged sources compiles nothing.
A NUMBA_CACHE_DIR set by the user wins.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path


def source_hash() -> str:
    root = Path(__file__).resolve().parent
    h = hashlib.sha256()
    for p in sorted(root.rglob("*.py")):
        text = p.read_bytes()
        if b"njit" in text:
            h.update(p.relative_to(root).as_posix().encode())
            h.update(text)
    return h.hexdigest()[:16]


def configure() -> None:
    if "NUMBA_CACHE_DIR" in os.environ:
        return
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "tiltwing"
    os.environ["NUMBA_CACHE_DIR"] = str(base / f"numba-{source_hash()}")
