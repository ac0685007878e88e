"""Renderer.check_frame and `sightline check --frame`: frames made "elsewhere" (the engine's own,
rewritten as other renderers store them: window and reversed depth, ray distance, millimetre PNGs
written by OpenCV, .npy files) agree, and corrupted ones are counted to the pixel."""

import json
import subprocess

import numpy as np
import pytest

import sightline
from conftest import DEFAULT_SCENE, SOURCE_DIR, shared_mesh

NO_HIT = np.iinfo(np.uint32).max


def scene_camera(scene, width, height):
    """The scene's first camera at another image size, as `--width` and `--height` make it."""
    c = next(iter(scene.cameras.values()))
    return sightline.Camera(c.eye, c.target, c.up, c.fov_y_deg, width, height, c.near, c.far)


@pytest.fixture(scope="module")
def view(default_renderer):
    camera = scene_camera(default_renderer.scene, 240, 180)
    frame = default_renderer.render(camera, "zbuffer")
    return camera, np.array(frame.depth), np.array(frame.id)


def window_depth(z, near, far):
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(np.isfinite(z), far * (z - near) / (z * (far - near)), 1.0)


def ray_distance(camera, z):
    k = camera.K
    half = 0.5 if camera.pixel_centers == "half" else 0.0
    v, u = np.mgrid[0:camera.height, 0:camera.width].astype(np.float64)
    a, b = (u + half - k[0, 2]) / k[0, 0], (v + half - k[1, 2]) / k[1, 1]
    return z * np.sqrt(1 + a * a + b * b)


def test_the_engines_own_frame_agrees_in_every_form(default_renderer, view):
    camera, z, ids = view
    for report in (default_renderer.check_frame(camera, depth=z, id=ids),
                   default_renderer.check_frame(camera, depth=z),
                   default_renderer.check_frame(camera, id=ids),
                   default_renderer.check_frame(camera, depth=window_depth(z, 0.01, 500).astype(np.float32),
                                                depth_kind="window", near=0.01, far=500),
                   default_renderer.check_frame(camera, depth=ray_distance(camera, z).astype(np.float32),
                                                depth_kind="distance")):
        assert report.wrong_pixels == 0, report.listed[:3]
        assert sum(report.counts.values()) == camera.width * camera.height
        assert report.classes.shape == (camera.height, camera.width) and report.classes.dtype == np.uint8
        assert report.counts["agree"] == int(np.count_nonzero(report.classes == sightline.PixelClass.agree.value))
        assert report.reference["corrected"] <= report.reference["decided"] == report.reference["near_edge"] + report.reference["near_tie"]


def test_corruptions_are_counted_to_the_pixel(default_renderer, view):
    camera, z, ids = view
    ys, xs = np.nonzero(ids != NO_HIT)
    y0, x0 = int(np.median(ys)), int(np.median(xs))
    # A depth offset of 1% on a region: every covered pixel of it is `depth`, nothing else is wrong.
    bad = z.copy()
    region = (slice(y0 - 4, y0 + 4), slice(x0 - 4, x0 + 4))
    bad[region] *= 1.01
    report = default_renderer.check_frame(camera, depth=bad, id=ids)
    covered = int(np.count_nonzero(ids[region] != NO_HIT))
    assert covered > 0
    assert report.counts["depth"] == covered and report.wrong_pixels == covered
    assert set(np.unique(report.classes[region])) <= {sightline.PixelClass.depth.value, sightline.PixelClass.agree.value}
    assert report.listed[0].cls == "depth" and report.listed[0].frame_id == report.listed[0].reference_id
    # Upside down: named as such.
    flipped = default_renderer.check_frame(camera, depth=z[::-1], id=ids[::-1])
    assert flipped.wrong_pixels > 0 and "flipped vertically" in flipped.diagnosis


