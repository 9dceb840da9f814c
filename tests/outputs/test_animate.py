"""``tiltwing animate`` (issue 14, "An animation"): the packaged flight animated at low resolution through the
command line (frame count and size read back from the files), the drawn blade geometry against the joint
conventions of docs/multibody.md, the on-screen numbers against the records, and bad input refused."""

import numpy as np
import pytest
import xarray as xr

from _synthetic import synthetic
from tiltwing import animate
from tiltwing.cli import main

R = 5.0  # m, the packaged rotor radius


def test_packaged_flight_animated_to_mp4(packaged_flight, capsys):
    import imageio_ffmpeg

    nc = packaged_flight / "results.nc"
    assert main(["animate", str(nc), "--fps", "1", "--dpi", "20", "--quiet"]) == 0  # default: results.mp4
    video = packaged_flight / "results.mp4"
    n_frames, _secs = imageio_ffmpeg.count_frames_and_secs(str(video))
    assert n_frames == 31  # 0, 1, ..., 30 s at 1 frame per simulated second
    reader = imageio_ffmpeg.read_frames(str(video))
    assert next(reader)["size"] == (160, 90)  # 8 x 4.5 in at 20 dpi
    reader.close()
    assert "31 frames of 160 x 90 pixels" in capsys.readouterr().out
    assert sorted(p.name for p in packaged_flight.iterdir() if ".part" in p.name) == []


def _state(delta=0.0, psi=0.0, beta=0.0, zeta=0.0):
    return dict(delta=delta, psi=psi, beta=np.full(4, beta), zeta=np.full(4, zeta))


def test_blade_tips_follow_the_joint_conventions():
    g = dict(R=R)
    tips = animate.blade_tips(_state(), g, 1.0)
    assert tips[0] == pytest.approx([-R, 0, 0], abs=1e-12)  # blade 0 aft at psi = 0
    assert tips[1] == pytest.approx([0, -R, 0], abs=1e-12)  # counter-clockwise seen from above: then right
    tips = animate.blade_tips(_state(delta=np.pi / 2), g, 1.0)
    assert tips[0] == pytest.approx([0, 0, R], abs=1e-12)  # shaft tilted forward 90 deg: aft becomes up
    beta = np.radians(2.0)
    tips = animate.blade_tips(_state(beta=beta), g, 3.0)
    assert tips[:, 2] == pytest.approx(R * np.sin(3 * beta))  # flap toward +n, exaggerated x3
    assert np.linalg.norm(tips, axis=1) == pytest.approx(np.full(4, R))
    zeta = np.radians(1.0)
    tips = animate.blade_tips(_state(zeta=zeta), g, 3.0)
    assert tips[0] == pytest.approx([-R * np.cos(3 * zeta), R * np.sin(3 * zeta), 0])  # lag: back, to +Y


def test_frame_shows_the_records(layout):
    ds = synthetic(layout, dt=0.02)
    scene = animate.Scene(ds, dpi=20, exaggeration=3.0)
    try:
        frame = scene.draw(1.5)
        text = scene.info.get_text()
    finally:
        scene.close()
    assert frame.shape == (90, 160, 3) and frame.dtype == np.uint8
    assert "climb" in text  # phase 1 from 1 s
    assert f"{5.0 * 1.5 / 0.3048:6.1f} ft" in text  # altitude 5 t m
    assert f"{ds.thrust.values[0] / 1e3:8.2f} kN" in text


def test_synthetic_gif_progress_and_no_partial_file(layout, tmp_path):
    from PIL import Image

    ds = synthetic(layout, dt=0.02)
    seen = []
    n = animate.make_animation(ds, tmp_path / "a.gif", fps=2, dpi=16, progress=seen.append)
    assert n == len(seen) == 9 and seen[-1] == pytest.approx(4.0)
    assert [p.name for p in tmp_path.iterdir()] == ["a.gif"]
    with Image.open(tmp_path / "a.gif") as im:
        assert (im.n_frames, im.size) == (9, animate.frame_size(16)) == (9, (128, 72))


@pytest.fixture(scope="module")
def small_results(layout, tmp_path_factory):
    d = tmp_path_factory.mktemp("anim")
    synthetic(layout, dt=0.05).to_netcdf(d / "results.nc", engine="h5netcdf")
    xr.Dataset({"foo": ("t", np.arange(3.0))}).to_netcdf(d / "foreign.nc", engine="h5netcdf")
    synthetic(layout, dt=0.05).isel(time=slice(0, 1)).to_netcdf(d / "one.nc", engine="h5netcdf")
    flat = synthetic(layout, dt=0.05)
    flat = flat.drop_vars("flap").assign(flap=("time", flat.flap.values[:, 0]))
    flat.to_netcdf(d / "flat.nc", engine="h5netcdf")
    return d


@pytest.mark.parametrize("args, says", [
    (["{d}/results.nc", "--out", "{d}/a.avi"], "--out {d}/a.avi: the animation is written as .mp4 or .gif"),
    (["{d}/missing.nc"], "{d}/missing.nc: no such results file"),
    (["{d}/foreign.nc"], "not a tiltwing results file (no variable x, altitude"),
    (["{d}/one.nc"], "holds 1 record(s); an animation needs 2"),
    (["{d}/flat.nc"], "variable flap has dimensions ('time',), expected ('time', 'blade')"),
    (["{d}/results.nc", "--out", "{d}/nowhere/a.gif"], "the folder {d}/nowhere does not exist"),
])
def test_bad_input_refused_with_exit_2(small_results, capsys, args, says):
    d = str(small_results)
    assert main(["animate", *[a.format(d=d) for a in args], "--quiet"]) == 2
    err = capsys.readouterr().err
    assert says.format(d=d) in err and "Traceback" not in err


@pytest.mark.parametrize("option", ["--fps", "--dpi", "--speed", "--exaggeration"])
def test_non_positive_options_refused(small_results, capsys, option):
    with pytest.raises(SystemExit) as e:
        main(["animate", str(small_results / "results.nc"), option, "0"])
    assert e.value.code == 2 and option in capsys.readouterr().err
