"""Views per second of Renderer.visible_faces: 1000 views at 640x480 of a ~100k-triangle shared
mesh (objects/nefertiti.ply, 99,938 triangles), cameras on a sphere around it.

    PYTHONPATH=build/python /usr/bin/python3 bench/python/visible_faces_rate.py [--views 1000] [--runs 3]

Reports each run's rate and the median; also the per-frame cost from the engine's statistics.
--one-at-a-time calls visible_faces once per view instead (each frame alone on all threads, as
the engine rendered views before it rendered several at once), for comparison.
"""

import argparse
import statistics
import sys
import time

import numpy as np

import sightline
from common import load_average, shared_mesh, sphere_cameras


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mesh", default="objects/nefertiti.ply")
    parser.add_argument("--views", type=int, default=1000)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--width", type=int, default=640)
    parser.add_argument("--height", type=int, default=480)
    parser.add_argument("--threads", type=int, default=0, help="RenderOptions.threads (0: all cores)")
    parser.add_argument("--one-at-a-time", action="store_true", help="one visible_faces call per view")
    args = parser.parse_args()
    path = shared_mesh(args.mesh)
    if path is None:
        sys.exit(f"{args.mesh}: not found among the shared meshes (set SIGHTLINE_SHARED_MESHES)")
    scene = sightline.Scene.load(path)
    renderer = sightline.Renderer(scene)
    cameras = sphere_cameras(scene, args.views, args.width, args.height)
    renderer.visible_faces(cameras[:10], threads=args.threads)  # warm the pools
    frame = renderer.render(cameras[0], color=False, threads=args.threads)
    stages = {k: frame.stats[k] for k in ("transform_ms", "setup_ms", "raster_ms")}
    print(f"{path.name}: {scene.triangle_count} triangles, {args.views} views at {args.width}x{args.height}, "
          f"one frame {frame.stats['ms']:.2f} ms ({', '.join(f'{k} {v:.2f}' for k, v in stages.items())}), "
          f"load average {load_average():.1f}")
    rates = []
    for run in range(args.runs):
        start = time.perf_counter()
        if args.one_at_a_time:
            counts = sum(renderer.visible_faces(c, threads=args.threads) for c in cameras)
        else:
            counts = renderer.visible_faces(cameras, threads=args.threads)
        seconds = time.perf_counter() - start
        rates.append(args.views / seconds)
        print(f"run {run + 1}: {seconds:.2f} s, {rates[-1]:.0f} views/s; "
              f"{np.count_nonzero(counts)} of {scene.triangle_count} triangles seen")
    print(f"median: {statistics.median(rates):.0f} views/s over {args.runs} runs (load average {load_average():.1f})")


if __name__ == "__main__":
    main()
