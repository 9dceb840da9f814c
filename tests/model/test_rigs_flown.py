"""What the rigs and the flight use and nothing else tested: the scheduled collective, wind in an assembled run,
and the shaft power against the aerodynamic torque of the blade sections.

References: the closed-form ramp response of the critically damped hold law; momentum theory in axial climb;
the torque of the section forces about the shaft, summed from the recorded section loads.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from model_runs import OMEGA, RIG_STEP_S, hover_run, last_revolutions
from tiltwing.config import scenario_from_dict
from tiltwing.layout import OUT
from tiltwing.model import HOLD_OMEGA
from tiltwing.timeloop import run_records


def whirl(end_time_s=3.0, **rig):
    return scenario_from_dict({"solver": {"end_time_s": end_time_s, "output_step_s": 0.002, "step_s": RIG_STEP_S},
                               "spin_up": {"rotor_speed_rad_s": OMEGA},
                               "rig": {"mode": "whirl_tower", "rotor_speed": "held", **rig}})


def test_scheduled_collective_follows_the_hold_law_on_a_ramp(aircraft):
    """Schedule 0 deg to 1 s, ramp at r = 6 deg/s to 2 s, then hold. The hold law
    theta'' = w^2 (ref - theta) - 2 w theta' (w = HOLD_OMEGA) gives for the ramp the error
    e(tau) = 2 r / w - (2 r / w + r tau) exp(-w tau), tau = t - 1 s (e(0) = 0, e'(0) = r)."""
    sc = whirl(2.0, collective="scheduled", collective_schedule=[[0.0, 0.0], [1.0, 0.0], [2.0, 6.0], [3.0, 6.0]])
    rec = run_records(aircraft, sc)
    t, theta = rec.t, np.degrees(rec.q("theta"))
    r, w = 6.0, HOLD_OMEGA
    tau = t - 1.0
    ramp = (t > 1.0) & (t <= 2.0)
    e = 2 * r / w - (2 * r / w + r * tau[ramp]) * np.exp(-w * tau[ramp])
    expected = r * tau[ramp] - e
    for k in range(rec.layout.n_blades):
        assert np.abs(theta[ramp, k] - expected).max() < 1e-8  # deg (measured 1.1e-9: RK4 at 1 ms, w h = 0.03)
    assert np.all(theta[t <= 1.0] == 0.0)


def test_axial_wind_is_a_climb_for_the_inflow(aircraft):
    """Air moving down through the clamped rotor at V = 5 m/s is an axial climb at 5 m/s: the hub's velocity
    along the shaft relative to the air is +V, and the uniform inflow settles to momentum theory's climb
    root v0 = -V/2 + sqrt((V/2)^2 + T / (2 rho A)) for the model's own thrust."""
    V = 5.0
    rec = run_records(aircraft, whirl(collective="fixed", fixed_collective_deg=10.0, wind_m_s=[0.0, 0.0, -V]))
    m = last_revolutions(rec.t, 4)
    g = rec.diag[m]
    assert np.allclose(g[:, OUT.V_ax], V, atol=1e-12) and np.allclose(g[:, OUT.V_ip], 0.0, atol=1e-12)
    T, v0 = g[:, OUT.thrust].mean(), g[:, OUT.v0].mean()
    rho, A = aircraft.air.density_kg_m3, aircraft.disk_area_m2
    v_mt = -V / 2 + math.sqrt((V / 2) ** 2 + T / (2 * rho * A))
    assert v0 == pytest.approx(v_mt, rel=2e-7)  # measured 4e-8


def test_edgewise_wind_sets_the_advance_ratio(aircraft):
    V = 10.0
    rec = run_records(aircraft, whirl(1.0, collective="fixed", fixed_collective_deg=6.0, wind_m_s=[V, 0.0, 0.0]))
    mu = rec.diag[:, OUT.mu]
    assert np.allclose(mu, V / (OMEGA * aircraft.rotor.radius_m), rtol=1e-12)
    # the edgewise flow flaps the rotor at 1/rev: blade 0's flap varies over a revolution, the mean thrust stays
    beta = rec.q("beta_0")[last_revolutions(rec.t, 2)]
    assert np.ptp(beta) > 1e-3


def test_shaft_power_balances_the_aerodynamic_torque(aircraft):
    """Steady hover on the whirl tower at 8 deg: the drive torque (the azimuth multiplier) balances the torque
    of the section forces about the shaft, Q = sum_k sum_j w_j r_j f_t, f_t = F_C cos(theta + tw) - F_N
    sin(theta + tw) the in-plane force along the direction of motion, on the flat disk (the 2.7 deg coning and
    1.3 deg lag of the blade's frames neglected), and the power is that torque times Omega. Measured: the drive
    torque is 0.86 % above this flat-disk sum (and equal to 1e-6 to the torque of the kernel's blade loads
    about the shaft, the same computation the driven solve makes); tolerance 2 %."""
    rec = hover_run(8.0)
    m = last_revolutions(rec.t, 4)
    lay, r = rec.layout, aircraft.rotor
    theta = rec.q("theta")[m]  # (n, n_b)
    tw = np.array([r.twist_at_rad(x) for x in lay.section_radii])
    from tiltwing.aero.blade_element import gauss_points

    radii, weights = gauss_points(r.root_cutout_m, r.radius_m, r.gauss_points)
    FN, FC = rec.sec[m][..., 5], rec.sec[m][..., 6]  # (n, n_b, n_p), N/m
    ang = theta[:, :, None] + tw[None, None, :]
    f_t = FC * np.cos(ang) - FN * np.sin(ang)
    Q_aero = np.sum(weights * radii * f_t, axis=(1, 2))  # N m about +n
    shaft = rec.diag[m, OUT.shaft_torque]
    assert shaft.mean() == pytest.approx(-Q_aero.mean(), rel=2e-2)
    power = rec.diag[m, OUT.rotor_power]
    assert power.mean() == pytest.approx(-Q_aero.mean() * OMEGA, rel=2e-2)
    assert shaft.mean() > 0.0  # the drive pushes the rotor forward against the profile and induced drag
