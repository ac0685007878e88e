"""Calibrated cameras against OpenCV's own projection (python3-opencv, used only here): for random
K (fx != fy, principal point up to 10% off centre) in both pixel-centre conventions, every covered
pixel of the z-buffer and the ray caster, back-projected with cv2.undistortPoints, meets its
triangle's plane at the frame's depth and inside the triangle; Camera.project is cv2.projectPoints."""

import numpy as np
import pytest

import sightline
from conftest import shared_mesh

cv2 = pytest.importorskip("cv2", reason="python3-opencv is the oracle of these tests")

WIDTH, HEIGHT = 160, 120


def random_calibrated_camera(scene, rng, centers):
    """A look-at camera framing the scene, its K made non-square and off-centre."""
    framed = sightline.Camera.framing(scene, WIDTH, HEIGHT, fov_y_deg=float(rng.uniform(35, 60)))
    k = framed.K.copy()
    k[0, 0] *= rng.uniform(0.9, 1.1)
    k[1, 1] *= rng.uniform(0.9, 1.1)
    k[0, 2] += rng.uniform(-0.1, 0.1) * WIDTH + (0.5 if centers == "half" else 0.0)
    k[1, 2] += rng.uniform(-0.1, 0.1) * HEIGHT + (0.5 if centers == "half" else 0.0)
    return sightline.Camera.from_intrinsics(k, framed.world_to_camera, WIDTH, HEIGHT, framed.near, framed.far,
                                            pixel_centers=centers)


def pixel_centres(camera, xs, ys):
    """The (u, v) of pixel centres in the camera's convention, as OpenCV's K expects them."""
    half = 0.5 if camera.pixel_centers == "half" else 0.0
    return np.stack([xs + half, ys + half], axis=1).astype(np.float64)


def check_frame_against_opencv(scene, camera, frame):
    ys, xs = np.nonzero(frame.id != np.iinfo(np.uint32).max)
    assert len(xs) > 100, "the view should see the scene"
    uv = pixel_centres(camera, xs, ys)
    # OpenCV's inverse of K (no distortion): normalized camera coordinates of each pixel centre.
    normalized = cv2.undistortPoints(uv.reshape(-1, 1, 2), camera.K, None).reshape(-1, 2)
    rays_camera = np.concatenate([normalized, np.ones((len(xs), 1))], axis=1)
    r, t = camera.world_to_camera[:3, :3], camera.world_to_camera[:3, 3]
    eye = -r.T @ t
    rays = rays_camera @ r  # world directions with camera-space z = 1
    tri = scene.triangles[frame.id[ys, xs]]
    a, b, c = (scene.vertices[tri[:, i]] for i in range(3))
    n = np.cross(b - a, c - a)
    depth = np.einsum("ij,ij->i", n, a - eye) / np.einsum("ij,ij->i", n, rays)
    np.testing.assert_allclose(frame.depth[ys, xs], depth, rtol=2e-5)
    # The hit lies inside its triangle, seen on the image: the pixel centre against the projected
    # triangle's edges, with the rasterizer's 1/256-pixel snapping and float32 slack.
    corners = [camera.project(v) for v in (a, b, c)]
    tolerance = 0.02
    inside = np.ones(len(xs), dtype=bool)
    for i in range(3):
        p, q, o = corners[i], corners[(i + 1) % 3], corners[(i + 2) % 3]
        edge = q - p
        side = lambda s: edge[:, 0] * (s[:, 1] - p[:, 1]) - edge[:, 1] * (s[:, 0] - p[:, 0])  # noqa: E731
        orientation = np.sign(side(o))
        distance = orientation * side(uv) / np.maximum(np.linalg.norm(edge, axis=1), 1e-300)
        inside &= distance >= -tolerance
    assert inside.all(), f"{(~inside).sum()} of {len(xs)} pixels lie outside their triangle"


@pytest.mark.parametrize("mesh", ["objects/stanford_bunny.ply", "objects/suzanne.ply", "data"])
def test_every_covered_pixel_lands_on_its_triangle_for_random_calibrated_cameras(mesh, default_scene):
    scene = default_scene if mesh == "data" else sightline.Scene.load(shared_mesh(mesh))
    renderer = sightline.Renderer(scene)
    rng = np.random.default_rng(len(mesh))
    for view in range(4):
        camera = random_calibrated_camera(scene, rng, "half" if view % 2 else "integer")
        for method in ("zbuffer", "raycast"):
            check_frame_against_opencv(scene, camera, renderer.render(camera, method, cull="off"))


