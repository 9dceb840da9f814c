"""The conversion corridor (corridor.py) on a small grid: labelled reasons, the level-flight line, units."""

from __future__ import annotations

import numpy as np
import pytest

from tiltwing.corridor import corridor, level_flight_line


@pytest.fixture(scope="module")
def small(aircraft):
    return corridor(aircraft, tilts_deg=[0.0, 70.0, 90.0], speeds_kt=[0.0, 100.0], power_available_kW=800.0,
                    workers=1)


def test_corridor_points_and_reasons(aircraft, small):
    """Hover (0 deg, 0 kt) is inside with a_x = 0 and the hover collective; a hover with the wing at 90 deg has
    no vertical balance; at 100 kt the helicopter-mode wing is stalled (alpha 90 deg, beyond the table's
    14 deg) but steady flight exists; every variable has units."""
    ds = small
    r = ds.reason.values
    assert r[0, 0] == "inside" and abs(float(ds.accel_x_g[0, 0])) < 1e-3
    assert r[2, 0] == "no vertical balance" and not bool(ds.exists[2, 0])
    assert r[0, 1] == "wing stall" and bool(ds.exists[0, 1])
    assert float(ds.wing_alpha_deg[0, 1]) > ds.attrs["wing_stall_deg"]
    assert all("units" in ds[v].attrs for v in ("accel_x_g", "power_kW", "collective_deg", "CT_over_sigma"))
    assert ds.attrs["wing_stall_deg"] == pytest.approx(14.0)


def test_level_flight_line_lies_where_the_acceleration_changes_sign(small):
    """At 100 kt the acceleration available changes sign between the helicopter mode (0 deg: the stalled
    wing's drag, a_x < 0) and 70 deg (a_x > 0); at 90 deg there is no vertical balance. The level-flight tilt
    is interpolated between 0 and 70 deg; at 0 kt it is the hover, 0 deg."""
    line = level_flight_line(small)
    a = small.accel_x_g.sel(speed_kt=100.0).values
    assert a[0] < 0.0 < a[1] and np.isnan(a[2])
    d = float(line.level_tilt_deg.sel(speed_kt=100.0))
    assert d == pytest.approx(70.0 * a[0] / (a[0] - a[1]))
    assert abs(float(line.level_tilt_deg.sel(speed_kt=0.0))) < 1e-6  # hover is level flight at 0 deg
