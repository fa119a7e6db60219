#include "planning/orientation_change.h"

#include <algorithm>
#include <cmath>

namespace cm::planning {

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;
}

WristAngles wrist_angles_of(const robot::Robot& robot, const robot::Joints& q) {
  const auto t = robot::model_angles(robot.opw, q);
  return WristAngles{{t[0], t[1] + t[2], t[3], t[4], t[5]}};
}

double orientation_change_deg(const WristAngles& a, const WristAngles& b, const Eigen::Matrix3d& R_EC, int intervals) {
  int m = std::max(intervals, 2);  // Simpson intervals: at least 2, even
  if (m % 2) ++m;
  double d[5], c[5], s[5], cd[5], sd[5];
  for (int k = 0; k < 5; ++k) {
    d[k] = b.theta[k] - a.theta[k];
    c[k] = std::cos(a.theta[k]);
    s[k] = std::sin(a.theta[k]);
    cd[k] = std::cos(d[k] / m);  // the sample angles are equally spaced: rotate (c, s) by d/m each step
    sd[k] = std::sin(d[k] / m);
  }
  const Eigen::Vector3d r0 = R_EC.col(0), r1 = R_EC.col(1), r2 = R_EC.col(2);
  double sum[3] = {0, 0, 0};
  for (int j = 0; j <= m; ++j) {
    const double c1 = c[0], s1 = s[0], c23 = c[1], s23 = s[1], c4 = c[2], s4 = s[2], c5 = c[3], s5 = s[3], c6 = c[4],
                 s6 = s[4];
    // R = Rz(t1) Ry(t23) Rz(t4) Ry(t5) Rz(t6), built column by column; joint axes in the base frame.
    const Eigen::Vector3d B0(c1 * c23, s1 * c23, -s23), B1(-s1, c1, 0), B2(c1 * s23, s1 * s23, c23);
    const Eigen::Vector3d C0 = B0 * c4 + B1 * s4, C1 = B1 * c4 - B0 * s4;
    const Eigen::Vector3d D0 = C0 * c5 - B2 * s5, D2 = C0 * s5 + B2 * c5;
    const Eigen::Vector3d E0 = D0 * c6 + C1 * s6, E1 = C1 * c6 - D0 * s6;
    const Eigen::Vector3d omega = Eigen::Vector3d(0, 0, d[0]) + B1 * d[1] + B2 * d[2] + C1 * d[3] + D2 * d[4];
    const Eigen::Vector3d w(E0.dot(omega), E1.dot(omega), D2.dot(omega));  // omega in the flange frame
    const double o2 = omega.squaredNorm();
    const double weight = (j == 0 || j == m) ? 1.0 : (j % 2 ? 4.0 : 2.0);
    const double p0 = w.dot(r0), p1 = w.dot(r1), p2 = w.dot(r2);
    // |omega x M_o| = sqrt(|omega|^2 - (omega . M_o)^2)
    sum[0] += weight * std::sqrt(std::max(0.0, o2 - p0 * p0));
    sum[1] += weight * std::sqrt(std::max(0.0, o2 - p1 * p1));
    sum[2] += weight * std::sqrt(std::max(0.0, o2 - p2 * p2));
    for (int k = 0; k < 5; ++k) {
      const double cn = c[k] * cd[k] - s[k] * sd[k];
      s[k] = s[k] * cd[k] + c[k] * sd[k];
      c[k] = cn;
    }
  }
  const double h = 1.0 / (3.0 * m);
  const double sx = sum[0] * h, sy = sum[1] * h, sz = sum[2] * h;
  return std::sqrt(0.5 * (sx * sx + sy * sy + sz * sz)) * kRadToDeg;
}

double orientation_change_deg(const robot::Robot& robot, const Eigen::Matrix3d& R_EC, const robot::Joints& a,
                              const robot::Joints& b, int intervals) {
  return orientation_change_deg(wrist_angles_of(robot, a), wrist_angles_of(robot, b), R_EC, intervals);
}

double orientation_change_lower_bound_deg(const Eigen::Matrix3d& Ra, const Eigen::Matrix3d& Rb) {
  const double tr = (Ra.array() * Rb.array()).sum();
  return std::sqrt(std::max(0.0, 3.0 - tr)) * kRadToDeg;
}

}  // namespace cm::planning
