"""Python's overhead on Renderer.render: the Python call against the same Renderer::render call
timed in C++ in this process (sightline._sightline._time_render), for a 1920x1080 id + depth frame.

    PYTHONPATH=build/python /usr/bin/python3 bench/python/python_overhead.py [--mesh objects/stanford_bunny.ply]

Calls alternate (Python, C++, Python, ...) so that load on the machine hits both alike; each run
reports medians over --frames calls of each, and the summary the median over --runs runs.
"""

import argparse
import statistics
import time

import sightline
from common import SOURCE_DIR, load_average, shared_mesh


def one_run(renderer, camera, frames, method):
    python_ms, cpp_ms, engine_ms = [], [], []
    for _ in range(frames):
        start = time.perf_counter()
        frame = renderer.render(camera, method, color=False)
        python_ms.append((time.perf_counter() - start) * 1e3)
        engine_ms.append(frame.stats["ms"])
        del frame  # freed outside the timed calls, as the C++ side frees its frame after its clock
        cpp_ms += sightline._sightline._time_render(renderer, camera, method, 1, color=False)
    return statistics.median(python_ms), statistics.median(cpp_ms), statistics.median(engine_ms)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mesh", default="objects/stanford_bunny.ply", help="a shared mesh (default scene when absent)")
    parser.add_argument("--method", default="zbuffer")
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--frames", type=int, default=30)
    args = parser.parse_args()
    path = shared_mesh(args.mesh) or SOURCE_DIR / "data" / "default" / "scene.json"
    scene = sightline.Scene.load(path)
    renderer = sightline.Renderer(scene)
    camera = sightline.Camera.framing(scene, 1920, 1080)
    renderer.prepare(args.method)
    one_run(renderer, camera, 3, args.method)  # warm the pools and caches
    print(f"{path.name}: {scene.triangle_count} triangles, {args.method} 1920x1080 id+depth, "
          f"load average {load_average():.1f}")
    overheads = []
    for run in range(args.runs):
        py, cpp, engine = one_run(renderer, camera, args.frames, args.method)
        overheads.append(100.0 * (py - cpp) / cpp)
        print(f"run {run + 1}: Python {py:.3f} ms, C++ {cpp:.3f} ms (engine stats.ms {engine:.3f}), "
              f"overhead {py - cpp:+.3f} ms = {overheads[-1]:+.2f}%")
    print(f"median overhead over {args.runs} runs: {statistics.median(overheads):+.2f}% "
          f"(load average {load_average():.1f})")


if __name__ == "__main__":
    main()
