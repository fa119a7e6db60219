"""Writes the generated files of the bad-input corpus classes 4-7 (issue 10) into this folder.
Standard library only; run it again after changing it (`python3 test/badinput/make_corpus_4to7.py`):
the files are committed, so the tests do not depend on this script."""

import base64
import json
import math
import struct
import zlib
from pathlib import Path

HERE = Path(__file__).resolve().parent


def b64_doubles(values):
    return base64.b64encode(zlib.compress(struct.pack(f"<{len(values)}d", *values))).decode()


def write(rel, data):
    p = HERE / rel
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_bytes(data if isinstance(data, bytes) else data.encode())


def zeros_zlib(n_bytes):
    c = zlib.compressobj(9)
    out = []
    chunk = bytes(1 << 20)
    left = n_bytes
    while left:
        k = min(left, len(chunk))
        out.append(c.compress(chunk[:k]))
        left -= k
    out.append(c.flush())
    return b"".join(out)


def tcd(points, values, element_type=1):
    return (
        json.dumps(
            {"name": "corpus coil", "coilElementList": [{"type": element_type, "points": points, "values": values}]}
        )
        + "\n"
    )


def coil_json(elements):
    return (
        json.dumps({"format": "corticomap-coil", "version": 1, "name": "corpus", "elements": elements}, indent=1) + "\n"
    )


def ring(weight):
    return {"type": "ring", "centre": [0, 0, -5], "normal": [0, 0, 1], "radius": 20, "weight": weight}


def binary_stl(triangles, declared=None):
    head = b"corpus binary stl".ljust(80, b" ")
    body = b"".join(struct.pack("<12fH", 0, 0, 1, *a, *b, *c, 0) for a, b, c in triangles)
    return head + struct.pack("<I", len(triangles) if declared is None else declared) + body


def grid_triangles(n):
    tris = []
    for i in range(n):
        for j in range(n):
            p = [
                (i * 10.0, j * 10.0, 0.0),
                ((i + 1) * 10.0, j * 10.0, 0.0),
                (i * 10.0, (j + 1) * 10.0, 0.0),
                ((i + 1) * 10.0, (j + 1) * 10.0, 0.0),
            ]
            tris += [(p[0], p[1], p[2]), (p[1], p[3], p[2])]
    return tris


def nifti_header(dims, datatype=4, bitpix=16):
    h = bytearray(352)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, 3, *dims, 1, 1, 1, 1)
    struct.pack_into("<hh", h, 70, datatype, bitpix)
    struct.pack_into("<8f", h, 76, 1, 1, 1, 1, 1, 1, 1, 1)
    struct.pack_into("<f", h, 108, 352.0)  # vox_offset
    h[344:348] = b"n+1\0"
    return bytes(h)


def main():
    # 4: non-finite values
    write(
        "4-non-finite/nan-coordinate.tcd",
        tcd(b64_doubles([0, 0, -5, 10, 0, math.nan]), b64_doubles([0, 0, 1e-3, 0, 0, 1e-3])),
    )
    write("4-non-finite/overflow-weight.json", coil_json([ring(1e308)]))
    write("4-non-finite/empty.json", coil_json([]))
    write("4-non-finite/zero-weight.json", coil_json([ring(0)]))
    # 5: finite but extreme values (a valid file with one corrupt entry)
    cal = (HERE / "1-output-is-input" / "cal.csv").read_text().splitlines()
    row = cal[5].split(",")
    row[3] = "1e300"  # A14, a translation in mm
    cal[5] = ",".join(row)
    write("5-extreme/cal-translation-1e300.csv", "\n".join(cal) + "\n")
    pts = (HERE / "common" / "scalp_points.csv").read_text().splitlines()
    pts[3] = "-42.0585,1e300,0.0000"
    write("5-extreme/points-1e300.csv", "\n".join(pts) + "\n")
    stim = (HERE / "common" / "stimuli.csv").read_text().splitlines()
    stim[2] = "1e300" + stim[2][stim[2].index(",") :]
    write("5-extreme/stimuli-pulse-1e300.csv", "\n".join(stim) + "\n")
    # 6: sizes. A .tcd 'points' array inflating to 50 MiB, beyond the 48 MB (2e6 rows) limit.
    write("6-sizes/zlib-bomb.tcd", tcd(base64.b64encode(zeros_zlib(50 << 20)).decode(), b64_doubles([0, 0, 1e-3])))
    write("6-sizes/huge-header.stl", binary_stl(grid_triangles(2), declared=2_000_000_000))
    write(
        "6-sizes/huge-header.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
        "property float z\nelement face 2000000000\nproperty list uchar int vertex_indices\nend_header\n" + "\0" * 64,
    )
    write("6-sizes/start-pose.txt", "1 0 0 60\n0 -1 0 0\n0 0 -1 150\n0 0 0 1\n")
    write("6-sizes/huge-voxels.nii", nifti_header((30000, 30000, 30000)) + bytes(64))
    # 7: corrupt meshes
    full = binary_stl(grid_triangles(4))  # 32 triangles
    write("7-meshes/truncated.stl", full[: 84 + 50 * 15 + 20])
    obj = "".join(f"v {x} {y} {z}\n" for x, y, z in [(0, 0, 80), (10, 0, 80), (0, 10, 80), (10, 10, 80)])
    write("7-meshes/nan-vertex.obj", obj.replace("v 10 0 80", "v nan 0 80") + "f 1 2 3\nf 2 4 3\n")
    write("7-meshes/face-out-of-range.obj", obj + "f 1 2 3\nf 2 4 7\n")
    write("7-meshes/collinear.obj", "v 0 0 80\nv 10 0 80\nv 20 0 80\nv 30 0 80\nf 1 2 3\nf 2 3 4\n")
    write(
        "7-meshes/face-out-of-range.ply",
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 80\n10 0 80\n0 10 80\n3 0 1 5\n",
    )


if __name__ == "__main__":
    main()
