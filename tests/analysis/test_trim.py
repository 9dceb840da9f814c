"""Trim (trim.py, trim_report.py) against the whirl tower, momentum theory and free flight."""

from __future__ import annotations

import math

import pytest

from tiltwing.aero.bl_constants import CD0_NACA0012
from tiltwing.config import scenario_from_dict
from tiltwing.layout import OUT
from tiltwing.timeloop import Simulation
from tiltwing.trim import DEG, TrimError, trim
from tiltwing.trim_report import hold, trim_dataset


def whirl_tower_thrust(aircraft, collective_deg: float, seconds: float = 3.0) -> float:
    """Mean thrust over the last 4 revolutions of the whirl-tower rig (x, z, tilt clamped), rotor held at
    the spin-up speed, collective fixed by the rig's own hold law (the flight-control path, not trim's)."""
    sc = scenario_from_dict({"solver": {"end_time_s": seconds, "output_step_s": 0.001, "step_s": 0.001},  # as measured
                             "rig": {"mode": "whirl_tower", "rotor_speed": "held", "collective": "fixed",
                                     "fixed_collective_deg": collective_deg}})
    sim = Simulation(aircraft, sc)
    sim.run_chunk(sim.n_steps)
    rec = sim.records()
    omega = sc.spin_up.rotor_speed_rad_s
    last = rec.t >= rec.t[-1] - 4 * 2 * math.pi / omega
    return float(rec.diag[last, OUT.thrust].mean())


def test_hover_collective_is_the_whirl_towers_for_thrust_equal_to_weight(aircraft, hover):
    """The whirl tower's steady collective for T = W, interpolated between two runs 0.5 deg apart around the
    trimmed collective, equals the trimmed hover collective within 0.05 deg (issue 11). Measured: 0.002 deg."""
    th = hover.collective / DEG
    T1, T2 = whirl_tower_thrust(aircraft, th - 0.25), whirl_tower_thrust(aircraft, th + 0.25)
    th_w = th - 0.25 + 0.5 * (aircraft.weight_N - T1) / (T2 - T1)
    assert abs(th_w - th) < 0.05, (th_w, th)


def test_hover_power_is_momentum_plus_profile(aircraft, hover):
    """P = T^1.5 / sqrt(2 rho A) + rho A (Omega R)^3 sigma C_D0 (1 - x_0^4) / 8 (uniform inflow, so the
    induced power is T v0 exactly; profile power from the root cut-out x_0 to the tip; Johnson, Helicopter
    Theory, eq. 2.44) within 3 %. Measured -0.3 %: the section drag rises slightly with angle."""
    d = hover.mean.diag
    rho, A, R = aircraft.air.density_kg_m3, aircraft.disk_area_m2, aircraft.rotor.radius_m
    T, om = d[OUT.thrust], hover.condition.omega
    x0 = aircraft.rotor.root_cutout_m / R
    theory = T**1.5 / math.sqrt(2 * rho * A) + rho * A * (om * R) ** 3 * aircraft.solidity * CD0_NACA0012 * (
        1 - x0**4) / 8
    assert d[OUT.rotor_power] == pytest.approx(theory, rel=0.03)
    assert T == pytest.approx(aircraft.weight_N, rel=1e-4)  # no download: no slipstream on the wing


@pytest.mark.parametrize("kind", ["hover", "level 100 kt"])
def test_a_trim_holds_in_free_flight(aircraft, hover, kind):
    """Started from its periodic state, the free aircraft (inputs u = 0: the controller off) holds the trim
    for 5 s: altitude rate under 0.1 ft/s, speed change under 0.2 kt (issue 11). Measured < 0.003 ft/s."""
    t = hover if kind == "hover" else trim(aircraft, speed_kt=100.0, tilt_deg=None)
    h = hold(t, aircraft, 5.0)
    assert h["seconds"] >= 5.0
    assert abs(h["altitude_rate_ft_s"]) < 0.1, h
    assert abs(h["speed_change_kt"]) < 0.2, h
    if kind != "hover":
        assert 60.0 < t.tilt / DEG < 90.0 and abs(t.mean.accel_x) < 1e-3


def test_climb_collective_follows_momentum_theory_and_the_report_has_units(aircraft, hover):
    """A 20 ft/s climb: the collective rises by 3/2 (lambda - lambda_h), lambda = lambda_c/2 +
    sqrt(lambda_c^2/4 + lambda_h^2) (climb momentum theory and blade-element theory, Johnson, Helicopter
    Theory, eqs. 2.17 and 2.48), within 10 %. Measured -4 % (1.44 deg against 1.50 deg). Every variable of the
    report has units."""
    c = trim(aircraft, climb_ft_s=20.0)
    vt = hover.condition.omega * aircraft.rotor.radius_m
    lam_c, lam_h = 20 * 0.3048 / vt, hover.mean.diag[OUT.v0] / vt
    d_lam = lam_c / 2 + math.sqrt(lam_c**2 / 4 + lam_h**2) - lam_h
    assert c.collective - hover.collective == pytest.approx(1.5 * d_lam, rel=0.1)
    ds = trim_dataset(c, aircraft)
    assert all("units" in v.attrs for v in ds.data_vars.values())
    assert float(ds.climb_rate_ft_s) == pytest.approx(20.0)


@pytest.mark.parametrize("kw, field", [(dict(tilt_deg=95.0), "tilt_deg"), (dict(speed_kt=900.0), "speed_kt"),
                                       (dict(tilt_deg=90.0), "accel_z")])
def test_bad_trims_raise_naming_the_field(aircraft, kw, field):
    """A tilt outside 0-90 deg, a speed the rotor cannot reach, a hover with the thrust horizontal: TrimError
    naming the field or residual, never a result."""
    with pytest.raises(TrimError) as e:
        trim(aircraft, **kw)
    assert e.value.residual == field


@pytest.mark.parametrize("argv, words", [(["trim", "--tilt-deg", "95"], "within [0, 90] deg"),
                                         (["trim", "--speed-kt", "900"], "cannot fly above"),
                                         (["corridor", "--tilts-deg", "0:120:10"], "within [0, 90] deg"),
                                         (["trim", "--aircraft", "/nonexistent.toml"], "nonexistent")])
def test_cli_bad_input_exits_2_without_traceback(argv, words, capsys):
    from tiltwing.cli import main

    assert main(argv) == 2
    err = capsys.readouterr().err
    assert words in err and "Traceback" not in err
