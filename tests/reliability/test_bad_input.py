"""Bad input: exit code 2, no traceback, and a message naming the file, the field (path), the value and the
limit; a near name for an unknown key. Also: unexpected errors while reading input, existing results."""

from __future__ import annotations

import pytest
from conftest import cli, write

CSV_BAD = "# a broken table\nalpha_deg,cl,cd\n0.0,0.0,0.01\n5.0,abc,0.01\n"

# (id, file: "a" aircraft | "s" scenario | "csv" aircraft naming a broken airfoil table, TOML text,
#  substrings the message must contain: the field path, the value and the limit / expectation)
CASES = [
    # --- aircraft: limits, types, unknown keys, shapes, syntax
    ("negative radius", "a", "[rotor]\nradius_m = -5.0\n", ["rotor.radius_m", "-5.0", "> 0 m"]),
    ("zero blade mass", "a", "[blade]\nmass_kg = 0.0\n", ["blade.mass_kg", "0.0", "> 0 kg"]),
    ("one blade", "a", "[rotor]\nblades = 1\n", ["rotor.blades", "1", ">= 2"]),
    ("fractional blades", "a", "[rotor]\nblades = 4.5\n", ["rotor.blades", "4.5", "an integer"]),
    ("string for a number", "a", "[air]\ndensity_kg_m3 = \"1.2\"\n", ["air.density_kg_m3", "a number", "string"]),
    ("infinite radius", "a", "[rotor]\nradius_m = inf\n", ["rotor.radius_m", "inf", "a finite number"]),
    ("nan chord", "a", "[rotor]\nchord_m = nan\n", ["rotor.chord_m", "nan", "a finite number"]),
    ("unknown key, near name", "a", "[rotor]\nradiuss_m = 5.0\n", ["rotor.radiuss_m", "unknown key",
                                                                   "did you mean 'radius_m'"]),
    ("unknown section, near name", "a", "[rotorr]\nradius_m = 5.0\n", ["rotorr", "unknown key",
                                                                       "did you mean 'rotor'"]),
    ("section given as a value", "a", "rotor = 5\n", ["rotor = 5", "a table [rotor]"]),
    ("droop stop above zero", "a", "[rotor]\ndroop_stop_deg = 5.0\n", ["rotor.droop_stop_deg", "5.0", "< 0 deg"]),
    ("up stop at 95 deg", "a", "[rotor]\nup_stop_deg = 95.0\n", ["rotor.up_stop_deg", "95.0", "< 90 deg"]),
    ("wing area != span x chord", "a", "[wing]\narea_m2 = 20.0\n", ["wing.area_m2", "20.0", "span_m x chord_m"]),
    ("inertia not positive definite", "a",
     "[wing]\ninertia_kg_m2 = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]\n",
     ["wing.inertia_kg_m2", "positive definite"]),
    ("hub polar inertia too large", "a", "[hub]\npolar_inertia_kg_m2 = 50.0\n",
     ["hub.polar_inertia_kg_m2", "50.0", "<= 2 x transverse_inertia_kg_m2"]),
    ("lag hinge in the aero span", "a", "[rotor]\nroot_cutout = 0.05\n",
     ["rotor.lag_hinge_m", "0.35", "< root cut-out radius"]),
    ("blend end before start", "a", "[rotor]\nblend_end_deg = 20.0\n", ["rotor.blend_end_deg", "20.0",
                                                                       "> blend_start_deg = 22 deg"]),
    ("unknown airfoil name", "a", "[wing]\nairfoil = \"naca0013\"\n", ["wing.airfoil", "naca0013",
                                                                       "an existing airfoil table file"]),
    ("TOML syntax error", "a", "[rotor\nradius_m = 5.0\n", ["line 1", "TOML syntax error"]),
    ("broken airfoil table", "csv", "[rotor]\nairfoil = \"bad.csv\"\n", ["rotor.airfoil", "bad.csv", "line 4"]),
    # --- scenario
    ("step above MAX_STEP_S", "s", "[solver]\nstep_s = 0.01\n", ["solver.step_s", "0.01", "<= 0.005 s"]),
    ("output step not a multiple", "s", "[solver]\noutput_step_s = 0.0125\n",
     ["solver.output_step_s", "0.0125", "an integer multiple of step_s"]),
    ("end after the cruise", "s", "[solver]\nend_time_s = 40.0\n", ["solver.end_time_s", "40.0",
                                                                   "<= cruise.end_s = 30 s"]),
    ("phases overlapping", "s", "[climb]\nstart_s = 4.0\n", ["climb.start_s", "4.0", ">= spin_up.end_s = 5 s"]),
    ("tilt above 180 deg", "s", "[conversion]\ntilt_deg = 200.0\n", ["conversion.tilt_deg", "200.0", "<= 180 deg"]),
    ("zero tau", "s", "[controller]\ntau_s = 0.0\n", ["controller.tau_s", "0.0", "> 0 s"]),
    ("collective max below min", "s", "[controller]\ncollective_max_deg = -20.0\n",
     ["controller.collective_max_deg", "-20.0", "> collective_min_deg = -15 deg"]),
    ("bad choice, near name", "s", "[rig]\nmode = \"whirl\"\n", ["rig.mode", "whirl", "one of 'free', 'whirl_tower'",
                                                                "did you mean 'whirl_tower'"]),
    ("bad collective source", "s", "[rig]\ncollective = \"schedule\"\n",
     ["rig.collective", "schedule", "did you mean 'scheduled'"]),
    ("scheduled without a table", "s", "[rig]\ncollective = \"scheduled\"\n",
     ["rig.collective_schedule", "at least 2 points"]),
    ("unknown scenario key", "s", "[solver]\nstep = 0.001\n", ["solver.step", "unknown key", "did you mean 'step_s'"]),
    # --- run size (health.preflight, before anything is allocated)
    ("step below MIN_STEP_S", "s", "[solver]\nstep_s = 1e-9\n", ["solver.step_s", "1e-09", ">= 1e-06 s"]),
    ("too many steps", "s", "[solver]\nstep_s = 1e-6\nend_time_s = 2000.0\n[cruise]\nend_s = 2000.0\n",
     ["solver.step_s", "1e-06", "at most 1e+09 steps"]),
    ("too many records", "s", "[solver]\nstep_s = 1e-6\noutput_step_s = 1e-6\n",
     ["solver.output_step_s", "1e-06", "at most 1e+07 records"]),
    # --- the two files together (check_compatible)
    ("initial flap list too short", "s", "[rig]\ninitial_flap_deg = [0.0, 0.0, 0.0]\n",
     ["rig.initial_flap_deg", "4 angles, one per blade", "rotor.blades = 4"]),
    ("tip Mach too high", "s", "[spin_up]\nrotor_speed_rad_s = 80.0\n",
     ["spin_up.rotor_speed_rad_s", "80.0", "tip Mach Omega R / a < 0.95"]),
    ("thrust limit below the weight", "s", "[controller]\nthrust_max_N = 1000.0\n",
     ["controller.thrust_max_N", "1000.0", "> the weight"]),
    ("tilt beyond the joint", "a", "[wing]\ntilt_max_deg = 80.0\n",
     ["conversion.tilt_deg", "85.0", "[-10, 80] deg"]),
    ("four blades, three initial angles", "s", "[rig]\ninitial_flap_deg = [0.0, 0.0, 0.0]\n",
     ["rig.initial_flap_deg", "4 angles, one per blade", "rotor.blades = 4", "or [] for 0 on every blade"]),
]


