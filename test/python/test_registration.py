"""corticomap.registration against independent references: SciPy's Kabsch (Rotation.align_vectors)
for Horn, a NumPy brute-force point-to-triangle distance for the closest points, the acceptance
benchmark on a synthetic head (and on fsaverage when meshes/ exists), and the CLI's files and exit codes."""
import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial import ConvexHull
from scipy.spatial.transform import Rotation

import corticomap.io as cio
import corticomap.registration as reg
from cli_support import corticomap_cli

ROOT = Path(__file__).resolve().parents[2]


def synthetic_head(n=2500, seed=0):
    """Ellipsoid (75, 95, 85 mm) with a nose bump, triangulated by the convex hull of sphere points,
    wound outward; fiducials at fixed directions (as test/cpp/registration/synthetic_head.h)."""
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    faces = ConvexHull(d).simplices.astype(np.int32)

    def radius(u):
        u = u / np.linalg.norm(u, axis=-1, keepdims=True)
        re = 1 / np.sqrt((u[..., 0] / 75) ** 2 + (u[..., 1] / 95) ** 2 + (u[..., 2] / 85) ** 2)
        nose = np.array([0, 1, -0.35]) / np.linalg.norm([0, 1, -0.35])
        a = np.arccos(np.clip(u @ nose, -1, 1))
        return (re * (1 + 0.14 * np.exp(-a ** 2 / (2 * 0.12 ** 2))))[..., None] * u

    v = radius(d)
    a, b, c = v[faces[:, 0]], v[faces[:, 1]], v[faces[:, 2]]
    flip = np.einsum("ij,ij->i", np.cross(b - a, c - a), a + b + c) < 0
    faces[flip] = faces[flip][:, [0, 2, 1]]
    fid = {k: radius(np.array(u, float)) for k, u in
           {"nasion": (0, 1, -0.05), "lpa": (-1, 0, -0.1), "rpa": (1, 0, -0.1), "Cz": (0, -0.05, 1),
            "C3": (-0.7, -0.05, 0.7), "C4": (0.7, -0.05, 0.7)}.items()}
    return v, faces, fid


def brute_force_distance(v, f, q):
    """Distance from each query to the nearest triangle: min over interior projections, edges, vertices."""
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    out = np.empty(len(q))
    for i, p in enumerate(q):
        cands = [np.linalg.norm(p - x, axis=1) for x in (a, b, c)]
        for u, w in ((a, b), (b, c), (c, a)):
            e = w - u
            s = np.clip(np.einsum("ij,ij->i", p - u, e) / np.einsum("ij,ij->i", e, e), 0, 1)
            cands.append(np.linalg.norm(p - (u + s[:, None] * e), axis=1))
        e0, e1, r = b - a, c - a, p - a
        d00, d01, d11 = (e0 * e0).sum(1), (e0 * e1).sum(1), (e1 * e1).sum(1)
        r0, r1 = (r * e0).sum(1), (r * e1).sum(1)
        det = d00 * d11 - d01 ** 2
        s, t = (d11 * r0 - d01 * r1) / det, (d00 * r1 - d01 * r0) / det
        inside = (s >= 0) & (t >= 0) & (s + t <= 1)
        proj = np.linalg.norm(p - (a + s[:, None] * e0 + t[:, None] * e1), axis=1)
        cands.append(np.where(inside, proj, np.inf))
        out[i] = np.min(np.stack(cands))
    return out


def test_horn_equals_scipy_kabsch():
    rng = np.random.default_rng(1)
    for _ in range(10):
        P = rng.normal(scale=50, size=(25, 3))
        R = Rotation.random(random_state=rng).as_matrix()
        Q = P @ R.T + rng.normal(scale=20, size=3) + rng.normal(scale=1.0, size=P.shape)
        T = reg.horn(P, Q)
        R_ref, _ = Rotation.align_vectors(Q - Q.mean(0), P - P.mean(0))
        R_ref = R_ref.as_matrix()
        assert np.abs(T[:3, :3] - R_ref).max() < 1e-10
        assert np.abs(T[:3, 3] - (Q.mean(0) - R_ref @ P.mean(0))).max() < 1e-9


def test_closest_points_equal_brute_force():
    v, f, _ = synthetic_head(300)
    q = np.random.default_rng(2).uniform(-120, 120, size=(60, 3))
    c, d = reg.closest_points(v, f, q)
    np.testing.assert_allclose(d, brute_force_distance(v, f, q), rtol=0, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(c - q, axis=1), d, atol=1e-12)


def trials(v, f, fid, n_trials=10, outliers=0.0):
    tre, rms, missed, removed = [], [], 0, 0
    for k in range(n_trials):
        s = reg.simulate_digitization(v, f, fid, n=500, noise=0.5, landmark_noise=3.0, max_translation=20,
                                      max_rotation=20, outlier_fraction=outliers, seed=100 + k)
        r = reg.register(v, f, s.points, s.landmarks.head, s.landmarks.image).icp
        tre.extend(reg.target_errors(r.T, s.targets.head, s.targets.image))
        rms.append(r.rms)
        missed += int(np.sum(s.outlier & r.inlier))
        removed += r.outliers
    return np.mean(tre), np.mean(rms), missed, removed


def test_acceptance_on_synthetic_head():
    v, f, fid = synthetic_head()
    tre, rms, _, _ = trials(v, f, fid)
    assert tre <= 1.0
    assert abs(rms - 0.5) < 0.1


