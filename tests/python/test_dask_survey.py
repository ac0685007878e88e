"""examples/python/dask_survey.py on two local worker processes over loopback: the per-face counts summed
across workers equal one process's Renderer.visible_faces, sampled and exact, and the script runs end
to end. Skipped when dask.distributed is not installed (Debian's python3-dask, python3-distributed)."""

import importlib.util
import os
import subprocess
import sys
import time

import numpy as np
import pytest

import sightline
from conftest import DEFAULT_SCENE, SOURCE_DIR

try:
    import distributed
except ImportError as error:
    pytest.skip(f"dask.distributed is not importable ({error}): install python3-dask python3-distributed",
                allow_module_level=True)

EXAMPLE = SOURCE_DIR / "examples" / "python" / "dask_survey.py"
# tornado 6.2 (Debian 12) warns of its own make_current under Python 3.11: not the test's concern.
pytestmark = pytest.mark.filterwarnings("ignore:make_current is deprecated:DeprecationWarning")
TIMEOUT = 120  # seconds for any one call to the cluster: a hung worker fails the test, not the CI job


@pytest.fixture(scope="module")
def example():
    # Not registered in sys.modules, so cloudpickle sends the example's functions to the workers by value.
    spec = importlib.util.spec_from_file_location("dask_survey", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def client(example):
    cluster = example.local_cluster(2)  # two processes of one thread each, on 127.0.0.1
    try:
        with distributed.Client(cluster, timeout=TIMEOUT) as client:
            client.wait_for_workers(2, timeout=TIMEOUT)
            yield client
    finally:
        cluster.close(timeout=TIMEOUT)


def test_the_local_cluster_is_two_one_thread_processes_without_the_nannys_trim_threshold(client):
    workers = client.scheduler_info()["workers"].values()
    assert [w["nthreads"] for w in workers] == [1, 1] and all(w["host"] == "127.0.0.1" for w in workers)
    assert len(set(client.run(os.getpid).values())) == 2
    trim = client.run(lambda: os.environ.get("MALLOC_TRIM_THRESHOLD_"))
    assert "65536" not in trim.values(), trim  # it slows exact mode by 40% (see local_cluster)
    assert not client.amm.running()  # it would drop the shipped renderer's copies between surveys
    http_port = client.scheduler_info()["services"]["dashboard"]
    assert http_port != 8787 and client.scheduler_info()["address"].startswith("tcp://127.0.0.1:")


@pytest.fixture(scope="module")
def cameras(example, default_scene):
    return example.sphere_cameras(default_scene, 30, 160, 120)


@pytest.fixture(scope="module")
def shipped(example, client, default_scene):
    return example.ship_renderer(client, sightline.Renderer(default_scene))


@pytest.mark.parametrize("mode", ["sampled", "exact"])
def test_counts_summed_across_two_workers_equal_one_process(example, client, shipped, cameras, default_scene,
                                                            default_renderer, mode):
    alone = default_renderer.visible_faces(cameras, mode=mode)
    with distributed.get_task_stream(client) as tasks:
        counts = example.survey(client, shipped, cameras, mode=mode, chunk=2, timeout=TIMEOUT, threads=1)
    assert counts.dtype == np.uint32 and counts.shape == (default_scene.triangle_count,)
    np.testing.assert_array_equal(counts, alone)
    assert 0 < np.count_nonzero(counts) and counts.max() <= len(cameras)
    chunks = [t for t in tasks.data if t["key"].startswith("count_chunk")]
    assert len(chunks) == 15 and len({t["worker"] for t in chunks}) == 2  # both processes counted views


def test_each_worker_keeps_the_one_renderer_it_was_sent(example, client, shipped, cameras):
    # After an exact survey every worker's stored Renderer has its BSP tree: the chunks ran on that
    # object (a copy per task would have built its tree and dropped it), so the tree was built once.
    example.survey(client, shipped, cameras[:4], mode="exact", chunk=1, timeout=TIMEOUT, threads=1)
    time.sleep(2.5)  # past the interval at which a running active memory manager would drop a copy
    key = shipped.key
    has_bsp = client.run(lambda dask_worker: dask_worker.data[key].has_bsp)
    assert sorted(has_bsp.values()) == [True, True]


def test_a_split_into_uneven_chunks_gives_the_same_counts(example, client, shipped, cameras):
    whole = example.survey(client, shipped, cameras, chunk=len(cameras), timeout=TIMEOUT)
    uneven = example.survey(client, shipped, cameras, chunk=7, fan_in=2, timeout=TIMEOUT)
    np.testing.assert_array_equal(whole, uneven)
    np.testing.assert_array_equal(whole, example.survey(client, shipped, cameras, timeout=TIMEOUT))  # 4 per worker
    with pytest.raises(ValueError, match="chunk must be >= 1"):
        example.survey(client, shipped, cameras, chunk=0)


def test_the_script_writes_the_counts_of_its_cameras(tmp_path, example, default_scene, default_renderer):
    out = tmp_path / "counts.csv"
    run = subprocess.run([sys.executable, EXAMPLE, DEFAULT_SCENE, "--views", "10", "--size", "96x64", "--mode", "exact",
                          "--workers", "2", "--chunk", "3", "--timeout", str(TIMEOUT), "--out", out],
                         env=dict(os.environ), capture_output=True, text=True, timeout=3 * TIMEOUT)
    assert run.returncode == 0, run.stdout + run.stderr
    table = np.loadtxt(out, delimiter=",", skiprows=1, dtype=np.int64)
    assert table[:, 0].tolist() == list(range(default_scene.triangle_count))
    expected = default_renderer.visible_faces(example.sphere_cameras(default_scene, 10, 96, 64), mode="exact")
    np.testing.assert_array_equal(table[:, 1], expected)
    seen = np.count_nonzero(expected)
    assert "10 views at 96x64 (exact) on 2 workers" in run.stdout
    assert f"{seen} of {default_scene.triangle_count} triangles seen" in run.stdout
