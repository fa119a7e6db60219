"""Issue 12 from Python and the CLI: [Matthaeus2008]'s worded conventions on the fsaverage head and a sphere
(yaw 0 = handle backwards, +45 at C3 = backwards and laterally, pitch +20 lowers the handle end and
raises the front rim, the three-point frame equals `plan target`), the collision-checked trajectory
workflow, and `simulate compensation` / `simulate contact` (CLI JSON == Python to_dict, seeds,
bad input exit 2)."""
import json
import pathlib
import subprocess

import numpy as np
import pytest

import corticomap.calibration as cal
import corticomap.planning as planning
from corticomap.headsurface import HeadSurface
from cli_support import corticomap_cli
from test_planning_head import icosphere

ROOT = pathlib.Path(__file__).resolve().parents[2]
R = 90.0


def run(*args):
    return subprocess.run([corticomap_cli(), *map(str, args)], capture_output=True, text=True)


def heads():
    V, F = icosphere(4, R)
    out = [("sphere", HeadSurface(V, F), {"Cz": [0, 0, 120], "C3": [-70, 0, 70], "C4": [70, 0, 70]})]
    mesh, fid = ROOT / "meshes" / "fsaverage_head.vtp", ROOT / "meshes" / "fsaverage_fiducials.json"
    if mesh.exists() and fid.exists():
        out.append(("fsaverage", HeadSurface.load(str(mesh)), json.loads(fid.read_text())["landmarks_10_20"]))
    return out


@pytest.mark.parametrize("name,head,L", heads(), ids=[h[0] for h in heads()])
def test_worded_conventions(name, head, L):
    for site in ("Cz", "C3", "C4"):
        t = planning.target(head, L[site], yaw=0)
        y = t.pose[:3, 1]
        assert y[1] < -0.8, (site, y)  # the handle points posterior (RAS -y)
    # "handle 45 deg to the midline, backwards and laterally": +45 at C3 (left), -45 at C4 (right)
    for site, yaw, lateral in (("C3", 45, -1), ("C4", -45, 1)):
        y = planning.target(head, L[site], yaw=yaw).pose[:3, 1]
        assert y[1] < -0.3 and lateral * y[0] > 0.3, (site, y)
    # pitch +20: the handle end comes down, the front rim goes up (signed distances of the casing ends)
    t = planning.target(head, L["Cz"], distance=10)
    handle_end, front = np.array([0, 205, -5, 1.0]), np.array([0, -45, 0, 1.0])
    for T0, T1 in ((t.pose, planning.relax_pitch(t.pose, 20)),):
        h0, h1 = head.signed_distance((np.stack([T0 @ handle_end, T1 @ handle_end]))[:, :3])
        f0, f1 = head.signed_distance((np.stack([T0 @ front, T1 @ front]))[:, :3])
        assert h1 < h0 - 20 and f1 > f0 + 5, (h0, h1, f0, f1)
    # relax_pitch is Rot_x on the right
    Rx = np.eye(4)
    a = np.radians(20)
    Rx[1:3, 1:3] = [[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]]
    assert np.allclose(planning.relax_pitch(t.pose, 20), t.pose @ Rx, atol=1e-12)


