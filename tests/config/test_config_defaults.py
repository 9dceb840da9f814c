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
from tiltwing.config.reference import section_class


def test_packaged_defaults_equal_builtin_defaults():
    assert load_aircraft() == Aircraft()
    assert load_scenario() == Scenario()
    check_compatible(load_aircraft(), load_scenario())


@pytest.mark.parametrize("text_fn, top", [(default_aircraft_toml, Aircraft), (default_scenario_toml, Scenario)])
def test_packaged_file_lists_every_key_with_a_comment(text_fn, top):
    text = text_fn()
    data = tomllib.loads(text)
    for section, info in top.model_fields.items():
        cls, array = section_class(info.annotation)
        if array:  # [[phases]] (shown in data/round_trip.toml), [[rotors]] (none by default: commented out)
            assert f"[[{section}]]" in text, f"[[{section}]] not mentioned"
            if f"# [[{section}]]" in text:
                assert all(f"# {key} = " in text for key in cls.model_fields), f"[[{section}]] keys not shown"
            continue
        for key, field in cls.model_fields.items():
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
            for name, f in section_class(info.annotation)[0].model_fields.items():
                assert f.description, name
                assert "unit" in f.json_schema_extra, name


# The packaged aircraft's derived numbers (reference_aircraft.toml header: "solidity 0.115, Lock number 7.04
# (a = 2 pi, ..., I_beta = 307 kg m^2), flap frequency 1.04/rev, lag frequency 0.34/rev without the lag spring
# and 0.47/rev with it, lag damper 23 % of critical at 40 rad/s, stop frequency 312 rad/s = 7.8/rev"), worked
# out here by hand from the file's inputs: a uniform 40 kg blade from the lag hinge (0.35 m) to the tip (5 m),
# the 2 kg and 3 kg links as point masses midway between their hinges (0.25-0.30 m, 0.30-0.35 m) with 0.01 kg m^2
# each, hinges at e_f = 0.25 m and e_l = 0.35 m. Only round-off separates these from the config's values
# (measured <= 5.6e-16 relative); tolerances 4e-15.
L_BLADE = 5.0 - 0.35
D_FLAP = 0.35 + L_BLADE / 2 - 0.25  # blade CM from the flap hinge, 2.425 m
D_LAG = L_BLADE / 2  # blade CM from the lag hinge, 2.325 m
I_CHORD = 40.0 * (L_BLADE ** 2 + (0.12 * 0.45) ** 2) / 12  # uniform bar of thickness 0.12 c, about its CM
I_NORMAL = 40.0 * (L_BLADE ** 2 + 0.45 ** 2) / 12
S_BETA = 40.0 * D_FLAP + 2.0 * 0.025 + 3.0 * 0.075  # 97.275 kg m
I_BETA = I_CHORD + 40.0 * D_FLAP ** 2 + 2.0 * 0.025 ** 2 + 3.0 * 0.075 ** 2 + 2 * 0.01  # 307.35 kg m^2
S_ZETA = 40.0 * D_LAG
I_ZETA = I_NORMAL + 40.0 * D_LAG ** 2  # 288.98 kg m^2
EXACT = dict(rel=4e-15)