def test_acceptance_on_fsaverage_head():
    head, fj = ROOT / "meshes" / "fsaverage_head.vtp", ROOT / "meshes" / "fsaverage_fiducials.json"
    if not (head.exists() and fj.exists()):
        pytest.skip("meshes/fsaverage_head.vtp missing (scripts/setup-anatomy.py); the synthetic test covers the logic")
    v, f, _ = cio.read_mesh(str(head))
    tre, rms, _, _ = trials(v, f, reg.read_fiducials(str(fj)))
    assert tre <= 1.0
    assert abs(rms - 0.5) < 0.1


def test_five_percent_gross_outliers_are_all_removed():
    v, f, fid = synthetic_head()
    tre, _, missed, removed = trials(v, f, fid, n_trials=3, outliers=0.05)
    assert missed == 0
    assert 3 * 25 <= removed <= 3 * 40
    assert tre <= 1.0


def test_icp_without_deletion_keeps_every_point_and_bad_input_raises():
    v, f, fid = synthetic_head(800)
    s = reg.simulate_digitization(v, f, fid, n=200, seed=3)
    r = reg.icp(v, f, s.points, np.linalg.inv(s.T_head_from_image), reject_outliers=False)
    assert r.outliers == 0 and r.inlier.all() and r.rounds == 1
    with pytest.raises(ValueError, match="at least 3 landmarks"):
        reg.landmark_transform(np.zeros((2, 3)), np.zeros((2, 3)))
    line = np.outer(np.arange(4.0), [1, 1, 1])
    with pytest.raises(ValueError, match="collinear"):
        reg.landmark_transform(line, line)
    with pytest.raises(ValueError, match="at least 3 digitised points"):
        reg.icp(v, f, np.zeros((0, 3)), np.eye(4))


# ---- CLI ------------------------------------------------------------------------------------------
def cli_path():
    return corticomap_cli("register")


def run(*args):
    return subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)


def test_cli_simulate_register_round_trip(tmp_path):
    v, f, fid = synthetic_head()
    head, fj = tmp_path / "head.vtp", tmp_path / "fid.json"
    cio.write_vtp(str(head), v, f)
    fj.write_text(json.dumps({"nasion": fid["nasion"].tolist(), "lpa": fid["lpa"].tolist(), "rpa": fid["rpa"].tolist(),
                              "landmarks_10_20": {k: fid[k].tolist() for k in ("C3", "C4", "Cz")}}))
    p, lm, tg, truth, out = (tmp_path / n for n in ("p.csv", "lm.csv", "tg.csv", "truth.json", "reg.json"))
    r = run("simulate", "digitization", "--surface", head, "--fiducials", fj, "--n", 500, "--noise", 0.5,
            "--landmark-noise", 3, "--misplacement", "20,20", "--seed", 4, "--out-points", p, "--out-landmarks", lm,
            "--out-targets", tg, "--truth", truth)
    assert r.returncode == 0, r.stderr
    r = run("register", "--surface", head, "--points", p, "--landmarks", lm, "--targets", tg, "--out", out)
    assert r.returncode == 0, r.stderr
    j, t = json.loads(out.read_text()), json.loads(truth.read_text())
    T = np.array(j["T_image_from_head"])
    assert T.shape == (4, 4)
    assert j["target_error_mean_mm"] <= 1.0 and set(j["target_errors_mm"]) == {"C3", "C4", "Cz"}
    # the reported target errors are those of T against the simulator's truth
    tgt = t["targets"]["C3"]
    assert abs(np.linalg.norm(T[:3, :3] @ tgt["head"] + T[:3, 3] - tgt["image"]) - j["target_errors_mm"]["C3"]) < 1e-6
    assert j["landmark_fre_rms_mm"] > 1 and abs(j["inlier_rms_mm"] - 0.5) < 0.15
    for key in ("inlier_mean_mm", "inlier_max_mm", "outliers", "iterations", "rounds"):
        assert key in j


def test_cli_bad_input_exits_2(tmp_path):
    v, f, _ = synthetic_head(400)
    head = tmp_path / "head.vtp"
    cio.write_vtp(str(head), v, f)
    pts = tmp_path / "p.csv"
    pts.write_text("x,y,z\n" + "\n".join(f"{a},{b},{c}" for a, b, c in v[:50]) + "\n")
    hdr = "name,image_x,image_y,image_z,head_x,head_y,head_z\n"
    two, line, empty = tmp_path / "two.csv", tmp_path / "line.csv", tmp_path / "empty.csv"
    two.write_text(hdr + "a,0,0,0,0,0,0\nb,1,0,0,1,0,0\n")
    line.write_text(hdr + "a,0,0,0,0,0,0\nb,1,1,1,1,1,1\nc,2,2,2,2,2,2\n")
    empty.write_text("x,y,z\n")
    good = tmp_path / "good.csv"
    good.write_text(hdr + "a,0,0,0,0,0,0\nb,10,0,0,10,0,0\nc,0,10,0,0,10,0\n")
    out = tmp_path / "reg.json"
    for lm, p, msg in ((two, pts, "at least 3 landmarks"), (line, pts, "collinear"), (good, empty, "no points")):
        r = run("register", "--surface", head, "--points", p, "--landmarks", lm, "--out", out)
        assert r.returncode == 2 and msg in r.stderr, r.stderr
    assert not out.exists()
    notnii = tmp_path / "t1.nii"
    notnii.write_text("not an image\n")
    for path in (notnii, head):
        r = run("headmodel", "--mri", path, "--out", tmp_path / "h.vtp")
        assert r.returncode == 2 and "NIfTI" in r.stderr, r.stderr
