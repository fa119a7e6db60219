"""corticomap.headsurface and the head-surface planning functions (targets Sec. 3.4.1, grids Sec. 5.1.1
method 3, the trajectory heuristic Sec. 3.4.2, casing collisions) on an icosphere head made here:
closed-form sphere references (ray-sphere, radial normals), a NumPy brute-force closest point,
SciPy rotations for the yaw, and the CLI 'plan target|grid|trajectory' (JSON equal to Python,
robot joint paths on the Viper s850, exit codes for unreachable and infeasible input)."""
import json
import pathlib
import subprocess

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import corticomap.planning as planning
from corticomap.headsurface import HeadSurface
from corticomap.robot import Robot
from cli_support import corticomap_cli

ROOT = pathlib.Path(__file__).resolve().parents[2]
R = 90.0


def icosphere(levels, r):
    t = (1 + 5 ** 0.5) / 2
    v = [np.array(p, float) for p in [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
                                      (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
         (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        mid, nf = {}, []

        def m(a, b, mid=mid):
            k = (min(a, b), max(a, b))
            if k not in mid:
                v.append((v[a] + v[b]) / 2)
                mid[k] = len(v) - 1
            return mid[k]

        for a, b, c in f:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    v = np.array(v)
    return r * v / np.linalg.norm(v, axis=1)[:, None], np.array(f)


@pytest.fixture(scope="module")
def sphere():
    V, F = icosphere(5, R)
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    n = np.cross(b - a, c - a)
    n /= np.linalg.norm(n, axis=1)[:, None]
    dev = R - np.abs(np.einsum("ij,ij->i", n, a)).min()  # the mesh's largest deviation from the sphere
    return HeadSurface(V, F), V, F, dev


def brute_closest(p, V, F):
    """Closest point over all triangles: plane projection when inside, else the nearest edge point."""
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    n = np.cross(b - a, c - a)
    n /= np.linalg.norm(n, axis=1)[:, None]
    q = p - np.einsum("ij,ij->i", n, p - a)[:, None] * n
    inside = np.ones(len(F), bool)
    for u, w in ((a, b), (b, c), (c, a)):
        inside &= np.einsum("ij,ij->i", n, np.cross(w - u, q - u)) >= 0
    best = np.where(inside[:, None], q, np.nan)
    cands = [best]
    for u, w in ((a, b), (b, c), (c, a)):
        t = np.clip(np.einsum("ij,ij->i", p - u, w - u) / np.einsum("ij,ij->i", w - u, w - u), 0, 1)
        cands.append(u + t[:, None] * (w - u))
    d = np.stack([np.linalg.norm(x - p, axis=1) for x in cands])
    d = np.where(np.isnan(d), np.inf, d)
    k = np.unravel_index(np.argmin(d), d.shape)
    return cands[k[0]][k[1]], d[k]


def angle_deg(u, v):
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(u, v)), np.dot(u, v)))


def test_rays_and_closest_points(sphere):
    head, V, F, dev = sphere
    rng = np.random.default_rng(1)
    o = rng.normal(size=(40, 3))
    o = 250 * o / np.linalg.norm(o, axis=1)[:, None]
    d = rng.uniform(-20, 20, size=(40, 3)) - o
    d /= np.linalg.norm(d, axis=1)[:, None]
    hits = head.ray_cast(o, d)
    b = np.einsum("ij,ij->i", o, d)
    t = -b - np.sqrt(b * b - (np.einsum("ij,ij->i", o, o) - R * R))
    cos_inc = np.abs(np.einsum("ij,ij->i", d, (o + t[:, None] * d) / R))
    assert hits.hit.all()
    assert np.all(np.abs(hits.distance - t) <= dev / cos_inc + 1e-9)
    miss = head.ray_cast(np.array([[0, 0, 200.0]]), np.array([[1.0, 0, 0]]))
    assert not miss.hit[0] and np.isnan(miss.distance[0])
    pts = rng.uniform(-150, 150, size=(15, 3))
    cp = head.closest_point(pts)
    for i, p in enumerate(pts):
        q, dist = brute_closest(p, V, F)
        assert abs(cp.distance[i] - dist) < 1e-9
        assert np.linalg.norm(cp.point[i] - q) < 1e-9
    sd = head.signed_distance(np.array([[0, 0, 0.0], [0, 0, 130.0], [50, 0, 0.0]]))
    assert abs(sd[0] + R) <= dev + 1e-9 and abs(sd[1] - 40) <= dev + 1e-9 and abs(sd[2] + 40) <= dev + 1e-9
    with pytest.raises(ValueError):
        HeadSurface(V, F[:, :2])


def test_target_closed_form(sphere):
    head, V, F, dev = sphere
    rng = np.random.default_rng(2)
    for _ in range(30):
        u = rng.normal(size=3)
        u /= np.linalg.norm(u)
        if abs(u[1]) > 0.95:
            continue
        yaw, dist, sx, sy = rng.uniform(-180, 180), rng.uniform(0, 20), rng.uniform(-5, 5), rng.uniform(-5, 5)
        t = planning.target(head, (R + 15) * u, distance=dist, yaw=yaw, shift_x=sx, shift_y=sy)
        T, p, n = t.pose, t.surface_point, t.normal
        Rm = T[:3, :3]
        assert np.abs(Rm.T @ Rm - np.eye(3)).max() < 1e-12 and abs(np.linalg.det(Rm) - 1) < 1e-12
        assert np.allclose(T[3], [0, 0, 0, 1])
        assert angle_deg(Rm[:, 2], -p) < 0.5  # inward sphere normal (neighbourhood normal of the mesh)
        assert np.allclose(Rm[:, 2], -n, atol=1e-12)
        # gamma = 0: handle (+y) along -N projected on the tangent plane (backwards), x = y x z; yaw about
        # +z (SciPy).
        y0 = -(np.array([0, 1.0, 0]) - n[1] * n)
        y0 /= np.linalg.norm(y0)
        R0 = np.column_stack([np.cross(y0, -n), y0, -n])
        assert np.allclose(Rm, R0 @ Rotation.from_euler("z", yaw, degrees=True).as_matrix(), atol=1e-12)
        assert np.allclose(T[:3, 3], p + dist * n + sx * Rm[:, 0] + sy * Rm[:, 1], atol=1e-12)
        assert abs(np.linalg.norm(p) - R) <= dev + 1e-9
    # Forehead: N normal to the surface, the superior direction is used: the handle points up (as just
    # above the forehead, where "backwards" projects upwards); at the occiput it points down.
    t = planning.target(head, [0, 120, 0])
    assert angle_deg(t.pose[:3, 1], [0, 0, 1]) < 0.5
    t = planning.target(head, [0, -120, 0])
    assert angle_deg(t.pose[:3, 1], [0, 0, -1]) < 0.5


def test_grid_fig_5_2(sphere):
    head, V, F, dev = sphere
    g = planning.grid(head, [-30, 10, 95], distance=5, yaw=45, spacing=(20, 10), extent=(1, 2, 2, 3))
    assert g.poses.shape == (24, 4, 4)
    B = g.base.pose
    z = B[:3, 2]
    for (i, j), gp, sp, T, n in zip(g.indices, g.grid_points, g.surface_points, g.poses, g.normals):
        assert np.allclose(np.linalg.inv(B) @ np.append(gp, 1), [20 * i, 10 * j, 0, 1], atol=1e-12)
        b = gp @ z
        t = -b - np.sqrt(b * b - (gp @ gp - R * R))
        h = gp + t * z
        assert np.linalg.norm(sp - h) <= dev / abs(z @ h / R) + 1e-9
        assert np.allclose(T[:3, 3], sp + 5 * n, atol=1e-12)
        y0 = -(np.array([0, 1.0, 0]) - n[1] * n)  # the handle at yaw 0: backwards
        y0 /= np.linalg.norm(y0)
        assert abs(angle_deg(y0, T[:3, 1]) - 45) < 1e-9
    with pytest.raises(ValueError, match="grid point"):
        planning.grid(head, [0, 0, 100], spacing=(30, 10), extent=(4, 0, 0, 0))


def test_trajectory_and_collision(sphere):
    head, V, F, dev = sphere
    start = planning.target(head, [-70, 10, 60], yaw=30).pose
    target = planning.target(head, [70, 20, 50], distance=2, yaw=-60).pose
    tr = planning.trajectory(head, start, target, centre=[0, 0, 0])
    P = tr.poses
    assert np.array_equal(P[0], start) and np.array_equal(P[-1], target)
    assert len(P) == 2 + tr.n_a + tr.n_t and tr.segments[1] == "lift"
    seg = np.array(tr.segments)
    up = (seg == "lift") | (seg == "arc")
    assert np.all(head.signed_distance(P[up, :3, 3]) >= tr.lift_mm - dev)
    arc = seg == "arc"
    c = P[arc, :3, 3]
    assert np.allclose(P[arc, :3, 2], -c / np.linalg.norm(c, axis=1)[:, None], atol=1e-12)
    ts = tr.arc_t[arc]
    assert np.allclose(tr.yaw_deg[arc], (1 - ts) * tr.start_yaw_deg + ts * tr.end_yaw_deg, atol=1e-12)
    assert np.allclose(np.diff(tr.yaw_deg[arc]), (tr.end_yaw_deg - tr.start_yaw_deg) / tr.n_a, atol=1e-9)
    col = planning.check_collision(head, P)
    assert col.first_colliding_pose == -1
    pushed = target.copy()
    pushed[:3, 3] += 8 * target[:3, 2]
    col = planning.check_collision(head, np.stack([start, pushed]))
    assert col.first_colliding_pose == 1 and abs(col.penetration_mm - (8 - 2)) < dev + 0.05  # d_C = 2 mm out
    with pytest.raises(ValueError, match="opposite sides"):
        planning.trajectory(head, planning.target(head, [0, 0, 100]).pose,
                            planning.target(head, [0, 0, -100]).pose,
                            centre=[0, 0, 0])


# ---- CLI ------------------------------------------------------------------------------------------
def cli_path():
    return corticomap_cli("plan trajectory")


def run(*args):
    return subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)


