"""Per-vertex values of one cortex resampled onto another through their sphere registrations.

FreeSurfer registers every subject's cortex to the fsaverage template on a sphere ([Fischl1999]): the
subject's `?h.sphere.reg` has the vertices of its `?h.pial`/`?h.white` in the same order, moved onto a
sphere of radius 100 mm centred at the origin so that corresponding anatomy of subject and template
lies at the same direction. A subject's map is carried onto a template vertex t by casting the ray
from the centre through t's sphere position onto the subject's sphere mesh (Embree, the package's
MeshQuery) and interpolating the three vertex values of the hit triangle with the hit's barycentric
weights (linear interpolation on the triangle, as FreeSurfer's `mri_surf2surf` does for its
barycentric mode). Both spheres are used as directions only (scaled to unit radius), so their radii
need not agree; each must be centred at the origin (checked: radii within 5 % of their mean).
"""
from __future__ import annotations

import numpy as np

SPHERE_TOLERANCE = 0.05  # largest relative spread of a registration sphere's vertex radii


def check_sphere(vertices, what):
    """Vertices (N, 3) of a sphere centred at the origin, scaled to unit radius; ValueError naming `what`."""
    v = np.asarray(vertices, dtype=np.float64)
    if v.ndim != 2 or v.shape[1] != 3 or len(v) < 4:
        raise ValueError(f"{what}: expected (N, 3) sphere vertices with N >= 4, got shape {v.shape}")
    if not np.all(np.isfinite(v)):
        raise ValueError(f"{what}: non-finite vertex coordinates")
    r = np.linalg.norm(v, axis=1)
    mean = r.mean()
    if not mean > 0 or np.abs(r - mean).max() > SPHERE_TOLERANCE * mean:
        raise ValueError(f"{what}: not a sphere centred at the origin (vertex radii {r.min():.3g} to {r.max():.3g} "
                         f"mm; a FreeSurfer ?h.sphere.reg is expected)")
    return v / mean


def barycentric_weights(points, triangles):
    """Weights (N, 3) of points (N, 3) in triangles (N, 3, 3), the points lying in each triangle's plane."""
    a, b, c = triangles[:, 0], triangles[:, 1], triangles[:, 2]
    e0, e1, d = b - a, c - a, points - a
    d00, d01, d11 = (e0 * e0).sum(1), (e0 * e1).sum(1), (e1 * e1).sum(1)
    d20, d21 = (d * e0).sum(1), (d * e1).sum(1)
    den = d00 * d11 - d01 * d01
    w1 = (d11 * d20 - d01 * d21) / den
    w2 = (d00 * d21 - d01 * d20) / den
    return np.stack([1 - w1 - w2, w1, w2], axis=1)


def resample_weights(source_sphere, source_faces, target_sphere):
    """(faces (M,), weights (M, 3)): the source sphere triangle each target sphere vertex's direction
    hits and its barycentric weights, so that value_target = sum_k weights[:, k] * value[faces_v[:, k]]."""
    from . import headsurface

    src = check_sphere(source_sphere, "source sphere")
    tgt = check_sphere(target_sphere, "target sphere")
    faces = np.asarray(source_faces)
    # Embree in mm: the unit sphere scaled to 100 mm, the rays cast from the centre outwards.
    scene = headsurface.HeadSurface(100.0 * src, faces)
    hits = scene.ray_cast(np.zeros_like(tgt), tgt)
    if not np.all(hits.hit):
        missed = int(np.flatnonzero(~hits.hit)[0])
        raise ValueError(f"source sphere: the direction of target vertex {missed} hits no triangle (a hole in the "
                         "sphere mesh?)")
    tri = 100.0 * src[faces[hits.face]]
    w = np.clip(barycentric_weights(hits.point, tri), 0.0, 1.0)
    return hits.face, w / w.sum(axis=1, keepdims=True)


def apply_weights(values, source_faces, face, weights):
    """values (N,) or (N, k) on the source vertices -> (M,) or (M, k) with resample_weights' (face, weights)."""
    vals = np.asarray(values, dtype=np.float64)
    corners = np.asarray(source_faces)[face]
    if vals.ndim == 1:
        return (weights * vals[corners]).sum(axis=1)
    return np.einsum("mk,mkj->mj", weights, vals[corners])


def resample(values, source_sphere, source_faces, target_sphere):
    """values (N,) or (N, k) on the source cortex vertices -> (M,) or (M, k) on the target's vertices."""
    if len(values) != len(source_sphere):
        raise ValueError(f"values: {len(values)} rows for a source sphere of {len(source_sphere)} vertices (the map "
                         "and the sphere registration must belong to the same cortex mesh)")
    return apply_weights(values, source_faces, *resample_weights(source_sphere, source_faces, target_sphere))
