"""``tiltwing animate results.nc``: the flight drawn frame by frame, to MP4 (imageio-ffmpeg's bundled ffmpeg,
H.264) or GIF (Pillow).

Side view (X forward to the right, Z up), the camera following the fuselage: the fuselage (a 10 m x 1.8 m
box, drawing only), the wing's chord line tilted by delta about its pivot, the shaft n = (sin delta, 0,
cos delta) to the hub, and each blade k from the hub to its tip at

    tip_k = hub + R [cos(E beta_k) e(psi_k - E zeta_k) + sin(E beta_k) n],
    e(psi) = -cos(psi) d1 - sin(psi) Y,   d1 = (cos delta, 0, -sin delta),   psi_k = psi + 2 pi k / n_b

(docs/multibody.md: blade 0 aft at psi = 0, rotation counter-clockwise about +n, beta toward +n, zeta back
against the rotation), flap and lag multiplied by the stated exaggeration E; hinge offsets are not drawn.
An inset shows the disk seen down the shaft (the lag visible there), a side panel the flight path so far.
On screen: time, phase, altitude (ft), speed (kt), thrust (kN), tilt (deg).

Frames are taken every ``speed / fps`` simulated seconds (linear interpolation of the records). The rotor
turns Omega speed / fps rad per frame (1.6 rad at 40 rad/s and 25 frames/s): it is drawn where it is, so
it may appear to turn slowly or backwards (a stroboscope), as on any film of a rotor.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from .config import FT

FUSELAGE_LENGTH_M, FUSELAGE_HEIGHT_M = 10.0, 1.8  # drawing only: the box of the fuselage inertia
NEEDED = ("x", "altitude", "tilt", "azimuth", "flap", "lag", "speed_kt", "altitude_ft", "thrust", "phase")
FIGSIZE_IN = (8.0, 4.5)
VIEW_HALF_WIDTH_M = 12.0


def geometry(ds) -> dict:
    """Radius, hub distance, pivot height, wing chord and quarter-chord offset (m) of the aircraft flown
    (the results' aircraft_toml), the packaged aircraft's for a file without it."""
    import tomllib

    from .config import aircraft_from_dict, load_aircraft

    try:
        ac = aircraft_from_dict(tomllib.loads(str(ds.attrs["aircraft_toml"])))
    except Exception:
        ac = load_aircraft()
    return dict(R=ac.rotor.radius_m, hub=ac.hub.distance_from_pivot_m, pivot=ac.wing.pivot_height_m,
                chord=ac.wing.chord_m, ac_offset=ac.wing.aero_centre_offset_m[2])


def frame_times(ds, fps: float, speed: float = 1.0) -> np.ndarray:
    """Simulated times of the frames: every speed / fps s from the first record to the last."""
    t0, t1 = float(ds.time.values[0]), float(ds.time.values[-1])
    n = int(np.floor((t1 - t0) * fps / speed + 1e-9)) + 1
    return t0 + np.arange(n) * speed / fps


def state_at(ds, t: float) -> dict:
    """Everything a frame draws, interpolated to time t (SI; angles rad)."""
    tt = ds.time.values
    at = lambda name: float(np.interp(t, tt, ds[name].values))  # noqa: E731
    per_blade = lambda name: np.array([np.interp(t, tt, ds[name].values[:, k])  # noqa: E731
                                       for k in range(ds.sizes["blade"])])
    i = min(int(np.searchsorted(tt, t, side="right")) - 1, len(tt) - 1)
    return dict(t=t, x=at("x"), h=at("altitude"), delta=np.radians(at("tilt")), psi=at("azimuth"),
                beta=np.radians(per_blade("flap")), zeta=np.radians(per_blade("lag")), speed_kt=at("speed_kt"),
                h_ft=at("altitude_ft"), thrust=at("thrust"), phase=int(ds.phase.values[max(i, 0)]))


def blade_tips(s: dict, g: dict, exaggeration: float) -> np.ndarray:
    """(n_b, 3) tip positions from the hub (m, inertial X, Y, Z), flap and lag exaggerated (module docstring)."""
    d = s["delta"]
    n = np.array([np.sin(d), 0.0, np.cos(d)])
    d1 = np.array([np.cos(d), 0.0, -np.sin(d)])
    y = np.array([0.0, 1.0, 0.0])
    nb = len(s["beta"])
    psi = s["psi"] + 2 * np.pi * np.arange(nb) / nb - exaggeration * s["zeta"]
    e = -np.cos(psi)[:, None] * d1 - np.sin(psi)[:, None] * y
    b = exaggeration * s["beta"]
    return g["R"] * (np.cos(b)[:, None] * e + np.sin(b)[:, None] * n)


def aircraft_lines(s: dict, g: dict, exaggeration: float) -> dict:
    """Side-view polylines (X, Z in m, relative to the fuselage CM) of the fuselage, wing, shaft and blades,
    and the blades' disk view (along the shaft)."""
    d = s["delta"]
    n = np.array([np.sin(d), np.cos(d)])  # shaft and wing chord in the X-Z plane
    pivot = np.array([0.0, g["pivot"]])
    le = pivot + (g["ac_offset"] + g["chord"] / 4) * n  # the quarter chord sits ac_offset ahead of the pivot
    te = le - g["chord"] * n
    hub = pivot + g["hub"] * n
    tips = blade_tips(s, g, exaggeration)
    L, H = FUSELAGE_LENGTH_M, FUSELAGE_HEIGHT_M
    fus = np.array([[-L / 2, -H / 2], [L / 2, -H / 2], [L / 2 + 0.6, 0], [L / 2, H / 2], [-L / 2, H / 2],
                    [-L / 2, -H / 2]])
    blades = [np.array([hub, hub + tip[[0, 2]]]) for tip in tips]
    d1 = np.array([np.cos(d), 0.0, -np.sin(d)])
    disk = np.column_stack([tips @ d1, tips[:, 1]])  # tips in the disk plane: (forward, left)
    return dict(fuselage=fus, wing=np.array([te, le]), shaft=np.array([pivot, hub]), blades=blades,
                far=tips[:, 1] > 0, disk=disk)


def frame_size(dpi: float) -> tuple[int, int]:
    """(width, height) in pixels of the frames at ``dpi``: FIGSIZE_IN rounded to even numbers (H.264)."""
    return tuple(max(16, 2 * int(round(inches * dpi / 2))) for inches in FIGSIZE_IN)


class Scene:
    """The figure of the animation and its artists; ``draw(t)`` moves them to time t and returns the frame
    (height, width, 3) uint8."""

    def __init__(self, ds, dpi: float, exaggeration: float):
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        from .plot_marks import partial_note, phase_names

        self.ds, self.g, self.E = ds, geometry(ds), exaggeration
        self.phases = phase_names(ds)
        w, h = frame_size(dpi)
        self.fig = plt.figure(figsize=(w / dpi, h / dpi), dpi=dpi)
        self.ax = self.fig.add_axes([0.0, 0.0, 0.63, 1.0])
        self.ax_path = self.fig.add_axes([0.72, 0.11, 0.26, 0.40])
        self.ax_disk = self.fig.add_axes([0.64, 0.60, 0.16, 0.32])
        self._side_view()
        self._path_view()
        self._disk_view()
        note = partial_note(ds)
        if note:
            self.fig.text(0.5, 0.005, note, color="red", fontsize=6, ha="center", va="bottom")

    def _side_view(self) -> None:
        ax, g, R = self.ax, self.g, self.g["R"]
        ax.set_xlim(-VIEW_HALF_WIDTH_M, VIEW_HALF_WIDTH_M)
        span = 2 * VIEW_HALF_WIDTH_M * FIGSIZE_IN[1] / (0.63 * FIGSIZE_IN[0])  # fill the axes at equal scale
        top = g["pivot"] + g["hub"] + R + 1.5
        ax.set_ylim(top - span, top)
        ax.set_aspect("equal", adjustable="box")
        ax.set_xticks([]), ax.set_yticks([])
        s0 = state_at(self.ds, float(self.ds.time.values[0]))
        lines = aircraft_lines(s0, g, self.E)
        ax.fill(*lines["fuselage"].T, color="0.8", ec="0.3", lw=1.0, zorder=1)
        self.ground, = ax.plot([], [], color="tab:brown", lw=1.5)
        self.ticks, = ax.plot([], [], color="tab:brown", lw=0.8)
        self.wing, = ax.plot([], [], color="tab:blue", lw=4, solid_capstyle="round", zorder=3)
        self.shaft, = ax.plot([], [], color="0.2", lw=1.5)
        self.blades = [ax.plot([], [], lw=2)[0] for _ in lines["blades"]]
        ax.text(0.99, 0.01, f"side view, to scale; flap and lag drawn x{self.E:g}", transform=ax.transAxes,
                ha="right", va="bottom", fontsize=6, color="0.3")
        self.info = self.fig.text(0.815, 0.93, "", ha="left", va="top", fontsize=7, family="monospace")

    def _path_view(self) -> None:
        ax, ds = self.ax_path, self.ds
        x_ft, h_ft = ds.x.values / FT, ds.altitude_ft.values
        ax.plot(x_ft, h_ft, color="0.8", lw=1)
        self.flown, = ax.plot([], [], "k-", lw=1.2)
        self.here, = ax.plot([], [], "o", color="tab:red", ms=3)
        ax.set_xlabel("x (ft)", fontsize=6)
        ax.set_ylabel("altitude (ft)", fontsize=6)
        ax.set_title("flight path (not to scale)", fontsize=6)
        ax.tick_params(labelsize=5)

    def _disk_view(self) -> None:
        ax, R = self.ax_disk, self.g["R"]
        t = np.linspace(0, 2 * np.pi, 73)
        ax.plot(R * np.cos(t), R * np.sin(t), color="0.7", lw=0.6)
        ax.set_xlim(-1.1 * R, 1.1 * R), ax.set_ylim(-1.1 * R, 1.1 * R)
        ax.set_aspect("equal")
        ax.set_xticks([]), ax.set_yticks([])
        ax.set_title(f"disk down the shaft, lag x{self.E:g}", fontsize=6)
        self.disk_blades = [ax.plot([], [], lw=1.5)[0] for _ in range(self.ds.sizes["blade"])]

    def draw(self, t: float) -> np.ndarray:
        s = state_at(self.ds, t)
        lines = aircraft_lines(s, self.g, self.E)
        ground_z = -FUSELAGE_HEIGHT_M / 2 - s["h"]
        self.ground.set_data([-VIEW_HALF_WIDTH_M, VIEW_HALF_WIDTH_M], [ground_z, ground_z])
        marks_x = np.arange(np.floor((s["x"] - VIEW_HALF_WIDTH_M) / 5), np.ceil((s["x"] + VIEW_HALF_WIDTH_M) / 5)) * 5
        tx = np.repeat(marks_x - s["x"], 3)
        tz = np.tile([ground_z, ground_z - 0.6, np.nan], len(marks_x))
        self.ticks.set_data(tx, tz)  # ground marks every 5 m: they move as the aircraft flies
        self.wing.set_data(*lines["wing"].T)
        self.shaft.set_data(*lines["shaft"].T)
        for k, (art, seg) in enumerate(zip(self.blades, lines["blades"])):
            art.set_data(*seg.T)
            art.set_color("tab:red" if k == 0 else "0.1")
            art.set_alpha(0.35 if lines["far"][k] else 1.0)  # the far side of the disk paler
        for k, art in enumerate(self.disk_blades):
            art.set_data([0, lines["disk"][k, 0]], [0, lines["disk"][k, 1]])
            art.set_color("tab:red" if k == 0 else "0.1")
        i = int(np.searchsorted(self.ds.time.values, t, side="right"))
        self.flown.set_data(self.ds.x.values[:i] / FT, self.ds.altitude_ft.values[:i])
        self.here.set_data([s["x"] / FT], [s["h_ft"]])
        phase = self.phases[s["phase"]] if 0 <= s["phase"] < len(self.phases) else str(s["phase"])
        self.info.set_text(f"t {s['t']:8.2f} s\n{phase}\nalt {_r(s['h_ft'], 1):6.1f} ft\n"
                           f"V {_r(s['speed_kt'], 1):8.1f} kt\nT {_r(s['thrust'] / 1e3, 2):8.2f} kN\n"
                           f"tilt {_r(np.degrees(s['delta']), 1):5.1f} deg")
        self.fig.canvas.draw()
        return np.asarray(self.fig.canvas.buffer_rgba())[..., :3].copy()

    def close(self) -> None:
        import matplotlib.pyplot as plt

        plt.close(self.fig)


def _r(value: float, digits: int) -> float:
    """``value`` rounded for display, without a negative zero ("-0.0 kt")."""
    return round(value, digits) + 0.0


class _Mp4:
    """H.264 MP4 through imageio-ffmpeg (its ffmpeg binary comes with the pip package)."""

    def __init__(self, path: Path, size: tuple[int, int], fps: float):
        import imageio_ffmpeg

        self.gen = imageio_ffmpeg.write_frames(str(path), size, fps=fps, macro_block_size=1, quality=6,
                                               output_params=["-f", "mp4"])
        self.gen.send(None)

    def add(self, frame: np.ndarray) -> None:
        self.gen.send(np.ascontiguousarray(frame))

    def close(self) -> None:
        self.gen.close()


class _Gif:
    """Animated GIF through Pillow: each frame reduced to a 64-colour palette, all written at the end."""

    def __init__(self, path: Path, size: tuple[int, int], fps: float):
        self.path, self.fps, self.frames = path, fps, []

    def add(self, frame: np.ndarray) -> None:
        from PIL import Image

        self.frames.append(Image.fromarray(frame).quantize(colors=64))

    def close(self) -> None:
        first, *rest = self.frames
        first.save(self.path, format="GIF", save_all=True, append_images=rest, loop=0,
                   duration=max(20, int(round(1000 / self.fps))), optimize=True)


SINKS = {".mp4": _Mp4, ".gif": _Gif}


def make_animation(ds, out: Path, fps: float = 25.0, dpi: float = 100.0, speed: float = 1.0,
                   exaggeration: float = 3.0, progress=None) -> int:
    """Draw the frames of ``ds`` into ``out`` (.mp4 or .gif), written to a temporary file renamed at the end
    (no half-written animation is left); ``progress(t)`` after each frame. Returns the number of frames."""
    import os

    out = Path(out)
    times = frame_times(ds, fps, speed)
    tmp = out.with_name(out.name + ".part" + out.suffix)
    scene = Scene(ds, dpi, exaggeration)
    try:
        sink = SINKS[out.suffix.lower()](tmp, frame_size(dpi), fps)
        for t in times:
            sink.add(scene.draw(float(t)))
            if progress is not None:
                progress(float(t))
        sink.close()
        os.replace(tmp, out)
    finally:
        scene.close()
        if tmp.exists():
            tmp.unlink()
    return len(times)


def check_results(ds, path) -> str | None:
    """Why ``ds`` (read from ``path``) cannot be animated, or None."""
    missing = [name for name in NEEDED if name not in ds]
    if missing:
        return f"{path}: not a tiltwing results file (no variable {', '.join(missing)})"
    if ds.sizes.get("time", 0) < 2:
        return f"{path}: the results file holds {ds.sizes.get('time', 0)} record(s); an animation needs 2"
    for name in NEEDED:
        want = ("time", "blade") if name in ("flap", "lag") else ("time",)
        if ds[name].dims != want:
            return f"{path}: variable {name} has dimensions {ds[name].dims}, expected {want}"
    return None


def cmd_animate(args) -> int:
    """``tiltwing animate``: exit 0 with the animation written, 2 for bad input (message naming it)."""
    import xarray as xr

    from .cli import EXIT_INPUT, EXIT_INTERNAL, EXIT_OK, Progress, _debug, _fail_input, _one_line

    p = Path(args.results)
    out = Path(args.out) if args.out else p.with_suffix(".mp4")
    if out.suffix.lower() not in SINKS:
        return _fail_input(f"--out {out}: the animation is written as .mp4 or .gif, not '{out.suffix}'")
    if not out.parent.is_dir():
        return _fail_input(f"--out {out}: the folder {out.parent} does not exist")
    if not p.is_file():
        return _fail_input(f"{p}: no such results file")
    try:
        ds = xr.load_dataset(p, engine="h5netcdf")
    except Exception as e:
        return _fail_input(f"{p}: cannot read the results file: {_one_line(e)}")
    problem = check_results(ds, p)
    if problem:
        return _fail_input(problem)
    if not int(ds.attrs.get("complete", 1)):
        sys.stderr.write(f"tiltwing: note: {p} is a partial run, up to t = {float(ds.time[-1]):.2f} s\n")
    bar = None if args.quiet else Progress(float(ds.time.values[-1]))
    try:
        n = make_animation(ds, out, fps=args.fps, dpi=args.dpi, speed=args.speed, exaggeration=args.exaggeration,
                           progress=None if bar is None else (lambda t: bar(_At(t))))
    except (OSError, RuntimeError) as e:  # a full disk, a read-only folder, ffmpeg refusing the size
        sys.stderr.write(f"\ntiltwing: error: cannot write {out}: {_one_line(e)}\n")
        return EXIT_INPUT
    except Exception as e:  # values the drawing cannot use: a bug or a damaged file, said in one line
        if _debug():
            raise
        sys.stderr.write(f"\ntiltwing: internal error while drawing {out}: {_one_line(e)} "
                         f"(TILTWING_DEBUG=1 shows the traceback)\n")
        return EXIT_INTERNAL
    finally:
        if bar is not None:
            bar.close()
    w, h = frame_size(args.dpi)
    print(f"{out}: {n} frames of {w} x {h} pixels at {args.fps:g} frames/s")
    return EXIT_OK


class _At:
    """What cli.Progress reads of a simulation: its time (here the time of the frame just drawn)."""

    def __init__(self, t: float):
        self.t = t


def add_parser(sub, positive) -> None:
    """The ``animate`` subcommand's arguments (cli.parser)."""
    a = sub.add_parser("animate", help="draw the flight of a results file as an MP4 or GIF animation")
    a.add_argument("results", help="results.nc written by 'tiltwing fly'")
    a.add_argument("--out", help="animation file, .mp4 (H.264) or .gif (default: the results' name with .mp4)")
    a.add_argument("--fps", type=positive, default=25.0, help="frames per second of the video (default 25)")
    a.add_argument("--dpi", type=positive, default=100.0,
                   help="resolution: the frame is 8 x 4.5 inches at this many pixels per inch (default 100)")
    a.add_argument("--speed", type=positive, default=1.0,
                   help="simulated seconds per second of video (default 1: real time)")
    a.add_argument("--exaggeration", type=positive, default=3.0,
                   help="factor on the drawn flap and lag angles (default 3; stated on every frame)")
    a.add_argument("--quiet", action="store_true", help="no progress bar")
    a.set_defaults(fn=cmd_animate)
