"""Section kernel, unsteady attached flow: indicial step, harmonic transfer function, Theodorsen, integration."""

import math

import numpy as np
import pytest
from scipy.special import hankel2

from tiltwing.aero import harmonic_pitch, make_bl_table, run_section
from tiltwing.aero.section import kirchhoff_separation_point, leishman_nguyen_time_constants

from aero_testutil import first_harmonic

D = math.pi / 180
A_SOUND = 340.3
C = 0.5


def _step(M, dalpha, tc, s_end=60.0):
    V = M * A_SOUND
    Ta, _ = leishman_nguyen_time_constants(M, 0.3, 0.14, 0.7, 0.53, C, A_SOUND, tc)
    t_end = s_end * C / (2 * V)
    # sample 0 at alpha = 0, the step completes within the first 1e-4 T_a (first-order hold), then a
    # geometric grid: the exponential update is exact for the held input after that
    t = np.concatenate([[0.0], np.geomspace(1e-4 * Ta, t_end, 4000)])
    alpha = np.full(t.size, dalpha)
    alpha[0] = 0.0
    h = run_section(t, alpha, V, C, pitch_rate=0.0, tc_factor=tc)
    return t, h, V, Ta


@pytest.mark.parametrize("M", [0.3, 0.5])
@pytest.mark.parametrize("tc", [0.75, 1.0])
def test_step_in_alpha_piston_theory_and_indicial_rise(M, tc):
    dalpha = 1.0 * D
    t, h, V, Ta = _step(M, dalpha, tc)
    beta2 = 1 - M * M
    # C_N(0+) = 4 dalpha / M (piston theory), plus the profile drag's normal component C_D0 sin(dalpha).
    # First-order hold over the first step (1e-4 T_a) costs 5e-5.
    assert h.C_N[1] == pytest.approx(4 * dalpha / M + 0.0064 * math.sin(dalpha), rel=2e-4)
    # circulatory part: the model's indicial function, exactly (the update is exact for a held input)
    s = 2 * V * t / C
    phi = 1 - 0.3 * np.exp(-0.14 * beta2 * s) - 0.7 * np.exp(-0.53 * beta2 * s)
    sel = t > 1e-3 * Ta
    assert np.allclose(h.alpha_E[sel], dalpha * phi[sel], rtol=0, atol=1e-4 * dalpha)
    # impulsive part: (4 dalpha / M) exp(-t / T_a), T_a = tc K_a c / a
    cna = 6.3025 / math.sqrt(beta2)
    alpha1, S1, S2 = {0.3: (15.25, 3.0, 2.3), 0.5: (10.5, 3.5, 1.2)}[M]
    f = np.array([kirchhoff_separation_point(abs(a), alpha1 * D, S1 * D, S2 * D) for a in h.alpha_E])
    circ = cna * 0.25 * (1 + np.sqrt(f)) ** 2 * h.alpha_E + 0.0064 * math.sin(dalpha)
    imp = h.C_N - circ
    for k in (0.5, 1.0, 2.0, 3.0):
        i = np.argmin(np.abs(t - k * Ta))
        assert imp[i] == pytest.approx(4 * dalpha / M * math.exp(-t[i] / Ta), rel=2e-3, abs=1e-4 * 4 * dalpha / M)
    # settles to the steady value
    assert h.alpha_E[-1] == pytest.approx(dalpha, rel=2e-3)


def _harmonic(k, M, constants, amp=0.5 * D):
    ppc = 256
    cycles = max(4, int(math.ceil(160 * k / (2 * math.pi))) + 2)  # > 160 semichords: transients < 1e-9
    m = harmonic_pitch(0.0, amp, k, M, C, cycles=cycles, points_per_cycle=ppc, a_sound=A_SOUND)
    h = run_section(m.t, m.alpha, m.V, C, pitch_rate=m.pitch_rate, constants=constants)
    sl = slice(-ppc - 1, -1)
    return first_harmonic(m.t[sl], h.alpha_E[sl], m.omega) / amp  # alpha_E / alpha, complex


