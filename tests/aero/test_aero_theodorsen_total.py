"""The attached response at low Mach against Theodorsen: total normal force (circulatory + impulsive), pitch about
c/4 at M = 0.05, through the driver (docs/aerodynamics.md 4.2, docs/validation.md 1).

Oracle: Theodorsen (1935) for pitch about the quarter chord (a = -1/2), k = omega c / (2V),

    C_L / alpha = pi (i k - k^2 / 2) + C_La C(k) (1 + i k),   C(k) = H1(k) / (H1(k) + i H0(k))   (Hankel, 2nd kind)

with the section's own lift slope C_La = C_Na0 / beta in place of 2 pi (6.31 /rad here against 6.28: the test is
of the dynamics, not of the slope).  The first term is the apparent mass, the second the circulatory lift.
Before the low-Mach row (bl_constants) the total was 5-6 % high at k = 0.05-0.1 (Beddoes' constants) and the
impulsive part 1.91 times the apparent mass; the tolerances are those the issue asks (5 %, 3 deg), the model
obtains 0.3-1.9 % and 0.0-1.3 deg.
"""

import math

import numpy as np
import pytest
from scipy.special import hankel2

from tiltwing.aero import harmonic_pitch, run_section
from tiltwing.aero.bl_constants import C_NA0_NACA0012

from aero_testutil import first_harmonic

C = 0.5
A_SOUND = 340.3
M = 0.05
AMP = 0.5 * math.pi / 180


def _theodorsen(k, mach=M):
    Ck = hankel2(1, k) / (hankel2(1, k) + 1j * hankel2(0, k))
    apparent = math.pi * (1j * k - 0.5 * k * k)
    return apparent, C_NA0_NACA0012 / math.sqrt(1 - mach * mach) * Ck * (1 + 1j * k)


def _model(k, mach=M):
    """(total C_N / alpha, impulsive C_N / alpha) of the last cycle (complex first harmonics)."""
    ppc = 256
    cycles = max(4, int(math.ceil(400 * k / (2 * math.pi))) + 2)  # > 400 semichords: the slow pole has decayed
    m = harmonic_pitch(0.0, AMP, k, mach, C, cycles=cycles, points_per_cycle=ppc, a_sound=A_SOUND)
    h = run_section(m.t, m.alpha, m.V, C, pitch_rate=m.pitch_rate)
    sl = slice(-ppc - 1, -1)
    cna = C_NA0_NACA0012 / math.sqrt(1 - mach * mach)
    total = first_harmonic(m.t[sl], h.C_N[sl], m.omega) / AMP
    circulatory = first_harmonic(m.t[sl], cna * h.alpha_E[sl], m.omega) / AMP
    return total, total - circulatory


@pytest.mark.parametrize("k", [0.02, 0.05, 0.1, 0.15, 0.2])
def test_total_normal_force_matches_theodorsen_at_low_mach(k):
    total, _ = _model(k)
    apparent, circulatory = _theodorsen(k)
    r = total / (apparent + circulatory)
    assert abs(r) == pytest.approx(1.0, abs=0.05)
    assert math.degrees(np.angle(r)) == pytest.approx(0.0, abs=3.0)


@pytest.mark.parametrize("k", [0.05, 0.2])
def test_impulsive_part_tends_to_the_apparent_mass(k):
    # the factor-2 fix: as M -> 0 the impulsive lift is Theodorsen's apparent mass pi (i k - k^2/2), not 1.91
    # times it.  Its size is 0.75 K_I K_a / (pi/8) times that: 1.04 at M = 0.01 (measured 1.04; K_a = 1.01,
    # K_I = pi/6 + 3 % toward 1), 1.21 at M = 0.05 (measured 1.21), rising to the piston value at M = 0.3
    for mach, ratio in ((0.01, 1.04), (0.05, 1.21)):
        _, impulsive = _model(k, mach)
        apparent, _ = _theodorsen(k, mach)
        assert abs(impulsive) / abs(apparent) == pytest.approx(ratio, abs=0.02)
        assert math.degrees(np.angle(impulsive / apparent)) == pytest.approx(0.0, abs=1.5)  # measured -0.9
