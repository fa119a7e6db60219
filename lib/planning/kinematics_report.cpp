#include "planning/kinematics_report.h"

#include "planning/joint_metric.h"
#include "robot/forward_kinematics.h"

namespace cm::planning {

ForwardReport forward_report(const robot::Robot& robot, const robot::Joints& q, const Pose& tool) {
  const Pose F = robot::forward_kinematics(robot, q);
  return {robot.name, q, robot::within_limits(robot, q), robot::configuration_of(robot, q), F, F * tool};
}

InverseReport inverse_report(const robot::Robot& robot, const Pose& target, const Pose& tool,
                             const std::optional<robot::Joints>& start, const robot::Joints& alpha) {
  InverseReport r;
  r.robot = robot.name, r.target_pose = target, r.flange_pose = target * rigid_inverse(tool);
  r.solutions = robot::inverse_kinematics(robot, r.flange_pose);
  if (r.solutions.empty()) {
    r.unreachable = robot::unreachable_reason(robot, r.flange_pose);
  } else if (start) {
    std::vector<robot::Joints> qs;
    for (const auto& s : r.solutions) qs.push_back(s.q_deg);
    r.nearest = nearest_solution(*start, qs, alpha);
    r.nearest_distance_deg = joint_distance(*start, qs[size_t(r.nearest)], alpha);
  }
  return r;
}

}  // namespace cm::planning
