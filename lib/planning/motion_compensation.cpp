#include "planning/motion_compensation.h"

#include <sstream>

#include "robot/forward_kinematics.h"
#include "robot/inverse_kinematics.h"

namespace cm::planning {

Pose compensation_flange_pose(const CompensationFrames& f, const Pose& tracker_from_head) {
  return f.robot_from_tracker * tracker_from_head * f.head_from_coil * f.coil_from_flange;
}

Pose adjust_coil_target(const Pose& head_from_coil, double dz_mm, double rotate_z_deg) {
  Pose A = Pose::Identity();
  A.topLeftCorner<3, 3>() = Eigen::AngleAxisd(rotate_z_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  A(2, 3) = dz_mm;
  return head_from_coil * A;
}

CompensationStep compensation_step(const robot::Robot& robot, const robot::Joints& current, const Pose& flange_pose,
                                   const robot::Joints& max_step, const robot::Joints& alpha) {
  CompensationStep out;
  out.q_deg = current;
  const auto sols = robot::inverse_kinematics(robot, flange_pose);
  if (sols.empty()) {
    out.refusal = "target unreachable: " + robot::unreachable_reason(robot, flange_pose);
    return out;
  }
  std::vector<Joints> qs;
  qs.reserve(sols.size());
  for (const auto& s : sols) qs.push_back(s.q_deg);
  const int k = nearest_solution(current, qs, alpha);
  const int now = robot::configuration_of(robot, current);
  if (sols[k].configuration != now) {
    std::ostringstream ss;
    ss << "configuration flip refused: nearest solution has configuration " << sols[k].configuration
       << ", the robot is in " << now;
    out.refusal = ss.str();
    return out;
  }
  for (int j = 0; j < 6; ++j) {
    const double step = std::abs(qs[k][j] - current[j]);
    if (step > max_step[j]) {
      std::ostringstream ss;
      ss << "joint " << j + 1 << " would move " << step << " deg, more than the per-update limit " << max_step[j];
      out.refusal = ss.str();
      return out;
    }
  }
  out.moved = true;
  out.q_deg = qs[k];
  return out;
}

}  // namespace cm::planning
