"""examples/python/face_visibility.py runs end to end: the CSV holds every triangle once, and the
PNG (gnuplot's, or the script's own writer when gnuplot is absent) is a valid image."""

import importlib.util
import os
import shutil
import struct
import subprocess
import sys
import zlib

import numpy as np
import pytest

import sightline
from conftest import DEFAULT_SCENE, SOURCE_DIR

EXAMPLE = SOURCE_DIR / "examples" / "python" / "face_visibility.py"


def png_size(path):
    """(width, height) of a PNG after checking its signature, chunk CRCs and that IDAT inflates."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, size = 8, b"", None
    while pos < len(data):
        (length,) = struct.unpack_from(">I", data, pos)
        kind, body = data[pos + 4 : pos + 8], data[pos + 8 : pos + 8 + length]
        assert struct.unpack_from(">I", data, pos + 8 + length)[0] == zlib.crc32(kind + body)
        if kind == b"IHDR":
            size = struct.unpack(">II", body[:8])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    assert zlib.decompress(idat)
    return size


@pytest.mark.parametrize("plotter", ["gnuplot", "own writer"])
def test_the_example_writes_the_histogram_as_csv_and_png(tmp_path, default_scene, plotter):
    env = dict(os.environ)
    if plotter == "gnuplot":
        if not shutil.which("gnuplot"):
            pytest.skip("gnuplot is not installed")
    else:
        env["PATH"] = ""  # no gnuplot: the script draws the bars itself
    out = tmp_path / "histogram.png"
    run = subprocess.run([sys.executable, EXAMPLE, DEFAULT_SCENE, "--views", "12", "--size", "96x64", "--out", out],
                         env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    table = np.loadtxt(out.with_suffix(".csv"), delimiter=",", skiprows=1, dtype=np.int64)
    assert table[:, 0].tolist() == list(range(13))
    # The histogram of the counts of the example's own cameras, computed here.
    spec = importlib.util.spec_from_file_location("face_visibility", EXAMPLE)
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    counts = sightline.Renderer(default_scene).visible_faces(example.sphere_cameras(default_scene, 12, 96, 64))
    np.testing.assert_array_equal(table[:, 1], np.bincount(counts, minlength=13))
    width, height = png_size(out)
    assert (width, height) == ((900, 500) if plotter == "gnuplot" else (800, 400))
    assert f"{default_scene.triangle_count} triangles, 12 views at 96x64" in run.stdout


ERROR_KINDS = SOURCE_DIR / "examples" / "python" / "error_kinds.py"


def test_the_error_kinds_example_handles_each_error_by_its_class():
    run = subprocess.run([sys.executable, ERROR_KINDS], capture_output=True, text=True, timeout=120,
                         env=dict(os.environ))
    assert run.returncode == 0, run.stdout + run.stderr
    assert "stale BSP   handled by kind (FileStale)" in run.stdout
    assert "budget      handled by kind (BudgetExceeded)" in run.stdout
    assert "bad camera  handled by kind (InvalidArgument)" in run.stdout
    assert run.stdout.rstrip().endswith(": 0 wrong kinds")
