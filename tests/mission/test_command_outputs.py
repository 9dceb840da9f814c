"""``tiltwing fly`` draws its CSV and figures from the Dataset it has just written (ResultsWriter.dataset), not
from the file read back (issue 15: a fast command). The claim that makes this sound: the file holds exactly
that Dataset, so what is drawn from memory is, byte for byte, what would be drawn from the file."""

import subprocess
import sys

import tomli_w
import xarray as xr

from tiltwing.cli import main
from tiltwing.config import load_scenario
from tiltwing.plots import write_figures
from tiltwing.results import write_csv


def test_outputs_from_memory_equal_outputs_from_the_file(tmp_path):
    d = load_scenario().model_dump(mode="json", exclude_none=True)
    d["solver"]["end_time_s"] = 1.0
    s = tmp_path / "s.toml"
    s.write_text(tomli_w.dumps(d))
    out, again = tmp_path / "out", tmp_path / "again"
    assert main(["fly", "--scenario", str(s), "--out", str(out), "--quiet", "--csv"]) == 0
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
