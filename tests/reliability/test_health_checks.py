"""The health checks of health.Monitor on records of a real run, tampered with one quantity at a time."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tiltwing.layout import OUT
from tiltwing.config import aircraft_from_dict, load_aircraft, load_scenario, scenario_from_dict
from tiltwing.health import Limits, Monitor
from tiltwing.timeloop import Simulation, run


def _scenario(**solver):
    d = load_scenario().model_dump(mode="json", exclude_none=True)
    d["solver"].update(solver)
    return scenario_from_dict(d)


@pytest.fixture(scope="module")
def ran():
    """The paper's flight, first simulated second (100 records), at 1 ms: the drift limits' reference step."""
    sc = _scenario(end_time_s=1.0, step_s=1e-3)
    sim = Simulation(load_aircraft(), sc)
    assert run(sim) is None
    return sim


def Q(name):
    """Column of coordinate ``name`` in the records' state (the layout of the default model)."""
    return _LAYOUT.coordinate(name)


_LAYOUT = Simulation(load_aircraft(), load_scenario()).layout


def check(sim, tamper):
    """Monitor.check on a copy of the records with ``tamper(rec_t, rec_y, rec_diag)`` applied."""
    import copy

    s = copy.copy(sim)
    s.rec_t, s.rec_y, s.rec_diag, s.rec_sec = (a.copy() for a in (sim.rec_t, sim.rec_y, sim.rec_diag, sim.rec_sec))
    tamper(s)
    m = Monitor(s.model, s.layout, 0.01)
    return m.check(s, 0, s.n_rec, 0), m


def test_clean_records_pass(ran):
    f, m = check(ran, lambda s: None)
    assert f is None and m.finish() == []


@pytest.mark.parametrize("what, tamper, quantity, words", [
    ("nan in the state", lambda s: s.rec_y.__setitem__((40, Q("beta_0")), np.nan), "record", ["non-finite", "beta_0"]),
    ("inf in a diagnostic", lambda s: s.rec_diag.__setitem__((40, OUT.thrust), np.inf), "record",
     ["non-finite", "thrust"]),
    ("tilt drift", lambda s: s.rec_y.__setitem__((40, Q("delta")), s.rec_diag[40, OUT.delta_sched] + 2e-8), "tilt_drift",
     ["drift", "wing tilt", "1e-08 rad"]),
    ("azimuth drift", lambda s: s.rec_y.__setitem__((40, Q("psi")), s.rec_diag[40, OUT.psi_sched] - 1e-6),
     "azimuth_drift", ["drift", "rotor azimuth"]),
    ("pitch drift", lambda s: s.rec_y.__setitem__((40, Q("theta_2")), s.rec_y[40, Q("theta_0")] + 1e-7), "pitch_drift[blade 2]",
     ["drift", "pitch of blade 2"]),
    ("beyond the droop stop", lambda s: s.rec_y.__setitem__((40, Q("beta_1")), math.radians(-4.5)), "flap[blade 1]",
     ["blade 1 flap = -4.50 deg", "2.50 deg below its droop stop", "rotor.droop_stop_deg = -2 deg"]),
    ("beyond the up stop", lambda s: s.rec_y.__setitem__((40, Q("beta_0")), math.radians(27.5)), "flap[blade 0]",
     ["above its up stop rotor.up_stop_deg = 25 deg"]),
    ("through the ground", lambda s: s.rec_y.__setitem__((40, Q("z")), s.layout.static_z - 0.25), "altitude",
     ["through the ground", "0.250 m below", "limit 0.2 m"]),
])
def test_failure_names_time_phase_quantity(ran, what, tamper, quantity, words):
    f, _ = check(ran, tamper)
    assert f is not None, what
    assert f.record == 40 and f.time_s == ran.rec_t[40]
    assert f.phase == "ground" and f.quantity == quantity
    text = f.message()
    assert text.startswith(f"at t = {ran.rec_t[40]:.3f} s (phase ground): {quantity}:")
    for w in words:
        assert w in text, text


def test_earliest_failure_wins(ran):
    def tamper(s):
        s.rec_y[60, Q("z")] = s.layout.static_z - 1.0
        s.rec_y[30, Q("beta_0")] = math.radians(-10.0)
    f, _ = check(ran, tamper)
    assert f.record == 30 and f.quantity == "flap[blade 0]"


def test_within_the_margins_passes(ran):
    def tamper(s):
        s.rec_y[40, Q("beta_0")] = math.radians(-3.9)  # 1.9 deg beyond the droop stop
        s.rec_y[41, Q("z")] = s.layout.static_z - 0.19
        s.rec_y[42, Q("delta")] = s.rec_diag[42, OUT.delta_sched] + 0.9e-8
    assert check(ran, tamper)[0] is None


def test_warnings_say_when_and_how_long(ran):
    """coll_limit and thrust_cmd at T_max held over records 50-69 and 80-89 (phase climb set by hand)."""
    def tamper(s):
        s.rec_diag[:, OUT.phase] = 1
        s.rec_diag[50:70, OUT.coll_limit] = 1
        s.rec_diag[80:90, OUT.coll_limit] = -1
        s.rec_diag[50:60, OUT.thrust_cmd] = s.model.control.thrust_law.T_max
        s.rec_diag[63:66, OUT.thrust_cmd] = s.model.control.thrust_law.T_max  # gap of 3 records < 0.05 s: the same episode
    f, m = check(ran, tamper)
    assert f is None
    w = {x.kind: x for x in m.finish()}
    t = ran.rec_t
    assert w["collective_upper"].start_s == t[50] and w["collective_upper"].duration_s == pytest.approx(0.20)
    assert w["collective_lower"].start_s == t[80] and w["collective_lower"].duration_s == pytest.approx(0.10)
    assert w["thrust_upper"].start_s == t[50] and w["thrust_upper"].end_s == pytest.approx(t[65] + 0.01)
    assert "from t = 0.50 s to 0.70 s (0.20 s, phase climb)" in w["collective_upper"].message()
    assert "T_max" in w["thrust_upper"].message()


