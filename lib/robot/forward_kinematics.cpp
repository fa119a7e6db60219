#include "robot/forward_kinematics.h"

#include <cmath>

namespace cm::robot {

namespace {
// R_0c = Rz(t1) Ry(t23), R_ce = Rz(t4) Ry(t5) Rz(t6).
Eigen::Matrix3d rotation_from_angles(const Eigen::Matrix<double, 6, 1>& t) {
  const Eigen::Matrix3d r0c =
      (Eigen::AngleAxisd(t[0], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(t[1] + t[2], Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  const Eigen::Matrix3d rce =
      (Eigen::AngleAxisd(t[3], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(t[4], Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(t[5], Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  return r0c * rce;
}

double wrap_pi(double a) { return std::remainder(a, 2 * M_PI); }
}  // namespace

Pose forward_kinematics(const Robot& robot, const Joints& q) {
  const auto& p = robot.opw;
  const auto t = model_angles(p, q);
  const double psi3 = std::atan2(p.a2, p.c3), k = std::hypot(p.a2, p.c3);
  const double cx1 = p.c2 * std::sin(t[1]) + k * std::sin(t[1] + t[2] + psi3) + p.a1;
  const double cz1 = p.c2 * std::cos(t[1]) + k * std::cos(t[1] + t[2] + psi3);
  const double c1 = std::cos(t[0]), s1 = std::sin(t[0]);
  const Eigen::Vector3d wrist(cx1 * c1 - p.b * s1, cx1 * s1 + p.b * c1, cz1 + p.c1);
  const Eigen::Matrix3d R = rotation_from_angles(t);
  Pose T = Pose::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = wrist + p.c4 * R.col(2);
  return T;
}

Eigen::Matrix3d flange_rotation(const Robot& robot, const Joints& q) {
  return rotation_from_angles(model_angles(robot.opw, q));
}

int configuration_of(const Robot& robot, const Joints& q) {
  const auto& p = robot.opw;
  const auto t = model_angles(p, q);
  const double psi3 = std::atan2(p.a2, p.c3), k = std::hypot(p.a2, p.c3);
  // x' is the wrist centre's coordinate along the arm plane's forward direction (IK branch i: x' >= 0).
  const double x = p.c2 * std::sin(t[1]) + k * std::sin(t[1] + t[2] + psi3) + p.a1;
  const double gamma = wrap_pi(t[2] + psi3);
  int c = 0;
  if (x < 0) c |= 1;
  if (gamma < 0) c |= 2;
  if (std::sin(t[4]) < 0) c |= 4;
  return c;
}

}  // namespace cm::robot
