#!/usr/bin/env python3
"""The numbers of docs/calibration.md beyond the single-seed convergence table of
`corticomap calibrate --convergence`: several seeds, the refined and robust variants, errors from
orthonormalised instead of raw matrices, contaminated training data, a protocol variant, and the
noisy comparison with OpenCV. Deterministic (fixed seeds). Run: .venv/bin/python scripts/calibration_study.py"""
import numpy as np

import corticomap.calibration as cal

SEEDS = range(1, 11)
N_SHOW = [5, 6, 8, 10, 15, 20, 50, 100, 250]


def run(s, method, n_max=250, use_raw=True):
    rows = cal.convergence(s.A, s.B, s.C, method=method, n_min=5, n_max=n_max, test_first=251, test_last=500,
                           use_raw=use_raw)
    return [r.to_dict() for r in rows]


def first_below(rows, key, thr):
    return next((r["n"] for r in rows if r[key] < thr), None)


def fmt(x):
    return "none" if x is None else str(x)


def seeds_table():
    print("## QR36 / QR24 minima over n = 5..250, per seed (test rows 251..500)\n")
    print("| seed | QR36 min e_t (n) | QR36 first n < 0.4 / < 0.3 mm | QR24 min e_t (n) | QR24 e_z there | "
          "QR24 first n < 0.4 / < 0.3 mm | QR36 min theta_t | QR24 min theta_t |")
    print("|---|---|---|---|---|---|---|---|")
    at_n = {m: [] for m in ("qr36", "qr36 orthonormalised", "refined", "robust", "qr24")}
    mins = []
    for seed in SEEDS:
        s = cal.simulate(500, seed=seed)
        q36, q24 = run(s, "qr36"), run(s, "qr24")
        a = min(q36, key=lambda r: r["e_t"])
        b = min(q24, key=lambda r: r["e_t"])
        mins.append(a["e_t"])
        print(f"| {seed} | {a['e_t']:.4f} ({a['n']}) | {fmt(first_below(q36, 'e_t', 0.4))} / "
              f"{fmt(first_below(q36, 'e_t', 0.3))} | {b['e_t']:.4f} ({b['n']}) | {b['e_z']:.4f} | "
              f"{fmt(first_below(q24, 'e_t', 0.4))} / {fmt(first_below(q24, 'e_t', 0.3))} | "
              f"{min(r['theta_t'] for r in q36):.4f} | {min(r['theta_t'] for r in q24):.4f} |")
        by_n = lambda rows: {r["n"]: r for r in rows}
        at_n["qr36"].append(by_n(q36))
        at_n["qr24"].append(by_n(q24))
        at_n["qr36 orthonormalised"].append(by_n(run(s, "qr36", use_raw=False)))
        at_n["refined"].append(by_n(run(s, "refined")))
        at_n["robust"].append(by_n(run(s, "robust")))
    print(f"\nQR36 minimum e_t over the seeds: mean {np.mean(mins):.4f} mm, range {min(mins):.4f}..{max(mins):.4f} "
          f"(paper: 0.2143 mm)\n")
    print("## Mean e_t (mm) over the 10 seeds at selected n\n")
    print("| method | " + " | ".join(f"n={n}" for n in N_SHOW) + " |")
    print("|---|" + "---|" * len(N_SHOW))
    for m, per_seed in at_n.items():
        print(f"| {m} | " + " | ".join(f"{np.mean([d[n]['e_t'] for d in per_seed]):.4f}" for n in N_SHOW) + " |")
    print("\n## Mean theta_t (deg) over the 10 seeds at selected n\n")
    print("| method | " + " | ".join(f"n={n}" for n in N_SHOW) + " |")
    print("|---|" + "---|" * len(N_SHOW))
    for m, per_seed in at_n.items():
        print(f"| {m} | " + " | ".join(f"{np.mean([d[n]['theta_t'] for d in per_seed]):.4f}" for n in N_SHOW) + " |")


