"""corticomap.headmodel against independent references: Otsu vs a NumPy brute force, the MRI path on
synthetic heads written by nibabel (rotated sform, qform-only) and by corticomap.io, the points path
on a synthetic head (distances by corticomap.registration.closest_points, itself checked by brute force)."""
import subprocess

import nibabel as nib
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import corticomap.headmodel as hm
import corticomap.io as cio
import corticomap.registration as reg
from cli_support import corticomap_cli
from test_registration import synthetic_head

AXES, CENTRE = np.array([60.0, 75.0, 70.0]), np.array([5.0, -10.0, 20.0])


def ellipsoid_distance(p, centre=CENTRE):
    q = (p - centre) / AXES
    F = np.linalg.norm(q, axis=-1)
    grad = q / AXES / F[..., None]
    return (F - 1) / np.linalg.norm(grad, axis=-1)


def test_otsu_matches_brute_force_within_one_bin():
    rng = np.random.default_rng(0)
    v = np.concatenate([rng.normal(20, 5, 2000), rng.normal(100, 15, 3000)])
    lo, hi = v.min(), v.max()
    edges = lo + np.arange(1, 256) * (hi - lo) / 256
    best = max(edges, key=lambda t: (v < t).sum() * (v >= t).sum() * (v[v < t].mean() - v[v >= t].mean()) ** 2)
    assert abs(hm.otsu_threshold(v) - best) <= 1.0001 * (hi - lo) / 256


def volume(shape, world_of_index, seed=1):
    """Tissue 100, air 10, noise sigma 12; a 6 mm blob 85 mm to the right of the head."""
    i, j, k = np.meshgrid(*[np.arange(n) for n in shape], indexing="ij")
    ijk = np.stack([i, j, k], axis=-1).astype(float)
    p = world_of_index(ijk)
    tissue = (ellipsoid_distance(p) < 0) | (np.linalg.norm(p - CENTRE - [85, 0, 0], axis=-1) < 6)
    return np.where(tissue, 100.0, 10.0) + np.random.default_rng(seed).normal(0, 12, shape)


def check_surface(h, spacing):
    d = np.abs(ellipsoid_distance(h.vertices))
    assert d.max() < spacing, "a vertex lies more than one voxel off (or the blob was kept)"
    assert d.mean() < 0.25 * spacing
    assert h.regions >= 2
    assert (np.einsum("ij,ij->i", h.normals, h.vertices - CENTRE) > 0).all()
    e = hm.count_edges(h.vertices, h.faces)
    assert e.boundary == 0 and e.non_manifold == 0


def test_from_mri_uses_a_rotated_sform_written_by_nibabel(tmp_path):
    spacing, shape = 2.0, (112, 100, 96)
    R = Rotation.from_euler("zyx", [20, -10, 5], degrees=True).as_matrix()
    A = np.eye(4)
    A[:3, :3] = R * spacing
    A[:3, 3] = CENTRE - A[:3, :3] @ (np.array(shape) / 2 - 0.5)  # grid centred on the head
    vol = volume(shape, lambda ijk: ijk @ A[:3, :3].T + A[:3, 3])
    img = nib.Nifti1Image(vol.astype(np.float32), A)
    img.set_sform(A, code=2)
    img.set_qform(np.diag([spacing, spacing, spacing, 1.0]), code=0)
    path = tmp_path / "rotated.nii.gz"
    nib.save(img, str(path))
    h = hm.from_mri(str(path))
    assert h.frame == "sform"
    check_surface(h, spacing)


def test_from_mri_qform_only_and_corticomap_writer(tmp_path):
    spacing = 2.0
    lo = CENTRE - [70, 85, 80]
    shape = tuple(int(x) for x in np.array([170, 170, 160]) / spacing + 1)
    vol = volume(shape, lambda ijk: lo + spacing * ijk)
    path = tmp_path / "grid.nii"
    cio.write_nifti(str(path), np.asfortranarray(vol), lo, [spacing] * 3)
    h = hm.from_mri(str(path), smooth=10)
    check_surface(h, spacing)
    img = nib.Nifti1Image(vol.astype(np.float32), None)
    qform = np.array([[spacing, 0, 0, lo[0]], [0, spacing, 0, lo[1]], [0, 0, spacing, lo[2]], [0, 0, 0, 1]])
    img.set_qform(qform, code=1)
    img.set_sform(np.eye(4), code=0)
    qpath = tmp_path / "qform.nii"
    nib.save(img, str(qpath))
    hq = hm.from_mri(str(qpath), threshold=55.0)
    assert hq.frame == "qform" and hq.threshold == 55.0
    check_surface(hq, spacing)
    with pytest.raises(ValueError, match="NIfTI"):
        hm.from_mri(str(tmp_path / "head.vtp"))


def test_from_points_reconstructions_lie_on_the_head():
    v, f, _ = synthetic_head(6000)
    rng = np.random.default_rng(3)
    pts = v[rng.choice(len(v), 1200, replace=False)] + rng.normal(0, 0.3, (1200, 3))
    for method in ("advancing-front", "scale-space", "poisson"):
        vv, ff, nn = hm.from_points(pts, method=method)
        _, dist = reg.closest_points(v, f, vv)
        assert dist.mean() < (0.35 if method != "poisson" else 0.8), method
        assert (np.einsum("ij,ij->i", nn, vv) > 0).mean() > 0.98
    with pytest.raises(ValueError, match="unknown reconstruction"):
        hm.from_points(pts, method="powercrust")


def test_from_points_decimates_as_the_cli(tmp_path):
    """decimate removes that fraction of the triangles (VTK's quadric decimation, target reduction) after the
    smoothing, the surface stays on the head, bad fractions are refused, and `corticomap headmodel --points
    --decimate` gives such a mesh too."""
    v, f, _ = synthetic_head(6000)
    rng = np.random.default_rng(4)
    pts = v[rng.choice(len(v), 1200, replace=False)] + rng.normal(0, 0.3, (1200, 3))
    full = hm.from_points(pts)
    vv, ff, nn = hm.from_points(pts, decimate=0.5)
    assert abs(len(ff) / len(full[1]) - 0.5) < 0.05
    _, dist = reg.closest_points(v, f, vv)
    assert dist.mean() < 0.5
    assert (np.einsum("ij,ij->i", nn, vv) > 0).mean() > 0.98
    for bad in (1.0, -0.1, float("nan")):
        with pytest.raises(ValueError, match=r"decimate.*\[0, 1\)"):
            hm.from_points(pts, decimate=bad)
    csv = tmp_path / "scalp.csv"
    np.savetxt(csv, pts, delimiter=",", header="x,y,z", comments="", fmt="%.17g")
    out = tmp_path / "head.vtp"
    subprocess.run([corticomap_cli("headmodel"), "headmodel", "--points", str(csv), "--decimate", "0.5", "--out",
                    str(out)], check=True, capture_output=True)
    cv, cf = cio.read_mesh(str(out))[:2]
    assert abs(len(cf) / len(full[1]) - 0.5) < 0.05
    _, dist = reg.closest_points(v, f, cv)
    assert dist.mean() < 0.5
