"""Hostile environments (issue 14), each in a real subprocess: a Numba cache folder that cannot be written, a
file-size limit (``ulimit -f``) and a full disk (a small tmpfs, mounted for the test; skipped where mount is
not allowed), SIGHUP and SIGQUIT during a run (and the live file read meanwhile), SIGKILL as the file is closed. Exit codes as in docs/reliability.md; no traceback, no signal death;
every chunk written stays readable, equal bit for bit to an uninterrupted run."""

from __future__ import annotations

import contextlib
import signal
import subprocess
import sys

import numpy as np
import pytest
import xarray as xr
from conftest import SLOW_FLIGHT, Running, env, write

from tiltwing import simulate
from tiltwing.results import REASON_RUNNING

THREE_S = "[solver]\nend_time_s = 3.0\n"

#: ``python -c`` program: the CLI with the space checks off, as if the disk filled up during the run
NO_SPACE_CHECK = ("import sys, tiltwing.atomic_files as A; A.space_problem = lambda f, n: None; "
                  "from tiltwing.cli import main; sys.exit(main(sys.argv[1:]))")


def run_py(args, limit_kb=None, extra_env=None, timeout=180):
    """``python ARGS`` with an optional file-size limit (``ulimit -f``, 1 kB blocks, as bash counts them)."""
    def limit():
        import resource

        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_kb * 1024, limit_kb * 1024))

    e = env()
    e.update(extra_env or {})
    return subprocess.run([sys.executable, *map(str, args)], env=e, capture_output=True, text=True,
                          timeout=timeout, preexec_fn=limit if limit_kb else None)


def load(p):
    return xr.load_dataset(p, engine="h5netcdf")


@pytest.fixture(scope="module")
def reference_3s():
    return simulate(None, {"solver": {"end_time_s": 3.0}})


def assert_prefix(ds, ref):
    """Whole chunks (100 records), finite, equal bit for bit to the uninterrupted run."""
    n = ds.sizes["time"]
    assert n >= 100 and n % 100 == 0, n
    for name in ("altitude", "flap", "section_alpha", "thrust"):
        assert np.array_equal(ds[name].values, ref[name].values[:n]), name


@contextlib.contextmanager
def tmpfs(path, size_kb, options=""):
    path.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size_kb}k{options}", "tmpfs", str(path)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here ({r.stderr.strip()}); the file-size limit tests cover the case")
    try:
        yield path
    finally:
        subprocess.run(["umount", "-l", str(path)], capture_output=True)


# --- the compiled-kernel cache -------------------------------------------------------------------------------
def test_unwritable_numba_cache_falls_back(tmp_path):
    """NUMBA_CACHE_DIR under a file (cannot be created): one warning naming it and the folder used instead."""
    blocker = write(tmp_path / "a_file", "x")
    r = run_py(["-m", "tiltwing", "--help"], extra_env={"NUMBA_CACHE_DIR": str(blocker / "cache")})
    assert r.returncode == 0 and "Traceback" not in r.stderr and "exit codes" in r.stdout
    warnings = [x for x in r.stderr.splitlines() if "warning" in x]
    assert len(warnings) == 1 and str(blocker / "cache") in warnings[0] and "using " in warnings[0]


def test_no_writable_cache_anywhere(tmp_path):
    """No writable folder at all (cluster node, system-wide install): the package imports, the kernels would
    compile in memory, one warning."""
    blocker = write(tmp_path / "a_file", "x")
    code = (f"import tempfile; tempfile.tempdir = {str(blocker / 'tmp')!r}; "
            "import tiltwing, tiltwing.timeloop, tiltwing._cache as c; print('cache', c.CACHE_DIR)")
    r = run_py(["-c", code], extra_env={"NUMBA_CACHE_DIR": str(blocker / "n"), "XDG_CACHE_HOME": str(blocker / "x")})
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "cache None" and r.stderr.count("warning") == 1
    assert "no folder for the compiled-kernel cache can be written" in r.stderr


