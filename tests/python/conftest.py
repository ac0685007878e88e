"""Fixtures of the Python tests: where the sources, the command and the shared meshes are, the
default scene, small generated scenes, and a check that a call releases the GIL."""

import os
import pathlib
import threading
import time

import numpy as np
import pytest

import sightline

SOURCE_DIR = pathlib.Path(os.environ.get("SIGHTLINE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BUILD_DIR = pathlib.Path(os.environ.get("SIGHTLINE_BUILD_DIR", SOURCE_DIR / "build"))
DEFAULT_SCENE = SOURCE_DIR / "data" / "default" / "scene.json"


def shared_meshes_dir():
    """../shared/meshes beside the checkout, or $SIGHTLINE_SHARED_MESHES; None when absent."""
    env = os.environ.get("SIGHTLINE_SHARED_MESHES")
    path = pathlib.Path(env) if env else SOURCE_DIR.parent / "shared" / "meshes"
    return path if path.is_dir() else None


def shared_mesh(relative):
    """A shared mesh's path, or a skip of the test when the shared meshes are not there."""
    root = shared_meshes_dir()
    if root is None or not (root / relative).is_file():
        pytest.skip(f"shared mesh {relative} not found (set SIGHTLINE_SHARED_MESHES)")
    return root / relative


@pytest.fixture(scope="session")
def command():
    path = BUILD_DIR / "app" / "sightline"
    if not path.is_file():
        pytest.skip(f"the sightline command is not built ({path})")
    return path


@pytest.fixture(scope="session")
def default_scene():
    return sightline.Scene.load(DEFAULT_SCENE)


@pytest.fixture(scope="session")
def default_renderer(default_scene):
    return sightline.Renderer(default_scene)


def grid_scene(n=8, seed=1):
    """n x n unit quads (two triangles each) in z = 0 with random heights per vertex (seeded)."""
    rng = np.random.default_rng(seed)
    xs, ys = np.meshgrid(np.arange(n + 1, dtype=np.float64), np.arange(n + 1, dtype=np.float64))
    vertices = np.stack([xs.ravel(), ys.ravel(), 0.2 * rng.random((n + 1) ** 2)], axis=1)
    faces = []
    for y in range(n):
        for x in range(n):
            a = y * (n + 1) + x
            faces += [[a, a + 1, a + n + 2], [a, a + n + 2, a + n + 1]]
    return vertices, np.array(faces, dtype=np.int64)


def grid_camera(n=8, width=160, height=120):
    """A camera above the grid of grid_scene, looking down at its centre."""
    c = n / 2
    return sightline.Camera((c + 1.0, c - 2.0, 1.6 * n), (c, c, 0.0), (0, 1, 0), 50.0, width, height, 0.1, 100.0)


@pytest.fixture(scope="session")
def small_scene():
    vertices, faces = grid_scene()
    return sightline.Scene.from_arrays(vertices, faces, name="grid")


def runs_without_gil(call, min_seconds=0.3):
    """True when other Python threads ran during call() (the GIL was released for most of it).

    A second thread stamps the clock as fast as it can. A call holding the GIL lets it run only
    where the interpreter switches threads before the call starts (at most a switch interval,
    5 ms); so stamps in the middle of a call that lasts long enough mean the GIL was released.
    """
    stamps, stop = [], threading.Event()

    def stamp():
        while not stop.is_set():
            stamps.append(time.perf_counter())
            time.sleep(0)

    thread = threading.Thread(target=stamp)
    thread.start()
    try:
        start = time.perf_counter()
        call()
        end = time.perf_counter()
    finally:
        stop.set()
        thread.join()
    assert end - start >= min_seconds, f"the call took {end - start:.3f} s: too short to tell"
    margin = 0.25 * (end - start)
    return any(start + margin < t < end - margin for t in stamps)


def lasting(make_call, min_seconds=1.0):
    """make_call(n) for the first n in 1, 2, 4, ... whose call lasts min_seconds alone: a test of the
    GIL needs a call long enough to tell, whatever the speed of the machine. The target is three
    times what runs_without_gil asks, so a calibration slowed by a busy machine still leaves the
    measured call long enough."""
    n = 1
    while True:
        call = make_call(n)
        start = time.perf_counter()
        call()
        if time.perf_counter() - start >= min_seconds or n >= 1024:
            return call
        n *= 2


def tree_facts(tree):
    """A BSP tree's info without its build time: equal for equal trees (the bytes record the time)."""
    info = tree.info
    del info["stats"]["build_ms"]
    return info
