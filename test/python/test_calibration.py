"""corticomap.calibration against independent references: OpenCV's calibrateRobotWorldHandEye (QR24),
SciPy's Rotation.align_vectors (Horn), a NumPy re-implementation of the error measures (Eqs 8-13),
SciPy's least_squares (the LM refinement), and the CLI's files, exit codes and messages.

OpenCV solves A' X' = Z' B' with A' = ^c T_w, X' = ^w T_b, Z' = ^c T_g, B' = ^g T_b. Our
A_i X = Z B_i (A = ^R T_E, X = ^E T_M, Z = ^R T_T, B = ^T T_M) has the same structure, so A goes in as
"world2cam", B as "base2gripper", and OpenCV's "base2world" is our X, its "gripper2cam" our Z (in
our set-up OpenCV's camera is the robot base, its world the flange, its base the marker and its
gripper the tracker)."""
import json
import pathlib
import subprocess

import numpy as np
import pytest
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

import corticomap.calibration as cal
from cli_support import corticomap_cli

ROOT = pathlib.Path(__file__).resolve().parents[2]


def noise_free(n, seed):
    return cal.simulate(n, seed=seed, point_sigma=0, robot_sigma_deg=0, robot_sigma_mm=0)


def opencv_qr24_equivalent(A, B, method):
    cv2 = pytest.importorskip("cv2")
    Rx, tx, Rz, tz = cv2.calibrateRobotWorldHandEye(
        [a[:3, :3] for a in A], [a[:3, 3:].copy() for a in A], [b[:3, :3] for b in B],
        [b[:3, 3:].copy() for b in B], method=method)
    X, Z = np.eye(4), np.eye(4)
    X[:3, :3], X[:3, 3] = Rx, tx.ravel()
    Z[:3, :3], Z[:3, 3] = Rz, tz.ravel()
    return X, Z


@pytest.mark.parametrize("method_name", ["CALIB_ROBOT_WORLD_HAND_EYE_SHAH", "CALIB_ROBOT_WORLD_HAND_EYE_LI"])
def test_qr24_agrees_with_opencv_on_noise_free_data(method_name):
    cv2 = pytest.importorskip("cv2")
    for seed in (1, 2, 3):
        s = noise_free(20, seed)
        q = cal.qr24(s.A, s.B)
        X, Z = opencv_qr24_equivalent(s.A, s.B, getattr(cv2, method_name))
        assert np.abs(q.X - X).max() < 1e-6
        assert np.abs(q.Z - Z).max() < 1e-6
        # and both are the truth
        assert np.abs(q.X - s.X).max() < 1e-9
        assert np.abs(q.Z - s.Z).max() < 1e-9


def angle_deg(R1, R2):
    return np.degrees(Rotation.from_matrix(R1.T @ R2).magnitude())


def test_qr24_and_opencv_on_noisy_data():
    """The paper's noise (docs/calibration.md reports these numbers). OpenCV's simultaneous Li method
    solves the same linear least-squares problem and orthonormalises the same way: it equals QR24 to
    rounding even on noisy data. The separable Shah method (rotation first) differs within the noise."""
    cv2 = pytest.importorskip("cv2")
    s = cal.simulate(250, seed=2018)
    for n in (10, 250):
        q = cal.qr24(s.A[:n], s.B[:n])
        X, Z = opencv_qr24_equivalent(s.A[:n], s.B[:n], cv2.CALIB_ROBOT_WORLD_HAND_EYE_LI)
        assert np.abs(q.X - X).max() < 1e-8
        assert np.abs(q.Z - Z).max() < 1e-8
    q = cal.qr24(s.A, s.B)
    for name in ("CALIB_ROBOT_WORLD_HAND_EYE_SHAH", "CALIB_ROBOT_WORLD_HAND_EYE_LI"):
        X, Z = opencv_qr24_equivalent(s.A, s.B, getattr(cv2, name))
        dx = np.linalg.norm(q.X[:3, 3] - X[:3, 3])
        dz = np.linalg.norm(q.Z[:3, 3] - Z[:3, 3])
        rx, rz = angle_deg(q.X[:3, :3], X[:3, :3]), angle_deg(q.Z[:3, :3], Z[:3, :3])
        print(f"{name}: |dt_X| {dx:.4f} mm, |dt_Z| {dz:.4f} mm, dR_X {rx:.5f} deg, dR_Z {rz:.5f} deg")
        assert dx < 0.2 and dz < 0.5 and rx < 0.02 and rz < 0.02
        for est, true in ((q.X, s.X), (X, s.X)):
            assert np.linalg.norm(est[:3, 3] - true[:3, 3]) < 0.2