def test_thrust_warning_only_while_the_controller_flies(ran):
    def tamper(s):
        s.rec_diag[:, OUT.thrust_cmd] = s.model.control.thrust_law.T_max  # phase stays 'ground': the command is not used
    assert check(ran, tamper)[1].finish() == []


def test_warning_episode_across_chunks(ran):
    """An episode that spans a chunk boundary is one warning."""
    import copy

    s = copy.copy(ran)
    s.rec_diag = ran.rec_diag.copy()
    s.rec_diag[:, OUT.phase] = 1
    s.rec_diag[30:70, OUT.coll_limit] = 1
    m = Monitor(s.model, s.layout, 0.01)
    assert m.check(s, 0, 50, 0) is None and m.warnings == []
    assert m.check(s, 50, 100, 0) is None
    (w,) = m.warnings
    assert w.start_s == ran.rec_t[30] and w.duration_s == pytest.approx(0.40)


def test_soft_flap_stop_fails_at_the_start():
    """A real run: a stop so soft that the blade weight pushes it 10+ deg past the droop stop."""
    d = load_aircraft().model_dump(mode="json", exclude_none=True)
    d["rotor"]["stop_stiffness_N_m_per_rad"] = 5.0e3
    sim = Simulation(aircraft_from_dict(d), _scenario(end_time_s=1.0))
    f = run(sim, monitor=Monitor(sim.model, sim.layout, 0.01))
    assert f is not None and f.time_s == 0.0 and f.phase == "ground" and f.quantity.startswith("flap[blade")
    assert "below its droop stop" in f.detail


def test_custom_limits(ran):
    f = Monitor(ran.model, ran.layout, 0.01, limits=Limits(flap_margin_deg=0.001)).check(ran, 0, ran.n_rec, 0)
    assert f is not None and f.quantity.startswith("flap")  # the blades rest about 0.016 deg past the droop stop


def test_azimuth_limit_grows_with_the_azimuth(ran):
    """The azimuth's drift limit is drift_rad + azimuth_drift_rel |psi| (health.Limits): a long flight at high
    rotor speed (9000 rad after 75 s at 120 rad/s) carries round-off of 1e-8 rad, which is not a drift. The same
    2e-8 rad offset fails at record 40 (psi of a few rad: limit ~1e-8 rad) and passes where psi is 9000 rad."""
    lim = Limits()
    psi = ran.rec_diag[40, OUT.psi_sched]
    assert lim.drift_rad + lim.azimuth_drift_rel * abs(psi) < 2e-8  # small azimuth: the absolute limit rules
    f, _ = check(ran, lambda s: s.rec_y.__setitem__((40, Q("psi")), s.rec_diag[40, OUT.psi_sched] + 2e-8))
    assert f is not None and f.quantity == "azimuth_drift"

    def far(s):  # the same offset on an azimuth of 9000 rad, reference and state shifted together
        s.rec_diag[40, OUT.psi_sched] += 9000.0
        s.rec_y[40, Q("psi")] = s.rec_diag[40, OUT.psi_sched] + 2e-8
    f, _ = check(ran, far)
    assert f is None, f


def test_azimuth_limit_grows_as_the_step_to_the_fourth():
    """At the default 5 ms the azimuth's limit is (5 ms / 1 ms)^4 = 625 times the 1 ms one (Limits.
    drift_step_ref_s): the driven azimuth's own truncation error, 1.9e-7 rad at 30 s of the paper's flight at
    5 ms (700 times the 1 ms one), passes; an offset of 1e-5 rad fails, against 6.25e-6 rad before the spin-up."""
    sim = Simulation(load_aircraft(), _scenario(end_time_s=1.0))
    assert sim.h == 5e-3 and run(sim) is None
    assert check(sim, lambda s: s.rec_y.__setitem__((40, Q("psi")), s.rec_diag[40, OUT.psi_sched] + 1.9e-7))[0] is None
    f, _ = check(sim, lambda s: s.rec_y.__setitem__((40, Q("psi")), s.rec_diag[40, OUT.psi_sched] + 1e-5))
    assert f is not None and f.quantity == "azimuth_drift" and "exceeds 6.25e-06 rad" in f.detail, f


def test_every_rotors_azimuth_is_checked():
    """Four rotors geared to one azimuth schedule: a drift of the last rotor's azimuth alone (2e-8 rad, twice the
    limit at small azimuth) fails, named by its rotor; the same records untouched pass."""
    from importlib.resources import files

    ac = load_aircraft(files("tiltwing") / "data" / "xc142a_aircraft.toml")
    sim = Simulation(ac, _scenario(end_time_s=0.2, step_s=1e-3))
    assert run(sim) is None
    last = int(sim.layout.addr.azimuths[-1])
    assert check(sim, lambda s: None)[0] is None
    f, _ = check(sim, lambda s: s.rec_y.__setitem__((10, last), s.rec_diag[10, OUT.psi_sched] + 2e-8))
    assert f is not None and f.record == 10 and f.quantity == "azimuth_drift[rotor 3]"
    assert "azimuth of rotor 3" in f.detail
