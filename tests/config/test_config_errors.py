"""Bad input gives a ConfigError naming the file, the field path, the value and the limit."""

from __future__ import annotations

import pickle
from typing import Any

import pytest

from tiltwing.config import (
    Aircraft,
    ConfigError,
    Scenario,
    aircraft_from_dict,
    check_compatible,
    load_aircraft,
    load_scenario,
    scenario_from_dict,
)


def nested(patch: dict[str, Any]) -> dict[str, Any]:
    """{"rotor.radius_m": 5} -> {"rotor": {"radius_m": 5}}."""
    out: dict[str, Any] = {}
    for dotted, value in patch.items():
        *tables, key = dotted.split(".")
        d = out
        for t in tables:
            d = d.setdefault(t, {})
        d[key] = value
    return out


NOT_PD = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
NOT_SYM = [[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
NOT_BODY = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 5.0]]

# (id, which file, patch, field path reported, value as shown, text naming the limit / expectation)
CASES = [
    ("negative mass", "a", {"blade.mass_kg": -40}, "blade.mass_kg", "-40", "> 0 kg"),
    ("zero chord", "a", {"rotor.chord_m": 0.0}, "rotor.chord_m", "0.0", "> 0 m"),
    ("radius <= 0", "a", {"rotor.radius_m": -5.0}, "rotor.radius_m", "-5.0", "> 0 m"),
    ("zero wing span", "a", {"wing.span_m": 0.0}, "wing.span_m", "0.0", "> 0 m"),
    ("hinge outside blade", "a", {"rotor.lag_hinge_m": 6.0}, "rotor.lag_hinge_m", "6.0", "< radius_m = 5 m"),
    ("hinges out of order", "a", {"rotor.pitch_bearing_m": 0.2}, "rotor.pitch_bearing_m", "0.2",
     ">= flap_hinge_m = 0.25 m"),
    ("negative flap hinge", "a", {"rotor.flap_hinge_m": -0.1}, "rotor.flap_hinge_m", "-0.1", ">= 0 m"),
    ("root cut-out >= 1", "a", {"rotor.root_cutout": 1.0}, "rotor.root_cutout", "1.0", "< 1"),
    ("lag hinge in the aero span", "a", {"rotor.root_cutout": 0.05}, "rotor.lag_hinge_m", "0.35",
     "< root cut-out radius root_cutout x radius_m = 0.25 m"),
    ("non-PD inertia", "a", {"wing.inertia_kg_m2": NOT_PD}, "wing.inertia_kg_m2", "-1.0", "positive definite"),
    ("non-symmetric inertia", "a", {"fuselage.inertia_kg_m2": NOT_SYM}, "fuselage.inertia_kg_m2", "0.5",
     "symmetric"),
    ("impossible inertia", "a", {"fuselage.inertia_kg_m2": NOT_BODY}, "fuselage.inertia_kg_m2", "5.0",
     "triangle inequality"),
    ("3x3 shape", "a", {"wing.inertia_kg_m2": [[1.0, 0.0], [0.0, 1.0]]}, "wing.inertia_kg_m2", "[[1.0, 0.0]",
     "3 rows"),
    ("blade inertia impossible", "a", {"blade.inertia_kg_m2": [1.0, 1.0, 5.0]}, "blade.inertia_kg_m2", "5.0",
     "triangle inequality"),
    ("unknown key", "a", {"rotor.raduis_m": 5.0}, "rotor.raduis_m", "unknown key", "did you mean 'radius_m'"),
    ("unknown section", "a", {"rotr.radius_m": 5.0}, "rotr", "unknown key", "did you mean 'rotor'"),
    ("string for float", "a", {"rotor.radius_m": "five"}, "rotor.radius_m", '"five"', "a number, got a string"),
    ("boolean for float", "a", {"air.density_kg_m3": True}, "air.density_kg_m3", "true", "a number"),
    ("float for int", "a", {"rotor.blades": 4.5}, "rotor.blades", "4.5", "an integer, got a float"),
    ("not a finite number", "a", {"rotor.radius_m": float("nan")}, "rotor.radius_m", "nan", "a finite number"),
    ("vector length", "a", {"air.wind_m_s": [1.0, 2.0]}, "air.wind_m_s", "[1.0, 2.0]", "3 numbers"),
    ("vector element type", "a", {"wing.cm_offset_m": [0.0, "a", 0.0]}, "wing.cm_offset_m[1]", '"a"',
     "a number"),
    ("section not a table", "a", {"rotor": 5}, "rotor", "5", "a table [rotor]"),
    ("missing table file", "a", {"wing.airfoil": "no_such_table.csv"}, "wing.airfoil", '"no_such_table.csv"',
     "an existing airfoil table file"),
    ("droop stop >= 0", "a", {"rotor.droop_stop_deg": 1.0}, "rotor.droop_stop_deg", "1.0", "< 0 deg"),
    ("up stop <= 0", "a", {"rotor.up_stop_deg": 0.0}, "rotor.up_stop_deg", "0.0", "> 0 deg"),
    ("gauss points < 1", "a", {"rotor.gauss_points": 0}, "rotor.gauss_points", "0", ">= 1"),
    ("blades < 2", "a", {"rotor.blades": 1}, "rotor.blades", "1", ">= 2"),
    ("apparent mass invalid", "a", {"rotor.apparent_mass": "petres"}, "rotor.apparent_mass", '"petres"',
     "one of 'peters', 'corrected'; did you mean 'peters'"),
    ("blend end <= start", "a", {"rotor.blend_end_deg": 20.0}, "rotor.blend_end_deg", "20.0",
     "> blend_start_deg = 22 deg"),
    ("blade CM inside the lag hinge", "a", {"blade.cm_radius_m": 0.3}, "blade.cm_radius_m", "0.3",
     "between rotor.lag_hinge_m = 0.35 m"),
    ("wing area inconsistent", "a", {"wing.area_m2": 12.0}, "wing.area_m2", "12.0", "span_m x chord_m = 10"),
    ("tilt range excludes helicopter mode", "a", {"wing.tilt_min_deg": 5.0}, "wing.tilt_min_deg", "5.0",
     "<= 0 deg"),
    ("hub inertia impossible", "a", {"hub.polar_inertia_kg_m2": 30.0}, "hub.polar_inertia_kg_m2", "30.0",
     "<= 2 x transverse_inertia_kg_m2 = 20"),
    ("phases unordered", "s", {"climb.start_s": 4.0}, "climb.start_s", "4.0", ">= spin_up.end_s = 5 s"),
    ("phases overlapping", "s", {"climb.end_s": 11.0}, "hover.start_s", "10.0", ">= climb.end_s = 11 s"),
    ("phase ends before it starts", "s", {"spin_up.end_s": 0.5}, "spin_up.end_s", "0.5", "> start_s = 1 s"),
    ("conversion before hover", "s", {"conversion.start_s": 9.0, "conversion.end_s": 20.0, "conversion.knee_s": 15.0}, "conversion.start_s",
     "9.0", ">= hover.end_s = 12 s"),
    ("end time beyond cruise", "s", {"solver.end_time_s": 40.0}, "solver.end_time_s", "40.0",
     "<= cruise.end_s = 30 s"),
    ("output step < step", "s", {"solver.output_step_s": 0.001}, "solver.output_step_s", "0.001",
     ">= step_s = 0.005 s"),
    ("output step not a multiple", "s", {"solver.output_step_s": 0.0125}, "solver.output_step_s", "0.0125",
     "an integer multiple of step_s = 0.005 s"),
    ("step too big", "s", {"solver.step_s": 0.01}, "solver.step_s", "0.01", "<= 0.005 s (MAX_STEP_S"),
    ("step zero", "s", {"solver.step_s": 0.0}, "solver.step_s", "0.0", ">= 1e-06 s (MIN_STEP_S"),
    ("step below MIN_STEP_S", "s", {"solver.step_s": 1e-9}, "solver.step_s", "1e-09", ">= 1e-06 s (MIN_STEP_S"),
    ("negative speed", "s", {"cruise.speed_kt": -200.0}, "cruise.speed_kt", "-200.0", "> 0 kt"),
    ("altitude hold tilt >= final tilt", "s", {"conversion.altitude_hold_until_deg": 90.0},
     "conversion.altitude_hold_until_deg", "90.0", "< tilt_deg = 85 deg"),
    ("ramp blend too long", "s", {"conversion.ramp_blend_s": 8.0}, "conversion.ramp_blend_s", "8.0",
     "<= half the conversion time"),
    ("collective range inverted", "s", {"controller.collective_max_deg": -20.0}, "controller.collective_max_deg",
     "-20.0", "> collective_min_deg = -15 deg"),
    ("ground collective out of range", "s", {"controller.ground_collective_deg": 60.0},
     "controller.ground_collective_deg", "60.0", "within [collective_min_deg, collective_max_deg] = [-15, 50] deg"),
    ("negative thrust limit", "s", {"controller.thrust_max_N": -1.0}, "controller.thrust_max_N", "-1.0",
     "> 0 N"),
    ("non-ascending collective schedule", "s",
     {"rig.collective": "scheduled", "rig.collective_schedule": [[0.0, 1.0], [2.0, 3.0], [1.0, 4.0]]},
     "rig.collective_schedule", "[[0.0, 1.0], [2.0, 3.0], [1.0, 4.0]]", "times strictly ascending"),
    ("schedule too short", "s", {"rig.collective": "scheduled"}, "rig.collective_schedule", "[]",
     "at least 2 points"),
    ("schedule point shape", "s", {"rig.collective_schedule": [[0.0, 1.0, 2.0]]}, "rig.collective_schedule[0]",
     "[0.0, 1.0, 2.0]", "2 numbers [t_s, deg]"),
    ("unknown rig mode", "s", {"rig.mode": "whirl"}, "rig.mode", '"whirl"',
     "one of 'free', 'whirl_tower'; did you mean 'whirl_tower'"),
    ("string for bool", "s", {"output.netcdf": "yes"}, "output.netcdf", '"yes"', "true or false"),
    ("unknown scenario key", "s", {"cruise.sped_kt": 200.0}, "cruise.sped_kt", "unknown key",
     "did you mean 'speed_kt'"),
    # --- physical upper bounds (a magnitude that would overflow the model, or beyond any rotorcraft)
    ("wing mass 1e300", "a", {"wing.mass_kg": 1e300}, "wing.mass_kg", "1e+300", "<= 100000 kg (MAX_MASS_KG"),
    ("fuselage mass", "a", {"fuselage.mass_kg": 2e5}, "fuselage.mass_kg", "200000.0", "<= 100000 kg"),
    ("hub mass", "a", {"hub.mass_kg": 1e6}, "hub.mass_kg", "1000000.0", "<= 100000 kg"),
    ("blade mass", "a", {"blade.mass_kg": 1e6}, "blade.mass_kg", "1000000.0", "<= 100000 kg"),
    ("link mass", "a", {"blade.pitch_link_mass_kg": 1e6}, "blade.pitch_link_mass_kg", "1000000.0",
     "<= 100000 kg"),
    ("wing offset 1e300", "a", {"wing.cm_offset_m": [0.0, 0.0, 1e300]}, "wing.cm_offset_m[2]", "1e+300",
     "<= 1000 m (MAX_LENGTH_M"),
    ("aero centre offset negative", "a", {"wing.aero_centre_offset_m": [-2000.0, 0.0, 0.0]},
     "wing.aero_centre_offset_m[0]", "-2000.0", ">= -1000 m (MAX_LENGTH_M"),
    ("pivot height", "a", {"wing.pivot_height_m": -5000.0}, "wing.pivot_height_m", "-5000.0", ">= -1000 m"),
    ("rotor radius", "a", {"rotor.radius_m": 2000.0}, "rotor.radius_m", "2000.0", "<= 1000 m"),
    ("rotor chord", "a", {"rotor.chord_m": 2000.0}, "rotor.chord_m", "2000.0", "<= 1000 m"),
    ("wing span", "a", {"wing.span_m": 1e4}, "wing.span_m", "10000.0", "<= 1000 m"),
    ("hub distance", "a", {"hub.distance_from_pivot_m": 1e4}, "hub.distance_from_pivot_m", "10000.0",
     "<= 1000 m"),
    ("flat-plate area", "a", {"fuselage.flat_plate_area_z_m2": 1e7}, "fuselage.flat_plate_area_z_m2",
     "10000000.0", "<= 1e+06 m^2 (MAX_AREA_M2"),
    ("inertia element", "a", {"wing.inertia_kg_m2": [[1366.0, 0.0, 0.0], [0.0, 1e8, 0.0], [0.0, 0.0, 1334.0]]},
     "wing.inertia_kg_m2[1][1]", "100000000.0", "<= 1e+07 kg m^2 (MAX_INERTIA_KG_M2"),
    ("hub inertia", "a", {"hub.transverse_inertia_kg_m2": 1e8}, "hub.transverse_inertia_kg_m2", "100000000.0",
     "<= 1e+07 kg m^2"),
    ("blade inertia", "a", {"blade.inertia_kg_m2": [1e8, 1e8, 1e8]}, "blade.inertia_kg_m2[0]", "100000000.0",
     "<= 1e+07 kg m^2"),
    ("link inertia", "a", {"blade.link_inertia_kg_m2": 1e8}, "blade.link_inertia_kg_m2", "100000000.0",
     "<= 1e+07 kg m^2"),
    ("wind 1e300", "a", {"air.wind_m_s": [0.0, 1e300, 0.0]}, "air.wind_m_s[1]", "1e+300",
     "<= 150 m/s (MAX_WIND_M_S"),
    ("wind below -150", "a", {"air.wind_m_s": [-200.0, 0.0, 0.0]}, "air.wind_m_s[0]", "-200.0", ">= -150 m/s"),
    ("rig wind", "s", {"rig.wind_m_s": [0.0, 0.0, -151.0]}, "rig.wind_m_s[2]", "-151.0", ">= -150 m/s"),
    ("gravity", "a", {"air.gravity_m_s2": 6.7e7}, "air.gravity_m_s2", "67000000.0",
     "<= 100 m/s^2 (MAX_GRAVITY_M_S2"),
    ("air density", "a", {"air.density_kg_m3": 5e16}, "air.density_kg_m3", "5e+16", "<= 10 kg/m^3 (MAX_DENSITY"),
    ("speed of sound", "a", {"air.speed_of_sound_m_s": 1e300}, "air.speed_of_sound_m_s", "1e+300",
     "<= 2000 m/s (MAX_SPEED_OF_SOUND_M_S"),
    ("speed of sound zero", "a", {"air.speed_of_sound_m_s": 0.0}, "air.speed_of_sound_m_s", "0.0", "> 0 m/s"),
    ("stop stiffness", "a", {"rotor.stop_stiffness_N_m_per_rad": 1e12}, "rotor.stop_stiffness_N_m_per_rad",
     "1000000000000.0", "<= 1e+10 N m/rad (MAX_STIFFNESS"),
    ("stop damping", "a", {"rotor.stop_damping_N_m_s_per_rad": 1e9}, "rotor.stop_damping_N_m_s_per_rad",
     "1000000000.0", "<= 1e+08 N m s/rad (MAX_DAMPING"),
    ("lag spring", "a", {"rotor.lag_spring_N_m_per_rad": 1e11}, "rotor.lag_spring_N_m_per_rad",
     "100000000000.0", "<= 1e+10 N m/rad"),
    ("lag damper", "a", {"rotor.lag_damper_N_m_s_per_rad": 1e9}, "rotor.lag_damper_N_m_s_per_rad",
     "1000000000.0", "<= 1e+08 N m s/rad"),
    ("gear stiffness", "a", {"landing_gear.stiffness_z_N_per_m": 1e11}, "landing_gear.stiffness_z_N_per_m",
     "100000000000.0", "<= 1e+10 N/m"),
    ("gear damping", "a", {"landing_gear.damping_x_N_s_per_m": 1e9}, "landing_gear.damping_x_N_s_per_m",
     "1000000000.0", "<= 1e+08 N s/m"),
    # issue 12: slipstream, inflow model, cyclic
    ("rotor off the wing", "a", {"wing.rotor_station_m": 4.5}, "wing.rotor_station_m", "4.5",
     "within +-span_m / 2 = +-4 m"),
    ("inflow model", "a", {"rotor.inflow": "vortex"}, "rotor.inflow", '"vortex"', "one of 'uniform', 'three_state'"),
    ("slipstream not a bool", "a", {"wing.slipstream": "yes"}, "wing.slipstream", '"yes"', "true or false"),
    ("cyclic too large", "s", {"rig.theta1c_deg": 45.0}, "rig.theta1c_deg", "45.0", "<= 30 deg (MAX_CYCLIC_DEG"),
    ("cyclic too negative", "s", {"rig.theta1s_deg": -31.0}, "rig.theta1s_deg", "-31.0", ">= -30 deg"),
    # found by the property test: a Table 1 section set to null without [[phases]]
    ("table 1 section null", "s", {"spin_up": None}, "spin_up", "(none)", "the Table 1 form needs all of"),
]


