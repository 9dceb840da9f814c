"""The Python API cannot hide a failure (issue 14): simulate() raises a typed exception carrying the partial
Dataset, or with check=False returns it with a status; it runs the command line's checks, keeps the warnings,
keeps the records done on Ctrl-C, and takes files and dicts."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import write

import tiltwing
from tiltwing import ConfigError, FlightFailed, FlightInterrupted, ManoeuvreMissed, simulate

SHORT = {"solver": {"end_time_s": 2.0}}


@pytest.fixture(scope="module")
def short_ds():
    return simulate(None, SHORT)


def test_dict_and_path_inputs(tmp_path, short_ds):
    """simulate(dict) and simulate("file.toml") fly the same as the loaded objects, bit for bit."""
    s = write(tmp_path / "s.toml", "[solver]\nend_time_s = 2.0\n")
    a = write(tmp_path / "a.toml", "# the packaged aircraft\n")
    ds = simulate(str(a), s)
    assert short_ds.attrs["status"] == "ok" and int(short_ds.attrs["complete"]) == 1
    assert np.array_equal(ds.flap.values, short_ds.flap.values) and ds.sizes["time"] == 201


@pytest.mark.parametrize("bad", [42, ["solver"], b"s.toml"])
def test_wrong_input_type_says_what_is_expected(bad):
    with pytest.raises(TypeError, match=r"scenario must be an scenario .*a dict of its TOML tables.*a TOML file"):
        simulate(None, bad)


def test_missing_file_is_a_config_error(tmp_path):
    with pytest.raises(ConfigError, match="file not found"):
        simulate(tmp_path / "nope.toml")


def test_same_checks_as_the_command_line():
    """Cross-file, run-size and feasibility checks run before anything is flown."""
    with pytest.raises(ConfigError, match="controller.thrust_max_N"):
        simulate({"fuselage": {"mass_kg": 98000.0}}, SHORT)  # 100 t: the default thrust limit is below the weight
    with pytest.raises(ConfigError, match="rig.initial_flap_deg"):
        simulate(None, {"rig": {"initial_flap_deg": [0.0, 0.0]}, **SHORT})


def test_divergence_at_once_raises_with_the_partial_dataset(unchecked_steps):
    """A gear damper far past the step's stability limit diverges in the first steps: FlightFailed, whose
    Dataset ends at the failing record, complete=0, with the failure named (docs/reliability.md, section 6)."""
    with pytest.raises(FlightFailed) as e:
        simulate({"landing_gear": {"damping_x_N_s_per_m": 4e7}}, SHORT)
    ds = e.value.dataset
    assert "numerical failure at t = " in str(e.value)
    assert int(ds.attrs["complete"]) == 0 and ds.attrs["status"] == "numerical failure"
    assert ds.attrs["failure_time_s"] < 0.1 and ds.sizes["time"] < 10
    lax = simulate({"landing_gear": {"damping_x_N_s_per_m": 4e7}}, SHORT, check=False)
    assert lax.attrs["status"] == "numerical failure" and lax.sizes["time"] == ds.sizes["time"]


def test_interrupt_keeps_the_records_done():
    """Ctrl-C after the first chunk: FlightInterrupted (a KeyboardInterrupt) with the 100 records of that chunk,
    equal to the same records of an uninterrupted run."""
    def stop(sim):
        raise KeyboardInterrupt

    with pytest.raises(FlightInterrupted) as e:
        simulate(None, SHORT, progress=stop)
    assert isinstance(e.value, KeyboardInterrupt)
    ds = e.value.dataset
    assert ds.sizes["time"] == 100 and int(ds.attrs["complete"]) == 0 and ds.attrs["status"] == "interrupted"
    ref = simulate(None, SHORT)
    assert np.array_equal(ds.altitude.values, ref.altitude.values[:100])


@pytest.fixture(scope="module")
def three_blades():
    """12 s (to the end of the hover) with 3 blades: the thrust limit (C_T/sigma = 0.16) holds the climb back and
    the hover misses 200 ft by more than 3 ft (docs/model.md, "Blade count"), with thrust-limit warnings."""
    return {"rotor": {"blades": 3}}, {"solver": {"end_time_s": 12.0}}


def test_missed_manoeuvre_raises(three_blades):
    a, s = three_blades
    with pytest.raises(ManoeuvreMissed) as e:
        simulate(a, s)
    missed = {c.name: c for c in e.value.missed}
    assert "hover_altitude_error_ft" in missed and missed["hover_altitude_error_ft"].value > 3.0
    ds = e.value.dataset
    assert int(ds.attrs["complete"]) == 1 and ds.attrs["manoeuvre"] == "missed"
    assert "hover_altitude_error_ft" in ds.attrs["manoeuvre_missed"] and "<= 3 ft from 200 ft" in str(e.value)
    # the warnings stay in the Dataset: the thrust command held at its limit in the climb
    assert int(ds.attrs["n_warnings"]) >= 1 and "thrust_upper" in ds.attrs["warnings"]


def test_flown_manoeuvre_marked(short_ds):
    assert short_ds.attrs["manoeuvre"] == "flown" and short_ds.attrs["manoeuvre_missed"] == ""


def test_exceptions_exported():
    assert issubclass(ManoeuvreMissed, FlightFailed) and issubclass(FlightFailed, RuntimeError)
    assert {"FlightFailed", "ManoeuvreMissed", "FlightInterrupted"} <= set(tiltwing.__all__)


def test_missed_manoeuvre_exit_4(tmp_path, run_main, three_blades):
    """The command line: the run completes (complete=1), the missed criterion and its miss are named, exit 4."""
    import xarray as xr

    a = write(tmp_path / "a.toml", "[rotor]\nblades = 3\n")
    s = write(tmp_path / "s.toml", "[solver]\nend_time_s = 10.5\n")  # into the hover: judged
    rc, out, err = run_main("fly", "--aircraft", a, "--scenario", s, "--out", tmp_path / "o", "--quiet", "--no-plots")
    assert rc == 4, err
    assert "NOT MET: hover_altitude_error_ft" in out and "the manoeuvre was not flown" in err
    assert f"files written to {tmp_path / 'o'}/: results.nc" in out
    ds = xr.load_dataset(tmp_path / "o" / "results.nc", engine="h5netcdf")
    assert int(ds.attrs["complete"]) == 1 and ds.sizes["time"] == 1051
    assert ds.attrs["manoeuvre"] == "missed" and "NOT MET: hover_altitude_error_ft" in ds.attrs["manoeuvre_missed"]
