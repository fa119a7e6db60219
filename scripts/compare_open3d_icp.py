#!/usr/bin/env python3
"""Registration accuracy and time: corticomap's landmark + ICP + 3 x RMS deletion (exact closest
points on the triangles) against Open3D's point-to-point ICP (registration_icp with
TransformationEstimationPointToPoint) started from the same landmark transform on the same data.

Data: `corticomap simulate digitization`'s model on meshes/fsaverage_head.vtp (10 trials, 500 points
sigma 0.5 mm, landmarks nasion/LPA/RPA sigma 3 mm, misplacement up to 20 mm / 20 degrees). Open3D
registers to a point cloud, so it gets the mesh vertices and, separately, a dense uniform sampling
of the surface. Target error: at the scalp points under C3, C4 and Cz; surface RMS: distance of the
registered points to the triangles, for every method measured the same way.

Open3D is not in requirements.txt (the open3d-cpu wheel and its dependencies take ~780 MB and need
the system's libusb-1.0); install it where you run this: pip install open3d-cpu "numpy<2".
Times include building the search structure (corticomap) but not the surface sampling (Open3D).
Usage: python scripts/compare_open3d_icp.py [--trials 10] [--samples 100000]"""
import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bindings" / "python"))
import corticomap.io as cio  # noqa: E402
import corticomap.registration as reg  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--trials", type=int, default=10)
    ap.add_argument("--samples", type=int, default=100000, help="dense surface sampling for Open3D")
    ap.add_argument("--max-distance", type=float, default=10.0, help="Open3D max correspondence distance (mm)")
    a = ap.parse_args()
    head, fid_path = ROOT / "meshes" / "fsaverage_head.vtp", ROOT / "meshes" / "fsaverage_fiducials.json"
    if not head.exists():
        sys.exit("meshes/fsaverage_head.vtp missing: run .venv/bin/python scripts/setup-anatomy.py")
    v, f, _ = cio.read_mesh(str(head))
    fid = reg.read_fiducials(str(fid_path))
    try:
        import open3d as o3d
    except ImportError as e:
        print(f"open3d not importable ({e}); only corticomap is measured", file=sys.stderr)
        o3d = None

    methods = {"corticomap register (exact closest points, accelerated ICP, 3 x RMS deletion)": [],
               "corticomap icp without outlier deletion": []}
    if o3d is not None:
        o3d.utility.random.seed(1)  # the surface sampling is random
        mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(v), o3d.utility.Vector3iVector(f))
        targets = {f"Open3D point-to-point, {len(v)} mesh vertices": o3d.geometry.PointCloud(mesh.vertices),
                   f"Open3D point-to-point, {a.samples} surface samples":
                       mesh.sample_points_uniformly(number_of_points=a.samples)}
        for k in targets:
            methods[k] = []
        crit = o3d.pipelines.registration.ICPConvergenceCriteria(relative_fitness=1e-10, relative_rmse=1e-10,
                                                                 max_iteration=500)
    for k in range(a.trials):
        s = reg.simulate_digitization(v, f, fid, n=500, noise=0.5, landmark_noise=3.0, max_translation=20,
                                      max_rotation=20, seed=100 + k)
        start = reg.landmark_transform(s.landmarks.head, s.landmarks.image).T
        runs = []
        t0 = time.perf_counter()
        r = reg.register(v, f, s.points, s.landmarks.head, s.landmarks.image)
        runs.append((r.icp.T, time.perf_counter() - t0, r.icp.inlier))
        t0 = time.perf_counter()
        r = reg.icp(v, f, s.points, start, reject_outliers=False)
        runs.append((r.T, time.perf_counter() - t0, None))
        if o3d is not None:
            src = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(s.points))
            for tgt in targets.values():
                t0 = time.perf_counter()
                res = o3d.pipelines.registration.registration_icp(
                    src, tgt, a.max_distance, start,
                    o3d.pipelines.registration.TransformationEstimationPointToPoint(), crit)
                runs.append((np.asarray(res.transformation), time.perf_counter() - t0, None))
        for (T, dt, inlier), name in zip(runs, methods):
            tre = reg.target_errors(T, s.targets.head, s.targets.image)
            moved = s.points @ T[:3, :3].T + T[:3, 3]
            _, d = reg.closest_points(v, f, moved if inlier is None else moved[inlier])
            methods[name].append((tre.mean(), tre.max(), np.sqrt(np.mean(d ** 2)), dt))
        landmark_tre = reg.target_errors(start, s.targets.head, s.targets.image)
        methods.setdefault("landmarks only (Horn, start value)", []).append(
            (landmark_tre.mean(), landmark_tre.max(), np.nan, np.nan))

    print("| method | mean target error (mm) | max target error (mm) | RMS point-surface distance (mm) "
          "| time per registration (ms) |")
    print("| --- | --- | --- | --- | --- |")
    for name, rows in methods.items():
        m = np.array(rows)
        rms = np.nanmean(m[:, 2]) if not np.isnan(m[:, 2]).all() else float("nan")
        ms = 1e3 * np.nanmean(m[:, 3]) if not np.isnan(m[:, 3]).all() else float("nan")
        print(f"| {name} | {m[:, 0].mean():.3f} | {m[:, 1].max():.3f} | {rms:.3f} | {ms:.1f} |")


if __name__ == "__main__":
    main()
