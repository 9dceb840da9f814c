"""Three-state inflow and cyclic pitch in the assembled model (whirl tower, rotor held at 40 rad/s, 3 s runs).

Oracles: the uniform model (the paper's, tested against momentum theory in tests/model); Pitt & Peters'
k_x = (15 pi / 32) tan(chi / 2) for the wake skew chi the run computes; the textbook flap response of an
articulated rotor with hinge offset to cyclic pitch in hover (Johnson 1980, Helicopter Theory, 5.x):
beta1c = -theta1s g^2 / (g^2 + (nu^2 - 1)^2), beta1s = -(nu^2 - 1) beta1c / g, g = gamma / 8.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest

from tiltwing.config import aircraft_from_dict, scenario_from_dict
from tiltwing.layout import OUT
from tiltwing.timeloop import run_records

OMEGA = 40.0
EDGEWISE = (-30.0, 0.0, 0.0)  # m/s: mu = 0.15, shaft vertical
RIG_STEP_S = 1e-3  # s: the rigs sample at 2 ms and their tolerances were measured at this step (the default is 5 ms)
TRIM_CYCLIC = (2.7067, -2.6978)  # deg: theta1c, theta1s that zero both hub moments at EDGEWISE, 8 deg collective
#                                   (Newton on finite differences of this rig, 3 iterations; re-trimmed when the
#                                   impulsive section states went to the exponential RK4 step: 2.7063, -2.6994
#                                   before, 2.5 N m of hub moment at the old values)


@functools.lru_cache(maxsize=None)
def tower(inflow="three_state", wind=(0.0, 0.0, 0.0), cyclic=(0.0, 0.0)):
    ac = aircraft_from_dict({"rotor": {"inflow": inflow}})
    sc = scenario_from_dict({
        "solver": {"end_time_s": 3.0, "output_step_s": 0.002, "step_s": RIG_STEP_S},
        "spin_up": {"rotor_speed_rad_s": OMEGA},
        "rig": {"mode": "whirl_tower", "rotor_speed": "held", "collective": "fixed", "fixed_collective_deg": 8.0,
                "wind_m_s": list(wind), "theta1c_deg": cyclic[0], "theta1s_deg": cyclic[1]}})
    rec = run_records(ac, sc)
    m = rec.t > rec.t[-1] - 4 * 2 * math.pi / OMEGA + 1e-12
    g = rec.diag[m]
    out = {k: g[:, getattr(OUT, k)].mean() for k in ("thrust", "v0", "v1c", "v1s", "wake_skew", "hub_Mc", "hub_Ls")}
    psi = rec.q("psi")[m]
    A = np.column_stack([np.ones_like(psi), np.cos(psi), np.sin(psi)])
    out["flap_deg"] = np.degrees(np.linalg.lstsq(A, rec.q("beta")[m][:, 0], rcond=None)[0])
    out["pitch_deg"] = np.degrees(np.linalg.lstsq(A, rec.q("theta")[m][:, 0], rcond=None)[0])
    out["mean_pitch_deg"] = np.degrees(rec.q("theta")[m].mean(axis=1))
    return ac, out


def test_hover_three_state_equals_uniform():
    """Axisymmetric hover: the same thrust and v0 to round-off; the harmonics stay at zero (measured 1e-16 m/s)."""
    _, u = tower("uniform")
    _, t = tower("three_state")
    assert t["thrust"] == pytest.approx(u["thrust"], rel=1e-12)
    assert t["v0"] == pytest.approx(u["v0"], rel=1e-12)
    assert abs(t["v1c"]) < 1e-12 and abs(t["v1s"]) < 1e-12


def test_edgewise_gradient_is_pitt_peters_kx_of_the_computed_wake_skew():
    """Edgewise at mu = 0.15, cyclic trimmed to zero hub moments: v1c / v0 = (15 pi / 32) tan(chi / 2) with the
    run's own chi = atan(V_ip / (V_ax + v0)); measured 3e-6. Untrimmed, the hub moments (5 kN m) move it 5 %."""
    _, s = tower("three_state", EDGEWISE, TRIM_CYCLIC)
    # trimmed: hub moments under 1e-5 T R (T R = 216 kN m; untrimmed they are 5 kN m)
    assert abs(s["hub_Mc"]) < 2.0 and abs(s["hub_Ls"]) < 2.0
    chi = s["wake_skew"]
    assert math.degrees(chi) == pytest.approx(76.4, abs=0.5)
    assert s["v1c"] / s["v0"] == pytest.approx(15 * math.pi / 32 * math.tan(chi / 2), rel=3e-5)
    assert abs(s["v1s"]) < 1e-4 * s["v0"]
    _, raw = tower("three_state", EDGEWISE)
    assert abs(raw["v1c"] / raw["v0"] / (15 * math.pi / 32 * math.tan(raw["wake_skew"] / 2)) - 1) > 0.02


