"""Issue 10, class 9 (and the Python sides of classes 4-7): the Python API rejects what the CLI
rejects, through the same validators in lib (core/validate.h, coil::validate_coil, io's face
checks), with ValueError naming the argument. One test per check."""
import numpy as np
import pytest

import corticomap
from corticomap import calibration, headmodel, planning, registration
from corticomap.headsurface import HeadSurface
from corticomap.robot import Robot

NAN = float("nan")


def ring_coil():
    return corticomap.Coil.from_elements(rings=np.array([[0, 0, -5, 0, 0, 1, 20.0, 1.0]]))


def octahedron():
    v = np.array([[50, 0, 0], [-50, 0, 0], [0, 50, 0], [0, -50, 0], [0, 0, 50], [0, 0, -50]], float)
    f = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    return v, f


def pose(x=0.0, y=0.0, z=80.0):
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])  # coil +z pointing down the -z axis, into the "head"
    T[:3, 3] = [x, y, z]
    return T


def tiny_session(n=6):
    poses = np.stack([pose(5.0 * i, -3.0 * i) for i in range(n)])
    responses = np.linspace(0.1, 1.0, n)[:, None]
    return poses, responses


# --- class 4: non-finite points, poses, coils -------------------------------------------------

def test_efield_rejects_nan_points_naming_the_row():
    with pytest.raises(ValueError, match=r"points row 1, column 2 is nan"):
        corticomap.efield(ring_coil(), np.array([[0, 0, 10.0], [0, 0, NAN]]))


def test_efield_rejects_non_finite_didt():
    for didt in (NAN, float("inf")):
        with pytest.raises(ValueError, match="didt"):
            corticomap.efield(ring_coil(), np.array([[0, 0, 10.0]]), didt=didt)


def test_efield_rejects_nan_pose():
    T = pose()
    T[0, 3] = NAN
    with pytest.raises(ValueError, match="pose"):
        corticomap.efield(ring_coil(), np.array([[0, 0, 10.0]]), pose=T)


def test_coil_from_elements_rejects_overflowing_and_zero_weights():
    with pytest.raises(ValueError, match="weight"):
        corticomap.Coil.from_elements(rings=np.array([[0, 0, -5, 0, 0, 1, 20.0, 1e308]]))
    with pytest.raises(ValueError, match="no current"):
        corticomap.Coil.from_elements(rings=np.array([[0, 0, -5, 0, 0, 1, 20.0, 0.0]]))
    with pytest.raises(ValueError, match="no elements"):
        corticomap.Coil.from_elements()


def test_field_benchmark_checks_its_options_as_the_cli():
    with pytest.raises(ValueError, match=r"points \(--points\) must be positive, got 0"):
        corticomap.field.benchmark(points=0)
    with pytest.raises(ValueError, match=r"seconds \(--seconds\) must be a positive time"):
        corticomap.field.benchmark(seconds=float("nan"))


def test_efield_rejects_an_empty_coil():
    with pytest.raises(ValueError, match="no elements"):
        corticomap.efield(corticomap.Coil(), np.array([[0, 0, 10.0]]))


def test_registration_rejects_non_finite_points():
    P = np.random.default_rng(0).normal(size=(5, 3)) * 50
    Q = P.copy()
    Q[3, 0] = np.inf
    with pytest.raises(ValueError, match=r"Q row 3, column 0 is inf"):
        registration.horn(P, Q)
    v, f = octahedron()
    with pytest.raises(ValueError, match="queries row 1, column 0 is nan"):
        registration.closest_points(v, f, np.array([[0, 0, 0], [NAN, 0, 0]]))
    pts = v * 1.01
    pts[2, 1] = NAN
    with pytest.raises(ValueError, match=r"points row 2"):
        registration.icp(v, f, pts, np.eye(4))
    start = np.eye(4)
    start[1, 3] = NAN
    with pytest.raises(ValueError, match="start"):
        registration.icp(v, f, v * 1.01, start)


def test_calibration_orthonormalise_and_horn_reject_nan():
    T = np.eye(4)
    T[1, 1] = NAN
    with pytest.raises(ValueError, match="T"):
        calibration.orthonormalise(T)
    P = np.random.default_rng(1).normal(size=(4, 3))
    Q = P.copy()
    Q[0, 0] = NAN
    with pytest.raises(ValueError, match="target"):
        calibration.horn(P, Q)


# --- class 9: the checks the CLI makes, from Python -------------------------------------------

def test_efield_rejects_a_non_rigid_pose():
    T = pose()
    T[:3, :3] *= 1.1
    with pytest.raises(ValueError, match="pose: the rotation part is not a rotation"):
        corticomap.efield(ring_coil(), np.array([[0, 0, 10.0]]), pose=T)
    T = pose()
    T[3] = [0, 0, 1, 1]
    with pytest.raises(ValueError, match="last row"):
        corticomap.efield(ring_coil(), np.array([[0, 0, 10.0]]), pose=T)