# --- file-size limits and full disks ---------------------------------------------------------------------------
def test_file_size_limit_refused_before_flying(tmp_path):
    s = write(tmp_path / "s.toml", THREE_S)
    r = run_py(["-m", "tiltwing", "fly", "--scenario", s, "--out", tmp_path / "o", "--quiet"], limit_kb=500)
    assert r.returncode == 5, r.stderr
    assert "no room for the results" in r.stderr and "file-size limit of this process (ulimit -f) is 0.5 MB" in r.stderr
    assert "nothing was flown" in r.stderr and not (tmp_path / "o" / "results.nc").exists()


def test_file_size_limit_during_the_run(tmp_path, reference_3s):
    """The limit reached after the first chunk: exit 5 (not SIGXFSZ, not a segmentation fault), the first
    chunk kept readable, complete=0 with the reason."""
    s = write(tmp_path / "s.toml", THREE_S)
    r = run_py(["-c", NO_SPACE_CHECK, "fly", "--scenario", s, "--out", tmp_path / "o", "--quiet", "--no-plots"],
               limit_kb=400)
    assert r.returncode == 5, r.stderr
    assert "Traceback" not in r.stderr and "File too large" in r.stderr and "are kept in" in r.stderr
    ds = load(tmp_path / "o" / "results.nc")
    assert int(ds.attrs["complete"]) == 0 and ds.attrs["reason"].startswith("cannot write the results")
    assert_prefix(ds, reference_3s)


def test_full_disk(tmp_path, reference_3s, run_main):
    """A 1 MB tmpfs with 0.4 MB free: refused before flying; when it fills during the run (the check off, as if
    another program filled it), exit 5 with the chunks written readable; a read-only mount refused as --out."""
    s = write(tmp_path / "s.toml", THREE_S)
    with tmpfs(tmp_path / "disk", 1024) as disk:
        (disk / "filler").write_bytes(b"\0" * 600_000)
        rc, _, err = run_main("fly", "--scenario", s, "--out", disk / "o", "--quiet")
        assert rc == 5 and "MB free" in err and "nothing was flown" in err, err
        r = run_py(["-c", NO_SPACE_CHECK, "fly", "--scenario", s, "--out", disk / "o", "--quiet", "--no-plots"])
        assert r.returncode == 5 and "No space left on device" in r.stderr and "Traceback" not in r.stderr
        ds = load(disk / "o" / "results.nc")
        assert int(ds.attrs["complete"]) == 0
        assert_prefix(ds, reference_3s)
    with tmpfs(tmp_path / "ro", 64, ",ro") as ro:
        rc, _, err = run_main("fly", "--scenario", s, "--out", ro / "o", "--quiet")
        assert rc == 2 and "--out" in err and "Read-only file system" in err, err


# --- signals ---------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("sig, code, reason", [(signal.SIGHUP, 129, "hung up (SIGHUP)"),
                                               (signal.SIGQUIT, 131, "quit (SIGQUIT)")])
def test_sighup_sigquit_close_the_file(tmp_path, sig, code, reason):
    """The file says why it stopped (not "running" forever); while the run goes it can be read (no HDF5 lock)."""
    s = write(tmp_path / "s.toml", SLOW_FLIGHT)
    run = Running("fly", "--scenario", s, "--out", tmp_path / "o", "--no-plots")
    run.wait_for_chunks(1)
    live = load(tmp_path / "o" / "results.nc")  # the live file, as `tiltwing plot` or xarray would open it
    assert live.sizes["time"] >= 100 and live.attrs["reason"] == REASON_RUNNING
    run.p.send_signal(sig)
    rc, err = run.finish()
    assert rc == code, err
    assert "Traceback" not in err and reason in err
    ds = load(tmp_path / "o" / "results.nc")
    assert int(ds.attrs["complete"]) == 0 and ds.attrs["reason"] == reason
    assert ds.sizes["time"] % 100 == 0 and np.array_equal(ds.altitude.values[:100], live.altitude.values[:100])


