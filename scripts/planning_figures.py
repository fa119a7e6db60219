#!/usr/bin/env python3
"""Figures and tables of docs/planning.md (issue 12), reproducible from the seeds given here.

  .venv/bin/python scripts/planning_figures.py conventions   # docs/figures/planning-conventions.png
  .venv/bin/python scripts/planning_figures.py loop          # docs/figures/planning-loop-*.png + tables
  .venv/bin/python scripts/planning_figures.py all

Needs the built extension (make build) and, for the conventions figure, meshes/ (fsaverage head)."""

import json
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "bindings" / "python"))
FIG = ROOT / "docs" / "figures"

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import corticomap.planning as planning  # noqa: E402
from corticomap.headsurface import HeadSurface  # noqa: E402

CASING = dict(x=(-80, 80), y=(-45, 45), handle=(45, 205), handle_x=(-20, 20))


def outline(T, z=0.0):
    """Casing rectangle and handle rectangle of pose T in world coordinates (x, y, z rows)."""
    (x0, x1), (y0, y1) = CASING["x"], CASING["y"]
    (h0, h1), (hx0, hx1) = CASING["handle"], CASING["handle_x"]
    box = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]], float)
    hand = np.array([[hx0, h0], [hx1, h0], [hx1, h1], [hx0, h1], [hx0, h0]], float)

    def w(P):
        P3 = np.column_stack([P, np.full(len(P), z), np.ones(len(P))])
        return (T @ P3.T).T[:, :3]

    return w(box), w(hand)


def conventions():
    mesh, fid = ROOT / "meshes" / "fsaverage_head.vtp", ROOT / "meshes" / "fsaverage_fiducials.json"
    head = HeadSurface.load(str(mesh))
    L = json.loads(fid.read_text())["landmarks_10_20"]
    V = head.vertices
    fig, ax = plt.subplots(1, 2, figsize=(12, 6))
    a = ax[0]
    top = V[V[:, 2] > 20]
    a.scatter(top[:, 0], top[:, 1], s=0.3, c="0.8")
    for name, yaw, colour in (("Cz", 0, "k"), ("C3", 45, "tab:blue"), ("C4", -45, "tab:red")):
        t = planning.target(head, L[name], yaw=yaw)
        box, hand = outline(t.pose)
        a.plot(box[:, 0], box[:, 1], colour)
        a.fill(hand[:, 0], hand[:, 1], colour, alpha=0.4)
        p = t.pose[:3, 3]
        a.annotate(f"{name}: yaw {yaw:+d}°", p[:2] + [0, 8], ha="center", color=colour)
    a.annotate("anterior (nose)", (0, 95), ha="center")
    a.annotate("left", (-95, -110), ha="center")
    a.annotate("right", (95, -110), ha="center")
    a.set_aspect("equal")
    a.set_xlabel("x (mm, RAS: + right)")
    a.set_ylabel("y (mm, + anterior)")
    a.set_title(
        "seen from above: yaw 0 = handle backwards (shaded),\n+45° at C3 / −45° at C4 = backwards and laterally"
    )
    # pitch: side view of a coil over Cz, handle backwards, pitch 0 and +20
    b = ax[1]
    side = V[np.abs(V[:, 0]) < 3]
    b.scatter(side[:, 1], side[:, 2], s=0.5, c="0.7")
    t = planning.target(head, L["Cz"], distance=10)
    for deg, colour in ((0, "k"), (20, "tab:green"), (-20, "tab:purple")):
        T = planning.relax_pitch(t.pose, deg)
        for z in (0.0, -20.0):
            box, hand = outline(T, z)
            b.plot(box[:, 1], box[:, 2], colour, lw=0.8)
        _, hand = outline(T, -20)
        b.plot(hand[:, 1], hand[:, 2], colour, lw=2, label=f"pitch {deg:+d}°")
    b.set_aspect("equal")
    b.legend()
    b.set_xlabel("y (mm, + anterior)")
    b.set_ylabel("z (mm)")
    b.set_title("relax_pitch about the axis across the handle:\n+α lowers the handle end, raises the front rim")
    fig.tight_layout()
    FIG.mkdir(parents=True, exist_ok=True)
    fig.savefig(FIG / "planning-conventions.png", dpi=110)
    print("wrote", FIG / "planning-conventions.png")


