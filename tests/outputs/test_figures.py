"""The figures say what they show (issue 14, "Figures"): checked on the figure objects of a synthetic run whose
signals are known (conftest.synthetic), not on pixels."""

import re

import matplotlib
import numpy as np
import pytest

from _synthetic import OMEGA, PHASE_STARTS, synthetic
from tiltwing import plots
from tiltwing.config import scenario_from_dict
from tiltwing.plot_marks import MIN_SAMPLES_PER_REV, WING_ALPHA_MIN_AIRSPEED

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _line(ax, gid):
    return next(ln for ln in ax.get_lines() if ln.get_gid() == gid)


def _texts(fig, gid):
    found = [t for t in fig.findobj(matplotlib.text.Text) if t.get_gid() == gid]
    return [t.get_text() for t in found]


def _pixels_per_unit(ax):
    """(pixels per x data unit, pixels per y data unit) from matplotlib's own transform (the oracle)."""
    fig = ax.figure
    fig.canvas.draw()
    p0, px, py = ax.transData.transform([(0, 0), (1, 0), (0, 1)])
    return abs(px[0] - p0[0]), abs(py[1] - p0[1])


def test_flight_path_states_its_vertical_exaggeration(synthetic_ds):
    fig = plots.draw_flight_path(synthetic_ds)
    ax = fig.axes[0]
    note = _texts(fig, "scale-note")[0]
    stated = float(re.search(r"exaggerated ([\d.]+) : 1", note).group(1))
    sx, sy = _pixels_per_unit(ax)
    assert stated == pytest.approx(sy / sx, rel=0.02)  # 800 ft x 65 ft drawn 8 x 4.5 in: about 7 : 1
    assert stated > 2


def test_flight_path_to_scale_when_the_stretch_is_small(layout):
    ds = synthetic(layout)
    ds["altitude_ft"].values[:] = ds.x.values / 0.3048 * 0.5  # a 2:1 path in a 16:9 box: drawn at equal scale
    fig = plots.draw_flight_path(ds)
    assert "same scale" in _texts(fig, "scale-note")[0]
    sx, sy = _pixels_per_unit(fig.axes[0])
    assert sy / sx == pytest.approx(1.0, rel=0.01)


def test_thrust_command_drawn_only_while_the_law_flies_it_and_T_max_line(synthetic_ds):
    fig = plots.draw_thrust(synthetic_ds)
    ax = fig.axes[0]
    cmd = np.asarray(_line(ax, "thrust-command").get_ydata(), dtype=float)
    on = synthetic_ds.phase.values >= 1
    assert np.isnan(cmd[~on]).all() and np.isfinite(cmd[on]).all()
    # the packaged limit: C_T / sigma = 0.16 at 40 rad/s, sigma = 4 x 0.45 / (pi 5), rho 1.225, A = pi 5^2
    sigma = 4 * 0.45 / (np.pi * 5.0)
    t_max = 0.16 * sigma * 1.225 * np.pi * 5.0**2 * (40.0 * 5.0) ** 2
    assert _line(ax, "T_max").get_ydata()[0] == pytest.approx(t_max / 1e3, rel=1e-4)
    assert any("T* at its limit" in t.get_text() for t in ax.get_legend().get_texts())


def test_thrust_command_not_drawn_without_the_controller(layout):
    ds = synthetic(layout, scenario=scenario_from_dict({"rig": {"controller_enabled": False}}))
    cmd = np.asarray(_line(plots.draw_thrust(ds).axes[0], "thrust-command").get_ydata(), dtype=float)
    assert np.isnan(cmd).all()


@pytest.mark.parametrize("draw", [plots.draw_thrust, plots.draw_flap, plots.draw_dashboard])
def test_phase_starts_marked_on_every_time_axis(synthetic_ds, draw):
    fig = draw(synthetic_ds)
    for ax in fig.axes:
        vertical = sorted(ln.get_xdata()[0] for ln in ax.get_lines()
                          if len(ln.get_xdata()) == 2 and ln.get_xdata()[0] == ln.get_xdata()[1])
        assert vertical == pytest.approx(PHASE_STARTS, abs=1e-9)
    assert [t.strip() for t in _texts(fig, "phase-label")[:4]] == ["ground", "climb", "hover", "conversion"]


def test_flight_path_marks_the_phase_starts(synthetic_ds):
    labels = _texts(plots.draw_flight_path(synthetic_ds), "phase-label")
    assert labels == ["climb (1 s)", "hover (2 s)", "conversion (3 s)"]


