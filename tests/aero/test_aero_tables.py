"""Airfoil tables: packaged NACA 0012, look-up kernel, moment model, CSV and C81 readers/writer, error messages."""

import math

import numpy as np
import pytest

from tiltwing.aero import AirfoilTable, TableError, flat_plate_cm, load_c81, load_csv, naca0012, table_lookup, write_c81

D = math.pi / 180


def test_packaged_naca0012_values(table):
    # exact table points (Sheldahl & Klimas, Re = 5e6): cl = 0.11 alpha_deg up to 10 deg
    assert table.alpha.size == 117 and table.mach.tolist() == [0.0]
    assert table.alpha[0] == pytest.approx(-math.pi) and table.alpha[-1] == pytest.approx(math.pi)
    cl, cd, cm = table.lookup(5 * D)
    assert (cl, cd, cm) == (pytest.approx(0.55, abs=1e-12), pytest.approx(0.0076, abs=1e-12), 0.0)
    cl, cd, _ = table.lookup(90 * D)
    assert cl == pytest.approx(0.07) and cd == pytest.approx(1.8)
    # linear between grid points: 27 .. 30 deg is a 3-deg step
    cl, cd, _ = table.lookup(28.5 * D)
    assert cl == pytest.approx(0.5 * (1.068 + 0.915), abs=1e-12)
    assert cd == pytest.approx(0.5 * (0.473 + 0.57), abs=1e-12)
    t2 = naca0012("2e6")
    assert t2.name.endswith("2e6") and t2.alpha.size > 100
    with pytest.raises(ValueError):
        naca0012("1e6")


def test_lookup_is_periodic_and_wraps(table):
    for a in np.linspace(-math.pi, math.pi, 37):
        ref = table.lookup(a)
        for k in (-2, -1, 1, 3):
            assert table.lookup(a + 2 * math.pi * k) == pytest.approx(ref, abs=1e-9)
    assert table.lookup(math.pi) == pytest.approx(table.lookup(-math.pi), abs=1e-15)
    # continuity across +-pi: values just either side differ by slope * 2e-9
    lo, hi = table.lookup(math.pi - 1e-9), table.lookup(-math.pi + 1e-9)
    assert np.allclose(lo[:2], hi[:2], atol=1e-6)


def test_lookup_periodic_gap_for_table_not_closing_at_pi():
    # grid from -180 to 175 deg (no +180 column): 175 .. 185 deg interpolates toward the first column
    alpha = np.radians(np.r_[-180.0:180.0:5.0])
    alpha[0] = -math.pi
    cl = np.sin(alpha)
    a, m = alpha, np.array([0.0])  # not an AirfoilTable (it must span 360 deg); the kernel supports such grids
    c = np.ascontiguousarray(cl[None, :])
    v = table_lookup(math.radians(177.5), 0.0, a, m, c, c, c)[0]
    assert v == pytest.approx(0.5 * (math.sin(math.radians(175)) + math.sin(-math.pi)), abs=1e-12)


def test_mach_interpolation_and_clamp():
    alpha = np.radians(np.linspace(-180, 180, 73))
    mach = np.array([0.2, 0.6])
    cl = np.vstack([np.sin(alpha), 2 * np.sin(alpha)])
    t = AirfoilTable("m", alpha, mach, cl, np.abs(cl), 0 * cl)
    a = math.radians(30.0)
    base = math.sin(a)
    assert t.lookup(a, 0.4)[0] == pytest.approx(1.5 * base, rel=1e-12)
    assert t.lookup(a, 0.0)[0] == pytest.approx(base, rel=1e-12)      # clamped below
    assert t.lookup(a, 0.9)[0] == pytest.approx(2 * base, rel=1e-12)  # clamped above


def test_table_validation():
    a = np.radians(np.linspace(-180, 180, 5))
    z = np.zeros(5)
    with pytest.raises(ValueError, match="span"):
        AirfoilTable("x", np.radians(np.linspace(-170, 180, 5)), [0.0], z, z, z)
    with pytest.raises(ValueError, match="ascending"):
        AirfoilTable("x", a[::-1], [0.0], z, z, z)
    with pytest.raises(ValueError, match="shape"):
        AirfoilTable("x", a, [0.0, 0.5], z, z, z)


