"""Frames as numpy views (python/frame_arrays.cpp): equal bit for bit to the command's EXR output,
no copies (the arrays' base is the capsule that owns the engine's frame), valid after the
Renderer is gone, batches as [B, H, W] arrays of one allocation."""

import ctypes
import gc
import subprocess

import numpy as np
import pytest

import sightline
from conftest import DEFAULT_SCENE
from exr import read_exr

_capsule_name = ctypes.pythonapi.PyCapsule_GetName
_capsule_name.restype = ctypes.c_char_p
_capsule_name.argtypes = [ctypes.py_object]


def base_chain_end(array):
    """The last object of array.base, array.base.base, ... that is not a numpy array."""
    obj = array
    while isinstance(obj, np.ndarray):
        assert obj.base is not None, "an array that owns its data: a copy"
        obj = obj.base
    return obj


def capsule_name(obj):
    assert type(obj).__name__ == "PyCapsule", type(obj)
    return _capsule_name(obj).decode()


@pytest.mark.parametrize(
    "camera, method",
    [("main", "zbuffer"), ("top", "zbuffer"), ("grazing", "zbuffer"), ("main", "raycast"), ("main", "bsp")],
)
def test_frames_equal_the_commands_exr_output_bit_for_bit(command, default_scene, default_renderer, tmp_path, camera, method):
    exr = tmp_path / "frame.exr"
    args = [command, "render", DEFAULT_SCENE, "--camera", camera, "--method", method, "--aov", exr]
    if method == "bsp":
        args += ["--bsp", tmp_path / "scene.bsp"]  # not the cache beside the scene in the source tree
    subprocess.run(args, check=True, capture_output=True, timeout=300)
    written = read_exr(exr)
    frame = default_renderer.render(default_scene.cameras[camera], method)
    assert frame.id.shape == written["id"].shape == (frame.height, frame.width)
    np.testing.assert_array_equal(frame.id, written["id"])
    # Depth compared as bit patterns: equal floats, equal infinities, nothing rounded.
    np.testing.assert_array_equal(frame.depth.view(np.uint32), written["Z"].view(np.uint32))
    # The EXR holds the frame's linear colour as half floats (rounded to nearest even, as numpy does).
    halves = frame.color.astype(np.float16)
    for channel, name in enumerate("RGB"):
        np.testing.assert_array_equal(halves[..., channel].view(np.uint16), written[name].view(np.uint16))
    assert (frame.id != sightline.NO_HIT).sum() > 0.3 * frame.id.size


def test_arrays_are_views_of_the_engine_frame_owned_by_a_capsule(default_scene, default_renderer):
    frame = default_renderer.render(default_scene.cameras["main"])
    assert frame.depth.dtype == np.float32 and frame.depth.shape == (540, 960)
    assert frame.id.dtype == np.uint32 and frame.id.shape == (540, 960)
    assert frame.color.dtype == np.float32 and frame.color.shape == (540, 960, 3)
    owners = {id(base_chain_end(a)) for a in (frame.depth, frame.id, frame.color)}
    assert len(owners) == 1  # one capsule owns all three buffers
    assert capsule_name(base_chain_end(frame.depth)) == "sightline.Frame"
    # Slices and views keep the chain: it still ends at the engine's frame.
    assert capsule_name(base_chain_end(frame.depth[10:20, ::2])) == "sightline.Frame"
    assert frame.depth is frame.depth  # the same array every time, not a copy per access


def test_arrays_stay_valid_after_the_frame_and_the_renderer_are_gone(default_scene):
    renderer = sightline.Renderer(default_scene)
    frame = renderer.render(default_scene.cameras["main"])
    depth, ids = frame.depth, frame.id
    expected_depth, expected_ids = depth.copy(), ids.copy()
    del frame, renderer
    gc.collect()
    # Other allocations of the same size would reuse freed memory: make some, then compare.
    scratch = [np.full_like(expected_depth, 7.0) for _ in range(4)]
    np.testing.assert_array_equal(depth, expected_depth)
    np.testing.assert_array_equal(ids, expected_ids)
    del scratch


def test_a_batch_is_one_allocation_per_buffer_equal_to_single_frames(default_scene, default_renderer):
    cameras = [default_scene.cameras[name] for name in ("near_cut", "inside_sphere")]
    cameras.append(sightline.Camera.framing(default_scene, 640, 480))
    batch = default_renderer.render(cameras)
    assert len(batch) == 3
    assert batch.depth.shape == batch.id.shape == (3, 480, 640) and batch.color.shape == (3, 480, 640, 3)
    assert capsule_name(base_chain_end(batch.depth)) == "sightline.FrameBatch"
    assert batch.depth.flags.c_contiguous and batch.depth.base is base_chain_end(batch.id)
    for i, camera in enumerate(cameras):
        single = default_renderer.render(camera)
        np.testing.assert_array_equal(batch.id[i], single.id)
        np.testing.assert_array_equal(batch.depth[i].view(np.uint32), single.depth.view(np.uint32))
        np.testing.assert_array_equal(batch.color[i], single.color)
        view = batch[i]
        assert view.camera == camera and np.shares_memory(view.id, batch.id)
    assert batch[-1].camera == cameras[-1]
    with pytest.raises(IndexError):
        batch[3]
    assert [f.camera for f in batch] == cameras  # iterable


def test_without_color_the_color_is_none(default_scene, default_renderer):
    camera = default_scene.cameras["main"]
    assert default_renderer.render(camera, color=False).color is None
    assert default_renderer.render([camera, camera], color=False).color is None
    np.testing.assert_array_equal(default_renderer.render(camera, color=False).id, default_renderer.render(camera).id)


def test_a_batch_beyond_the_memory_budget_is_refused_before_rendering(default_scene, default_renderer):
    camera = sightline.Camera.framing(default_scene, 1920, 1080)
    with pytest.raises(sightline.BudgetExceededError, match=r"^cameras: needs about \d+ MiB for a batch of 100000 frames of 1920x1080"):
        default_renderer.render([camera] * 100000, color=False)
    # 4 views x 1920 x 1080 pixels x (4 bytes of depth + 4 of id) = 63.3 MiB (no colour: 12 more).
    with pytest.raises(sightline.BudgetExceededError, match="^cameras: needs about 64 MiB for a batch of 4 frames of 1920x1080, more than the 40 MiB budget$"):
        default_renderer.render([camera] * 4, color=False, memory_budget_bytes=40 << 20)