@pytest.fixture(scope="module")
def files(tmp_path_factory, sphere):
    _, V, F, _ = sphere
    d = tmp_path_factory.mktemp("head")
    with open(d / "head.obj", "w") as f:
        f.writelines("v %.17g %.17g %.17g\n" % tuple(v) for v in V)  # repr() is np.float64(...) in numpy 2
        f.writelines("f %d %d %d\n" % tuple(t + 1) for t in F)
    tri = np.eye(4)
    tri[:3, 3] = [300, 0, 0]  # the head centre where the thesis-like example puts it
    tool = np.eye(4)
    tool[2, 3] = 100
    np.savetxt(d / "tri.txt", tri)
    np.savetxt(d / "tool.txt", tool)
    far = np.eye(4)
    far[:3, 3] = [3000, 0, 0]
    np.savetxt(d / "far.txt", far)
    behind = np.eye(4)
    behind[:3, 3] = [-200, 0, 110]  # the flange above the top of the head lands at (-200, 0, 300): joint 1 = 180
    np.savetxt(d / "behind.txt", behind)
    return d, tri, tool


def test_cli_target_grid_match_python(files, sphere):
    head = sphere[0]
    d, _, _ = files
    r = run("plan", "target", "--head", d / "head.obj", "--point", "10,20,100", "--distance", 3, "--yaw", 45)
    assert r.returncode == 0, r.stderr
    j = json.loads(r.stdout)
    assert np.allclose(j["pose"], planning.target(head, [10, 20, 100], distance=3, yaw=45).pose, atol=1e-12)
    r = run("plan", "grid", "--head", d / "head.obj", "--point", "-30,10,95", "--spacing", "20,10",
            "--extent", "1,2,2,3",
            "--yaw", 45, "--distance", 5, "--out", d / "grid.json")
    assert r.returncode == 0, r.stderr
    g = json.loads((d / "grid.json").read_text())
    py = planning.grid(head, [-30, 10, 95], distance=5, yaw=45, spacing=(20, 10), extent=(1, 2, 2, 3))
    assert np.allclose([t["pose"] for t in g["targets"]], py.poses, atol=1e-12)
    assert run("plan", "grid", "--head", d / "head.obj", "--point", "0,0,100", "--extent", "1,x,1,1").returncode == 2


