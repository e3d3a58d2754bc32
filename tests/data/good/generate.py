#!/usr/bin/env python3
"""Writes quad_external.gltf + quad_external.bin: a floor quad (y = 0, facing +y) lit by an
emissive quad at y = 2 facing down, with one perspective camera. Run from any directory."""
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

floor = [(-1, 0, -1), (-1, 0, 1), (1, 0, 1), (1, 0, -1)]
lamp = [(-0.25, 2, -0.25), (0.25, 2, -0.25), (0.25, 2, 0.25), (-0.25, 2, 0.25)]
up, down = [(0, 1, 0)] * 4, [(0, -1, 0)] * 4
indices = [0, 1, 2, 0, 2, 3]

blob = b""
views = []
for block in (floor, up, lamp, down):
    views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": 48})
    blob += b"".join(struct.pack("<3f", *v) for v in block)
views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": 12})
blob += struct.pack("<6H", *indices)


def vec3(view, pts):
    acc = {"bufferView": view, "componentType": 5126, "count": 4, "type": "VEC3"}
    if pts is not None:
        acc["min"] = [min(p[i] for p in pts) for i in range(3)]
        acc["max"] = [max(p[i] for p in pts) for i in range(3)]
    return acc


doc = {
    "asset": {"version": "2.0", "generator": "tests/data/good/generate.py"},
    "buffers": [{"byteLength": len(blob), "uri": "quad_external.bin"}],
    "bufferViews": views,
    "accessors": [vec3(0, floor), vec3(1, None), vec3(2, lamp), vec3(3, None),
                  {"bufferView": 4, "componentType": 5123, "count": 6, "type": "SCALAR"}],
    "materials": [
        {"name": "floor", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1],
                                                   "metallicFactor": 0, "roughnessFactor": 1}},
        {"name": "lamp", "emissiveFactor": [1, 1, 1],
         "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0}},
    ],
    "meshes": [
        {"name": "floor", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1},
                                          "indices": 4, "material": 0}]},
        {"name": "lamp", "primitives": [{"attributes": {"POSITION": 2, "NORMAL": 3},
                                         "indices": 4, "material": 1}]},
    ],
    "cameras": [{"name": "view", "type": "perspective",
                 "perspective": {"yfov": 0.7, "znear": 0.01, "aspectRatio": 1.0}}],
    "nodes": [{"mesh": 0}, {"mesh": 1}, {"camera": 0, "translation": [0, 1, 4]}],
    "scenes": [{"nodes": [0, 1, 2]}],
    "scene": 0,
}

with open(os.path.join(HERE, "quad_external.bin"), "wb") as f:
    f.write(blob)
with open(os.path.join(HERE, "quad_external.gltf"), "w") as f:
    json.dump(doc, f, indent=1)
    f.write("\n")
