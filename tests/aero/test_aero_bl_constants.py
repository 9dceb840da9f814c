"""Beddoes-Leishman constants: Mach tables of theory.md 3.4, interpolation and clamping, lift slope."""

import math

import numpy as np
import pytest

from tiltwing.aero import C_NA0_NACA0012, airfoil_model, bl_at_mach, bl_table, lift_slope, make_bl_table
from tiltwing.aero import bl_constants as blc

D = math.pi / 180


def _row(M, t=bl_table):
    out = np.empty(blc.N_COLS)
    bl_at_mach(M, t, out)
    return out


@pytest.mark.parametrize(
    "M, alpha1, S1, S2, K0, K1, K2, eta",
    [
        (0.3, 15.25, 3.0, 2.3, 0.0025, -0.135, 0.04, 0.965),
        (0.4, 12.5, 3.25, 1.6, 0.006, -0.135, 0.05, 0.96),
        (0.5, 10.5, 3.5, 1.2, 0.02, -0.125, 0.04, 0.96),
        (0.6, 8.5, 4.0, 0.7, 0.038, -0.12, 0.04, 0.96),
        (0.7, 5.6, 4.5, 0.5, 0.03, -0.09, 0.15, 0.96),
    ],
)
def test_values_at_table_mach_numbers(M, alpha1, S1, S2, K0, K1, K2, eta):
    r = _row(M)
    assert r[blc.COL_MACH] == M
    assert r[blc.COL_ALPHA1] == pytest.approx(alpha1 * D, rel=1e-14)
    assert r[blc.COL_S1] == pytest.approx(S1 * D, rel=1e-14) and r[blc.COL_S2] == pytest.approx(S2 * D, rel=1e-14)
    assert (r[blc.COL_K0], r[blc.COL_K1], r[blc.COL_K2], r[blc.COL_ETA]) == pytest.approx((K0, K1, K2, eta), rel=1e-14)
    assert r[blc.COL_CD0] == 0.0064 and r[blc.COL_CM0] == -0.0037
    assert tuple(r[blc.COL_A1:blc.COL_B2 + 1]) == (0.3, 0.14, 0.7, 0.53)
    assert r[blc.COL_CNA0] == pytest.approx(6.3025, abs=1e-4)
    assert r[blc.COL_ALPHA0] == 0.0  # symmetric section


def test_interpolation_and_flat_extension():
    mid = _row(0.35)
    assert mid[blc.COL_ALPHA1] == pytest.approx(0.5 * (15.25 + 12.5) * D, rel=1e-12)
    assert mid[blc.COL_S2] == pytest.approx(0.5 * (2.3 + 1.6) * D, rel=1e-12)
    for M, ref in ((0.9, 0.7), (2.0, 0.7)):
        r, r0 = _row(M), _row(ref)
        assert np.array_equal(r[1:], r0[1:]), M  # held flat beyond the table
    # below M = 0.3 only the indicial constants and K_I change (toward the M = 0 row: Jones, pi/6)
    low, r3 = _row(0.1), _row(0.3)
    changing = [blc.COL_A1, blc.COL_B1, blc.COL_A2, blc.COL_B2, blc.COL_KI]
    same = [c for c in range(1, blc.N_COLS) if c not in changing]
    assert np.allclose(low[same], r3[same], rtol=1e-14, atol=0.0)
    assert low[blc.COL_B1] == pytest.approx(0.0455 + (0.14 - 0.0455) / 3, rel=1e-12)
    assert low[blc.COL_KI] == pytest.approx(math.pi / 6 + (1 - math.pi / 6) / 3, rel=1e-12)


def test_lift_slope_matches_packaged_table(table):
    # the Sheldahl-Klimas Re=5e6 table is exactly cl = 0.110 alpha_deg for |alpha| <= 10 deg: the least-squares
    # slope over +-6 deg is C_NA0_NACA0012 to round-off, from the table and from its (tabulated) model alike
    assert lift_slope(table) == pytest.approx(C_NA0_NACA0012, rel=1e-12)
    assert lift_slope(airfoil_model(table)) == C_NA0_NACA0012
    assert C_NA0_NACA0012 == pytest.approx(6.3025, abs=1e-4)


def test_indicial_options():
    j = make_bl_table(indicial="jones")
    assert tuple(j[0, blc.COL_A1:blc.COL_B2 + 1]) == (0.165, 0.0455, 0.335, 0.3)
    custom = make_bl_table(indicial=(0.2, 0.1, 0.3, 0.4), c_na0=2 * math.pi, cd0=0.01)
    assert custom[0, blc.COL_CNA0] == 2 * math.pi and custom[3, blc.COL_CD0] == 0.01
    with pytest.raises(ValueError):
        make_bl_table(indicial="wagner")
    with pytest.raises(ValueError):
        make_bl_table(indicial=(0.8, 0.1, 0.5, 0.4))  # A1 + A2 > 1
