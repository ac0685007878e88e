"""Per-face visibility over many views on a Dask cluster: views in chunks, counts summed across workers.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/dask_survey.py \
        ../shared/meshes/objects/nefertiti.ply --views 1000 --workers 2 --out out/dask_survey.npy

Places cameras on a sphere around the mesh (as face_visibility.py does), splits them into chunks of
--chunk views (one task each; by default four per worker) and counts, for every triangle, how many
views see it (Renderer.visible_faces; --mode sampled: it wins a pixel centre, --mode exact: it has
any visible area, from the BSP tree). The Renderer is sent once to every worker (Client.scatter
with broadcast=True) and stays in the worker's memory, so each worker builds its BVH or BSP tree
once, on its first chunk, and every later chunk reuses it. The chunks' uint32 counts are added on the
workers, a few at a time, and only the total comes back: exact integers, so the result is the same
for any split and any number of workers, and equals one process's visible_faces. With
--scheduler ADDRESS the work goes to a running cluster (`dask scheduler`, then one `dask worker
ADDRESS --nthreads 1 --no-nanny` per core on each machine, every one able to import sightline:
without a nanny for its MALLOC_TRIM_THRESHOLD_, see local_cluster); else a LocalCluster of --workers processes on
127.0.0.1 is started for the run. The counts are written as .npy (or as CSV, triangle,views, when
--out ends in .csv); --compare also runs one process's visible_faces and checks that the counts
are equal.

Needs Debian's python3-dask and python3-distributed (2022.12).
"""

import argparse
import os
import pathlib
import sys
import time

import numpy as np

import sightline

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from face_visibility import sphere_cameras  # noqa: E402  (the same views as the one-process example)


def count_chunk(renderer, cameras, mode, method, options):
    """Runs on a worker: the chunk's per-triangle counts, uint32 [M]. `renderer` is the worker's own copy,
    the same object for every chunk on that worker, so the BVH or BSP tree it builds on first use stays."""
    return renderer.visible_faces(cameras, method, mode=mode, **options)


def add_counts(*parts):
    """Runs on a worker: the sum of a few chunks' counts, uint32 (a survey of under 2**32 views cannot overflow)."""
    total = parts[0].copy()
    for part in parts[1:]:
        total += part
    return total


def ship_renderer(client, renderer, build_bsp=False):
    """The renderer sent once to every worker of `client`: a Future to pass to survey() (as many times as
    wanted). build_bsp=True builds the BSP tree here first and sends it with the scene (one build for the
    whole cluster, tens of MB sent per worker); by default each worker builds its own on its first exact
    chunk (the same tree: the build is deterministic).

    On a cluster whose active memory manager runs (distributed's default), the copies no task waits
    for are dropped between surveys, and survey() sends the renderer again where it was dropped: the
    counts are the same, the sending and any BSP build are repeated. local_cluster() turns it off; for
    a scheduler of your own, start it with distributed.scheduler.active-memory-manager.start: false."""
    if build_bsp:
        renderer.bsp()
    return client.scatter(renderer, broadcast=True, hash=False)