def test_project_is_cv2_project_points_in_both_conventions(default_scene):
    rng = np.random.default_rng(3)
    points = default_scene.vertices
    for centers in ("integer", "half"):
        camera = random_calibrated_camera(default_scene, rng, centers)
        r = camera.world_to_camera[:3, :3]
        rvec, _ = cv2.Rodrigues(r)
        expected, _ = cv2.projectPoints(points, rvec, camera.world_to_camera[:3, 3], camera.K, None)
        np.testing.assert_allclose(camera.project(points), expected.reshape(-1, 2), atol=1e-6, rtol=0)


# Tight termination: OpenCV's defaults stop up to half a pixel short at strong distortion.
TIGHT = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 200, 1e-14)


def random_distortion(rng, model):
    if model == "fisheye":
        return {"model": "fisheye", "k1": rng.uniform(-0.05, 0.05), "k2": rng.uniform(-0.01, 0.01),
                "k3": rng.uniform(-0.002, 0.002), "k4": 0.0}
    return {"model": "opencv", "k1": rng.uniform(-0.25, 0.1), "k2": rng.uniform(-0.02, 0.05),
            "p1": rng.uniform(-0.002, 0.002), "p2": rng.uniform(-0.002, 0.002), "k3": rng.uniform(-0.005, 0.005)}


def opencv_coefficients(d):
    if d["model"] == "fisheye":
        return np.array([d["k1"], d["k2"], d["k3"], d["k4"]])
    return np.array([d["k1"], d["k2"], d["p1"], d["p2"], d["k3"], d["k4"], d["k5"], d["k6"]])


def undistorted_pixels(camera, uv):
    """OpenCV's undistortion of pixel positions, back into pixels of the same K (no distortion)."""
    d, points = camera.distortion, uv.reshape(-1, 1, 2)
    if d["model"] == "fisheye":
        out = cv2.fisheye.undistortPoints(points, camera.K, opencv_coefficients(d), P=camera.K, criteria=TIGHT)
    else:
        out = cv2.undistortPointsIter(points, camera.K, opencv_coefficients(d), None, camera.K, TIGHT)
    return out.reshape(-1, 2)


def distorted_camera(scene, rng, model, centers):
    pinhole = random_calibrated_camera(scene, rng, centers)
    return sightline.Camera.from_intrinsics(pinhole.K, pinhole.world_to_camera, WIDTH, HEIGHT, pinhole.near, pinhole.far,
                                            pixel_centers=centers, distortion=random_distortion(rng, model))


def check_distorted_frame(scene, camera, frame):
    ys, xs = np.nonzero(frame.id != np.iinfo(np.uint32).max)
    assert len(xs) > 100, "the view should see the scene"
    uv = undistorted_pixels(camera, pixel_centres(camera, xs, ys))
    k_inv = np.linalg.inv(camera.K)
    rays_camera = np.concatenate([uv, np.ones((len(xs), 1))], axis=1) @ k_inv.T
    r, t = camera.world_to_camera[:3, :3], camera.world_to_camera[:3, 3]
    eye = -r.T @ t
    rays = rays_camera @ r
    tri = scene.triangles[frame.id[ys, xs]]
    a, b, c = (scene.vertices[tri[:, i]] for i in range(3))
    n = np.cross(b - a, c - a)
    depth = np.einsum("ij,ij->i", n, a - eye) / np.einsum("ij,ij->i", n, rays)
    np.testing.assert_allclose(frame.depth[ys, xs], depth, rtol=2e-5)
    # Inside the triangle on the undistorted image plane, where its edges are straight.
    undistorted = sightline.Camera.from_intrinsics(camera.K, camera.world_to_camera, WIDTH, HEIGHT, camera.near, camera.far,
                                                   pixel_centers=camera.pixel_centers)
    corners = [undistorted.project(v) for v in (a, b, c)]
    inside = np.ones(len(xs), dtype=bool)
    for i in range(3):
        p, q, o = corners[i], corners[(i + 1) % 3], corners[(i + 2) % 3]
        edge = q - p
        side = lambda s: edge[:, 0] * (s[:, 1] - p[:, 1]) - edge[:, 1] * (s[:, 0] - p[:, 0])  # noqa: E731
        distance = np.sign(side(o)) * side(uv) / np.maximum(np.linalg.norm(edge, axis=1), 1e-300)
        inside &= distance >= -0.02
    assert inside.all(), f"{(~inside).sum()} of {len(xs)} pixels lie outside their triangle"


