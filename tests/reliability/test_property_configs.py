"""Property: any configuration -- fields of the default aircraft and scenario perturbed with random values
of random types, unknown keys added, keys and sections dropped -- is either refused with ConfigError, or
accepted, and then the model builds and a short run (0.05 s) gives finite results. Never another exception.

Accepted configurations in a known gap of the config checks (_fuzz.known_gap: explicit-step stability and
magnitude limits the config package does not enforce yet; docs/reliability.md) must at least be stopped by
the health check (exit code 3 in the CLI) rather than give non-finite results silently. The strict xfail
tests below turn into failures once config refuses them: then drop them and the known_gap filter.
"""

from __future__ import annotations

import numpy as np
import pytest
from _fuzz import AIRCRAFT0, SCENARIO0, accept_or_refuse, apply, configs, finite_run, known_gap, short_run
from conftest import write
from hypothesis import HealthCheck, event, given, settings

from tiltwing.config import ConfigError, aircraft_from_dict, check_compatible, scenario_from_dict

EXAMPLES = 60


@settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(configs)
def test_accepted_and_finite_or_refused(mutations):
    muts_a, muts_s = mutations
    r = accept_or_refuse(apply(AIRCRAFT0, muts_a), apply(SCENARIO0, muts_s))  # only ConfigError is caught
    if r is None:
        event("refused (ConfigError)")
        return
    ac, sc = r
    sim = short_run(ac, sc)
    if finite_run(sim):
        event("accepted, short run finite")
        return
    event("accepted, known gap")
    gap = known_gap(ac, sc)
    assert gap is not None, f"accepted, but the short run is not finite: {muts_a} {muts_s}"
    # a known gap: the health check must catch it (it is what makes the CLI exit with 3)
    from tiltwing.health import Monitor

    f = Monitor(sim.params, sim.info, sc.solver.output_step_s).check(sim, 0, sim.n_rec, sim.status)
    assert f is not None, gap


def test_defaults_accepted_and_finite():
    r = accept_or_refuse(AIRCRAFT0, SCENARIO0)
    assert r is not None and known_gap(*r) is None and finite_run(short_run(*r))


# configurations found by the property test: accepted today, non-finite within 0.05 s (explicit RK4 past its
# stability limit, or overflow). Proposed config limits in docs/reliability.md "Known gaps".
GAPS = [
    ("gear x damping 1000x", ("landing_gear", "damping_x_N_s_per_m"), 4.0e7),
    ("blade mass 1.6 g", ("blade", "mass_kg"), 0.0016),
    ("wind 1e300 m/s", ("air", "wind_m_s"), [0.0, 1e300, 0.0]),
    ("gravity 6.7e7 m/s^2", ("air", "gravity_m_s2"), 6.7e7),
    ("wing mass 1e300 kg", ("wing", "mass_kg"), 1e300),
    ("wing cm offset 1e300 m", ("wing", "cm_offset_m"), [0.0, 0.0, 1e300]),
    ("air density 5e16", ("air", "density_kg_m3"), 5e16),
    ("speed of sound 1e300", ("air", "speed_of_sound_m_s"), 1e300),
]


def _gap_config(path, value):
    a = apply(AIRCRAFT0, [("set", path, value)])
    return aircraft_from_dict(a), scenario_from_dict(SCENARIO0)


@pytest.mark.parametrize("name, path, value", GAPS, ids=[g[0] for g in GAPS])
def test_known_gap_is_caught_by_the_health_check(name, path, value):
    from tiltwing.health import Monitor

    ac, sc = _gap_config(path, value)
    check_compatible(ac, sc)
    assert known_gap(ac, sc) is not None
    sim = short_run(ac, sc)
    assert not finite_run(sim)
    assert Monitor(sim.params, sim.info, 0.01).check(sim, 0, sim.n_rec, sim.status) is not None


@pytest.mark.xfail(strict=True, reason="config does not refuse it yet (docs/reliability.md, Known gaps)")
@pytest.mark.parametrize("name, path, value", GAPS, ids=[g[0] for g in GAPS])
def test_known_gap_should_be_refused(name, path, value):
    with pytest.raises(ConfigError):
        ac, sc = _gap_config(path, value)
        check_compatible(ac, sc)


def test_known_gap_through_the_cli(tmp_path, run_main):
    """Today: exit 3 with the diagnostic (not a traceback, not silent non-finite results)."""
    a = write(tmp_path / "a.toml", "[landing_gear]\ndamping_x_N_s_per_m = 4.0e7\n")
    s = write(tmp_path / "s.toml", "[solver]\nend_time_s = 1.0\n")
    rc, _, err = run_main("fly", "--aircraft", a, "--scenario", s, "--out", tmp_path / "o", "--quiet")
    assert rc == 3 and "numerical failure at t = " in err and "(phase ground)" in err and "Traceback" not in err
    assert "fastest growth: " in err
    assert np.isfinite(float(err.split("at t = ")[1].split(" s")[0]))
