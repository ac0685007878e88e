"""Renderer.visible_faces and Renderer.cast_rays (python/bind_visibility.cpp), against counts and
hits computed here from frames and by hand."""

import numpy as np
import pytest

import sightline
from conftest import grid_camera, lasting, runs_without_gil


def orbit(scene, n, width=160, height=120):
    """n cameras on a circle around the scene, looking at its centre."""
    low, high = scene.bounds
    centre, radius = (low + high) / 2, np.linalg.norm(high - low)
    cameras = []
    for a in np.linspace(0, 2 * np.pi, n, endpoint=False):
        eye = centre + radius * np.array([np.cos(a), 0.45, np.sin(a)])
        cameras.append(sightline.Camera(eye, centre, (0, 1, 0), 45.0, width, height, 0.01 * radius, 4 * radius))
    return cameras


def test_counts_are_the_number_of_views_showing_each_triangle(default_scene, default_renderer):
    cameras = orbit(default_scene, 6)
    counts = default_renderer.visible_faces(cameras)
    assert counts.dtype == np.uint32 and counts.shape == (default_scene.triangle_count,)
    expected = np.zeros(default_scene.triangle_count, np.uint32)
    for camera in cameras:
        ids = default_renderer.render(camera, color=False).id
        expected[np.unique(ids[ids != sightline.NO_HIT])] += 1
    np.testing.assert_array_equal(counts, expected)
    assert 0 < np.count_nonzero(counts) < default_scene.triangle_count


def test_per_view_gives_each_views_sorted_visible_ids(default_scene, default_renderer):
    cameras = orbit(default_scene, 3)
    counts, sets = default_renderer.visible_faces(cameras, "bsp", per_view=True)
    assert len(sets) == 3
    for camera, seen in zip(cameras, sets):
        ids = default_renderer.render(camera, "bsp").id
        np.testing.assert_array_equal(seen, np.unique(ids[ids != sightline.NO_HIT]))
    np.testing.assert_array_equal(counts, np.bincount(np.concatenate(sets), minlength=len(counts)))
    single = default_renderer.visible_faces(cameras[0], "bsp")
    np.testing.assert_array_equal(np.flatnonzero(single), sets[0])  # one view: counts are 0 or 1


def test_progress_counts_views_and_false_cancels(default_scene, default_renderer):
    seen = []
    cameras = orbit(default_scene, 400)
    default_renderer.visible_faces(cameras, progress=lambda d, t: seen.append((d, t)))
    assert seen[-1] == (400, 400)  # about ten times a second, and once at the end
    assert all(t == 400 for _, t in seen) and [d for d, _ in seen] == sorted(d for d, _ in seen)
    with pytest.raises(sightline.Cancelled, match="^visible_faces: cancelled$"):
        default_renderer.visible_faces(orbit(default_scene, 4000), progress=lambda d, t: False)


def test_visible_faces_releases_the_gil(default_scene, default_renderer):
    def visible_faces_of(n):
        cameras = orbit(default_scene, 8 * n, 1280, 720)
        return lambda: default_renderer.visible_faces(cameras, raster="reference", threads=1)

    assert runs_without_gil(lasting(visible_faces_of))


def test_exact_mode_finds_every_sampled_triangle_with_its_area(default_scene, default_renderer):
    cameras = orbit(default_scene, 3, 96, 72)
    sampled, sets = default_renderer.visible_faces(cameras, per_view=True)
    counts = default_renderer.visible_faces(cameras, mode="exact")
    assert counts.dtype == np.uint32 and np.all(counts >= sampled) and counts.sum() > sampled.sum()
    exact = default_renderer.visible_faces(cameras, mode="exact", per_view=True, solid_angle=True, threads=1)
    np.testing.assert_array_equal(exact["counts"], counts)
    for v, seen in enumerate(sets):
        ids, areas, solid = exact["ids"][v], exact["area_px2"][v], exact["solid_angle_sr"][v]
        assert np.all(np.isin(seen, ids)) and ids.shape == areas.shape == solid.shape
        assert np.all(areas > 0) and areas.sum() <= 96 * 72 * (1 + 1e-12) + exact["error_bound_px2"][v]
    summed = np.zeros(default_scene.triangle_count)
    for ids, areas in zip(exact["ids"], exact["area_px2"]):
        summed[ids] += areas
    np.testing.assert_allclose(exact["area_sum_px2"], summed, rtol=1e-12)
    never = exact["counts"] == 0
    assert np.all(exact["area_max_view"][never] == sightline.NO_HIT) and np.all(exact["area_max_view"][~never] < 3)
    with pytest.raises(sightline.InvalidArgumentError, match="mode"):
        default_renderer.visible_faces(cameras, mode="analytic")
    with pytest.raises(sightline.InvalidArgumentError, match="solid_angle"):
        default_renderer.visible_faces(cameras, solid_angle=True)