def test_qr36_recovers_noise_free_and_noisy_data():
    s = noise_free(12, 5)
    r = cal.qr36(s.A, s.B, s.C)
    for k in "XYZ":
        assert np.abs(getattr(r, k + "_raw") - getattr(s, k)).max() < 1e-9
    assert r.rank == 36
    s = cal.simulate(250, seed=6)
    r = cal.qr36(s.A, s.B, s.C)
    for k in "XY":
        assert np.linalg.norm(getattr(r, k)[:3, 3] - getattr(s, k)[:3, 3]) < 0.05
        # probe: 25 mm, noisier
        assert angle_deg(getattr(r, k)[:3, :3], getattr(s, k)[:3, :3]) < (0.01 if k == "X" else 0.03)


def test_horn_matches_scipy_align_vectors():
    rng = np.random.default_rng(0)
    for _ in range(20):
        P = rng.uniform(-50, 50, (6, 3))
        R = Rotation.random(random_state=rng).as_matrix()
        t = rng.uniform(-500, 500, 3)
        Q = P @ R.T + t + rng.normal(0, 0.3, P.shape)
        T = cal.horn(P, Q)
        Rs, _ = Rotation.align_vectors(Q - Q.mean(0), P - P.mean(0))
        assert np.abs(T[:3, :3] - Rs.as_matrix()).max() < 1e-9
        assert np.abs(T[:3, 3] - (Q.mean(0) - Rs.as_matrix() @ P.mean(0))).max() < 1e-8


def nearest_rotation(M):
    U, _, Vt = np.linalg.svd(M)
    D = np.diag([1, 1, np.sign(np.linalg.det(U @ Vt))])
    return U @ D @ Vt


def reference_errors(A, B, C, X, Y, Z):
    """Eqs 8-10 written directly in NumPy/SciPy."""
    eM, eP, tM, tP = [], [], [], []
    for a, b, c in zip(A, B, C):
        EM = np.linalg.inv(X) @ np.linalg.inv(a) @ Z @ b
        EP = np.linalg.inv(Y) @ np.linalg.inv(a) @ Z @ c
        eM.append(np.linalg.norm(EM[:3, 3]))
        eP.append(np.linalg.norm(EP[:3, 3]))
        tM.append(np.degrees(Rotation.from_matrix(nearest_rotation(EM[:3, :3])).magnitude()))
        tP.append(np.degrees(Rotation.from_matrix(nearest_rotation(EP[:3, :3])).magnitude()))
    return np.mean(eM), np.mean(eP), np.mean(tM), np.mean(tP)


def test_errors_match_a_numpy_reference():
    s = cal.simulate(60, seed=7)
    train = {k: getattr(s, k)[:30] for k in "ABC"}
    r = cal.qr36(train["A"], train["B"], train["C"])
    e = cal.errors(s.A[30:], s.B[30:], s.C[30:], X=r.X_raw, Y=r.Y_raw, Z=r.Z_raw)
    eM, eP, tM, tP = reference_errors(s.A[30:], s.B[30:], s.C[30:], r.X_raw, r.Y_raw, r.Z_raw)
    assert e.e_M == pytest.approx(eM, abs=1e-10)
    assert e.e_P == pytest.approx(eP, abs=1e-10)
    assert e.theta_M == pytest.approx(tM, abs=1e-9)
    assert e.theta_P == pytest.approx(tP, abs=1e-9)
    assert e.e_t == pytest.approx(eM + eP, abs=1e-10)
    assert e.e_z == 0
    # QR24 on marker and probe separately: Eq. 11 and the rotation between the two Z's.
    m, p = cal.qr24(train["A"], train["B"]), cal.qr24(train["A"], train["C"])
    e2 = cal.errors(s.A[30:], s.B[30:], s.C[30:], X=m.X_raw, Y=p.X_raw, Z=m.Z_raw,
                    Z_probe=p.Z_raw)
    assert e2.e_z == pytest.approx(np.linalg.norm(m.Z_raw[:3, 3] - p.Z_raw[:3, 3]), abs=1e-12)
    assert e2.theta_z == pytest.approx(angle_deg(nearest_rotation(m.Z_raw[:3, :3]),
                                                    nearest_rotation(p.Z_raw[:3, :3])), abs=1e-9)
    assert e2.e_t == pytest.approx(e2.e_M + e2.e_P + e2.e_z, abs=1e-12)


