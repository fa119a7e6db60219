"""gmsh .msh surfaces (lib/io/gmsh_surface.h) on meshes written by meshio (PyPI) in gmsh 2.2 binary
and ASCII: the triangles of one physical tag, as SimNIBS tags its tissue boundaries."""


import numpy as np
import pytest

import corticomap

meshio = pytest.importorskip("meshio")


def head_like_mesh(rng):
    """Nodes, two triangle surfaces (tags 1002 and 1005), tetrahedra (tag 2) and lines (tag 7)."""
    pts = rng.uniform(-80, 80, size=(60, 3))
    gm = np.array([rng.permutation(30)[:3] for _ in range(25)])  # three distinct nodes each
    skin = 30 + np.array([rng.permutation(30)[:3] for _ in range(18)])
    tet = rng.choice(60, size=(10, 4))
    line = rng.choice(60, size=(5, 2))
    cells = [("line", line), ("triangle", gm), ("tetra", tet), ("triangle", skin)]
    phys = [np.full(5, 7), np.full(len(gm), 1002), np.full(10, 2), np.full(len(skin), 1005)]
    geo = [np.full(5, 7), np.full(len(gm), 1002), np.full(10, 2), np.full(len(skin), 1005)]
    mesh = meshio.Mesh(pts, cells, cell_data={"gmsh:physical": phys, "gmsh:geometrical": geo})
    return mesh, pts, gm, skin


@pytest.fixture()
def files(tmp_path):
    mesh, pts, gm, skin = head_like_mesh(np.random.default_rng(3))
    out = {}
    for binary in (True, False):
        p = tmp_path / f"head_{'bin' if binary else 'ascii'}.msh"
        meshio.write(str(p), mesh, file_format="gmsh22", binary=binary)
        out[binary] = p
    return out, pts, gm, skin


def triangles(v, f):
    return v[f]  # (F, 3, 3) corner coordinates


@pytest.mark.parametrize("binary", [True, False])
def test_surfaces_by_tag_match_the_written_triangles(files, binary):
    paths, pts, gm, skin = files
    for tag, name, tri in ((1002, "gm", gm), (1005, "skin", skin)):
        for spec in (f"{paths[binary]}:{tag}", f"{paths[binary]}:{name}"):
            v, f, n = corticomap.io.read_mesh(spec)
            np.testing.assert_allclose(triangles(v, f), pts[tri], rtol=0, atol=1e-12)
            assert len(v) == len(np.unique(tri))  # only the nodes the surface uses
            np.testing.assert_allclose(np.linalg.norm(n[np.linalg.norm(n, axis=1) > 0], axis=1), 1, atol=1e-12)


def test_binary_and_ascii_give_the_same_surfaces(files):
    paths = files[0]
    for tag in ("1002", "1005"):
        vb, fb, _ = corticomap.io.read_mesh(f"{paths[True]}:{tag}")
        va, fa, _ = corticomap.io.read_mesh(f"{paths[False]}:{tag}")
        np.testing.assert_array_equal(fb, fa)
        np.testing.assert_allclose(vb, va, rtol=0, atol=1e-12)


def test_wrong_or_missing_tag_lists_the_tags_present(files):
    path = files[0][True]
    with pytest.raises(
        ValueError,
        match=r"no triangles with tag 1001; triangle tags present: 1002 \(25 triangles\), "
        r"1005 \(18 triangles\)",
    ):
        corticomap.io.read_mesh(f"{path}:wm")
    with pytest.raises(ValueError, match=r"several tags .*1002 \(25\), 1005 \(18\)"):
        corticomap.io.read_mesh(str(path))
    with pytest.raises(ValueError, match="expected a number or one of wm, gm"):
        corticomap.io.read_mesh(f"{path}:cortex")


def test_m2m_folder_and_format_4_refused(files, tmp_path):
    paths, pts, gm, _ = files
    m2m = tmp_path / "m2m_ernie"
    m2m.mkdir()
    (m2m / "ernie.msh").write_bytes(paths[True].read_bytes())
    v, f, _ = corticomap.io.read_mesh(f"{m2m}:gm")
    np.testing.assert_allclose(triangles(v, f), pts[gm], atol=1e-12)
    v4 = tmp_path / "v4.msh"
    v4.write_text("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n")
    with pytest.raises(ValueError, match=r"gmsh format 4.1 is not supported: save it as version 2.2"):
        corticomap.io.read_mesh(f"{v4}:1002")
    bad = tmp_path / "bad.msh"
    bad.write_text("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n$EndNodes\n")
    with pytest.raises(ValueError, match=r"bad.msh:7: \$Nodes: expected .id x y z."):
        corticomap.io.read_mesh(f"{bad}:1")


def test_map_reads_a_msh_cortex(tmp_path):
    from cli_support import corticomap_cli
    from test_mapping import good_row, run_map, tiny_session

    cortex, stim = tiny_session(tmp_path, [good_row(3 * i - 6, 0.2 * i + (i % 2) * 0.05) for i in range(6)])
    v, f, _ = corticomap.io.read_mesh(str(cortex))
    mesh = meshio.Mesh(
        v,
        [("triangle", f)],
        cell_data={"gmsh:physical": [np.full(len(f), 1002)], "gmsh:geometrical": [np.full(len(f), 1002)]},
    )
    msh = tmp_path / "cortex.msh"
    meshio.write(str(msh), mesh, file_format="gmsh22", binary=True)
    corticomap_cli("map")
    p, out = run_map(tmp_path, f"{msh}:gm", stim)
    assert p.returncode == 0, p.stderr
    assert len(corticomap.io.read_vtp_arrays(str(out))["APB_kendall"]) == len(v)
