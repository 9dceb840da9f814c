"""Where the compiled kernels are cached on disk, and the key of each kernel file's entries.

Numba's own cache names its folder after the absolute path of the source file and checks only the content of
that one file: another checkout of the same sources compiles everything again, and an edit of, say,
aero/section.py would leave the cached right-hand side in assembly.py running the old section model. So the
package registers its own locator (KernelLocator, first in Numba's list of cache locators): the entries of a
kernel file live in

    CACHE_DIR/<folder of the file in the package>/<file name>-<key>/

where <key> is a hash of the file's content and of the content of every package file it imports at module
level, transitively (its compiled code may inline any of their kernels and constants). The key does not
depend on where the package lies, so a fresh clone or another worktree with the same sources loads the same
entries; an edit of one kernel file changes the keys of that file and of the files that import it, and of no
other: only those recompile. A kernel of a file outside the package (a test, a benchmark, a user's script),
which may call the package's kernels, lives in CACHE_DIR/external/<file name>-<hash of its path>/ and is keyed
by its own content and every package file (ExternalLocator): Numba's own key, the file's time stamp, would
keep a package kernel's old body in its cached code after the package is edited.

The folder CACHE_DIR: NUMBA_CACHE_DIR if the user set it, else $XDG_CACHE_HOME/tiltwing/kernels (default
~/.cache/tiltwing/kernels). A folder that cannot be written (a read-only home on a cluster node, a system-wide
install) is not an error: the next candidate is tried -- the user's folder, then <tempdir>/tiltwing-<uid> --
with one warning on stderr; when none can be written the kernels are compiled in memory at every start
(Numba's caching switched off), with one warning. Without this, Numba refuses ``cache=True`` at import time
("no locator available"). Should the locator not register (a Numba without its locator list), Numba's own
locator is used in a subfolder named after one hash of all kernel files (source_hash), as before the
per-file keys.
"""

from __future__ import annotations

import hashlib
import os
import re
import sys
import tempfile
from pathlib import Path

#: set by configure(): the folder in use (None: no on-disk cache) and the warning given, if any
CACHE_DIR: Path | None = None
WARNING: str | None = None
_LOCATOR = False  # set by configure(): the entries are keyed per file (KernelLocator registered)
#: the package's folder: kernel files are keyed by their path relative to it
ROOT = Path(__file__).resolve().parent

#: module-level imports (at the start of a line): "from .x import a, (b, c)", "from tiltwing.x import a",
#: "import tiltwing.x"; an import inside a function cannot reach compiled code, which sees only module globals
_IMPORT = re.compile(rb"^(?:from[ \t]+(\.+|tiltwing\.?)([\w.]*)[ \t]+import[ \t]+(\([^)]*\)|[^\n#]*)"
                     rb"|import[ \t]+tiltwing\.([\w.]+))", re.M)


def source_hash() -> str:
    """One hash of every package file that defines compiled kernels (names a sweep's code version)."""
    h = hashlib.sha256()
    for p in sorted(ROOT.rglob("*.py")):
        text = p.read_bytes()
        if b"njit" in text:
            h.update(p.relative_to(ROOT).as_posix().encode())
            h.update(text)
    return h.hexdigest()[:16]


def _module_file(parts: list[str]) -> Path | None:
    p = ROOT.joinpath(*parts)
    for f in (p / "__init__.py", p.with_suffix(".py")):
        if f.is_file():
            return f
    return None


def imported_files(path: Path, text: bytes) -> set[Path]:
    """The package files ``text`` (the content of package file ``path``) imports at module level."""
    package = list(path.relative_to(ROOT).parent.parts)
    out = set()
    for dots, module, names, absolute in _IMPORT.findall(text):
        if absolute:
            base = absolute.decode().split(".")
            names = b""
        elif dots.startswith(b"tiltwing"):
            base = [x for x in module.decode().split(".") if x]
        else:
            up = len(dots) - 1
            base = (package[:len(package) - up] if up else package) + [x for x in module.decode().split(".") if x]
        found = _module_file(base)
        if found is not None:
            out.add(found)
        for name in re.findall(rb"\w+", re.sub(rb"\bas\s+\w+", b"", names)):
            found = _module_file(base + [name.decode()])  # "from . import section": a submodule
            if found is not None:
                out.add(found)
    out.discard(path)
    return out


