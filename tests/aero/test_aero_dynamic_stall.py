"""Dynamic stall (Leishman-Beddoes 1989 separated flow and vortex, ``dynamic_stall=True``) against the 15 measured
NASA TM-84245 NACA 0012 loops, beside the paper's four-state model; and its steady state.

Error measure of docs/validation.md (scripts/validation_dynamic_stall.py prints the same numbers): model minus
data at the measured points, the model at the same phase of its last of 5 cycles, RMS over the loop.  Bounds are
the measured values plus about 0.005-0.01 (digitising scatter is 0.01-0.02 in C_L): they hold the model where
it is, and the issue's targets where it reaches them (deep stall C_L 0.30, C_D 0.18, C_M 0.08; the quasi-static
0.15 is missed by 0.05: docs/validation.md section 3 says why, with a table of the static-data constant sets
tried, none of which meets it with the others).
"""

import functools
import math

import numpy as np
import pytest

from aero_testutil import TM84245, tm84245_index as _index
from tiltwing.aero import harmonic_pitch, run_section

DATA = TM84245
CHORD = 0.61
PPC = 720
DEEP = (8102, 8214, 8220, 9217, 14208, 14220)
QUASI_STATIC = (9110, 9221, 10113)
ATTACHED = (7019, 7021, 10303)
D = math.pi / 180


@functools.lru_cache(maxsize=None)
def _loop(frame, dynamic_stall):
    """(RMS {cl, cd, cm}, last cycle: alpha deg, C_L, C_M) of one frame."""
    M, k, mean, amp = _index()[frame]
    m = harmonic_pitch(mean * D, amp * D, k, M, CHORD, cycles=5, points_per_cycle=PPC)
    h = run_section(m.t, m.alpha, m.V, CHORD, pitch_rate=m.pitch_rate, dynamic_stall=dynamic_stall)
    sl = slice(-PPC - 1, None)
    phase = m.omega * (m.t[sl] - m.t[sl][0])
    rms = {}
    for q, y in (("cl", h.C_L), ("cd", h.C_D), ("cm", h.C_M)):
        d = np.loadtxt(DATA / f"frame_{frame}_{q}_vs_alpha.csv", delimiter=",", comments="#", skiprows=4)
        a, v = d[:, 0], d[:, 1]
        s = np.clip((a - mean) / amp, -1, 1)
        ph = np.where(np.gradient(a) >= 0, np.arcsin(s), math.pi - np.arcsin(s)) % (2 * math.pi)
        rms[q] = float(np.sqrt(np.mean((np.interp(ph, phase, y[sl]) - v) ** 2)))
    return rms, np.degrees(h.alpha[sl]), h.C_L[sl], h.C_M[sl]


def _mean(frames, q, dynamic_stall=True):
    return float(np.mean([_loop(f, dynamic_stall)[0][q] for f in frames]))


def test_deep_stall_frames_lift_drag_moment():
    # means over the six deep-stall frames; four-state model: 0.532, 0.301, 0.093 (measured)
    assert _mean(DEEP, "cl", False) == pytest.approx(0.532, abs=0.005)
    assert _mean(DEEP, "cl") <= 0.30   # measured 0.289 (asked 0.30; the best open peer without vortex 0.34-0.36)
    assert _mean(DEEP, "cd") <= 0.14   # measured 0.126 (asked 0.18)
    assert _mean(DEEP, "cm") <= 0.08   # measured 0.078 (asked 0.08)


def test_vortex_lift_peak_and_moment_stall():
    # at M = 0.29-0.30 the measured loops peak at C_L 1.96-2.07 near 20 deg and the moment falls to -0.32 ..
    # -0.41 just after, when the vortex passes aft; the four-state model peaks at 1.64, C_M >= -0.15
    for f in (9217, 14208, 14220, 10022):
        _, a, cl, cm = _loop(f, True)
        i, j = int(np.argmax(cl)), int(np.argmin(cm))
        assert 1.8 <= cl[i] <= 2.1 and 18.5 <= a[i] <= 24.0, f   # measured 1.87-1.90 at 18.9-19.6 deg
        assert -0.40 <= cm[j] <= -0.28, f                        # measured -0.30 .. -0.35
        assert j > i, f  # the moment stall follows the lift peak (same stroke, the vortex moving aft)
        _, _, cl4, cm4 = _loop(f, False)
        assert cl4.max() < 1.7 and cm4.min() > -0.15, f


def test_quasi_static_and_attached_frames():
    assert _mean(QUASI_STATIC, "cl") <= 0.21  # measured 0.200 (four-state 0.296; asked 0.15)
    for f in ATTACHED:  # no worse than the four-state model (C_M within digitising scatter)
        ds, four = _loop(f, True)[0], _loop(f, False)[0]
        assert ds["cl"] <= four["cl"] and ds["cd"] <= four["cd"] and ds["cm"] <= four["cm"] + 0.002, f


@pytest.mark.parametrize("alpha_deg", [4.0, 12.0, 17.0, 24.0])
@pytest.mark.parametrize("mach", [0.1, 0.3, 0.5])
def test_held_angle_reaches_the_static_model(alpha_deg, mach):
    # at a held angle the separated-flow states settle to the static Kirchhoff model (C_N' -> C_N^P, f'' -> f,
    # vortex lift -> 0): the four-state model's normal force and moment; the chord force too below C_N1, and
    # less above it (the leading-edge suction lost once the leading edge separates, D_f).  Stalled, the rates
    # switch branch every T_vl (secondary vortices) and the driver's exponential update, first order at a
    # switch, settles 5e-7 off (measured; round-off below C_N1)
    V = mach * 340.3
    t = np.linspace(0.0, 3000 * CHORD / (2 * V), 30001)  # 3000 semichords, 0.1 per step
    ds = run_section(t, alpha_deg * D, V, CHORD, pitch_rate=0.0, dynamic_stall=True)
    four = run_section(t, alpha_deg * D, V, CHORD, pitch_rate=0.0)
    for q in ("C_N", "C_M"):
        assert getattr(ds, q)[-1] == pytest.approx(getattr(four, q)[-1], rel=5e-6, abs=1e-12), q
    stalled = ds.states[-1, 4] > {0.1: 1.45, 0.3: 1.45, 0.5: 1.05}[mach]  # C_N' > C_N1
    assert stalled == (alpha_deg >= 17.0 or (mach == 0.5 and alpha_deg >= 12.0))
    if stalled:
        assert 0.0 < ds.C_C[-1] + 0.0064 * math.cos(alpha_deg * D) < 0.5 * four.C_C[-1]
    else:
        assert ds.C_C[-1] == pytest.approx(four.C_C[-1], rel=1e-9)
