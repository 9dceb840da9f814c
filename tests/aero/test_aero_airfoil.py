"""The airfoil drives the section model: one registry, Beddoes-Leishman constants fitted to the table, refusals."""

import math
import pickle

import numpy as np
import pytest

from tiltwing.aero import (
    PACKAGED_AIRFOILS, Airfoil, AirfoilTable, AirfoilTableError, TableError, airfoil_model, bl_fit_report,
    check_airfoil, fit_bl_constants, lift_slope, load_airfoil, make_bl_table, naca0012, run_section, write_c81,
)
from tiltwing.aero import bl_constants as blc
from aero_testutil import TM84245, tm84245_index
from tiltwing.aero.airfoil import (
    fit_moment, fit_separation, is_packaged_naca0012, packaged_airfoil_path, separation_points,
)

D = math.pi / 180
A_SOUND = 340.3


def _report(table):
    (r,) = bl_fit_report(table)
    return r


@pytest.fixture(scope="module")
def fit0012(table):
    return _report(table)


def _shifted(table, shift):
    """The table moved by ``shift`` (rad) in alpha: c_new(alpha) = c(alpha - shift), on the same grid."""
    v = np.array([table.lookup(a - shift) for a in table.alpha])
    return AirfoilTable("shifted", table.alpha, table.mach, v[:, 0], v[:, 1], v[:, 2])


def _write_with(tmp_path, name, alpha_deg, column, value):
    """The packaged Re = 5e6 CSV with one value replaced; returns (path, line number of that row)."""
    lines = packaged_airfoil_path("naca0012").read_text().splitlines()
    header = next(i for i, ln in enumerate(lines) if ln.startswith("alpha_deg"))
    for i in range(header + 1, len(lines)):
        f = lines[i].split(",")
        if float(f[0]) == alpha_deg:
            f[column] = value
            lines[i] = ",".join(f)
            p = tmp_path / name
            p.write_text("\n".join(lines) + "\n")
            return p, i + 1
    raise AssertionError(alpha_deg)


# ---- one registry, packaged tables keep the tabulated set ---------------------------------------------------


def test_one_registry_of_packaged_airfoils():
    from tiltwing import config

    assert config.PACKAGED_AIRFOILS is PACKAGED_AIRFOILS
    assert set(PACKAGED_AIRFOILS) == {"naca0012", "naca0012_re5e6", "naca0012_re2e6"}
    for name in PACKAGED_AIRFOILS:
        assert config.airfoil_table_path(name) == packaged_airfoil_path(name) and packaged_airfoil_path(name).is_file()
    a, b = load_airfoil("naca0012"), naca0012()
    assert all(np.array_equal(x, y) for x, y in zip(a.arrays, b.arrays))
    assert np.array_equal(load_airfoil("naca0012_re2e6").cl, naca0012("2e6").cl)


def test_packaged_tables_keep_the_tabulated_constants(table):
    for name in PACKAGED_AIRFOILS:
        af = airfoil_model(load_airfoil(name))
        assert isinstance(af, Airfoil) and np.array_equal(af.bl, make_bl_table()), name
    assert np.array_equal(airfoil_model("naca0012").bl, make_bl_table())
    # a copy of the packaged file is recognised by its values; any other table is fitted
    assert is_packaged_naca0012(load_airfoil(packaged_airfoil_path("naca0012_re2e6")))
    other = _shifted(table, -2 * D)
    assert not is_packaged_naca0012(other)
    assert np.array_equal(airfoil_model(other).bl, fit_bl_constants(other))
    assert np.array_equal(airfoil_model(other, "naca0012").bl, make_bl_table())
    explicit = make_bl_table(indicial="jones")
    assert np.array_equal(airfoil_model(table, explicit).bl, explicit)
    with pytest.raises(ValueError, match="constants must be"):
        airfoil_model(table, "leishman")
    with pytest.raises(ValueError, match="array"):
        airfoil_model(table, np.zeros((5, blc.N_COLS - 1)))


