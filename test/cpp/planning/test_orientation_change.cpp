// S of Eq. (3.17) against an independent reference: the coil axes sampled by forward kinematics at
// 20,000 points along the joint-interpolated move and their polyline lengths on the sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planning/joint_metric.h"
#include "planning/orientation_change.h"
#include "robot/forward_kinematics.h"

using namespace cm::planning;
using cm::robot::Joints;
using cm::robot::Robot;

namespace {
double reference_S(const Robot& r, const Eigen::Matrix3d& R_EC, const Joints& a, const Joints& b) {
  const int N = 20000;
  double s[3] = {0, 0, 0};
  Eigen::Matrix3d prev = cm::robot::flange_rotation(r, a) * R_EC;
  for (int k = 1; k <= N; ++k) {
    const Joints q = a + (b - a) * (double(k) / N);
    const Eigen::Matrix3d M = cm::robot::flange_rotation(r, q) * R_EC;
    for (int o = 0; o < 3; ++o) s[o] += (M.col(o) - prev.col(o)).norm();
    prev = M;
  }
  return std::sqrt((s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) / 2) * 180 / M_PI;
}
}  // namespace

TEST(OrientationChange, MatchesSampledReference) {
  const Robot r = Robot::load("adept-viper-s850");
  const Eigen::Matrix3d R_EC = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 40; ++n) {
    Joints a, b;
    for (int i = 0; i < 6; ++i) a[i] = 100 * u(rng);
    for (int i = 0; i < 6; ++i) b[i] = a[i] + (n < 20 ? 30 : 150) * u(rng);  // small and large moves
    const double ref = reference_S(r, R_EC, a, b);
    // Simpson, 8 intervals: 1e-3 relative on small moves; 512 intervals: 1e-5 on any move.
    if (n < 20) {
      EXPECT_NEAR(orientation_change_deg(r, R_EC, a, b, 8), ref, 1e-3 * ref + 1e-6);
    }
    EXPECT_NEAR(orientation_change_deg(r, R_EC, a, b, 512), ref, 1e-5 * ref + 1e-6);
    // Lower bound from the end orientations
    const Eigen::Matrix3d Ra = cm::robot::flange_rotation(r, a) * R_EC, Rb = cm::robot::flange_rotation(r, b) * R_EC;
    EXPECT_LE(orientation_change_lower_bound_deg(Ra, Rb), ref * (1 + 1e-9));
  }
}

// [Matthaeus2008] remark after Eq. (3.17): a rotation by phi about a fixed axis gives S = phi.
TEST(OrientationChange, SingleJointRotationGivesItsAngle) {
  const Robot r = Robot::load("kuka-kr6-r700");
  Joints a;
  a << 10, -70, 40, 20, 35, 5;
  for (int j : {0, 3, 5}) {
    Joints b = a;
    b[j] += 37;
    EXPECT_NEAR(orientation_change_deg(r, Eigen::Matrix3d::Identity(), a, b, 8), 37, 1e-9) << "joint " << j + 1;
  }
}

TEST(JointMetric, WeightedMaxAndNearest) {
  Joints a = Joints::Zero(), b;
  b << 10, -20, 5, 0, 0, 1;
  EXPECT_DOUBLE_EQ(joint_distance(a, b, Joints::Ones()), 20);
  EXPECT_DOUBLE_EQ(joint_distance(a, b, thesis_joint_weights()), 40);
  Joints c = Joints::Constant(15);
  EXPECT_EQ(nearest_solution(a, {b, c}, Joints::Ones()), 1);
  EXPECT_EQ(nearest_solution(a, {b, c}, thesis_joint_weights()), 0);  // 40 < 60: base rotation costs 4x
  EXPECT_EQ(nearest_solution(a, {}, Joints::Ones()), -1);
}

// Sec. 3.2.3 example: joint 4 at 175 deg, target 185 deg; with a +-179 deg joint the hand flip (180 deg)
// wins, with +-190 deg the 185 deg representative (10 deg) does.
TEST(JointMetric, KTimes360RuleOfTheThesisExample) {
  Joints start = Joints::Zero();
  start[3] = 175;
  start[4] = 30;
  Joints keep = start, flip = start, wrapped = start;
  keep[3] = -175;  // 185 - 360: the only in-range value of 185 for a +-179 joint
  flip[3] = 5;
  flip[4] = -30;
  flip[5] = 180;
  wrapped[3] = 185;
  EXPECT_EQ(nearest_solution(start, {keep, flip}, Joints::Ones()), 1);           // +-179: flip
  EXPECT_EQ(nearest_solution(start, {keep, flip, wrapped}, Joints::Ones()), 2);  // +-190: 185 deg
}