def survey(client, renderer, cameras, mode="sampled", chunk=None, method="zbuffer", fan_in=8, timeout=None,
           **options):
    """For every triangle, how many of `cameras` see it: uint32 [M], equal to
    renderer.visible_faces(cameras, method, mode=mode, **options) in one process.

    renderer: a sightline.Renderer (sent to the workers for this call) or the Future of ship_renderer.
    chunk: views per task; None: four tasks per worker, enough to even out a slower worker. Tasks cost
    milliseconds each: 1,000 sampled 640x480 views of a 100k-triangle mesh on two workers took 3.5 s in
    chunks of 10 against 2.7 s in chunks of 250. fan_in: chunks' counts added per reduction task.
    options: render options of visible_faces (threads=1 suits a worker with one thread per core).
    timeout: seconds to wait for the result (None: no limit); raises TimeoutError when exceeded, and
    a worker's exception as is.
    """
    if chunk is None:
        workers = max(1, len(client.scheduler_info()["workers"]))
        chunk = max(1, -(-len(cameras) // (4 * workers)))
    if chunk < 1 or fan_in < 2:
        raise ValueError(f"survey: chunk must be >= 1 and fan_in >= 2, got chunk={chunk}, fan_in={fan_in}")
    if not cameras:
        raise ValueError("survey: no cameras")
    shipped = ship_renderer(client, renderer) if isinstance(renderer, sightline.Renderer) else renderer
    # One task per chunk of views, then sums of fan_in parts on the workers until one array is left.
    parts = [client.submit(count_chunk, shipped, cameras[i : i + chunk], mode, method, options, pure=False)
             for i in range(0, len(cameras), chunk)]
    while len(parts) > 1:
        parts = [client.submit(add_counts, *parts[i : i + fan_in], pure=False) for i in range(0, len(parts), fan_in)]
    return parts[0].result(timeout=timeout)


def write_counts(path, counts):
    """counts as .npy, or as CSV (triangle,views) when the path ends in .csv."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix == ".csv":
        np.savetxt(path, np.column_stack([np.arange(len(counts)), counts]), fmt="%d", delimiter=",",
                   header="triangle,views", comments="")
    else:
        np.save(path, counts)


def local_cluster(workers):
    """A LocalCluster of `workers` processes of one thread each on 127.0.0.1, without a dashboard and with
    no fixed port (two at once on a machine do not collide).

    Dask's nanny starts its workers with MALLOC_TRIM_THRESHOLD_=65536 (glibc hands freed memory back
    to the system eagerly); exact mode allocates as it clips fragments and ran 40% slower with it (48
    exact 640x480 views of nefertiti on two workers: 11.0 s against 7.8 s), so these workers keep
    glibc's default.

    The scheduler's active memory manager is off: it drops every replica but one of a key no task is
    waiting for, every 2 s, so between surveys it would take the renderer ship_renderer broadcast from
    all workers but one, and the next survey would send it again (and rebuild its BSP tree)."""
    import dask
    from distributed import LocalCluster

    environ = dict(dask.config.get("distributed.nanny.pre-spawn-environ"))
    environ.pop("MALLOC_TRIM_THRESHOLD_", None)
    config = {"distributed.nanny.pre-spawn-environ": environ,  # read when the nannies are made
              "distributed.scheduler.active-memory-manager.start": False}  # read when the scheduler is
    with dask.config.set(config):
        # No dashboard; the scheduler's HTTP server (health checks) on a free loopback port, not on 8787.
        return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                            dashboard_address=None, scheduler_kwargs={"dashboard_address": "127.0.0.1:0"})


def connect(args):
    """(client, cluster or None): a Client of the scheduler at --scheduler, else of a new local_cluster."""
    from distributed import Client

    if args.scheduler:
        client = Client(args.scheduler, timeout=60)
        client.wait_for_workers(1, timeout=60)  # a clear TimeoutError rather than scatter's "No valid workers"
        return client, None
    cluster = local_cluster(args.workers)
    return Client(cluster, timeout=60), cluster


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", nargs="?", default="../shared/meshes/objects/stanford_bunny.ply")
    parser.add_argument("--views", type=int, default=1000)
    parser.add_argument("--size", default="640x480", help="WIDTHxHEIGHT of each view")
    parser.add_argument("--mode", default="sampled", choices=["sampled", "exact"])
    parser.add_argument("--method", default="zbuffer", choices=sightline.methods(), help="sampled mode's renderer")
    parser.add_argument("--chunk", type=int, help="views per task (default: four tasks per worker)")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="LocalCluster worker processes, one thread each (default: one per core)")
    parser.add_argument("--threads", type=int, default=1, help="visible_faces threads per task")
    parser.add_argument("--ship-bsp", action="store_true",
                        help="exact mode: build the BSP tree here and send it (default: each worker builds its own)")
    parser.add_argument("--compare", action="store_true", help="also run one process's visible_faces and compare")
    parser.add_argument("--timeout", type=float, default=None, help="seconds to wait for the survey")
    parser.add_argument("--out", default="out/dask_survey.npy")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))

    scene = sightline.Scene.load(args.mesh)
    renderer = sightline.Renderer(scene)
    cameras = sphere_cameras(scene, args.views, width, height)
    start = time.perf_counter()
    client, cluster = connect(args)
    try:
        workers = len(client.scheduler_info()["workers"])
        up = time.perf_counter()
        shipped = ship_renderer(client, renderer, build_bsp=args.ship_bsp and args.mode == "exact")
        counts = survey(client, shipped, cameras, args.mode, args.chunk, args.method, timeout=args.timeout,
                        threads=args.threads)
        done = time.perf_counter()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    write_counts(args.out, counts)
    seen = int(np.count_nonzero(counts))
    print(f"{pathlib.Path(args.mesh).name}: {len(cameras)} views at {args.size} ({args.mode}) on {workers} workers in "
          f"{done - up:.2f} s (cluster up in {up - start:.2f} s): {seen} of {scene.triangle_count} triangles seen "
          f"({100 * seen / scene.triangle_count:.1f}%), {int(counts.sum())} view-triangle pairs; wrote {args.out}")
    if args.compare:
        start = time.perf_counter()
        alone = sightline.Renderer(scene).visible_faces(cameras, args.method, mode=args.mode)
        print(f"one process (all cores): {time.perf_counter() - start:.2f} s, counts "
              f"{'equal' if np.array_equal(alone, counts) else 'DIFFER'}")
        if not np.array_equal(alone, counts):
            sys.exit(1)


if __name__ == "__main__":
    main()