@pytest.mark.parametrize("mesh", ["objects/stanford_bunny.ply", "data"])
@pytest.mark.parametrize("model", ["opencv", "fisheye"])
def test_the_ray_caster_and_the_z_buffer_sample_each_pixels_undistorted_ray(mesh, model, default_scene):
    scene = default_scene if mesh == "data" else sightline.Scene.load(shared_mesh(mesh))
    renderer = sightline.Renderer(scene)
    rng = np.random.default_rng(len(mesh) + len(model))
    for view in range(3):
        camera = distorted_camera(scene, rng, model, "half" if view % 2 else "integer")
        ray_cast = renderer.render(camera, "raycast")
        check_distorted_frame(scene, camera, ray_cast)
        z_buffer = renderer.render(camera, "zbuffer", cull="off")
        check_distorted_frame(scene, camera, z_buffer)
        # The same surfaces, but where a pixel's ray passes within the z-buffer's 1/256-pixel
        # snapping of an edge.
        differ = z_buffer.id != ray_cast.id
        assert differ.sum() <= 0.01 * differ.size, f"{differ.sum()} pixels differ"
        # The check through the lens: those pixels are all edges, and the frame checks clean as an
        # outside frame too, at the tolerance of 7 bits: the distorted z-buffer snaps its samples
        # as well as the vertices to 8 bits, twice the snapping.
        assert renderer.check(camera, ["zbuffer"]).error_pixels == 0
        assert renderer.check_frame(camera, depth=z_buffer.depth, id=z_buffer.id, subpixel_bits=7).wrong_pixels == 0


@pytest.mark.parametrize("model", ["opencv", "fisheye"])
def test_project_with_distortion_is_cv2s(model, default_scene):
    rng = np.random.default_rng(11)
    points = default_scene.vertices
    for centers in ("integer", "half"):
        camera = distorted_camera(default_scene, rng, model, centers)
        rvec, _ = cv2.Rodrigues(camera.world_to_camera[:3, :3])
        tvec = camera.world_to_camera[:3, 3]
        coefficients = opencv_coefficients(camera.distortion)
        if model == "fisheye":
            expected, _ = cv2.fisheye.projectPoints(points.reshape(-1, 1, 3), rvec, tvec, camera.K, coefficients)
        else:
            expected, _ = cv2.projectPoints(points, rvec, tvec, camera.K, coefficients)
        np.testing.assert_allclose(camera.project(points), expected.reshape(-1, 2), atol=1e-6, rtol=0)


def test_methods_that_cannot_sample_per_pixel_rays_refuse_a_distorted_camera(default_scene):
    camera = distorted_camera(default_scene, np.random.default_rng(2), "opencv", "integer")
    renderer = sightline.Renderer(default_scene)
    for method in ("bsp", "depthsort", "scanline", "warnock"):
        with pytest.raises(ValueError, match=f"method {method} cannot take a camera with lens distortion"):
            renderer.render(camera, method)


def test_a_folding_distortion_is_refused():
    k = np.array([[300.0, 0, 319.5], [0, 300.0, 239.5], [0, 0, 1]])
    with pytest.raises(ValueError, match="folds the image"):
        sightline.Camera.from_intrinsics(k, np.eye(4), 640, 480, 0.1, 10.0, distortion={"model": "opencv", "k1": -1.0})
    with pytest.raises(ValueError, match="90 degrees off axis"):
        sightline.Camera.from_intrinsics(k * [[0.2, 1, 1], [1, 0.2, 1], [1, 1, 1]], np.eye(4), 640, 480, 0.1, 10.0,
                                         distortion={"model": "fisheye", "k1": 0.0})