def test_reference_numbers():
    a = Aircraft()
    assert a.total_mass_kg == pytest.approx(1490.0 + 250.0 + 80.0 + 4 * (40.0 + 2.0 + 3.0), **EXACT)
    assert a.solidity == pytest.approx(4 * 0.45 / (math.pi * 5.0), **EXACT)
    assert round(a.solidity, 3) == 0.115
    assert a.disk_area_m2 == pytest.approx(math.pi * 25.0, **EXACT)
    assert a.tip_speed(40.0) == pytest.approx(200.0, **EXACT)
    assert a.blade_inertia_kg_m2[1:] == pytest.approx((I_CHORD, I_NORMAL), **EXACT)  # file: 72.08, 72.75
    assert a.flap_first_moment_kg_m == pytest.approx(S_BETA, **EXACT)
    assert a.flap_inertia_kg_m2 == pytest.approx(I_BETA, **EXACT)
    assert round(I_BETA) == 307
    # Lock number gamma = rho a c R^4 / I_beta (Johnson), a = 2 pi
    assert a.lock_number == pytest.approx(1.225 * 2 * math.pi * 0.45 * 5.0 ** 4 / I_BETA, **EXACT)
    assert round(a.lock_number, 2) == 7.04
    # rotating frequencies of a hinged rigid blade: nu_beta^2 = 1 + e_f S_beta/I_beta (slender blade; the
    # rigid-body value with the blade's thickness inertia is 6e-5 lower, tests/multibody/test_mechanics.py),
    # nu_zeta^2 = e_l S_zeta / I_zeta
    nu_b = math.sqrt(1 + 0.25 * S_BETA / I_BETA)
    nu_z = math.sqrt(0.35 * S_ZETA / I_ZETA)
    assert a.flap_frequency_per_rev == pytest.approx(nu_b, **EXACT)
    assert a.lag_frequency_per_rev == pytest.approx(nu_z, **EXACT)
    assert (round(nu_b, 2), round(nu_z, 2)) == (1.04, 0.34)
    # with the lag spring k = 5e4 N m/rad: I_zeta zeta'' + (Omega^2 e_l S_zeta + k) zeta = 0 at 40 rad/s
    w_lag = math.sqrt((40.0 ** 2 * 0.35 * S_ZETA + 5.0e4) / I_ZETA)
    assert a.lag_frequency_rad_s(40.0) == pytest.approx(w_lag, **EXACT)
    assert round(w_lag / 40.0, 2) == 0.47
    # the 2500 N m s/rad damper: zeta = c / (2 I_zeta w)
    assert a.lag_damping_ratio(40.0) == pytest.approx(2500.0 / (2 * I_ZETA * w_lag), **EXACT)
    assert round(a.lag_damping_ratio(40.0), 2) == 0.23
    # a blade on a stop: sqrt(k_stop / I_beta) = 312 rad/s = 7.8/rev; 0.31 rad per 1 ms step
    assert a.stop_frequency_rad_s == pytest.approx(math.sqrt(3.0e7 / I_BETA), **EXACT)
    assert (round(a.stop_frequency_rad_s), round(a.stop_frequency_rad_s / 40.0, 1)) == (312, 7.8)
    assert a.stop_frequency_rad_s * 1e-3 < 0.5  # not the step-setting mode at a 1 ms step
    s = Scenario()
    # thrust limit C_T/sigma = 0.16 at 40 rad/s: T = 0.16 sigma rho A (Omega R)^2 = 70.6 kN = 3.6 weights
    T_max = 0.16 * (4 * 0.45 / (math.pi * 5.0)) * 1.225 * math.pi * 25.0 * 200.0 ** 2
    assert thrust_limit_N(a, s) == pytest.approx(T_max, **EXACT)
    assert (round(T_max / 100) / 10, round(T_max / a.weight_N, 1)) == (70.6, 3.6)
    assert a.weight_N == pytest.approx(2000.0 * 9.80665, **EXACT)
    assert effective_wind_m_s(a, s) == (0.0, 0.0, 0.0)


def test_landing_gear_frequency_and_damping():
    # file: "about 3 Hz on the total mass (3.18 Hz on 2000 kg)", "damping ratio 0.50 on the 2000 kg total"
    a = Aircraft()
    g = a.landing_gear
    m = a.total_mass_kg
    f_z = math.sqrt(g.stiffness_z_N_per_m / m) / (2 * math.pi)
    assert f_z == pytest.approx(20.0 / (2 * math.pi), **EXACT)  # sqrt(8e5/2000) = 20 rad/s
    assert round(f_z, 2) == 3.18
    assert g.damping_z_N_s_per_m / (2 * math.sqrt(g.stiffness_z_N_per_m * m)) == pytest.approx(0.5, **EXACT)


def test_si_views():
    a, s = Aircraft(), Scenario()
    assert a.rotor.twist_rad == pytest.approx(math.radians(-10.0))
    assert a.rotor.droop_stop_rad == pytest.approx(math.radians(-2.0))
    assert a.rotor.twist_at_rad(0.75 * 5.0) == 0.0
    assert s.climb.altitude_m == pytest.approx(60.96)
    assert s.cruise.speed_m_s == pytest.approx(102.889, abs=1e-3)
    assert s.cruise.max_acceleration_m_s2 == pytest.approx(0.8 * 9.80665)
    assert s.conversion.tilt_rad == pytest.approx(math.radians(85.0))
    assert s.rig.initial_flap_rad == ()  # empty: 0 on every blade, whatever their number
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
