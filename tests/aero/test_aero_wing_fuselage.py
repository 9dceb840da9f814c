"""Wing (steady table look-up) and fuselage (flat-plate drag): signs and magnitudes in simple cases."""

import math

import numpy as np
import pytest

from tiltwing.aero import AirfoilTable, airfoil_model, fuselage_drag, wing_loads

D = math.pi / 180
RHO, S, CBAR = 1.225, 8.0, 1.2


def _wing(c_hat, n_hat, W, table):
    F, M = np.zeros(3), np.zeros(3)
    out = wing_loads(np.asarray(c_hat, float), np.asarray(n_hat, float), np.asarray(W, float), RHO, S, CBAR,
                     airfoil_model(table, "naca0012"), F, M)
    return out, F, M


def test_cruise_wing_at_5_deg_lifts_along_plus_z(table):
    # cruise-like: flying +X at 60 m/s through still air, chord pitched up 5 deg (leading edge forward, +X)
    V, a = 60.0, 5 * D
    c = [math.cos(a), 0, math.sin(a)]
    n = [-math.sin(a), 0, math.cos(a)]
    (alpha, Vo, cl, cd), F, M = _wing(c, n, [-V, 0, 0], table)
    assert alpha == pytest.approx(a, abs=1e-14) and Vo == pytest.approx(V)
    assert (cl, cd) == pytest.approx((0.55, 0.0076), abs=1e-12)
    qS = 0.5 * RHO * V * V * S
    # lift perpendicular to the relative wind (+Z), drag along it (-X, opposing the motion)
    assert F == pytest.approx([-qS * cd, 0.0, qS * cl], abs=1e-9)
    assert np.allclose(M, 0.0)  # the packaged moment model is zero in the attached range


def test_wing_moment_sign_is_nose_up_about_span_axis():
    alpha = np.radians(np.linspace(-180, 180, 37))
    t = AirfoilTable("cm", alpha, [0.0], 0 * alpha, 0 * alpha + 0.01, 0 * alpha + 0.05)  # constant cm = +0.05
    a = 5 * D
    c = np.array([math.cos(a), 0, math.sin(a)])
    n = np.array([-math.sin(a), 0, math.cos(a)])
    (_, V, _, _), F, M = _wing(c, n, [-50.0, 0, 0], t)
    s = np.cross(c, n)
    assert s == pytest.approx([0, -1, 0])  # span axis along -Y: a moment about it raises the nose (+X -> +Z)
    assert M == pytest.approx(0.5 * RHO * 2500 * S * CBAR * 0.05 * s)
    assert M[1] < 0  # nose-up = rotation about -Y in this geometry


def test_wing_negative_alpha_and_helicopter_mode(table):
    a = -6 * D
    (alpha, V, cl, cd), F, _ = _wing([1, 0, 0], [0, 0, 1], [-40 * math.cos(a), 0, 40 * math.sin(a)], table)
    assert alpha == pytest.approx(a) and cl == pytest.approx(-0.66)
    assert F[2] < 0  # lift down at negative alpha
    # helicopter mode (delta = 0): chord vertical, leading edge up (c = +Z), normal aft-facing n = -X... the
    # rotor downwash W = (0, 0, -10) comes from the leading edge: alpha = 0, pure drag, along -Z
    (alpha, V, cl, cd), F, _ = _wing([0, 0, 1], [-1, 0, 0], [0, 0, -10.0], table)
    assert alpha == pytest.approx(0.0, abs=1e-15)
    assert F == pytest.approx([0, 0, -0.5 * RHO * 100 * S * 0.0064], abs=1e-12)
    # hover in a gust from ahead (W along -X): the flow meets the wing broadside, alpha = 90 deg; the normal force
    # cl cos + cd sin = 1.8 acts along the wind (drag ~ 1.8 q S, lift ~ 0.07 q S)
    (alpha, V, cl, cd), F, _ = _wing([0, 0, 1], [-1, 0, 0], [-10.0, 0, 0], table)
    assert alpha == pytest.approx(90 * D)
    qS = 0.5 * RHO * 100 * S
    assert F == pytest.approx([-1.8 * qS, 0, 0.07 * qS], abs=1e-9)


