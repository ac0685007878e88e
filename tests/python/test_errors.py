"""The errors (python/errors.cpp) and progress callbacks (python/progress.hpp): one sightline.Error
class per ErrorKind, each also the built-in exception callers caught before (OSError for files,
ValueError for bad input, MemoryError for the budget), carrying kind, subject and detail;
sightline.Cancelled; exceptions raised by callbacks; and Ctrl-C stopping long work with
KeyboardInterrupt."""

import contextlib
import math
import os
import pickle
import signal
import threading
import time

import numpy as np
import pytest

import sightline
from conftest import grid_scene

Kind = sightline.ErrorKind

# class -> (its kind, the built-ins it also derives from, the built-ins it does not)
CLASSES = {
    sightline.InvalidArgumentError: (Kind.InvalidArgument, (ValueError,), (OSError, MemoryError)),
    sightline.FileIoError: (Kind.FileIo, (OSError,), (ValueError, MemoryError)),
    sightline.FileFormatError: (Kind.FileFormat, (OSError, ValueError), (MemoryError,)),
    sightline.FileStaleError: (Kind.FileStale, (sightline.FileFormatError, OSError, ValueError), (MemoryError,)),
    sightline.BudgetExceededError: (Kind.BudgetExceeded, (MemoryError,), (OSError, ValueError)),
    sightline.Cancelled: (Kind.Cancelled, (), (OSError, ValueError, MemoryError, RuntimeError)),
    sightline.InternalError: (Kind.Internal, (RuntimeError,), (OSError, ValueError)),
}


@pytest.mark.parametrize("cls", CLASSES, ids=[c.__name__ for c in CLASSES])
def test_each_kind_has_a_class_deriving_from_error_and_its_builtin(cls):
    kind, builtins, not_builtins = CLASSES[cls]
    assert issubclass(cls, sightline.Error) and issubclass(sightline.Error, Exception)
    assert all(issubclass(cls, b) for b in builtins), cls.__mro__
    assert not any(issubclass(cls, b) for b in not_builtins), cls.__mro__
    assert cls.kind == kind  # the class's default, for instances made in Python
    assert cls.__module__ == "sightline" and cls.__doc__
    # Made from a message alone, as the engine's are: str() is the message, an OSError's too.
    assert str(cls("x.bsp: stale: made for another scene")) == "x.bsp: stale: made for another scene"


def test_every_kind_is_named_as_in_cpp_and_has_one_class():
    assert list(Kind.__members__) == [
        "InvalidArgument", "FileIo", "FileFormat", "FileStale", "BudgetExceeded", "Cancelled", "Internal"
    ]
    assert sorted(c.kind.value for c in CLASSES) == [k.value for k in Kind.__members__.values()]


def raised(call, cls):
    """The exception `call()` raises, checked to be exactly `cls` with a kind to match."""
    with pytest.raises(cls) as info:
        call()
    error = info.value
    assert type(error) is cls, type(error)
    assert error.kind == CLASSES[cls][0]
    assert str(error) == (f"{error.subject}: {error.detail}" if error.subject else error.detail)
    return error


def test_a_bsp_file_for_another_scene_is_stale(small_scene, default_scene, tmp_path):
    path = tmp_path / "grid.bsp"
    sightline.build_bsp(small_scene).save(path)
    error = raised(lambda: sightline.BspTree.load(path, default_scene), sightline.FileStaleError)
    assert isinstance(error, OSError) and isinstance(error, sightline.Error)
    assert error.kind == sightline.ErrorKind.FileStale
    assert error.subject == str(path) and error.detail.startswith("stale")
    # The same bytes in memory: stale too, and a ValueError as byte calls always raised.
    data = path.read_bytes()
    error = raised(lambda: sightline.BspTree.from_bytes(data, default_scene, "cache"), sightline.FileStaleError)
    assert isinstance(error, ValueError) and error.subject == "cache"


