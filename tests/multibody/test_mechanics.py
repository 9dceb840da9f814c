"""Textbook mechanics with the joint-coordinate engine: energy, pendulum frequencies, driving multipliers,
rotating flap and lag frequencies (Johnson, Helicopter Theory, ch. 9; physics.md 9).

Geometries: the builder's built-in defaults (TiltwingMassGeometry()) and the packaged aircraft as the model
builds it (model.mass_geometry(load_aircraft()): 1490 kg fuselage, blade inertia (0.685, 72.08, 72.75) kg m^2)."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from tiltwing.config import load_aircraft
from tiltwing.model import mass_geometry

from tiltwing.multibody import Body, MultibodySystem, TiltwingMassGeometry, Tree, build_tiltwing_tree
from tiltwing.multibody.tiltwing_tree import beta_index, theta_index, zeta_index

G = 9.80665
AIRCRAFT = load_aircraft()
GEOMETRIES = {"builtin": TiltwingMassGeometry(), "shipped": mass_geometry(AIRCRAFT)}


def integrate(system, q0, qd0, t_end, driven=None, rtol=1e-11, atol=1e-12, t_eval=None):
    n = system.n
    drv = np.zeros(n, np.int64) if driven is None else np.asarray(driven, np.int64)

    def rhs(t, y):
        qdd, _ = system.accelerations(y[:n], y[n:], driven=drv)  # driven at zero acceleration
        return np.concatenate([y[n:], qdd])

    return solve_ivp(rhs, (0.0, t_end), np.concatenate([q0, qd0]), method="DOP853", rtol=rtol, atol=atol,
                     t_eval=t_eval)


def double_pendulum(m=1.0, l=1.0):
    """Two equal point masses (tiny inertia) on massless rods, hinged about +Y; q = 0 hangs down."""
    t = Tree()
    tiny = 1e-9 * np.eye(3)
    t.add(Body("upper", -1, "revolute", (0.0, 1.0, 0.0), mass=m, com=(0.0, 0.0, -l), inertia=tiny))
    t.add(Body("lower", 0, "revolute", (0.0, 1.0, 0.0), origin=(0.0, 0.0, -l), mass=m, com=(0.0, 0.0, -l),
               inertia=tiny))
    return MultibodySystem(t.compile(), gravity=(0.0, 0.0, -G))


def zero_crossing_period(t, x):
    s = np.sign(x)
    idx = np.where(s[:-1] * s[1:] < 0)[0]
    tc = t[idx] - x[idx] * (t[idx + 1] - t[idx]) / (x[idx + 1] - x[idx])
    return 2.0 * np.mean(np.diff(tc))


def test_double_pendulum_conserves_energy_over_20_s():
    sys_ = double_pendulum()
    q0, qd0 = np.array([1.2, -0.7]), np.array([0.0, 0.5])
    E0 = sum(sys_.energy(q0, qd0))
    sol = integrate(sys_, q0, qd0, 20.0, rtol=1e-12, atol=1e-13)
    E1 = sum(sys_.energy(sol.y[:2, -1], sol.y[2:, -1]))
    scale = abs(sys_.energy(q0, qd0)[1]) + sys_.energy(q0, qd0)[0]
    assert abs(E1 - E0) / scale < 5e-12  # measured 9.3e-13 (DOP853, rtol 1e-12)


def test_double_pendulum_small_angle_frequencies():
    """Equal masses and lengths: omega^2 = (g/l)(2 -+ sqrt 2); start each normal mode alone."""
    sys_ = double_pendulum()
    for sign in (+1.0, -1.0):
        w = math.sqrt(G * (2.0 - sign * math.sqrt(2.0)))
        mode = np.array([1.0, sign * math.sqrt(2.0)])  # (theta1, theta2 - relative) for the mode
        # relative coordinate q2 = phi2 - phi1, with the mode shape (1, +-sqrt2) in absolute angles
        q0 = 1e-4 * np.array([mode[0], mode[1] - mode[0]])
        t = np.linspace(0.0, 20.0, 20001)
        sol = integrate(sys_, q0, np.zeros(2), 20.0, t_eval=t)
        period = zero_crossing_period(t, sol.y[0])
        # measured 1.7e-9 and 2.0e-8 (zero-crossing interpolation on the 1 ms grid; the amplitude's own
        # frequency shift ~ theta^2/16 ~ 1e-9); tolerance 1e-7
        assert abs(2 * math.pi / period - w) / w < 1e-7


def locked_rotor_tree(**kw):
    return build_tiltwing_tree(TiltwingMassGeometry(**kw))


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_spin_up_multiplier_equals_rigid_body_torque(geometry):
    """Rotor on a clamped airframe, blades locked, driven with psi_ddot = alpha: lambda_psi = I_zz alpha, the
    polar inertia from the mass properties (hub + links + blades about the shaft), whatever the speed.
    Measured <= 1.1e-14 relative; tolerance 5e-14."""
    g = GEOMETRIES[geometry]
    sys_ = MultibodySystem(build_tiltwing_tree(g))
    driven = np.ones(16, np.int64)
    alpha = 3.7
    gamma = np.zeros(16)
    gamma[3] = alpha
    li = g.link_inertia
    I_zz = g.hub_polar_inertia + g.n_blades * (
        li + g.flap_link_mass * (0.5 * (g.flap_hinge + g.pitch_bearing)) ** 2
        + li + g.pitch_link_mass * (0.5 * (g.pitch_bearing + g.lag_hinge)) ** 2
        + g.blade_inertia[2] + g.blade_mass * g.blade_cm_radius ** 2)
    for omega in (0.0, 20.0, 40.0):
        q = np.zeros(16)
        q[3] = 0.3
        qd = np.zeros(16)
        qd[3] = omega
        _, lam = sys_.accelerations(q, qd, driven=driven, gamma=gamma, gravity=np.zeros(3))
        assert abs(lam[3] - I_zz * alpha) < 5e-14 * I_zz * alpha


def flap_body_properties(g):
    """Mass properties about the flap hinge of everything outboard of it, in the blade frame (r, t, n):
    A = I_rr, B = I_tt, C = I_nn about the hinge, S = first moment along r."""
    parts = [
        (g.flap_link_mass, 0.5 * (g.pitch_bearing - g.flap_hinge), (g.link_inertia,) * 3),
        (g.pitch_link_mass, 0.5 * (g.lag_hinge + g.pitch_bearing) - g.flap_hinge, (g.link_inertia,) * 3),
        (g.blade_mass, g.blade_cm_radius - g.flap_hinge, g.blade_inertia),
    ]
    A = sum(p[2][0] for p in parts)
    B = sum(p[2][1] + p[0] * p[1] ** 2 for p in parts)
    C = sum(p[2][2] + p[0] * p[1] ** 2 for p in parts)
    S = sum(p[0] * p[1] for p in parts)
    return A, B, C, S


def rotating_response(g, coord, omega=40.0, t_end=1.6):
    sys_ = MultibodySystem(build_tiltwing_tree(g), gravity=(0.0, 0.0, 0.0))
    driven = np.ones(16, np.int64)
    free = [coord(k) for k in range(g.n_blades)]
    driven[free] = 0
    q0 = np.zeros(16)
    qd0 = np.zeros(16)
    qd0[3] = omega
    q0[free] = 1e-4 * np.array([1.0, -0.5, 0.3, 0.8])
    t = np.linspace(0.0, t_end, 8001)
    sol = integrate(sys_, q0, qd0, t_end, driven=driven, t_eval=t)
    return t, sol.y[free]


def test_flap_frequency_matches_textbook_for_a_slender_blade():
    """nu_beta^2 = 1 + e S_beta / I_beta (Johnson 9.2) for a blade with no chordwise or torsional inertia.
    Zero crossings of 1.6 s of response on a 0.2 ms grid: measured <= 2.6e-9; tolerance 1e-8."""
    g = TiltwingMassGeometry(blade_inertia=(1e-9, 60.0, 60.0), link_inertia=1e-9)
    A, B, C, S = flap_body_properties(g)
    assert abs(C - B) < 1e-9 and A < 1e-8
    nu = math.sqrt(1.0 + g.flap_hinge * S / B)
    t, beta = rotating_response(g, beta_index)
    for k in range(4):
        nu_meas = 2 * math.pi / zero_crossing_period(t, beta[k]) / 40.0
        assert abs(nu_meas - nu) / nu < 1e-8


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_flap_and_lag_frequencies_from_the_blade_mass_properties(geometry):
    """Rigid-body forms: nu_beta^2 = (C - A + e S)/B about the flap hinge (reduces to 1 + eS/I for a slender
    blade); nu_zeta^2 = e_l S_zeta / I_zeta about the lag hinge (exact for rotation about n).
    Measured <= 2.5e-9 (flap) and 9.8e-10 (lag); tolerance 1e-8."""
    g = GEOMETRIES[geometry]
    A, B, C, S = flap_body_properties(g)
    nu_b = math.sqrt((C - A + g.flap_hinge * S) / B)
    t, beta = rotating_response(g, beta_index)
    for k in range(4):
        nu_meas = 2 * math.pi / zero_crossing_period(t, beta[k]) / 40.0
        assert abs(nu_meas - nu_b) / nu_b < 1e-8
    x = g.blade_cm_radius - g.lag_hinge
    S_z = g.blade_mass * x
    I_z = g.blade_inertia[2] + g.blade_mass * x ** 2
    nu_z = math.sqrt(g.lag_hinge * S_z / I_z)
    t, zeta = rotating_response(g, zeta_index, t_end=3.0 * 2 * math.pi / (nu_z * 40.0))
    for k in range(4):
        nu_meas = 2 * math.pi / zero_crossing_period(t, zeta[k]) / 40.0
        assert abs(nu_meas - nu_z) / nu_z < 1e-8
    if geometry == "shipped":
        # the aircraft file's derived numbers (config, "flap 1.04/rev, lag 0.34/rev"): the lag one is the same
        # rigid form (equal to round-off); the flap one is the slender form 1 + e S/I_beta, which drops the
        # blade's thickness term A + B - C (-0.039 kg m^2 here): nu^2 larger by (A + B - C)/B, i.e.
        # nu larger by 5.95e-5 relative against the simulated rigid blade. Tolerances 1e-14 and 1 % of that.
        assert AIRCRAFT.lag_frequency_per_rev == pytest.approx(nu_z, rel=1e-14)
        slender_shift = (A + B - C) / B / (2 * nu_b * nu_b)
        assert AIRCRAFT.flap_frequency_per_rev / nu_b - 1 == pytest.approx(slender_shift, rel=0.01)
        assert round(AIRCRAFT.flap_frequency_per_rev, 2) == 1.04 and round(nu_z, 2) == 0.34


def test_free_tiltwing_tree_conserves_energy_over_10_s():
    """No aerodynamics, damping or driving: the 16-coordinate tree of the packaged aircraft, spinning and
    flapping, keeps T + V. Measured 3.8e-12 of T (DOP853, rtol 1e-10); tolerance 2e-11."""
    sys_ = MultibodySystem(build_tiltwing_tree(GEOMETRIES["shipped"]))
    rng = np.random.default_rng(3)
    q0 = np.zeros(16)
    q0[2] = 0.3
    qd0 = rng.uniform(-0.2, 0.2, 16)
    qd0[3] = 40.0
    for k in range(4):
        q0[beta_index(k)] = rng.uniform(-0.05, 0.05)
        q0[theta_index(k)] = rng.uniform(-0.1, 0.1)
        q0[zeta_index(k)] = rng.uniform(-0.05, 0.05)
    E0 = sum(sys_.energy(q0, qd0))
    sol = integrate(sys_, q0, qd0, 10.0, rtol=1e-10, atol=1e-10)
    T1, V1 = sys_.energy(sol.y[:16, -1], sol.y[16:, -1])
    T0, _ = sys_.energy(q0, qd0)
    assert abs(T1 + V1 - E0) / T0 < 2e-11
