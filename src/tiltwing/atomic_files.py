"""Writing result files without ever damaging a finished one (docs/reliability.md, section 3).

* ``rewrite_atomically(ds, path)``: the netCDF is encoded in memory, written to an unnamed file in the
  target's folder (Linux O_TMPFILE), synced, linked under a temporary name and renamed over ``path``: a kill
  at any moment leaves either the old file or the new one, and at most a temporary file for the microseconds
  between the link and the rename (removed by the next writer in that folder). Where O_TMPFILE is missing, a
  named temporary file does the same with a longer window. It first checks that the folder has room for the
  new file (``space_problem``), so a full disk or a file-size limit never costs the old file; the reason it
  did not rewrite is returned, empty when it did.
* ``space_problem(folder, nbytes)``: whether ``nbytes`` fit in ``folder`` (free space) and under the
  process's file-size limit (``ulimit -f``, RLIMIT_FSIZE), as a message naming both numbers, or None.
* ``write_error(exc)``: whether an OSError means the disk or a quota is full, a file too large, or an I/O error
  (exit code 5 of the command line), as opposed to a bad path (exit code 2).
"""

from __future__ import annotations

import ctypes
import errno
import os
import shutil
from pathlib import Path

TEMP_TAG = ".rewrite-"  #: temporary names: .<name>.rewrite-<pid>.tmp beside the target
WRITE_ERRNOS = {errno.ENOSPC, errno.EFBIG, errno.EIO, getattr(errno, "EDQUOT", errno.ENOSPC)}
_AT_FDCWD, _AT_SYMLINK_FOLLOW = -100, 0x400


def write_error(exc: BaseException) -> bool:
    """A full disk or quota, a file-size limit or an I/O error (h5py reports some only in the message)."""
    if not isinstance(exc, OSError):
        return False
    if exc.errno in WRITE_ERRNOS:
        return True
    text = str(exc).lower()
    return any(k in text for k in ("no space left", "file too large", "disk quota", "input/output error",
                                   "errno = 28", "errno = 27", "errno = 5,", "can't write data", "write failed"))


def _mb(n: float) -> str:
    return f"{n / 1e6:.1f} MB"


def space_problem(folder: Path, nbytes: int) -> str | None:
    """Why ``nbytes`` more cannot be written into ``folder``, or None."""
    import resource

    soft, _ = resource.getrlimit(resource.RLIMIT_FSIZE)
    if soft != resource.RLIM_INFINITY and nbytes > soft:
        return (f"the file needs about {_mb(nbytes)} but the file-size limit of this process (ulimit -f) is "
                f"{_mb(soft)}")
    try:
        free = shutil.disk_usage(folder).free
    except OSError:
        return None
    if nbytes > free:
        return f"the file needs about {_mb(nbytes)} but {folder} has {_mb(free)} free"
    return None


def _temp_name(path: Path) -> Path:
    return path.with_name(f".{path.name}{TEMP_TAG}{os.getpid()}.tmp")


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def remove_stale_temporaries(path: Path) -> list[Path]:
    """Remove the temporary files a killed rewrite of ``path`` left (their process is gone)."""
    removed = []
    for p in Path(path).parent.glob(f".{Path(path).name}{TEMP_TAG}*.tmp"):
        try:
            pid = int(p.name[len(f".{Path(path).name}{TEMP_TAG}"):-len(".tmp")])
        except ValueError:
            continue
        if not _alive(pid) or pid == os.getpid():
            try:
                p.unlink()
                removed.append(p)
            except OSError:
                pass
    return removed


def _link_unnamed(fd: int, target: Path) -> bool:
    """linkat(AT_SYMLINK_FOLLOW) of /proc/self/fd/fd to target (os.link cannot follow that link)."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        return libc.linkat(_AT_FDCWD, f"/proc/self/fd/{fd}".encode(), _AT_FDCWD, os.fsencode(target),
                           _AT_SYMLINK_FOLLOW) == 0
    except (OSError, AttributeError):
        return False


def _write_all(fd: int, data) -> None:
    view = memoryview(data)
    while view:
        n = os.write(fd, view)
        view = view[n:]
    os.fsync(fd)


def _write_unnamed(data, path: Path, tmp: Path) -> bool:
    """O_TMPFILE route: the bytes into an unnamed file, then linked as ``tmp``; False when the system cannot
    do it (then the named route is taken)."""
    try:
        fd = os.open(path.parent, os.O_TMPFILE | os.O_RDWR, 0o644)
    except (AttributeError, OSError) as e:
        if isinstance(e, OSError) and write_error(e):
            raise
        return False
    try:
        _write_all(fd, data)
        return _link_unnamed(fd, tmp)
    finally:
        os.close(fd)


def _write_named(data, tmp: Path) -> None:
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
    try:
        _write_all(fd, data)
    finally:
        os.close(fd)


def rewrite_atomically(ds, path: Path) -> str:
    """Replace ``path`` by ``ds`` (netCDF-4) atomically; returns "" on success, else why it did not.

    The file is encoded in memory first (``to_netcdf()`` to bytes), then written with plain os.write: a full
    disk is then an ordinary OSError (h5netcdf and xarray crash the process when HDF5 fails while they write)."""
    path = Path(path)
    tmp = _temp_name(path)
    try:
        data = ds.to_netcdf(engine="h5netcdf")
        why = space_problem(path.parent, len(data))
        if why:
            return f"not rewritten ({why})"
        if not _write_unnamed(data, path, tmp):
            _write_named(data, tmp)
        os.replace(tmp, path)
        return ""
    except Exception as e:  # noqa: BLE001 -- any failure keeps the old file; the caller reports the note
        return f"not rewritten ({getattr(e, 'strerror', None) or e})"
    finally:
        if tmp.exists():
            tmp.unlink()
