"""sightline.Camera (python/bind_camera.cpp): look-at cameras, OpenCV intrinsics and extrinsics
(checked against a projection computed here in numpy), framing, validation, pickling."""

import pathlib
import pickle

import numpy as np
import pytest

import sightline


def rotation(yaw_deg, pitch_deg):
    """World-to-camera rotation of an OpenCV camera (+X right, +Y down, +Z forward)."""
    a, b = np.radians(yaw_deg), np.radians(pitch_deg)
    yaw = np.array([[np.cos(a), 0, -np.sin(a)], [0, 1, 0], [np.sin(a), 0, np.cos(a)]])
    pitch = np.array([[1, 0, 0], [0, np.cos(b), -np.sin(b)], [0, np.sin(b), np.cos(b)]])
    return pitch @ yaw


def test_constructor_keeps_every_value_and_has_the_engines_defaults():
    c = sightline.Camera((1, 2, 3), (0, 0, 0))
    np.testing.assert_array_equal(c.eye, [1, 2, 3])
    np.testing.assert_array_equal(c.up, [0, 1, 0])
    assert (c.fov_y_deg, c.width, c.height, c.near, c.far) == (45.0, 1024, 768, 0.01, 100.0)
    d = sightline.Camera(np.array([1.0, 2, 3]), [0, 0, 0], (0, 0, 1), 30.0, 64, 48, 0.5, 9.0)
    assert (d.fov_y_deg, d.width, d.height, d.near, d.far) == (30.0, 64, 48, 0.5, 9.0)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"target": (1, 2, 3)}, "eye equals target"),
        ({"up": (1, 2, 3)}, "parallel"),
        ({"fov_y_deg": 180.0}, "fov_y_deg must be in"),
        ({"near": 0.0}, "near must be > 0"),
        ({"far": 0.001}, "far must be > near"),
        ({"width": 0}, "image size 0x768"),
        ({"eye": (np.nan, 0, 0)}, "finite"),
    ],
)
def test_a_camera_that_cannot_make_an_image_is_a_value_error(kwargs, message):
    args = {"eye": (1, 2, 3), "target": (0, 0, 0)} | kwargs
    with pytest.raises(ValueError, match=f"^camera: .*{message}"):
        sightline.Camera(**args)


def test_wrong_vector_shapes_are_value_errors_naming_the_argument():
    with pytest.raises(ValueError, match=r"^eye: expected 3 values \(shape \[3\]\), got shape \(2,\)$"):
        sightline.Camera((1, 2), (0, 0, 0))
    with pytest.raises(ValueError, match=r"^target: expected real numbers \(a float or integer dtype\), got <U1$"):
        sightline.Camera((1, 2, 3), ("a", "b", "c"))


def test_equality_repr_and_pickle_round_trip():
    c = sightline.Camera((1.5, 2, 3), (0, 0.25, 0), (0, 1, 0), 40.0, 320, 200, 0.1, 50.0)
    assert c == sightline.Camera((1.5, 2, 3), (0, 0.25, 0), (0, 1, 0), 40.0, 320, 200, 0.1, 50.0)
    assert c != sightline.Camera((1.5, 2, 3), (0, 0.25, 0), (0, 1, 0), 40.0, 321, 200, 0.1, 50.0)
    assert eval(repr(c), {"sightline": sightline}) == c
    assert pickle.loads(pickle.dumps(c)) == c


def test_intrinsics_project_points_onto_the_pixels_the_renderer_draws_them_at():
    # A large tilted triangle; OpenCV's projection of points computed here must land on pixels
    # showing that triangle at the points' camera-space depth.
    width, height, f = 200, 150, 180.0
    k = np.array([[f, 0, (width - 1) / 2], [0, f, (height - 1) / 2], [0, 0, 1]])
    r = rotation(20.0, -10.0)
    eye = np.array([0.3, -0.2, -6.0])
    extrinsic = np.eye(4)
    extrinsic[:3, :3] = r
    extrinsic[:3, 3] = -r @ eye
    camera = sightline.Camera.from_intrinsics(k, extrinsic, width, height, 0.5, 50.0)
    normal, offset = np.array([0.1, 0.2, 1.0]), 0.5  # the plane n . p = offset
    vertices = np.array([[-40, -40, 0], [40, -40, 0], [0, 40, 0]], dtype=np.float64)
    vertices[:, 2] = (offset - vertices[:, :2] @ normal[:2]) / normal[2]
    scene = sightline.Scene.from_arrays(vertices, [[0, 1, 2]])
    frame = sightline.Renderer(scene).render(camera, "raycast")
    rng = np.random.default_rng(7)
    for x, y in zip(rng.integers(0, width, 20), rng.integers(0, height, 20)):
        ray = r.T @ np.linalg.solve(k, [x, y, 1.0])  # world direction through pixel centre (x, y)
        t = (offset - normal @ eye) / (normal @ ray)
        point = eye + t * ray
        depth = (r @ (point - eye))[2]  # camera-space z = linear view depth
        assert frame.id[y, x] == 0
        assert frame.depth[y, x] == pytest.approx(depth, rel=1e-6)