def test_flat_plate_cm_model(table):
    a = table.alpha
    cm = table.cm[0]
    cl, cd = table.cl[0], table.cd[0]
    cn = cl * np.cos(a) + cd * np.sin(a)
    # zero in the attached range (thin-airfoil theory for a symmetric section about c/4)
    assert np.all(cm[np.abs(a) <= 10 * D + 1e-12] == 0.0)
    # broadside: normal force at mid chord -> cm = -C_N / 4
    i90 = np.argmin(np.abs(a - math.pi / 2))
    assert cm[i90] == pytest.approx(-cn[i90] / 4, rel=1e-12) and cm[i90] == pytest.approx(-0.45)
    # reverse flow near 180 deg: normal force at the 3/4 chord, x_cp - 1/4 = 1/2 - |sin a|/4
    i170 = np.argmin(np.abs(a - 170 * D))
    assert cm[i170] == pytest.approx(-cn[i170] * (0.5 - 0.25 * math.sin(10 * D)), rel=1e-12)
    # odd in alpha (cl odd, cd even), continuous: no jump larger than the table's own cl steps produce
    assert np.allclose(cm, -cm[::-1], atol=1e-12)
    assert np.max(np.abs(np.diff(cm))) < 0.35  # the steepest step is 175 -> 180 deg where C_N drops 0.69 -> 0
    # nose-down (negative) for 20 < alpha < 180 deg
    sel = (a > 20 * D) & (a < 179 * D)
    assert np.all(cm[sel] < 0)
    # direct call agrees
    assert np.allclose(flat_plate_cm(a, cl, cd), cm)


def _write_csv(path, t, with_cm=True):
    lines = ["# test table", "alpha_deg,cl,cd" + (",cm" if with_cm else "")]
    for j in range(t.alpha.size):
        row = [repr(float(math.degrees(t.alpha[j]))), repr(float(t.cl[0, j])), repr(float(t.cd[0, j]))]
        if with_cm:
            row.append(repr(float(t.cm[0, j])))
        lines.append(",".join(row))
    path.write_text("\n".join(lines) + "\n")


def test_csv_round_trip(tmp_path, table):
    p = tmp_path / "foil.csv"
    _write_csv(p, table)
    t = load_csv(p, mach=0.3)
    assert t.mach.tolist() == [0.3] and t.source == "test table"
    for name in ("alpha", "cl", "cd", "cm"):
        assert np.allclose(getattr(t, name), getattr(table, name), rtol=0, atol=1e-14), name
    _write_csv(p, table, with_cm=False)
    assert np.all(load_csv(p).cm == 0.0)


def test_c81_round_trip_packaged(tmp_path, table):
    p = tmp_path / "naca0012.c81"
    write_c81(table, p)
    t = load_c81(p)
    # the 7-character fields keep 4 decimals (2 for |alpha| >= 100 deg): the Sheldahl-Klimas numbers have at
    # most 4 decimals and integer-degree angles, so they come back exactly; the model cm to half a unit of 1e-4.
    assert np.allclose(t.alpha, table.alpha, atol=1e-12)
    assert np.allclose(t.cl, table.cl, atol=1e-12) and np.allclose(t.cd, table.cd, atol=1e-12)
    assert np.allclose(t.cm, table.cm, atol=5.0001e-5)
    assert t.name == table.name


def test_c81_round_trip_many_mach_continuation_lines(tmp_path):
    alpha = np.radians(np.r_[-180, -90, -20:21:2, 90, 180])
    mach = np.linspace(0.0, 0.9, 11)  # 11 > 9: Mach and value lines continue
    A, Mg = np.meshgrid(alpha, mach)
    cl = np.round(np.sin(2 * A) * (1 + Mg), 4)
    cd = np.round(0.01 + np.abs(np.sin(A)) * (1 + 0.1 * Mg), 4)
    cm = np.round(-0.1 * np.sin(A) * Mg, 4)
    t0 = AirfoilTable("synthetic", alpha, mach, cl, cd, cm)
    p = tmp_path / "s.c81"
    write_c81(t0, p)
    head = p.read_text().splitlines()[0]
    assert len(head) == 42 and head[30:] == "1125" * 3  # classic A30,6I2 header: 11 Mach, 25 alpha
    t = load_c81(p)
    assert np.allclose(t.mach, mach) and np.allclose(t.alpha, alpha, atol=1e-12)
    assert np.allclose(t.cl, cl, atol=1e-12) and np.allclose(t.cd, cd, atol=1e-12) and np.allclose(t.cm, cm, atol=1e-12)


C81_FIXED = """\
FIXED SAMPLE                   2 3 2 3 1 3
           0.0    0.5
 -180.0 0.0000 0.0000
    0.0 0.1000 0.2000
  180.0-0.1234-0.5678
           0.0    0.5
 -180.0 0.0200 0.0300
    0.0 0.0100 0.0150
  180.0 0.0200 0.0300
           0.2
 -180.0 0.0000
    0.0-0.0100
  180.0 0.0000
"""


