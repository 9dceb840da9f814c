"""``tiltwing fly`` draws its CSV and figures from the results it has just written (ResultsWriter.dataset, a
results_table.Table: no xarray), not from the file read back (issue 15: a fast command). The claim that makes
this sound: the file holds exactly those results, so what is drawn from memory is, byte for byte, what would
be drawn from the file read with xarray."""

import errno
import subprocess
import sys

import pytest
import tomli_w
import xarray as xr

from tiltwing import figure_jobs, plots
from tiltwing.cli import main
from tiltwing.config import load_scenario
from tiltwing.plots import write_figures
from tiltwing.results import write_csv


@pytest.mark.parametrize("forked", [True, False])
def test_outputs_from_memory_equal_outputs_from_the_file(tmp_path, monkeypatch, one_second, forked):
    """... and the figures are the same bytes whether a forked process draws a share of them or not."""
    monkeypatch.setattr(figure_jobs, "idle_core", lambda: forked)
    out, again = tmp_path / "out", tmp_path / "again"
    assert main(["fly", "--scenario", str(one_second), "--out", str(out), "--quiet", "--csv"]) == 0
    again.mkdir()
    ds = xr.load_dataset(out / "results.nc", engine="h5netcdf")
    write_csv(ds, again / "results.csv")
    figures = write_figures(ds, again)
    assert len(figures) == 5
    for f in [again / "results.csv", *figures]:
        assert (out / f.name).read_bytes() == f.read_bytes(), f.name


def test_the_command_does_not_import_dask_but_keeps_it_for_callers():
    """As its own process the command marks Dask absent (xarray would import dask and distributed, 1.5-2 s);
    called in-process (argv given) it leaves Dask alone."""
    code = ("import sys; from tiltwing import cli; sys.argv = ['tiltwing', 'config', 'scenario']; cli.main(); "
            "print('dask' in sys.modules and sys.modules['dask'] is None)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert r.stdout.strip().splitlines()[-1] == "True"
    code = ("import sys; from tiltwing import cli; cli.main(['config', 'scenario']); "
            "print(sys.modules.get('dask', 'untouched'))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert r.stdout.strip().splitlines()[-1] == "untouched"


@pytest.fixture(scope="module")
def one_second(tmp_path_factory):
    d = load_scenario().model_dump(mode="json", exclude_none=True)
    d["solver"]["end_time_s"] = 1.0
    s = tmp_path_factory.mktemp("scenario") / "s.toml"
    s.write_text(tomli_w.dumps(d))
    return s


def _broken(exc):
    def draw(ds):
        raise exc

    return draw


@pytest.mark.parametrize("forked", [True, False])
def test_a_failing_figure_is_named_and_the_others_and_the_results_kept(tmp_path, monkeypatch, capsys, one_second,
                                                                       forked):
    """A bug in one figure (the dashboard, drawn in the forked process or in this one): exit 1, the figure named
    with the reason, its traceback in the error log, the four other figures written, the results complete."""
    monkeypatch.setattr(figure_jobs, "idle_core", lambda: forked)
    monkeypatch.setattr(plots, "FIGURES", tuple((n, _broken(RuntimeError("broken on purpose")) if n == "dashboard.png"
                                                  else d, dpi) for n, d, dpi in plots.FIGURES))
    out = tmp_path / "out"
    assert main(["fly", "--scenario", str(one_second), "--out", str(out), "--quiet"]) == 1
    err = capsys.readouterr().err
    assert "figure dashboard.png not written: RuntimeError: broken on purpose" in err
    assert f"the results in {out / 'results.nc'} are complete" in err
    assert "broken on purpose" in (out / "tiltwing-error.log").read_text()
    assert sorted(p.name for p in out.glob("*.png")) == ["disk_alpha.png", "fig4_flight_path.png", "fig5_thrust.png",
                                                         "fig6_flap.png"]
    assert int(xr.load_dataset(out / "results.nc", engine="h5netcdf").attrs["complete"]) == 1


def test_a_figure_that_cannot_be_written_is_a_write_error(tmp_path, monkeypatch, capsys, one_second):
    """No room for a figure (ENOSPC while saving): exit 5, named; the other figures and the results kept."""
    monkeypatch.setattr(figure_jobs, "idle_core", lambda: True)
    full = OSError(errno.ENOSPC, "No space left on device")
    monkeypatch.setattr(plots, "FIGURES", tuple((n, _broken(full) if n == "fig4_flight_path.png" else d, dpi)
                                                for n, d, dpi in plots.FIGURES))
    out = tmp_path / "out"
    assert main(["fly", "--scenario", str(one_second), "--out", str(out), "--quiet"]) == 5
    err = capsys.readouterr().err
    assert "figure fig4_flight_path.png not written: OSError: [Errno 28] No space left on device" in err
    assert len(list(out.glob("*.png"))) == 4 and not (out / "tiltwing-error.log").exists()