def pose_from(v):
    T = np.eye(4)
    T[:3, :3] = Rotation.from_rotvec(v[:3]).as_matrix()
    T[:3, 3] = v[3:]
    return T


def test_refinement_matches_scipy_least_squares():
    s = cal.simulate(30, seed=8)
    A, B, C = s.A, s.B, s.C
    start = cal.qr36(A, B, C)
    ours = cal.refined(A, B, C)
    assert ours.converged

    def residual(p):
        X, Y, Z = (getattr(start, k) @ pose_from(p[6 * i:6 * i + 6]) for i, k in enumerate("XYZ"))
        return np.concatenate([np.concatenate([(a @ X - Z @ b)[:3].ravel(), (a @ Y - Z @ c)[:3].ravel()])
                               for a, b, c in zip(A, B, C)])

    ref = least_squares(residual, np.zeros(18), method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15)
    assert ours.final_cost == pytest.approx(np.sum(ref.fun ** 2), rel=1e-9)
    for i, k in enumerate("XYZ"):
        assert np.abs(getattr(ours, k) - getattr(start, k) @ pose_from(ref.x[6 * i:6 * i + 6])).max() < 1e-7
    assert ours.final_cost <= ours.initial_cost


def test_robust_flags_gross_outliers():
    s = cal.simulate(40, seed=9)
    B = s.B.copy()
    B[[4, 21], 1, 3] += 20.0
    r = cal.robust(s.A, B, s.C)
    assert r.outliers == [4, 21]
    assert np.linalg.norm(r.solution.Y[:3, 3] - s.Y[:3, 3]) < 0.1


def test_handheld_and_coil_frame():
    s = noise_free(3, 10)
    assert np.abs(cal.handheld(s.X, s.B[0], s.C[0]) - s.Y).max() < 1e-9
    # front point along +x, right-rim point along +y: package frame x = right (+y), y = handle (-x).
    T = cal.coil_frame([1, 2, 3], [11, 2, 3], [5, 7, 3])
    assert np.allclose(T, [[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]], atol=1e-15)


def test_simulate_is_deterministic_and_bad_input_is_a_value_error():
    a, b = cal.simulate(30, seed=11), cal.simulate(30, seed=11)
    for k in ("A", "B", "C", "X", "Y", "Z"):
        assert np.array_equal(getattr(a, k), getattr(b, k))
    assert not np.array_equal(a.Z, cal.simulate(30, seed=12).Z)
    with pytest.raises(ValueError, match="at least 3"):
        cal.qr36(a.A[:2], a.B[:2], a.C[:2])
    with pytest.raises(ValueError, match=r"\(n, 4, 4\)"):
        cal.qr36(a.A[:, :3], a.B, a.C)
    # Pure translation: every robot pose with the same rotation.
    s = noise_free(1, 13)
    A = np.repeat(s.A[:1], 10, axis=0)
    A[:, :3, 3] += np.random.default_rng(1).uniform(-200, 200, (10, 3))
    Zi = np.linalg.inv(s.Z)
    B, C = Zi @ A @ s.X, Zi @ A @ s.Y
    with pytest.raises(ValueError, match="rank"):
        cal.qr36(A, B, C)
    warnings = cal.rigidity_warnings(a.A, a.B * np.array([1.01, 1, 1, 1])[None, :, None], a.C)
    assert len(warnings) == 1 and "B (marker)" in warnings[0]


# ---- CLI ------------------------------------------------------------------------------------------
def cli_path():
    return corticomap_cli("calibrate")


def run(*args):
    return subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)


