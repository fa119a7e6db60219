#!/usr/bin/env python3
"""Writes the sample anatomy into meshes/ (run by `make build`; see meshes/README.md).

Sources, all bundled inside PyPI packages (nothing is downloaded at run time):
  nilearn: nilearn/datasets/data/fsaverage5/{pial,white}_{left,right}.gii.gz (FreeSurfer surface RAS, mm)
  mne:     mne/data/fsaverage/fsaverage-head.fif, fsaverage-fiducials.fif (MRI = surface RAS, metres)
           and the standard 10-20 montage, which MNE keeps in the fsaverage MRI frame.
Everything is written in one frame, fsaverage surface RAS in mm, and checked to agree: the
cortex must lie inside the head surface, the fiducials and 10-20 positions on it.

Idempotent: when every output exists and is newer than this script it returns at once.
"""
import json
import os
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
MESHES = ROOT / "meshes"
OUTPUTS = [f"fsaverage5_{s}_{h}.vtp" for s in ("pial", "white", "sphere") for h in ("lh", "rh")] + [
    "fsaverage5_pial_both.vtp", "cortex_327684.vtp", "fsaverage_head.vtp", "fsaverage_fiducials.json"]
LANDMARKS = ["Cz", "C3", "C4", "Fz", "Pz", "Oz", "Fpz", "T7", "T8"]


def up_to_date():
    script_time = pathlib.Path(__file__).stat().st_mtime
    return all((MESHES / f).exists() and (MESHES / f).stat().st_mtime >= script_time for f in OUTPUTS)


def enclosed_volume(v, f):
    """Signed volume (divergence theorem), positive when faces are wound outward."""
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    return float((a * np.cross(b, c)).sum() / 6.0)


def outward(v, f, what):
    """Faces of a closed surface wound so the normals point outward (checked by signed volume)."""
    if enclosed_volume(v, f) < 0:
        print(f"setup-anatomy: {what}: faces were wound inward, flipped", file=sys.stderr)
        f = f[:, [0, 2, 1]]
    assert enclosed_volume(v, f) > 0, what
    return np.ascontiguousarray(f, dtype=np.int32)


