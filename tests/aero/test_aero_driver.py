"""Standalone airfoil driver: motion helper, options, default pitch rate, quasi-steady pitch damping."""

import math

import numpy as np
import pytest

from tiltwing.aero import harmonic_pitch, naca0012, run_section, run_section_uv
from tiltwing.aero.bl_constants import N_COLS, bl_at_mach, bl_table
from tiltwing.aero.section import N_SECTION_STATES as NS, kirchhoff_separation_point

D = math.pi / 180


def test_harmonic_pitch_motion():
    m = harmonic_pitch(5 * D, 10 * D, 0.1, 0.3, 0.61, cycles=3, points_per_cycle=100, a_sound=340.0)
    assert m.V == pytest.approx(102.0) and m.omega == pytest.approx(2 * 102.0 * 0.1 / 0.61)
    assert m.t.size == 301 and m.t[-1] == pytest.approx(3 * 2 * math.pi / m.omega)
    assert m.alpha.max() == pytest.approx(15 * D, rel=1e-3) and m.alpha[0] == pytest.approx(5 * D)
    assert np.allclose(m.pitch_rate, np.gradient(m.alpha, m.t), atol=1e-3 * 10 * D * m.omega)
    with pytest.raises(ValueError):
        harmonic_pitch(0, 1 * D, 0.0, 0.3, 0.5)


def test_default_pitch_rate_is_alpha_dot_and_options_checked():
    m = harmonic_pitch(2 * D, 2 * D, 0.2, 0.2, 0.5, cycles=4, points_per_cycle=400)
    a = run_section(m.t, m.alpha, m.V, 0.5)                        # pitch rate from np.gradient
    b = run_section(m.t, m.alpha, m.V, 0.5, pitch_rate=m.pitch_rate)  # analytic
    assert np.max(np.abs(a.C_N - b.C_N)) < 2e-3 * np.max(np.abs(b.C_N))
    c = run_section(m.t, m.alpha, m.V, 0.5, pitch_rate=0.0)           # plunge-equivalent: no q
    assert np.max(np.abs(c.C_M - b.C_M)) > 1e-3
    with pytest.raises(TypeError, match="unknown option"):
        run_section(m.t, m.alpha, m.V, 0.5, tc=1.0)
    with pytest.raises(ValueError):
        run_section(m.t[::-1], m.alpha, m.V, 0.5)
    h = run_section(m.t, m.alpha, m.V, 0.5, table=naca0012("2e6"), tc_factor=1.0, fade_speed=0.5)
    h2 = run_section(m.t, m.alpha, m.V, 0.5, table=naca0012("2e6"), time_constant_factor=1.0, fade_speed=0.5)
    assert np.array_equal(h.C_N, h2.C_N)
    assert np.all(np.isfinite(h.C_L)) and h.states.shape == (m.t.size, NS)
    # C_L, C_D are the wind-axis projections of C_N, C_C
    assert np.allclose(h.C_L, h.C_N * np.cos(h.alpha) + h.C_C * np.sin(h.alpha))
    assert np.allclose(h.C_D, h.C_N * np.sin(h.alpha) - h.C_C * np.cos(h.alpha))


def test_quasi_steady_pitch_damping():
    # slow pitch ramp through alpha = 0 at M = 0.1 (q = alpha_dot c / V = 0.01): after the impulsive transients the
    # moment about c/4 is the static part [K0 + K1 (1-f) + K2 sin(pi f^2)] C_N^f + C_M0 plus the pitch damping
    # -(0.325 K_aM + C_Na/16) q, K_aM = 1/(1-M) -- within 8 % of Theodorsen's -pi/4 q at low Mach
    M, c = 0.1, 0.5
    V = M * 340.3
    q = 0.01
    rate = q * V / c
    t = np.linspace(0.0, 4 * D / rate, 4001)
    alpha = -2 * D + rate * t
    h = run_section(t, alpha, V, c, pitch_rate=rate)
    i = np.argmin(np.abs(alpha))
    row = np.empty(N_COLS)
    bl_at_mach(M, bl_table, row)
    aE = h.alpha_E[i]
    f = kirchhoff_separation_point(abs(aE), row[1], row[2], row[3])
    cna = row[10] / math.sqrt(1 - M * M)
    cnf = cna * 0.25 * (1 + math.sqrt(f)) ** 2 * aE
    static = (row[4] + row[5] * (1 - f) + row[6] * math.sin(math.pi * f * f)) * cnf + row[9]
    damping = h.C_M[i] - static
    expected = -(0.325 / (1 - M) + cna / 16) * q
    assert damping == pytest.approx(expected, rel=0.01)
    assert damping == pytest.approx(-math.pi / 4 * q, rel=0.10)


def test_uv_form_reverse_flow_and_scalar_inputs():
    t = np.linspace(0, 0.5, 501)
    h = run_section_uv(t, -40.0, 0.0, 0.4)  # flying backwards: alpha = 180 deg, the table's reverse-flow drag
    assert np.allclose(h.alpha, math.pi) and h.C_D[-1] == pytest.approx(0.025, rel=1e-9)
