"""Validation of the section model (tiltwing.aero driver) against the NASA TM-84245 NACA 0012 oscillating-airfoil
loops, and its attached-flow transfer function against Theodorsen.  Writes docs/figures/aero_*.png and prints the
error table quoted in docs/validation.md.

    .venv/bin/python scripts/validation_aero.py            # figures + table
    .venv/bin/python scripts/validation_aero.py --no-figures

Data: docs/data/nasa_tm84245/ (McAlister, Pucci, McCroskey & Carr 1982, NASA TM-84245 Vol. 2; digitised by
L. Pancini).  Chord 0.61 m, pitch about the quarter chord, Cl/Cd/Cm (wind axes, Cm about c/4) vs alpha in deg.
Each measured point is compared with the model at the same phase of the cycle: alpha = mean + amp sin(phi), the
stroke (up or down) taken from the direction in which the digitised loop runs.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from tiltwing.aero import bl_fit_report, harmonic_pitch, make_bl_table, naca0012, run_section  # noqa: E402

DATA = ROOT / "docs" / "data" / "nasa_tm84245"
FIG = ROOT / "docs" / "figures"
CHORD = 0.61
A_SOUND = 340.3
QUANTITIES = ("cl", "cd", "cm")


def frames():
    """{frame: (M, k, mean_deg, amp_deg)} from INDEX.txt."""
    out = {}
    for line in (DATA / "INDEX.txt").read_text().splitlines()[1:]:
        if line.strip():
            f, M, k, mean, amp = line.split(",")
            out[int(f)] = (float(M), float(k), float(mean), float(amp))
    return out


def load(frame, q):
    """(alpha_deg, value) of one digitised loop, in file order."""
    d = np.loadtxt(DATA / f"frame_{frame}_{q}_vs_alpha.csv", delimiter=",", comments="#", skiprows=4)
    return d[:, 0], d[:, 1]


def simulate(frame, cycles=5, points_per_cycle=720, **options):
    """Run the driver for a frame; returns (motion, history, last-cycle slice)."""
    M, k, mean, amp = frames()[frame]
    m = harmonic_pitch(math.radians(mean), math.radians(amp), k, M, CHORD, cycles=cycles,
                       points_per_cycle=points_per_cycle, a_sound=A_SOUND)
    h = run_section(m.t, m.alpha, m.V, CHORD, a_sound=A_SOUND, pitch_rate=m.pitch_rate, **options)
    return m, h, slice(-points_per_cycle - 1, None)


def phase_of_points(alpha_deg, mean_deg, amp_deg):
    """Cycle phase (rad, [0, 2 pi)) of each digitised point; stroke from the running direction of the loop."""
    s = np.clip((alpha_deg - mean_deg) / amp_deg, -1.0, 1.0)
    up = np.gradient(alpha_deg) >= 0.0
    return np.where(up, np.arcsin(s), math.pi - np.arcsin(s)) % (2 * math.pi)


def errors(frame, alpha_max_deg=None, upstroke_only=False, **options):
    """{q: (rms, max, bias, n)} of model - data at the measured points (optionally only alpha <= alpha_max,
    only the upstroke)."""
    M, k, mean, amp = frames()[frame]
    m, h, sl = simulate(frame, **options)
    phase = m.omega * (m.t[sl] - m.t[sl][0])
    series = {"cl": h.C_L[sl], "cd": h.C_D[sl], "cm": h.C_M[sl]}
    out = {}
    for q in QUANTITIES:
        a, v = load(frame, q)
        model = np.interp(phase_of_points(a, mean, amp), phase, series[q])
        sel = np.ones(a.size, bool) if alpha_max_deg is None else a <= alpha_max_deg
        if upstroke_only:
            sel &= np.gradient(a) >= 0.0
        e = (model - v)[sel]
        out[q] = (float(np.sqrt(np.mean(e**2))), float(np.max(np.abs(e))), float(np.mean(e)), int(sel.sum()))
    return out


def table_all(options_sets):
    lines = []
    for label, opts in options_sets:
        lines.append(f"\n{label}")
        lines.append("frame   M      k      mean   amp  | Cl rms  max   | Cd rms  max   | Cm rms  max")
        for fr, (M, k, mean, amp) in frames().items():
            e = errors(fr, **opts)
            lines.append(f"{fr:5d}  {M:.3f}  {k:.3f}  {mean:5.1f}  {amp:4.1f} | {e['cl'][0]:.3f}  {e['cl'][1]:.3f} | "
                         f"{e['cd'][0]:.3f}  {e['cd'][1]:.3f} | {e['cm'][0]:.3f}  {e['cm'][1]:.3f}")
    return "\n".join(lines)


def fitted_constants():
    """The Beddoes-Leishman constants fitted to the packaged Re = 5e6 table beside the tabulated M = 0.3 set."""
    r = bl_fit_report(naca0012())[0]
    t = make_bl_table()[1]  # the M = 0.3 row (row 0 is the low-Mach row)
    d = math.degrees
    return "\n".join([
        "constants fitted to the packaged NACA 0012 (Re = 5e6, M = 0 row) | tabulated (M = 0.3)",
        f"C_Na0 {r['c_na0']:.4f} /rad | {t[10]:.4f};  alpha0 {d(r['alpha0']):.4f} deg | 0",
        f"alpha1 {d(r['alpha1']):.3f} deg | {d(t[1]):.2f};  S1 {d(r['S1']):.3f} deg | {d(t[2]):.2f};  "
        f"S2 {d(r['S2']):.3f} deg | {d(t[3]):.2f}",
        f"K0 {r['K'][0]:.4f} | {t[4]};  K1 {r['K'][1]:.4f} | {t[5]};  K2 {r['K'][2]:.4f} | {t[6]}  "
        f"(condition {r['K_condition']:.1f})",
        f"C_D0 {r['cd0']:.4f} | {t[8]};  C_M0 {r['cm0']:.4f} | {t[9]}",
        f"residuals: linear range RMS {r['linear_rms']:.2g} ({r['n_linear']} angles), normal force RMS "
        f"{r['cn_rms']:.4f} ({r['n_separation']} angles)",
    ])


def theodorsen(k):
    from scipy.special import hankel2

    return hankel2(1, k) / (hankel2(1, k) + 1j * hankel2(0, k))


def model_tf(k, M, A1, b1, A2, b2):
    be2 = 1 - M * M
    return (1 - A1 - A2) + be2 * (A1 * b1 / (b1 * be2 + 1j * k) + A2 * b2 / (b2 * be2 + 1j * k))


def simulated_tf(k, M, bl, amp=0.5 * math.pi / 180, c=0.5, ppc=256):
    cycles = max(4, int(math.ceil(160 * k / (2 * math.pi))) + 2)
    m = harmonic_pitch(0.0, amp, k, M, c, cycles=cycles, points_per_cycle=ppc, a_sound=A_SOUND)
    h = run_section(m.t, m.alpha, m.V, c, pitch_rate=m.pitch_rate, constants=bl)
    t, y = m.t[-ppc - 1:-1], h.alpha_E[-ppc - 1:-1]
    H = 2j * np.mean((y - y.mean()) * np.exp(-1j * m.omega * t)) / amp
    return H / (1 + 1j * k)  # divide out the 3/4-chord factor: comparable with C(k)


def make_figures():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    FIG.mkdir(parents=True, exist_ok=True)
    written = []
    jones = make_bl_table(indicial="jones")

    def loop_figure(frame, name, title):
        M, k, mean, amp = frames()[frame]
        fig, axs = plt.subplots(1, 3, figsize=(13, 4.2))
        m, h, sl = simulate(frame)
        m2, h2, _ = simulate(frame, constants=jones)
        ad = np.degrees(h.alpha[sl])
        for ax, q, y, y2, lab in zip(axs, QUANTITIES, (h.C_L, h.C_D, h.C_M), (h2.C_L, h2.C_D, h2.C_M),
                                     ("$C_L$", "$C_D$", "$C_{M,c/4}$")):
            a, v = load(frame, q)
            ax.plot(a, v, "k.-", ms=3, lw=0.8, label="NASA TM-84245 (measured)")
            ax.plot(ad, y[sl], "r-", lw=1.4, label="model (Beddoes constants, default)")
            ax.plot(ad, y2[sl], "b--", lw=1.0, label="model, Jones indicial option")
            ax.set_xlabel(r"$\alpha$ (deg)")
            ax.set_ylabel(lab)
            ax.grid(alpha=0.3)
        e = errors(frame)
        axs[0].set_title(f"RMS $C_L$ error {e['cl'][0]:.3f}", fontsize=9)
        axs[1].set_title(f"RMS $C_D$ error {e['cd'][0]:.3f}", fontsize=9)
        axs[2].set_title(f"RMS $C_M$ error {e['cm'][0]:.3f}", fontsize=9)
        axs[0].legend(fontsize=7, loc="upper left")
        fig.suptitle(f"{title}: frame {frame}, NACA 0012, M = {M}, k = {k}, "
                     f"alpha = {mean:g} + {amp:g} sin(wt) deg", fontsize=10)
        fig.tight_layout()
        path = FIG / f"aero_{name}_{frame}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

    loop_figure(7019, "attached", "Attached flow")
    loop_figure(10303, "attached", "Attached flow, light stall at the top")
    loop_figure(9221, "light_stall", "Light stall, quasi-steady")
    loop_figure(10022, "light_stall", "Light (dynamic) stall")

    # all frames, lift only
    fr = frames()
    fig, axs = plt.subplots(3, 5, figsize=(18, 10))
    for ax, (f, (M, k, mean, amp)) in zip(axs.flat, fr.items()):
        m, h, sl = simulate(f)
        a, v = load(f, "cl")
        ax.plot(a, v, "k.-", ms=2, lw=0.7)
        ax.plot(np.degrees(h.alpha[sl]), h.C_L[sl], "r-", lw=1.2)
        ax.set_title(f"{f}: M={M}, k={k}, {mean:g}$\\pm${amp:g}", fontsize=9)
        ax.grid(alpha=0.3)
    fig.suptitle("C_L loops, all 15 frames: measured (black) and model (red)", fontsize=11)
    fig.tight_layout()
    path = FIG / "aero_all_frames_cl.png"
    fig.savefig(path, dpi=80)
    plt.close(fig)
    written.append(path)

    # Theodorsen
    ks = np.geomspace(0.005, 2.0, 200)
    C = theodorsen(ks)
    M = 0.05
    bed = model_tf(ks, M, 0.3, 0.14, 0.7, 0.53)
    jon = model_tf(ks, M, 0.165, 0.0455, 0.335, 0.3)
    kpts = np.array([0.02, 0.05, 0.1, 0.2, 0.5, 1.0])
    sim_b = np.array([simulated_tf(k, M, make_bl_table(indicial=(0.3, 0.14, 0.7, 0.53))) for k in kpts])
    sim_j = np.array([simulated_tf(k, M, jones) for k in kpts])
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.5))
    axs[0].semilogx(ks, np.abs(C), "k-", lw=2, label="Theodorsen C(k)")
    axs[0].semilogx(ks, np.abs(bed), "r-", label="model, Beddoes A1=0.3 b1=0.14 A2=0.7 b2=0.53 (M >= 0.3)")
    axs[0].semilogx(ks, np.abs(jon), "b--", label="model, R.T. Jones option")
    axs[0].semilogx(kpts, np.abs(sim_b), "ro", mfc="none", label="driver, time integration")
    axs[0].semilogx(kpts, np.abs(sim_j), "bs", mfc="none")
    axs[1].semilogx(ks, np.degrees(np.angle(C)), "k-", lw=2)
    axs[1].semilogx(ks, np.degrees(np.angle(bed)), "r-")
    axs[1].semilogx(ks, np.degrees(np.angle(jon)), "b--")
    axs[1].semilogx(kpts, np.degrees(np.angle(sim_b)), "ro", mfc="none")
    axs[1].semilogx(kpts, np.degrees(np.angle(sim_j)), "bs", mfc="none")
    axs[0].set_ylabel("|C(k)|, |alpha_E / (alpha + q/2)|")
    axs[1].set_ylabel("phase (deg)")
    for ax in axs:
        ax.set_xlabel("reduced frequency k = omega c / (2 V)")
        ax.grid(alpha=0.3, which="both")
    axs[0].legend(fontsize=8)
    fig.suptitle("Circulatory lift transfer function, pitch about c/4, M = 0.05", fontsize=10)
    fig.tight_layout()
    path = FIG / "aero_theodorsen.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)
    return written


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--no-figures", action="store_true")
    a = p.parse_args(argv)
    print(table_all([("default (Beddoes indicial constants, tc_factor 0.75)", {}),
                     ("R.T. Jones indicial option", {"constants": make_bl_table(indicial="jones")}),
                     ("constants fitted to the packaged static table (constants='fit')", {"constants": "fit"})]))
    print("\n" + fitted_constants())
    print("\nsummary, C_L RMS: whole loop (default / tc_factor 1.0 / Jones) | upstroke, alpha <= 12 deg (default)")
    jones = make_bl_table(indicial="jones")
    for fr in (7019, 7021, 10303, 9221, 9110, 10022):
        d, t1, jo = (errors(fr, **o)["cl"][0] for o in ({}, {"tc_factor": 1.0}, {"constants": jones}))
        up = errors(fr, alpha_max_deg=12.0, upstroke_only=True)
        print(f"{fr}: {d:.3f} / {t1:.3f} / {jo:.3f} | Cl {up['cl'][0]:.3f} Cd {up['cd'][0]:.3f} "
              f"Cm {up['cm'][0]:.3f} (n={up['cl'][3]})")
    if not a.no_figures:
        for path in make_figures():
            print("wrote", path.relative_to(ROOT))


if __name__ == "__main__":
    main()
