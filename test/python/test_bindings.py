"""The binding layer's generic parts (bindings/convert.h): options as keyword arguments set on the C++
option structs (nested structs included, Options::nest), their defaults in the docstrings taken from the
structs, unknown keywords refused as for any Python function, read-only array attributes."""
import re

import numpy as np
import pytest

import corticomap
from corticomap import planning
from corticomap.headsurface import HeadSurface
from corticomap.robot import Robot
from test_planning_head import icosphere


def documented_defaults(function):
    """{option: default text} from the 'Options (keyword = default):' line of a docstring."""
    line = function.__doc__.split("Options (keyword = default):")[1].strip().splitlines()[0]
    return dict(re.findall(r"(\w+)=(.+?)(?:,(?= \w+=)|\.$)", line))


def test_unknown_keywords_are_type_errors_naming_them():
    with pytest.raises(TypeError, match="unexpected keyword argument 'no_such_option'"):
        planning.simulate_contact(no_such_option=1)
    with pytest.raises(TypeError, match="'pitch_minimum'"):
        planning.optimal_path(Robot.load("kuka-kr6-r700"), np.zeros(6), np.eye(4)[None], pitch_minimum=-10)


def test_docstrings_list_every_option_with_the_struct_default():
    doc = documented_defaults(planning.optimal_path)
    request, relaxation = planning.PathRequest(), planning.PitchRelaxation()
    assert doc["intervals"] == repr(request.intervals) and doc["objective"] == repr(request.objective)
    assert doc["pitch_min"] == repr(relaxation.pitch_min)  # nested: PathRequest.relaxation
    loop = documented_defaults(planning.simulate_compensation_loop)
    assert loop["v_crit"] == repr(planning.SafetyLimits().v_crit)  # nested: LoopSettings.safety
    assert loop["predictor_acceleration"] == repr(planning.PredictorSettings().predictor_acceleration)
    plan = documented_defaults(planning.plan_trajectory)
    for name in ("two_step", "lift", "max_step", "casing", "contact_tolerance"):  # 4 structs
        assert name in plan


def test_nested_options_reach_the_computation():
    V, F = icosphere(3, 90.0)
    head = HeadSurface(V, F)
    target = planning.target(head, [0, 0, 120], distance=5).pose
    start = planning.target(head, [60, 0, 80], distance=5).pose
    plain = planning.plan_trajectory(head, target, start=start)
    lifted = planning.plan_trajectory(head, target, start=start, lift=(30.0, 0.0, 30.0))  # TrajectoryHeuristic
    assert lifted.trajectory.lift_mm == pytest.approx(30.0) and plain.trajectory.lift_mm != pytest.approx(30.0)
    with pytest.raises(ValueError, match="collid|casing|pose"):  # CoilCasing, two levels down
        planning.plan_trajectory(head, target, start=start, casing=(-20, 20, -20, 20, 0, 150))  # into the head


def test_array_attributes_are_read_only_copies():
    V, F = icosphere(3, 90.0)
    grid = planning.grid(HeadSurface(V, F), [0, 0, 120], spacing=(10.0, 10.0), extent=(1, 1, 1, 1))
    for a in (grid.poses, grid.normals, grid.targets[0].target.pose):
        assert isinstance(a, np.ndarray) and not a.flags.writeable
    assert corticomap.Coil.from_elements(rings=np.array([[0, 0, -5, 0, 0, 1, 20.0, 1.0]])).rings.shape == (1, 8)
