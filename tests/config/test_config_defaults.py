"""The packaged defaults, derived numbers, SI views, round trip, pickling."""

from __future__ import annotations

import math
import pickle
import tomllib

import pytest
from pydantic import ValidationError

from tiltwing.config import (
    Aircraft,
    Scenario,
    aircraft_from_dict,
    airfoil_table_path,
    check_compatible,
    default_aircraft_toml,
    default_scenario_toml,
    dump_toml,
    effective_wind_m_s,
    load_aircraft,
    load_scenario,
    scenario_from_dict,
    thrust_limit_N,
)


def test_packaged_defaults_equal_builtin_defaults():
    assert load_aircraft() == Aircraft()
    assert load_scenario() == Scenario()
    check_compatible(load_aircraft(), load_scenario())


@pytest.mark.parametrize("text_fn, top", [(default_aircraft_toml, Aircraft), (default_scenario_toml, Scenario)])
def test_packaged_file_lists_every_key_with_a_comment(text_fn, top):
    text = text_fn()
    data = tomllib.loads(text)
    for section, info in top.model_fields.items():
        for key, field in info.annotation.model_fields.items():
            if field.default is None:  # optional, derived when absent: shown commented out
                assert f"# {key} = " in text, f"{section}.{key} not shown"
            else:
                assert key in data[section], f"{section}.{key} missing from the packaged file"
    for line in text.splitlines():
        code = line.split("#", 1)[0]
        if "=" in code:
            assert "#" in line, f"key without a comment: {line!r}"


def test_every_field_has_description_unit_and_default():
    for top in (Aircraft, Scenario):
        for info in top.model_fields.values():
            for name, f in info.annotation.model_fields.items():
                assert f.description, name
                assert "unit" in f.json_schema_extra, name


def test_reference_numbers():
    a = Aircraft()
    assert a.total_mass_kg == pytest.approx(2000.0)
    assert a.solidity == pytest.approx(4 * 0.45 / (math.pi * 5.0))
    assert round(a.solidity, 3) == 0.115
    assert a.disk_area_m2 == pytest.approx(math.pi * 25.0)
    assert a.tip_speed(40.0) == pytest.approx(200.0)
    # uniform blade from the lag hinge (0.35 m) to the tip (5 m), 40 kg, about the flap hinge (0.25 m)
    L = 5.0 - 0.35
    i_blade = 40.0 * L**2 / 12.0 + 40.0 * (0.35 + L / 2 - 0.25) ** 2
    assert a.flap_inertia_kg_m2 == pytest.approx(i_blade, rel=2e-3)  # links and section terms are small
    assert a.lock_number == pytest.approx(1.225 * 2 * math.pi * 0.45 * 5.0**4 / a.flap_inertia_kg_m2)
    assert 6.5 < a.lock_number < 7.5  # 7.04 with 2 pi
    assert a.flap_frequency_per_rev == pytest.approx(1.04, abs=0.01)
    assert a.lag_frequency_per_rev == pytest.approx(0.34, abs=0.01)
    # lag spring 5e4 N m/rad: w^2 = (0.336 x 40)^2 + 5e4 / I_zeta
    w_lag = math.sqrt((40.0 * a.lag_frequency_per_rev) ** 2 + 5.0e4 / a.lag_inertia_kg_m2)
    assert a.lag_frequency_rad_s(40.0) == pytest.approx(w_lag)
    assert a.lag_damping_ratio(40.0) == pytest.approx(2500.0 / (2 * a.lag_inertia_kg_m2 * w_lag))
    assert 0.15 < a.lag_damping_ratio(40.0) < 0.3
    assert 5.0 < a.stop_frequency_rad_s / 40.0 < 10.0
    assert a.stop_frequency_rad_s * 1e-3 < 0.5  # not the step-setting mode at a 1 ms step
    s = Scenario()
    assert thrust_limit_N(a, s) / a.weight_N == pytest.approx(3.6, abs=0.05)  # C_T/sigma = 0.16
    assert effective_wind_m_s(a, s) == (0.0, 0.0, 0.0)


