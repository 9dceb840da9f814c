"""Model (driver) against the measured NASA TM-84245 NACA 0012 loops, attached flow only, loose tolerances.

Tolerances: the measured loops carry wind-tunnel corrections, a Reynolds number of about 4e6 against the
static table's 5e6 (the model's lift slope C_Na0 = 6.30/rad comes from Sheldahl & Klimas, not from this tunnel),
digitising scatter of about 0.01-0.02 in C_L, and some trailing-edge separation near the top of the cycle that
no attached-flow model has.  The bounds are about 1.3-2 times the errors obtained (scripts/validation_aero.py,
docs/validation.md) and small against the loops' C_L range (about 1): C_L RMS 0.076 over the whole 7019 loop,
0.030 for 9221 below 10 deg, 0.047 on the 10303 upstroke below 12 deg.
"""

import math

import numpy as np

from aero_testutil import TM84245, tm84245_index as _index
from tiltwing.aero import harmonic_pitch, run_section

DATA = TM84245
CHORD = 0.61


def _errors(frame, q, alpha_max=None, upstroke_only=False):
    M, k, mean, amp = _index()[frame]
    ppc = 720
    m = harmonic_pitch(math.radians(mean), math.radians(amp), k, M, CHORD, cycles=5, points_per_cycle=ppc)
    h = run_section(m.t, m.alpha, m.V, CHORD, pitch_rate=m.pitch_rate)
    sl = slice(-ppc - 1, None)
    phase = m.omega * (m.t[sl] - m.t[sl][0])
    y = {"cl": h.C_L, "cd": h.C_D, "cm": h.C_M}[q][sl]
    d = np.loadtxt(DATA / f"frame_{frame}_{q}_vs_alpha.csv", delimiter=",", comments="#", skiprows=4)
    a, v = d[:, 0], d[:, 1]
    s = np.clip((a - mean) / amp, -1, 1)
    up = np.gradient(a) >= 0
    ph = np.where(up, np.arcsin(s), math.pi - np.arcsin(s)) % (2 * math.pi)
    e = np.interp(ph, phase, y) - v
    sel = np.ones(a.size, bool)
    if alpha_max is not None:
        sel &= a <= alpha_max
    if upstroke_only:
        sel &= up
    return float(np.sqrt(np.mean(e[sel] ** 2))), int(sel.sum())


def test_data_files_present():
    idx = _index()
    assert {7019, 9221, 10022, 10303} <= set(idx)
    assert idx[7019] == (0.297, 0.051, 9.0, 4.9)


def test_attached_loop_7019_lift_moment_drag():
    rms_cl, n = _errors(7019, "cl")
    assert n > 25 and rms_cl < 0.10
    assert _errors(7019, "cm")[0] < 0.015  # moment about c/4: measured loop spans -0.001..0.026
    assert _errors(7019, "cd")[0] < 0.03   # pressure drag: measured 0.003..0.063


def test_quasi_steady_frame_9221_below_stall():
    # k = 0.01 (quasi-steady), M = 0.3: below 10 deg the model must follow the measured lift curve, slope
    # C_Na0 / beta = 6.6 /rad (the data's is 6.64 /rad by least squares)
    rms_cl, n = _errors(9221, "cl", alpha_max=10.0)
    assert n >= 10 and rms_cl < 0.05
    assert _errors(9221, "cm", alpha_max=10.0)[0] < 0.01


def test_upstroke_of_10303_below_static_stall():
    # 5 +- 10 deg at k = 0.1: the upstroke is attached up to ~13 deg (the downstroke recovers from a light stall
    # at the top, which a static-stall model cannot reproduce)
    rms_cl, n = _errors(10303, "cl", alpha_max=12.0, upstroke_only=True)
    assert n >= 15 and rms_cl < 0.08  # obtained: 0.047
