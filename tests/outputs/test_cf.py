"""The results file follows the CF conventions 1.10 (issue 14, "Results files for every tool"): checked by the
IOOS compliance checker (its cf:1.10 suite, offline with its packaged standard-name table), the units by
UDUNITS-2 (cf_units) against the values they label, the text attributes read as netCDF characters."""

import h5py
import numpy as np
import pytest
import xarray as xr

from tiltwing.flight_control import PHASES
from tiltwing.results import cf_encoded

#: the one message the checker is allowed: it takes any variable named "time" for a CF time coordinate, which
#: needs "<unit> since <epoch>" units; ours is elapsed simulated time in s with no calendar epoch (an epoch
#: would make every reader decode it to dates). CF 4.4 itself identifies time by its units, not its name.
ALLOWED = {"Coordinate variable 'time' should have standard_name='time', found: 'None'"}


@pytest.fixture(scope="module")
def cf_file(synthetic_ds, tmp_path_factory):
    """A results dataset written with its text attributes as characters (results.cf_encoded)."""
    path = tmp_path_factory.mktemp("cf") / "results.nc"
    ds = synthetic_ds.copy()
    ds.attrs.update(reason="stopped: Ω above 45 rad/s ± 1 %", empty="")  # non-ASCII and empty text too
    cf_encoded(ds).to_netcdf(path, engine="h5netcdf")
    return path


def cf_problems(path) -> list[str]:
    """Messages of every cf:1.10 check the file fails (errors and warnings), from the IOOS checker."""
    from compliance_checker.cf.cf_1_10 import CF1_10Check
    from compliance_checker.runner import CheckSuite

    suite = CheckSuite()
    suite.checkers = {"cf:1.10": CF1_10Check}  # only the CF suite (the others are slow to load, and not ours)
    groups, errors = suite.run_all(suite.load_dataset(str(path)), ["cf:1.10"], skip_checks=[])["cf:1.10"]
    assert not errors, errors  # a check that crashed is not a pass
    failed = []
    for r in groups:
        passed, total = r.value if isinstance(r.value, tuple) else (int(bool(r.value)), 1)
        if passed < total:
            failed.extend(r.msgs)
    return failed


def test_cf_checker_finds_nothing_but_the_time_name(packaged_flight):
    problems = set(cf_problems(packaged_flight / "results.nc"))  # the file 'tiltwing fly' wrote
    assert problems <= ALLOWED, sorted(problems - ALLOWED)


def test_units_are_udunits_and_mean_what_the_values_are(synthetic_ds):
    import cf_units

    for name, v in synthetic_ds.variables.items():
        cf_units.Unit(v.attrs["units"])  # raises on a unit UDUNITS-2 cannot parse (as "deg" or "kt/s")
    ds = synthetic_ds.copy(deep=True)
    pairs = [("altitude_ft", "altitude", "m"), ("speed_kt", "u", "m s-1"), ("altitude_command_ft", "altitude_command", "m")]
    for customary, si, unit in pairs:
        ds[si].values[:] = np.linspace(0.0, 61.0, ds.sizes["time"])
        ds[customary].values[:] = ds[si].values / {"m": 0.3048, "m s-1": 0.514444}[unit]
        converted = cf_units.Unit(ds[customary].attrs["units"]).convert(ds[customary].values, cf_units.Unit(unit))
        assert np.allclose(converted, ds[si].values, rtol=1e-5), customary  # KT = 0.514444 vs 1852/3600
    assert cf_units.Unit(ds.tilt.attrs["units"]).convert(90.0, cf_units.Unit("rad")) == pytest.approx(np.pi / 2)
    assert cf_units.Unit(ds.rotor_power.attrs["units"]).convert(1.0, cf_units.Unit("N m s-1")) == 1.0


def test_text_attributes_are_characters_and_read_back_as_text(cf_file, synthetic_ds):
    with h5py.File(cf_file) as f:
        objects = [f, *(f[name] for name in synthetic_ds.variables)]
        text = 0
        for obj in objects:
            for key in obj.attrs:
                tid = obj.attrs.get_id(key).get_type()
                if isinstance(tid, h5py.h5t.TypeStringID):
                    assert not tid.is_variable_str(), (obj.name, key)  # NC_CHAR, not NC_STRING
                    text += 1
        assert text > 100
    back = xr.load_dataset(cf_file, engine="h5netcdf")
    assert back.attrs["Conventions"] == "CF-1.10"
    assert back.attrs["aircraft_toml"] == synthetic_ds.attrs["aircraft_toml"]  # multi-line text intact
    assert back.attrs["reason"] == "stopped: Ω above 45 rad/s ± 1 %" and back.attrs["empty"] == ""
    import netCDF4  # netCDF-C's reading, the one ncdump and most tools share

    with netCDF4.Dataset(cf_file) as nc:
        assert nc.getncattr("reason") == back.attrs["reason"] and nc["flap"].getncattr("units") == "degree"
    assert back.flap.attrs["units"] == "degree" and back.u.attrs["units"] == "m s-1"
    assert np.array_equal(back.flap.values, synthetic_ds.flap.values)


def test_phase_is_a_cf_flag_variable(cf_file):
    back = xr.load_dataset(cf_file, engine="h5netcdf")
    ph = back.phase
    assert ph.attrs["flag_values"].dtype == ph.dtype == np.int8
    assert list(ph.attrs["flag_values"]) == list(range(len(PHASES)))
    assert ph.attrs["flag_meanings"].split() == list(PHASES)
    assert set(np.unique(ph.values)) <= set(ph.attrs["flag_values"])


def test_standard_names_only_from_the_table(synthetic_ds):
    from compliance_checker.cf.util import StandardNameTable

    table = StandardNameTable()
    named = {n: v.attrs["standard_name"] for n, v in synthetic_ds.variables.items() if "standard_name" in v.attrs}
    assert set(named) == {"x", "u", "speed_kt", "altitude", "altitude_ft", "w"}
    for name, std in named.items():
        assert table.get(std) is not None, (name, std)


def test_the_checker_sees_what_the_issue_reported(tmp_path):
    """Negative control: a file as tiltwing wrote them before (no Conventions, 'deg') fails the same check."""
    old = xr.Dataset({"tilt": ("t", np.zeros(3), {"units": "deg", "long_name": "wing tilt"})})
    old.to_netcdf(tmp_path / "old.nc", engine="h5netcdf")
    problems = " ".join(cf_problems(tmp_path / "old.nc"))
    assert "deg" in problems and "Conventions" in problems
