// Motion compensation (Sec. 3.4.4) on a simulated head that moves 10 mm (and turns 5 deg) while a
// simulated 60 Hz tracker with jitter feeds a ring-buffer average; the rotation average against a
// brute-force search; refusal of configuration flips and of steps above the per-update limit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planning/arc_trajectory.h"
#include "planning/compensation_simulation.h"
#include "planning/motion_compensation.h"
#include "planning/pose_average.h"
#include "planning/simulated_tracking.h"
#include "robot/forward_kinematics.h"
#include "robot/inverse_kinematics.h"

using namespace cm::planning;
using cm::Pose;
using cm::robot::Joints;
using cm::robot::Robot;

namespace {
Pose make_pose(double rx_deg, double rz_deg, Eigen::Vector3d t) {
  Pose T = Pose::Identity();
  T.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(rz_deg * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(rx_deg * M_PI / 180, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  T.topRightCorner<3, 1>() = t;
  return T;
}

double rotation_angle_deg(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle() * 180 / M_PI; }

CompensationRun simulate(double jitter_mm, double jitter_deg, size_t window) {
  const Robot r = Robot::load("adept-viper-s850");
  const auto sc = example_compensation_scenario(r);
  SimulatedTracker tracker(60, jitter_mm, jitter_deg, 7);
  return simulate_compensation(r, sc.frames, sc.start_deg, sc.head, tracker, window, 3.0, Joints::Constant(5),
                               Joints::Ones());
}
}  // namespace

TEST(MotionCompensation, NoiselessHeadMotionReturnsExactlyToTarget) {
  const auto r = simulate(0, 0, 5);
  EXPECT_LT(r.final_error_mm, 1e-6);
  EXPECT_LT(r.final_error_deg, 1e-6);
  EXPECT_EQ(r.refused, 0);
  EXPECT_FALSE(r.configuration_changed);
  EXPECT_GT(r.max_joint_step_deg, 0.05);  // the robot did follow the head
}

TEST(MotionCompensation, JitteryTrackerStaysWithinTolerance) {
  // 0.1 mm / 0.1 deg jitter averaged over 5 readings: residual well below 0.5 mm and 0.2 deg.
  const auto r = simulate(0.1, 0.1, 5);
  EXPECT_LT(r.final_error_mm, 0.5);
  EXPECT_LT(r.final_error_deg, 0.2);
  EXPECT_FALSE(r.configuration_changed);
  EXPECT_LE(r.max_joint_step_deg, 5.0);
  // without compensation the coil would be off by the head's turn (5 deg) and several mm
  const Robot rb = Robot::load("adept-viper-s850");
  const auto sc = example_compensation_scenario(rb);
  const cm::Pose coil = cm::robot::forward_kinematics(rb, sc.start_deg) * cm::rigid_inverse(sc.frames.coil_from_flange);
  const cm::Pose rel = cm::rigid_inverse(sc.frames.robot_from_tracker * sc.head.at(3.0)) * coil;
  EXPECT_GT((rel.topRightCorner<3, 1>() - sc.frames.head_from_coil.topRightCorner<3, 1>()).norm(), 3.0);
  EXPECT_NEAR(
      rotation_angle_deg(rel.topLeftCorner<3, 3>().transpose() * sc.frames.head_from_coil.topLeftCorner<3, 3>()), 5.0,
      1e-9);
}

TEST(MotionCompensation, EquationAndOnlineAdjustment) {
  CompensationFrames f;
  f.robot_from_tracker = make_pose(10, 20, {1, 2, 3});
  f.head_from_coil = make_pose(30, -40, {4, 5, 6});
  f.coil_from_flange = make_pose(-5, 7, {0, 0, -100});
  const Pose TH = make_pose(3, 4, {7, 8, 9});
  const Pose E = compensation_flange_pose(f, TH);
  EXPECT_LT((E - f.robot_from_tracker * TH * f.head_from_coil * f.coil_from_flange).cwiseAbs().maxCoeff(), 1e-12);
  const Pose A = adjust_coil_target(f.head_from_coil, 10, 90);
  // the coil origin moved 10 mm along its own z, and its x axis turned onto the old y axis
  EXPECT_NEAR(
      (A.topRightCorner<3, 1>() - f.head_from_coil.topRightCorner<3, 1>() - 10 * f.head_from_coil.block<3, 1>(0, 2))
          .norm(),
      0, 1e-12);
  EXPECT_NEAR((A.block<3, 1>(0, 0) - f.head_from_coil.block<3, 1>(0, 1)).norm(), 0, 1e-12);
}

// Sec. 3.4.4.3: joint 4 at 185 deg (range +-190) and a head motion that needs 195 deg: the nearest
// solution is a hand flip (j4 5, j5 -j5, j6 +-180), which must be refused.
TEST(MotionCompensation, RefusesConfigurationFlipAndLargeSteps) {
  const Robot r = Robot::load("adept-viper-s850");
  Joints q;
  q << 0, -60, 200, 185, 40, 0;
  Joints target = q;
  target[3] = 195;
  const auto step =
      compensation_step(r, q, cm::robot::forward_kinematics(r, target), Joints::Constant(200), Joints::Ones());
  EXPECT_FALSE(step.moved);
  EXPECT_NE(step.refusal.find("configuration flip"), std::string::npos) << step.refusal;
  EXPECT_EQ(step.q_deg, q);
  Joints small = q;
  small[0] += 10;
  const auto big =
      compensation_step(r, q, cm::robot::forward_kinematics(r, small), Joints::Constant(5), Joints::Ones());
  EXPECT_FALSE(big.moved);
  EXPECT_NE(big.refusal.find("joint 1"), std::string::npos) << big.refusal;
  const auto fine =
      compensation_step(r, q, cm::robot::forward_kinematics(r, small), Joints::Constant(15), Joints::Ones());
  EXPECT_TRUE(fine.moved);
  EXPECT_LT((fine.q_deg - small).cwiseAbs().maxCoeff(), 1e-6);
}

// Markley's average minimises sum ||R - R_i||_F^2: compare with a brute-force grid search.
TEST(PoseAverage, RotationAverageMatchesBruteForce) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0, 1);
  const Eigen::Matrix3d base = Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Eigen::Matrix3d> rs;
    for (int i = 0; i < 7; ++i) {
      const Eigen::Vector3d v(n(rng), n(rng), n(rng));
      rs.push_back(base * Eigen::AngleAxisd(0.15 * v.norm(), v.normalized()).toRotationMatrix());
    }
    const Eigen::Matrix3d avg = average_rotation(rs);
    auto cost = [&](const Eigen::Matrix3d& R) {
      double c = 0;
      for (const auto& Ri : rs) c += (R - Ri).squaredNorm();
      return c;
    };
    // grid of rotation vectors around base, 0.01 rad spacing, +-0.3 rad
    double best = INFINITY;
    Eigen::Matrix3d best_R;
    for (int i = -30; i <= 30; ++i)
      for (int j = -30; j <= 30; ++j)
        for (int k = -30; k <= 30; ++k) {
          const Eigen::Vector3d w(0.01 * i, 0.01 * j, 0.01 * k);
          const Eigen::Matrix3d R =
              w.norm() > 0 ? Eigen::Matrix3d(base * Eigen::AngleAxisd(w.norm(), w.normalized())) : base;
          const double c = cost(R);
          if (c < best) {
            best = c;
            best_R = R;
          }
        }
    EXPECT_LE(cost(avg), best + 1e-12);
    EXPECT_LT(rotation_angle_deg(avg.transpose() * best_R), 0.01 * 180 / M_PI);  // within one grid step
  }
}

TEST(PoseAverage, RingBufferKeepsTheLastReadings) {
  PoseAverage avg(3);
  for (int i = 0; i < 5; ++i) {
    Pose T = Pose::Identity();
    T(0, 3) = i;  // 0..4: the last three are 2, 3, 4
    T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    avg.add(T);
  }
  const Pose m = avg.mean();
  EXPECT_NEAR(m(0, 3), 3, 1e-12);
  EXPECT_NEAR(rotation_angle_deg(m.topLeftCorner<3, 3>()), 0.3 * 180 / M_PI, 1e-9);  // same axis: mean angle
  EXPECT_TRUE(avg.full());
}
