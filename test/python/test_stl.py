"""STL surfaces (lib/io/stl_surface.h) against meshio (PyPI) as the independent reference: files
written by meshio, ASCII and binary, read by corticomap.io.read_mesh and by meshio.read give the
same triangles (as sets of float32 corner coordinates, exactly) and the same merged vertices
(meshio merges equal corners with numpy.unique)."""
import numpy as np
import pytest
from scipy.spatial import ConvexHull

from corticomap import io

meshio = pytest.importorskip("meshio")


def triangles(v, f):
    """Each triangle's corners, rotated so the smallest comes first (winding kept), sorted."""
    t = v[f]  # (F, 3, 3)
    out = []
    for tri in t:
        k = min(range(3), key=lambda i: tuple(tri[i]))
        out.append(tuple(np.roll(tri, -k, axis=0).ravel()))
    return sorted(out)


# meshio tests a file for binary STL with a uint32 product that overflows on ASCII text (harmless)
@pytest.mark.filterwarnings("ignore:overflow encountered in scalar multiply:RuntimeWarning")
@pytest.mark.parametrize("binary", [False, True])
def test_stl_as_meshio_reads_it(tmp_path, binary):
    rng = np.random.default_rng(11)
    p = rng.normal(size=(300, 3))
    p = (72.5 * p / np.linalg.norm(p, axis=1, keepdims=True) + [3.25, -11.0, 41.0]).astype(np.float32)
    faces = ConvexHull(p.astype(np.float64)).simplices
    path = tmp_path / ("b.stl" if binary else "a.stl")
    meshio.write(str(path), meshio.Mesh(p, [("triangle", faces)]), file_format="stl", binary=binary)

    v, f, _ = io.read_mesh(str(path))
    ref = meshio.read(str(path), file_format="stl")
    rv = ref.points.astype(np.float32).astype(np.float64)
    rf = ref.cells_dict["triangle"]
    assert len(f) == len(rf) == len(faces)
    assert len(v) == len(rv) == len(p)  # 3 x 596 corners merged back into the 300 points
    assert triangles(v, f) == triangles(rv, rf)


def test_stl_errors_name_file_and_line(tmp_path):
    path = tmp_path / "bad.stl"
    path.write_text("solid s\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex nan 0 0\n")
    with pytest.raises(ValueError, match=r"bad\.stl:5: vertex coordinate 'nan' is not a finite number"):
        io.read_mesh(str(path))