def test_cyclic_pitch_follows_the_swashplate_and_keeps_the_collective():
    _, s = tower("uniform", cyclic=(0.0, -2.0))
    assert s["pitch_deg"] == pytest.approx([8.0, 0.0, -2.0], abs=1e-5)  # blade 0; measured 2e-7 deg
    assert np.abs(s["mean_pitch_deg"] - 8.0).max() < 1e-9


def test_cyclic_tilts_the_disk_as_the_textbook_flap_response():
    """theta1s = -2 deg in hover tilts the disk forward (beta1c > 0, 90 deg behind the pitch) and a little to
    the side. The textbook's constant-lift-slope blade with hinge offset: beta1c 1.98, beta1s -0.21 deg; the
    model: 2.13, -0.20 (the Mach-corrected lift slope raises the effective Lock number)."""
    ac, s = tower("uniform", cyclic=(0.0, -2.0))
    g = ac.lock_number / 8.0
    e = ac.flap_frequency_per_rev**2 - 1.0
    b1c = 2.0 * g * g / (g * g + e * e)
    b1s = -e * b1c / g
    assert s["flap_deg"][1] == pytest.approx(b1c, rel=0.10)
    assert s["flap_deg"][2] == pytest.approx(b1s, rel=0.15)
    _, turned = tower("uniform", cyclic=(2.0, 0.0))  # the same response turned by 90 deg (isotropic rotor)
    assert turned["flap_deg"][2] == pytest.approx(s["flap_deg"][1], rel=1e-4)  # measured 9e-6 (transients)
    assert turned["flap_deg"][1] == pytest.approx(-s["flap_deg"][2], rel=1e-3)


def test_cyclic_from_python_in_external_mode():
    """Simulation.set_input(cyclic_c=..., cyclic_s=...) (rad): the same pitch harmonic as from the scenario."""
    from tiltwing.timeloop import Simulation, run

    ac = aircraft_from_dict({})
    sc = scenario_from_dict({
        "solver": {"end_time_s": 1.0, "output_step_s": 0.002, "step_s": RIG_STEP_S},
        "spin_up": {"rotor_speed_rad_s": OMEGA},
        "rig": {"mode": "whirl_tower", "rotor_speed": "held", "collective": "fixed", "fixed_collective_deg": 8.0}})
    sim = Simulation(ac, sc, collective="external")
    sim.set_input(collective=0.0, tilt=0.0, rotor=0.0, cyclic_c=math.radians(1.0), cyclic_s=math.radians(-1.5))
    run(sim)
    rec = sim.records()
    m = rec.t > 0.5  # the tracking law (60 rad/s) has caught the step at t = 0
    psi = rec.q("psi")[m]
    A = np.column_stack([np.ones_like(psi), np.cos(psi), np.sin(psi)])
    pitch = np.degrees(np.linalg.lstsq(A, rec.q("theta")[m][:, 0], rcond=None)[0])
    assert pitch == pytest.approx([0.0, 1.0, -1.5], abs=1e-5)  # external: the collective starts at the ground 0


def test_a_cyclic_run_passes_the_health_checks():
    """simulate() (the CLI's loop with the health monitor): the cyclic is not a driving-constraint drift."""
    from tiltwing import simulate

    sc = scenario_from_dict({
        "solver": {"end_time_s": 1.0}, "spin_up": {"rotor_speed_rad_s": OMEGA},
        "rig": {"mode": "whirl_tower", "rotor_speed": "held", "collective": "fixed", "fixed_collective_deg": 8.0,
                "theta1c_deg": 1.0, "theta1s_deg": -3.0}})
    ds = simulate(aircraft_from_dict({"rotor": {"inflow": "three_state"}}), sc)
    assert ds.attrs["status"] == "ok", ds.attrs.get("failure")
    assert "pitch" not in str(ds.attrs.get("warnings", ""))
