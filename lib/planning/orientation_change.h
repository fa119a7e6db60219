#pragma once
// Coil orientation change along a joint-interpolated move, [Matthaeus2008] Eqs. (3.11)-(3.17):
// M(t) = ^R T_E(J(t)) ^E T_C with J(t) linear from Ja to Jb; s_o = integral_0^1 |dM_o/dt| dt for the
// coil axes o = x, y, z; S = sqrt((s_x^2 + s_y^2 + s_z^2) / 2), which equals phi for a rotation by
// phi about a fixed axis. dM_o/dt = omega(t) x M_o(t) with omega = sum_i axis_i(t) dtheta_i (the
// angular rows of the Jacobian times the joint step, Eq. 3.13), integrated by composite Simpson's
// rule. Units: joints in degrees, S in degrees.
#include <array>

#include "robot/robot_model.h"

namespace cm::planning {

// The model angles that set the flange orientation: theta1, theta2 + theta3, theta4..6 (radians).
struct WristAngles {
  std::array<double, 5> theta{};
};
WristAngles wrist_angles_of(const robot::Robot& robot, const robot::Joints& q_deg);

// S(Ja, Jb) in degrees; R_EC the coil's rotation in the flange frame; intervals: even number of
// Simpson intervals (8 keeps the error below ~1e-3 relative for interpolation steps up to ~30 deg).
double orientation_change_deg(const WristAngles& a, const WristAngles& b, const Eigen::Matrix3d& R_EC,
                              int intervals = 8);
double orientation_change_deg(const robot::Robot& robot, const Eigen::Matrix3d& R_EC, const robot::Joints& a,
                              const robot::Joints& b, int intervals = 8);

// A lower bound of S from the end orientations alone (coil rotations Ra, Rb in the base frame):
// s_o >= angle(o_a, o_b) >= |o_a - o_b|, so S >= sqrt(3 - trace(Ra^T Rb)) (radians), in degrees.
double orientation_change_lower_bound_deg(const Eigen::Matrix3d& Ra, const Eigen::Matrix3d& Rb);

}  // namespace cm::planning
