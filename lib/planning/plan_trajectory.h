#pragma once
// The `plan trajectory` workflow ([Matthaeus2008] Sec. 3.4.2 + 3.4.3, issue 12): the lift-arc-lower heuristic
// from the start to the target coil pose (image coordinates, the head mesh's frame), collision checks,
// and with a robot the optimal joint path among collision-free paths.
//  - without a robot: every pose after the start is checked with the casing and handle
//    (coil_collision.h); a colliding pose is an InputError naming the pose, segment and part;
//  - with a robot (^R T_I = image_to_robot, ^E T_C = tool, start joints; the start pose follows by FK):
//    the poses are mapped to the robot (Eq. 3.8) and path_planning.h's plan_path (or the two-step
//    strategy) runs with a CollisionChecker: every candidate (relaxed pitches included) and the
//    joint-interpolated move between consecutive chosen poses is checked for the casing, the handle
//    and the robot links (capsules), sampled <= 1 mm / 1 deg apart. The start is where the coil is:
//    only the moves away from it must stay clear.
// Throws InputError for bad input (non-finite poses, limits <= 0, a start pose with a robot or start
// joints without one, or neither), an unreachable pose (naming it and
// why) and when no collision-free path exists (naming the pose and the part). Units mm, degrees.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/option_table.h"
#include "core/rigid_transform.h"
#include "headsurface/head_surface.h"
#include "planning/collision_check.h"
#include "planning/path_planning.h"
#include "planning/trajectory_heuristic.h"
#include "robot/robot_model.h"

namespace cm::planning {

struct RobotPlacement {
  robot::Robot robot;
  Pose image_to_robot = Pose::Identity();  // ^R T_I
  Pose tool = Pose::Identity();            // ^E T_C
};

struct TrajectoryRequest {
  std::optional<Pose> start;                  // ^I T_C^s, without a robot
  std::optional<robot::Joints> start_joints;  // with a robot (the start pose follows by FK)
  Pose target = Pose::Identity();             // ^I T_C^e
  std::optional<Eigen::Vector3d> centre;      // head centre m; default: the surface's area centroid
  TrajectoryHeuristic heuristic;
  bool check_collisions = true;
  CollisionModel collision;
  // with a robot
  PathObjective objective = PathObjective::coc;
  PathSolver solver = PathSolver::optimal;
  bool relax = false;                  // pitch relaxation (Eq. 3.26) in one step
  std::optional<double> two_step_deg;  // two-step strategy threshold (Sec. 3.4.3.6)
  PitchRelaxation relaxation;
  unsigned configuration_mask = 0xFF;
  robot::Joints alpha = robot::Joints::Ones();
};
// plan_trajectory's options (the start, the target and the robot's are arguments).
inline auto options(const TrajectoryRequest*) {
  using R = TrajectoryRequest;
  return option_table<R>(
      "TrajectoryRequest",
      option("centre", &R::centre, "head centre m (image, mm; default the surface's area centroid)"),
      nest(&R::heuristic), nest(&R::collision),
      option("check_collisions", &R::check_collisions, "check for collisions (casing, handle, links, moves)")
          .cli("no-collision-check"),
      choice("objective", &R::objective, parse_objective, objective_name, "with a robot: coc or rjm"),
      choice("solver", &R::solver, parse_solver, solver_name, "with a robot: optimal, dp, graph or greedy"),
      option("relax", &R::relax,
             "with a robot: relax by pitch (Eq. 3.26, about the axis across the handle) in one step"),
      option("two_step", &R::two_step_deg, "with a robot: relax by pitch only if infeasible or value > this (deg)"));
}

struct TrajectoryPose {
  int index = 0;
  TrajectorySegment segment = TrajectorySegment::start;
  Pose pose = Pose::Identity();  // image coordinates (tangential, before relaxation)
  double head_distance_mm = 0;   // signed distance of the coil centre
  double arc_t = -1, yaw_deg = 0;
  std::optional<double> casing_clearance_mm;  // casing + handle, smallest sample signed distance
  std::string clearance_part;
  // with a robot (poses 1..n; pose 0 has the start joints)
  std::optional<robot::Joints> joints_deg;
  int configuration = -1;
  double pitch_deg = 0;
  std::optional<Pose> robot_coil_pose;  // FK of the joints times the tool (relaxed pose, robot frame)
};

struct TrajectoryPlan {
  HeuristicTrajectory heuristic;
  std::vector<TrajectoryPose> poses;
  std::optional<PlannedPath> path;
  std::string robot_name, objective;
};
CM_DESCRIBE(TrajectoryPlan,
            "CLI `plan trajectory`: a trajectory in image coordinates and, with a robot, its joint path",
            (trajectory, &TrajectoryPlan::heuristic, "the HeuristicTrajectory"),
            (poses, column(&TrajectoryPlan::poses, &TrajectoryPose::pose), "(n+1, 4, 4) image coordinates"),
            (head_distance_mm, column(&TrajectoryPlan::poses, &TrajectoryPose::head_distance_mm),
             "per pose, signed, of the coil centre"),
            (casing_clearance_mm,
             column(&TrajectoryPlan::poses,
                    [](const TrajectoryPose& p) { return p.casing_clearance_mm.value_or(std::nan("")); }),
             "per pose, casing + handle; NaN for the start and unchecked poses"),
            (robot, &TrajectoryPlan::robot_name, "the robot's name ('' without one)"), (objective),
            (path, "the PlannedPath (one pose per move) with a robot, else None"),
            (
                joints_deg,
                [](const TrajectoryPlan& p) {
                  return p.path
                             ? column(&TrajectoryPlan::poses, [](const TrajectoryPose& q) { return *q.joints_deg; })(p)
                             : std::vector<robot::Joints>{};
                },
                "(n+1, 6), the start first; empty without a robot"),
            (
                robot_coil_poses,
                [](const TrajectoryPlan& p) {
                  std::vector<Pose> out;
                  for (size_t i = 1; p.path && i < p.poses.size(); ++i) out.push_back(*p.poses[i].robot_coil_pose);
                  return out;
                },
                "(n, 4, 4) ^R T_C by FK; empty without a robot"),
            (
                value_deg, [](const TrajectoryPlan& p) { return p.path ? p.path->value : std::nan(""); },
                "objective value of the joint path (NaN without a robot)"))

TrajectoryPlan plan_trajectory(const headsurface::HeadSurface& head, const TrajectoryRequest& request,
                               const std::optional<RobotPlacement>& robot = std::nullopt);

// The JSON of `corticomap plan trajectory` (and Python's to_dict).
nlohmann::json to_json(const TrajectoryPlan& plan);

}  // namespace cm::planning
