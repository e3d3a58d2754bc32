#!/usr/bin/env python3
"""Writes the scenes of docs/performance.md's load-time and memory table: a hall whose floor is a
finely displaced grid (unique triangles) with many instances of one 20 480-triangle icosphere
(instanced triangles), as glTF nodes or as one EXT_mesh_gpu_instancing node.

  tools/scale_scenes.py OUT_DIR [--floor N] [--instances K] [--gpu-instancing] [--name NAME]

--floor N: an N x N quad grid (2 N^2 triangles; 1000 gives the issue's 2 M); --instances K
spheres. Pure Python (no numpy), deterministic (fixed seed); the files are not committed: they
are tens of megabytes and this script makes them in seconds.
"""
import argparse
import json
import math
import os
import random
import struct
from array import array


def icosphere(levels):
    t = (1.0 + 5 ** 0.5) / 2.0
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
             (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    verts = [tuple(c / math.sqrt(sum(x * x for x in v)) for c in v) for v in verts]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        cache = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = [(verts[a][i] + verts[b][i]) / 2 for i in range(3)]
                n = math.sqrt(sum(x * x for x in m))
                verts.append(tuple(x / n for x in m))
                cache[key] = len(verts) - 1
            return cache[key]

        nxt = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nxt += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = nxt
    return verts, faces


def floor_grid(n, size):
    """An n x n quad grid over [-size/2, size/2]^2 (xz), gently displaced in y."""
    pos, nrm, idx = array('f'), array('f'), array('I')
    h = size / n
    for j in range(n + 1):
        z = -size / 2 + j * h
        for i in range(n + 1):
            x = -size / 2 + i * h
            y = 0.05 * math.sin(0.7 * x) * math.cos(0.9 * z) + 0.01 * math.sin(13 * x + 7 * z)
            dx = 0.035 * math.cos(0.7 * x) * math.cos(0.9 * z) + 0.13 * math.cos(13 * x + 7 * z)
            dz = -0.045 * math.sin(0.7 * x) * math.sin(0.9 * z) + 0.07 * math.cos(13 * x + 7 * z)
            ln = math.sqrt(dx * dx + 1 + dz * dz)
            pos.extend((x, y, z))
            nrm.extend((-dx / ln, 1 / ln, -dz / ln))
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            b, c, d = a + 1, a + n + 2, a + n + 1
            idx.extend((a, d, c, a, c, b))  # counter-clockwise seen from +y
    return pos, nrm, idx


class Bin:
    def __init__(self):
        self.data = bytearray()
        self.views, self.accessors = [], []

    def add(self, arr, count, kind, ctype, target=None, minmax=None):
        while len(self.data) % 4:
            self.data.append(0)
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(arr) * arr.itemsize}
        if target:
            view["target"] = target
        self.data += arr.tobytes()
        self.views.append(view)
        acc = {"bufferView": len(self.views) - 1, "componentType": ctype, "count": count,
               "type": kind}
        if minmax:
            acc["min"], acc["max"] = minmax
        self.accessors.append(acc)
        return len(self.accessors) - 1


def bounds(flat):
    xs, ys, zs = flat[0::3], flat[1::3], flat[2::3]
    return [min(xs), min(ys), min(zs)], [max(xs), max(ys), max(zs)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--floor", type=int, default=1000)
    ap.add_argument("--instances", type=int, default=1000)
    ap.add_argument("--gpu-instancing", action="store_true")
    ap.add_argument("--name", default=None)
    args = ap.parse_args()
    rng = random.Random(7)
    size = 100.0
    b = Bin()
    fpos, fnrm, fidx = floor_grid(args.floor, size)
    floor_attr = {"POSITION": b.add(fpos, len(fpos) // 3, "VEC3", 5126, 34962, bounds(fpos)),
                  "NORMAL": b.add(fnrm, len(fnrm) // 3, "VEC3", 5126, 34962)}
    floor_idx = b.add(fidx, len(fidx), "SCALAR", 5125, 34963)
    sv, sf = icosphere(5)  # 20 * 4^5 = 20 480 triangles
    spos = array('f', [c for v in sv for c in v])
    sidx = array('H', [i for f in sf for i in f])
    sphere_attr = {"POSITION": b.add(spos, len(sv), "VEC3", 5126, 34962, bounds(spos)),
                   "NORMAL": b.add(array('f', spos), len(sv), "VEC3", 5126, 34962)}
    sphere_idx = b.add(sidx, len(sidx), "SCALAR", 5123, 34963)

    placements = []
    for _ in range(args.instances):
        r = rng.uniform(0.3, 1.2)
        x, z = rng.uniform(-45, 45), rng.uniform(-45, 45)
        placements.append(((x, r, z), (r, r * rng.uniform(0.6, 1.4), r)))

    pitch = -math.atan2(30, 60)
    sun = math.radians(-60)
    nodes = [
        {"name": "floor", "mesh": 0},
        {"name": "camera", "camera": 0, "translation": [0, 30, 60],
         "rotation": [math.sin(pitch / 2), 0, 0, math.cos(pitch / 2)]},
        {"name": "sun", "extensions": {"KHR_lights_punctual": {"light": 0}},
         "rotation": [math.sin(sun / 2), 0, 0, math.cos(sun / 2)]},
    ]
    used = ["KHR_lights_punctual"]
    if args.gpu_instancing:
        t = array('f', [c for p, _ in placements for c in p])
        s = array('f', [c for _, sc in placements for c in sc])
        ext = {"attributes": {"TRANSLATION": b.add(t, len(placements), "VEC3", 5126),
                              "SCALE": b.add(s, len(placements), "VEC3", 5126)}}
        nodes.append({"name": "spheres", "mesh": 1, "extensions": {"EXT_mesh_gpu_instancing": ext}})
        used.append("EXT_mesh_gpu_instancing")
    else:
        for k, (p, sc) in enumerate(placements):
            nodes.append({"name": "sphere%d" % k, "mesh": 1, "translation": list(p),
                          "scale": list(sc)})
    name = args.name or "hall-%d-%d%s" % (args.floor, args.instances,
                                           "-gpu" if args.gpu_instancing else "")
    doc = {
        "asset": {"version": "2.0", "generator": "quartet tools/scale_scenes.py"},
        "extensionsUsed": used,
        "scene": 0,
        "scenes": [{"nodes": list(range(len(nodes)))}],
        "nodes": nodes,
        "meshes": [{"name": "floor", "primitives": [{"attributes": floor_attr, "indices": floor_idx,
                                                     "material": 0}]},
                   {"name": "sphere", "primitives": [{"attributes": sphere_attr,
                                                      "indices": sphere_idx, "material": 1}]}],
        "materials": [{"name": "floor", "pbrMetallicRoughness": {
                          "baseColorFactor": [0.6, 0.6, 0.55, 1], "metallicFactor": 0,
                          "roughnessFactor": 1}},
                      {"name": "sphere", "pbrMetallicRoughness": {
                          "baseColorFactor": [0.8, 0.3, 0.2, 1], "metallicFactor": 0,
                          "roughnessFactor": 0.4}}],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1,
                                                             "aspectRatio": 16 / 9}}],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "directional", "color": [1, 0.95, 0.9], "intensity": 2049}]}},
        "buffers": [{"uri": name + ".bin", "byteLength": len(b.data)}],
        "bufferViews": b.views,
        "accessors": b.accessors,
    }
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, name + ".bin"), "wb") as f:
        f.write(b.data)
    with open(os.path.join(args.out, name + ".gltf"), "w") as f:
        json.dump(doc, f)
    print(os.path.join(args.out, name + ".gltf"))


if __name__ == "__main__":
    main()
