#pragma once
// Forward and inverse kinematics of a robot carrying a coil, as `corticomap plan fk|ik` and
// Python's planning.forward / planning.inverse report them (thesis Sec. 3.2.3): joints in degrees,
// poses ^R T_E (flange) and ^R T_C = ^R T_E ^E T_C (coil), mm.
#include <optional>
#include <string>
#include <vector>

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

ForwardReport forward_report(const robot::Robot& robot, const robot::Joints& q_deg,
                             const Pose& tool = Pose::Identity());

struct InverseReport {
  std::string robot;
  Pose target_pose = Pose::Identity(), flange_pose = Pose::Identity();  // target = the coil pose with a tool
  std::vector<robot::IkSolution> solutions;                             // within the joint limits
  int nearest = -1;  // with a start: index of the solution nearest by Eq. 3.6
  double nearest_distance_deg = 0;
  std::string unreachable;  // why there is no solution ("" when there is one)
};

InverseReport inverse_report(const robot::Robot& robot, const Pose& target, const Pose& tool = Pose::Identity(),
                             const std::optional<robot::Joints>& start = std::nullopt,
                             const robot::Joints& alpha = robot::Joints::Ones());

}  // namespace cm::planning