def test_c81_fixed_width_runs_together_and_grids_differ(tmp_path):
    p = tmp_path / "fixed.c81"
    p.write_text(C81_FIXED)
    t = load_c81(p)
    assert t.name == "FIXED SAMPLE"
    assert t.mach.tolist() == [0.0, 0.2, 0.5]  # union of the CL/CD (0, 0.5) and CM (0.2) Mach grids
    i0 = np.argmin(np.abs(t.alpha))
    assert t.cl[:, -1].tolist() == pytest.approx([-0.1234, -0.1234 + 0.4 * (-0.5678 + 0.1234), -0.5678])
    assert t.cl[0, i0] == pytest.approx(0.1) and t.cd[2, i0] == pytest.approx(0.015)
    assert np.allclose(t.cm[:, i0], -0.01)  # one CM Mach column, held in Mach


def test_c81_whitespace_separated(tmp_path):
    text = ("WS TABLE 1 3 1 3 1 3\n 0.3\n -180 0\n 0 0.5\n 180 0\n 0.3\n-180 0.02\n0 0.01\n180 0.02\n"
            "0.3\n-180 0\n0 -0.01\n180 0\n")
    p = tmp_path / "ws.c81"
    p.write_text(text)
    t = load_c81(p)
    assert t.name == "WS TABLE" and t.mach.tolist() == [0.3]
    assert t.lookup(0.0, 0.3) == pytest.approx((0.5, 0.01, -0.01))


@pytest.mark.parametrize(
    "text, where",
    [
        ("alpha_deg,cl,cd\n-180,0,0.02\n0,0.x,0.01\n180,0,0.02\n", "line 3: column 2 ('cl')"),
        ("# c\nalpha_deg,cl,cd\n-180,0,0.02\n0,0.1\n180,0,0.02\n", "line 4: column 3"),
        ("alpha_deg,cl\n-180,0\n180,0\n", "line 1: header: missing column 'cd'"),
        ("alpha_deg,cl,cd\n-180,0,0.02\n10,0,0.01\n5,0,0.01\n180,0,0.02\n", "line 4: column 1 ('alpha_deg')"),
        ("alpha_deg,cl,cd\n-180,0,0.02\n0,0,0.01\n170,0,0.02\n", "line 4: column 1 ('alpha_deg'): table must end"),
        ("alpha_deg,cl,cd,cx\n-180,0,0.02,0\n180,0,0.02,0\n", "line 1: column 4: unknown column name 'cx'"),
        ("alpha_deg,cl,cd\n-180,0,nan\n180,0,0.02\n", "line 2: column 3 ('cd'): not finite"),
    ],
)
def test_csv_errors_name_file_line_column(tmp_path, text, where):
    p = tmp_path / "bad.csv"
    p.write_text(text)
    with pytest.raises(TableError) as e:
        load_csv(p)
    msg = str(e.value)
    assert str(p) in msg and where in msg, msg
    assert isinstance(e.value, ValueError)


@pytest.mark.parametrize(
    "mutate, where",
    [
        (lambda L: L.__setitem__(3, "    0.0 0.1x00 0.2000"), "line 4: column 2 (characters 8-14"),
        (lambda L: L.__setitem__(0, "FIXED SAMPLE                   2 3 2 3 1xx"), "line 1: columns 31-42"),
        (lambda L: L.__setitem__(11, "    0.0-0.0100 extra"), "line 12: column 3 (characters 15-"),
        (lambda L: L.__setitem__(2, "    5.0 0.0000 0.0000"), "line 4: column 1 (characters 1-7, CL"),
        (lambda L: L.__setitem__(1, "xx       0.0    0.5"), "line 2: column 1 (characters 1-7, CL Mach line)"),
        (lambda L: L.__delitem__(slice(11, 13)), "line 12: column 1: unexpected end of file"),
    ],
)
def test_c81_errors_name_file_line_column(tmp_path, mutate, where):
    lines = C81_FIXED.splitlines()
    mutate(lines)
    p = tmp_path / "bad.c81"
    p.write_text("\n".join(lines) + "\n")
    with pytest.raises(TableError) as e:
        load_c81(p)
    msg = str(e.value)
    assert str(p) in msg and where in msg, msg


def test_missing_file_is_table_error(tmp_path):
    with pytest.raises(TableError, match="cannot read"):
        load_csv(tmp_path / "nope.csv")
