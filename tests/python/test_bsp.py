"""sightline.BspTree and build_bsp (python/bind_bsp.cpp): deterministic builds, files and bytes
with the engine's refusals, pickling with the scene, progress and cancellation."""

import pickle

import numpy as np
import pytest

import sightline
from conftest import grid_scene, runs_without_gil, shared_mesh, tree_facts


def test_a_build_depends_on_scene_candidates_and_seed_only(default_scene):
    a = sightline.build_bsp(default_scene, candidates=3, seed=7)
    b = sightline.build_bsp(default_scene, candidates=3, seed=7)
    assert tree_facts(a) == tree_facts(b)
    assert tree_facts(a) != tree_facts(sightline.build_bsp(default_scene, candidates=3, seed=8))
    info = a.info
    assert info["options"] == {"candidates": 3, "seed": 7, "max_fragment_ratio": 16.0}
    assert info["scene_triangles"] == default_scene.triangle_count
    assert info["fragments"] >= default_scene.triangle_count and info["nodes"] > 0
    assert a.scene is default_scene


def test_save_and_load_round_trip_and_read_info(default_scene, tmp_path):
    tree = sightline.build_bsp(default_scene)
    path = tmp_path / "scene.bsp"
    tree.save(path)
    assert path.read_bytes() == tree.to_bytes()
    loaded = sightline.BspTree.load(path, default_scene)
    assert loaded.to_bytes() == tree.to_bytes()
    info = sightline.BspTree.read_info(str(path))
    assert info["fragments"] == tree.info["fragments"] and info["bytes"] == path.stat().st_size


def test_file_problems_are_os_errors_with_the_engines_reason(default_scene, small_scene, tmp_path):
    tree = sightline.build_bsp(small_scene)
    path = tmp_path / "grid.bsp"
    tree.save(path)
    with pytest.raises(OSError, match=f"^{path}: stale"):
        sightline.BspTree.load(path, default_scene)
    garbage = tmp_path / "garbage.bsp"
    garbage.write_bytes(b"not a tree" * 10)
    with pytest.raises(OSError, match=f"^{garbage}: not a Sightline BSP file"):
        sightline.BspTree.load(garbage, small_scene)
    with pytest.raises(OSError, match=f"^{tmp_path / 'missing.bsp'}: "):
        sightline.BspTree.read_info(tmp_path / "missing.bsp")
    blocker = tmp_path / "a file"
    blocker.write_text("not a directory")
    with pytest.raises(OSError, match=f"^{blocker / 'x.bsp'}: "):
        tree.save(blocker / "x.bsp")


def test_bad_bytes_are_value_errors(small_scene, default_scene):
    data = bytearray(sightline.build_bsp(small_scene).to_bytes())
    with pytest.raises(ValueError, match="^BSP bytes: stale"):
        sightline.BspTree.from_bytes(bytes(data), default_scene)
    data[len(data) // 2] ^= 1
    with pytest.raises(ValueError, match="^mine: corrupted"):
        sightline.BspTree.from_bytes(bytes(data), small_scene, "mine")


def test_pickle_keeps_the_tree_with_its_scene(small_scene):
    tree = sightline.build_bsp(small_scene)
    again = pickle.loads(pickle.dumps(tree))
    assert again.to_bytes() == tree.to_bytes()
    assert again.scene.to_bytes() == small_scene.to_bytes()
    # A renderer given the unpickled tree draws what the original draws.
    camera = sightline.Camera((4, -3, 12), (4, 4, 0), (0, 1, 0), 50, 120, 90, 0.1, 50)
    a = sightline.Renderer(small_scene, tree).render(camera, "bsp")
    b = sightline.Renderer(again.scene, again).render(camera, "bsp")
    np.testing.assert_array_equal(a.id, b.id)


def test_progress_reports_fragments_and_false_cancels(default_scene):
    reports = []
    sightline.build_bsp(default_scene, progress=lambda done, total: reports.append((done, total)))
    assert reports, "no report"
    assert all(0 <= done <= total for done, total in reports)
    assert reports[-1][0] == reports[-1][1]  # the last report: all done
    with pytest.raises(sightline.Cancelled, match="BSP build: cancelled$"):
        sightline.build_bsp(default_scene, candidates=24, progress=lambda done, total: False)


def test_a_raising_callback_stops_the_build_and_its_exception_propagates(default_scene):
    class Stop(Exception):
        pass

    calls = []

    def fail(done, total):
        calls.append(done)
        raise Stop(f"{done} of {total}")

    with pytest.raises(Stop):
        sightline.build_bsp(default_scene, candidates=24, progress=fail)
    assert len(calls) == 1  # not called again once it raised


def test_bad_options_are_value_errors(small_scene):
    with pytest.raises(ValueError, match="candidates"):
        sightline.build_bsp(small_scene, candidates=0)


def test_a_fragment_explosion_is_a_budget_error_saying_so():
    # Random large triangles through one box: every plane splits many others. (The engine allows
    # 10000 fragments above max_fragment_ratio times the input.)
    rng = np.random.default_rng(3)
    vertices = rng.random((900, 3)) * 10
    faces = np.arange(900).reshape(300, 3)
    scene = sightline.Scene.from_arrays(vertices, faces)
    with pytest.raises(sightline.BudgetExceededError, match="^arrays: BSP build: fragment explosion"):
        sightline.build_bsp(scene, max_fragment_ratio=1.0)


def test_building_releases_the_gil():
    vertices, faces = grid_scene(n=60)
    scene = sightline.Scene.from_arrays(vertices, faces)
    assert runs_without_gil(lambda: [sightline.build_bsp(scene, candidates=16, seed=s) for s in range(6)])


def test_a_shared_mesh_builds_a_tree_that_draws_what_the_zbuffer_draws():
    scene = sightline.Scene.load(shared_mesh("objects/suzanne.ply"))
    renderer = sightline.Renderer(scene, sightline.build_bsp(scene))
    camera = sightline.Camera.framing(scene, 200, 150)
    report = renderer.check(camera, ["zbuffer", "bsp"])
    assert report.error_pixels == 0
