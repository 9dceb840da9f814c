"""Dynamic stall (SectionOptions.dynamic_stall) against the 15 NASA TM-84245 NACA 0012 loops, beside the paper's
four-state model; and the attached total lift at low Mach against Theodorsen.  Prints the tables quoted in
docs/validation.md (sections 1.1 and 3) and writes docs/figures/aero_dynamic_stall_*.png and
docs/figures/aero_theodorsen_total.png.

    .venv/bin/python scripts/validation_dynamic_stall.py            # tables + figures
    .venv/bin/python scripts/validation_dynamic_stall.py --no-figures

Error measure as in scripts/validation_aero.py (docs/validation.md section 2): model minus data at the measured
points, the model at the same phase of its last of 5 cycles (720 samples per cycle); RMS over the loop.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from validation_aero import FIG, QUANTITIES, ROOT, errors, frames, load, simulate, theodorsen  # noqa: E402

from tiltwing.aero import harmonic_pitch, make_bl_table, run_section  # noqa: E402
from tiltwing.aero.airfoil import bl_fit_report, fit_moment, fit_separation, load_airfoil, separation_points  # noqa: E402
from tiltwing.aero.bl_constants import (  # noqa: E402
    C_NA0_NACA0012, COL_ALPHA1, COL_CD0, COL_CM0, COL_CN1, COL_CNA0, COL_K0, COL_K1, COL_K2, COL_KI, COL_MACH, COL_S1, COL_S2,
    COL_TF, COL_TP, MACH_POINTS,
)

GROUPS = {
    "deep dynamic stall": (8102, 8214, 8220, 9217, 14208, 14220),
    "quasi-static stall": (9110, 9221, 10113),
    "attached (light stall at the top)": (7019, 7021, 10303),
    "light dynamic stall": (10022,),
    "post stall, static": (12300, 13217),
}
DS = {"dynamic_stall": True}


def regime(frame):
    return next(g for g, fs in GROUPS.items() if frame in fs)


def peaks(frame, **options):
    """(C_L max, alpha at it, C_M min, alpha at it) of the dynamic-stall model's last cycle (deg)."""
    m, h, sl = simulate(frame, **DS, **options)
    a = np.degrees(h.alpha[sl])
    i, j = int(np.argmax(h.C_L[sl])), int(np.argmin(h.C_M[sl]))
    return float(h.C_L[sl][i]), float(a[i]), float(h.C_M[sl][j]), float(a[j])


def measured_peaks(frame):
    a, cl = load(frame, "cl")
    am, cm = load(frame, "cm")
    return float(cl.max()), float(a[np.argmax(cl)]), float(cm.min()), float(am[np.argmin(cm)])


