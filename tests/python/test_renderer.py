"""sightline.Renderer (python/bind_renderer.cpp): rendering every method, batches and their
errors, threads at once, the GIL released, pickling and worker processes, its BSP tree."""

import concurrent.futures
import multiprocessing
import pickle
import threading

import numpy as np
import pytest

import sightline
from conftest import grid_camera, lasting, runs_without_gil, tree_facts


def frame_arrays(renderer, camera, method="zbuffer"):
    """Copies of one frame's arrays (they cross process boundaries)."""
    f = renderer.render(camera, method)
    return f.id.copy(), f.depth.copy(), f.color.copy()


@pytest.mark.parametrize("method", sightline.methods())
def test_every_method_renders_the_small_scene_as_the_ray_caster_sees_it(small_scene, method):
    renderer = sightline.Renderer(small_scene)
    camera = grid_camera()
    frame = renderer.render(camera, method)
    assert frame.stats["method"] == method and frame.stats["ms"] > 0
    reference = renderer.render(camera, "raycast")
    # The same triangle almost everywhere (edges may differ), and depth to float precision there.
    same = frame.id == reference.id
    assert same.mean() > 0.99
    hit = same & (frame.id != sightline.NO_HIT)
    np.testing.assert_allclose(frame.depth[hit], reference.depth[hit], rtol=1e-5)
    assert np.all(np.isinf(frame.depth[frame.id == sightline.NO_HIT]))


def test_stats_report_the_methods_counters(default_scene, default_renderer):
    stats = default_renderer.render(default_scene.cameras["main"], raster="reference").stats
    assert stats["primitives"]["triangles_in"] == default_scene.triangle_count
    assert stats["fast_path"] is False and "binning" not in stats
    fast = default_renderer.render(default_scene.cameras["main"]).stats
    assert fast["fast_path"] is True and fast["binning"]["isa"] in ("scalar", "avx2", "avx512")
    assert fast["clusters"]["clusters"] > 0
    assert fast["primitives"]["triangles_in"] == default_scene.triangle_count  # culled clusters' triangles too
    assert fast["clusters"]["frustum_culled"] + fast["clusters"]["backface_culled"] <= fast["clusters"]["clusters"]
    assert fast["clusters"]["occlusion_culled"] + fast["clusters"]["occluders"] <= fast["clusters"]["clusters"]
    assert 0.0 <= fast["clusters"]["hidden_estimate"] <= 1.0


def test_a_batch_needs_one_image_size_and_cameras_only(default_scene, default_renderer):
    main, top = default_scene.cameras["main"], default_scene.cameras["top"]
    with pytest.raises(ValueError, match=r"^cameras\[1\]: 640x640, but cameras\[0\] is 960x540"):
        default_renderer.render([main, top])
    with pytest.raises(ValueError, match="^cameras: empty list$"):
        default_renderer.render([])
    with pytest.raises(TypeError, match=r"^cameras\[1\]: expected a Camera, got str$"):
        default_renderer.render([main, "top"])
    with pytest.raises(TypeError, match="^cameras: expected a Camera or a list of Camera, got str$"):
        default_renderer.render("main")


