#pragma once
// Forward and inverse kinematics of a robot carrying a coil, as `corticomap plan fk|ik` and
// Python's planning.forward / planning.inverse report them (thesis Sec. 3.2.3): joints in degrees,
// poses ^R T_E (flange) and ^R T_C = ^R T_E ^E T_C (coil), mm.
#include <optional>
#include <string>
#include <vector>

#include "core/describe.h"
#include "core/rigid_transform.h"
#include "robot/inverse_kinematics.h"

namespace cm::planning {

struct ForwardReport {
  std::string robot;
  robot::Joints joints_deg = robot::Joints::Zero();
  bool within_limits = false;
  int configuration = 0;
  Pose flange_pose = Pose::Identity(), coil_pose = Pose::Identity();
};
CM_DESCRIBE(ForwardReport, "forward kinematics with the coil (CLI `plan fk`)", (robot), (joints_deg), (within_limits),
            (configuration, "index 0..7"), (flange_pose, "^R T_E"), (coil_pose, "^R T_C"))

ForwardReport forward_report(const robot::Robot& robot, const robot::Joints& q_deg,
                             const Pose& tool = Pose::Identity());

struct InverseReport {
  std::string robot;
  Pose target_pose = Pose::Identity(), flange_pose = Pose::Identity();
  std::vector<robot::IkSolution> solutions;
  int nearest = -1;
  double nearest_distance_deg = 0;
  std::string unreachable;
};
CM_DESCRIBE(InverseReport, "all joint solutions for a coil pose (CLI `plan ik`)", (robot),
            (target_pose, "the coil pose (with a tool)"), (flange_pose, "^R T_E"),
            (solutions, "[{joints_deg, configuration}] within the joint limits"),
            (nearest, "with a start: index of the solution nearest by Eq. 3.6, else -1"), (nearest_distance_deg),
            (unreachable, "why there is no solution ('' when there is one)"))

InverseReport inverse_report(const robot::Robot& robot, const Pose& target, const Pose& tool = Pose::Identity(),
                             const std::optional<robot::Joints>& start = std::nullopt,
                             const robot::Joints& alpha = robot::Joints::Ones());

}  // namespace cm::planning