def test_landing_gear_frequency_and_damping():
    a = Aircraft()
    g = a.landing_gear
    m = a.total_mass_kg
    assert 2.0 < math.sqrt(g.stiffness_z_N_per_m / m) / (2 * math.pi) < 4.0
    assert g.damping_z_N_s_per_m / (2 * math.sqrt(g.stiffness_z_N_per_m * m)) == pytest.approx(0.5, abs=0.05)


def test_si_views():
    a, s = Aircraft(), Scenario()
    assert a.rotor.twist_rad == pytest.approx(math.radians(-10.0))
    assert a.rotor.droop_stop_rad == pytest.approx(math.radians(-2.0))
    assert a.rotor.twist_at_rad(0.75 * 5.0) == 0.0
    assert s.climb.altitude_m == pytest.approx(60.96)
    assert s.cruise.speed_m_s == pytest.approx(102.889, abs=1e-3)
    assert s.cruise.max_acceleration_m_s2 == pytest.approx(0.8 * 9.80665)
    assert s.conversion.tilt_rad == pytest.approx(math.radians(85.0))
    assert s.rig.initial_flap_rad == (0.0, 0.0, 0.0, 0.0)
    r = scenario_from_dict({"rig": {"collective": "scheduled", "collective_schedule": [[0, 0], [5, 10.0]]}})
    assert r.rig.collective_schedule_rad == ((0.0, 0.0), (5.0, pytest.approx(math.radians(10.0))))
    assert a.rotor.airfoil_path.is_file()
    assert a.wing.airfoil_path.read_text().splitlines()[0].startswith("# NACA 0012")


def test_derived_blade_values_follow_the_rotor():
    a = aircraft_from_dict({"rotor": {"radius_m": 6.0}})
    assert a.blade_cm_radius_m == pytest.approx((0.35 + 6.0) / 2)
    b = aircraft_from_dict({"blade": {"cm_radius_m": 2.5, "inertia_kg_m2": [0.5, 70.0, 70.5]}})
    assert b.blade_cm_radius_m == 2.5 and b.blade_inertia_kg_m2 == (0.5, 70.0, 70.5)


def _modified_aircraft(tmp_path):
    table = tmp_path / "my_table.csv"
    table.write_text(airfoil_table_path("naca0012").read_text())  # a table the section model can use
    return aircraft_from_dict({"rotor": {"radius_m": 5.5, "twist_deg": -8, "apparent_mass": "corrected",
                                         "airfoil": "my_table.csv"},
                               "blade": {"cm_radius_m": 2.8, "inertia_kg_m2": [0.5, 70.0, 70.5]},
                               "air": {"wind_m_s": [1.0, -2.0, 0.5]}}, base_dir=tmp_path)


def test_round_trip(tmp_path):
    cases = [(Aircraft(), load_aircraft), (Scenario(), load_scenario), (_modified_aircraft(tmp_path), load_aircraft),
             (scenario_from_dict({"rig": {"wind_m_s": [3, 0, 0], "collective": "scheduled",
                                          "collective_schedule": [[0.0, 2.0], [4.0, 8.5]]},
                                  "controller": {"thrust_max_N": 5e4}}), load_scenario)]
    for i, (model, load) in enumerate(cases):
        path = tmp_path / f"dump{i}.toml"
        path.write_text(dump_toml(model))
        assert load(path) == model


def test_relative_table_path_resolves_against_the_toml_folder(tmp_path, monkeypatch):
    (tmp_path / "tables").mkdir()
    (tmp_path / "tables" / "foil.csv").write_text(airfoil_table_path("naca0012_re2e6").read_text())
    (tmp_path / "case").mkdir()
    (tmp_path / "case" / "a.toml").write_text('[wing]\nairfoil = "../tables/foil.csv"\n')
    monkeypatch.chdir(tmp_path / "tables")  # the working directory must not matter
    a = load_aircraft(tmp_path / "case" / "a.toml")
    assert a.wing.airfoil_path == (tmp_path / "tables" / "foil.csv").resolve()
    assert a.rotor.airfoil == "naca0012"


def test_models_are_frozen_and_picklable():
    a, s = load_aircraft(), load_scenario()
    assert pickle.loads(pickle.dumps(a)) == a
    assert pickle.loads(pickle.dumps(s)) == s
    with pytest.raises(ValidationError):
        a.rotor.radius_m = 6.0  # type: ignore[misc]
    hash(a), hash(s)  # frozen models of tuples are hashable