def test_lift_slope(table, fit0012):
    assert lift_slope(table) == fit0012["c_na0"]
    assert lift_slope(airfoil_model(table)) == blc.C_NA0_NACA0012
    half = AirfoilTable("half", table.alpha, table.mach, 0.5 * table.cl, table.cd, table.cm)
    assert lift_slope(airfoil_model(half)) == pytest.approx(0.5 * blc.C_NA0_NACA0012, rel=1e-12)


# ---- the fit -------------------------------------------------------------------------------------------------


def test_fit_on_the_packaged_table_against_the_tabulated_set(fit0012):
    r = fit0012
    bl = make_bl_table()
    # the Sheldahl-Klimas table is exactly cl = 0.110 alpha_deg within +-10 deg: slope and alpha0 to round-off
    assert r["c_na0"] == pytest.approx(bl[0, blc.COL_CNA0], rel=1e-12)
    assert r["alpha0"] == pytest.approx(0.0, abs=1e-15) and r["linear_rms"] < 1e-15 and r["n_linear"] == 13
    # separation point: alpha1 = 14.562 deg against the tabulated 15.25 deg at M = 0.3 (the Leishman-Crouse set
    # comes from tests at M = 0.3, Re ~ 4e6; this table stalls at cl_max = 1.34 at 14 deg), within 1.5 deg.
    # The values are pinned to 4x the grid's resolution (0.00025 deg, 0.01 %) and the 3rd decimal they are quoted to.
    assert abs(math.degrees(r["alpha1"]) - 15.25) < 1.5
    assert math.degrees(r["alpha1"]) == pytest.approx(14.562, abs=0.001)
    assert math.degrees(r["S1"]) == pytest.approx(2.685, abs=0.001)
    assert math.degrees(r["S2"]) == pytest.approx(1.923, abs=0.001)
    # moment constants (from the flat-plate cm model of the packaged table), well-conditioned
    assert r["K_fitted"] and r["K_condition"] == pytest.approx(4.9, abs=0.05)
    assert r["K"] == pytest.approx((0.0023, -0.0979, 0.0062), abs=1e-4)
    assert (r["cd0"], r["cm0"]) == (pytest.approx(0.0064, abs=1e-15), 0.0)
    # the exponential form misses the table's normal force by 0.0249 RMS over 1 .. 25 deg
    assert r["cn_rms"] == pytest.approx(0.0249, abs=2e-4)
    # what is not fitted: eta and the indicial constants are the defaults at the row's Mach number (M = 0)
    row = fit_bl_constants(naca0012())[0]
    for col in (blc.COL_ETA, blc.COL_A1, blc.COL_B1, blc.COL_A2, blc.COL_B2):
        assert row[col] == bl[0, col]
    assert row[blc.COL_MACH] == 0.0


def test_fitted_model_reproduces_the_static_normal_force(table):
    # held angles 1 .. 25 deg at M = 0.05: the steady section (fitted constants) against the table's C_N.
    # Measured: RMS 0.0238, max 0.057 (the fit's own C_N misfit, 0.0249 RMS, plus 1/beta = +0.1 %).
    V = 0.05 * A_SOUND
    t = np.linspace(0.0, 250 * 0.5 / V, 2001)
    err = []
    for ad in range(1, 26):
        a = ad * D
        h = run_section(t, a, V, 0.5, pitch_rate=0.0, constants="fit")
        cl, cd, _ = table.lookup(a)
        err.append(h.C_N[-1] - (cl * math.cos(a) + cd * math.sin(a)))
    err = np.array(err)
    assert np.sqrt(np.mean(err**2)) < 0.03 and np.max(np.abs(err)) < 0.07


def test_half_lift_table_halves_the_fitted_lift_slope(table, fit0012):
    # cl x 0.5 everywhere, cd kept: the least-squares slope is linear in cl, so it halves to round-off
    # (measured: 0 relative; the requirement was 1 %)
    half = AirfoilTable("half", table.alpha, table.mach, 0.5 * table.cl, table.cd, table.cm)
    r = _report(half)
    assert r["c_na0"] == pytest.approx(0.5 * fit0012["c_na0"], rel=1e-12)
    assert r["alpha0"] == pytest.approx(0.0, abs=1e-15)
    # the drag is relatively twice as large in C_N / (C_Na alpha): the stall fit moves by a quarter degree
    assert math.degrees(r["alpha1"]) == pytest.approx(14.32, abs=0.01)


