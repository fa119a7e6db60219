#include "planning/plan_trajectory.h"

#include <cmath>
#include <sstream>

#include "core/input_error.h"
#include "core/json_eigen.h"
#include "planning/planning_json.h"
#include "robot/forward_kinematics.h"

namespace cm::planning {

namespace {
void check_finite(const Pose& T, const char* what) {
  if (!T.allFinite()) throw InputError(std::string("plan trajectory: the ") + what + " pose is not finite");
}
}  // namespace

TrajectoryPlan plan_trajectory(const headsurface::HeadSurface& head, const TrajectoryRequest& req,
                               const std::optional<RobotPlacement>& robot) {
  check_finite(req.target, "target");
  if (robot ? req.start || !req.start_joints : !req.start || req.start_joints)
    throw InputError(robot ? "plan trajectory: with a robot give the start joints (start_joints, --start-joints; the "
                             "start pose follows by forward kinematics), not a start pose"
                           : "plan trajectory: give the start coil pose (start, --start-pose), or a robot and its "
                             "start joints (start_joints, --start-joints)");
  Pose start = req.start.value_or(Pose::Identity());
  if (robot) {
    check_finite(robot->image_to_robot, "image-to-robot");
    check_finite(robot->tool, "tool");
    if (!req.start_joints->allFinite()) throw InputError("plan trajectory: the start joints are not finite");
    start =
        rigid_inverse(robot->image_to_robot) * robot::forward_kinematics(robot->robot, *req.start_joints) * robot->tool;
  }
  check_finite(start, "start");
  const TrajectoryHeuristic& P = req.heuristic;
  if (!(P.lift_min_mm >= 0) || !(P.lift_per_deg >= 0) || !(P.lift_max_mm >= 0) || !(P.arc_deg_per_pose > 0) ||
      P.arc_poses_max < 1 || !(P.lower_deg_per_pose > 0) || P.lower_poses_max < 1 || !(P.skip_lift_beyond_mm > 0))
    throw InputError(
        "plan trajectory: lift values must be >= 0, degrees per pose and the skip distance > 0, "
        "pose maxima >= 1");
  if (req.check_collisions) req.collision.validate();
  const Eigen::Vector3d m = req.centre ? *req.centre : head.centroid();
  if (!m.allFinite()) throw InputError("plan trajectory: the head centre is not finite");

  TrajectoryPlan out;
  out.heuristic = heuristic_trajectory(head, start, req.target, m, P);
  const auto& tr = out.heuristic;
  for (size_t i = 0; i < tr.poses.size(); ++i) {
    TrajectoryPose p;
    p.index = static_cast<int>(i);
    p.segment = tr.segments[i];
    p.pose = tr.poses[i];
    p.head_distance_mm = head.signed_distance(tr.poses[i].block<3, 1>(0, 3));
    p.arc_t = tr.arc_t[i];
    p.yaw_deg = tr.yaw_deg[i];
    out.poses.push_back(p);
  }
  if (req.check_collisions) {
    // The reported clearance of the tangential poses (casing + handle, every sample).
    for (size_t i = 1; i < tr.poses.size(); ++i) {
      const PoseClearance c = casing_clearance(head, tr.poses[i], req.collision.casing);
      out.poses[i].casing_clearance_mm = c.clearance_mm;
      out.poses[i].clearance_part = c.part;
      if (!robot && c.collides) {
        std::ostringstream msg;
        msg << "trajectory infeasible: pose " << i << " (" << segment_name(tr.segments[i]) << ") puts the coil "
            << c.part << " " << c.penetration_mm << " mm inside the head (contact tolerance "
            << req.collision.casing.contact_tolerance_mm << " mm); nothing was planned or moved";
        throw InputError(msg.str());
      }
    }
  }
  if (!robot) return out;

  PathRequest pr;
  pr.start_deg = *req.start_joints;
  pr.flange_to_coil = robot->tool;
  pr.objective = req.objective;
  pr.solver = req.solver;
  pr.relax = req.relax;
  pr.relaxation = req.relaxation;
  pr.configuration_mask = req.configuration_mask;
  pr.alpha = req.alpha;
  for (size_t i = 1; i < tr.poses.size(); ++i) {
    pr.coil_poses.push_back(robot->image_to_robot * tr.poses[i]);
    pr.head_distance_mm.push_back(std::max(0.0, out.poses[i].head_distance_mm));
  }
  std::optional<CollisionChecker> checker;
  if (req.check_collisions) {
    checker.emplace(head, req.collision, &robot->robot, rigid_inverse(robot->image_to_robot), robot->tool);
    pr.collision = &*checker;
  }
  // plan_path names the pose (1-based, the start excluded: the same index as here) and why.
  out.path = req.two_step_deg ? plan_path_two_step(robot->robot, pr, *req.two_step_deg) : plan_path(robot->robot, pr);
  for (size_t i = 0; i < out.path->poses.size(); ++i) {
    auto& j = out.poses[i + 1];
    j.joints_deg = out.path->poses[i].q_deg;
    j.configuration = out.path->poses[i].configuration;
    j.pitch_deg = out.path->poses[i].pitch_deg;
    j.robot_coil_pose = robot::forward_kinematics(robot->robot, out.path->poses[i].q_deg) * robot->tool;
  }
  out.poses[0].joints_deg = *req.start_joints;
  out.poses[0].configuration = robot::configuration_of(robot->robot, *req.start_joints);
  out.robot_name = robot->robot.name;
  out.objective = objective_name(req.objective);
  return out;
}

nlohmann::json to_json(const TrajectoryPlan& plan) {
  nlohmann::json out = plan.heuristic;  // the trajectory's keys and poses (planning_json.h)
  for (size_t i = 0; i < plan.poses.size(); ++i) {
    const TrajectoryPose& p = plan.poses[i];
    nlohmann::json& j = out["poses"][i];
    j["head_distance_mm"] = p.head_distance_mm;
    if (p.casing_clearance_mm)
      j["casing_clearance_mm"] = *p.casing_clearance_mm, j["clearance_part"] = p.clearance_part;
    if (p.joints_deg) j["joints_deg"] = *p.joints_deg;
    if (p.robot_coil_pose) {
      j["configuration"] = p.configuration;
      j["pitch_deg"] = p.pitch_deg;
      j["robot_coil_pose"] = *p.robot_coil_pose;
    }
  }
  if (plan.path) {
    const auto& p = *plan.path;
    out["robot"] = plan.robot_name;
    out["objective"] = plan.objective;
    out["value_deg"] = p.value;
    out["rjm_deg"] = p.rjm_deg;
    out["coc_deg"] = p.coc_deg;
    out["relaxed"] = p.relaxed;
    out["collision"] = {{"checked", p.collision_checked},     {"rejected_candidates", p.rejected_candidates},
                        {"rejected_moves", p.rejected_moves}, {"moves_checked", p.moves_checked},
                        {"motion_samples", p.motion_samples}, {"searches", p.searches}};
  }
  return out;
}

}  // namespace cm::planning
