"""One serialisation per result: for every verb that prints or writes JSON, the CLI and the equivalent
Python call on the same input give the same keys (recursively) and the same values, because both are
the result's one to_json in lib (the CLI prints it, Python's to_dict() converts it). The only keys the
CLI adds are the echo of its inputs (file paths, row ranges, the marked point), listed per verb."""
import json
import subprocess

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import corticomap
import corticomap.calibration as cal
import corticomap.planning as planning
import corticomap.registration as reg
from cli_support import ROOT, corticomap_cli
from corticomap.headsurface import HeadSurface
from corticomap.robot import Robot

R = 90.0  # sphere head radius, mm


def run(*args):
    r = subprocess.run([corticomap_cli(), *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def same(cli, py, path="", skip_values=()):
    """Equal key sets at every level and equal values (timings: keys only)."""
    if isinstance(cli, dict):
        assert isinstance(py, dict), path
        assert set(cli) == set(py), f"{path}: CLI-only {set(cli) - set(py)}, Python-only {set(py) - set(cli)}"
        for k in cli:
            if k not in skip_values:
                same(cli[k], py[k], f"{path}.{k}", skip_values)
    elif isinstance(cli, list):
        assert isinstance(py, list) and len(cli) == len(py), path
        for i, (a, b) in enumerate(zip(cli, py)):
            same(a, b, f"{path}[{i}]", skip_values)
    else:
        assert cli == py, f"{path}: CLI {cli!r} != Python {py!r}"


def without(d, *keys):
    for k in keys:
        assert k in d, k
    return {k: v for k, v in d.items() if k not in keys}


@pytest.fixture(scope="module")
def sphere(tmp_path_factory):
    d = tmp_path_factory.mktemp("json_keys")
    rng = np.random.default_rng(0)
    u = rng.normal(size=(1500, 3))
    u /= np.linalg.norm(u, axis=1)[:, None]
    F = ConvexHull(u).simplices.astype(np.int32)
    flip = np.einsum("ij,ij->i", np.cross(u[F[:, 1]] - u[F[:, 0]], u[F[:, 2]] - u[F[:, 0]]), u[F[:, 0]]) < 0
    F[flip] = F[flip][:, [0, 2, 1]]
    V = R * u
    corticomap.io.write_vtp(str(d / "head.vtp"), V, F)
    V, F, _ = corticomap.io.read_mesh(str(d / "head.vtp"))
    return d, V, F, HeadSurface(V, F)


def test_coil_info():
    path = ROOT / "coils" / "MagStim-70.json"
    same(json.loads(run("coil", "info", path, "--json")), corticomap.Coil.load(str(path)).info().to_dict())


@pytest.mark.parametrize("method", ["qr36", "qr24", "refined", "robust"])
def test_calibrate_and_simulate_calibration(tmp_path, method):
    data, truth, out = tmp_path / "cal.csv", tmp_path / "truth.json", tmp_path / "calib.json"
    run("simulate", "calibration", "--n", 40, "--seed", 3, "--out", data, "--truth", truth)
    same(json.loads(truth.read_text()), cal.simulate(40, seed=3).to_dict())
    run("calibrate", "--method", method, "--data", data, "--train", "1:30", "--out", out)
    d = cal.read_csv(str(data))
    py = cal.calibrate(d.A[:30], d.B[:30], d.C[:30], method=method).to_dict()
    same(without(json.loads(out.read_text()), "data", "train_rows"), py)


def test_simulate_digitization_and_register(sphere, tmp_path):
    d, V, F, _ = sphere
    fj = tmp_path / "fid.json"
    fj.write_text(json.dumps({"nasion": [0, R, 0.0], "lpa": [-R, 0, 0.0], "rpa": [R, 0, 0.0],
                              "landmarks_10_20": {"Cz": [0, 0, R], "C3": [-R / 2 ** 0.5, 0, R / 2 ** 0.5]}}))
    pts, lm, tg, truth = tmp_path / "p0.csv", tmp_path / "lm0.csv", tmp_path / "tg0.csv", tmp_path / "truth.json"
    run("simulate", "digitization", "--surface", d / "head.vtp", "--fiducials", fj, "--n", 100, "--seed", 7,
        "--misplacement", "5,5", "--out-points", pts, "--out-landmarks", lm, "--out-targets", tg, "--truth", truth)
    s = reg.simulate_digitization(V, F, reg.read_fiducials(str(fj)), n=100, seed=7, max_translation=5, max_rotation=5)
    same(without(json.loads(truth.read_text()), "seed"), s.to_dict())
    pts, lm, out = tmp_path / "p.csv", tmp_path / "lm.csv", tmp_path / "reg.json"
    np.savetxt(pts, s.points, delimiter=",", header="x,y,z", comments="", fmt="%.17g")
    rows = [f"{n},{','.join('%.17g' % x for x in np.r_[i, h])}" for n, i, h in
            zip(s.landmarks.names, s.landmarks.image, s.landmarks.head)]
    lm.write_text("name,image_x,image_y,image_z,head_x,head_y,head_z\n" + "\n".join(rows) + "\n")
    run("register", "--surface", d / "head.vtp", "--points", pts, "--landmarks", lm, "--out", out)
    P = np.loadtxt(pts, delimiter=",", skiprows=1)
    L = np.loadtxt(lm, delimiter=",", skiprows=1, usecols=range(1, 7))
    py = reg.register(V, F, P, L[:, 3:], L[:, :3], landmark_names=s.landmarks.names).to_dict()
    same(json.loads(out.read_text()), py)


def test_map_summary(sphere, tmp_path):
    d, V, F, _ = sphere
    cortex = 0.7 * V
    corticomap.io.write_vtp(str(d / "cortex.vtp"), cortex, F)
    cv, cf, cn = corticomap.io.read_mesh(str(d / "cortex.vtp"))
    coil = corticomap.Coil.load(str(ROOT / "coils" / "MagStim-70.json"))
    sim = corticomap.mapping.simulate(cv, cf, V, F, coil, hotspot_vertex=10, n=20, seed=4)
    stim, out, summary = tmp_path / "stim.csv", tmp_path / "map.vtp", tmp_path / "s.json"
    cols = ["pos_x", "pos_y", "pos_z", "x_x", "x_y", "x_z", "y_x", "y_y", "y_z", "z_x", "z_y", "z_z", "APB"]
    rows = [np.r_[T[:3, 3], T[:3, 0], T[:3, 1], T[:3, 2], y] for T, y in zip(sim.poses, sim.responses[:, 0])]
    np.savetxt(stim, rows, delimiter=",", header=",".join(cols), comments="", fmt="%.17g")
    run("map", "--cortex", d / "cortex.vtp", "--stimuli", stim, "--coil", ROOT / "coils" / "MagStim-70.json",
        "--stat", "kendall,cog", "--device", "cpu", "--out", out, "--summary", summary)
    rec = corticomap.mapping.read_stimuli(str(stim))
    py = corticomap.map(cv, cf, rec.poses, rec.responses, coil, stat=["kendall", "cog"], muscles=rec.muscles,
                        didt=rec.didt, device="cpu", normals=cn).to_dict()
    same(json.loads(summary.read_text()), py, skip_values=("timing_s",))


def test_plan_target_grid_trajectory(sphere, tmp_path):
    d, V, F, head = sphere
    head_file = d / "head.vtp"
    j = json.loads(run("plan", "target", "--head", head_file, "--point", "10,20,100", "--distance", 3, "--yaw", 45))
    py = planning.target(head, [10, 20, 100], distance=3, yaw=45).to_dict()
    same(without(j, "head", "point", "distance_mm", "yaw_deg"), py)
    j = json.loads(run("plan", "grid", "--head", head_file, "--point", "-30,10,95", "--spacing", "20,10", "--extent",
                       "1,1,0,1", "--yaw", 45, "--distance", 5))
    py = planning.grid(head, [-30, 10, 95], distance=5, yaw=45, spacing=(20, 10), extent=(1, 1, 0, 1)).to_dict()
    same(without(j, "head", "spacing_mm", "extent", "projection"), py)
    start, target = planning.target(head, [-70, 10, 60], yaw=30).pose, planning.target(head, [70, 20, 50], yaw=-60).pose
    np.savetxt(tmp_path / "start.txt", start, fmt="%.17g")
    np.savetxt(tmp_path / "target.txt", target, fmt="%.17g")
    j = json.loads(run("plan", "trajectory", "--head", head_file, "--start-pose", tmp_path / "start.txt",
                       "--target-pose", tmp_path / "target.txt"))
    start, target = np.loadtxt(tmp_path / "start.txt"), np.loadtxt(tmp_path / "target.txt")
    same(without(j, "head"), planning.plan_trajectory(head, target, start=start).to_dict())


def test_plan_trajectory_with_robot_and_path(sphere, tmp_path):
    d, V, F, head = sphere
    viper = Robot.load("adept-viper-s850")
    tri, tool = np.eye(4), np.eye(4)
    tri[:3, 3], tool[2, 3] = [300, 0, 0], 100
    np.savetxt(tmp_path / "tri.txt", tri)
    np.savetxt(tmp_path / "tool.txt", tool)
    a = np.radians(20)
    start_img = planning.target(head, [0, R * np.cos(a), R * np.sin(a)], yaw=90).pose
    q = viper.inverse(tri @ start_img @ np.linalg.inv(tool))[0]
    q_text = ",".join("%.17g" % x for x in q)
    target = planning.target(head, [0, -60, 60], yaw=90).pose
    np.savetxt(tmp_path / "target.txt", target, fmt="%.17g")
    j = json.loads(run("plan", "trajectory", "--head", d / "head.vtp", "--robot", "adept-viper-s850",
                       "--image-to-robot", tmp_path / "tri.txt", "--tool", tmp_path / "tool.txt", "--start-joints",
                       q_text, "--target-pose", tmp_path / "target.txt"))
    q = np.array([float(x) for x in q_text.split(",")])
    plan = planning.plan_trajectory(head, np.loadtxt(tmp_path / "target.txt"), robot=viper, start_joints=q,
                                    image_to_robot=tri, tool=tool)
    same(without(j, "head"), plan.to_dict())
    # plan path along the same robot coil poses, from a CSV
    poses = [tri @ T for T in plan.trajectory.poses[1:]]
    cols = [f"m{r}{c}" for r in range(3) for c in range(4)]
    np.savetxt(tmp_path / "poses.csv", [T[:3].ravel() for T in poses], delimiter=",", header=",".join(cols),
               comments="", fmt="%.17g")
    j = json.loads(run("plan", "path", "--robot", "adept-viper-s850", "--poses", tmp_path / "poses.csv", "--start",
                       q_text, "--tool", tmp_path / "tool.txt", "--objective", "rjm"))
    P = np.loadtxt(tmp_path / "poses.csv", delimiter=",", skiprows=1).reshape(-1, 3, 4)
    P = np.concatenate([P, np.tile([0, 0, 0, 1.0], (len(P), 1, 1))], axis=1)
    same(j, planning.optimal_path(viper, q, P, tool=tool, objective="rjm").to_dict())


def test_plan_fk_ik(tmp_path):
    viper = Robot.load("adept-viper-s850")
    tool = np.eye(4)
    tool[2, 3] = 100
    np.savetxt(tmp_path / "tool.txt", tool)
    q = [10, -50, 190, 20, 40, 30.0]
    j = json.loads(run("plan", "fk", "--joints", ",".join(map(str, q)), "--tool", tmp_path / "tool.txt"))
    same(j, planning.fk(viper, q, tool=tool).to_dict())
    T = np.array(j["coil_pose"])
    np.savetxt(tmp_path / "T.txt", T, fmt="%.17g")
    j = json.loads(run("plan", "ik", "--pose", tmp_path / "T.txt", "--tool", tmp_path / "tool.txt", "--start",
                       ",".join(map(str, q))))
    same(j, planning.ik(viper, np.loadtxt(tmp_path / "T.txt"), tool=tool, start=q).to_dict())


def test_bench_plan_keys():
    j = json.loads(run("bench", "plan", "--json", "--repeats", 1, "--no-eager"))
    same(j, planning.bench_plan(1, False), skip_values=tuple(j))


def test_simulate_compensation_and_contact(tmp_path):
    j = json.loads(run("simulate", "compensation", "--motion", "step", "--amplitude", 10, "--duration", 1, "--seed", 2))
    py = planning.simulate_compensation_loop(motion="step", amplitude=10, duration=1, seed=2).to_dict()
    same(without(j, "motion", "robot"), py)
    j = json.loads(run("simulate", "compensation", "--duration", 1, "--no-samples"))
    same(without(j, "motion", "robot"), planning.simulate_compensation_loop(duration=1).to_dict(samples=False))
    same(json.loads(run("simulate", "contact", "--tilt", 10)), planning.simulate_contact(tilt=10).to_dict())


def test_session_import_navigator_summary(tmp_path):
    """`session import`'s 'navigator' object is NavigatorSession.to_dict() (Brainsight text, 4 samples)."""
    rows = []
    for i in range(4):
        pose = "\t".join(f"{v:g}" for v in [10.0 * i, 0, 80, 1, 0, 0, 0, -1, 0, 0, 0, -1])
        rows.append(f"Sample {i + 1}\t{i + 1}\t{pose}\t12:00:{i:02d}.000\t{50 + 10 * i}")
    nav = tmp_path / "samples.txt"
    nav.write_text("# Version: 13\n# Coordinate system: NIfTI:Aligned\n# Encoding: UTF-8\n"
                   "# Sample Name\tIndex\tLoc. X\tLoc. Y\tLoc. Z\tm0n0\tm0n1\tm0n2\tm1n0\tm1n1\tm1n2\tm2n0\tm2n1"
                   "\tm2n2\tTime\tEMG Peak-to-peak 1\n" + "\n".join(rows) + "\n")
    j = json.loads(run("session", "import", "--navigator", nav, "--out", tmp_path / "stim.csv"))
    same(j["navigator"], corticomap.navigator.read(str(nav)).to_dict())