def test_cli_robot_target_and_trajectory(files, sphere):
    head = sphere[0]
    d, tri, tool = files
    viper = Robot.load("adept-viper-s850")
    a = np.radians(20)
    start_img = planning.target(head, [0, R * np.cos(a), R * np.sin(a)], yaw=90).pose
    q = viper.inverse(tri @ start_img @ np.linalg.inv(tool))[0]
    r = run("plan", "target", "--head", d / "head.obj", "--point", "0,-60,60", "--yaw", 90,
            "--robot", "adept-viper-s850",
            "--image-to-robot", d / "tri.txt", "--tool", d / "tool.txt")
    assert r.returncode == 0, r.stderr
    j = json.loads(r.stdout)
    for s in j["solutions"]:
        assert np.allclose(viper.forward(s["joints_deg"]) @ tool, j["robot_coil_pose"], atol=1e-6)
    out = d / "traj.json"
    r = run("plan", "trajectory", "--head", d / "head.obj", "--robot", "adept-viper-s850", "--image-to-robot",
            d / "tri.txt", "--tool", d / "tool.txt", "--start-joints", ",".join("%.12g" % x for x in q),
            "--target-point", "0,-60,60", "--yaw", 90, "--out", out)
    assert r.returncode == 0, r.stderr
    j = json.loads(out.read_text())
    poses = j["poses"]
    assert np.allclose(poses[-1]["pose"], planning.target(head, [0, -60, 60], yaw=90).pose, atol=1e-12)
    for p in poses[1:]:  # every joint solution realises its coil pose (pitch 0: not relaxed)
        assert p["pitch_deg"] == 0
        assert np.allclose(viper.forward(p["joints_deg"]) @ tool, tri @ np.array(p["pose"]), atol=1e-6)
    # Unreachable: the head 3 m from the robot; the reason is named and the exit code is 3.
    r = run("plan", "target", "--head", d / "head.obj", "--point", "0,0,100", "--robot", "adept-viper-s850",
            "--image-to-robot", d / "far.txt")
    assert r.returncode == 3 and "workspace" in r.stderr and json.loads(r.stdout)["unreachable"].startswith("workspace")
    r = run("plan", "target", "--head", d / "head.obj", "--point", "0,0,100", "--yaw", 180,
            "--robot", "adept-viper-s850",
            "--image-to-robot", d / "behind.txt", "--tool", d / "tool.txt")
    assert r.returncode == 3 and "joint limit" in r.stderr, r.stderr
    assert "joint 1" in json.loads(r.stdout)["unreachable"], r.stdout
    # An unreachable trajectory names the pose and why, exit 2, nothing written.
    out2 = d / "never.json"
    r = run("plan", "trajectory", "--head", d / "head.obj", "--robot", "adept-viper-s850", "--image-to-robot",
            d / "far.txt", "--tool", d / "tool.txt", "--start-joints", "0,0,180,0,0,0", "--target-point", "0,0,100",
            "--out", out2)
    assert r.returncode == 2 and "pose" in r.stderr and not out2.exists(), r.stderr