def _model_tf(k, M, A1, b1, A2, b2):
    be2 = 1 - M * M
    return ((1 - A1 - A2) + be2 * (A1 * b1 / (b1 * be2 + 1j * k) + A2 * b2 / (b2 * be2 + 1j * k))) * (1 + 1j * k)


def _theodorsen(k):
    return hankel2(1, k) / (hankel2(1, k) + 1j * hankel2(0, k))


KS = [0.02, 0.05, 0.1, 0.2, 0.5, 1.0]
BEDDOES = (0.3, 0.14, 0.7, 0.53)
"""Beddoes' indicial constants in every row (the default table has them at M >= 0.3 only)."""


@pytest.mark.parametrize("k", KS)
def test_harmonic_pitch_matches_the_model_transfer_function(k):
    # pitch about c/4 at M = 0.05, 0.5 deg: circulatory response alpha_E = C_N^C / C_Na against the state-space
    # model's own transfer function (alpha + q/2) * beta^2 sum A_j b_j / (b_j beta^2 + i k): 0.5 % and 0.3 deg
    M = 0.05
    H = _harmonic(k, M, make_bl_table(indicial=BEDDOES))
    Hm = _model_tf(k, M, *BEDDOES)
    assert abs(H / Hm) == pytest.approx(1.0, abs=0.005)
    assert math.degrees(np.angle(H / Hm)) == pytest.approx(0.0, abs=0.3)


@pytest.mark.parametrize("k", KS)
def test_jones_indicial_option_matches_theodorsen(k):
    # with R.T. Jones' Wagner fit (A0 = 1/2) the circulatory response is Theodorsen's C(k) (alpha + q/2) within
    # the fit's known error: 2.1 % in magnitude and 1.3 deg in phase over 0.01 <= k <= 2 (beta^2 = 0.9975 here)
    M = 0.05
    H = _harmonic(k, M, make_bl_table(indicial="jones"))
    Ht = _theodorsen(k) * (1 + 1j * k)
    assert abs(H / Ht) == pytest.approx(1.0, abs=0.025)
    assert math.degrees(np.angle(H / Ht)) == pytest.approx(0.0, abs=1.5)


@pytest.mark.parametrize("k, mag, phase", [(0.02, 1.030, 0.51), (0.1, 1.077, -5.45), (0.5, 0.939, -33.4),
                                           (1.0, 0.668, -53.8)])
def test_default_beddoes_fit_departs_from_theodorsen_as_documented(k, mag, phase):
    # Beddoes' compressible fit (theory.md 3.3) has phi(0) = 0, not Wagner's 1/2: its circulatory response
    # lags C(k) increasingly with k.  docs/aerodynamics.md quotes these numbers; this keeps them true.  (Why the
    # default table has Jones' fit in its M = 0 row.)
    H = _harmonic(k, 0.05, make_bl_table(indicial=BEDDOES))
    r = H / (_theodorsen(k) * (1 + 1j * k))
    assert abs(r) == pytest.approx(mag, abs=0.005)
    assert math.degrees(np.angle(r)) == pytest.approx(phase, abs=0.3)


def test_exponential_update_is_second_order_for_varying_speed():
    # V(t) = 60 + 30 sin, alpha and pitch rate varying: the first-order-hold exponential update converges at
    # second order (error ratio ~4 per halving) toward a 64x finer reference (measured 0.0119, 0.0033, 0.00084:
    # ratios 3.6, 3.9)
    T = 0.2

    def run(n):
        t = np.linspace(0, 2 * T, 2 * n + 1)
        V = 60 + 30 * np.sin(2 * np.pi * t / T)
        w = 2 * np.pi / (0.7 * T)
        return run_section(t, 4 * D + 3 * D * np.sin(w * t), V, 0.4, pitch_rate=3 * D * w * np.cos(w * t))

    ref = run(6400)
    errs = []
    for n in (100, 200, 400):
        h = run(n)
        errs.append(np.max(np.abs(h.C_N - ref.C_N[:: 6400 // n])))
    assert errs[0] < 0.02
    assert errs[0] / errs[1] > 3.4 and errs[1] / errs[2] > 3.7
