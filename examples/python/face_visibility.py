"""Per-face visibility of a mesh over many views, as a histogram plot.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/face_visibility.py \
        ../shared/meshes/objects/stanford_bunny.ply --views 500 --out out/face_visibility.png

Loads the mesh, places cameras on a sphere around it, counts for every triangle how many views
see it (Renderer.visible_faces: at least one pixel centre won) and plots how many triangles are
seen by 0, 1, 2, ... views. The plot is drawn by gnuplot when it is installed, else by the small
PNG writer below (bars only). The counts are written beside it as CSV.
"""

import argparse
import pathlib
import shutil
import struct
import subprocess
import sys
import zlib

import numpy as np

import sightline


def sphere_cameras(scene, n, width, height):
    """n cameras on a Fibonacci sphere around the scene, each looking at its centre."""
    low, high = scene.bounds
    centre, diagonal = (low + high) / 2, float(np.linalg.norm(high - low))
    cameras = []
    for i in range(n):
        z = 1 - 2 * (i + 0.5) / n
        phi = i * np.pi * (3 - np.sqrt(5))
        direction = np.array([np.sqrt(1 - z * z) * np.cos(phi), z, np.sqrt(1 - z * z) * np.sin(phi)])
        up = (0, 1, 0) if abs(z) < 0.99 else (1, 0, 0)
        cameras.append(sightline.Camera(centre + 1.2 * diagonal * direction, centre, up, 45.0, width, height,
                                        0.05 * diagonal, 3 * diagonal))
    return cameras


def progress_bar(total):
    """A progress= callable: tqdm when it is installed, else a line on stderr."""
    try:
        from tqdm import tqdm
    except ImportError:
        step = max(1, total // 10)
        return lambda done, total: done % step and done != total or print(f"views {done}/{total}", file=sys.stderr)
    bar = tqdm(total=total, unit="view")
    return lambda done, total: bar.update(done - bar.n)


def write_png(path, rgb):
    """An 8-bit RGB image [H, W, 3] as PNG: signature, IHDR, one zlib IDAT, IEND."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    height, width, _ = rgb.shape
    rows = np.hstack([np.zeros((height, 1), np.uint8), rgb.reshape(height, width * 3)])  # filter 0 per row
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(rows.tobytes(), 9)) + chunk(b"IEND", b"")
    pathlib.Path(path).write_bytes(png)


def plot_bars(path, histogram, width=800, height=400):
    """The histogram as bars on white, log-scaled heights (no text: gnuplot draws the labelled plot)."""
    image = np.full((height, width, 3), 255, np.uint8)
    heights = np.log1p(histogram) / np.log1p(histogram.max()) * (height - 20)
    edges = np.linspace(10, width - 10, len(histogram) + 1).astype(int)
    for count, (x0, x1), h in zip(histogram, zip(edges[:-1], edges[1:]), heights):
        if count:
            image[height - 10 - int(h) : height - 10, x0 : max(x1 - 1, x0 + 1)] = (60, 110, 200)
    image[height - 10, 10 : width - 10] = 0  # the axis
    write_png(path, image)


def plot_gnuplot(path, csv, title, views):
    script = (
        f"set terminal pngcairo size 900,500; set output '{path}'; set datafile separator ',';"
        f"set title '{title}' noenhanced; set xlabel 'views that see the triangle'; set ylabel 'triangles';"
        f"set logscale y; set yrange [0.5:*]; set xrange [-0.5:{views + 0.5}];"
        "set style fill solid 0.8; set boxwidth 0.9 relative;"
        f"plot '{csv}' skip 1 using 1:($2 > 0 ? $2 : 1/0) with boxes lc rgb '#3c6ec8' notitle"
    )
    subprocess.run(["gnuplot", "-e", script], check=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", nargs="?", default="../shared/meshes/objects/stanford_bunny.ply")
    parser.add_argument("--views", type=int, default=500)
    parser.add_argument("--size", default="640x480", help="WIDTHxHEIGHT of each view")
    parser.add_argument("--method", default="zbuffer", choices=sightline.methods())
    parser.add_argument("--out", default="out/face_visibility.png")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))

    scene = sightline.Scene.load(args.mesh)
    renderer = sightline.Renderer(scene)
    cameras = sphere_cameras(scene, args.views, width, height)
    counts = renderer.visible_faces(cameras, args.method, progress=progress_bar(len(cameras)))

    histogram = np.bincount(counts, minlength=args.views + 1)
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    csv = out.with_suffix(".csv")
    np.savetxt(csv, np.column_stack([np.arange(len(histogram)), histogram]), fmt="%d", delimiter=",",
               header="views,triangles", comments="")
    title = f"{pathlib.Path(args.mesh).name}: {scene.triangle_count} triangles, {args.views} views at {args.size}"
    if shutil.which("gnuplot"):
        plot_gnuplot(out, csv, title, args.views)
    else:
        plot_bars(out, histogram)
    never = int(histogram[0])
    print(f"{title}: {never} triangles ({100 * never / scene.triangle_count:.1f}%) seen by no view, "
          f"median {int(np.median(counts))} views per triangle, at most {int(counts.max())}; wrote {out} and {csv}")


if __name__ == "__main__":
    main()