@pytest.mark.parametrize("which, patch, path, value, limit", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_names_field_value_and_limit(which, patch, path, value, limit):
    build = aircraft_from_dict if which == "a" else scenario_from_dict
    with pytest.raises(ConfigError) as info:
        build(nested(patch), source="case.toml")
    err = info.value
    text = str(err)
    assert any(p.path == path for p in err.problems), text
    assert all(p.file == "case.toml" for p in err.problems)
    line = next(ln for ln in text.splitlines() if f"- {path}" in ln)
    assert value in line, text
    assert limit in line, text
    assert "Traceback" not in text and "pydantic" not in text and "Input should" not in text


def test_many_cases():
    assert len(CASES) >= 25


def test_every_problem_is_reported_at_once():
    with pytest.raises(ConfigError) as info:
        aircraft_from_dict({"rotor": {"radius_m": -1.0, "chord_m": 0.0}, "blade": {"mass_kg": -3.0},
                            "hub": {"mas_kg": 3.0}})
    paths = {p.path for p in info.value.problems}
    assert paths == {"rotor.radius_m", "rotor.chord_m", "blade.mass_kg", "hub.mas_kg"}
    assert str(info.value).startswith("Invalid aircraft configuration: 4 problems in <dict>")


def test_problems_in_a_file_carry_file_and_line(tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text("[air]\nwind_m_s = [\n  0.0,\n  0.0,\n  0.0,\n]\n\n[rotor]\nblades = 4\nradius_m = -5.0  # oops\n"
                 "raduis_m = 5.0\n")
    with pytest.raises(ConfigError) as info:
        load_aircraft(f)
    by_path = {p.path: p for p in info.value.problems}
    assert by_path["rotor.radius_m"].line == 10
    assert by_path["rotor.raduis_m"].line == 11
    assert by_path["rotor.raduis_m"].suggestions == ("radius_m",)
    text = str(info.value)
    assert str(f) in text and "rotor.radius_m = -5.0 (line 10): expected > 0 m" in text


def test_toml_syntax_error_names_file_line_and_column(tmp_path):
    f = tmp_path / "syntax.toml"
    f.write_text("[rotor]\nradius_m = 5.0\nchord_m = = 0.4\n")
    with pytest.raises(ConfigError) as info:
        load_aircraft(f)
    (p,) = info.value.problems
    assert p.kind == "syntax" and p.file == str(f) and p.line == 3 and p.column is not None
    text = str(info.value)
    assert str(f) in text and "line 3, column" in text and "TOML syntax error" in text
    assert "Traceback" not in text


def test_missing_file(tmp_path):
    with pytest.raises(ConfigError) as info:
        load_scenario(tmp_path / "nope.toml")
    (p,) = info.value.problems
    assert p.kind == "file" and "nope.toml" in str(info.value) and "file not found" in str(info.value)


def test_errors_are_not_chained_and_pickle():
    with pytest.raises(ConfigError) as info:
        aircraft_from_dict({"rotor": {"radius_m": 0.0}})
    assert info.value.__suppress_context__
    again = pickle.loads(pickle.dumps(info.value))
    assert str(again) == str(info.value) and again.problems == info.value.problems
    with pytest.raises(ConfigError) as missing:
        load_aircraft("no/such/file.toml")
    again = pickle.loads(pickle.dumps(missing.value))
    assert not again.problems[0].has_value and str(again) == str(missing.value)


def test_direct_construction_also_validates():
    with pytest.raises(ValueError):
        Aircraft.model_validate({"rotor": {"radius_m": -1.0}})


# ---- checks across the two files ---------------------------------------------------------------------

COMPAT = [
    ("initial flap length", {"rig.initial_flap_deg": [0.0, 0.0, 0.0]}, {}, "rig.initial_flap_deg", "[0.0, 0.0, 0.0]",
     "4 angles, one per blade (rotor.blades = 4"),
    ("initial lag length", {"rig.initial_lag_deg": [0.0] * 5}, {}, "rig.initial_lag_deg", "[0.0, 0.0", "4 angles"),
    ("blade count", {"rig.initial_flap_deg": [0.0, 0.0, 0.0, 0.0]}, {"rotor.blades": 3}, "rig.initial_flap_deg",
     "[0.0, 0.0, 0.0, 0.0]", "3 angles"),
    ("initial flap beyond stops", {"rig.initial_flap_deg": [0.0, 0.0, 0.0, -5.0]}, {}, "rig.initial_flap_deg",
     "-5.0", "between rotor.droop_stop_deg = -2 and rotor.up_stop_deg = 25 deg"),
    ("tilt target beyond joint max", {"conversion.tilt_deg": 110.0}, {}, "conversion.tilt_deg", "110.0",
     "within the tilt joint's range [wing.tilt_min_deg, wing.tilt_max_deg] = [-10, 100] deg"),
    ("supersonic tip", {"spin_up.rotor_speed_rad_s": 70.0}, {}, "spin_up.rotor_speed_rad_s", "70.0",
     "hover tip Mach"),
    ("thrust limit below weight", {"controller.thrust_max_N": 1.5e4}, {}, "controller.thrust_max_N", "15000.0",
     "> the weight 19613 N"),
]


@pytest.mark.parametrize("s_patch, a_patch, path, value, limit", [c[1:] for c in COMPAT], ids=[c[0] for c in COMPAT])
def test_cross_file_checks(s_patch, a_patch, path, value, limit):
    a = aircraft_from_dict(nested(a_patch))
    s = scenario_from_dict(nested(s_patch))
    with pytest.raises(ConfigError) as info:
        check_compatible(a, s, aircraft_source="plane.toml", scenario_source="flight.toml")
    text = str(info.value)
    line = next(ln for ln in text.splitlines() if f"- {path}" in ln)
    assert value in line and limit in line, text
    assert "flight.toml" in text and "plane.toml" in text


def test_compatible_defaults():
    check_compatible(Aircraft(), Scenario())


# ---- explicit RK4 stability of the stiff modes at the chosen step (check_compatible) -------------------

_LIGHT_BLADE = {"blade.mass_kg": 4.0, "rotor.stop_stiffness_N_m_per_rad": 3.0e6,
                "rotor.stop_damping_N_m_s_per_rad": 1.0e4, "rotor.lag_spring_N_m_per_rad": 5.0e3,
                "rotor.lag_damper_N_m_s_per_rad": 250.0, "air.density_kg_m3": 10.0}

# (id, scenario patch, aircraft patch, file reported, field path, value as shown, text naming the limit);
# limits at the default 5 ms (k <= 2^2 m / h^2, c <= 2 m / h): I_beta = 307.3 kg m^2, I_zeta = 288.8 kg m^2,
# total mass 2000 kg
STABILITY = [
    ("flap stop stiffness", {}, {"rotor.stop_stiffness_N_m_per_rad": 1e9}, "plane.toml",
     "rotor.stop_stiffness_N_m_per_rad", "1000000000.0",
     "<= 4.92e+07 N m/rad for solver.step_s = 0.005 s (flight.toml) (step x omega <= 2, omega = sqrt(k / I_beta)"),
    ("flap stop damping", {}, {"rotor.stop_damping_N_m_s_per_rad": 1e6}, "plane.toml",
     "rotor.stop_damping_N_m_s_per_rad", "1000000.0",
     "<= 1.23e+05 N m s/rad for solver.step_s = 0.005 s (flight.toml) (step x c / I_beta <= 2"),
    ("lag spring", {}, {"rotor.lag_spring_N_m_per_rad": 1e9}, "plane.toml", "rotor.lag_spring_N_m_per_rad",
     "1000000000.0", "<= 4.62e+07 N m/rad for solver.step_s = 0.005 s (flight.toml) (step x omega <= 2"),
    ("lag damper", {}, {"rotor.lag_damper_N_m_s_per_rad": 1e6}, "plane.toml", "rotor.lag_damper_N_m_s_per_rad",
     "1000000.0", "<= 1.16e+05 N m s/rad for solver.step_s = 0.005 s (flight.toml) (step x c / I_zeta <= 2"),
    ("gear z stiffness", {}, {"landing_gear.stiffness_z_N_per_m": 5e9}, "plane.toml",
     "landing_gear.stiffness_z_N_per_m", "5000000000.0",
     "<= 3.2e+08 N/m for solver.step_s = 0.005 s (flight.toml) (step x omega <= 2, omega = sqrt(k / m)"),
    ("gear z damping", {}, {"landing_gear.damping_z_N_s_per_m": 5e6}, "plane.toml",
     "landing_gear.damping_z_N_s_per_m", "5000000.0", "<= 8e+05 N s/m for solver.step_s = 0.005 s"),
    ("gear x stiffness", {}, {"landing_gear.stiffness_x_N_per_m": 5e9}, "plane.toml",
     "landing_gear.stiffness_x_N_per_m", "5000000000.0", "<= 3.2e+08 N/m for solver.step_s = 0.005 s"),
    ("gear x damping (property test)", {}, {"landing_gear.damping_x_N_s_per_m": 4e7}, "plane.toml",
     "landing_gear.damping_x_N_s_per_m", "40000000.0",
     "<= 8e+05 N s/m for solver.step_s = 0.005 s (flight.toml) (step x c / m <= 2; m = 2000 kg, the total mass"),
    ("limit scales with the step", {"solver.step_s": 0.0025}, {"rotor.stop_stiffness_N_m_per_rad": 3e8},
     "plane.toml", "rotor.stop_stiffness_N_m_per_rad", "300000000.0",
     "<= 1.97e+08 N m/rad for solver.step_s = 0.0025 s"),
    ("blade mass 1.6 g (property test)", {}, {"blade.mass_kg": 0.0016}, "plane.toml",
     "rotor.stop_stiffness_N_m_per_rad", "30000000.0", "for solver.step_s = 0.005 s (flight.toml) (step x omega"),
    ("aerodynamic flap damping", {}, _LIGHT_BLADE, "flight.toml", "solver.step_s", "0.005",
     "<= 0.000696 s for the aerodynamic flap damping of the blades"),
]


@pytest.mark.parametrize("s_patch, a_patch, file, path, value, limit", [c[1:] for c in STABILITY],
                         ids=[c[0] for c in STABILITY])
def test_step_stability_checks(s_patch, a_patch, file, path, value, limit):
    a = aircraft_from_dict(nested(a_patch))
    s = scenario_from_dict(nested(s_patch))
    with pytest.raises(ConfigError) as info:
        check_compatible(a, s, aircraft_source="plane.toml", scenario_source="flight.toml")
    err = info.value
    (p,) = [p for p in err.problems if p.path == path]
    assert p.file == file and p.kind == "compatibility"
    text = str(err)
    line = next(ln for ln in text.splitlines() if f"- {path} = " in ln)
    assert value in line and limit in line, text
    assert "flight.toml" in text and "plane.toml" in text


def test_step_stability_margin_of_the_defaults():
    """The reference aircraft passes at the default step (MAX_STEP_S), its stiffest mode (the flap stop's
    damper, h c / I_beta) 1.2 times inside the rule."""
    from tiltwing.config import MAX_STEP_S
    from tiltwing.config.loading import MAX_STEP_X_RATE, step_rates

    a = Aircraft()
    assert a.stop_frequency_rad_s == pytest.approx(312.0, abs=0.5)
    rates = step_rates(a, Scenario())
    assert Scenario().solver.step_s == MAX_STEP_S
    assert rates["rotor.stop_stiffness_N_m_per_rad"] == pytest.approx(312.0 * MAX_STEP_S, abs=3e-3)  # h omega
    assert max(rates.values()) == pytest.approx(rates["rotor.stop_damping_N_m_s_per_rad"])
    assert max(rates.values()) < MAX_STEP_X_RATE / 1.2
    check_compatible(a, Scenario())


def test_step_checks_skip_what_does_not_act():
    """The gear does not act on the whirl tower (fuselage clamped), the aerodynamic states not in vacuum."""
    gear = aircraft_from_dict(nested({"landing_gear.damping_x_N_s_per_m": 4e7}))
    check_compatible(gear, scenario_from_dict(nested({"rig.mode": "whirl_tower"})))
    hot = aircraft_from_dict(nested({"air.speed_of_sound_m_s": 2000.0}))
    check_compatible(hot, scenario_from_dict(nested({"rig.vacuum": True})))
    with pytest.raises(ConfigError):
        check_compatible(gear, Scenario())


def test_a_shorter_step_cures_it():
    a = aircraft_from_dict(nested({"rotor.stop_stiffness_N_m_per_rad": 1e9}))
    check_compatible(a, scenario_from_dict({"solver": {"step_s": 0.0005}}))


# ---- unreadable paths ------------------------------------------------------------------------------------

@pytest.mark.parametrize("path, words", [("a\x00b.toml", "embedded null byte"),
                                         ("~no_such_user_xyz/a.toml", "not a usable file path")])
def test_unusable_path_is_a_config_error(path, words):
    with pytest.raises(ConfigError) as info:
        load_aircraft(path)
    (p,) = info.value.problems
    text = str(info.value)
    assert p.kind == "file" and words in text
    assert all(line.isprintable() for line in text.splitlines())  # the NUL byte is shown escaped


# ---- airfoil tables the section model cannot use ----------------------------------------------------------

def _packaged_text() -> list[str]:
    from tiltwing.config import airfoil_table_path

    return airfoil_table_path("naca0012").read_text().splitlines()


def _negative_drag_table(tmp_path):
    """The packaged table with cd = -0.01 at 5 deg; returns its file name and that line's number."""
    lines = _packaged_text()
    i = lines.index("5,0.55,0.0076")
    lines[i] = "5,0.55,-0.01"
    (tmp_path / "neg.csv").write_text("\n".join(lines) + "\n")
    return "neg.csv", i + 1


def test_unusable_airfoil_table_names_the_field_the_file_the_line_and_the_reason(tmp_path):
    name, line = _negative_drag_table(tmp_path)
    (tmp_path / "short.csv").write_text("alpha_deg,cl,cd\n0,0,0.01\n")  # not a full circle
    with pytest.raises(ConfigError) as info:
        aircraft_from_dict({"rotor": {"airfoil": name}, "wing": {"airfoil": "short.csv"}}, source="case.toml",
                           base_dir=tmp_path)
    by_path = {p.path: p for p in info.value.problems}
    assert set(by_path) == {"rotor.airfoil", "wing.airfoil"}
    text = str(info.value)
    rotor = next(ln for ln in text.splitlines() if "- rotor.airfoil" in ln)
    assert f'rotor.airfoil = "{name}": expected an airfoil table the section model can use' in rotor
    assert f"{tmp_path / name}: line {line}: Mach row 1 (M = 0), alpha = 5 deg: negative drag cd = -0.01" in rotor
    wing = next(ln for ln in text.splitlines() if "- wing.airfoil" in ln)
    assert "short.csv: line 2" in wing and "must start at -180 deg" in wing
    assert pickle.loads(pickle.dumps(info.value)).problems == info.value.problems
