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
