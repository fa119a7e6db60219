"""corticomap.planning: min-max path solvers vs brute force, the thesis-like example, orientation change
vs a sampled reference, rotation average vs SciPy's Rotation.mean (Markley), Eq. (3.29), stop distances."""
import itertools

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import corticomap.planning as planning
from corticomap import bench_plan
from corticomap.robot import Robot


def brute_force(weights):
    sizes = [w.shape[1] for w in weights]
    best = np.inf
    for choice in itertools.product(*[range(s) for s in sizes]):
        path = (0,) + choice
        best = min(best, max(weights[i][path[i], path[i + 1]] for i in range(len(weights))))
    return best


def test_solvers_agree_with_brute_force():
    rng = np.random.default_rng(4)
    for trial in range(100):
        sizes = [1] + list(rng.integers(1, 5, size=rng.integers(1, 6)))
        weights = [rng.integers(0, 6, size=(sizes[i], sizes[i + 1])).astype(float) if trial % 2 else
                   rng.uniform(0, 10, size=(sizes[i], sizes[i + 1])) for i in range(len(sizes) - 1)]
        truth = brute_force(weights)
        for solver in ("graph", "dp", "optimal"):
            value, vertices = planning.layered_minmax_path(weights, solver)
            assert value == truth
            assert max(weights[i][vertices[i], vertices[i + 1]] for i in range(len(weights))) == value
        assert planning.layered_minmax_path(weights, "greedy")[0] >= truth


def test_thesis_like_example_greedy_flips_optimal_does_not():
    viper = Robot.load("adept-viper-s850")
    ex = planning.thesis_like_example(viper)
    greedy = planning.greedy_path(viper, objective="rjm", **ex)
    optimal = planning.optimal_path(viper, objective="coc", **ex)
    assert greedy.path.coc_deg > 80 and optimal.path.coc_deg < 35
    assert optimal.path.coc_deg <= greedy.path.coc_deg
    for solver in ("dp", "graph"):
        assert planning.optimal_path(viper, objective="coc", solver=solver, **ex).path.value == optimal.path.value
    relaxed = planning.optimal_path(viper, objective="coc", relax=True, **ex)
    assert relaxed.path.value <= optimal.path.value and relaxed.path.pitch_deg[-1] == 0
    ex2 = dict(ex)
    ex2["coil_poses"] = ex["coil_poses"].copy()
    ex2["coil_poses"][4, 0, 3] += 3000
    with pytest.raises(ValueError, match="pose 5 of 10.*workspace"):
        planning.optimal_path(viper, **ex2)


def test_nearest_solution_is_the_k360_choice():
    # Sec. 3.2.3: joint 4 at 175 deg must reach 185 deg; the Viper's J4 (+-190) offers 185 itself.
    viper = Robot.load("adept-viper-s850")
    start = np.array([0, -60, 200, 175, 40, 0.0])
    target = start.copy()
    target[3] = 185
    sols = viper.inverse(viper.forward(target))
    k = planning.nearest_solution(start, sols)
    np.testing.assert_allclose(sols[k], target, atol=1e-6)
    assert planning.joint_distance(start, sols[k]) == pytest.approx(10)
    brute = min(range(len(sols)), key=lambda i: np.abs(sols[i] - start).max())
    assert brute == k


def test_orientation_change_vs_sampled_reference():
    r = Robot.load("kuka-kr6-r700")
    rng = np.random.default_rng(5)
    for _ in range(5):
        a = rng.uniform(-90, 90, 6)
        b = a + rng.uniform(-20, 20, 6)
        t = np.linspace(0, 1, 5001)
        M = np.array([r.forward(a + (b - a) * s)[:3, :3] for s in t])
        lengths = np.linalg.norm(np.diff(M, axis=0), axis=1).sum(axis=0)  # per coil axis (columns)
        ref = np.degrees(np.sqrt((lengths ** 2).sum() / 2))
        assert planning.orientation_change(r, a, b, intervals=64) == pytest.approx(ref, rel=1e-5)


def test_rotation_average_matches_scipy_markley_mean():
    rng = np.random.default_rng(6)
    base = Rotation.from_rotvec([0.4, -0.8, 0.2])
    rots = base * Rotation.from_rotvec(0.2 * rng.standard_normal((9, 3)))
    ours = planning.average_rotation(rots.as_matrix())
    ref = rots.mean().as_matrix()
    np.testing.assert_allclose(ours, ref, atol=1e-12)
    poses = np.tile(np.eye(4), (9, 1, 1))
    poses[:, :3, :3] = rots.as_matrix()
    poses[:, :3, 3] = rng.standard_normal((9, 3))
    avg = planning.average_pose(poses)
    np.testing.assert_allclose(avg[:3, 3], poses[:, :3, 3].mean(axis=0), atol=1e-12)


def test_compensation_equation_and_step():
    rng = np.random.default_rng(7)
    Ts = []
    for _ in range(4):
        T = np.eye(4)
        T[:3, :3] = Rotation.from_rotvec(rng.standard_normal(3)).as_matrix()
        T[:3, 3] = rng.standard_normal(3) * 100
        Ts.append(T)
    RT, TH, HC, CE = Ts
    np.testing.assert_allclose(planning.compensation_flange_pose(RT, TH, HC, CE), RT @ TH @ HC @ CE, atol=1e-9)
    A = planning.adjust_coil_target(HC, dz_mm=5, rotate_z_deg=0)
    np.testing.assert_allclose(A[:3, 3], HC[:3, 3] + 5 * HC[:3, 2], atol=1e-12)
    viper = Robot.load("adept-viper-s850")
    q = np.array([0, -60, 200, 185, 40, 0.0])
    target = q.copy()
    target[3] = 195  # beyond the +-190 limit: only a hand flip is near
    step = planning.compensation_step(viper, q, viper.forward(target), np.full(6, 200.0))
    assert not step.moved and "configuration flip" in step.refusal


def test_simulated_head_motion_is_compensated():
    viper = Robot.load("adept-viper-s850")
    exact = planning.simulate_compensation(viper, jitter_mm=0, jitter_deg=0)
    assert exact.head_shift_mm == pytest.approx(10)
    assert exact.final_error_mm < 1e-6 and exact.final_error_deg < 1e-6
    assert not exact.configuration_changed and exact.refused == 0
    for seed in range(1, 6):  # 0.1 mm / 0.1 deg jitter, 130 mm lever, 5 readings averaged
        noisy = planning.simulate_compensation(viper, jitter_mm=0.1, jitter_deg=0.1, window=5, seed=seed)
        assert noisy.final_error_mm < 0.5 and noisy.final_error_deg < 0.2
        assert not noisy.configuration_changed
    # a per-update limit far below the needed motion: every update is refused, nothing flips
    stuck = planning.simulate_compensation(viper, jitter_mm=0, jitter_deg=0, max_step_deg=1e-3)
    assert stuck.moved < stuck.updates and stuck.final_error_deg > 4.9


def test_stop_distances_thesis_examples():
    assert planning.required_accuracy(20, 400, 8000) == pytest.approx(0.1)
    assert planning.required_frequency(20, 8000) == pytest.approx(400)
    assert planning.moving_average_length(4000, 0.1, 400) == 43
    assert planning.moving_average_stop_distance(43, 4000, 400, 8000) < 9


def test_bench_plan_reports_its_keys():
    b = bench_plan.measure(repeats=1, include_eager=False)
    for key in bench_plan.KEYS:
        assert key in b and b[key] > 0
    assert b["n"] == 25 and b["A"] == 10 and b["M"] == 8
