"""Modes (modes.py): vacuum fan diagram against the analytic blade frequencies, the multiblade split, the
Lock-number flap damping in hover, Floquet exponents in hover and in edgewise flow."""

from __future__ import annotations

import numpy as np
import pytest

from tiltwing.modes import campbell, floquet, linear_modes
from tiltwing.trim import trim

SPEEDS = (16.0, 40.0, 48.0)  # rad/s: 0.4, 1 and 1.2 x nominal


@pytest.fixture(scope="module")
def vacuum_fan(aircraft):
    return campbell(aircraft, SPEEDS), campbell(aircraft, SPEEDS, fixed_frame=True)


def _named(ds, i, prefix):
    d = ds.isel(rotor_speed_rad_s=i)
    sel = np.array([str(n).startswith(prefix) for n in d.name.values])
    return d.isel(mode=np.flatnonzero(sel))


def test_vacuum_frequencies_match_the_analytic_flap_and_lag(aircraft, vacuum_fan):
    """Rotating frame, vacuum: flap at nu_beta Omega and lag at sqrt(e S_zeta/I_zeta Omega^2 + k/I_zeta), each
    n_b times, within 0.5 % (issue 11; Johnson, Helicopter Theory, ch. 9). Measured: flap 6e-5, lag 1e-9."""
    rot, _ = vacuum_fan
    nb = aircraft.rotor.blades
    for i, om in enumerate(SPEEDS):
        flap, lag = _named(rot, i, "flap"), _named(rot, i, "lag")
        assert len(flap.mode) == nb and len(lag.mode) == nb
        np.testing.assert_allclose(flap.frequency_rad_s, aircraft.flap_frequency_per_rev * om, rtol=5e-3)
        np.testing.assert_allclose(lag.frequency_rad_s, aircraft.lag_frequency_rad_s(om), rtol=5e-3)


def test_fixed_frame_cyclic_modes_split_by_one_per_rev(aircraft, vacuum_fan):
    """Fixed frame (multiblade): collective and reactionless modes keep the rotating frequency, the two cyclic
    ones sit at nu_d -+ Omega (damped frequency nu_d: imaginary parts), to 1e-6."""
    rot, fix = vacuum_fan
    for i, om in enumerate(SPEEDS):
        for joint in ("flap", "lag"):
            nu_d = float(_named(rot, i, joint).imag_rad_s[0])
            cyc = np.sort(np.abs(_named(fix, i, f"{joint} cyclic").imag_rad_s.values))
            np.testing.assert_allclose(cyc, np.sort([abs(nu_d - om), nu_d + om]), rtol=1e-6)
            for kind in ("collective", "reactionless"):
                np.testing.assert_allclose(_named(fix, i, f"{joint} {kind}").imag_rad_s, nu_d, rtol=1e-6)


def test_hover_flap_damping_follows_the_lock_number(aircraft):
    """With aerodynamics at 40 rad/s (whirl tower, 6 deg), the rotating-frame flap modes that the uniform
    inflow leaves alone have damping ratio gamma / (16 nu_beta) within 10 % (issue 11; Johnson ch. 9).
    Measured -1 %."""
    ds = campbell(aircraft, [40.0], aero=True, collective_deg=6.0)
    flap = _named(ds, 0, "flap")
    theory = aircraft.lock_number / (16 * aircraft.flap_frequency_per_rev)
    assert len(flap.mode) >= aircraft.rotor.blades - 1
    assert np.median(flap.damping_ratio.values) == pytest.approx(theory, rel=0.1)


def test_floquet_in_hover_equals_the_eigenvalues(aircraft, hover):
    """In hover the system is time-invariant: the Floquet exponents of the one-revolution map (time
    integration) have the real parts of A's eigenvalues (central differences of the plant): lag within 1 %,
    flap within 3 % (the section states are left to follow in the monodromy; measured 0.2 % and 1 %)."""
    fl = floquet(hover.rig, hover.state, radius=aircraft.rotor.radius_m)
    lin = linear_modes(hover.rig, hover.state, vacuum=False, fixed_frame=False)
    lag_f = fl.real_1_per_s.values[np.abs(fl.real_1_per_s.values + 4.6) < 1.0]
    lag_l = lin.real_1_per_s.values[[str(n) == "lag" for n in lin.name.values]]
    assert len(lag_f) == aircraft.rotor.blades * 2
    np.testing.assert_allclose(lag_f, np.median(lag_l), rtol=0.01)
    flap_l = np.median(lin.real_1_per_s.values[[str(n) == "flap" for n in lin.name.values]])
    assert np.any(np.abs(fl.real_1_per_s.values / flap_l - 1) < 0.03)


def test_floquet_flap_damping_in_edgewise_flow_is_the_lock_number(aircraft):
    """Helicopter mode at 100 kt (mu = 0.26): the rotor is periodic. The mean real part of the 2 n_b flap
    exponents is -gamma Omega / 16 (Peters & Hohenemser 1971: the trace of the hinged blade's damping averages
    to gamma/8 at any mu below reversed-flow effects) within 10 %. Measured +5 %."""
    t = trim(aircraft, speed_kt=100.0, tilt_deg=0.0)
    fl = floquet(t.rig, t.state, radius=aircraft.rotor.radius_m)
    flap = fl.real_1_per_s.values[(fl.real_1_per_s.values < -10) & (fl.real_1_per_s.values > -25)]
    assert len(flap) == 2 * aircraft.rotor.blades, fl.real_1_per_s.values
    theory = -aircraft.lock_number * t.condition.omega / 16
    assert flap.mean() == pytest.approx(theory, rel=0.1)


def test_output_matrices_of_linear_outputs(hover):
    """C and D (linear.output_matrices) about the trimmed hover on the trim rig: the output v0 is the inflow
    state (C = 1 there, 0 elsewhere); the hub's axial velocity V_ax = v_hub . n depends on no free state (the
    fuselage is clamped, the hub rigid to it); no output but the multipliers depends on the inputs'
    accelerations (D of thrust = 0, D of the shaft torque not)."""
    from tiltwing.linear import free_state_index, output_matrices

    rig = hover.rig
    C, D, names = output_matrices(rig, ["V_ax", "v0", "thrust", "shaft_torque"], y=hover.state)
    states = [rig.layout.state_names()[k] for k in free_state_index(rig.layout)]
    j = states.index("induced velocity v0")
    assert C[1, j] == pytest.approx(1.0, abs=1e-8) and np.abs(np.delete(C[1], j)).max() < 1e-8
    assert np.abs(C[0]).max() < 1e-8
    assert np.all(D[:3] == 0.0) and np.abs(D[3]).max() > 0.0