def test_intrinsics_are_the_inverse_of_from_intrinsics():
    c = sightline.Camera((2.0, 1.0, 4.0), (0.1, 0.2, 0.3), (0, 1, 0), 50.0, 320, 240, 0.2, 30.0)
    k, extrinsic = c.intrinsics()
    assert k.shape == (3, 3) and extrinsic.shape == (4, 4)
    assert k[0, 2] == pytest.approx((320 - 1) / 2) and k[1, 2] == pytest.approx((240 - 1) / 2)
    np.testing.assert_allclose(extrinsic[3], [0, 0, 0, 1])
    back = sightline.Camera.from_intrinsics(k, extrinsic, 320, 240, 0.2, 30.0)
    np.testing.assert_allclose(back.eye, c.eye, atol=1e-12)
    forward = lambda cam: (cam.target - cam.eye) / np.linalg.norm(cam.target - cam.eye)  # noqa: E731
    np.testing.assert_allclose(forward(back), forward(c), atol=1e-12)
    assert back.fov_y_deg == pytest.approx(50.0)


def test_intrinsics_that_are_not_a_pinhole_are_value_errors_saying_why():
    k = np.array([[100.0, 0, 31.5], [0, 100.0, 23.5], [0, 0, 1]])
    with pytest.raises(ValueError, match="^intrinsics: K has a skew of 2"):
        sightline.Camera.from_intrinsics(k + [[0, 2, 0], [0, 0, 0], [0, 0, 0]], np.eye(4), 64, 48, 0.1, 10)
    with pytest.raises(ValueError, match="^intrinsics: fx and fy must be > 0"):
        sightline.Camera.from_intrinsics(k * [[1, 1, 1], [1, -1, 1], [1, 1, 1]], np.eye(4), 64, 48, 0.1, 10)
    with pytest.raises(ValueError, match="^intrinsics: .*reflection"):
        sightline.Camera.from_intrinsics(k, np.diag([1.0, 1, -1, 1]), 64, 48, 0.1, 10)
    with pytest.raises(ValueError, match=r"^K: expected an array of shape \[3, 3\], got shape \(2, 2\)$"):
        sightline.Camera.from_intrinsics(np.eye(2), np.eye(4), 64, 48, 0.1, 10)
    with pytest.raises(ValueError, match='^pixel_centers: expected "integer" or "half", got "middle"'):
        sightline.Camera.from_intrinsics(k, np.eye(4), 64, 48, 0.1, 10, pixel_centers="middle")
    with pytest.raises(ValueError, match="^world_to_camera: given twice"):
        sightline.Camera.from_intrinsics(k, np.eye(4), 64, 48, 0.1, 10, extrinsic=np.eye(4))


def test_a_calibrated_k_round_trips_in_its_own_convention():
    k = np.array([[869.1168824543141, 0, 330.0], [0, 870.8551162192227, 228.25], [0, 0, 1]])
    pose = np.eye(4)
    pose[:3, :3] = rotation(12.0, -30.0)
    pose[:3, 3] = [0.5, -1.0, 4.0]
    for centers in ("integer", "half"):
        camera = sightline.Camera.from_intrinsics(k, pose, 640, 480, 0.1, 100.0, pixel_centers=centers)
        assert camera.calibrated and camera.pixel_centers == centers
        np.testing.assert_array_equal(camera.K, k)
        np.testing.assert_allclose(camera.world_to_camera, pose, atol=1e-12)
        assert pickle.loads(pickle.dumps(camera)) == camera
    # The keyword `extrinsic` is the older name of world_to_camera.
    assert sightline.Camera.from_intrinsics(k, extrinsic=pose, width=640, height=480, near=0.1, far=100.0) == (
        sightline.Camera.from_intrinsics(k, pose, 640, 480, 0.1, 100.0)
    )


def test_from_pose_takes_the_opengl_axes_and_camera_to_world_gives_them_back():
    k = np.array([[500.0, 0, 320.0], [0, 505.0, 240.0], [0, 0, 1]])
    c2w = np.eye(4)
    c2w[:3, :3] = rotation(-25.0, 40.0)
    c2w[:3, 3] = [1.0, 2.0, 3.0]
    camera = sightline.Camera.from_pose(c2w, k, 640, 480, 0.1, 100.0)
    assert camera.pixel_centers == "half"
    np.testing.assert_allclose(camera.camera_to_world, c2w, atol=1e-12)
    # OpenGL looks down -z: the forward direction is minus the pose's third column.
    forward = (camera.target - camera.eye) / np.linalg.norm(camera.target - camera.eye)
    np.testing.assert_allclose(forward, -c2w[:3, 2], atol=1e-12)
    flip = np.diag([1.0, -1.0, -1.0])
    np.testing.assert_allclose(camera.world_to_camera[:3, :3], flip @ c2w[:3, :3].T, atol=1e-12)


