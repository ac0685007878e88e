#!/usr/bin/env python3
"""Writes the embedded default scene in data/default/ (deterministic; re-run to regenerate).

One file per format the engine reads, so the default job exercises every reader:
  torus.obj     closed torus of quads (fanned by the loader), ASCII OBJ
  sphere.ply    closed icosphere, binary little-endian PLY, interpenetrates the torus
  box.stl       closed cube, binary STL (the loader merges its equal positions)
  terrain.off   open height field under everything (an open mesh: never back-face culled)
  blade.ply     thin closed slab (ASCII PLY) that cuts through the sphere and the torus
  veil.obj      open translucent panel (opacity 0.5) in front of the group
"""
import math
import os
import struct

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "default")


def torus(major=1.0, minor=0.38, nu=40, nv=20):
    verts, faces = [], []
    for i in range(nu):
        u = 2 * math.pi * i / nu
        for j in range(nv):
            v = 2 * math.pi * j / nv
            r = major + minor * math.cos(v)
            verts.append((r * math.cos(u), minor * math.sin(v), r * math.sin(u)))
    for i in range(nu):
        for j in range(nv):
            a = i * nv + j
            b = ((i + 1) % nu) * nv + j
            c = ((i + 1) % nu) * nv + (j + 1) % nv
            d = i * nv + (j + 1) % nv
            faces.append((a, d, c, b))  # counter-clockwise seen from outside
    return verts, faces


def icosphere(subdivisions=3):
    t = (1 + 5 ** 0.5) / 2
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
             (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    verts = [tuple(c / math.sqrt(sum(x * x for x in v)) for c in v) for v in verts]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        cache, new_faces = {}, []

        def midpoint(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = [(verts[a][k] + verts[b][k]) / 2 for k in range(3)]
                n = math.sqrt(sum(x * x for x in m))
                verts.append(tuple(x / n for x in m))
                cache[key] = len(verts) - 1
            return cache[key]

        for a, b, c in faces:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            new_faces += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new_faces
    return verts, faces


def box(hx, hy, hz):
    verts = [(x, y, z) for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)]
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = []
    for a, b, c, d in quads:
        tris += [(a, b, c), (a, c, d)]
    return verts, tris


def terrain(n=36, size=7.0):
    verts, faces = [], []
    for i in range(n + 1):
        for j in range(n + 1):
            x = -size / 2 + size * i / n
            z = -size / 2 + size * j / n
            y = 0.12 * math.sin(1.7 * x) * math.cos(1.3 * z) + 0.05 * math.sin(3.1 * x + 0.7 * z)
            verts.append((x, y, z))
    for i in range(n):
        for j in range(n):
            a, b = i * (n + 1) + j, (i + 1) * (n + 1) + j
            faces += [(a, a + 1, b + 1), (a, b + 1, b)]
    return verts, faces


def write_obj(path, verts, faces, comment):
    with open(path, "w") as f:
        f.write(f"# {comment}\n")
        for v in verts:
            f.write("v %.9g %.9g %.9g\n" % v)
        for face in faces:
            f.write("f " + " ".join(str(i + 1) for i in face) + "\n")


def write_ply_binary(path, verts, faces, comment):
    with open(path, "wb") as f:
        header = ("ply\nformat binary_little_endian 1.0\ncomment %s\nelement vertex %d\n"
                  "property float x\nproperty float y\nproperty float z\nelement face %d\n"
                  "property list uchar int vertex_indices\nend_header\n") % (comment, len(verts), len(faces))
        f.write(header.encode("ascii"))
        for v in verts:
            f.write(struct.pack("<3f", *v))
        for face in faces:
            f.write(struct.pack("<B", len(face)) + struct.pack("<%di" % len(face), *face))


def write_ply_ascii(path, verts, faces, comment):
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\ncomment %s\nelement vertex %d\nproperty float x\nproperty float y\n"
                "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
                % (comment, len(verts), len(faces)))
        for v in verts:
            f.write("%.9g %.9g %.9g\n" % v)
        for face in faces:
            f.write("%d %s\n" % (len(face), " ".join(map(str, face))))


def write_off(path, verts, faces):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(verts), len(faces)))
        for v in verts:
            f.write("%.9g %.9g %.9g\n" % v)
        for face in faces:
            f.write("%d %s\n" % (len(face), " ".join(map(str, face))))


def write_stl_binary(path, verts, tris):
    with open(path, "wb") as f:
        f.write(b"Sightline default scene box".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for a, b, c in tris:
            pa, pb, pc = verts[a], verts[b], verts[c]
            u = [pb[k] - pa[k] for k in range(3)]
            w = [pc[k] - pa[k] for k in range(3)]
            n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
            length = math.sqrt(sum(x * x for x in n)) or 1.0
            f.write(struct.pack("<12fH", *(x / length for x in n), *pa, *pb, *pc, 0))


def main():
    os.makedirs(HERE, exist_ok=True)
    write_obj(os.path.join(HERE, "torus.obj"), *torus(), "Sightline default scene: torus, 40x20 quads")
    write_ply_binary(os.path.join(HERE, "sphere.ply"), *icosphere(3), "Sightline default scene: icosphere")
    write_stl_binary(os.path.join(HERE, "box.stl"), *box(0.5, 0.5, 0.5))
    write_off(os.path.join(HERE, "terrain.off"), *terrain())
    write_ply_ascii(os.path.join(HERE, "blade.ply"), *box(1.6, 0.03, 0.35), "Sightline default scene: thin slab")
    veil = ([(-1, -0.8, 0), (1, -0.8, 0), (1, 0.8, 0), (-1, 0.8, 0)], [(0, 1, 2, 3)])
    write_obj(os.path.join(HERE, "veil.obj"), *veil, "Sightline default scene: translucent panel")


if __name__ == "__main__":
    main()
