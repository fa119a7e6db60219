// Error measures (Eqs 8-13) against closed forms, the handheld calibration (Eq. 15) and
// [Matthaeus2008]'s three-point coil frame (Eqs 3.2-3.5).
#include <gtest/gtest.h>

#include "calibration/calibration_errors.h"
#include "calibration/handheld_calibration.h"
#include "calibration_fixtures.h"
#include "core/input_error.h"

namespace cm::calibration {
namespace {

Pose translation(const Eigen::Vector3d& d) {
  Pose T = Pose::Identity();
  T.topRightCorner<3, 1>() = d;
  return T;
}

Pose rotation(double deg, const Eigen::Vector3d& axis) {
  Pose T = Pose::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(deg * M_PI / 180, axis.normalized()).toRotationMatrix();
  return T;
}

TEST(CalibrationErrors, TruthOnNoiseFreeDataGivesZero) {
  const auto s = test::noise_free(30, 21);
  const CalibrationErrors e = calibration_errors(s.X, s.Y, s.Z, s.data.A, s.data.B, s.data.C);
  EXPECT_LT(e.e_t, 1e-9);
  EXPECT_LT(e.theta_t, 1e-7);
  EXPECT_EQ(e.poses, 30u);
}

TEST(CalibrationErrors, KnownOffsetsGiveClosedFormErrors) {
  // X_est = X T(d): E_M = T(d)^-1 for every pose, so e_M = |d|, theta_M = 0; Y_est = Y R(a deg):
  // E_P = R(a)^-1, theta_P = a, e_P = 0 (Eq. 8).
  const auto s = test::noise_free(10, 22);
  const Eigen::Vector3d d(0.3, -0.4, 1.2);
  const CalibrationErrors e =
      calibration_errors(s.X * translation(d), s.Y * rotation(0.25, {1, 2, 3}), s.Z, s.data.A, s.data.B, s.data.C);
  EXPECT_NEAR(e.e_M, d.norm(), 1e-9);
  EXPECT_NEAR(e.theta_M, 0, 1e-6);
  EXPECT_NEAR(e.e_P, 0, 1e-9);
  EXPECT_NEAR(e.theta_P, 0.25, 1e-9);
  EXPECT_NEAR(e.e_t, d.norm(), 1e-9);  // Eq. 9
  EXPECT_NEAR(e.theta_t, 0.25, 1e-6);  // Eq. 10
  EXPECT_EQ(e.e_z, 0);
}

TEST(CalibrationErrors, TwoZsAddEzAndThetaZ) {
  // Z_P = Z T(d) R(b): e_z = |T[Z_P] - T[Z_M]| = |R_Z d| = |d| (Eq. 11), theta_z = b (Eq. 13).
  const auto s = test::noise_free(10, 23);
  const Eigen::Vector3d d(0.1, 0.2, -0.2);
  const Pose ZP = s.Z * translation(d) * rotation(0.04, {0, 1, 1});
  const CalibrationErrors e = calibration_errors_two_z(s.X, s.Y, s.Z, ZP, s.data.A, s.data.B, s.data.C);
  EXPECT_NEAR(e.e_z, d.norm(), 1e-9);
  EXPECT_NEAR(e.theta_z, 0.04, 1e-9);
  EXPECT_NEAR(e.e_M, 0, 1e-9);
  EXPECT_NEAR(e.e_t, e.e_M + e.e_P + e.e_z, 1e-12);  // Eq. 12
  EXPECT_NEAR(e.theta_t, e.theta_M + e.theta_P + e.theta_z, 1e-12);
  // E_P = Y^-1 A^-1 Z T(d) R(b) C with C = Z^-1 A Y is a conjugate of T(d) R(b): same angle.
  EXPECT_NEAR(e.theta_P, 0.04, 1e-9);
}

TEST(CalibrationErrors, RotationAngleSmallAndLarge) {
  for (double deg : {1e-6, 0.01, 1.0, 90.0, 179.0})
    EXPECT_NEAR(rotation_angle_deg(rotation(deg, {3, -1, 2}).topLeftCorner<3, 3>()), deg, 1e-9 * std::max(1.0, deg));
}

TEST(Handheld, Eq15RecoversTheProbeOnNoiseFreeData) {
  const auto s = test::noise_free(5, 24);
  for (size_t a = 0; a < 5; ++a)
    EXPECT_LT(test::max_abs_diff(handheld_probe_calibration(s.X, s.data.B[a], s.data.C[a]), s.Y), 1e-9);
}

TEST(CoilFrame, ThreePointsGiveTheFrame) {
  Rng rng(25);
  for (int trial = 0; trial < 20; ++trial) {
    const Pose T = test::random_pose(rng, 500);
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    const Eigen::Vector3d o = T.topRightCorner<3, 1>();
    // Package frame: c1 anywhere towards the front (-y, away from the handle), c2 anywhere in the
    // right-rim half plane (+x, any y component).
    const Eigen::Vector3d c1 = o + R * Eigen::Vector3d(0, -rng.uniform(10, 60), 0);
    const Eigen::Vector3d c2 = o + R * Eigen::Vector3d(rng.uniform(10, 60), rng.uniform(-30, 30), 0);
    EXPECT_LT(test::max_abs_diff(coil_frame_from_points(o, c1, c2), T), 1e-9);
    // Points digitised on the upside, 12 mm above the coil's working surface along -z.
    const Eigen::Vector3d up = R * Eigen::Vector3d(0, 0, -12);
    const Pose F = coil_frame_from_points(o + up, c1 + up, c2 + up, 12.0);
    EXPECT_LT(test::max_abs_diff(F, T), 1e-9);
  }
  EXPECT_THROW(coil_frame_from_points({0, 0, 0}, {0, 0, 0}, {1, 1, 0}), InputError);
  EXPECT_THROW(coil_frame_from_points({0, 0, 0}, {1, 0, 0}, {2, 0, 0}), InputError);
}

}  // namespace
}  // namespace cm::calibration