def contaminated():
    print("\n## Training data with gross errors (10 % of rows 1..250: marker reading 5-20 mm off)\n")
    print("| method | " + " | ".join(f"n={n}" for n in (20, 50, 100, 250)) + " |")
    print("|---|---|---|---|---|")
    res = {m: {n: [] for n in (20, 50, 100, 250)} for m in ("qr36", "refined", "robust")}
    for seed in SEEDS:
        s = cal.simulate(500, seed=seed)
        rng = np.random.default_rng(1000 + seed)
        B = s.B.copy()
        bad = rng.choice(250, 25, replace=False)
        d = rng.normal(size=(25, 3))
        B[bad, :3, 3] += d / np.linalg.norm(d, axis=1)[:, None] * rng.uniform(5, 20, (25, 1))
        for m in res:
            for n in res[m]:
                r = cal.calibrate(s.A[:n], B[:n], s.C[:n], method=m)
                use = ("X", "Y", "Z", "Z") if m == "refined" else ("X_raw", "Y_raw", "Z_raw", "Z_raw")
                X, Y, Z = (getattr(r, k) for k in use[:3])
                e = cal.errors(s.A[250:], s.B[250:], s.C[250:], X=X, Y=Y, Z=Z)
                res[m][n].append(e.e_t)
    for m in res:
        print(f"| {m} | " + " | ".join(f"{np.mean(v):.4f}" for v in res[m].values()) + " |")


def variant():
    print("\n## Protocol variant: no robot rotation noise, 50 mm probe square (seed 1)\n")
    s = cal.simulate(500, seed=1, robot_sigma_deg=0, probe_side=50)
    rows = run(s, "qr36")
    a = min(rows, key=lambda r: r["e_t"])
    t = min(rows, key=lambda r: r["theta_t"])
    print(f"QR36 min e_t {a['e_t']:.4f} mm (n={a['n']}); min theta_t {t['theta_t']:.4f} deg "
          f"(theta_P {t['theta_P']:.4f}, theta_M {t['theta_M']:.4f}; n={t['n']})")


def opencv():
    import cv2
    print("\n## QR24 vs OpenCV calibrateRobotWorldHandEye on noisy data (marker: A, B), seed 2018\n")
    print("| n | method | |t_X - t_X(QR24)| mm | |t_Z - t_Z(QR24)| mm | angle X deg | angle Z deg | "
          "|t_X - truth| mm | |t_Z - truth| mm |")
    print("|---|---|---|---|---|---|---|---|")
    s = cal.simulate(500, seed=2018)
    ang = lambda R1, R2: np.degrees(np.arccos(np.clip((np.trace(R1.T @ R2) - 1) / 2, -1, 1)))
    for n in (10, 20, 250):
        A, B = s.A[:n], s.B[:n]
        q = cal.qr24(A, B)
        rows = [("QR24", q.X, q.Z)]
        for name in ("SHAH", "LI"):
            Rx, tx, Rz, tz = cv2.calibrateRobotWorldHandEye(
                [a[:3, :3] for a in A], [a[:3, 3:].copy() for a in A], [b[:3, :3] for b in B],
                [b[:3, 3:].copy() for b in B], method=getattr(cv2, "CALIB_ROBOT_WORLD_HAND_EYE_" + name))
            X, Z = np.eye(4), np.eye(4)
            X[:3, :3], X[:3, 3], Z[:3, :3], Z[:3, 3] = Rx, tx.ravel(), Rz, tz.ravel()
            rows.append(("OpenCV " + name, X, Z))
        for name, X, Z in rows:
            print(f"| {n} | {name} | {np.linalg.norm(X[:3, 3] - q.X[:3, 3]):.4f} | "
                  f"{np.linalg.norm(Z[:3, 3] - q.Z[:3, 3]):.4f} | {ang(X[:3, :3], q.X[:3, :3]):.5f} | "
                  f"{ang(Z[:3, :3], q.Z[:3, :3]):.5f} | {np.linalg.norm(X[:3, 3] - s.X[:3, 3]):.4f} | "
                  f"{np.linalg.norm(Z[:3, 3] - s.Z[:3, 3]):.4f} |")


if __name__ == "__main__":
    seeds_table()
    contaminated()
    variant()
    opencv()
