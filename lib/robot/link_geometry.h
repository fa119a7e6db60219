#pragma once
// The arm's links as line segments for collision checks (capsules with Robot::link_radii_mm), from
// the OPW geometry of forward_kinematics.h, base frame, mm. Five segments:
//   0 base column: (0, 0, 0) -> (0, 0, c1) on the joint-1 axis;
//   1 shoulder offset: (0, 0, c1) -> the joint-2 centre (a1, b, c1) turned by theta1;
//   2 upper arm: joint 2 -> joint 3 (length c2);
//   3 forearm: joint 3 -> the wrist centre (the a2 offset folded into the straight line);
//   4 wrist: the wrist centre -> the flange (length c4).
// The coil and its holder beyond the flange are modelled by the coil casing (planning/coil_collision.h).
#include <array>

#include <Eigen/Core>

#include "robot/robot_model.h"

namespace cm::robot {

struct LinkSegment {
  Eigen::Vector3d a{0, 0, 0}, b{0, 0, 0};
};

std::array<LinkSegment, 5> link_segments(const Robot& robot, const Joints& q_deg);

}  // namespace cm::robot
