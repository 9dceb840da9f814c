"""The results dataset: every variable has units and a long name, docs/outputs.md lists them all, and the
files written (netCDF, CSV) read back."""

from pathlib import Path

import numpy as np
import xarray as xr

from tiltwing.config import load_aircraft, scenario_from_dict
from tiltwing.results import OUTPUTS_HEADER, output_table_markdown, write_csv, write_netcdf
from tiltwing.timeloop import simulate

DOC = Path(__file__).resolve().parents[2] / "docs" / "outputs.md"


def short_run():
    return simulate(load_aircraft(), scenario_from_dict({"solver": {"end_time_s": 0.02}}))


def test_units_and_names_everywhere_and_doc_current(tmp_path):
    ds = short_run()
    for name, v in list(ds.data_vars.items()) + list(ds.coords.items()):
        assert v.attrs.get("units"), name
        assert v.attrs.get("long_name"), name
    assert DOC.read_text() == OUTPUTS_HEADER + output_table_markdown(ds) + "\n", \
        "docs/outputs.md is stale: run .venv/bin/python -m tiltwing.results docs/outputs.md"
    required = ["x", "altitude", "u", "w", "tilt", "rotor_speed", "azimuth", "collective", "thrust",
                "thrust_command", "CT", "CT_command", "induced_velocity", "flap", "lag", "pitch", "shaft_torque",
                "rotor_power", "tilt_torque", "pitch_link_moment", "wing_lift", "wing_drag", "wing_alpha", "phase"]
    for name in required:
        assert name in ds, name
    assert ds.flap.dims == ("time", "blade")


def test_netcdf_and_csv_round_trip(tmp_path):
    ds = short_run()
    write_netcdf(ds, tmp_path / "r.nc")
    back = xr.load_dataset(tmp_path / "r.nc", engine="h5netcdf")
    assert np.array_equal(back.flap.values, ds.flap.values)
    assert back.thrust.attrs["units"] == "N"
    write_csv(ds, tmp_path / "r.csv")
    header = (tmp_path / "r.csv").read_text().splitlines()[0].split(",")
    assert "thrust [N]" in header and "flap_0 [degree]" in header
    data = np.loadtxt(tmp_path / "r.csv", delimiter=",", skiprows=1)
    assert np.allclose(data[:, header.index("thrust [N]")], ds.thrust.values)


def test_figures_are_drawn(tmp_path):
    from tiltwing.plots import write_figures

    ds = simulate(load_aircraft(), scenario_from_dict({"solver": {"end_time_s": 7.0}}))
    made = write_figures(ds, tmp_path)
    names = sorted(p.name for p in made)
    assert names == ["dashboard.png", "disk_alpha.png", "fig4_flight_path.png", "fig5_thrust.png", "fig6_flap.png"]
    for p in made:
        assert p.stat().st_size > 10_000  # a drawn figure, not an empty canvas
