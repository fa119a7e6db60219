"""corticomap.robot: forward kinematics against an independent numpy/SciPy chain of elementary
motions, inverse-kinematics round trips, and the Jacobian against finite differences."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from corticomap.robot import Robot, shipped_robots

ROBOTS = ["kuka-kr6-r700", "abb-irb2400", "adept-viper-s850"]


def chain_fk(robot, q):
    """Brandstoetter et al. 2014: Rz(t1) T(a1,b,c1) Ry(t2) T(0,0,c2) Ry(t3) T(a2,0,c3) Rz Ry Rz T(0,0,c4)."""
    p = robot.opw
    t = np.radians(np.asarray(q) * np.array(p.signs) - np.array(p.offsets_deg))

    def rot(axis, a):
        T = np.eye(4)
        T[:3, :3] = Rotation.from_rotvec(a * np.eye(3)[axis]).as_matrix()
        return T

    def tr(x, y, z):
        T = np.eye(4)
        T[:3, 3] = (x, y, z)
        return T

    chain = [rot(2, t[0]), tr(p.a1, p.b, p.c1), rot(1, t[1]), tr(0, 0, p.c2), rot(1, t[2]),
             tr(p.a2, 0, p.c3), rot(2, t[3]), rot(1, t[4]), rot(2, t[5]), tr(0, 0, p.c4)]
    T = np.eye(4)
    for M in chain:
        T = T @ M
    return T


def random_joints(robot, rng, n):
    return rng.uniform(robot.lower_deg, robot.upper_deg, size=(n, 6))


def test_shipped_robots_and_kuka_parameters():
    assert set(ROBOTS) <= set(shipped_robots())
    k = Robot.load("kuka-kr6-r700")
    assert (k.opw.a1, k.opw.a2, k.opw.b, k.opw.c1, k.opw.c2, k.opw.c3, k.opw.c4) == (
        25, -35, 0, 400, 315, 365, 80)
    assert k.opw.offsets_deg[1] == -90 and k.opw.signs == [-1, 1, 1, -1, 1, -1]
    assert "opw_kinematics" in k.source
    with pytest.raises(ValueError, match="unknown robot"):
        Robot.load("no-such-robot")


@pytest.mark.parametrize("name", ROBOTS)
def test_forward_matches_chain(name):
    r = Robot.load(name)
    rng = np.random.default_rng(1)
    for q in random_joints(r, rng, 200):
        np.testing.assert_allclose(r.forward(q), chain_fk(r, q), atol=1e-9)


@pytest.mark.parametrize("name", ROBOTS)
def test_inverse_round_trip(name):
    r = Robot.load(name)
    rng = np.random.default_rng(2)
    for q in random_joints(r, rng, 500):
        T = r.forward(q)
        sols = r.inverse(T)
        assert sols.ndim == 2 and sols.shape[1] == 6
        assert np.abs(sols - q).max(axis=1).min() <= 1e-6  # the original joints are among them (deg)
        for s in sols:
            assert r.within_limits(s)
            F = r.forward(s)
            assert np.linalg.norm(F[:3, 3] - T[:3, 3]) <= 1e-6  # mm
            assert np.abs(F[:3, :3] - T[:3, :3]).max() <= 1e-9


def test_unreachable_pose_says_why():
    r = Robot.load("kuka-kr6-r700")
    T = np.eye(4)
    T[0, 3] = 2000
    assert r.inverse(T).shape == (0, 6)
    assert r.unreachable_reason(T).startswith("workspace")
    with pytest.raises(ValueError):
        r.forward([1, 2, 3])


@pytest.mark.parametrize("name", ROBOTS)
def test_jacobian_vs_finite_differences(name):
    r = Robot.load(name)
    rng = np.random.default_rng(3)
    h = 1e-4  # deg
    for q in random_joints(r, rng, 30):
        J = r.jacobian(q)
        R0 = r.forward(q)[:3, :3]
        for i in range(6):
            dq = np.zeros(6)
            dq[i] = h
            Tp, Tm = r.forward(q + dq), r.forward(q - dq)
            step = np.radians(2 * h)
            v = (Tp[:3, 3] - Tm[:3, 3]) / step
            W = (Tp[:3, :3] - Tm[:3, :3]) / step @ R0.T
            w = np.array([W[2, 1], W[0, 2], W[1, 0]])
            np.testing.assert_allclose(J[:3, i], v, atol=1e-5 * (1 + np.linalg.norm(v)))
            np.testing.assert_allclose(J[3:, i], w, atol=1e-7)