def test_robot_inverse_rejects_a_non_rigid_pose():
    r = Robot.load("kuka-kr6-r700")
    T = np.eye(4)
    T[:3, 3] = [400, 0, 400]
    r.inverse(T)  # a rigid pose is accepted (reachable or not)
    T[:3, :3] = np.diag([1, 1, -1])  # a mirror: orthonormal, det -1
    with pytest.raises(ValueError, match="rotation"):
        r.inverse(T)
    T[:3, :3] = 2 * np.eye(3)
    with pytest.raises(ValueError, match="T"):
        r.inverse(T)


def test_map_rejects_face_indices_that_would_wrap_in_int32():
    v, f = octahedron()
    poses, responses = tiny_session()
    bad = f.astype(np.int64)
    bad[0, 0] = 2**32 + 1  # np.asarray(..., int32) would make this 1
    with pytest.raises(ValueError, match=r"face 0 refers to vertex 4294967297"):
        corticomap.map(v, bad, poses, responses, ring_coil(), stat="pearson", field="exact")


def test_map_rejects_non_integer_faces():
    v, f = octahedron()
    poses, responses = tiny_session()
    with pytest.raises(ValueError, match="non-integer index"):
        corticomap.map(v, f + 0.5, poses, responses, ring_coil(), stat="pearson", field="exact")
    with pytest.raises(ValueError, match="integer vertex indices"):
        corticomap.map(v, f.astype(str), poses, responses, ring_coil(), stat="pearson", field="exact")


def test_map_accepts_whole_number_float_and_int64_faces():
    v, f = octahedron()
    poses, responses = tiny_session()
    a = corticomap.map(v, f.astype(np.int64), poses, responses, ring_coil(), stat="pearson", field="exact")
    b = corticomap.map(v, f.astype(float), poses, responses, ring_coil(), stat="pearson", field="exact")
    assert a is not None and b is not None


@pytest.mark.parametrize("bins", [0, 1, -1])
def test_otsu_threshold_rejects_bad_bin_counts(bins):
    values = np.arange(100.0)
    with pytest.raises(ValueError, match="bins"):
        headmodel.otsu_threshold(values, bins=bins)


def test_average_pose_rejects_empty_and_non_rigid_input():
    with pytest.raises(ValueError, match="no poses"):
        planning.average_pose(np.zeros((0, 4, 4)))
    T = np.eye(4)[None].repeat(2, axis=0)
    T[1, :3, :3] *= 3
    with pytest.raises(ValueError, match=r"poses\[1\]"):
        planning.average_pose(T)
    np.testing.assert_allclose(planning.average_pose(np.eye(4)[None]), np.eye(4))


def test_layered_minmax_path_rejects_nan_weights():
    w = [np.array([[1.0, 2.0]]), np.array([[1.0], [NAN]])]
    with pytest.raises(ValueError, match=r"weights\[1\] row 1 is nan"):
        planning.layered_minmax_path(w)
    value, vertex = planning.layered_minmax_path([np.array([[1.0, 2.0]]), np.array([[3.0], [1.0]])])
    assert value == 2.0 and list(vertex) == [0, 1, 0]


def test_plan_trajectory_names_the_start_it_needs():
    head = HeadSurface(*octahedron())
    with pytest.raises(ValueError, match=r"give the start coil pose \(start, --start-pose\)"):
        planning.plan_trajectory(head, pose())
    with pytest.raises(ValueError, match="give the start coil pose"):  # start joints without a robot
        planning.plan_trajectory(head, pose(), start=pose(), start_joints=np.zeros(6))
    with pytest.raises(ValueError, match="with a robot give the start joints"):
        planning.plan_trajectory(head, pose(), start=pose(), robot="kuka-kr6-r700", start_joints=np.zeros(6))


def test_registration_checks_landmark_names_target_transform_and_icp_options():
    P = np.random.default_rng(2).normal(size=(5, 3)) * 50
    with pytest.raises(ValueError, match="2 names for 5 landmarks"):
        registration.landmark_transform(P, P, names=["a", "b"])
    assert registration.landmark_transform(P, P, names=list("abcde")).names == list("abcde")
    T = np.eye(4)
    T[:3, :3] *= 2
    with pytest.raises(ValueError, match="target errors: T"):
        registration.target_errors(T, P, P)
    v, f = octahedron()
    for bad in ({"tolerance": 0.0}, {"outlier_factor": -1.0}, {"max_iterations": 0}, {"max_rounds": 0}):
        with pytest.raises(ValueError, match="icp: outlier_factor"):
            registration.icp(v, f, v * 1.01, np.eye(4), **bad)


def test_target_refuses_a_zero_anterior_or_superior_direction():
    head = HeadSurface(*octahedron())
    for frame in ({"anterior": (0.0, 0.0, 0.0)}, {"superior": (0.0, 0.0, 0.0)}, {"anterior": (NAN, 1.0, 0.0)}):
        with pytest.raises(ValueError, match="anterior and superior directions"):
            planning.target(head, [0, 0, 60], **frame)


def test_refined_calibration_takes_all_of_its_start_or_none():
    s = calibration.simulate(12, seed=3)
    with pytest.raises(ValueError, match="give all of X0, Y0 and Z0, or none"):
        calibration.refined(s.A, s.B, s.C, X0=np.eye(4))
    assert calibration.refined(s.A, s.B, s.C).converged