_FILES: dict[Path, tuple[bytes, set[Path]]] = {}  # path: (sha256 of its content, the files it imports)


def _file(path: Path) -> tuple[bytes, set[Path]]:
    if path not in _FILES:
        text = path.read_bytes()
        _FILES[path] = hashlib.sha256(text).digest(), imported_files(path, text)
    return _FILES[path]


def dependencies(path: Path) -> list[Path]:
    """``path`` and every package file it imports at module level, transitively, sorted."""
    seen, todo = {path}, [path]
    while todo:
        for dep in _file(todo.pop())[1]:
            if dep not in seen:
                seen.add(dep)
                todo.append(dep)
    return sorted(seen)


_KEYS: dict[Path, str] = {}  # path: kernel_key (once per file and process: 91 dispatchers share 25 files)


def kernel_key(path: Path) -> str:
    """The hash of the content (and package-relative name) of ``path`` and of the files it depends on."""
    if path not in _KEYS:
        h = hashlib.sha256()
        for dep in dependencies(path):
            h.update(dep.relative_to(ROOT).as_posix().encode() + b"\0" + _file(dep)[0])
        _KEYS[path] = h.hexdigest()[:16]
    return _KEYS[path]


def kernel_folder(path: Path) -> Path:
    """The cache folder of the kernels defined in package file ``path`` (configure() must have set CACHE_DIR)."""
    rel = path.relative_to(ROOT)
    return CACHE_DIR.joinpath(*rel.parent.parts, f"{rel.stem}-{kernel_key(path)}")


_ENSURED: set[Path] = set()  # the kernel folders found writable in this process


def _locator_class():
    from numba.core.caching import _CacheLocator

    class KernelLocator(_CacheLocator):
        """Numba's cache locator for the package's kernels: the folder and stamp of kernel_folder/kernel_key."""

        def __init__(self, py_func, path: Path):
            self._lineno = py_func.__code__.co_firstlineno
            self._path = path
            self._folder = kernel_folder(path)

        def get_cache_path(self):
            return str(self._folder)

        def get_source_stamp(self):
            return kernel_key(self._path)

        def get_disambiguator(self):
            return str(self._lineno)

        @classmethod
        def from_function(cls, py_func, py_file):
            if CACHE_DIR is None:
                return None
            try:
                path = Path(py_file).resolve()
                inside = path.is_relative_to(ROOT)
            except (OSError, ValueError):  # no file (an interactive kernel): Numba's own locators
                return None
            if not path.is_file():
                return None
            self = cls(py_func, path) if inside else ExternalLocator(py_func, path)
            if self._folder not in _ENSURED:  # once per folder, not per kernel (a file written each time)
                try:
                    self.ensure_cache_path()
                except OSError:
                    return None
                _ENSURED.add(self._folder)
            return self

    class ExternalLocator(KernelLocator):
        """A kernel of a file outside the package (a test, a benchmark, a user's script) that may call the
        package's kernels: keyed by its own content and by every package file (external_key), so that an edit
        of the package recompiles it (Numba's own key is the file's time stamp alone: its cached code would
        keep an edited package kernel's old body)."""

        def __init__(self, py_func, path: Path):
            self._lineno = py_func.__code__.co_firstlineno
            self._path = path
            tag = hashlib.sha256(str(path).encode()).hexdigest()[:16]
            self._folder = CACHE_DIR / "external" / f"{path.stem}-{tag}"

        def get_source_stamp(self):
            return external_key(self._path)

    return KernelLocator


_PACKAGE_KEY: list[str] = []


