"""What the figures of a run mark on top of the data (plots.py draws the data): the flight phases, a partial
run, an output step too coarse for the once-per-revolution response, the thrust command limit, the angles
and scales a reader must not misread. Reads only the results dataset (docs/outputs.md); SI in, the field's
units (ft, kt, deg, kN) on the figures, as labelled.

Sampling: a once-per-revolution signal sampled every dt at rotor speed Omega has N = 2 pi / (Omega dt) samples
per revolution; N < 2 aliases it (Nyquist), and below MIN_SAMPLES_PER_REV its shape is not resolved either.
"""

from __future__ import annotations

import numpy as np

#: fewest output samples per rotor revolution for the 1/rev flap and the disk plot to be drawn faithfully
MIN_SAMPLES_PER_REV = 8
#: the wing's angle of attack is drawn only where its airspeed exceeds this (m/s): below it the dynamic
#: pressure is under 16 Pa, the wing carries nothing and the flow direction (even reversed, +-180 deg) is moot
WING_ALPHA_MIN_AIRSPEED = 5.0


def phase_names(ds) -> list[str]:
    meanings = ds.phase.attrs.get("flag_meanings")
    if meanings:
        return str(meanings).split()
    from .flight_control import PHASES  # files written before the CF flags

    return list(PHASES)


def phase_changes(ds) -> list[tuple[int, str]]:
    """(record index, name) where each phase of the run starts, the first record included."""
    ph = ds.phase.values.astype(int)
    names = phase_names(ds)
    starts = [0, *(np.flatnonzero(np.diff(ph)) + 1)]
    return [(int(i), names[ph[i]] if 0 <= ph[i] < len(names) else str(ph[i])) for i in starts]


def mark_phases(ax, ds, label_top: bool = True) -> list:
    """Dotted vertical lines at each phase start of a time axis, named at the top of the axes."""
    t = ds.time.values
    lines = []
    for i, name in phase_changes(ds):
        lines.append(ax.axvline(t[i], color="0.55", lw=0.7, ls=":", zorder=0))
        if label_top:
            ax.text(t[i], 1.0, f" {name}", transform=ax.get_xaxis_transform(), fontsize=7, color="0.35",
                    va="top", ha="left", rotation=90, gid="phase-label")
    return lines


def is_partial(ds) -> bool:
    return not int(ds.attrs.get("complete", 1))


def partial_note(ds) -> str | None:
    """'PARTIAL RUN ...' for a run that did not reach its end time, else None."""
    if not is_partial(ds):
        return None
    reason = str(ds.attrs.get("reason", ds.attrs.get("status", "incomplete")))
    return f"PARTIAL RUN: {reason[:90]} (records up to t = {float(ds.time.values[-1]):.2f} s)"


def mark_partial(fig, ds) -> None:
    """A partial run's figure says so: a red line at the top and a watermark across the figure."""
    note = partial_note(ds)
    if note is None:
        return
    fig.text(0.5, 0.995, note, ha="center", va="top", color="red", fontsize=9, gid="partial-note")
    fig.text(0.5, 0.5, "partial", ha="center", va="center", color="red", alpha=0.12, fontsize=80,
             rotation=25, gid="partial-watermark")


def samples_per_rev(ds) -> float:
    """Output samples per revolution at the run's highest rotor speed (inf for a stopped rotor)."""
    t = ds.time.values
    if len(t) < 2:
        return np.inf
    dt = float(np.median(np.diff(t)))
    omega = float(np.nanmax(np.abs(ds.rotor_speed.values)))
    return np.inf if omega <= 0 or dt <= 0 else 2 * np.pi / (omega * dt)


def aliasing_note(ds) -> str | None:
    """The warning a figure of the 1/rev response carries when the output step is too coarse, else None."""
    n = samples_per_rev(ds)
    if n >= MIN_SAMPLES_PER_REV:
        return None
    dt = float(np.median(np.diff(ds.time.values)))
    omega = float(np.nanmax(np.abs(ds.rotor_speed.values)))
    need = 2 * np.pi / (omega * MIN_SAMPLES_PER_REV)
    what = "aliased" if n < 2 else "not resolved"
    return (f"WARNING: output step {dt:g} s = {n:.1f} samples per revolution at {omega:.1f} rad/s: the 1/rev "
            f"response is {what} here (set solver.output_step_s <= {need:.3g} s)")


def mark_aliasing(ax, ds) -> str | None:
    note = aliasing_note(ds)
    if note is not None:
        ax.text(0.5, 0.02, note, transform=ax.transAxes, ha="center", va="bottom", fontsize=8, color="red",
                wrap=True, gid="aliasing-note", bbox=dict(facecolor="white", alpha=0.8, edgecolor="red"))
    return note


def power_scale(peak_W: float) -> tuple[float, str]:
    """(divisor, unit) that shows a power of this size without an offset: kW below 1 MW, else MW."""
    return (1e6, "MW") if abs(peak_W) >= 1e6 else (1e3, "kW")


def wing_alpha_shown(ds) -> np.ndarray:
    """The wing's angle of attack (deg) as the dashboard draws it: wrapped to (-180, 180], NaN where the
    wing's airspeed is below WING_ALPHA_MIN_AIRSPEED and at each wrap (so no line crosses the panel)."""
    a = (ds.wing_alpha.values.astype(float) + 180.0) % 360.0 - 180.0
    a[a == -180.0] = 180.0
    if "wing_airspeed" in ds:
        a[~(ds.wing_airspeed.values > WING_ALPHA_MIN_AIRSPEED)] = np.nan
    jump = np.flatnonzero(np.abs(np.diff(a)) > 180.0)
    a[jump] = np.nan  # break the line at a wrap
    return a


def alpha_limits(shown: np.ndarray) -> tuple[float, float]:
    """y-limits of the wing angle panel: the forward-flow data (|alpha| <= 90 deg) padded by 10 %, so that a
    reversed flow (|alpha| near 180 deg) does not set the scale; +-180 deg when only reversed flow is shown."""
    fwd = shown[np.isfinite(shown) & (np.abs(shown) <= 90.0)]
    if fwd.size == 0:
        return (-180.0, 180.0) if np.isfinite(shown).any() else (-10.0, 10.0)
    lo, hi = float(fwd.min()), float(fwd.max())
    pad = max(0.1 * (hi - lo), 1.0)
    return lo - pad, hi + pad


def colour_limit(values, step: float = 5.0) -> float:
    """Symmetric colour limit covering every finite value, rounded up to a multiple of ``step``."""
    v = np.asarray(values, dtype=float)
    peak = float(np.nanmax(np.abs(v))) if np.isfinite(v).any() else step
    return step * max(1.0, np.ceil(peak / step))


def vertical_exaggeration(ax) -> float:
    """How much the axes stretch their y data against their x data: (x data per inch) / (y data per inch),
    1 for equal scaling. Call after the layout is final."""
    fig = ax.figure
    bbox = ax.get_window_extent().transformed(fig.dpi_scale_trans.inverted())
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    return (abs(x1 - x0) / bbox.width) / (abs(y1 - y0) / bbox.height)