def loop():
    common = dict(max_joint_speed_fraction=1.0, max_coil_speed=1e5, max_head_speed=0, seed=1)
    speeds, avs = (3, 10, 25, 50, 100), (1, 3, 6, 10, 30, 100)
    lat, comp = np.zeros((len(speeds), len(avs))), np.zeros((len(speeds), len(avs)))
    for i, sp in enumerate(speeds):
        for j, av in enumerate(avs):
            r = planning.simulate_compensation_loop(
                motion="step",
                amplitude=100,
                head_speed=1000,
                speed=sp,
                acceleration=sp,
                average=av,
                duration=12 if sp < 10 else 6,
                **common,
            )
            lat[i, j], comp[i, j] = 1000 * r.latency_s, 1000 * r.compensation_time_s
    rows = ["| speed % | " + " | ".join(f"av = {a}" for a in avs) + " |", "|---" * (len(avs) + 1) + "|"]
    for what, M in (("latency (ms)", lat), ("compensation time (ms)", comp)):
        print(f"\n{what}, 100 mm step of the head marker at 1 m/s, Polaris-like tracker 60 Hz, 0.1 mm / 0.1°:")
        print("\n".join(rows))
        for i, sp in enumerate(speeds):
            print(f"| {sp} | " + " | ".join(f"{x:.0f}" for x in M[i]) + " |")
    # residual error over time: 10 mm and 100 mm steps at 10 %, breathing, wiggles with/without prediction
    fig, ax = plt.subplots(2, 2, figsize=(12, 7))
    for a, amp in zip(ax[0], (10, 100)):
        for sp in (10, 25, 100):
            r = planning.simulate_compensation_loop(
                motion="step", amplitude=amp, head_speed=200, speed=sp, acceleration=sp, duration=4, **common
            ).to_dict()
            s = r["samples"]
            a.plot(
                s["t_s"],
                s["error_mm"],
                label=f"speed {sp} %: latency {1000 * r['latency_s']:.0f} ms, "
                f"compensation {1000 * r['compensation_time_s']:.0f} ms",
            )
        a.set_title(f"{amp} mm step of the head (200 mm/s), average 5")
        a.set_xlabel("t (s)")
        a.set_ylabel("coil-to-target error (mm)")
        a.legend(fontsize=8)
    print("\nresidual with and without the constant-velocity Kalman predictor (speed 50 %, average 3, 8 s, seed 1):")
    print("| head motion | rms error (mm), ring-buffer mean | rms error (mm), Kalman | max error (mm), mean / Kalman |")
    print("|---|---|---|---|")
    for motion, amp, period in (("oscillation", 5, 4), ("oscillation", 5, 2), ("wiggle", 2, 1), ("still", 0, 4)):
        m, k = (
            planning.simulate_compensation_loop(
                motion=motion, amplitude=amp, period=period, speed=50, acceleration=50, average=3,
                predict=predict, duration=8, **common,
            )
            for predict in (False, True)
        )
        print(
            f"| {motion} {amp} mm, period {period} s | {m.rms_error_mm:.2f} | {k.rms_error_mm:.2f} | "
            f"{m.max_error_mm:.2f} / {k.max_error_mm:.2f} |"
        )
    for a, (motion, amp, period) in zip(ax[1], (("oscillation", 5, 4), ("wiggle", 2, 1))):
        for predict, colour in ((False, "tab:orange"), (True, "tab:blue")):
            r = planning.simulate_compensation_loop(
                motion=motion,
                amplitude=amp,
                period=period,
                speed=50,
                acceleration=50,
                average=3,
                predict=predict,
                duration=8,
                **common,
            )
            d = r.to_dict()
            a.plot(
                d["samples"]["t_s"],
                d["samples"]["error_mm"],
                colour,
                label=("Kalman" if predict else "ring-buffer mean") + f": rms {r.rms_error_mm:.2f} mm",
            )
        a.set_title(f"{motion}: {amp} mm, period {period} s (speed 50 %, average 3)")
        a.set_xlabel("t (s)")
        a.set_ylabel("coil-to-target error (mm)")
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(FIG / "planning-loop.png", dpi=100)
    print("wrote", FIG / "planning-loop.png")


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else "all"
    if what in ("conventions", "all"):
        conventions()
    if what in ("loop", "all"):
        loop()
