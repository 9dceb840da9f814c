"""The results file that ``tiltwing fly`` streams (results.ResultsWriter, written chunk by chunk and never
rewritten) is the file xarray writes from the same records (``cf_encoded(build_dataset(...)).to_netcdf``): the
same variables in the same order, dimensions, dtypes, values bit for bit and attributes, read back by xarray;
the live file after every chunk holds exactly the records written so far; and the in-memory results the
command draws from (ResultsWriter.dataset, a results_table.Table) are the file's."""

import h5netcdf
import h5py
import numpy as np
import pytest
import xarray as xr

from tiltwing.results import Records, ResultsWriter, build_dataset, cf_encoded


@pytest.fixture(scope="module")
def records(layout):
    """1000 records of every state, output and section value drawn at random (no flight: the writer only
    stores what it is given), the phase a valid flag value."""
    rng = np.random.default_rng(15)
    n = 1000
    rec = Records(t=np.arange(n) * 0.01, y=rng.normal(size=(n, layout.n_y)), diag=rng.normal(size=(n, layout.n_diag)),
                  sec=rng.normal(size=(n, layout.n_blades, layout.n_points, 8)), layout=layout)
    from tiltwing.layout import OUT

    rec.diag[:, OUT._asdict()["phase"]] = rng.integers(0, 5, size=n)
    return rec


def _chunk(rec, i0, i1):
    return Records(t=rec.t[i0:i1], y=rec.y[i0:i1], diag=rec.diag[i0:i1], sec=rec.sec[i0:i1], layout=rec.layout)


def assert_same_file(a: xr.Dataset, b: xr.Dataset):
    assert list(a.variables) == list(b.variables)
    assert dict(a.sizes) == dict(b.sizes)
    for name, v in b.variables.items():
        w = a[name]
        assert w.dims == v.dims and w.dtype == v.dtype, name
        assert np.array_equal(w.values, v.values, equal_nan=v.dtype.kind == "f"), name
        assert w.attrs.keys() == v.attrs.keys(), name
        for k, x in v.attrs.items():
            assert np.array_equal(np.asarray(w.attrs[k]), np.asarray(x)), (name, k)
    assert a.attrs.keys() == b.attrs.keys()
    for k, x in b.attrs.items():
        assert np.array_equal(np.asarray(a.attrs[k]), np.asarray(x)), k


def test_the_streamed_file_is_the_file_xarray_writes(tmp_path, records):
    path, ref = tmp_path / "results.nc", tmp_path / "xarray.nc"
    attrs = dict(status="ok", step_s=1e-3, scenario_toml="[solver]\nend_time_s = 10.0  # ± Ω\n")
    writer = ResultsWriter(path, records.layout, max_records=1200, attrs=attrs)  # room left over, as a failed run
    for i0, i1 in ((0, 100), (100, 350), (350, 1000)):
        writer.append(_chunk(records, i0, i1))
        # the live file (opened as another process would: no lock) holds the records so far, nothing more
        with h5py.File(path, "r", locking=False) as h5, h5netcdf.File(h5, "r") as live:
            assert live.dimensions["time"].size == i1 and live.variables["time"].shape == (i1,)
            assert np.array_equal(live.variables["section_alpha"][...],
                                  build_dataset(_chunk(records, 0, i1)).section_alpha.values)
    writer.close(complete=True, reason="completed", attrs=dict(wall_time_s=1.5), records=records)
    assert writer.rewrite_note == ""
    cf_encoded(build_dataset(records, attrs=writer.attrs)).to_netcdf(ref, engine="h5netcdf")
    with xr.open_dataset(path, engine="h5netcdf") as a, xr.open_dataset(ref, engine="h5netcdf") as b:
        assert_same_file(a, b)
        assert int(a.attrs["complete"]) == 1 and a.attrs["reason"] == "completed"
        table = writer.dataset  # what the command draws from: the file's variables and attributes
        assert list(table.data_vars) == list(a.data_vars) and table.variables.keys() == a.variables.keys()
        assert table.attrs.keys() == a.attrs.keys()
        for name, v in a.variables.items():
            assert table[name].dims == v.dims and table[name].attrs.keys() == v.attrs.keys(), name
            assert np.array_equal(table[name].values, v.values), name
    with h5netcdf.File(path, "r") as f:  # a fixed time dimension: opening does not visit every variable
        assert not f.dimensions["time"].isunlimited() and f.dimensions["time"].size == 1000
