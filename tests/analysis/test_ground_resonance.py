"""Ground resonance (ground_resonance.py): the model on its gear against the Coleman-Feingold reference,
the reference against the frequency-coincidence criterion, and nonlinear time simulation either side.

The study aircraft: the reference aircraft with its gear's in-plane damping lowered to 4000 N s/m (7 % of
critical on 2000 kg and 4e5 N/m: the packaged 71 % leaves no instability to find) and a lag damper of
100 N m s/rad (the packaged 2500 is 25 times that: stable everywhere)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from tiltwing.config import aircraft_from_dict
from tiltwing.ground_resonance import ColemanRotor, boundary, coleman_growth, time_response, unstable_ranges

GRID = np.arange(10.0, 60.1, 5.0)  # rad/s


def study(lag_spring: float):
    return aircraft_from_dict({"landing_gear": {"damping_x_N_s_per_m": 4000.0},
                               "rotor": {"lag_damper_N_m_s_per_rad": 100.0, "lag_spring_N_m_per_rad": lag_spring}})


@pytest.mark.parametrize("spring", [5e4, 0.0])
def test_model_boundary_matches_coleman_feingold(spring):
    """The unstable rotor-speed band of the full model (linearised on its gear in vacuum, multiblade
    coordinates) is the reference's within 10 % at both ends (issue 11), with and without the lag spring.
    Measured: 1e-8 (29.0-34.2 rad/s with the spring, 17.4-28.0 without)."""
    ds = boundary(study(spring), [100.0], GRID)
    ref, mod = ds.reference_rad_s.values[0], ds.model_rad_s.values[0]
    assert np.all(np.isfinite(ref)) and ref[1] < GRID[-1]  # a closed band
    np.testing.assert_allclose(mod, ref, rtol=0.1)
    assert ds.model_rad_s.attrs["units"] == "rad/s"


def test_reference_band_sits_where_the_regressing_lag_meets_the_gear_mode():
    """Coleman's criterion: the band contains the rotor speed where the fixed-frame regressing lag frequency
    Omega - nu(Omega) equals the body frequency sqrt(k_x / M) (Coleman & Feingold 1958), and more lag
    damping narrows it until it closes."""
    p = ColemanRotor.from_aircraft(study(5e4))
    w_body = math.sqrt(p.k_x / p.M)

    def gap(om):
        return om - math.sqrt((p.e * p.S * om**2 + p.k) / p.I) - w_body

    om_x = brentq(gap, 15.0, 60.0)
    fine = np.arange(10.0, 60.0, 0.25)
    lo, hi = unstable_ranges(lambda o: coleman_growth(p, o), fine)[0]
    assert lo < om_x < hi
    widths = []
    for c in (100.0, 200.0, 300.0, 600.0):
        r = unstable_ranges(lambda o: coleman_growth(ColemanRotor(**{**p.__dict__, "c": c}), o), fine)
        widths.append(r[0][1] - r[0][0] if r else 0.0)
    assert all(a > b for a, b in zip(widths, widths[1:])) and widths[-1] == 0.0, widths


def test_time_simulation_grows_inside_and_decays_outside():
    """The nonlinear model on its gear from a 1 deg cyclic lag kick: inside the band (31.5 rad/s) the hub's
    motion grows at the reference's rate within 20 % (measured 0.298 against 0.304 1/s); at the nominal
    40 rad/s, outside, it decays."""
    ac = study(5e4)
    p = ColemanRotor.from_aircraft(ac)
    _, pk, rate_in = time_response(ac, 31.5, 5.0)
    assert rate_in == pytest.approx(coleman_growth(p, 31.5), rel=0.2) and pk[-1] > 3 * pk[0]
    _, pk, rate_out = time_response(ac, 40.0, 5.0)
    assert rate_out < 0.0 and pk[-1] < pk[0]
