#!/usr/bin/env python3
"""Writes scenes/data/default.glb, the small scene compiled into bvh_scenes.

Pure Python (struct, json, math): no third-party packages, deterministic output
(same bytes on every run). The scene is deliberately a small node hierarchy so
that loading it exercises the loader's numbering and transforms:

  scene 0 roots: [ground, props]
    ground (mesh "ground": 20x20 grid, uint16 indices)
    props  (TRS: rotation about y)
      knot      (mesh "knot": (2,3) torus knot tube, uint32 indices; TRS translate+scale)
      boxes     (translation) children box_a, box_b, box_c (one box mesh, 3 instances)
      ball      (matrix; mesh "ball" with 2 primitives: icosphere + cone)

Usage: python3 scripts/make_default_scene.py [out.glb]   (prints the triangle count)
"""
import json
import math
import struct
import sys
from pathlib import Path


def grid(n, size):
    verts, tris = [], []
    for j in range(n + 1):
        for i in range(n + 1):
            verts.append((-size + 2 * size * i / n, 0.0, -size + 2 * size * j / n))
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            b, c, d = a + 1, a + n + 1, a + n + 2
            tris += [(a, c, b), (b, c, d)]
    return verts, tris


def torus_knot(p, q, segments, sides, tube):
    def centre(t):
        r = 2.0 + math.cos(q * t)
        return (r * math.cos(p * t), math.sin(q * t), r * math.sin(p * t))

    verts, tris = [], []
    for s in range(segments):
        t = 2 * math.pi * s / segments
        c0 = centre(t)
        c1 = centre(t + 1e-3)
        tng = [c1[k] - c0[k] for k in range(3)]
        ln = math.sqrt(sum(x * x for x in tng))
        tng = [x / ln for x in tng]
        # Frame: any vector not parallel to the tangent, Gram-Schmidt.
        up = (0.0, 1.0, 0.0) if abs(tng[1]) < 0.9 else (1.0, 0.0, 0.0)
        d = sum(up[k] * tng[k] for k in range(3))
        n = [up[k] - d * tng[k] for k in range(3)]
        ln = math.sqrt(sum(x * x for x in n))
        n = [x / ln for x in n]
        b = [tng[1] * n[2] - tng[2] * n[1], tng[2] * n[0] - tng[0] * n[2], tng[0] * n[1] - tng[1] * n[0]]
        for k in range(sides):
            a = 2 * math.pi * k / sides
            ca, sa = math.cos(a), math.sin(a)
            verts.append(tuple(c0[m] + tube * (ca * n[m] + sa * b[m]) for m in range(3)))
    for s in range(segments):
        s1 = (s + 1) % segments
        for k in range(sides):
            k1 = (k + 1) % sides
            a, b2 = s * sides + k, s * sides + k1
            c, d = s1 * sides + k, s1 * sides + k1
            tris += [(a, c, b2), (b2, c, d)]
    return verts, tris


