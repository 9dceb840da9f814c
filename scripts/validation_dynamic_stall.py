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
from tiltwing.aero.airfoil import bl_fit_report, fit_separation, load_airfoil, separation_points  # noqa: E402
from tiltwing.aero.bl_constants import (  # noqa: E402
    C_NA0_NACA0012, COL_ALPHA1, COL_CD0, COL_CN1, COL_CNA0, COL_KI, COL_MACH, COL_S1, COL_S2, MACH_POINTS,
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


def peaks(frame):
    """(C_L max, alpha at it, C_M min, alpha at it) of the dynamic-stall model's last cycle (deg)."""
    m, h, sl = simulate(frame, **DS)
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
    """(M, alpha1, S1, S2) (rad) fitted (airfoil.fit_separation) to a near-static frame's upstroke below 25 deg:
    C_N = C_L cos a + (C_D - C_D0) sin a, lift slope C_Na0 / beta."""
    M = frames()[frame][0]
    a, cl = load(frame, "cl")
    ad, cd = load(frame, "cd")
    up, upd = np.gradient(a) >= 0.0, np.gradient(ad) >= 0.0
    x = np.radians(a[up])
    cd_at = np.interp(a[up], ad[upd], cd[upd])
    cn = cl[up] * np.cos(x) + (cd_at - make_bl_table()[0, COL_CD0]) * np.sin(x)
    sel = a[up] <= 25.0
    f = separation_points(x[sel], cn[sel], C_NA0_NACA0012 / math.sqrt(1.0 - M * M))
    return (M, *fit_separation(x[sel], f))


def _with_separation(t, i, alpha1, S1, S2):
    """Row i of t with the static separation constants replaced and C_N1 the steady C_N at alpha1 (f = 0.7)."""
    t[i, COL_ALPHA1], t[i, COL_S1], t[i, COL_S2] = alpha1, S1, S2
    M = t[i, COL_MACH]
    t[i, COL_CN1] = t[i, COL_CNA0] / math.sqrt(1.0 - M * M) * 0.25 * (1.0 + math.sqrt(0.7)) ** 2 * alpha1


def static_constant_sets():
    """{label: constants}: the tabulated set, and the static separation constants (alpha1, S1, S2, C_N1) at
    M <= 0.3 taken from static data instead (the UnsteadyAero practice: constants from the static polar)."""
    sk = bl_fit_report(load_airfoil("naca0012_re5e6"))[0]
    sk = (sk["alpha1"], sk["S1"], sk["S2"])
    a = make_bl_table()
    for i, M in enumerate(MACH_POINTS):
        if M <= 0.3:
            _with_separation(a, i, *sk)
    M2, *fr = frame_separation_fit()
    base = make_bl_table()
    row = base[0] + (base[1] - base[0]) * (M2 / MACH_POINTS[1])  # a row at M2, linear between M = 0 and 0.3
    b = np.ascontiguousarray(np.vstack([base[:1], row[None], base[1:]]))
    b[1, COL_MACH] = M2
    for i in (0, 1):
        _with_separation(b, i, *fr)
    _with_separation(b, 2, *sk)
    return {"tabulated (Leishman & Crouse 1989; today)": make_bl_table(),
            "M <= 0.3 from the Sheldahl-Klimas static table, Re = 5e6": a,
            f"M <= {M2:.2f} from TM-84245 frame {STATIC_FRAME} (static), M = 0.3 Sheldahl-Klimas": b}, fr, sk


def static_constants_table():
    """Markdown: the group means (dynamic stall) with each set of static separation constants."""
    sets, fr, sk = static_constant_sets()
    d = [f"{math.degrees(v):.2f}" for v in fr] + [f"{math.degrees(v):.2f}" for v in sk]
    rows = [f"Fitted (alpha1, S1, S2, deg): frame {STATIC_FRAME} {d[0]}, {d[1]}, {d[2]}; Sheldahl-Klimas Re = 5e6 "
            f"{d[3]}, {d[4]}, {d[5]}", "",
            "| static separation constants | deep C_L / C_D / C_M | quasi-static C_L | attached C_L / C_D / C_M |",
            "|---|---|---|---|"]
    for label, cons in sets.items():
        e = {f: errors(f, dynamic_stall=True, constants=cons) for g in GROUPS.values() for f in g}
        mean = {g: [np.mean([e[f][q][0] for f in GROUPS[g]]) for q in QUANTITIES] for g in GROUPS}
        dp, qs, at = mean["deep dynamic stall"], mean["quasi-static stall"], mean["attached (light stall at the top)"]
        rows.append(f"| {label} | {dp[0]:.3f} / {dp[1]:.3f} / {dp[2]:.3f} | {qs[0]:.3f} | "
                    f"{at[0]:.3f} / {at[1]:.3f} / {at[2]:.3f} |")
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
    print("\nstatic separation constants from static data (group means, dynamic stall)\n")
    print(static_constants_table())
    if not a.no_figures:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        FIG.mkdir(parents=True, exist_ok=True)
        paths = [loop_figure(plt, 9217, "Deep dynamic stall"), loop_figure(plt, 8214, "Deep dynamic stall, M = 0.1"),
                 loop_figure(plt, 10022, "Light dynamic stall"), loop_figure(plt, 9221, "Quasi-static stall"),
                 all_frames_figure(plt), theodorsen_figure(plt)]
        for path in paths:
            print("wrote", path.relative_to(ROOT))


if __name__ == "__main__":
    main()
