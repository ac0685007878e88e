"""Errors handled by kind, not by message: a BSP file made for another scene (rebuild it), a frame
beyond the memory budget (render a smaller one) and an impossible camera (fix the input).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/error_kinds.py

Prints one line per case and exits 1 unless each error arrives as the class the program catches.
"""

import math
import sys
import tempfile
from pathlib import Path

import numpy as np

import sightline


def square(z):
    vertices = np.array([[-1, -1, z], [1, -1, z], [1, 1, z], [-1, 1, z]], dtype=np.float64)
    return sightline.Scene.from_arrays(vertices, np.array([[0, 1, 2], [0, 2, 3]], dtype=np.uint32))


def main():
    camera = sightline.Camera((0, 0, 5), (0, 0, 0), width=320, height=240, near=0.1, far=20)
    handled = []

    # A tree saved for one scene, loaded for another: FileStaleError, so the program rebuilds it.
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "square.bsp"
        sightline.build_bsp(square(0.0)).save(path)
        other = square(-1.0)
        try:
            tree = sightline.BspTree.load(path, other)
        except sightline.FileStaleError as e:  # also an OSError, as file errors always were
            print(f"stale BSP   handled by kind ({e.kind.name}): {e}")
            tree = sightline.build_bsp(other)
            tree.save(path)
            handled.append("stale")

    renderer = sightline.Renderer(other, bsp=tree)

    # A frame beyond the memory budget: BudgetExceededError (a MemoryError): render smaller.
    huge = sightline.Camera((0, 0, 5), (0, 0, 0), width=16384, height=16384, near=0.1, far=20)
    try:
        renderer.render(huge, memory_budget_bytes=64 << 20)
    except sightline.BudgetExceededError as e:
        print(f"budget      handled by kind ({e.kind.name}): {e}")
        renderer.render(camera, memory_budget_bytes=64 << 20)
        handled.append("budget")

    # An impossible camera (a NaN eye): InvalidArgumentError (a ValueError): the input is wrong.
    try:
        renderer.render(sightline.Camera((math.nan, 0, 5), (0, 0, 0), width=320, height=240))
    except sightline.InvalidArgumentError as e:
        print(f"bad camera  handled by kind ({e.kind.name}): {e}")
        handled.append("camera")

    print(f"sightline {sightline.__version__}: {3 - len(handled)} wrong kinds")
    return 0 if len(handled) == 3 else 1


if __name__ == "__main__":
    sys.exit(main())