def external_key(path: Path) -> str:
    """The hash of ``path``'s content and of every file of the package (once per process for the package)."""
    if not _PACKAGE_KEY:
        h = hashlib.sha256()
        for p in sorted(ROOT.rglob("*.py")):
            h.update(p.relative_to(ROOT).as_posix().encode() + b"\0" + hashlib.sha256(p.read_bytes()).digest())
        _PACKAGE_KEY.append(h.hexdigest())
    return hashlib.sha256(_PACKAGE_KEY[0].encode() + path.read_bytes()).hexdigest()[:16]


def register_locator() -> bool:
    """Put KernelLocator first in Numba's list of cache locators; False if this Numba has no such list."""
    try:
        from numba.core.caching import CacheImpl

        locators = CacheImpl._locator_classes
        if not any(getattr(c, "__name__", "") == "KernelLocator" for c in locators):
            locators.insert(0, _locator_class())
        return True
    except (ImportError, AttributeError):
        return False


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


def candidates(tag: str = "kernels") -> list[tuple[Path, str]]:
    """(folder, where it comes from), in order of preference."""
    out = []
    if os.environ.get("NUMBA_CACHE_DIR"):
        out.append((Path(os.environ["NUMBA_CACHE_DIR"]), "NUMBA_CACHE_DIR"))
    base = _user_base()
    if base is not None:
        out.append((base / tag, "the user cache folder"))
    uid = os.getuid() if hasattr(os, "getuid") else "user"
    out.append((Path(tempfile.gettempdir()) / f"tiltwing-{uid}" / tag, "the temporary folder"))
    return out


def _disable_numba_cache() -> None:
    """No writable folder: the kernels compile in memory (Numba's NullCache) instead of failing at import."""
    from numba.core.dispatcher import Dispatcher

    Dispatcher.enable_caching = lambda self: None


def _use(folder: str | None) -> None:
    """Numba's NUMBA_CACHE_DIR (its compiler re-reads the environment before each compile)."""
    if folder is None:
        os.environ.pop("NUMBA_CACHE_DIR", None)
    else:
        os.environ["NUMBA_CACHE_DIR"] = folder
    from numba.core import config

    config.reload_config()


def configure(stream=None) -> None:
    """Choose CACHE_DIR (module docstring), register the locator; before any kernel module is imported."""
    global CACHE_DIR, WARNING, _LOCATOR
    stream = sys.stderr if stream is None else stream
    _LOCATOR = False
    tried = []
    for path, source in candidates():
        reason = writable(path)
        if reason is None:
            CACHE_DIR = path
            if tried:
                WARNING = (f"the compiled-kernel cache folder {tried[0][0]} ({tried[0][1]}) cannot be written "
                           f"({tried[0][2]}); using {path}")
            break
        tried.append((path, source, reason))
    else:
        CACHE_DIR = None
        WARNING = (f"no folder for the compiled-kernel cache can be written ({tried[0][0]}: {tried[0][2]}; "
                   f"{len(tried) - 1} other(s) tried); the kernels are compiled at every start (one to two "
                   "minutes); set NUMBA_CACHE_DIR to a writable folder")
    if CACHE_DIR is None:
        _use(None)
        _disable_numba_cache()
    elif register_locator():
        _LOCATOR = True
        _use(str(CACHE_DIR))
    else:  # Numba's own locator, in a folder that changes with any kernel file
        _use(str(CACHE_DIR / f"all-{source_hash()}"))
    if WARNING:
        stream.write(f"tiltwing: warning: {WARNING}\n")


def uses_locator() -> bool:
    """Whether the kernels are cached per file in CACHE_DIR (KernelLocator), where another process of the same
    sources finds them (a child process of tiltwing compile, another checkout)."""
    return _LOCATOR


def kernels_cached() -> bool:
    """Whether the time loop's kernel has an index in its cache folder (a first run compiles; later ones load)."""
    if CACHE_DIR is None:
        return False
    try:
        return any(kernel_folder(ROOT / "timeloop.py").glob("timeloop.advance-*.nbi"))
    except OSError:
        return False
