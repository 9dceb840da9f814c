"""The analysis subcommands end to end (cli_analysis.py): what they print and write."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from tiltwing.cli import main


def test_trim_prints_the_report_and_writes_netcdf(tmp_path, capsys, hover):
    out = tmp_path / "trim.nc"
    assert main(["trim", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "collective_deg" in text and "shaft_power_W" in text
    ds = xr.open_dataset(out)
    assert float(ds.collective_deg) == pytest.approx(np.degrees(hover.collective), abs=1e-6)
    assert ds.shaft_power_W.attrs["units"] == "W"


def test_modes_floquet_names_the_modes(capsys):
    assert main(["modes", "--floquet"]) == 0
    text = capsys.readouterr().out
    assert "lag" in text and "flap" in text


def test_campbell_and_corridor_write_dataset_and_figure(tmp_path, capsys):
    assert main(["modes", "--campbell", "--vacuum", "--out", str(tmp_path / "m")]) == 0
    ds = xr.open_dataset(tmp_path / "m" / "campbell.nc")
    assert ds.frequency_rad_s.attrs["units"] == "rad/s" and (tmp_path / "m" / "campbell.png").stat().st_size > 0
    assert len(ds.rotor_speed_rad_s) == 12
    assert main(["corridor", "--tilts-deg", "0", "--speeds-kt", "0,20", "--power-kw", "800", "--workers", "1",
                 "--out", str(tmp_path / "c")]) == 0
    ds = xr.open_dataset(tmp_path / "c" / "corridor.nc")
    assert list(ds.reason.values[0]) == ["inside", "wing stall"]
    assert (tmp_path / "c" / "corridor.png").stat().st_size > 0


def test_modes_ground_resonance_prints_both_bands(capsys):
    """The packaged aircraft with a 100 N m s/rad lag damper: unstable above 46.3 rad/s (1.16 x nominal) in
    the model and in the reference alike; with its own 2500, stable up to 1.5 x nominal."""
    assert main(["modes", "--ground-resonance", "--lag-dampers", "100,2500"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert "46.32-60.00 | 46.32-60.00" in lines[1]
    assert "stable | stable" in lines[2]
