"""What the Python benchmarks share: the mesh to use, cameras around it, the machine's load."""

import os
import pathlib

import numpy as np

import sightline

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]


def shared_mesh(relative):
    """A shared mesh (../shared/meshes or $SIGHTLINE_SHARED_MESHES), or None."""
    root = pathlib.Path(os.environ.get("SIGHTLINE_SHARED_MESHES", SOURCE_DIR.parent / "shared" / "meshes"))
    path = root / relative
    return path if path.is_file() else None


def sphere_cameras(scene, n, width, height, distance=1.2):
    """n cameras on a Fibonacci sphere around the scene, each looking at its centre."""
    low, high = scene.bounds
    centre, diagonal = (low + high) / 2, float(np.linalg.norm(high - low))
    cameras = []
    for i in range(n):
        z = 1 - 2 * (i + 0.5) / n
        phi = i * np.pi * (3 - np.sqrt(5))
        direction = np.array([np.sqrt(1 - z * z) * np.cos(phi), z, np.sqrt(1 - z * z) * np.sin(phi)])
        up = (0, 1, 0) if abs(z) < 0.99 else (1, 0, 0)
        eye = centre + distance * diagonal * direction
        cameras.append(sightline.Camera(eye, centre, up, 45.0, width, height, 0.05 * diagonal, 3 * diagonal))
    return cameras


def load_average():
    return os.getloadavg()[0]