def test_bad_frames_are_refused_naming_the_problem(default_renderer, view):
    camera, z, ids = view
    with pytest.raises(sightline.InvalidArgumentError, match="shape"):
        default_renderer.check_frame(camera, depth=z[:10])
    with pytest.raises(sightline.InvalidArgumentError, match="NaN depth"):
        nan = z.copy()
        nan[5, 6] = np.nan
        default_renderer.check_frame(camera, depth=nan)
    with pytest.raises(sightline.InvalidArgumentError, match="holds id"):
        beyond = ids.copy()
        beyond[3, 3] = 10_000_000
        default_renderer.check_frame(camera, id=beyond)
    with pytest.raises(sightline.InvalidArgumentError, match="neither depth nor ids"):
        default_renderer.check_frame(camera)
    with pytest.raises(sightline.InvalidArgumentError, match="depth_kind"):
        default_renderer.check_frame(camera, depth=z, depth_kind="linear")
    with pytest.raises(sightline.InvalidArgumentError, match="near and far"):
        default_renderer.check_frame(camera, depth=z, depth_kind="reversed")
    # Arguments that would change nothing, or silently break the check, are refused too.
    with pytest.raises(sightline.InvalidArgumentError, match="z depth has no clip planes"):
        default_renderer.check_frame(camera, depth=z, near=0.1, far=10.0)
    with pytest.raises(sightline.InvalidArgumentError, match="no-hit depth is NaN"):
        default_renderer.check_frame(camera, depth=z, no_hit_depth=float("nan"))
    with pytest.raises(sightline.InvalidArgumentError, match="edge tolerance must be a distance in pixels from 0 to 16384"):
        default_renderer.check_frame(camera, depth=z, edge_px=1e30)
    # Unsigned arguments out of range name themselves (pybind's TypeError listed the signature).
    for key, value in (("no_hit_id", -1), ("no_hit_id", 2**32), ("id_offset", -1), ("max_listed", -1)):
        with pytest.raises(sightline.InvalidArgumentError, match=f"^{key}: expected an int in 0..4294967295, got {value}$"):
            default_renderer.check_frame(camera, id=ids, **{key: value})
    with pytest.raises(sightline.InvalidArgumentError, match="^max_listed: expected an int, got float$"):
        default_renderer.check_frame(camera, id=ids, max_listed=1.5)
    assert default_renderer.check_frame(camera, id=ids, no_hit_id=np.uint32(NO_HIT), max_listed=np.int64(3)).wrong_pixels == 0


def test_integer_depth_arrays_are_read_as_the_command_reads_integer_images(default_renderer, view):
    camera, z, _ = view
    millimetres = np.where(np.isfinite(z), np.round(z * 1000), 0).astype(np.uint16)
    # One stored unit of precision, as `check --frame depth.png --depth-scale 0.001` takes it.
    assert default_renderer.check_frame(camera, depth=millimetres, depth_scale=0.001).wrong_pixels == 0
    with pytest.raises(sightline.InvalidArgumentError, match="integer depth needs depth_scale"):
        default_renderer.check_frame(camera, depth=millimetres)
    window = np.round(window_depth(z, 0.01, 500) * (2**24 - 1)).astype(np.uint32)
    assert default_renderer.check_frame(camera, depth=window, depth_kind="window", near=0.01, far=500,
                                        depth_bits=24).wrong_pixels == 0
    with pytest.raises(sightline.InvalidArgumentError, match="integer window depth needs depth_bits"):
        default_renderer.check_frame(camera, depth=window, depth_kind="window", near=0.01, far=500)
    # Bits on float depth would loosen its precision to a whole unit: a depth 10% off passed.
    with pytest.raises(sightline.InvalidArgumentError, match="depth bits 16 say the z depth holds integers"):
        default_renderer.check_frame(camera, depth=(z * 1.1).astype(np.float32), depth_bits=16)
    with pytest.raises(sightline.InvalidArgumentError, match="float16"):
        default_renderer.check_frame(camera, depth=z.astype(np.float16))


def test_the_command_refuses_exr_depth_that_is_not_float32_and_names_the_channels_it_found(command, tmp_path, default_renderer):
    from exr import write_exr
    camera = scene_camera(default_renderer.scene, 16, 12)
    z = np.array(default_renderer.render(camera, "zbuffer").depth)
    cases = {"half.exr": ({"Z": z.astype(np.float16)}, "'Z' channel is half, not float32"),
             "uint.exr": ({"Z": np.where(np.isfinite(z), z * 1000, 0).astype(np.uint32)}, "'Z' channel is uint32, not float32"),
             "layers.exr": ({"depth.Z": z.astype(np.float32), "obj.id": np.zeros(z.shape, np.uint32)},
                            "none of the channels R, G, B, Z and id (it has depth.Z, obj.id)")}
    float_frame = tmp_path / "float.exr"
    write_exr(float_frame, {"Z": z.astype(np.float32)})
    ok = run(command, "check", DEFAULT_SCENE, "--width", "16", "--height", "12", "--frame", float_frame)
    assert ok.returncode == 0, ok.stdout + ok.stderr  # the writer's own file is read
    for name, (channels, message) in cases.items():
        write_exr(tmp_path / name, channels)
        r = run(command, "check", DEFAULT_SCENE, "--width", "16", "--height", "12", "--frame", tmp_path / name)
        assert r.returncode == 1 and message in r.stderr, r.stderr