def box():
    verts = [(x, y, z) for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = []
    for a, b, c, d in quads:
        tris += [(a, b, c), (a, c, d)]
    return verts, tris


def icosphere(levels):
    t = (1 + math.sqrt(5)) / 2
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
             (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    verts = [tuple(c / math.sqrt(sum(x * x for x in v)) for c in v) for v in verts]
    tris = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
            (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
            (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        cache, out = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = [(verts[a][k] + verts[b][k]) / 2 for k in range(3)]
                ln = math.sqrt(sum(x * x for x in m))
                verts.append(tuple(x / ln for x in m))
                cache[key] = len(verts) - 1
            return cache[key]

        for a, b, c in tris:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            out += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        tris = out
    return verts, tris


def cone(sides):
    verts = [(0.0, 1.0, 0.0)] + [(math.cos(2 * math.pi * k / sides), 0.0, math.sin(2 * math.pi * k / sides))
                                 for k in range(sides)]
    tris = [(0, 1 + (k + 1) % sides, 1 + k) for k in range(sides)]
    return verts, tris


class Builder:
    def __init__(self):
        self.bin = bytearray()
        self.views, self.accessors = [], []

    def _view(self, data, target):
        while len(self.bin) % 4:
            self.bin.append(0)
        self.views.append({"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data), "target": target})
        self.bin += data
        return len(self.views) - 1

    def positions(self, verts):
        data = b"".join(struct.pack("<3f", *v) for v in verts)
        f = [struct.unpack("<3f", struct.pack("<3f", *v)) for v in verts]
        lo = [min(v[k] for v in f) for k in range(3)]
        hi = [max(v[k] for v in f) for k in range(3)]
        self.accessors.append({"bufferView": self._view(data, 34962), "componentType": 5126,
                               "count": len(verts), "type": "VEC3", "min": lo, "max": hi})
        return len(self.accessors) - 1

    def indices(self, tris, wide):
        flat = [i for t in tris for i in t]
        fmt, ctype = ("<I", 5125) if wide else ("<H", 5123)
        data = b"".join(struct.pack(fmt, i) for i in flat)
        self.accessors.append({"bufferView": self._view(data, 34963), "componentType": ctype,
                               "count": len(flat), "type": "SCALAR"})
        return len(self.accessors) - 1

    def primitive(self, mesh, wide):
        verts, tris = mesh
        return {"attributes": {"POSITION": self.positions(verts)}, "indices": self.indices(tris, wide), "mode": 4}


def quat_y(deg):
    a = math.radians(deg) / 2
    return [0.0, math.sin(a), 0.0, math.cos(a)]


def main():
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent / "scenes/data/default.glb"
    b = Builder()
    meshes = [
        {"name": "ground", "primitives": [b.primitive(grid(20, 6.0), wide=False)]},
        {"name": "knot", "primitives": [b.primitive(torus_knot(2, 3, 160, 12, 0.45), wide=True)]},
        {"name": "box", "primitives": [b.primitive(box(), wide=False)]},
        {"name": "ball", "primitives": [b.primitive(icosphere(2), wide=False), b.primitive(cone(24), wide=False)]},
    ]
    nodes = [
        {"name": "ground", "mesh": 0},                                                     # 0
        {"name": "props", "rotation": quat_y(30.0), "children": [2, 3, 7]},                # 1
        {"name": "knot", "mesh": 1, "translation": [0.0, 2.2, 0.0], "scale": [0.6, 0.6, 0.6]},  # 2
        {"name": "boxes", "translation": [-3.5, 0.5, 2.0], "children": [4, 5, 6]},          # 3
        {"name": "box_a", "mesh": 2},                                                       # 4
        {"name": "box_b", "mesh": 2, "translation": [1.2, 0.0, 0.3], "rotation": quat_y(20.0)},  # 5
        {"name": "box_c", "mesh": 2, "translation": [0.5, 1.0, 0.1], "scale": [0.7, 0.7, 0.7]},  # 6
        {"name": "ball", "mesh": 3,
         "matrix": [0.8, 0, 0, 0, 0, 0.8, 0, 0, 0, 0, 0.8, 0, 3.5, 0.8, -2.0, 1]},         # 7
    ]
    gltf = {
        "asset": {"version": "2.0", "generator": "bvhsim scripts/make_default_scene.py"},
        "scene": 0,
        "scenes": [{"name": "default", "nodes": [0, 1]}],
        "nodes": nodes,
        "meshes": meshes,
        "accessors": b.accessors,
        "bufferViews": b.views,
        "buffers": [{"byteLength": len(b.bin)}],
    }
    js = json.dumps(gltf, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    binc = bytes(b.bin) + b"\0" * (-len(b.bin) % 4)
    total = 12 + 8 + len(js) + 8 + len(binc)
    glb = struct.pack("<4sII", b"glTF", 2, total) + struct.pack("<I4s", len(js), b"JSON") + js \
        + struct.pack("<I4s", len(binc), b"BIN\0") + binc
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_bytes(glb)

    # Triangle count as the loader numbers them (every node instance counts).
    per_mesh = [sum(b.accessors[p["indices"]]["count"] // 3 for p in m["primitives"]) for m in meshes]
    tris = sum(per_mesh[n["mesh"]] for n in nodes if "mesh" in n)
    print(f"{out}: {len(glb)} bytes, {tris} triangles")


if __name__ == "__main__":
    main()
