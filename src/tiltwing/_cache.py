"""Where the compiled kernels are cached on disk.

Numba's on-disk cache checks only the source file of the function it caches, not the files of the kernels it
calls: after an edit or an upgrade of, say, aero/section.py, the cached right-hand side in assembly.py would
still run the old section model. So the cache lives in a folder named after a hash of every source file of
the package that define compiled kernels (the files that mention njit): any change to them gives a fresh
cache, and a second run with unchanged sources compiles nothing.

The folder: NUMBA_CACHE_DIR if the user set it, else $XDG_CACHE_HOME/tiltwing (default ~/.cache/tiltwing).
A folder that cannot be written (a read-only home on a cluster node, a system-wide install) is not an error:
the next candidate is tried -- the user's folder, then <tempdir>/tiltwing-<uid> -- with one warning on stderr;
when none can be written the kernels are compiled in memory at every start (Numba's caching switched off), with
one warning. Without this, Numba refuses ``cache=True`` at import time ("no locator available").
"""

from __future__ import annotations

import hashlib
import os
import sys
import tempfile
from pathlib import Path

#: set by configure(): the folder in use (None: no on-disk cache) and the warning given, if any
CACHE_DIR: Path | None = None
WARNING: str | None = None


def source_hash() -> str:
    root = Path(__file__).resolve().parent
    h = hashlib.sha256()
    for p in sorted(root.rglob("*.py")):
        text = p.read_bytes()
        if b"njit" in text:
            h.update(p.relative_to(root).as_posix().encode())
            h.update(text)
    return h.hexdigest()[:16]


def writable(path: Path) -> str | None:
    """None if ``path`` can be created and written (as Numba checks it), else the reason."""
    try:
        os.makedirs(path, exist_ok=True)
        tempfile.TemporaryFile(dir=path).close()
        return None
    except (OSError, ValueError) as e:
        return getattr(e, "strerror", None) or str(e)


def _user_base() -> Path | None:
    try:
        return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "tiltwing"
    except (RuntimeError, KeyError):  # no home directory
        return None


def candidates(tag: str) -> list[tuple[Path, str]]:
    """(folder, where it comes from), in order of preference."""
    out = []
    if os.environ.get("NUMBA_CACHE_DIR"):
        out.append((Path(os.environ["NUMBA_CACHE_DIR"]), "NUMBA_CACHE_DIR"))
    base = _user_base()
    if base is not None:
        out.append((base / f"numba-{tag}", "the user cache folder"))
    uid = os.getuid() if hasattr(os, "getuid") else "user"
    out.append((Path(tempfile.gettempdir()) / f"tiltwing-{uid}" / f"numba-{tag}", "the temporary folder"))
    return out


def _disable_numba_cache() -> None:
    """No writable folder: the kernels compile in memory (Numba's NullCache) instead of failing at import."""
    from numba.core.dispatcher import Dispatcher

    Dispatcher.enable_caching = lambda self: None


def configure(stream=None) -> None:
    global CACHE_DIR, WARNING
    stream = sys.stderr if stream is None else stream
    tried = []
    for path, source in candidates(source_hash()):
        reason = writable(path)
        if reason is None:
            os.environ["NUMBA_CACHE_DIR"] = str(path)
            CACHE_DIR = path
            if tried:
                WARNING = (f"the compiled-kernel cache folder {tried[0][0]} ({tried[0][1]}) cannot be written "
                           f"({tried[0][2]}); using {path}")
            break
        tried.append((path, source, reason))
    else:
        os.environ.pop("NUMBA_CACHE_DIR", None)
        _disable_numba_cache()
        CACHE_DIR = None
        WARNING = (f"no folder for the compiled-kernel cache can be written ({tried[0][0]}: {tried[0][2]}; "
                   f"{len(tried) - 1} other(s) tried); the kernels are compiled at every start (one to two "
                   "minutes); set NUMBA_CACHE_DIR to a writable folder")
    if WARNING:
        stream.write(f"tiltwing: warning: {WARNING}\n")


def kernels_cached() -> bool:
    """Whether the time loop's kernel has an index in the cache folder (a first run compiles; later ones load)."""
    if CACHE_DIR is None:
        return False
    try:
        return any(CACHE_DIR.rglob("timeloop.advance-*.nbi"))
    except OSError:
        return False