@pytest.mark.parametrize("centers", ["integer", "half"])
def test_calibrated_views_of_a_scan_agree(centers):
    scene = sightline.Scene.load(shared_mesh("objects/stanford_bunny.ply"))
    renderer = sightline.Renderer(scene)
    framed = sightline.Camera.framing(scene, 320, 240)
    k = framed.K.copy()
    k[0, 0] *= 1.07
    k[0, 2] += 19.0 + (0.5 if centers == "half" else 0.0)
    k[1, 2] -= 11.0 + (0.5 if centers == "half" else 0.0)
    camera = sightline.Camera.from_intrinsics(k, framed.world_to_camera, 320, 240, framed.near, framed.far,
                                              pixel_centers=centers)
    for method in ("zbuffer", "raycast"):
        frame = renderer.render(camera, method)
        z, ids = np.array(frame.depth), np.array(frame.id)
        assert renderer.check_frame(camera, depth=z, id=ids).wrong_pixels == 0
        assert renderer.check_frame(camera, depth=ray_distance(camera, z), depth_kind="distance").wrong_pixels == 0


def run(command, *args):
    return subprocess.run([str(command), *map(str, args)], capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)


def test_the_command_checks_exr_npy_and_millimetre_png_frames(command, tmp_path):
    cv2 = pytest.importorskip("cv2", reason="python3-opencv writes the 16-bit PNG")
    scene, size = DEFAULT_SCENE, ("--width", 200, "--height", 150)
    assert run(command, "render", scene, "--aov", tmp_path / "f.exr", *size).returncode == 0
    good = run(command, "check", scene, "--frame", tmp_path / "f.exr", *size)
    assert good.returncode == 0, good.stdout + good.stderr
    assert "depth 0, coverage 0, error 0" in good.stdout

    renderer = sightline.Renderer(sightline.Scene.load(scene))
    camera = scene_camera(renderer.scene, 200, 150)
    z = np.array(renderer.render(camera, "zbuffer").depth)
    millimetres = np.where(np.isfinite(z), np.round(z * 1000), 0).astype(np.uint16)
    assert cv2.imwrite(str(tmp_path / "mm.png"), millimetres)
    png = run(command, "check", scene, "--frame", tmp_path / "mm.png", "--depth-scale", 0.001, *size)
    assert png.returncode == 0, png.stdout + png.stderr
    unscaled = run(command, "check", scene, "--frame", tmp_path / "mm.png", *size)
    assert unscaled.returncode == 1 and "mm.png" in unscaled.stderr and "--depth-scale" in unscaled.stderr

    window = window_depth(z, 0.05, 100).astype(np.float32)
    np.save(tmp_path / "window.npy", window)
    assert run(command, "check", scene, "--frame", tmp_path / "window.npy", "--depth-kind", "window", "--near", 0.05,
               "--far", 100, *size).returncode == 0
    window[40:50, 60:70] = np.where(window[40:50, 60:70] < 1, window[40:50, 60:70] * 0.999, 1.0)
    np.save(tmp_path / "broken.npy", window)
    broken = run(command, "check", scene, "--frame", tmp_path / "broken.npy", "--depth-kind", "window", "--near", 0.05,
                 "--far", 100, "--report", tmp_path / "r.json", "--diff-dir", tmp_path, *size)
    assert broken.returncode == 1
    report = json.loads((tmp_path / "r.json").read_text())
    counts = report["frames"][0]["counts"]
    moved = int(np.count_nonzero(np.isfinite(z[40:50, 60:70])))
    assert counts["depth"] == moved > 0 and counts["error"] == counts["coverage"] == 0
    assert report["frames"][0]["listed"][0]["class"] == "depth"
    assert (tmp_path / "broken_diff.png").is_file()


def test_the_command_checks_one_frame_per_camera_of_a_colmap_model(command, tmp_path):
    model = SOURCE_DIR / "tests" / "mesh" / "fixtures" / "cameras" / "colmap"
    scene = sightline.Scene.load(DEFAULT_SCENE)
    renderer = sightline.Renderer(scene)
    cameras = sightline.read_cameras(model, scene)
    for name, camera in cameras.items():
        np.save(tmp_path / (name.rsplit(".", 1)[0] + ".npy"), np.array(renderer.render(camera, "zbuffer").depth))
    good = run(command, "check", DEFAULT_SCENE, "--camera", model, "--frames", tmp_path)
    assert good.returncode == 0, good.stdout + good.stderr
    assert good.stdout.count("error 0") == len(cameras) == 3
    (tmp_path / "side.npy").unlink()
    missing = run(command, "check", DEFAULT_SCENE, "--camera", model, "--frames", tmp_path)
    assert missing.returncode == 1 and "no frame for camera 'side.jpg'" in missing.stderr