def test_threads_rendering_at_once_get_the_frames_of_one_thread(default_scene, default_renderer):
    jobs = [(c, m) for c in ("main", "top", "grazing") for m in ("zbuffer", "raycast", "bsp")] * 2
    expected = {job: frame_arrays(default_renderer, default_scene.cameras[job[0]], job[1]) for job in set(jobs)}
    results, errors = {}, []
    barrier = threading.Barrier(4)

    def work(worker):
        try:
            barrier.wait()
            for index in range(worker, len(jobs), 4):
                camera, method = jobs[index]
                results[index] = frame_arrays(default_renderer, default_scene.cameras[camera], method)
        except Exception as e:  # reported below, with the thread's error
            errors.append(e)

    threads = [threading.Thread(target=work, args=(w,)) for w in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    for index, job in enumerate(jobs):
        for got, want in zip(results[index], expected[job]):
            np.testing.assert_array_equal(got, want)


def test_rendering_releases_the_gil(default_scene, default_renderer):
    camera = sightline.Camera.framing(default_scene, 1920, 1080)
    assert runs_without_gil(lasting(lambda n: lambda: default_renderer.render([camera] * n, raster="reference", threads=1)))


def test_a_pickled_renderer_renders_the_same_frames_with_its_bsp_tree(default_scene):
    renderer = sightline.Renderer(default_scene, bsp_candidates=3)
    renderer.prepare("bsp")
    again = pickle.loads(pickle.dumps(renderer))
    assert again.has_bsp and again.bsp().to_bytes() == renderer.bsp().to_bytes()
    assert again.scene.to_bytes() == default_scene.to_bytes()
    for method in ("zbuffer", "bsp"):
        for got, want in zip(frame_arrays(again, default_scene.cameras["main"], method),
                             frame_arrays(renderer, default_scene.cameras["main"], method)):
            np.testing.assert_array_equal(got, want)
    # Without a tree there is none after the round trip either, and the options travel.
    plain = pickle.loads(pickle.dumps(sightline.Renderer(default_scene, bsp_candidates=3)))
    assert not plain.has_bsp
    assert tree_facts(plain.bsp()) == tree_facts(renderer.bsp()) != tree_facts(sightline.Renderer(default_scene).bsp())


def test_a_multiprocessing_pool_renders_the_frames_of_the_parent(default_scene, default_renderer):
    cameras = [default_scene.cameras[name] for name in ("main", "top", "grazing")]
    expected = [frame_arrays(default_renderer, c) for c in cameras]
    with multiprocessing.Pool(2) as pool:  # fork on Linux: the renderer is pickled to each task
        got = pool.starmap(frame_arrays, [(default_renderer, c) for c in cameras])
    spawn = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(2, mp_context=spawn) as executor:
        spawned = list(executor.map(frame_arrays, [default_renderer] * 3, cameras))
    for results in (got, spawned):
        for result, want in zip(results, expected):
            for a, b in zip(result, want):
                np.testing.assert_array_equal(a, b)


def test_a_renderer_takes_a_tree_of_its_scene_only(default_scene, small_scene):
    tree = sightline.build_bsp(small_scene)
    renderer = sightline.Renderer(small_scene, tree)
    assert renderer.has_bsp and renderer.bsp().to_bytes() == tree.to_bytes()
    assert renderer.scene is small_scene  # shared, not copied
    with pytest.raises(ValueError, match="^BspTree: the tree was built from another scene"):
        sightline.Renderer(default_scene, tree)


def test_prepare_with_a_typical_view_changes_no_frame(default_scene, default_renderer):
    renderer = sightline.Renderer(default_scene)
    renderer.prepare("zbuffer", typical_view=default_scene.cameras["top"], color=False)
    for name in ("main", "grazing"):
        for got, want in zip(frame_arrays(renderer, default_scene.cameras[name]),
                             frame_arrays(default_renderer, default_scene.cameras[name])):
            np.testing.assert_array_equal(got, want)
    with pytest.raises(TypeError):
        renderer.prepare("zbuffer", typical_view="not a camera")
    with pytest.raises(sightline.InvalidArgumentError):
        renderer.prepare("zbuffer", typical_view=default_scene.cameras["top"], subpixel_bits=40)


def test_frames_rendered_into_the_buffers_of_freed_ones_are_whole(default_scene, default_renderer):
    # Each single render reuses the buffers of the last frame Python freed: whatever that frame's
    # size, method and colour, the new one equals a batch's copy of the same view.
    views = [("main", "zbuffer", True, 320, 180), ("top", "raycast", False, 160, 90),
             ("grazing", "bsp", True, 200, 120), ("main", "zbuffer", False, 160, 90)]
    for name, method, color, width, height in views:
        c = default_scene.cameras[name]
        camera = sightline.Camera(c.eye, c.target, c.up, c.fov_y_deg, width, height, c.near, c.far)
        frame = default_renderer.render(camera, method, color=color)
        batch = default_renderer.render([camera], method, color=color)
        np.testing.assert_array_equal(frame.id, batch.id[0])
        np.testing.assert_array_equal(frame.depth, batch.depth[0])
        assert (frame.color is None) == (not color)
        if color:
            np.testing.assert_array_equal(frame.color, batch.color[0])
        del frame, batch
