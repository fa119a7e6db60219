#pragma once
// Forward kinematics of an OPW arm (Brandstoetter et al. 2014, Eq. for the wrist centre C and
// R = R_0c(theta1, theta2 + theta3) * R_ce(theta4, theta5, theta6)).
// In: controller joints q (degrees). Out: ^R T_E, the flange pose in the robot base frame (mm).
#include "core/rigid_transform.h"
#include "robot/robot_model.h"

namespace cm::robot {

Pose forward_kinematics(const Robot& robot, const Joints& q_deg);

// The flange orientation only (cheaper; used by the path objectives).
Eigen::Matrix3d flange_rotation(const Robot& robot, const Joints& q_deg);

// Configuration state of a joint vector ([Matthaeus2008] Sec. 3.2.3): bit 0 arm (1 = wrist centre behind
// the joint-1 axis, "back"), bit 1 elbow (1 = elbow down branch), bit 2 hand (1 = theta5 < 0, flip).
// Equals the configuration index the inverse kinematics reports for the same solution.
int configuration_of(const Robot& robot, const Joints& q_deg);

}  // namespace cm::robot
