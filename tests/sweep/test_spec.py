"""The sweep file: its cases, and bad files refused before anything runs (exit 2, the field and the reason)."""

from __future__ import annotations

import sys

import pytest

from tiltwing import cli
from tiltwing.config import ConfigError
from tiltwing.sweep import loads_sweep, spec_from_dict


def test_import_tiltwing_imports_no_dask():
    import subprocess

    code = "import sys, tiltwing; s = tiltwing.sweep; assert callable(s); print('dask' in sys.modules, " \
           "'distributed' in sys.modules, 'tiltwing.timeloop' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out[:2] == ["False", "False"]


def test_grid_is_the_cartesian_product_in_file_order():
    s = loads_sweep('[grid]\n"scenario.conversion.end_s" = [24.0, 26.0]\n'
                    'aircraft.fuselage.mass_kg = [1400.0, 1490.0, 1500.0]\n')
    assert s.fields == ["scenario.conversion.end_s", "aircraft.fuselage.mass_kg"]
    assert [tuple(c.values.values()) for c in s.cases][:4] == [(24.0, 1400.0), (24.0, 1490.0), (24.0, 1500.0),
                                                               (26.0, 1400.0)]
    assert s.n == 6 and s.cases[4].aircraft.fuselage.mass_kg == 1490.0 and s.cases[4].scenario.conversion.end_s == 26.0
    assert len({c.key for c in s.cases}) == 6


def test_explicit_cases_and_inline_base():
    s = loads_sweep('[base]\nscenario = { solver = { end_time_s = 3.0 } }\n'
                    '[[case]]\nscenario.controller.gain = 0.2\n[[case]]\n"aircraft.rotor.chord_m" = 0.4\n')
    assert s.n == 2 and s.fields == ["scenario.controller.gain", "aircraft.rotor.chord_m"]
    assert s.cases[0].scenario.solver.end_time_s == 3.0 and s.cases[1].aircraft.rotor.chord_m == 0.4
    assert s.cases[1].scenario.controller.gain == 0.25  # the base value where a case does not set the field


def test_random_samples_are_seeded_and_bounded():
    text = ('[random]\nseed = 7\nn = 20\n[random.fields."scenario.conversion.end_s"]\ndistribution = "uniform"\n'
            'low = 22.0\nhigh = 26.0\n[random.fields."aircraft.fuselage.mass_kg"]\ndistribution = "normal"\n'
            'mean = 1490.0\nstd = 50.0\nlow = 1450.0\nhigh = 1530.0\n')
    a, b = loads_sweep(text), loads_sweep(text)
    assert [c.values for c in a.cases] == [c.values for c in b.cases]
    assert all(22.0 <= c.values["scenario.conversion.end_s"] <= 26.0 for c in a.cases)
    assert all(1450.0 <= c.values["aircraft.fuselage.mass_kg"] <= 1530.0 for c in a.cases)
    assert a.cases[0].values != loads_sweep(text.replace("seed = 7", "seed = 8")).cases[0].values


BAD = [
    ('[grid]\n"scenario.conversion.end_ss" = [20.0]\n', "grid.scenario.conversion.end_ss", "unknown key"),
    ('[grid]\n"rotor.radius_m" = [5.0]\n', "grid.rotor.radius_m", "aircraft.<table>.<key>"),
    ('[grid]\n"aircraft.rotor.radius_m" = [5.0, -1.0]\n', "grid.aircraft.rotor.radius_m = -1.0", "expected > 0"),
    ('[grid]\n"scenario.conversion.tilt_deg" = [85.0, 120.0]\n', "grid.scenario.conversion.tilt_deg = 120.0",
     "tilt joint's range"),
    ("[grid]\n", "grid = {}", "the grid is empty"),
    ('[grid]\n"scenario.controller.gain" = []\n', "grid.scenario.controller.gain = []", "non-empty list"),
    ('[random]\nseed = 1\nn = 0\n[random.fields."scenario.controller.gain"]\ndistribution = "uniform"\n'
     'low = 0.1\nhigh = 0.3\n', "random.n = 0", "integer >= 1"),
    ('[random]\nseed = 1\nn = 3\n[random.fields."scenario.controller.gain"]\ndistribution = "gauss"\n',
     "random.fields.scenario.controller.gain.distribution", "one of uniform, normal"),
    ('[[case]]\nscenario.controller.gain = -0.5\n', "case[0].scenario.controller.gain = -0.5", "expected > 0"),
    ('[grid]\n"scenario.controller.gain" = [0.2]\n[metrics]\nnames = ["peak_thrust"]\n',
     'metrics.names[0] = "peak_thrust"', "peak_thrust_N"),
    ('[grid]\n"scenario.controller.gain" = [0.2]\n[run]\ntimeout_s = 0\n', "run.timeout_s = 0", "> 0"),
    ('[grdi]\n"scenario.controller.gain" = [0.2]\n', "grdi: unknown key", "grid"),
    ('[grid]\n"scenario.controller.gain" = [0.2]\n[base]\nscenario = "nope.toml"\n', "base.scenario",
     "file not found"),
]


@pytest.mark.parametrize("text,where,reason", BAD, ids=[b[1] for b in BAD])
def test_bad_sweep_file_is_refused_with_the_field_and_the_reason(tmp_path, capsys, text, where, reason):
    p = tmp_path / "bad.toml"
    p.write_text(text)
    with pytest.raises(ConfigError):
        loads_sweep(text)
    rc = cli.main(["sweep", str(p), "--out", str(tmp_path / "out"), "--quiet"])
    err = capsys.readouterr().err
    assert rc == cli.EXIT_INPUT, err
    assert str(p) in err and where in err and reason in err, err
    assert not (tmp_path / "out" / "cases").exists()  # nothing ran


def test_every_problem_is_reported_at_once():
    with pytest.raises(ConfigError) as e:
        spec_from_dict({"grid": {"scenario.controller.gainn": [1.0], "aircraft.rotor.radius_m": []},
                        "metrics": {"names": ["nope"]}})
    assert len(e.value.problems) == 3


def test_invalid_cases_record_keeps_the_file_and_marks_the_case():
    s = spec_from_dict({"grid": {"scenario.controller.gain": [0.2, -1.0]}, "run": {"invalid_cases": "record"}})
    assert s.cases[0].refused == "" and "expected > 0" in s.cases[1].refused