def test_cameras_of_one_base_name_find_their_frames_in_subfolders_and_never_share_one(command, tmp_path):
    # A COLMAP model of a stereo rig: left/0001.jpg and right/0001.jpg. One frame for both was
    # checked twice, once against the wrong view; their difference images overwrote each other.
    model = tmp_path / "rig"
    model.mkdir()
    (model / "cameras.txt").write_text("1 PINHOLE 32 24 30 30 16 12\n")
    (model / "images.txt").write_text("1 1 0 0 0 -0.3 -0.5 5 1 left/0001.jpg\n\n"
                                      "2 0.92387953 0 0.38268343 0 0.3 -0.5 5 1 right/0001.jpg\n\n")
    scene = sightline.Scene.load(DEFAULT_SCENE)
    renderer = sightline.Renderer(scene)
    cameras = sightline.read_cameras(model, scene)
    frames = tmp_path / "frames"
    for name, camera in cameras.items():
        (frames / name).parent.mkdir(parents=True, exist_ok=True)
        np.save(frames / (name.rsplit(".", 1)[0] + ".npy"), np.array(renderer.render(camera, "zbuffer").depth))
    good = run(command, "check", DEFAULT_SCENE, "--camera", model, "--frames", frames, "--diff-dir", tmp_path / "diff")
    assert good.returncode == 0, good.stdout + good.stderr
    assert sorted(p.name for p in (tmp_path / "diff").iterdir()) == ["left_0001_diff.png", "right_0001_diff.png"]
    flat = tmp_path / "flat"
    flat.mkdir()
    (frames / "left" / "0001.npy").rename(flat / "0001.npy")
    shared = run(command, "check", DEFAULT_SCENE, "--camera", model, "--frames", flat)
    assert shared.returncode == 1
    assert "cameras 'left/0001.jpg' and 'right/0001.jpg' both find this frame" in shared.stderr, shared.stderr
    views = run(command, "check", DEFAULT_SCENE, "--camera", model, "--diff-dir", tmp_path / "views")
    assert views.returncode == 0, views.stdout + views.stderr
    assert sorted(p.name for p in (tmp_path / "views").iterdir()) == ["left_0001_zbuffer.png", "right_0001_zbuffer.png"]


def quad_grid_obj(start, side=6):
    """Planar quads on a tilted plane, each written from corner `start` on: starts 0 and 1 split
    every quad along opposite diagonals."""
    lines = []
    for j in range(side + 1):
        for i in range(side + 1):
            x, y = i + 0.2 * ((i * 7 + j * 3) % 5 - 2) * (0 < i < side), j + 0.1 * ((i * 2 + j * 5) % 7 - 3) * (0 < j < side)
            lines.append(f"v {x} {y} {0.3 * x - 0.2 * y}")
    at = lambda i, j: j * (side + 1) + i + 1  # noqa: E731
    for j in range(side):
        for i in range(side):
            corners = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]
            lines.append("f " + " ".join(str(corners[(start + k) % 4]) for k in range(4)))
    return "\n".join(lines) + "\n"


def test_face_id_frames_from_a_renderer_that_split_the_quads_its_own_way(tmp_path):
    (tmp_path / "ours.obj").write_text(quad_grid_obj(0))
    (tmp_path / "theirs.obj").write_text(quad_grid_obj(1))
    ours = sightline.Renderer(sightline.Scene.load(tmp_path / "ours.obj"))
    theirs = sightline.Renderer(sightline.Scene.load(tmp_path / "theirs.obj"))
    assert ours.scene.face_count == 36 and ours.scene.triangle_count == 72
    assert list(ours.scene.triangle_face[:4]) == [0, 0, 1, 1]
    assert all(m.gltf_node == m.gltf_mesh == m.gltf_primitive == -1 for m in ours.scene.meshes)
    camera = sightline.Camera.framing(ours.scene, 200, 150)
    ids = np.array(theirs.render(camera, "zbuffer").id)
    faces = np.where(ids == NO_HIT, NO_HIT, theirs.scene.triangle_face[np.minimum(ids, 71)]).astype(np.uint32)
    good = ours.check_frame(camera, id=faces, ids="face")
    assert good.counts["error"] == good.counts["coverage"] == 0
    as_triangles = ours.check_frame(camera, id=faces)
    assert as_triangles.counts["error"] > 0.9 * np.count_nonzero(ids != NO_HIT)
    with pytest.raises(sightline.InvalidArgumentError, match="ids"):
        ours.check_frame(camera, id=faces, ids="polygon")


def test_the_command_reads_face_ids(command, tmp_path):
    (tmp_path / "quads.obj").write_text(quad_grid_obj(0))
    scene, size = tmp_path / "quads.obj", ("--width", 120, "--height", 90)
    assert run(command, "render", scene, "--aov", tmp_path / "f.exr", *size).returncode == 0
    assert run(command, "check", scene, "--frame", tmp_path / "f.exr", "--ids", "triangle", *size).returncode == 0
    # The frame's ids are triangles 0..71; read as faces, those past face 35 name no face.
    as_faces = run(command, "check", scene, "--frame", tmp_path / "f.exr", "--ids", "face", *size)
    assert as_faces.returncode == 1 and "the scene's faces are ids 0..35" in as_faces.stderr, as_faces.stderr