def test_framing_sees_every_vertex_of_the_scene(default_scene):
    camera = sightline.Camera.framing(default_scene, 320, 180)
    k, extrinsic = camera.intrinsics()
    p = default_scene.vertices @ extrinsic[:3, :3].T + extrinsic[:3, 3]
    u, v = (p @ k.T)[:, :2].T / p[:, 2]
    assert np.all((u >= -0.5) & (u <= 320 - 0.5) & (v >= -0.5) & (v <= 180 - 0.5))
    assert np.all((p[:, 2] >= camera.near) & (p[:, 2] <= camera.far))


CAMERA_FIXTURES = pathlib.Path(__file__).resolve().parents[1] / "mesh" / "fixtures" / "cameras"


def test_read_cameras_names_every_camera_and_fits_clip_planes_to_the_scene(default_scene):
    cameras = sightline.read_cameras(CAMERA_FIXTURES / "colmap", scene=default_scene)
    assert list(cameras) == ["front.jpg", "side.jpg", "top.png"]
    front = cameras["front.jpg"]
    assert front.calibrated and front.pixel_centers == "half" and (front.width, front.height) == (640, 480)
    np.testing.assert_array_equal(front.K, [[520.5, 0, 320.5], [0, 515.25, 240.75], [0, 0, 1]])
    assert 0 < front.near < front.far
    frames = sightline.Renderer(default_scene).render(front, "zbuffer")
    assert (frames.id != sightline.NO_HIT).sum() > 0
    fixed = sightline.read_cameras(CAMERA_FIXTURES / "colmap", near=0.5, far=20.0)
    assert (fixed["side.jpg"].near, fixed["side.jpg"].far) == (0.5, 20.0)


def test_read_cameras_errors_name_the_file_and_what_is_missing():
    with pytest.raises(ValueError, match="give scene= .* or near= and far="):
        sightline.read_cameras(CAMERA_FIXTURES / "colmap")
    with pytest.raises(sightline.FileFormatError, match=r"images\.txt: image 'a\.jpg'.*lens distortion"):
        sightline.read_cameras(CAMERA_FIXTURES / "bad" / "colmap_distorted", near=0.1, far=10.0)
    with pytest.raises(sightline.FileIoError):
        sightline.read_cameras(CAMERA_FIXTURES / "no_such_model", near=0.1, far=10.0)


def test_an_orthographic_camera_has_a_pixel_size_a_pose_and_no_k(default_scene):
    c = sightline.Camera.orthographic((1.0, 2.0, 5.0), (1.0, 2.0, 0.0), pixel_size=0.5, width=8, height=6, near=0.1, far=10.0)
    assert c.pixel_size == 0.5 and sightline.Camera((0, 0, 5), (0, 0, 0)).pixel_size is None
    np.testing.assert_array_equal(c.project(np.array([[2.5, 2.5, 3.0], [2.5, 2.5, -40.0]])), [[6.5, 1.5], [6.5, 1.5]])
    np.testing.assert_array_equal(c.camera_to_world[:3, 3], [1.0, 2.0, 5.0])
    with pytest.raises(ValueError, match="orthographic camera has no K"):
        c.K
    assert pickle.loads(pickle.dumps(c)) == c
    with pytest.raises(ValueError, match="pixel_size must be a positive finite number"):
        sightline.Camera.orthographic((0, 0, 5), (0, 0, 0), pixel_size=0.0)
    renderer = sightline.Renderer(default_scene)
    main = default_scene.cameras["main"]
    ortho = sightline.Camera.orthographic(main.eye, main.target, main.up, pixel_size=0.02, width=96, height=54,
                                          near=main.near, far=main.far)
    frame = renderer.render(ortho, "raycast")
    assert (frame.id != sightline.NO_HIT).sum() > 100
    zbuffer = renderer.render(ortho, "zbuffer")
    assert (zbuffer.id == frame.id).mean() > 0.97
    assert renderer.check(ortho, ["zbuffer", "bsp", "depthsort", "scanline", "warnock"]).error_pixels == 0
    for method in ("depthsort", "scanline", "warnock"):
        assert (renderer.render(ortho, method).id == zbuffer.id).all(), method
    # A frame of parallel rays made elsewhere: linear depth, or glOrtho's affine window depth.
    z, ids = np.array(zbuffer.depth), np.array(zbuffer.id)
    assert renderer.check_frame(ortho, depth=z, id=ids).wrong_pixels == 0
    window = np.where(np.isfinite(z), (z - main.near) / (main.far - main.near), 1.0).astype(np.float32)
    assert renderer.check_frame(ortho, depth=window, depth_kind="window", near=main.near, far=main.far).wrong_pixels == 0
    assert renderer.check_frame(ortho, depth=z * 1.01, id=ids).wrong_pixels > 100
    # Exact visibility: areas, but no solid angle for parallel rays.
    exact = renderer.visible_faces([ortho], mode="exact")
    assert (exact >= renderer.visible_faces([ortho])).all() and exact.sum() > 0
    with pytest.raises(ValueError, match="parallel rays span no solid angle"):
        renderer.visible_faces([ortho], mode="exact", per_view=True, solid_angle=True)