def test_cambered_table_zero_lift_angle_and_zero_lift(table, fit0012):
    # the NACA 0012 table shifted by -2 deg: alpha0 = -2 deg (measured error 4e-16 deg; asked: 0.05 deg)
    cam = _shifted(table, -2 * D)
    r = _report(cam)
    assert math.degrees(r["alpha0"]) == pytest.approx(-2.0, abs=1e-12)
    assert r["c_na0"] == pytest.approx(fit0012["c_na0"], rel=1e-12)
    # alpha1 is measured from alpha0: it stays within 0.05 deg of the symmetric table's (the shifted table's
    # cl cos alpha is taken at other angles; measured 14.610 against 14.562)
    assert r["alpha1"] == pytest.approx(fit0012["alpha1"], abs=0.06 * D)
    bl = fit_bl_constants(cam)
    assert bl[0, blc.COL_ALPHA0] == r["alpha0"]
    # held at alpha0 the section carries no lift: the force is the profile drag C_D0 along the wind, so (1500
    # semichords: the slow Wagner term of the low-Mach row, b1 = 0.0455, has decayed to e^-68)
    # C_N = C_D0 sin(alpha0), C_C = -C_D0 cos(alpha0) (measured to 3e-16)
    a0, cd0 = r["alpha0"], r["cd0"]
    V = 0.1 * A_SOUND
    h = run_section(np.linspace(0.0, 750 * 0.5 / V, 2001), a0, V, 0.5, pitch_rate=0.0, table=cam)
    assert h.alpha_E[-1] == pytest.approx(a0, abs=1e-15)
    assert abs(h.C_L[-1]) < 1e-14
    assert h.C_N[-1] == pytest.approx(cd0 * math.sin(a0), abs=1e-14)
    assert h.C_C[-1] == pytest.approx(-cd0 * math.cos(a0), abs=1e-14)
    assert h.C_D[-1] == pytest.approx(cd0, abs=1e-14)
    # and the lift changes sign there: positive 1 deg above, negative 1 deg below
    for d, sign in ((1 * D, 1.0), (-1 * D, -1.0)):
        h = run_section(np.linspace(0.0, 250 * 0.5 / V, 2001), a0 + d, V, 0.5, pitch_rate=0.0, table=cam)
        assert sign * h.C_L[-1] > 0.1


def test_symmetric_alpha0_column_leaves_the_section_unchanged(table):
    # the NACA 0012 tabulated set has alpha0 = 0; a set with alpha0 = -2 deg shifts the steady lift curve
    bl = make_bl_table()
    shifted = bl.copy()
    shifted[:, blc.COL_ALPHA0] = -2 * D
    V = 0.3 * A_SOUND
    t = np.linspace(0.0, 250 * 0.5 / V, 2001)
    h0 = run_section(t, 5 * D, V, 0.5, pitch_rate=0.0, constants=bl)
    h1 = run_section(t, 3 * D, V, 0.5, pitch_rate=0.0, constants=shifted)
    # the circulatory normal force depends on alpha - alpha0 only (both are 5 deg from zero lift)
    cd0 = bl[0, blc.COL_CD0]
    assert h1.C_N[-1] - cd0 * math.sin(3 * D) == pytest.approx(h0.C_N[-1] - cd0 * math.sin(5 * D), rel=1e-12)


# ---- refusals ------------------------------------------------------------------------------------------------


def test_negative_drag_is_refused_naming_file_line_and_row(tmp_path):
    p, line = _write_with(tmp_path, "neg.csv", 5.0, 2, "-0.01")
    with pytest.raises(AirfoilTableError) as info:
        load_airfoil(p)
    e = info.value
    assert isinstance(e, TableError) and isinstance(e, ValueError)
    assert (e.path, e.line) == (str(p), line)
    assert "negative drag cd = -0.01" in e.reason and "alpha = 5 deg" in e.reason and "M = 0" in e.reason
    assert str(e).startswith(f"{p}: line {line}: Mach row 1 (M = 0), alpha = 5 deg: negative drag")
    assert str(pickle.loads(pickle.dumps(e))) == str(e)
    # not checked on request (the readers still parse it)
    assert load_airfoil(p, check=False).cd[0].min() == -0.01


