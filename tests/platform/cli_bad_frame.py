"""A frame that cannot be evaluated is bad input (issue 21, item 18): exit 2,
naming the scene and the problem, not exit 3 from an exception that crossed a
SystemC process. Writes a one-triangle glTF whose node's scale goes from 1 at
t = 0 to 1e30 at t = 1/30 s, with vertices at 1e10: frame 1 builds, frame 2's
vertices are 1e40, which no float holds.

Usage: cli_bad_frame.py BVHSIM WORKDIR
"""
import base64
import json
import os
import struct
import subprocess
import sys


def main():
    bvhsim, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    positions = struct.pack("<9f", 0, 0, 0, 1e10, 0, 0, 0, 1e10, 0)
    times = struct.pack("<2f", 0.0, 1.0 / 30.0)
    scales = struct.pack("<6f", 1, 1, 1, 1e30, 1e30, 1e30)
    blob = positions + times + scales
    gltf = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 8},
                        {"buffer": 0, "byteOffset": 44, "byteLength": 24}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1e10, 1e10, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1.0 / 30.0]},
            {"bufferView": 2, "componentType": 5126, "count": 2, "type": "VEC3"}],
        "animations": [{"name": "blowup", "channels": [{"sampler": 0, "target": {"node": 0, "path": "scale"}}],
                        "samplers": [{"input": 1, "output": 2, "interpolation": "LINEAR"}]}],
    }
    path = os.path.join(work, "blowup.gltf")
    with open(path, "w") as f:
        json.dump(gltf, f)
    ok = True
    for level in ("transaction", "detailed", "both"):
        p = subprocess.run([bvhsim, path, "--animation", "blowup", "--frames", "2", "--fidelity", level,
                            "--no-sweep", "--no-traversal"], capture_output=True, text=True)
        named = "blowup.gltf" in p.stderr and "not finite" in p.stderr
        print(f"{level}: exit {p.returncode}; {p.stderr.strip().splitlines()[-1:] if p.stderr else ''}")
        if p.returncode != 2 or not named or "uncaught exception" in p.stderr:
            print(f"FAIL: {level}: want exit 2 naming blowup.gltf and a non-finite vertex:\n{p.stderr}")
            ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