def frame_table():
    """Markdown: per frame, RMS four-state -> dynamic stall, and the peaks; then the group means."""
    rows = ["| frame | M | k | alpha (deg) | regime | C_L RMS 4-state / DS | C_D RMS | C_M RMS | "
            "C_L max, at alpha (DS / measured) | C_M min, at alpha (DS / measured) |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    res = {}
    for fr, (M, k, mean, amp) in frames().items():
        e4, ed = errors(fr), errors(fr, **DS)
        res[fr] = (e4, ed)
        p, q = peaks(fr), measured_peaks(fr)
        rms = " | ".join(f"{e4[x][0]:.3f} / {ed[x][0]:.3f}" for x in QUANTITIES)
        rows.append(f"| {fr} | {M:.3f} | {k:.3f} | {mean:g} +- {amp:g} | {regime(fr)} | {rms} | "
                    f"{p[0]:.2f} at {p[1]:.1f} / {q[0]:.2f} at {q[1]:.1f} | "
                    f"{p[2]:.3f} at {p[3]:.1f} / {q[2]:.3f} at {q[3]:.1f} |")
    rows += ["", "| group (mean RMS) | C_L 4-state / DS | C_D | C_M |", "|---|---|---|---|"]
    for g, fs in GROUPS.items():
        cells = " | ".join(f"{np.mean([res[f][0][x][0] for f in fs]):.3f} / "
                           f"{np.mean([res[f][1][x][0] for f in fs]):.3f}" for x in QUANTITIES)
        rows.append(f"| {g} ({len(fs)}) | {cells} |")
    return "\n".join(rows)


def before_fix_table():
    """The constants before the low-Mach row: Beddoes' indicial set and K_I = 1 in every row."""
    t = make_bl_table(indicial=(0.3, 0.14, 0.7, 0.53))
    t[:, COL_KI] = 1.0
    return t


STATIC_FRAME = 12300
"""TM-84245's slowest loop (k = 0.001, M = 0.204, 10-30 deg): its upstroke is the static polar at M = 0.2."""


def frame_separation_fit(frame=STATIC_FRAME):
    """{M, alpha1, S1, S2 (rad), K (K0, K1, K2)} fitted to a near-static frame's upstroke below 25 deg:
    separation (airfoil.fit_separation) to C_N = C_L cos a + (C_D - C_D0) sin a with the lift slope C_Na0 / beta,
    then the moment constants (airfoil.fit_moment) to its C_M - C_M0 with that f (C_M0 the tabulated one: the
    frame starts at 10 deg, far from zero lift)."""
    M = frames()[frame][0]
    a, cl = load(frame, "cl")
    ad, cd = load(frame, "cd")
    am, cm = load(frame, "cm")
    up, upd, upm = np.gradient(a) >= 0.0, np.gradient(ad) >= 0.0, np.gradient(am) >= 0.0
    x = np.radians(a[up])
    cd_at = np.interp(a[up], ad[upd], cd[upd])
    cm_at = np.interp(a[up], am[upm], cm[upm])
    base = make_bl_table()[0]
    cn = cl[up] * np.cos(x) + (cd_at - base[COL_CD0]) * np.sin(x)
    sel = a[up] <= 25.0
    c_na = C_NA0_NACA0012 / math.sqrt(1.0 - M * M)
    f = separation_points(x[sel], cn[sel], c_na)
    a1, s1, s2 = fit_separation(x[sel], f)
    fm = np.where(x[sel] <= a1, 1.0 - 0.3 * np.exp((x[sel] - a1) / s1), 0.04 + 0.66 * np.exp((a1 - x[sel]) / s2))
    K, _ = fit_moment(x[sel], fm, c_na, cm_at[sel] - base[COL_CM0])
    return dict(M=M, alpha1=a1, S1=s1, S2=s2, K=K, cm0=float(base[COL_CM0]), cn_max=float(np.max(cn[sel])))


def _with_separation(t, i, fit, moment=False):
    """Row i of t with the static separation constants of fit (alpha1, S1, S2) and C_N1 the steady C_N at alpha1
    (f = 0.7); moment: also K0, K1, K2 and C_M0 of the same fit (the moment model consistent with the new f)."""
    t[i, COL_ALPHA1], t[i, COL_S1], t[i, COL_S2] = fit["alpha1"], fit["S1"], fit["S2"]
    M = t[i, COL_MACH]
    t[i, COL_CN1] = t[i, COL_CNA0] / math.sqrt(1.0 - M * M) * 0.25 * (1.0 + math.sqrt(0.7)) ** 2 * fit["alpha1"]
    if moment:
        t[i, [COL_K0, COL_K1, COL_K2]] = fit["K"]
        t[i, COL_CM0] = fit["cm0"]


def _with_rows(rows):
    """The tabulated table with rows {M: (fit, moment)} in place of (or added to) those at M <= 0.3; rows added
    between tabulated ones start as the tabulated constants linear in Mach."""
    base = make_bl_table()
    keep = [r for r in base if r[COL_MACH] > 0.3 or r[COL_MACH] in rows]
    t = [np.interp(M, base[:, COL_MACH], base[:, c]) for M in rows for c in range(base.shape[1])]
    t = np.reshape(t, (len(rows), base.shape[1]))
    t = np.vstack([t, [r for r in keep if r[COL_MACH] > 0.3]])
    for i, (M, (fit, moment)) in enumerate(rows.items()):
        t[i, COL_MACH] = M
        if fit is not None:  # None: the tabulated constants at M
            _with_separation(t, i, fit, moment)
    return np.ascontiguousarray(t)


RE_PER_MACH = 340.3 * 0.61 / 1.46e-5
"""TM-84245's Reynolds number per unit Mach: a c / nu with the 0.61 m chord, sea-level air (1.42e7: 4.3e6 at M = 0.3,
2.6e6 at the M = 0.18 frames)."""


def _re_interpolated(lo, hi, re_lo, re_hi, Re):
    """The static fits lo (at Re = re_lo) and hi (re_hi) linear in Re at Re (alpha1, S1, S2, K, C_M0)."""
    w = (Re - re_lo) / (re_hi - re_lo)
    out = {k: (1 - w) * lo[k] + w * hi[k] for k in ("alpha1", "S1", "S2", "cm0")}
    out["K"] = tuple((1 - w) * a + w * b for a, b in zip(lo["K"], hi["K"]))
    return out


def static_cn_max(table, hi=25.0):
    """The largest static normal force cl cos a + cd sin a of a table's first Mach row between 0 and hi deg."""
    a = table.alpha
    sel = (a > 0.0) & (a <= math.radians(hi))
    return float(np.max(table.cl[0, sel] * np.cos(a[sel]) + table.cd[0, sel] * np.sin(a[sel])))


def _cn1_static_max(t, cn_incompressible, cn_frame, m_frame):
    """t with C_N1 the static stall's normal force (Leishman & Beddoes 1989: the critical C_N' is the static
    C_N at stall): cn_frame in the rows up to m_frame, cn_incompressible / beta in the other rows M <= 0.3."""
    t = t.copy()
    for i, M in enumerate(t[:, COL_MACH]):
        if M <= m_frame + 1e-12:
            t[i, COL_CN1] = cn_frame
        elif M <= 0.3:
            t[i, COL_CN1] = cn_incompressible / math.sqrt(1.0 - M * M)
    return t


def _scaled(t, col, factor):
    t = t.copy()
    t[t[:, COL_MACH] <= 0.3, col] *= factor
    return t


def static_constant_sets():
    """{label: constants}: the tabulated set, and the static constants at M <= 0.3 taken from static data instead
    (the UnsteadyAero practice: constants from the static polar at the run's Mach and Reynolds number), with and
    without the moment constants of the same fit; then the lags T_f, T_p halved and doubled (sensitivity)."""
    sk5 = bl_fit_report(load_airfoil("naca0012_re5e6"))[0]
    sk2 = bl_fit_report(load_airfoil("naca0012_re2e6"))[0]
    fr = frame_separation_fit()
    m2 = 2e6 / RE_PER_MACH
    sk_re = _re_interpolated(sk2, sk5, 2e6, 5e6, 0.3 * RE_PER_MACH)
    sets = {
        "A tabulated (Leishman & Crouse 1989; default)": make_bl_table(),
        "B Sheldahl-Klimas Re = 5e6: f": _with_rows({0.0: (sk5, False), 0.3: (sk5, False)}),
        "C Sheldahl-Klimas Re = 5e6: f and moment": _with_rows({0.0: (sk5, True), 0.3: (sk5, True)}),
        "D Sheldahl-Klimas Re = 2e6: f and moment": _with_rows({0.0: (sk2, True), 0.3: (sk2, True)}),
        f"E Sheldahl-Klimas at the tunnel's Re (2e6 to M = {m2:.2f}, linear in Re to M = 0.3): f and moment":
            _with_rows({0.0: (sk2, True), m2: (sk2, True), 0.3: (sk_re, True)}),
        f"F frame {STATIC_FRAME} to M = {fr['M']:.2f}, Sheldahl-Klimas 5e6 at 0.3: f":
            _with_rows({0.0: (fr, False), fr["M"]: (fr, False), 0.3: (sk5, False)}),
        f"G frame {STATIC_FRAME} to M = {fr['M']:.2f}, Sheldahl-Klimas 5e6 at 0.3: f and moment":
            _with_rows({0.0: (fr, True), fr["M"]: (fr, True), 0.3: (sk5, True)}),
    }
    sets[f"H frame {STATIC_FRAME} at every M <= 0.3: f and moment"] = _with_rows(
        {0.0: (fr, True), fr["M"]: (fr, True), 0.3: (fr, True)})
    sets["I tabulated at M = 0, Sheldahl-Klimas 5e6 at M = 0.3 only (the tunnel's Re there): f and moment"] = \
        _with_rows({0.0: (None, False), 0.3: (sk5, True)})
    g = sets[list(sets)[-3]]
    sets["G with C_N1 the static polar's C_N maximum (frame 12300; Sheldahl-Klimas / beta at 0.3)"] = _cn1_static_max(
        g, static_cn_max(load_airfoil("naca0012_re5e6")), fr["cn_max"], fr["M"])
    for col, name in ((COL_TF, "T_f"), (COL_TP, "T_p")):
        for factor in (0.5, 2.0):
            sets[f"G with {name} x {factor:g} at M <= 0.3 (sensitivity, not literature)"] = _scaled(g, col, factor)
    return sets, fr, sk5, sk2


VORTEX_FRAMES = (9217, 14208, 14220, 10022)


def static_constants_table():
    """Markdown: every target measure (dynamic stall) with each set of static constants."""
    sets, fr, sk5, sk2 = static_constant_sets()
    deg = lambda d: ", ".join(f"{math.degrees(d[k]):.2f}" for k in ("alpha1", "S1", "S2"))  # noqa: E731
    kk = lambda d: ", ".join(f"{v:.4f}" for v in d["K"])  # noqa: E731
    rows = [f"Fitted (alpha1, S1, S2 deg; K0, K1, K2): frame {STATIC_FRAME} {deg(fr)}; {kk(fr)}. Sheldahl-Klimas "
            f"Re = 5e6 {deg(sk5)}; {kk(sk5)}, C_M0 {sk5['cm0']:.4f}. Re = 2e6 {deg(sk2)}; {kk(sk2)}, C_M0 "
            f"{sk2['cm0']:.4f}. Tabulated (M = 0.3): 15.25, 3.00, 2.30; 0.0025, -0.1350, 0.0400, C_M0 -0.0037.", "",
            "| constants at M <= 0.3 | deep C_L / C_D / C_M (<= 0.30 / 0.18 / 0.08) | vortex C_L max, at alpha "
            "(near 2, 20-24 deg) | moment stall C_M min (-0.3..-0.4) | quasi-static C_L (<= 0.15): mean (9110, "
            "9221, 10113) | attached C_L / C_D / C_M (four-state 0.137 / 0.050 / 0.028) | all met |",
            "|---|---|---|---|---|---|---|"]
    four = {f: errors(f) for f in GROUPS["attached (light stall at the top)"]}
    for label, cons in sets.items():
        e = {f: errors(f, dynamic_stall=True, constants=cons) for g in GROUPS.values() for f in g}
        mean = {g: [np.mean([e[f][q][0] for f in GROUPS[g]]) for q in QUANTITIES] for g in GROUPS}
        dp, qs, at = mean["deep dynamic stall"], mean["quasi-static stall"], mean["attached (light stall at the top)"]
        pk = [peaks(f, constants=cons) for f in VORTEX_FRAMES]
        clm, am, cmm = [p[0] for p in pk], [p[1] for p in pk], [p[2] for p in pk]
        no_worse = all(e[f]["cl"][0] <= four[f]["cl"][0] and e[f]["cd"][0] <= four[f]["cd"][0]
                       and e[f]["cm"][0] <= four[f]["cm"][0] + 0.002 for f in four)
        met = (dp[0] <= 0.30 and dp[1] <= 0.18 and dp[2] <= 0.08 and qs[0] <= 0.15 and no_worse
               and 1.8 <= min(clm) and max(clm) <= 2.1 and 18.5 <= min(am) and max(am) <= 24.0
               and -0.40 <= min(cmm) and max(cmm) <= -0.28)  # the bounds of tests/aero/test_aero_dynamic_stall.py
        qf = ", ".join(f"{e[f]['cl'][0]:.3f}" for f in GROUPS["quasi-static stall"])
        rows.append(f"| {label} | {dp[0]:.3f} / {dp[1]:.3f} / {dp[2]:.3f} | {min(clm):.2f}-{max(clm):.2f} at "
                    f"{min(am):.1f}-{max(am):.1f} | {max(cmm):.2f} .. {min(cmm):.2f} | {qs[0]:.3f} ({qf}) | "
                    f"{at[0]:.3f} / {at[1]:.3f} / {at[2]:.3f} | {'yes' if met else 'no'} |")
    return "\n".join(rows)


def total_lift(k, M=0.05, constants="auto", c=0.5, amp=0.5 * math.pi / 180, ppc=256):
    """Total C_N / alpha (complex) of the driver, pitch about c/4, against Theodorsen's total with the lift slope
    C_Na0 / beta: (model / Theodorsen)."""
    cycles = max(4, int(math.ceil(400 * k / (2 * math.pi))) + 2)
    m = harmonic_pitch(0.0, amp, k, M, c, cycles=cycles, points_per_cycle=ppc)
    h = run_section(m.t, m.alpha, m.V, c, pitch_rate=m.pitch_rate, constants=constants)
    t, y = m.t[-ppc - 1:-1], h.C_N[-ppc - 1:-1]
    H = 2j * np.mean((y - y.mean()) * np.exp(-1j * m.omega * t)) / amp
    T = math.pi * (1j * k - 0.5 * k * k) + C_NA0_NACA0012 / math.sqrt(1 - M * M) * theodorsen(k) * (1 + 1j * k)
    return H / T


KS = (0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5)


def theodorsen_table():
    old = before_fix_table()
    jones_old = make_bl_table(indicial="jones")
    jones_old[:, COL_KI] = 1.0
    rows = ["| k | " + " | ".join(f"{k:g}" for k in KS) + " |", "|---" * (len(KS) + 1) + "|"]
    for label, cons in (("before (Beddoes constants, K_I = 1)", old), ("before, Jones option", jones_old),
                        ("now (default)", "auto")):
        r = [total_lift(k, constants=cons) for k in KS]
        rows.append(f"| {label}: magnitude | " + " | ".join(f"{100 * (abs(x) - 1):+.1f} %" for x in r) + " |")
        rows.append(f"| {label}: phase | " + " | ".join(f"{math.degrees(np.angle(x)):+.1f} deg" for x in r) + " |")
    return "\n".join(rows)


def loop_figure(plt, frame, title):
    M, k, mean, amp = frames()[frame]
    fig, axs = plt.subplots(1, 3, figsize=(13, 4.2))
    m, h, sl = simulate(frame)
    m2, h2, _ = simulate(frame, **DS)
    e4, ed = errors(frame), errors(frame, **DS)
    for ax, q, y, y2, lab in zip(axs, QUANTITIES, (h.C_L, h.C_D, h.C_M), (h2.C_L, h2.C_D, h2.C_M),
                                 ("$C_L$", "$C_D$", "$C_{M,c/4}$")):
        a, v = load(frame, q)
        ax.plot(a, v, "k.-", ms=3, lw=0.8, label="NASA TM-84245 (measured)")
        ax.plot(np.degrees(h.alpha[sl]), y[sl], "b--", lw=1.0, label="four-state model (paper, default)")
        ax.plot(np.degrees(h2.alpha[sl]), y2[sl], "r-", lw=1.4, label="dynamic stall (Leishman-Beddoes 1989)")
        ax.set_xlabel(r"$\alpha$ (deg)")
        ax.set_ylabel(lab)
        ax.set_title(f"RMS error: four-state {e4[q][0]:.3f}, dynamic stall {ed[q][0]:.3f}", fontsize=9)
        ax.grid(alpha=0.3)
    axs[0].legend(fontsize=7, loc="upper left")
    fig.suptitle(f"{title}: frame {frame}, NACA 0012, M = {M}, k = {k}, alpha = {mean:g} + {amp:g} sin(wt) deg",
                 fontsize=10)
    fig.tight_layout()
    path = FIG / f"aero_dynamic_stall_{frame}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def static_constants_figure(plt, labels=("A ", "C ", "G ")):
    """C_L of the three quasi-static frames with the tabulated constants and two sets from static data."""
    sets = static_constant_sets()[0]
    chosen = [next(k for k in sets if k.startswith(p)) for p in labels]
    fig, axs = plt.subplots(1, 3, figsize=(15, 4.5))
    for ax, f in zip(axs, GROUPS["quasi-static stall"]):
        M, k, mean, amp = frames()[f]
        a, v = load(f, "cl")
        ax.plot(a, v, "k.-", ms=3, lw=0.8, label="NASA TM-84245 (measured)")
        for label, style in zip(chosen, ("b-", "g--", "r-")):
            m, h, sl = simulate(f, **DS, constants=sets[label])
            rms = errors(f, **DS, constants=sets[label])["cl"][0]
            ax.plot(np.degrees(h.alpha[sl]), h.C_L[sl], style, lw=1.1, label=f"{label} (RMS {rms:.3f})")
        ax.set_title(f"frame {f}: M = {M}, k = {k}, {mean:g} +- {amp:g} deg", fontsize=9)
        ax.set_xlabel(r"$\alpha$ (deg)")
        ax.set_ylabel("$C_L$")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, loc="lower right")
    fig.suptitle("Quasi-static stall, dynamic-stall model with the static constants at M <= 0.3 from: the "
                 "literature (A), Sheldahl-Klimas (C), TM-84245's static frame 12300 (G)", fontsize=10)
    fig.tight_layout()
    path = FIG / "aero_dynamic_stall_static_constants.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def all_frames_figure(plt):
    fig, axs = plt.subplots(3, 5, figsize=(18, 10))
    for ax, (f, (M, k, mean, amp)) in zip(axs.flat, frames().items()):
        m, h, sl = simulate(f)
        m2, h2, _ = simulate(f, **DS)
        a, v = load(f, "cl")
        ax.plot(a, v, "k.-", ms=2, lw=0.7)
        ax.plot(np.degrees(h.alpha[sl]), h.C_L[sl], "b--", lw=0.9)
        ax.plot(np.degrees(h2.alpha[sl]), h2.C_L[sl], "r-", lw=1.2)
        ax.set_title(f"{f}: M={M}, k={k}, {mean:g}$\\pm${amp:g}", fontsize=9)
        ax.grid(alpha=0.3)
    fig.suptitle("C_L loops, all 15 frames: measured (black), four-state (blue dashed), dynamic stall (red)",
                 fontsize=11)
    fig.tight_layout()
    path = FIG / "aero_dynamic_stall_all_cl.png"
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def theodorsen_figure(plt):
    ks = np.geomspace(0.01, 1.0, 25)
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.5))
    for label, cons, style in (("before: Beddoes constants, K_I = 1", before_fix_table(), "b--"),
                               ("now: low-Mach row (Jones, K_I = pi/6)", "auto", "r-")):
        r = np.array([total_lift(k, constants=cons) for k in ks])
        axs[0].semilogx(ks, np.abs(r), style, marker="o", ms=3, label=label)
        axs[1].semilogx(ks, np.degrees(np.angle(r)), style, marker="o", ms=3)
    for ax, ylab, band in zip(axs, ("|C_N / C_N,Theodorsen|", "phase against Theodorsen (deg)"),
                              ((0.95, 1.05), (-3.0, 3.0))):
        ax.axhspan(*band, color="0.85", zorder=0, label="asked: 5 % / 3 deg for k <= 0.2")
        ax.axvline(0.2, color="0.5", lw=0.8)
        ax.set_xlabel("reduced frequency k = omega c / (2 V)")
        ax.set_ylabel(ylab)
        ax.grid(alpha=0.3, which="both")
    axs[0].legend(fontsize=8)
    fig.suptitle("Total attached normal force (circulatory + impulsive), pitch about c/4, M = 0.05", fontsize=10)
    fig.tight_layout()
    path = FIG / "aero_theodorsen_total.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--no-figures", action="store_true")
    a = p.parse_args(argv)
    print(frame_table())
    print("\ntotal attached normal force against Theodorsen, M = 0.05 (model / Theodorsen - 1)\n")
    print(theodorsen_table())
    print("\nstatic constants from static data (dynamic stall; group means and peaks)\n")
    print(static_constants_table())
    if not a.no_figures:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        FIG.mkdir(parents=True, exist_ok=True)
        paths = [loop_figure(plt, 9217, "Deep dynamic stall"), loop_figure(plt, 8214, "Deep dynamic stall, M = 0.1"),
                 loop_figure(plt, 10022, "Light dynamic stall"), loop_figure(plt, 9221, "Quasi-static stall"),
                 all_frames_figure(plt), theodorsen_figure(plt), static_constants_figure(plt)]
        for path in paths:
            print("wrote", path.relative_to(ROOT))


if __name__ == "__main__":
    main()
