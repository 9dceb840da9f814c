"""Linearisation of the plant (linear.py) against the analytic blade frequencies: the whirl tower in vacuum,
rotor held at 40 rad/s, collective 0. In joint coordinates each blade's flap and lag are rotating-frame
coordinates, so about a steady state at constant Omega the plant is time-invariant and A's eigenvalues are the
rotating-frame modes: flap nu_beta Omega undamped, lag sqrt(nu_zeta^2 Omega^2 + k/I_zeta) with the damper's
ratio (config.Aircraft: from the tree's hinge moments, Johnson, Helicopter Theory, ch. 9)."""

from __future__ import annotations

import numpy as np
import pytest

from model_runs import OMEGA
from tiltwing.config import scenario_from_dict
from tiltwing.linear import linearize, step_study
from tiltwing.timeloop import Simulation


@pytest.fixture(scope="module")
def vacuum(aircraft):
    sc = scenario_from_dict({"spin_up": {"rotor_speed_rad_s": OMEGA},
                             "rig": {"mode": "whirl_tower", "vacuum": True, "rotor_speed": "held",
                                     "collective": "fixed", "fixed_collective_deg": 0.0}})
    # about the undeflected rotor at constant speed: in vacuum the blade's own weight is the only load off
    # this state, and its moment about the flap hinge changes with beta only at second order
    sim = Simulation(aircraft, sc)
    return sim, linearize(sim)


def modes(lin):
    s, f, z = lin.eigen()
    keep = f > 1.0  # the frozen section states and the inflow are exact zeros in vacuum
    return s[keep], f[keep], z[keep]


def test_flap_and_lag_frequencies_and_lag_damping(aircraft, vacuum):
    sim, lin = vacuum
    s, f, z = modes(lin)
    nb = sim.layout.n_blades
    flap = aircraft.flap_frequency_per_rev * OMEGA
    lag = aircraft.lag_frequency_rad_s(OMEGA)
    f_flap = f[np.abs(z) < 1e-6]  # undamped in vacuum
    assert len(f_flap) == 2 * nb
    # measured -6e-5: the slender-blade formula of the configuration leaves out the (A + B - C)/B term
    assert np.allclose(f_flap, flap, rtol=5e-4), (f_flap, flap)
    f_lag, z_lag = f[np.abs(z) > 1e-3], z[np.abs(z) > 1e-3]
    assert len(f_lag) == 2 * nb
    assert np.allclose(f_lag, lag, rtol=1e-6), (f_lag, lag)  # measured 1e-9
    assert np.allclose(z_lag, aircraft.lag_damping_ratio(OMEGA), rtol=1e-6)


def test_inputs_enter_as_the_drives_prescribe(vacuum):
    """B: every column finite; the tilt input does nothing on the whirl tower (the wing is clamped)."""
    _, lin = vacuum
    assert np.all(np.isfinite(lin.B))
    assert np.all(lin.B[:, lin.inputs.index("tilt")] == 0.0)


def test_step_study_converges(vacuum):
    sim, _ = vacuum
    study = step_study(sim)
    assert min(study.values()) < 1e-6, study


def test_hover_flap_damping_follows_the_lock_number(aircraft):
    """Whirl tower in hover at 8 deg collective, linearised about the state after 3 s: the cyclic and
    reactionless flap modes (those the uniform inflow does not couple) have the damping ratio of the classical
    Lock-number theory, gamma / (16 nu_beta) (Johnson, Helicopter Theory, ch. 9; gamma with a = 2 pi), within
    10 % as issue 11 asks. Measured: 0.415 against 0.424 (-2 %): the tabulated slope 6.30/rad and
    compressibility raise the aerodynamic damping, the 15 % root cut-out and the hinge offset lower it."""
    sc = scenario_from_dict({"solver": {"end_time_s": 3.0}, "spin_up": {"rotor_speed_rad_s": OMEGA},
                             "rig": {"mode": "whirl_tower", "rotor_speed": "held", "collective": "fixed",
                                     "fixed_collective_deg": 8.0}})
    sim = Simulation(aircraft, sc)
    sim.run_chunk(sim.n_steps)
    s, f, z = linearize(sim).eigen()
    nb = sim.layout.n_blades
    osc = (np.abs(s.imag) > 1.0) & (f > 0.8 * aircraft.flap_frequency_per_rev * OMEGA)
    # the flap modes: n_b - 1 conjugate pairs sharing one value, the collective one apart (inflow)
    values, counts = np.unique(np.round(s[osc], 6), return_counts=True)
    cyclic = values[counts == nb - 1]
    assert len(cyclic) == 2, values
    zeta = -cyclic.real / np.abs(cyclic)
    theory = aircraft.lock_number / (16.0 * aircraft.flap_frequency_per_rev)
    assert np.allclose(zeta, theory, rtol=0.1), (zeta, theory)


def test_multiblade_fixed_frame_modes_split_by_one_per_rev(aircraft, vacuum):
    """In multiblade coordinates the isotropic rotor on the whirl tower is time-invariant (A_mbc the same at two
    azimuths) and the fixed-frame flap modes sit at nu Omega (collective, reactionless) and |nu +- 1| Omega
    (cyclic), the lag modes likewise (Johnson, Helicopter Theory, 12.3)."""
    from tiltwing.linear import to_multiblade

    sim, lin = vacuum
    a1 = to_multiblade(lin, sim.layout, 0.3, OMEGA).A
    a2 = to_multiblade(lin, sim.layout, 1.1, OMEGA).A
    assert np.abs(a1 - a2).max() < 1e-6 * np.abs(a1).max()
    # the structural block: in vacuum nothing drives the (frozen) section states, which the transform turns
    # into fixed-frame 1/rev spirals
    mb = to_multiblade(lin, sim.layout, 0.3, OMEGA)
    k = [i for i, n in enumerate(mb.states) if n.startswith(("beta", "zeta"))]
    s = np.linalg.eigvals(a1[np.ix_(k, k)])
    freq = np.sort(np.abs(s.imag[s.imag > 1e-3])) / OMEGA  # per rev, one of each conjugate pair
    _, f_rot, z_rot = modes(lin)
    nu_b = f_rot[np.abs(z_rot) < 1e-6][0] / OMEGA
    lag = f_rot[np.abs(z_rot) > 1e-3]
    nu_z = lag[0] * np.sqrt(1 - z_rot[np.abs(z_rot) > 1e-3][0] ** 2) / OMEGA  # damped lag frequency
    expected = np.sort([nu_b, nu_b, abs(nu_b - 1), nu_b + 1, nu_z, nu_z, abs(nu_z - 1), nu_z + 1])
    np.testing.assert_allclose(freq, expected, rtol=1e-6)