def test_at_least_25_kinds():
    assert len(CASES) >= 25


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_bad_input_exit_2(case, tmp_path, run_main):
    _, kind, text, expected = case
    f = write(tmp_path / ("scenario.toml" if kind == "s" else "aircraft.toml"), text)
    if kind == "csv":
        write(tmp_path / "bad.csv", CSV_BAD)
    opt = "--scenario" if kind == "s" else "--aircraft"
    rc, out, err = run_main("fly", opt, f, "--out", tmp_path / "out", "--quiet", "--no-plots")
    assert rc == 2, err
    assert "Traceback" not in err
    assert str(f) in err, err  # the file
    for s in expected:
        assert s in err, f"{s!r} not in: {err}"
    assert not (tmp_path / "out" / "results.nc").exists()


def test_missing_file(tmp_path, run_main):
    rc, _, err = run_main("fly", "--aircraft", tmp_path / "nope.toml", "--out", tmp_path / "o", "--quiet")
    assert rc == 2 and "nope.toml" in err and "file not found" in err and "Traceback" not in err


def test_every_problem_of_both_files_at_once(tmp_path, run_main):
    a = write(tmp_path / "a.toml", "[rotor]\nradius_m = -1.0\nchord_m = 0.0\n")
    s = write(tmp_path / "s.toml", "[solver]\nstep_s = 0.01\n")
    rc, _, err = run_main("fly", "--aircraft", a, "--scenario", s, "--out", tmp_path / "o", "--quiet")
    assert rc == 2
    for x in ("rotor.radius_m", "rotor.chord_m", "solver.step_s", str(a), str(s)):
        assert x in err


