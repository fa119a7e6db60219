#!/usr/bin/env python3
"""Writes the seed corpora of the libFuzzer harnesses: test/fuzz/corpus/<parser>/seed-*.

Small valid files of every format a harness parses (a tetrahedron for the meshes, a 4x4x4 blob for
NIfTI, short tables for the CSV readers), written with the standard library only, so the seeds do
not depend on the readers under test. Crash reproducers found by fuzzing live next to them as
crash-* files and are never rewritten here. Run from anywhere: python3 test/fuzz/make_seeds.py
"""

import base64
import gzip
import json
import pathlib
import struct
import zlib

ROOT = pathlib.Path(__file__).resolve().parent
REPO = ROOT.parents[1]
CORPUS = ROOT / "corpus"

# A tetrahedron with outward faces.
V = [(0.0, 0.0, 0.0), (10.0, 0.0, 0.0), (0.0, 10.0, 0.0), (0.0, 0.0, 10.0)]
F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def normal(f):
    a, b, c = (V[i] for i in f)
    u = [b[k] - a[k] for k in range(3)]
    w = [c[k] - a[k] for k in range(3)]
    return (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])


def seeds():
    s = {}
    # CSV tables (points, stimuli, calibration-like, comments, BOM, quoting).
    s["csv/seed-points.csv"] = "x,y,z\n1,2,3\n-4.5,5e-3,6\n"
    s["csv/seed-comments.csv"] = "# digitised\n\nx, y, z\n# a comment row\n1 , 2, 3\n"
    s["csv/seed-stimuli.csv"] = (
        "pos_x,pos_y,pos_z,dir_x,dir_y,dir_z,APB,FDI\n0,0,80,0,1,0,120.5,33\n1,0,80,0,1,0,0,1e3\n"
    )
    s["csv/seed-bom-quoted.csv"] = '\ufeff"x","y","z"\r\n"1","2","3"\r\n'
    s["csv/seed-nonfinite.csv"] = "a,b\nnan,inf\n-inf,1\n"
    # Coil JSON: the small coils shipped in coils/.
    for name in ("MCF-75.json", "MCF-B65.json", "MagStim-70.json"):
        s["coil_json/seed-" + name] = (REPO / "coils" / name).read_text()
    s["coil_json/seed-minimal.json"] = json.dumps(
        {
            "format": "corticomap-coil",
            "version": 1,
            "name": "m",
            "didt_max": 1.5e8,
            "notes": ["seed"],
            "elements": [
                {"type": "dipole", "position": [0, 0, -5], "moment": [0, 0, 1e-6]},
                {"type": "segment", "a": [-10, 0, -5], "b": [10, 0, -5], "weight": 2},
                {"type": "polyline", "closed": True, "weight": 1, "points": [[0, 0, -1], [5, 0, -1], [5, 5, -1]]},
            ],
        }
    )
    # SimNIBS .ccd.
    s["ccd/seed-fig8.ccd"] = (
        "# Fig8.ccd version 1.1; dIdtmax=139.9, x=-300,300; stimulator=MagPro X100\n"
        "2\n# centers and weighted directions of the elements (magnetic dipoles)\n"
        "-0.04 0.001 -0.004 0 0 -2.8e-05\n0.04 0.001 -0.004 0 0 2.8e-05\n"
    )

    # SimNIBS .tcd, nested lists and base64 of zlib-compressed float64.
    def b64z(values):
        return base64.b64encode(zlib.compress(struct.pack("<%dd" % len(values), *values))).decode()

    def tcd(encode):
        pts_d, val_d = [[1, 2, 3], [-4, 5, -6]], [[1e-6, 0, 0], [0, 0, -2e-6]]
        pts_l, val_l = [[10, 0, -4], [0, 10, -4]], [[0, 2, 0], [-2, 0, 0]]
        enc = (lambda a: b64z([x for r in a for x in r])) if encode else (lambda a: a)
        return json.dumps(
            {
                "name": "Test Coil",
                "brand": "Test",
                "stimulatorList": [{"name": "Stim", "maxdIdt": 1.2e8}],
                "deformList": [
                    {"type": "x", "initial": 1.0, "range": [-5, 5]},
                    {"type": "rot2p", "initial": 10.0, "point1": [0, 0, 0], "point2": [0, 1, 0], "range": [-30, 30]},
                ],
                "coilElementList": [
                    {
                        "name": "d",
                        "stimulator": 0,
                        "type": 1,
                        "deformations": [0],
                        "points": enc(pts_d),
                        "values": enc(val_d),
                    },
                    {
                        "name": "l",
                        "stimulator": 0,
                        "type": 2,
                        "deformations": [1],
                        "points": enc(pts_l),
                        "values": enc(val_l),
                    },
                ],
                "coilModels": [{"points": [], "faces": []}],
            }
        )

    s["tcd/seed-lists.tcd"] = tcd(False)
    s["tcd/seed-base64.tcd"] = tcd(True)
    # Robot JSON: the robots shipped in robots/.
    for p in sorted((REPO / "robots").glob("*.json")):
        s["robot/seed-" + p.name] = p.read_text()
    # Landmark (named point pairs) and digitised point files.
    s["landmarks/seed-pairs.csv"] = (
        "name,image_x,image_y,image_z,head_x,head_y,head_z\n"
        "nasion,0,90,0,1,91,2\nlpa,-70,0,0,-69,1,2\nrpa,70,0,0,71,1,2\n"
    )
    s["landmarks/seed-points.csv"] = "x,y,z\n0,90,0\n-70,0,0\n70,0,0\n"
    # next-site candidates: a `plan grid` output (targets with 4x4 poses and the planner's other keys).
    s["candidates/seed-grid.json"] = json.dumps(
        {
            "head": "head.vtp",
            "base": {"pose": [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 85], [0, 0, 0, 1]]},
            "targets": [
                {"pose": [[1, 0, 0, x], [0, -1, 0, 0], [0, 0, -1, 85], [0, 0, 0, 1]], "i": k, "j": 0}
                for k, x in enumerate((-8, 0, 8))
            ],
            "spacing_mm": [8, 8],
        }
    )
    # 4x4 pose files.
    s["pose/seed-identity.txt"] = "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n"
    s["pose/seed-commas.txt"] = "# ^A T_B\n0,-1,0,10.5\n1,0,0,-2\n\n0;0;1;3e2\n0\t0\t0\t1\n"
    # Meshes.
    s["stl/seed-ascii.stl"] = (
        "solid t\n"
        + "".join(
            "facet normal %g %g %g\n outer loop\n" % normal(f)
            + "".join("  vertex %g %g %g\n" % V[i] for i in f)
            + " endloop\nendfacet\n"
            for f in F
        )
        + "endsolid t\n"
    )
    s["stl/seed-binary.stl"] = (
        b"binary stl".ljust(80, b" ")
        + struct.pack("<I", len(F))
        + b"".join(struct.pack("<3f", *normal(f)) + b"".join(struct.pack("<3f", *V[i]) for i in f) + b"\0\0" for f in F)
    )
    s["obj/seed-tet.obj"] = (
        "# tetrahedron\no tet\n"
        + "".join("v %g %g %g\n" % v for v in V)
        + "vn 0 0 1\nvt 0 0\n"
        + "f 1/1/1 3/1/1 2/1/1\nf 1//1 2//1 4//1\nf 1 4 3\nf -3 -2 -1\n"
    )
    ply_head = (
        "ply\nformat %s 1.0\ncomment tet\nelement vertex 4\nproperty float x\nproperty float y\n"
        "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
    )
    s["ply/seed-ascii.ply"] = (
        ply_head % "ascii" + "".join("%g %g %g\n" % v for v in V) + "".join("3 %d %d %d\n" % f for f in F)
    )
    for fmt, e in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
        s["ply/seed-%s.ply" % fmt] = (
            (ply_head % fmt).encode()
            + b"".join(struct.pack(e + "3f", *v) for v in V)
            + b"".join(struct.pack(e + "B3i", 3, *f) for f in F)
        )
    vtk_head = "# vtk DataFile Version 3.0\ntet\n%s\nDATASET POLYDATA\nPOINTS 4 float\n"
    s["vtk/seed-ascii.vtk"] = (
        vtk_head % "ASCII"
        + "".join("%g %g %g\n" % v for v in V)
        + "POLYGONS 4 16\n"
        + "".join("3 %d %d %d\n" % f for f in F)
        + "POINT_DATA 4\nSCALARS tau float 1\nLOOKUP_TABLE default\n0 0.5 1 -1\n"
    )
    s["vtk/seed-binary.vtk"] = (
        (vtk_head % "BINARY").encode()
        + b"".join(struct.pack(">3f", *v) for v in V)
        + b"\nPOLYGONS 4 16\n"
        + b"".join(struct.pack(">4i", 3, *f) for f in F)
        + b"\n"
    )
    vtp = (
        '<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">\n'
        '<PolyData><Piece NumberOfPoints="4" NumberOfPolys="4">\n'
        '<PointData><DataArray type="Float32" Name="tau" format="ascii">0 0.5 1 -1</DataArray>\n'
        '<DataArray type="Float64" Name="efield" NumberOfComponents="3" format="ascii">'
        + " ".join("1 0 0" for _ in V)
        + "</DataArray></PointData>\n"
        '<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">'
        + " ".join("%g %g %g" % v for v in V)
        + "</DataArray></Points>\n"
        '<Polys><DataArray type="Int32" Name="connectivity" format="ascii">'
        + " ".join("%d %d %d" % f for f in F)
        + "</DataArray>\n"
        '<DataArray type="Int32" Name="offsets" format="ascii">3 6 9 12</DataArray></Polys>\n'
        "</Piece></PolyData>\n</VTKFile>\n"
    )
    s["vtp/seed-ascii.vtp"] = vtp

    # GIFTI: ASCII, Base64Binary, GZipBase64Binary; and the whole file gzipped (.gii.gz).
    def gifti(encoding):
        def data(values, fmt):
            raw = struct.pack("<%d%s" % (len(values), fmt), *values)
            if encoding == "ASCII":
                return " ".join(str(x) for x in values)
            return base64.b64encode(zlib.compress(raw) if encoding == "GZipBase64Binary" else raw).decode()

        def array(intent, dtype, fmt, values):
            return (
                '<DataArray Intent="%s" DataType="%s" ArrayIndexingOrder="RowMajorOrder" Dimensionality="2" '
                'Dim0="4" Dim1="3" Encoding="%s" Endian="LittleEndian" ExternalFileName="" '
                'ExternalFileOffset="">\n<MetaData/>\n%s<Data>%s</Data>\n</DataArray>\n'
                % (intent, dtype, encoding, extra if intent.endswith("POINTSET") else "", data(values, fmt))
            )

        extra = (
            "<CoordinateSystemTransformMatrix><DataSpace>NIFTI_XFORM_UNKNOWN</DataSpace>"
            "<TransformedSpace>NIFTI_XFORM_TALAIRACH</TransformedSpace>"
            "<MatrixData>1 0 0 1 0 1 0 2 0 0 1 3 0 0 0 1</MatrixData></CoordinateSystemTransformMatrix>\n"
        )
        return (
            '<?xml version="1.0" encoding="UTF-8"?>\n<GIFTI Version="1.0" NumberOfDataArrays="2">\n'
            + array("NIFTI_INTENT_POINTSET", "NIFTI_TYPE_FLOAT32", "f", [x for v in V for x in v])
            + array("NIFTI_INTENT_TRIANGLE", "NIFTI_TYPE_INT32", "i", [x for f in F for x in f])
            + "</GIFTI>\n"
        )

    for enc in ("ASCII", "Base64Binary", "GZipBase64Binary"):
        s["gifti/seed-%s.gii" % enc] = gifti(enc)
    s["gifti/seed-ascii.gii.gz"] = gzip.compress(gifti("ASCII").encode(), mtime=0)
    # FreeSurfer triangle surface (big-endian).
    s["freesurfer/seed-tet.pial"] = (
        b"\xff\xff\xfe"
        + b"created by make_seeds.py\n\n"
        + struct.pack(">2i", len(V), len(F))
        + b"".join(struct.pack(">3f", *v) for v in V)
        + b"".join(struct.pack(">3i", *f) for f in F)
    )

    # NIfTI-1 single-file header (little endian) with an sform: dim (8), datatype, bitpix, pixdim (8),
    # xyzt_units, qform/sform codes, srow_x/y/z, description.
    def nifti_header(dim, datatype, bitpix, pixdim, units, codes, srows, descrip=b""):
        h = bytearray(348)
        struct.pack_into("<i", h, 0, 348)
        struct.pack_into("<8h", h, 40, *dim)
        struct.pack_into("<h", h, 70, datatype)
        struct.pack_into("<h", h, 72, bitpix)
        struct.pack_into("<8f", h, 76, *pixdim)
        struct.pack_into("<f", h, 108, 352)  # vox_offset
        struct.pack_into("<f", h, 112, 1)  # scl_slope
        struct.pack_into("<B", h, 123, units)
        h[148:148 + len(descrip)] = descrip
        struct.pack_into("<2h", h, 252, *codes)
        for r, row in enumerate(srows):
            struct.pack_into("<4f", h, 280 + 16 * r, *row)
        h[344:348] = b"n+1\0"
        return bytes(h) + b"\0\0\0\0"

    # NIfTI-1: a 6x6x6 int16 image holding a 4x4x4 bright blob, with an sform.
    def nifti():
        h = nifti_header((3, 6, 6, 6, 1, 1, 1, 1), 4, 16, (1, 2, 2, 2, 1, 1, 1, 1), 10, (1, 2),
                         ((2, 0, 0, -4), (0, 2, 0, -4), (0, 0, 2, -4)))
        img = [
            100 if 1 <= i <= 4 and 1 <= j <= 4 and 1 <= k <= 4 else 0
            for k in range(6)
            for j in range(6)
            for i in range(6)
        ]
        return h + struct.pack("<216h", *img)

    s["nifti/seed-blob.nii"] = nifti()
    s["nifti/seed-blob.nii.gz"] = gzip.compress(nifti(), mtime=0)

    # SimNIBS A-field coil: a 3x3x2 float32 grid of 3 components (shape (3, 3, 2, 3)), 2 mm, with
    # dIdtmax and coilname in the description.
    def coil_nifti():
        h = nifti_header((4, 3, 3, 2, 3, 1, 1, 1), 16, 32, (1, 2, 2, 2, 1, 1, 1, 1), 2, (0, 1),
                         ((2, 0, 0, -2), (0, 2, 0, -2), (0, 0, 2, 0)), b"dIdtmax=147.5;coilname=seed")
        return h + struct.pack("<54f", *[1e-7 * (i % 7 - 3) for i in range(54)])

    s["coil_nifti/seed-grid.nii"] = coil_nifti()
    s["coil_nifti/seed-grid.nii.gz"] = gzip.compress(coil_nifti(), mtime=0)

    # Localite XML (SimNIBS nnav.py layout): trigger markers with a tracked, an untracked (identity)
    # and a NaN pulse; instrument markers in LPS; with a BOM and CR LF.
    def matrix(m):
        return " ".join('data%d%d="%+.17f"' % (r, c, m[r][c]) for r in range(4) for c in range(4))

    loc = [[0, 0, 1, -35.5], [0, 1, 0, -20.25], [-1, 0, 0, 62], [0, 0, 0, 1]]
    eye = [[float(r == c) for c in range(4)] for r in range(4)]

    def trigger(m, value_a, t):
        return (
            '    <TriggerMarker description="" recordingTime="%d">\n        <ResponseValues>\n'
            '            <Value key="valueA" response="%s"/>\n            <Value key="amplitudeA" response="50.0"/>\n'
            "        </ResponseValues>\n        <Matrix4D %s/>\n    </TriggerMarker>\n" % (t, value_a, matrix(m))
        )

    s["localite/seed-trigger.xml"] = (
        '<?xml version="1.0" encoding="UTF-8"?>\n<TriggerMarkerList coordinateSpace="RAS">\n'
        + trigger(loc, "83.0", 0)
        + trigger(eye, "80.0", 5000)
        + trigger(loc, "NaN", 9000)
        + "</TriggerMarkerList>\n"
    )
    s["localite/seed-instrument-lps-bom-crlf.xml"] = (
        '\ufeff<?xml version="1.0" encoding="UTF-8"?>\r\n'
        '<InstrumentMarkerList coordinateSpace="LPS">\r\n'
        '    <InstrumentMarker index="0"><Marker description="hotspot">'
        "<Matrix4D %s/></Marker></InstrumentMarker>\r\n"
        "</InstrumentMarkerList>\r\n" % matrix(loc)
    )
    # Brainsight text: header lines, targets, samples (one untracked, one missing response), sessions.
    pose = "\t".join(str(v) for v in (-35.5, -20.25, 62, -1, 0, 0, 0, -1, 0, 0, 0, 1))
    cols = "Loc. X\tLoc. Y\tLoc. Z\tm0n0\tm0n1\tm0n2\tm1n0\tm1n1\tm1n2\tm2n0\tm2n1\tm2n2"
    s["brainsight/seed-samples.txt"] = (
        "# Version: 13\n# Coordinate system: NIfTI:Aligned\n# Encoding: UTF-8\n"
        "# Target Name\t" + cols + "\nhotspot\t" + pose + "\n"
        "# Sample Name\tIndex\t" + cols + "\tStim. Power A\tTime\tEMG Peak-to-peak 1\tEMG Data 1\n"
        "Sample 1\t1\t" + pose + "\t55\t12:00:01.500\t812.5\t1;2;-3\n"
        "Sample 2\t2\t" + "\t".join(["(null)"] * 12) + "\t55\t12:00:03.000\t700\t0;1\n"
        "Sample 3\t3\t" + pose + "\t(null)\t12:00:05.000\t(null)\t0\n"
        "# Session Name\tSession Start\n Session 1\t12:00:00\n"
    )
    # gmsh 2.2 (SimNIBS head meshes): ASCII and binary, two triangle tags, a tetrahedron, a line.
    nodes = [(1, 0.0, 0.0, 0.0), (2, 10.0, 0.0, 0.0), (3, 0.0, 10.0, 0.0), (4, 0.0, 0.0, 10.0)]
    elems = [
        (1, 1, [7, 7], [1, 2]),
        (2, 2, [1002, 1002], [1, 3, 2]),
        (3, 2, [1002, 1002], [1, 2, 4]),
        (4, 2, [1005, 1005], [2, 3, 4]),
        (5, 4, [2, 2], [1, 2, 3, 4]),
    ]
    ascii_msh = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n" % len(nodes)
    ascii_msh += "".join("%d %r %r %r\n" % n for n in nodes) + "$EndNodes\n$Elements\n%d\n" % len(elems)
    ascii_msh += (
        "".join(
            "%d %d %d %s %s\n" % (i, t, len(g), " ".join(map(str, g)), " ".join(map(str, v))) for i, t, g, v in elems
        )
        + "$EndElements\n"
    )
    s["gmsh/seed-ascii.msh"] = ascii_msh
    b = b"$MeshFormat\n2.2 1 8\n" + struct.pack("<i", 1) + b"\n$EndMeshFormat\n$Nodes\n%d\n" % len(nodes)
    b += b"".join(struct.pack("<i3d", *n) for n in nodes) + b"\n$EndNodes\n$Elements\n%d\n" % len(elems)
    for i, t, g, v in elems:  # one block per element
        b += struct.pack("<3i", t, 1, len(g)) + struct.pack("<%di" % (1 + len(g) + len(v)), i, *g, *v)
    s["gmsh/seed-binary.msh"] = b + b"\n$EndElements\n"
    return s


def main():
    for rel, content in seeds().items():
        path = CORPUS / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(content if isinstance(content, bytes) else content.encode())
    print("wrote %d seeds under %s" % (len(seeds()), CORPUS))


if __name__ == "__main__":
    main()
