"""The error rule (python/errors.cpp) and progress callbacks (python/progress.hpp): OSError from
file calls, ValueError from everything else, sightline.Cancelled, exceptions raised by callbacks
and Ctrl-C stopping long work."""

import _thread
import threading
import time

import numpy as np
import pytest

import sightline
from conftest import DEFAULT_SCENE


def test_cancelled_is_its_own_exception_class():
    assert issubclass(sightline.Cancelled, Exception)
    assert not issubclass(sightline.Cancelled, (ValueError, OSError))
    assert sightline.Cancelled.__module__ == "sightline" and sightline.Cancelled.__doc__


def test_file_calls_raise_os_error_and_the_same_problem_in_memory_is_a_value_error(tmp_path):
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    with pytest.raises(OSError) as from_file:
        sightline.Scene.load(bad)
    assert str(from_file.value) == f"{bad}: line 4: face 0 uses vertex 9 (mesh has 3)"
    with pytest.raises(ValueError) as from_arrays:
        sightline.Scene.from_arrays(np.eye(3), [[0, 1, 8]])
    assert not isinstance(from_arrays.value, OSError)
    assert str(from_arrays.value) == "mesh: triangle 0 uses vertex 8 (mesh has 3)"


def test_a_callback_that_raises_stops_the_work_and_its_exception_propagates(default_scene, default_renderer):
    cameras = [default_scene.cameras["main"]] * 200
    calls = []

    def broken(done, total):
        calls.append((done, total))
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        default_renderer.visible_faces(cameras, progress=broken)
    assert len(calls) == 1 and calls[0][0] < 200  # stopped early, not called again
    # The renderer is still usable afterwards.
    assert default_renderer.visible_faces(cameras[:1]).sum() > 0


def test_only_false_cancels_other_answers_continue(default_scene, default_renderer):
    cameras = [sightline.Camera.framing(default_scene, 320, 240)] * 100
    for answer in (None, True, 1, "yes", 0):
        seen = []
        default_renderer.visible_faces(cameras, progress=lambda d, t: seen.append(d) or answer)
        assert seen[-1] == 100, answer


def test_ctrl_c_interrupts_long_work_without_a_callback():
    renderer = sightline.Renderer(sightline.Scene.load(DEFAULT_SCENE))
    cameras = [sightline.Camera.framing(renderer.scene, 960, 540)] * 2000
    timer = threading.Timer(0.5, _thread.interrupt_main)
    start = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            renderer.visible_faces(cameras, raster="reference", threads=1)
    finally:
        timer.cancel()
    assert time.perf_counter() - start < 60  # stopped soon after, not after 2000 views