def test_a_truncated_bsp_file_is_a_format_error(small_scene, tmp_path):
    data = sightline.build_bsp(small_scene).to_bytes()
    path = tmp_path / "cut.bsp"
    path.write_bytes(data[: len(data) // 2])
    error = raised(lambda: sightline.BspTree.load(path, small_scene), sightline.FileFormatError)
    assert isinstance(error, OSError) and isinstance(error, ValueError)
    assert error.subject == str(path)
    raised(lambda: sightline.BspTree.read_info(path), sightline.FileFormatError)
    raised(lambda: sightline.BspTree.from_bytes(data[:100], small_scene), sightline.FileFormatError)


def test_a_missing_file_is_a_file_io_error(tmp_path):
    missing = tmp_path / "missing.obj"
    error = raised(lambda: sightline.Scene.load(missing), sightline.FileIoError)
    assert isinstance(error, OSError) and not isinstance(error, ValueError)
    assert error.subject == str(missing)
    assert error.errno is None and error.filename is None  # an OSError made from the message alone
    raised(lambda: sightline.BspTree.read_info(tmp_path / "missing.bsp"), sightline.FileIoError)


def test_a_refusal_of_the_memory_budget_is_a_budget_error(default_scene, default_renderer):
    camera = sightline.Camera.framing(default_scene, 1920, 1080)
    batch = lambda: default_renderer.render([camera] * 4, color=False, memory_budget_bytes=40 << 20)  # noqa: E731
    error = raised(batch, sightline.BudgetExceededError)
    assert isinstance(error, MemoryError) and error.subject == "cameras"
    assert error.detail.startswith("needs about 64 MiB")
    # One frame, refused by the engine (its reference path checks the budget).
    frame = lambda: default_renderer.render(camera, raster="reference", memory_budget_bytes=1000)  # noqa: E731
    assert raised(frame, sightline.BudgetExceededError).subject == "image"


@pytest.mark.parametrize(
    "kwargs", [{"eye": (np.nan, 0, 0)}, {"width": 0}], ids=["nan_eye", "zero_width"]
)
def test_a_bad_camera_is_an_invalid_argument(kwargs):
    args = {"eye": (1, 2, 3), "target": (0, 0, 0)} | kwargs
    error = raised(lambda: sightline.Camera(**args), sightline.InvalidArgumentError)
    assert isinstance(error, ValueError) and not isinstance(error, OSError)
    assert error.subject == "camera"


def test_input_the_bindings_check_is_an_invalid_argument_naming_it(small_scene):
    error = raised(lambda: sightline.Scene.from_arrays(np.zeros((3, 2)), [[0, 1, 2]]), sightline.InvalidArgumentError)
    assert (error.subject, error.detail) == ("vertices", "expected an array of shape [N, 3], got shape (3, 2)")
    error = raised(lambda: sightline.Renderer(small_scene, bvh_quality="best"), sightline.InvalidArgumentError)
    assert error.subject == "bvh_quality" and error.detail.startswith("unknown value 'best'")


def test_file_calls_raise_os_error_and_the_same_problem_in_memory_is_a_value_error(tmp_path):
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    error = raised(lambda: sightline.Scene.load(bad), sightline.FileFormatError)
    assert isinstance(error, OSError)
    assert str(error) == f"{bad}: line 4: face 0 uses vertex 9 (mesh has 3)"
    error = raised(lambda: sightline.Scene.from_arrays(np.eye(3), [[0, 1, 8]]), sightline.InvalidArgumentError)
    assert isinstance(error, ValueError) and not isinstance(error, OSError)
    assert str(error) == "mesh: triangle 0 uses vertex 8 (mesh has 3)"


def test_errors_pickle_with_their_class_kind_subject_and_detail(small_scene, default_scene):
    data = sightline.build_bsp(small_scene).to_bytes()
    with pytest.raises(sightline.FileStaleError) as info:
        sightline.BspTree.from_bytes(data, default_scene)
    again = pickle.loads(pickle.dumps(info.value))
    assert type(again) is sightline.FileStaleError and str(again) == str(info.value)
    assert (again.kind, again.subject, again.detail) == (info.value.kind, info.value.subject, info.value.detail)


def test_cancelled_is_an_error_of_its_own_kind(default_scene, default_renderer):
    cameras = [sightline.Camera.framing(default_scene, 160, 120)] * 50
    error = raised(lambda: default_renderer.visible_faces(cameras, progress=lambda d, t: False), sightline.Cancelled)
    assert (error.subject, error.detail) == ("visible_faces", "cancelled")
    assert not isinstance(error, (ValueError, OSError))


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


@contextlib.contextmanager
def sigint_after(seconds):
    """Sends this process SIGINT (Ctrl-C) from another thread after `seconds`. Inside the block the
    handler is Python's default one (KeyboardInterrupt); a signal arriving after the block is
    swallowed instead of interrupting the test session."""
    inside = True

    def handler(signum, frame):
        if inside:
            signal.default_int_handler(signum, frame)

    previous = signal.signal(signal.SIGINT, handler)
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        yield
    finally:
        inside = False
        timer.cancel()
        timer.join()
        time.sleep(0.05)  # a signal sent just now runs the swallowing handler, not the default one
        signal.signal(signal.SIGINT, previous)


@pytest.fixture(scope="module")
def dense():
    """A renderer of 131k triangles and a 32x24 camera: views that take a while yet need little memory."""
    vertices, faces = grid_scene(n=256)
    renderer = sightline.Renderer(sightline.Scene.from_arrays(vertices, faces, name="dense grid"))
    return renderer, sightline.Camera.framing(renderer.scene, 32, 24)


# One thread and the reference z-buffer: views slow enough on any machine, and a fixed cost.
BATCHES = {
    "render": lambda renderer, cameras: renderer.render(cameras, color=False, raster="reference", threads=1),
    "visible_faces": lambda renderer, cameras: renderer.visible_faces(cameras, raster="reference", threads=1),
    "check": lambda renderer, cameras: renderer.check(cameras, raster="reference", threads=1),
}


@pytest.mark.parametrize("call", BATCHES)
def test_ctrl_c_stops_a_long_batch_with_keyboard_interrupt(dense, call):
    renderer, camera = dense
    batch = BATCHES[call]
    batch(renderer, [camera])  # what the first view builds (the BVH of check's reference)
    start = time.perf_counter()
    batch(renderer, [camera] * 8)
    per_view = (time.perf_counter() - start) / 8
    views = min(20000, math.ceil(30.0 / per_view))  # about 30 s of work, at most 120 MB of frames
    if views * per_view < 10.0:
        pytest.skip(f"views take {per_view * 1e3:.3f} ms: too fast for a batch long enough to tell")
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        with sigint_after(0.3):
            batch(renderer, [camera] * views)
    elapsed = time.perf_counter() - start
    assert elapsed < 2.5, f"KeyboardInterrupt after {elapsed:.2f} s; all {views} views take about {views * per_view:.0f} s"
    # The renderer is still usable afterwards.
    batch(renderer, [camera])

