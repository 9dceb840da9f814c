"""Where the commands write: output folders and files checked before anything is written (docs/reliability.md).

Each check raises ``OutputError`` with a message naming the option, the path and what is wrong, and the exit
code: 2 for a path the user can fix (a file where a folder is expected, a missing folder, a symbolic link in
the way, no write permission, a name too long), 5 when the disk or a quota is full (atomic_files.write_error).
Nothing is ever written through a symbolic link to a results file: ``--overwrite`` replaces files, not what a
link points to.
"""

from __future__ import annotations

import errno
import os
from pathlib import Path

from .atomic_files import write_error

EXIT_INPUT, EXIT_WRITE = 2, 5  # the command line's codes (cli.EXIT_CODES)
NAME_MAX = 255  #: bytes in one file or folder name (Linux file systems; os.pathconf PC_NAME_MAX)


class OutputError(Exception):
    def __init__(self, message: str, code: int = EXIT_INPUT):
        super().__init__(message)
        self.code = code


def _reason(e: OSError) -> str:
    if e.errno == errno.ENAMETOOLONG:
        return "the name is too long for the file system"
    return e.strerror or str(e)


def _code(e: OSError) -> int:
    return EXIT_WRITE if write_error(e) else EXIT_INPUT


def _printable(p) -> str:
    text = str(p)
    return text if text.isprintable() else repr(text)


def check_names(path: Path, option: str) -> None:
    """Every part of ``path`` within the file system's name limit (before anything stats it: a stat of an
    over-long name raises instead of answering)."""
    for part in Path(path).parts:
        n = len(os.fsencode(part))
        if n > NAME_MAX:
            raise OutputError(f"{option} {_printable(path)}: the name {_printable(part[:20])}... is {n} bytes, "
                              f"the file system allows {NAME_MAX}")


def ensure_folder(folder: Path, option: str) -> Path:
    """Create ``folder`` if needed; it must be a writable folder."""
    folder = Path(folder)
    shown = _printable(folder)
    check_names(folder, option)
    if folder.exists() and not folder.is_dir():
        raise OutputError(f"{option} {shown}: cannot create the output folder: a file of that name is in the way")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except (OSError, ValueError) as e:
        if isinstance(e, ValueError):
            raise OutputError(f"{option} {shown}: not a usable path ({e})") from None
        raise OutputError(f"{option} {shown}: cannot create the output folder: {_reason(e)}", _code(e)) from None
    if not os.access(folder, os.W_OK | os.X_OK):
        raise OutputError(f"{option} {shown}: the folder cannot be written (read-only or no permission); "
                          f"choose another {option}")
    return folder


def check_target(path: Path, overwrite: bool, option: str) -> Path:
    """A file about to be written: not a folder, not a symbolic link, not existing unless ``overwrite``."""
    path = Path(path)
    shown = _printable(path)
    check_names(path, option)
    if path.is_symlink():
        raise OutputError(f"{option}: {shown} is a symbolic link (to {_printable(os.readlink(path))}); tiltwing "
                          "does not write through links: remove it or choose another name")
    if path.is_dir():
        raise OutputError(f"{option}: {shown} is a folder where a file is to be written; remove it or choose "
                          "another name")
    if path.exists() and not overwrite:
        raise OutputError(f"{shown} exists; pass --overwrite to replace it, or choose another {option}")
    return path


def prepare_results(folder: Path, name: str, overwrite: bool, option: str = "--out") -> Path:
    """The results file ``folder/name`` of a run, its folder created and writable."""
    folder = Path(folder)
    ensure_folder(folder, option)
    return check_target(folder / name, overwrite, option)


def prepare_file(path: Path, overwrite: bool, option: str) -> Path:
    """A single output file (``config -o``): its folder must exist (a typo is not silently created)."""
    path = Path(path)
    check_names(path, option)
    if path.is_dir():
        raise OutputError(f"{option} {_printable(path)}: is a folder; give a file name, e.g. "
                          f"{_printable(path / 'aircraft.toml')}")
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        what = "is a file" if parent.exists() else "does not exist"
        raise OutputError(f"{option} {_printable(path)}: the folder {_printable(parent)} {what}; create it first")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise OutputError(f"{option} {_printable(path)}: the folder {_printable(parent)} cannot be written")
    return check_target(path, overwrite, option)


def write_text(path: Path, text: str, option: str) -> None:
    """Write a small text file, an OSError becoming an OutputError."""
    try:
        Path(path).write_text(text, encoding="utf-8")
    except OSError as e:
        raise OutputError(f"{option} {_printable(path)}: cannot write: {_reason(e)}", _code(e)) from None