def test_wing_zero_speed_is_zero(table):
    (alpha, V, cl, cd), F, M = _wing([1, 0, 0], [0, 0, 1], [0.0, 3.0, 0.0], table)  # spanwise flow only
    assert (alpha, V) == (0.0, 0.0) and np.all(F == 0) and np.all(M == 0)


def test_fuselage_drag_opposes_motion_with_axis_areas():
    F = np.zeros(3)
    fx, fz = 1.5, 6.0
    # moving forward at 40 m/s in still air: W = -v
    fuselage_drag(np.array([-40.0, 0, 0]), RHO, fx, fz, F)
    assert F == pytest.approx([-0.5 * RHO * 1600 * fx, 0, 0])
    # climbing at 5 m/s: the vertical area
    fuselage_drag(np.array([0, 0, -5.0]), RHO, fx, fz, F)
    assert F == pytest.approx([0, 0, -0.5 * RHO * 25 * fz])
    # combined: |W| multiplies each component, F . W > 0 (along the relative air), F_y = 0
    W = np.array([-30.0, 2.0, 4.0])
    fuselage_drag(W, RHO, fx, fz, F)
    Wm = np.linalg.norm(W)
    assert F == pytest.approx([0.5 * RHO * Wm * W[0] * fx, 0.0, 0.5 * RHO * Wm * W[2] * fz])
    assert F @ W > 0
    fuselage_drag(np.zeros(3), RHO, fx, fz, F)
    assert np.all(F == 0)


# ---- the slipstream at the wing (aero/slipstream.py): momentum theory's limits ----------------------------------
def test_slipstream_develops_from_the_disk_to_the_far_wake():
    """Actuator disk in hover: v0 at the disk, 2 v0 and radius R / sqrt 2 far behind (Glauert; Leishman 2.3)."""
    from tiltwing.aero.slipstream import slipstream_velocity

    v0, R = 10.0, 5.0
    v, Rs = slipstream_velocity(v0, 0.0, 1e-9, R)
    assert v == pytest.approx(v0, rel=1e-9) and Rs == pytest.approx(R, rel=1e-9)
    v, Rs = slipstream_velocity(v0, 0.0, 1e6, R)
    assert v == pytest.approx(2 * v0, rel=1e-9) and Rs == pytest.approx(R / np.sqrt(2), rel=1e-9)
    v, Rs = slipstream_velocity(v0, 0.0, R, R)  # one radius behind: 1 + 1/sqrt 2
    assert v == pytest.approx(v0 * (1 + 1 / np.sqrt(2)), rel=1e-12)
    # fast axial flow: little contraction (continuity with the free stream)
    v, Rs = slipstream_velocity(1.0, 100.0, 1e6, R)
    assert Rs == pytest.approx(R * np.sqrt(101.0 / 102.0), rel=1e-9)
    # no flow toward the wing: none
    assert slipstream_velocity(-1.0, 0.0, 1.0, R)[0] == 0.0
    assert slipstream_velocity(5.0, -20.0, 1.0, R)[0] == 0.0
    assert slipstream_velocity(5.0, 0.0, -1.0, R)[0] == 0.0


@pytest.mark.parametrize("R_s, y_r, f", [(10.0, 0.0, 1.0), (2.0, 0.0, 0.5), (2.0, 3.0, 3.0 / 8.0),
                                          (2.0, -4.0, 0.25), (1.0, 6.0, 0.0)])
def test_immersed_fraction_is_the_overlap_of_slipstream_and_span(R_s, y_r, f):
    from tiltwing.aero.slipstream import immersed_fraction

    assert immersed_fraction(R_s, y_r, 8.0) == pytest.approx(f, abs=1e-15)
