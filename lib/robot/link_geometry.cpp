#include "robot/link_geometry.h"

#include <cmath>

#include "robot/forward_kinematics.h"

namespace cm::robot {

std::array<LinkSegment, 5> link_segments(const Robot& robot, const Joints& q) {
  const auto& p = robot.opw;
  const auto t = model_angles(p, q);
  const double c = std::cos(t[0]), s = std::sin(t[0]);
  // A point (x', z') of the arm plane (x' forward along the arm, z' above the shoulder height) in the base frame.
  auto arm = [&](double x, double z) { return Eigen::Vector3d(x * c - p.b * s, x * s + p.b * c, z + p.c1); };
  const Eigen::Vector3d j2 = arm(p.a1, 0);
  const Eigen::Vector3d j3 = arm(p.a1 + p.c2 * std::sin(t[1]), p.c2 * std::cos(t[1]));
  const Pose F = forward_kinematics(robot, q);
  const Eigen::Vector3d flange = F.topRightCorner<3, 1>();
  const Eigen::Vector3d wrist = flange - p.c4 * F.block<3, 1>(0, 2);
  return {LinkSegment{{0, 0, 0}, {0, 0, p.c1}}, LinkSegment{{0, 0, p.c1}, j2}, LinkSegment{j2, j3},
          LinkSegment{j3, wrist}, LinkSegment{wrist, flange}};
}

}  // namespace cm::robot