def test_cli_simulate_calibrate_round_trip(tmp_path):
    data, truth, out = tmp_path / "cal.csv", tmp_path / "truth.json", tmp_path / "calib.json"
    r = run("simulate", "calibration", "--n", 60, "--seed", 5, "--out", data, "--truth", truth)
    assert r.returncode == 0, r.stderr
    again = tmp_path / "again.csv"
    assert run("simulate", "calibration", "--n", 60, "--seed", 5, "--out", again).returncode == 0
    assert data.read_bytes() == again.read_bytes()
    t = json.loads(truth.read_text())
    for method in ("qr36", "qr24", "refined", "robust"):
        r = run("calibrate", "--method", method, "--data", data, "--train", "1:30", "--test", "31:60", "--out", out)
        assert r.returncode == 0, r.stderr
        j = json.loads(out.read_text())
        for k in ("X", "Y", "Z", "X_raw", "Y_raw", "Z_raw", "e_M", "e_P", "e_z", "e_t", "theta_M", "theta_P",
                  "theta_z", "theta_t"):
            assert k in j, (method, k)
        assert ("Z_probe" in j) == (method == "qr24")
        assert np.linalg.norm(np.array(j["X"])[:3, 3] - np.array(t["X"])[:3, 3]) < 0.2
        assert j["e_t"] < 0.4
    # the Python API and the CLI agree
    arrays = cal.read_csv(str(data))
    py = cal.qr36(arrays.A[:30], arrays.B[:30], arrays.C[:30])
    run("calibrate", "--method", "qr36", "--data", data, "--train", "1:30", "--out", out)
    assert np.abs(np.array(json.loads(out.read_text())["Z_raw"]) - py.Z_raw).max() < 1e-9


def test_cli_bad_input_exits_2_with_reasons(tmp_path):
    s = noise_free(1, 14)
    A = np.repeat(s.A[:1], 8, axis=0)
    A[:, :3, 3] += np.random.default_rng(2).uniform(-200, 200, (8, 3))
    Zi = np.linalg.inv(s.Z)
    path = tmp_path / "translation.csv"
    cal.write_csv(str(path), A, Zi @ A @ s.X, Zi @ A @ s.Y)
    r = run("calibrate", "--data", path, "--out", tmp_path / "x.json")
    assert r.returncode == 2 and "rank" in r.stderr and "pure translation" in r.stderr, r.stderr
    assert not (tmp_path / "x.json").exists()
    r = run("calibrate", "--data", path, "--train", "1:2", "--out", tmp_path / "x.json")
    assert r.returncode == 2 and "at least 3" in r.stderr, r.stderr
    # rotations spanning ~0.05 degree: solvable, but a conditioning warning
    from scipy.spatial.transform import Rotation as R
    rng = np.random.default_rng(3)
    A2 = A.copy()
    for i in range(len(A2)):
        A2[i, :3, :3] = A2[i, :3, :3] @ R.from_rotvec(rng.normal(size=3) * np.radians(0.05)).as_matrix()
    path = tmp_path / "narrow.csv"
    cal.write_csv(str(path), A2, Zi @ A2 @ s.X, Zi @ A2 @ s.Y)
    r = run("calibrate", "--data", path, "--out", tmp_path / "z.json")
    assert r.returncode == 0 and "poorly conditioned" in r.stderr, r.stderr
    assert json.loads((tmp_path / "z.json").read_text())["condition"] > 1e3
    # non-rigid rows: a warning naming them, the calibration still runs
    g = cal.simulate(12, seed=15)
    B = g.B.copy()
    B[6, :3, 0] *= 1.01
    path = tmp_path / "nonrigid.csv"
    cal.write_csv(str(path), g.A, B, g.C)
    r = run("calibrate", "--data", path, "--out", tmp_path / "y.json")
    assert r.returncode == 0, r.stderr
    assert "warning" in r.stderr and "row 7 (line 8)" in r.stderr, r.stderr


def test_cli_convergence_small(tmp_path):
    r = run("calibrate", "--convergence", "--seed", 1, "--n-max", 20, "--out", tmp_path / "conv.json")
    assert r.returncode == 0, r.stderr
    assert "Table 3" in r.stdout and "qr24" in r.stdout
    j = json.loads((tmp_path / "conv.json").read_text())
    assert len(j["methods"]["qr36"]["per_n"]) == 16
