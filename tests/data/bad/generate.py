#!/usr/bin/env python3
"""Regenerates the malformed glTF corpus in this directory (see README.md for the list).

Each file starts from one small valid scene (a triangle lit by a point light) and breaks one
thing. tests/scene/gltf_bad_input_test.cpp expects each file to fail with SceneError.
"""
import base64
import copy
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def pack_floats(values):
    return b"".join(struct.pack("<f", v) for v in values)


def data_uri(blob):
    return "data:application/octet-stream;base64," + base64.b64encode(blob).decode()


TRIANGLE = [0, 0, 0, 1, 0, 0, 0, 1, 0]


def base(positions=TRIANGLE, extra=b""):
    """A valid scene: one triangle (accessor 0), indices u16 (accessor 1), a point light."""
    blob = pack_floats(positions) + struct.pack("<3H", 0, 1, 2) + b"\0\0" + extra
    return {
        "asset": {"version": "2.0"},
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": 5}]}},
        "buffers": [{"byteLength": len(blob), "uri": data_uri(blob)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 6},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
        "meshes": [{"name": "Tri", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "nodes": [
            {"mesh": 0},
            {"translation": [0, 0, 3], "extensions": {"KHR_lights_punctual": {"light": 0}}},
        ],
        "scenes": [{"nodes": [0, 1]}],
        "scene": 0,
    }


def write_text(name, text):
    with open(os.path.join(HERE, name), "w") as f:
        f.write(text)


def write_json(name, doc):
    write_text(name, json.dumps(doc, indent=1) + "\n")


def glb(doc, bin_chunk=b"", version=2, length_delta=0):
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text
    if bin_chunk:
        bin_chunk += b"\0" * (-len(bin_chunk) % 4)
        chunks += struct.pack("<II", len(bin_chunk), 0x004E4942) + bin_chunk
    return b"glTF" + struct.pack("<II", version, 12 + len(chunks) + length_delta) + chunks


def write_bytes(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def main():
    valid = base()
    write_text("empty.gltf", "")
    write_text("truncated_json.gltf", json.dumps(valid, indent=1)[:200])
    write_text("not_json.gltf", "This is a text file, not glTF.\n")
    write_text("root_not_object.gltf", "[1, 2, 3]\n")

    d = copy.deepcopy(valid)
    del d["asset"]
    write_json("missing_asset.gltf", d)

    d = copy.deepcopy(valid)
    d["buffers"][0]["uri"] = "missing.bin"
    write_json("missing_bin.gltf", d)

    d = copy.deepcopy(valid)
    d["buffers"][0]["uri"] = "data:application/octet-stream;base64,@@@@not*base64!!"
    write_json("invalid_base64.gltf", d)

    d = copy.deepcopy(valid)
    d["accessors"][0]["count"] = 4  # 48 bytes needed, view has 36
    write_json("accessor_out_of_bounds.gltf", d)

    d = copy.deepcopy(valid)
    d["bufferViews"][0]["byteLength"] = 4000  # buffer has 44 bytes
    write_json("bufferview_out_of_buffer.gltf", d)

    d = copy.deepcopy(valid)
    d["accessors"][0]["count"] = 1000000000000  # 1e12 vertices in a 44-byte buffer
    write_json("huge_count.gltf", d)

    blob = pack_floats(TRIANGLE) + struct.pack("<3H", 0, 1, 7) + b"\0\0"
    d = copy.deepcopy(valid)
    d["buffers"][0] = {"byteLength": len(blob), "uri": data_uri(blob)}
    write_json("index_out_of_range.gltf", d)

    d = copy.deepcopy(valid)
    d["meshes"][0]["name"] = "Dots"
    d["meshes"][0]["primitives"][0]["mode"] = 0
    write_json("points_mode.gltf", d)

    d = copy.deepcopy(valid)
    d["meshes"][0]["name"] = "Wire"
    d["meshes"][0]["primitives"][0]["mode"] = 1
    write_json("lines_mode.gltf", d)

    nan = struct.unpack("<f", struct.pack("<I", 0x7FC00000))[0]
    write_json("nan_position.gltf", base(positions=[0, 0, 0, 1, nan, 0, 0, 1, 0]))

    d = copy.deepcopy(valid)
    d["nodes"][0]["translation"] = [1e300, 0, 0]  # not representable as float
    write_json("nonfinite_transform.gltf", d)

    d = copy.deepcopy(valid)
    d["nodes"][0]["rotation"] = [0, 0, 0, 0]
    write_json("zero_quaternion.gltf", d)

    d = copy.deepcopy(valid)
    d["extensionsUsed"].append("KHR_draco_mesh_compression")
    d["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    write_json("unsupported_required_extension.gltf", d)

    d = copy.deepcopy(valid)
    del d["nodes"][0]["mesh"]
    write_json("no_triangles.gltf", d)

    d = copy.deepcopy(valid)
    del d["extensions"]
    del d["nodes"][1]["extensions"]
    write_json("no_lights.gltf", d)

    d = copy.deepcopy(valid)
    d["nodes"][0]["children"] = [2]
    d["nodes"].append({"children": [0]})
    write_json("cyclic_nodes.gltf", d)

    d = copy.deepcopy(valid)
    d["nodes"].append({"children": [0]})
    d["nodes"].append({"children": [0]})
    write_json("two_parents.gltf", d)

    d = copy.deepcopy(valid)
    d["accessors"][0]["componentType"] = 5127  # between SHORT-range codes, no such type
    write_json("bad_component_type.gltf", d)

    d = copy.deepcopy(valid)
    d["accessors"][1]["componentType"] = 5126  # float indices
    write_json("float_indices.gltf", d)

    d = copy.deepcopy(valid)
    del d["meshes"][0]["primitives"][0]["attributes"]["POSITION"]
    d["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 0
    write_json("missing_position.gltf", d)

    d = copy.deepcopy(valid)
    d["nodes"][0]["mesh"] = 7
    write_json("missing_mesh.gltf", d)

    d = copy.deepcopy(valid)
    d["scene"] = 5
    write_json("missing_scene.gltf", d)

    d = copy.deepcopy(valid)
    d["bufferViews"][0]["byteStride"] = 6
    write_json("bad_byte_stride.gltf", d)

    d = copy.deepcopy(valid)
    d["accessors"][1]["count"] = 2
    write_json("index_count_not_triangles.gltf", d)

    d = copy.deepcopy(valid)
    d["extensions"]["KHR_lights_punctual"]["lights"][0]["type"] = "area"
    write_json("unknown_light_type.gltf", d)

    d = copy.deepcopy(valid)
    d["accessors"][0]["sparse"] = {
        "count": 1,
        "indices": {"bufferView": 1, "componentType": 5123},
        "values": {"bufferView": 0},
    }
    write_json("sparse_accessor.gltf", d)

    d = copy.deepcopy(valid)
    d["images"] = [{"uri": "data:image/png;base64," + base64.b64encode(b"not a png").decode()}]
    d["textures"] = [{"source": 0}]
    d["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    d["meshes"][0]["primitives"][0]["material"] = 0
    write_json("undecodable_image.gltf", d)

    # A directory with a glTF name (git keeps it through the placeholder inside).
    os.makedirs(os.path.join(HERE, "directory.gltf"), exist_ok=True)
    write_text(os.path.join("directory.gltf", "README"), "A directory, not a file.\n")

    # GLB containers.
    blob = pack_floats(TRIANGLE) + struct.pack("<3H", 0, 1, 2) + b"\0\0"
    doc = copy.deepcopy(valid)
    doc["buffers"] = [{"byteLength": len(blob)}]
    write_bytes("bad_magic.glb", b"glTX" + glb(doc, blob)[4:])
    write_bytes("glb_length_mismatch.glb", glb(doc, blob, length_delta=64))
    write_bytes("glb_version_1.glb", glb(doc, blob, version=1))
    write_bytes("glb_truncated.glb", glb(doc, blob)[:15])
    doc_big = copy.deepcopy(doc)
    doc_big["buffers"][0]["byteLength"] = 4096  # BIN chunk holds 44 bytes
    write_bytes("glb_buffer_too_long.glb", glb(doc_big, blob))


if __name__ == "__main__":
    main()