def midpoint_subdivide(v, f):
    """Each triangle -> 4 (edge midpoints); shared edges get one new vertex. Closed genus-0
    surface: V' = V + E = V + 3F/2, so 10,242 -> 40,962 -> 163,842 vertices."""
    edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    unique, inverse = np.unique(edges, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    mid = len(v) + inverse.reshape(3, -1).T  # columns: ab, bc, ca
    v2 = np.vstack([v, 0.5 * (v[unique[:, 0]] + v[unique[:, 1]])])
    a, b, c = f.T
    ab, bc, ca = mid.T
    f2 = np.concatenate([np.stack([a, ab, ca], 1), np.stack([b, bc, ab], 1),
                         np.stack([c, ca, bc], 1), np.stack([ab, bc, ca], 1)])
    return v2, f2.astype(np.int32)


def winding_numbers(points, v, f, chunk=256):
    """Generalised winding number of a closed surface at each point (1 inside, 0 outside):
    sum of the triangles' solid angles (Van Oosterom & Strackee 1983) over 4 pi."""
    out = []
    for start in range(0, len(points), chunk):
        p = points[start:start + chunk, None, :]
        a, b, c = v[f[:, 0]] - p, v[f[:, 1]] - p, v[f[:, 2]] - p
        la, lb, lc = (np.linalg.norm(x, axis=2) for x in (a, b, c))
        num = np.einsum("ijk,ijk->ij", a, np.cross(b, c))
        den = (la * lb * lc + np.einsum("ijk,ijk->ij", a, b) * lc + np.einsum("ijk,ijk->ij", b, c) * la
               + np.einsum("ijk,ijk->ij", c, a) * lb)
        out.append(2 * np.arctan2(num, den).sum(axis=1) / (4 * np.pi))
    return np.concatenate(out)


def closest_points_on_surface(points, v, f):
    """Exact closest point on a triangle surface, brute force over triangles (few points)."""
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    result = []
    for p in points:
        n = np.cross(b - a, c - a)
        n /= np.linalg.norm(n, axis=1, keepdims=True)
        q = p - np.einsum("ij,ij->i", p - a, n)[:, None] * n  # projection on each plane
        # barycentric inside test of the projection
        v0, v1, v2 = b - a, c - a, q - a
        d00, d01, d11 = (np.einsum("ij,ij->i", x, y) for x, y in ((v0, v0), (v0, v1), (v1, v1)))
        d20, d21 = np.einsum("ij,ij->i", v2, v0), np.einsum("ij,ij->i", v2, v1)
        den = d00 * d11 - d01 * d01
        s, t = (d11 * d20 - d01 * d21) / den, (d00 * d21 - d01 * d20) / den
        inside = (s >= 0) & (t >= 0) & (s + t <= 1)
        candidates = [np.where(inside[:, None], q, np.inf)]
        for e0, e1 in ((a, b), (b, c), (c, a)):  # closest point on each edge segment
            d = e1 - e0
            u = np.clip(np.einsum("ij,ij->i", p - e0, d) / np.einsum("ij,ij->i", d, d), 0, 1)
            candidates.append(e0 + u[:, None] * d)
        cand = np.concatenate(candidates)
        dist = np.linalg.norm(cand - p, axis=1)
        result.append(cand[np.nanargmin(np.where(np.isfinite(dist), dist, np.inf))])
    return np.array(result)


def main():
    if up_to_date():
        return 0
    import mne
    import nibabel as nib
    import nilearn
    from scipy.spatial import cKDTree

    from corticomap import io

    MESHES.mkdir(exist_ok=True)
    fs5 = pathlib.Path(nilearn.__file__).parent / "datasets" / "data" / "fsaverage5"
    surfaces = {}
    for surf in ("pial", "white", "sphere"):
        for hemi, side in (("lh", "left"), ("rh", "right")):
            gii = nib.load(str(fs5 / f"{surf}_{side}.gii.gz"))
            v = np.asarray(gii.darrays[0].data, dtype=np.float64)
            f = outward(v, np.asarray(gii.darrays[1].data), f"fsaverage5 {surf} {hemi}")
            assert v.shape == (10242, 3), v.shape
            surfaces[surf, hemi] = (v, f)
            io.write_vtp(str(MESHES / f"fsaverage5_{surf}_{hemi}.vtp"), v, f)

    (vl, fl), (vr, fr) = surfaces["pial", "lh"], surfaces["pial", "rh"]
    both_v, both_f = np.vstack([vl, vr]), np.vstack([fl, fr + len(vl)]).astype(np.int32)
    hemisphere = np.r_[np.zeros(len(vl)), np.ones(len(vr))]
    io.write_vtp(str(MESHES / "fsaverage5_pial_both.vtp"), both_v, both_f, {"hemisphere": hemisphere})

    dense = []
    for v, f in ((vl, fl), (vr, fr)):
        for _ in range(2):
            v, f = midpoint_subdivide(v, f)
        dense.append((v, f))
    (dl, gl), (dr, gr) = dense
    cortex_v = np.vstack([dl, dr])
    cortex_f = np.vstack([gl, gr + len(dl)]).astype(np.int32)
    assert cortex_v.shape == (327684, 3), cortex_v.shape
    io.write_vtp(str(MESHES / "cortex_327684.vtp"), cortex_v, cortex_f,
                 {"hemisphere": np.r_[np.zeros(len(dl)), np.ones(len(dr))]})

    mne_fsaverage = pathlib.Path(mne.__file__).parent / "data" / "fsaverage"
    head = mne.read_bem_surfaces(str(mne_fsaverage / "fsaverage-head.fif"), verbose=False)[0]
    assert head["coord_frame"] == mne.io.constants.FIFF.FIFFV_COORD_MRI
    head_v = 1000.0 * np.asarray(head["rr"], dtype=np.float64)  # m -> mm
    head_f = outward(head_v, np.asarray(head["tris"]), "fsaverage head")
    io.write_vtp(str(MESHES / "fsaverage_head.vtp"), head_v, head_f)

    fiducials, frame = mne.io.read_fiducials(str(mne_fsaverage / "fsaverage-fiducials.fif"), verbose=False)
    assert frame == mne.io.constants.FIFF.FIFFV_COORD_MRI
    names = {mne.io.constants.FIFF.FIFFV_POINT_NASION: "nasion", mne.io.constants.FIFF.FIFFV_POINT_LPA: "lpa",
             mne.io.constants.FIFF.FIFFV_POINT_RPA: "rpa"}
    fid = {names[int(p["ident"])]: 1000.0 * np.asarray(p["r"], dtype=np.float64) for p in fiducials}

    builtin = mne.channels.get_builtin_montages()
    montage_name = "colin27_1020" if "colin27_1020" in builtin else "standard_1020"
    montage = mne.channels.make_standard_montage(montage_name).get_positions()
    assert montage["coord_frame"] == "mri", montage["coord_frame"]
    # MNE's standard montage shares fsaverage's fiducials: a check that it is in the same frame
    for key in ("nasion", "lpa", "rpa"):
        assert np.linalg.norm(1000.0 * montage[key] - fid[key]) < 0.01, key
    raw = np.array([1000.0 * montage["ch_pos"][name] for name in LANDMARKS])
    on_head = closest_points_on_surface(raw, head_v, head_f)

    # Frame agreement: cortex inside the head, fiducials and electrodes on the scalp.
    inside_pial = winding_numbers(both_v[::4], head_v, head_f)
    inside_white = winding_numbers(np.vstack([surfaces["white", "lh"][0], surfaces["white", "rh"][0]])[::4],
                                   head_v, head_f)
    assert inside_pial.min() > 0.5 and inside_white.min() > 0.5, "cortex is not inside the head surface"
    scalp_gap = cKDTree(head_v).query(both_v)[0]
    fid_gap = np.linalg.norm(closest_points_on_surface(np.array(list(fid.values())), head_v, head_f)
                             - np.array(list(fid.values())), axis=1)
    electrode_gap = np.linalg.norm(on_head - raw, axis=1)
    assert scalp_gap.min() > 3.0 and fid_gap.max() < 10.0 and electrode_gap.max() < 10.0
    checks = {
        "pial_vertices_inside_head_fraction": float((inside_pial > 0.5).mean()),
        "white_vertices_inside_head_fraction": float((inside_white > 0.5).mean()),
        "min_pial_to_head_vertex_mm": round(float(scalp_gap.min()), 2),
        "fiducial_to_head_surface_mm": {k: round(float(d), 2) for k, d in zip(fid, fid_gap)},
        "landmark_to_head_surface_mm": {k: round(float(d), 2) for k, d in zip(LANDMARKS, electrode_gap)},
    }
    record = {
        "frame": "fsaverage surface RAS (FreeSurfer tkrRAS = MNE 'mri'), mm",
        "nasion": fid["nasion"].round(3).tolist(),
        "lpa": fid["lpa"].round(3).tolist(),
        "rpa": fid["rpa"].round(3).tolist(),
        "landmarks_10_20": {k: p.round(3).tolist() for k, p in zip(LANDMARKS, on_head)},
        "landmarks_10_20_montage": {k: p.round(3).tolist() for k, p in zip(LANDMARKS, raw)},
        "sources": {
            "fiducials": f"mne {mne.__version__}: mne/data/fsaverage/fsaverage-fiducials.fif",
            "landmarks_10_20_montage": f"mne {mne.__version__} montage '{montage_name}' (fsaverage MRI frame)",
            "landmarks_10_20": "the montage positions moved to the closest point of fsaverage_head.vtp",
            "cortex": f"nilearn {nilearn.__version__}: nilearn/datasets/data/fsaverage5",
        },
        "checks": checks,
    }
    text = json.dumps(record, indent=2) + "\n"
    tmp = MESHES / f"fsaverage_fiducials.json.tmp-{os.getpid()}"
    tmp.write_text(text)
    tmp.replace(MESHES / "fsaverage_fiducials.json")
    print(f"setup-anatomy: wrote {len(OUTPUTS)} files into {MESHES} "
          f"(cortex inside head: {checks['pial_vertices_inside_head_fraction']:.0%}, "
          f"closest scalp {checks['min_pial_to_head_vertex_mm']} mm)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
