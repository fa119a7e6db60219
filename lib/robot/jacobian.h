#pragma once
// Geometric Jacobian of the flange (standard robotics construction, e.g. Siciliano et al.; [Matthaeus2008]
// uses it in Eq. 3.13). In: controller joints q (degrees). Out: 6x6 matrix J with
// [v; w] = J * dq/dt for dq in RADIANS per unit time: rows 0-2 the flange origin's linear velocity
// (mm per rad), rows 3-5 the angular velocity (rad per rad), both in the robot base frame. Column i
// already contains the joint's sign correction, so it is d(pose)/d(q_i) of the controller joint.
#include "robot/robot_model.h"

namespace cm::robot {

Eigen::Matrix<double, 6, 6> geometric_jacobian(const Robot& robot, const Joints& q_deg);

}  // namespace cm::robot