KILL_AT_CLOSE = ("import os, signal, sys, tiltwing.results as R\n"
                 "R.ResultsWriter.close = lambda self, *a, **k: os.kill(os.getpid(), signal.SIGKILL)\n"
                 "from tiltwing.cli import main\n"
                 "sys.exit(main(sys.argv[1:]))\n")


def test_kill_when_the_file_is_closed(tmp_path, reference_3s):
    """SIGKILL as the results file is to be closed, after the last chunk: the file as streamed, never closed, is
    whole (every record, bit for bit) and says the run was cut short (complete=0, the running reason); no
    temporary file beside it (nothing is rewritten)."""
    s = write(tmp_path / "s.toml", THREE_S)
    r = run_py(["-c", KILL_AT_CLOSE, "fly", "--scenario", s, "--out", tmp_path / "o", "--quiet", "--no-plots"])
    assert r.returncode == -signal.SIGKILL
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == ["results.nc"]
    ds = load(tmp_path / "o" / "results.nc")
    assert int(ds.attrs["complete"]) == 0 and ds.attrs["reason"] == REASON_RUNNING and ds.sizes["time"] == 301
    assert np.array_equal(ds.flap.values, reference_3s.flap.values)


def test_stale_temporary_removed(tmp_path):
    """A temporary file of a killed rewrite (the named route) is removed by the next writer in the folder."""
    from tiltwing.atomic_files import remove_stale_temporaries

    dead = 2**22 + 12345  # above the default pid_max: no such process
    stale = write(tmp_path / f".results.nc.rewrite-{dead}.tmp", "half a file")
    other = write(tmp_path / f".other.nc.rewrite-{dead}.tmp", "not ours")
    assert remove_stale_temporaries(tmp_path / "results.nc") == [stale]
    assert not stale.exists() and other.exists()


def test_sigterm_while_the_file_is_closed(tmp_path, run_main, monkeypatch):
    """SIGTERM arriving while the results file is closed: held until the file is whole, then
    honoured (exit 143), the results complete."""
    import os

    from tiltwing.results import ResultsWriter

    real = ResultsWriter.close

    def close_under_sigterm(self, *args, **kwargs):
        os.kill(os.getpid(), signal.SIGTERM)  # the handler runs at once, inside the critical section: held
        return real(self, *args, **kwargs)

    monkeypatch.setattr(ResultsWriter, "close", close_under_sigterm)
    s = write(tmp_path / "s.toml", "[solver]\nend_time_s = 1.0\n")
    rc, out, err = run_main("fly", "--scenario", s, "--out", tmp_path / "o", "--quiet")
    assert rc == 143, err
    assert "terminated (SIGTERM) as the run ended" in err and "are complete" in err
    ds = load(tmp_path / "o" / "results.nc")
    assert int(ds.attrs["complete"]) == 1 and ds.sizes["time"] == 101
    assert not list((tmp_path / "o").glob("*.png"))  # stopped before the figures


def test_standard_output_full_or_closed():
    """stdout on a full device (/dev/full) or a pipe closed by the reader: exit 5 with one line, no traceback."""
    with open("/dev/full", "w") as full:
        r = subprocess.run([sys.executable, "-m", "tiltwing", "config", "aircraft"], stdout=full,
                           stderr=subprocess.PIPE, text=True, env=env(), timeout=120)
    assert r.returncode == 5 and r.stderr == ("tiltwing: error: cannot write the standard output: No space left "
                                              "on device\n")
    p = subprocess.Popen([sys.executable, "-m", "tiltwing", "config", "scenario"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, env=env())
    p.stdout.close()  # the reader went away (as `| head -0` does)
    err = p.stderr.read().decode()
    assert p.wait(timeout=120) == 5 and "cannot write the standard output: Broken pipe" in err and "Traceback" not in err