def test_malformed_files_are_refused_by_the_readers_with_the_line(tmp_path):
    # angles out of order: the CSV reader's TableError (the base of AirfoilTableError) names the line
    p, line = _write_with(tmp_path, "order.csv", 5.0, 0, "3.5")
    with pytest.raises(TableError, match=rf"order.csv: line {line}: column 1 \('alpha_deg'\): alpha 3.5 deg is not "
                       "greater than the previous 4 deg"):
        load_airfoil(p)


def test_negative_drag_in_a_c81_file_names_the_line_of_the_cd_block(tmp_path, table):
    cd = table.cd.copy()
    j = int(np.argmin(np.abs(table.alpha - 40 * D)))
    cd[0, j] = -0.02
    bad = AirfoilTable("bad", table.alpha, table.mach, table.cl, cd, table.cm)
    p = tmp_path / "bad.c81"
    write_c81(bad, p)
    with pytest.raises(AirfoilTableError) as info:
        load_airfoil(p)
    text = p.read_text().splitlines()
    assert "-0.0200" in text[info.value.line - 1] and text[info.value.line - 1].startswith("40.0")
    assert "alpha = 40 deg" in info.value.reason


def test_table_without_file_lines_names_the_row():
    alpha = np.radians(np.linspace(-180, 180, 361))
    cl = np.where(np.abs(alpha) < 0.2, -6.0 * alpha, 0.0)  # lift slope negative
    t = AirfoilTable("inverted", alpha, [0.0], cl, 0 * alpha + 0.01, 0 * alpha)
    with pytest.raises(AirfoilTableError, match="no positive lift slope") as info:
        check_airfoil(t)
    assert info.value.line is None and info.value.path == "airfoil table 'inverted'"
    assert "Mach row 1 (M = 0)" in str(info.value)


@pytest.mark.parametrize("case, reason", [
    ("flat", "no positive lift slope near the zero-lift angle: cl does not cross zero upward"),
    ("coarse", "too few points in the linear range: 1 table angles within +-6 deg"),
    ("kinked", "the lift is not linear near the zero-lift angle"),
    ("no stall", "no stall within alpha0 + 25 deg"),
    ("lift jump", "the Kirchhoff separation fit misses the table's normal force"),
])
def test_unfittable_tables_are_refused_with_the_reason(case, reason, table):
    if case == "coarse":  # 10-deg grid
        alpha = np.radians(np.linspace(-180, 180, 37))
        t = AirfoilTable(case, alpha, [0.0], *(np.array([table.lookup(a)[k] for a in alpha]) for k in range(3)))
    else:
        cl = table.cl[0].copy()
        a = table.alpha
        if case == "flat":
            cl[np.abs(a) <= 30 * D] = 0.0
        elif case == "kinked":  # slope 0.11 /deg below 2 deg, 0.2 /deg above
            cl = np.where(np.abs(a) <= 25 * D, np.sign(a) * np.maximum(0.11 * np.abs(a) / D,
                                                                    0.22 + 0.2 * (np.abs(a) / D - 2)), cl)
        elif case == "no stall":  # linear lift up to 27 deg
            cl = np.where(np.abs(a) <= 27.5 * D, 0.11 * a / D, cl)
        elif case == "lift jump":  # stalls at 14-17 deg, then the lift recovers to cl = 2 at 25 deg: a rise the
            # monotonic Kirchhoff f cannot follow (misfit 0.144 RMS; 0.102 for a recovery to 1.5)
            cl = np.where((a >= 17 * D) & (a <= 27.5 * D), 1.0365 + (2.0 - 1.0365) * (a / D - 17) / 8, cl)
        t = AirfoilTable(case, a, table.mach, cl, table.cd, table.cm)
    with pytest.raises(AirfoilTableError) as info:
        fit_bl_constants(t)
    assert reason in info.value.reason
    assert info.value.reason.startswith("Mach row 1 (M = 0), alpha = ")


