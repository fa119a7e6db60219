#!/usr/bin/env python3
"""End-to-end targeting accuracy ([Matthaeus2008] Sec. 6.1.1.3, Table 6.4; issue 12): a Monte-Carlo chain through
the package's own calibration (qr36 on simulated data, [Wang2018]'s protocol), registration
(landmarks + ICP on simulated digitisation of the fsaverage head) and tracker/robot noise. Per trial
one calibration and one registration ([Matthaeus2008] re-did the whole set-up per trial), then the coil is
commanded to each landmark (C3, Cz, C4, Fpz, Oz; yaw +45 / 0 / -45 / 0 / 0) and lands at

  ^I T_C(actual) = ^I T_H ^H T_T Z^-1 * [ Z' ^T T_H(reading) ^H T_I' ^I T_C(target) Y'^-1 ] * N_robot * Y

(primes: estimates; Z = ^R T_T, Y = ^E T_C the coil in the flange frame, from the calibration). Reported:
coil-centre error, orientation error, and the shift of the |E| maximum on the cortex (fsaverage5 pial,
MagStim-70 at 1 A/us, vertices within 40 mm of the target) between the planned and the actual pose:
median and 95th percentile.

  .venv/bin/python scripts/targeting_accuracy.py [--trials 100] [--seed 1]   (markdown table on stdout)"""

import argparse
import json
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "bindings" / "python"))

import corticomap  # noqa: E402
import corticomap.calibration as cal  # noqa: E402
import corticomap.planning as planning  # noqa: E402
import corticomap.registration as reg  # noqa: E402
from corticomap.headsurface import HeadSurface  # noqa: E402

LANDMARKS = (("C3", 45), ("Cz", 0), ("C4", -45), ("Fpz", 0), ("Oz", 0))
THESIS = {"Fpz": "2.5 ± 0.87", "Cz": "1.5 ± 0.61", "C3": "1.9 ± 0.65", "C4": "1.8 ± 1.20", "Oz": "2.5 ± 1.06"}


def rot(rng, sigma_deg):
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    a = np.radians(sigma_deg * rng.normal())
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K


def noisy(T, rng, mm, deg):
    N = np.eye(4)
    N[:3, :3] = rot(rng, deg)
    N[:3, 3] = rng.normal(scale=mm, size=3)
    return T @ N


def angle_deg(R):
    return np.degrees(np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--trials", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--calibration-poses", type=int, default=50)
    ap.add_argument("--head-jitter", type=float, nargs=2, default=(0.25, 0.15), help="mm, deg (Polaris, Sec. 3.4.4.3)")
    ap.add_argument("--robot-noise", type=float, nargs=2, default=(0.02, 0.01), help="mm, deg (Viper repeatability)")
    ap.add_argument("--json", help="write the per-trial errors here")
    a = ap.parse_args()
    head_mesh, fid_file = ROOT / "meshes" / "fsaverage_head.vtp", ROOT / "meshes" / "fsaverage_fiducials.json"
    head = HeadSurface.load(str(head_mesh))
    fid = json.loads(fid_file.read_text())
    L = fid["landmarks_10_20"]
    hv, hf, _ = corticomap.io.read_mesh(str(head_mesh))
    cv, cf, _ = corticomap.io.read_mesh(str(ROOT / "meshes" / "fsaverage5_pial_both.vtp"))
    coil = corticomap.Coil.load(str(ROOT / "coils" / "MagStim-70.json"))
    targets = {n: planning.target(head, L[n], yaw=y) for n, y in LANDMARKS}
    near = {n: cv[np.linalg.norm(cv - targets[n].surface_point, axis=1) < 40] for n, _ in LANDMARKS}

    def field_max(points, T):
        E = corticomap.efield(coil, points, pose=T, didt=1e6, device="cpu")
        return points[np.argmax(np.linalg.norm(E, axis=1))]

    planned_max = {n: field_max(near[n], targets[n].pose) for n, _ in LANDMARKS}
    rng = np.random.default_rng(a.seed)
    fids = {k: np.asarray(fid[k], float) for k in ("nasion", "lpa", "rpa")}
    R_T_H = np.eye(4)
    R_T_H[:3, 3] = (450, 0, 350)  # the head in the robot's working volume (mm)
    res = {n: {"centre": [], "angle": [], "field": []} for n, _ in LANDMARKS}
    for t in range(a.trials):
        s = cal.simulate(a.calibration_poses, seed=a.seed * 100003 + t)
        est = cal.calibrate(s.A, s.B, s.C, "qr36")
        Z, Y, Ze, Ye = s.Z, s.Y, est.Z, est.Y  # ^R T_T and ^E T_P (the coil frame in the flange)
        d = reg.simulate_digitization(hv, hf, fids, n=500, seed=a.seed * 7919 + t)
        H_T_I = d.T_head_from_image
        r = reg.register(hv, hf, d.points, d.landmarks.head, d.landmarks.image)
        H_T_I_est = np.linalg.inv(r.icp.T)
        I_T_H = np.linalg.inv(H_T_I)
        T_T_H = np.linalg.inv(Z) @ R_T_H  # where the head marker is seen by the tracker
        for n, _ in LANDMARKS:
            reading = noisy(T_T_H, rng, *a.head_jitter)
            flange = Ze @ reading @ H_T_I_est @ targets[n].pose @ np.linalg.inv(Ye)
            actual = I_T_H @ np.linalg.inv(T_T_H) @ np.linalg.inv(Z) @ noisy(flange, rng, *a.robot_noise) @ Y
            T0 = targets[n].pose
            res[n]["centre"].append(float(np.linalg.norm(actual[:3, 3] - T0[:3, 3])))
            res[n]["angle"].append(float(angle_deg(T0[:3, :3].T @ actual[:3, :3])))
            res[n]["field"].append(float(np.linalg.norm(field_max(near[n], actual) - planned_max[n])))
    print(
        f"{a.trials} trials, seed {a.seed}; calibration qr36 on {a.calibration_poses} simulated poses (paper noise),"
        f" registration 500 points + 3 landmarks, head jitter {a.head_jitter[0]} mm / {a.head_jitter[1]} deg, robot "
        f"{a.robot_noise[0]} mm / {a.robot_noise[1]} deg\n"
    )
    print(
        "| landmark | coil centre error (mm) median / 95 % | orientation error (deg) median / 95 % | "
        "field-maximum shift on the cortex (mm) median / 95 % | [Matthaeus2008] Table 6.4 accuracy (mm) |"
    )
    print("|---|---|---|---|---|")
    for n, _ in LANDMARKS:
        c, g, f = (np.asarray(res[n][k]) for k in ("centre", "angle", "field"))
        print(
            f"| {n} | {np.median(c):.2f} / {np.percentile(c, 95):.2f} | {np.median(g):.2f} / {np.percentile(g, 95):.2f}"
            f" | {np.median(f):.2f} / {np.percentile(f, 95):.2f} | {THESIS[n]} |"
        )
    if a.json:
        pathlib.Path(a.json).write_text(json.dumps(res))


if __name__ == "__main__":
    main()