def test_cli_infeasible_trajectory(files, sphere):
    head = sphere[0]
    d, _, _ = files
    start = planning.target(head, [-70, 0, 60]).pose
    inside = planning.target(head, [70, 0, 50]).pose.copy()  # attributes are read-only
    inside[:3, 3] += 15 * inside[:3, 2]  # 15 mm into the head
    np.savetxt(d / "start.txt", start)
    np.savetxt(d / "inside.txt", inside)
    out = d / "bad.json"
    r = run("plan", "trajectory", "--head", d / "head.obj", "--start-pose", d / "start.txt", "--target-pose",
            d / "inside.txt", "--out", out)
    assert r.returncode == 2 and "infeasible" in r.stderr and "lower" in r.stderr and not out.exists(), r.stderr
    r = run("plan", "trajectory", "--head", d / "head.obj", "--start-pose", d / "start.txt",
            "--target-point", "70,0,50")
    assert r.returncode == 0, r.stderr
    j = json.loads(r.stdout)
    assert all(p["casing_clearance_mm"] > -1 for p in j["poses"][1:])


def test_fsaverage_head_when_present():
    """On the shipped fsaverage scalp (meshes/, generated by make build; skipped when absent): targets at
    the 10-20 positions C3/C4 sit on the surface, a C3 -> C4 trajectory clears the head with the casing,
    and a 7 x 7 grid around C3 stays on the scalp."""
    mesh, fid = ROOT / "meshes" / "fsaverage_head.vtp", ROOT / "meshes" / "fsaverage_fiducials.json"
    if not (mesh.exists() and fid.exists()):
        pytest.skip("meshes/fsaverage_head.vtp not generated (make build)")
    head = HeadSurface.load(str(mesh))
    L = json.loads(fid.read_text())["landmarks_10_20"]
    s = planning.target(head, L["C3"], yaw=45)
    e = planning.target(head, L["C4"], yaw=-45)
    for t, name in ((s, "C3"), (e, "C4")):
        assert np.linalg.norm(t.surface_point - L[name]) < 0.5  # the montage lies on this scalp
        assert abs(head.signed_distance(t.surface_point[None])[0]) < 1e-9
    tr = planning.trajectory(head, s.pose, e.pose)
    col = planning.check_collision(head, tr.poses)
    assert col.first_colliding_pose == -1 and np.all(col.clearance_mm[1:-1] > 5)
    g = planning.grid(head, L["C3"], yaw=45, spacing=(10, 10), extent=(3, 3, 3, 3))
    assert np.all(np.abs(head.signed_distance(g.surface_points)) < 1e-9)
