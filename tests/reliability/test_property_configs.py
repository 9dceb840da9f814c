"""Property: any configuration -- fields of the default aircraft and scenario perturbed with random values
of random types, unknown keys added, keys and sections dropped -- is either refused with ConfigError, or
accepted, and then the model builds and a short run (0.05 s) gives finite results. Never another exception.

The configurations this test once found accepted but not flyable (explicit RK4 past its stability limit, or a
magnitude that overflows; docs/reliability.md "Known gaps") are now refused by config, with the field, the
value and the limit in the message; the health check still stops them if config is bypassed.
"""

from __future__ import annotations

import pytest
from _fuzz import AIRCRAFT0, SCENARIO0, accept_or_refuse, apply, configs, finite_run, short_run
from conftest import write
from hypothesis import HealthCheck, event, given, settings

from tiltwing.config import Aircraft, ConfigError, aircraft_from_dict, check_compatible, scenario_from_dict

EXAMPLES = 60


@settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(configs)
def test_accepted_and_finite_or_refused(mutations):
    muts_a, muts_s = mutations
    r = accept_or_refuse(apply(AIRCRAFT0, muts_a), apply(SCENARIO0, muts_s))  # only ConfigError is caught
    if r is None:
        event("refused (ConfigError)")
        return
    event("accepted, short run finite")
    assert finite_run(short_run(*r)), f"accepted, but the short run is not finite: {muts_a} {muts_s}"


def test_defaults_accepted_and_finite():
    r = accept_or_refuse(AIRCRAFT0, SCENARIO0)
    assert r is not None and finite_run(short_run(*r))


# configurations found by the property test: once accepted, non-finite within 0.05 s (explicit RK4 past its
# stability limit, or overflow). (id, aircraft field, value, field reported, text of the limit)
GAPS = [
    ("gear x damping 1000x", ("landing_gear", "damping_x_N_s_per_m"), 4.0e7, "landing_gear.damping_x_N_s_per_m",
     "<= 8e+05 N s/m for solver.step_s = 0.005 s"),
    ("blade mass 1.6 g", ("blade", "mass_kg"), 0.0016, "rotor.stop_stiffness_N_m_per_rad",
     "for solver.step_s = 0.005 s"),
    ("wind 1e300 m/s", ("air", "wind_m_s"), [0.0, 1e300, 0.0], "air.wind_m_s[1]", "<= 150 m/s"),
    ("gravity 6.7e7 m/s^2", ("air", "gravity_m_s2"), 6.7e7, "air.gravity_m_s2", "<= 100 m/s^2"),
    ("wing mass 1e300 kg", ("wing", "mass_kg"), 1e300, "wing.mass_kg", "<= 100000 kg"),
    ("wing cm offset 1e300 m", ("wing", "cm_offset_m"), [0.0, 0.0, 1e300], "wing.cm_offset_m[2]", "<= 1000 m"),
    ("air density 5e16", ("air", "density_kg_m3"), 5e16, "air.density_kg_m3", "<= 10 kg/m^3"),
    ("speed of sound 1e300", ("air", "speed_of_sound_m_s"), 1e300, "air.speed_of_sound_m_s", "<= 2000 m/s"),
]


def _gap_config(path, value):
    a = apply(AIRCRAFT0, [("set", path, value)])
    return aircraft_from_dict(a), scenario_from_dict(SCENARIO0)


def _unchecked(path, value):
    """The default aircraft with one field replaced, bypassing validation (model_copy does not validate)."""
    section, key = path
    base = Aircraft()
    part = getattr(base, section).model_copy(update={key: tuple(value) if isinstance(value, list) else value})
    return base.model_copy(update={section: part}), scenario_from_dict(SCENARIO0)


@pytest.mark.parametrize("name, path, value, field, limit", GAPS, ids=[g[0] for g in GAPS])
def test_former_gap_is_refused(name, path, value, field, limit):
    with pytest.raises(ConfigError) as info:
        ac, sc = _gap_config(path, value)
        check_compatible(ac, sc)
    line = next((ln for ln in str(info.value).splitlines() if f"- {field} = " in ln), None)
    assert line is not None and limit in line, str(info.value)


@pytest.mark.parametrize("name, path, value, field, limit", GAPS, ids=[g[0] for g in GAPS])
def test_former_gap_is_caught_by_the_health_check_when_config_is_bypassed(name, path, value, field, limit,
                                                                          monkeypatch):
    """Defence in depth: were config to let one of them through, the health check would stop the run."""
    import tiltwing.model
    from tiltwing.health import Monitor

    monkeypatch.setattr(tiltwing.model, "check_compatible", lambda *a, **k: None)
    ac, sc = _unchecked(path, value)
    sim = short_run(ac, sc)
    assert not finite_run(sim)
    assert Monitor(sim.model, sim.layout, 0.01).check(sim, 0, sim.n_rec, sim.status) is not None


def test_former_gap_through_the_cli(tmp_path, run_main):
    """Refused before anything runs: exit 2, the field, the value and the limit for the step."""
    a = write(tmp_path / "a.toml", "[landing_gear]\ndamping_x_N_s_per_m = 4.0e7\n")
    s = write(tmp_path / "s.toml", "[solver]\nend_time_s = 1.0\n")
    rc, _, err = run_main("fly", "--aircraft", a, "--scenario", s, "--out", tmp_path / "o", "--quiet")
    assert rc == 2 and "Traceback" not in err, err
    assert str(a) in err and str(s) in err
    line = next(ln for ln in err.splitlines() if "landing_gear.damping_x_N_s_per_m" in ln)
    assert "40000000.0" in line and "<= 8e+05 N s/m for solver.step_s = 0.005 s" in line
    assert not (tmp_path / "o" / "results.nc").exists()