def test_three_point_frame_equals_plan_target(tmp_path):
    V, F = icosphere(4, R)
    (tmp_path / "head.obj").write_text("".join(f"v {a} {b} {c}\n" for a, b, c in V) +
                                       "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in F))
    r = run("plan", "target", "--head", tmp_path / "head.obj", "--point", "-40,20,80", "--yaw", 45, "--distance", 2)
    assert r.returncode == 0, r.stderr
    T = np.array(json.loads(r.stdout)["pose"])
    c0 = T[:3, 3]
    c1 = c0 - 30 * T[:3, 1]  # towards the coil front (away from the handle)
    c2 = c0 + 25 * T[:3, 0] + 7 * T[:3, 1]  # on the right-rim side (any component along the handle)
    assert np.allclose(cal.coil_frame(c0, c1, c2), T, atol=1e-12)
    # digitised on the upside, 12 mm above the working surface, with the thickness offset
    up = -12 * T[:3, 2]
    assert np.allclose(cal.coil_frame(c0 + up, c1 + up, c2 + up, 12.0), T, atol=1e-12)


def test_plan_trajectory_workflow_cli_equals_python(tmp_path):
    V, F = icosphere(4, R)
    head = HeadSurface(V, F)
    (tmp_path / "head.obj").write_text("".join(f"v {a} {b} {c}\n" for a, b, c in V) +
                                       "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in F))
    s = planning.target(head, [-70, 10, 60], yaw=30).pose
    e = planning.target(head, [70, 20, 50], distance=2, yaw=-60).pose
    np.savetxt(tmp_path / "s.txt", s)
    np.savetxt(tmp_path / "e.txt", e)
    r = run("plan", "trajectory", "--head", tmp_path / "head.obj", "--start-pose", tmp_path / "s.txt",
            "--target-pose", tmp_path / "e.txt")
    assert r.returncode == 0, r.stderr
    j = json.loads(r.stdout)
    p = planning.plan_trajectory(head, e, start=s).to_dict()
    assert set(p) | {"head"} == set(j)
    assert np.allclose([q["casing_clearance_mm"] for q in p["poses"][1:]],
                       [q["casing_clearance_mm"] for q in j["poses"][1:]], atol=1e-9)
    # non-finite input: exit 2, nothing written
    bad = s.copy()
    bad[0, 3] = np.nan
    np.savetxt(tmp_path / "bad.txt", bad)
    out = tmp_path / "never.json"
    r = run("plan", "trajectory", "--head", tmp_path / "head.obj", "--start-pose", tmp_path / "bad.txt",
            "--target-pose", tmp_path / "e.txt", "--out", out)
    assert r.returncode == 2 and not out.exists(), r.stderr
    r = run("plan", "trajectory", "--head", tmp_path / "head.obj", "--start-pose", tmp_path / "s.txt",
            "--target-pose", tmp_path / "e.txt", "--max-step", "0,1")
    assert r.returncode == 2, r.stderr
    with pytest.raises(ValueError):
        planning.plan_trajectory(head, e, start=bad)


def test_simulate_compensation_cli_equals_python_and_is_seeded(tmp_path):
    args = dict(motion="step", amplitude=10, speed=25, acceleration=25, average=3, duration=2, seed=4)
    out = tmp_path / "c.json"
    r = run("simulate", "compensation", "--motion", "step", "--amplitude", 10, "--speed", 25, "--acceleration", 25,
            "--average", 3, "--duration", 2, "--seed", 4, "--out", out)
    assert r.returncode == 0, r.stderr
    j = json.loads(out.read_text())
    p = planning.simulate_compensation_loop(**args).to_dict()
    assert set(p) | {"motion", "robot"} == set(j)
    for k in ("latency_s", "compensation_time_s", "rms_error_mm", "loops"):
        assert p[k] == j[k], k
    assert p == planning.simulate_compensation_loop(**args).to_dict()  # deterministic
    assert p["rms_error_mm"] != planning.simulate_compensation_loop(**{**args, "seed": 5}).rms_error_mm
    assert p["latency_s"] > 0 and p["compensation_time_s"] >= 0
    for bad in (["--speed", 0], ["--rate", -1], ["--average", 0], ["--max-marker-loss", 0], ["--jitter", "nan,0.1"],
                ["--motion", "jump"]):
        r = run("simulate", "compensation", "--duration", 1, *bad, "--out", tmp_path / "x.json")
        assert r.returncode == 2 and not (tmp_path / "x.json").exists(), (bad, r.stderr)
    with pytest.raises(ValueError):
        planning.simulate_compensation_loop(speed=0)


def test_simulate_contact():
    r = run("simulate", "contact")
    assert r.returncode == 0, r.stderr
    j = json.loads(r.stdout)
    assert j == planning.simulate_contact().to_dict()
    assert j["events"][0]["kind"] == "contact_stop" and j["max_penetration_mm"] <= j["penetration_bound_mm"]
    assert j["backed_off"] and j["final_distance_mm"] > 0
    assert run("simulate", "contact", "--weak", 6, "--strong", 5).returncode == 2