def test_every_mach_row_is_fitted_and_named(table):
    # two Mach rows: M = 0.3 and M = 0.5 (cl scaled by 1/beta); the stored slope is the incompressible one
    b3, b5 = math.sqrt(1 - 0.09), math.sqrt(1 - 0.25)
    cl = np.vstack([table.cl[0] / b3, table.cl[0] / b5])
    cd = np.vstack([table.cd[0], table.cd[0]])
    t = AirfoilTable("two", table.alpha, [0.3, 0.5], cl, cd, np.vstack([table.cm[0]] * 2))
    bl = fit_bl_constants(t)
    assert bl.shape == (2, blc.N_COLS) and tuple(bl[:, blc.COL_MACH]) == (0.3, 0.5)
    assert bl[:, blc.COL_CNA0] == pytest.approx([blc.C_NA0_NACA0012] * 2, rel=1e-12)
    assert bl[:, blc.COL_ETA] == pytest.approx([0.965, 0.96])
    cd[1, 100] = -1e-3
    with pytest.raises(AirfoilTableError, match=r"Mach row 2 \(M = 0.5\)"):
        fit_bl_constants(AirfoilTable("two", table.alpha, [0.3, 0.5], cl, cd, np.vstack([table.cm[0]] * 2)))


def _upstroke(frame, q):
    d = np.loadtxt(TM84245 / f"frame_{frame}_{q}_vs_alpha.csv", delimiter=",", comments="#", skiprows=4)
    up = np.gradient(d[:, 0]) >= 0.0
    return d[up, 0], d[up, 1]


def test_separation_and_moment_fits_on_a_measured_static_polar():
    # TM-84245 frame 12300 (k = 0.001, M = 0.204) is a static polar at 10-30 deg: fit_separation to its normal
    # force, then fit_moment to its measured C_M with that f (docs/validation.md section 3).  The centre-of-
    # pressure form with the fitted K follows the measured moment to 0.0097 RMS over 10-25 deg (digitising
    # scatter about 0.005), where the tabulated K with the same f miss by 0.026 and C_M = C_M0 by 0.067
    a, cl = _upstroke(12300, "cl")
    ad, cd = _upstroke(12300, "cd")
    am, cm = _upstroke(12300, "cm")
    a, cl = a[a <= 25.0], cl[a <= 25.0]
    x = np.radians(a)
    M = tm84245_index()[12300][0]
    c_na = blc.C_NA0_NACA0012 / math.sqrt(1.0 - M * M)
    f = separation_points(x, cl * np.cos(x) + (np.interp(a, ad, cd) - blc.CD0_NACA0012) * np.sin(x), c_na)
    a1, s1, s2 = fit_separation(x, f)
    assert 16.0 <= math.degrees(a1) <= 17.0   # the frame's lift peaks at 16.1 deg (1.57)
    fm = np.where(x <= a1, 1.0 - 0.3 * np.exp((x - a1) / s1), 0.04 + 0.66 * np.exp((a1 - x) / s2))
    dcm = np.interp(a, am, cm) - blc.CM0_NACA0012
    K, cond = fit_moment(x, fm, c_na, dcm)
    assert cond < 100.0 and K[1] < 0.0   # the centre of pressure moves aft as the flow separates
    cnf = c_na * 0.25 * (1.0 + np.sqrt(fm)) ** 2 * x

    def rms(k):
        return float(np.sqrt(np.mean(((k[0] + k[1] * (1.0 - fm) + k[2] * np.sin(math.pi * fm * fm)) * cnf - dcm) ** 2)))

    tabulated = blc.bl_table[1, [blc.COL_K0, blc.COL_K1, blc.COL_K2]]
    assert rms(K) <= 0.012 and rms(K) < 0.5 * rms(tabulated) and rms(tabulated) < float(np.sqrt(np.mean(dcm ** 2)))