def test_unexpected_error_while_loading_is_one_line(tmp_path, run_main, monkeypatch):
    """A bug in the input checks must not show a traceback: exit 2, one line naming what was being read."""
    import tiltwing.config as config

    def broken(path=None):
        raise RuntimeError("boom\nsecond line")

    monkeypatch.setattr(config, "load_scenario", broken)
    rc, _, err = run_main("fly", "--out", tmp_path / "o", "--quiet")
    assert rc == 2
    assert "Traceback" not in err
    lines = [x for x in err.splitlines() if x.strip()]
    assert len(lines) == 1 and "RuntimeError: boom second line" in lines[0] and "reading the input" in lines[0]


def test_nul_byte_in_path(tmp_path, run_main):
    rc, _, err = run_main("fly", "--aircraft", "a\x00b.toml", "--out", tmp_path / "o", "--quiet")
    assert rc == 2 and "Traceback" not in err and "\x00" not in err
    assert "'a\\x00b.toml'" in err and "embedded null byte" in err and "unexpected error" not in err


def test_out_is_a_file(tmp_path, run_main):
    f = write(tmp_path / "file", "x")
    rc, _, err = run_main("fly", "--out", f, "--quiet")
    assert rc == 2 and "cannot create the output folder" in err and "Traceback" not in err


def test_existing_results_not_overwritten(tmp_path, run_main):
    out = tmp_path / "o"
    out.mkdir()
    nc = write(out / "results.nc", "an earlier run")
    rc, _, err = run_main("fly", "--out", out, "--quiet")
    assert rc == 2 and "--overwrite" in err and nc.read_text() == "an earlier run"


def test_bad_chunk_option(tmp_path, run_main):
    with pytest.raises(SystemExit) as e:
        run_main("fly", "--chunk-s", "-1", "--out", tmp_path / "o")
    assert e.value.code == 2


def test_subprocess_no_traceback(tmp_path):
    """The same through a real process: nothing on stderr but the message."""
    a = write(tmp_path / "a.toml", "[rotor]\nradiuss_m = 5.0\n")
    s = write(tmp_path / "s.toml", "[controller]\ntau_s = -1.0\n")
    r = cli("fly", "--aircraft", a, "--scenario", s, "--out", tmp_path / "o", "--quiet")
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    assert "did you mean 'radius_m'" in r.stderr and "controller.tau_s = -1.0" in r.stderr and "> 0 s" in r.stderr
    assert r.stderr.startswith("tiltwing: error: ")