def test_cast_rays_has_open3ds_shape_and_sentinels():
    # The unit square in z = 0 as two triangles: 0 = (0,0) (1,0) (1,1), 1 = (0,0) (1,1) (0,1).
    square = sightline.Scene.from_arrays([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2], [0, 2, 3]])
    renderer = sightline.Renderer(square)
    xy = np.array([[[0.7, 0.2], [0.2, 0.7], [1.5, 0.5]], [[0.9, 0.1], [0.1, 0.9], [-0.5, 0.5]]])
    rays = np.zeros((2, 3, 6), np.float32)
    rays[..., :2] = xy
    rays[..., 2] = 2.0  # from z = 2 straight down, with a direction of length 4
    rays[..., 5] = -4.0
    hits = renderer.cast_rays(rays)
    assert set(hits) == {"t_hit", "primitive_ids", "geometry_ids"}
    assert hits["t_hit"].shape == hits["primitive_ids"].shape == (2, 3)
    assert hits["t_hit"].dtype == np.float32 and hits["primitive_ids"].dtype == np.uint32
    np.testing.assert_array_equal(hits["primitive_ids"], [[0, 1, sightline.NO_HIT], [0, 1, sightline.NO_HIT]])
    np.testing.assert_array_equal(hits["geometry_ids"], [[0, 0, sightline.NO_HIT], [0, 0, sightline.NO_HIT]])
    # t is in units of the direction's length (Open3D's and Embree's convention).
    np.testing.assert_allclose(hits["t_hit"][:, :2], 0.5, rtol=1e-6)
    assert np.all(np.isinf(hits["t_hit"][:, 2]))


def test_cast_rays_agrees_with_the_ray_caster_frame(default_scene, default_renderer):
    camera = default_scene.cameras["main"]
    k, extrinsic = camera.intrinsics()
    rotation, eye = extrinsic[:3, :3], camera.eye
    ys, xs = np.mgrid[0 : camera.height : 3, 0 : camera.width : 3]
    pixels = np.stack([xs.ravel(), ys.ravel(), np.ones(xs.size)], axis=1)
    directions = np.linalg.solve(k, pixels.T).T @ rotation  # R^T K^-1 (x, y, 1), camera z = 1
    rays = np.hstack([np.broadcast_to(eye, directions.shape), directions])
    hits = default_renderer.cast_rays(rays)
    frame = default_renderer.render(camera, "raycast")
    ids = frame.id[ys.ravel(), xs.ravel()]
    same = hits["primitive_ids"] == ids
    assert same.mean() > 0.995  # the frame's rays are made in float32 from the view, these in double here
    both = same & (ids != sightline.NO_HIT)
    # Direction with camera z = 1, so t is the view depth; the frame's depth is refined in double.
    np.testing.assert_allclose(hits["t_hit"][both], frame.depth[ys.ravel(), xs.ravel()][both], rtol=1e-4)


@pytest.mark.parametrize(
    "rays, message",
    [
        (np.zeros((4, 5)), r"^rays: expected an array of shape \[\.\.\., 6\]"),
        (np.zeros((4, 6), np.complex64), r"^rays: expected real numbers \(a float or integer dtype\), got complex64$"),
        (np.array([[0, 0, 1, 0, 0, 0.0]]), r"^rays\[0\]: the direction is zero$"),
        (np.array([[0, 0, np.nan, 0, 0, -1.0]]), r"^rays\[0\]: origin and direction must be finite$"),
    ],
)
def test_bad_rays_are_value_errors(small_scene, rays, message):
    with pytest.raises(ValueError, match=message):
        sightline.Renderer(small_scene).cast_rays(rays)


def test_cast_rays_of_no_rays_is_empty(small_scene):
    hits = sightline.Renderer(small_scene).cast_rays(np.zeros((0, 6)))
    assert hits["t_hit"].shape == (0,)


def test_grid_scene_is_seen_by_its_camera(small_scene):
    counts = sightline.Renderer(small_scene).visible_faces([grid_camera()])
    assert np.count_nonzero(counts) > 0.9 * small_scene.triangle_count