def _dashboard_axes(ds, ylabel_part):
    fig = plots.draw_dashboard(ds)
    return next(ax for ax in fig.axes if ylabel_part in ax.get_ylabel())


def test_wing_alpha_wrap_does_not_set_the_scale(synthetic_ds):
    ax = _dashboard_axes(synthetic_ds, "angle of attack")
    a = np.asarray(_line(ax, "wing_alpha").get_ydata(), dtype=float)
    slow = synthetic_ds.wing_airspeed.values <= WING_ALPHA_MIN_AIRSPEED
    assert np.isnan(a[slow]).all()  # still air: the 180 deg there is not drawn
    finite = np.isfinite(a[:-1]) & np.isfinite(a[1:])
    wrap = finite & (synthetic_ds.time.values[:-1] >= 2.2) & (synthetic_ds.time.values[1:] < 2.4)
    assert np.abs(np.diff(a)[wrap]).max() < 1.0  # 170 -> 190 deg: no segment across the panel at the wrap
    assert np.abs(np.diff(a)[finite]).max() < 180.0
    lo, hi = ax.get_ylim()
    forward = a[np.isfinite(a) & (np.abs(a) <= 90)]
    assert lo <= forward.min() and hi >= forward.max()  # 0 .. 20 deg covered
    assert hi - lo < 40.0  # and the scale is theirs, not the +-180 of the reversed flow


@pytest.mark.parametrize("peak, unit, shown", [(2.3e6, "MW", 2.3), (4.0e5, "kW", 400.0)])
def test_power_in_kW_or_MW_without_offset(layout, peak, unit, shown):
    ax = _dashboard_axes(synthetic(layout, power_peak_W=peak), "power")
    assert ax.get_ylabel() == f"shaft power ({unit})"
    assert np.nanmax(_line(ax, "rotor_power").get_ydata()) == pytest.approx(shown, rel=1e-3)
    ax.figure.canvas.draw()
    assert ax.yaxis.get_major_formatter().get_offset() == ""


def test_disk_colour_bar_covers_the_data(synthetic_ds):
    fig = plots.draw_disk_alpha(synthetic_ds)
    mesh = next(c for ax in fig.axes for c in ax.collections if isinstance(c, matplotlib.collections.QuadMesh))
    data = synthetic_ds.section_alpha.values
    assert mesh.norm.vmin <= data.min() == -40.0 and mesh.norm.vmax >= data.max()
    assert mesh.norm.vmax == -mesh.norm.vmin == 40.0


def test_coarse_output_step_warns_of_aliasing(layout):
    dt = 0.05  # 2 pi / (40 x 0.05) = 3.14 samples per revolution
    for draw in (plots.draw_flap, plots.draw_disk_alpha):
        note = _texts(draw(synthetic(layout, dt=dt)), "aliasing-note")
        assert len(note) == 1 and f"{2 * np.pi / (OMEGA * dt):.1f} samples per revolution" in note[0]
    assert 2 * np.pi / (OMEGA * 0.005) > MIN_SAMPLES_PER_REV
    assert _texts(plots.draw_flap(synthetic(layout, dt=0.005)), "aliasing-note") == []


def test_partial_run_marked_and_stale_figures_removed(layout, tmp_path, monkeypatch):
    monkeypatch.setattr(plots, "FIGURES", tuple((name, draw, 20) for name, draw, _dpi in plots.FIGURES))  # fast
    (tmp_path / "fig4_flight_path.png").write_bytes(b"an old figure")
    (tmp_path / "disk_alpha.png").write_bytes(b"an old figure")
    (tmp_path / "results.nc").write_bytes(b"not a figure")
    assert sorted(p.name for p in plots.remove_figures(tmp_path)) == ["disk_alpha.png", "fig4_flight_path.png"]
    assert (tmp_path / "results.nc").exists()
    (tmp_path / "fig4_flight_path.png").write_bytes(b"an old figure")
    ds = synthetic(layout, complete=False, dt=0.02)
    made = plots.write_figures(ds, tmp_path)
    assert sorted(p.name for p in made) == sorted(name for name, _f, _d in plots.FIGURES)
    for p in made:
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"  # redrawn, not left over
    fig = plots.draw_thrust(ds)
    plots.marks.mark_partial(fig, ds)
    assert _texts(fig, "partial-note")[0].startswith("PARTIAL RUN: numerical failure: test")
    assert _texts(fig, "partial-watermark") == ["partial"]
    complete = plots.draw_thrust(synthetic(layout, dt=0.02))
    plots.marks.mark_partial(complete, synthetic(layout, dt=0.02))
    assert _texts(complete, "partial-note") == []
