// The shared input validators (core/validate.h): what each accepts and rejects, and that the
// message names the argument, the row and the column.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <limits>

#include "core/csv_table.h"
#include "core/input_error.h"
#include "core/limits.h"
#include "core/validate.h"
#include "input_error_message.h"

namespace {

using cm::InputError;

using cm::test::message_of;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

TEST(Validate, FiniteNamesRowAndColumn) {
  const double ok[6] = {1, 2, 3, 4, 5, 6};
  EXPECT_NO_THROW(cm::require_finite(ok, 2, 3, "points"));
  const double bad[6] = {1, 2, 3, 4, kNaN, 6};
  EXPECT_EQ(message_of([&] { cm::require_finite(bad, 2, 3, "points"); }),
            "points row 1, column 1 is nan (expected finite numbers)");
  EXPECT_EQ(message_of([&] { cm::require_finite(kInf, "didt"); }), "didt is inf (expected a finite number)");
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T(2, 3) = -kInf;
  EXPECT_NE(message_of([&] { cm::require_finite(T, "pose"); }).find("pose row 2, column 3 is -inf"), std::string::npos);
}

TEST(Validate, MagnitudeRangeAndCount) {
  EXPECT_NO_THROW(cm::require_magnitude(-1e6, 1e6, "x"));
  EXPECT_NE(message_of([] { cm::require_magnitude(1e300, 1e6, "A14", "mm"); }).find("beyond the limit of +-1e+06 mm"),
            std::string::npos);
  EXPECT_THROW(cm::require_magnitude(kNaN, 1e6, "x"), InputError);
  EXPECT_NO_THROW(cm::require_range(0.0, 0, 1, "noise"));
  EXPECT_THROW(cm::require_range(kNaN, 0, 1, "noise"), InputError);
  EXPECT_THROW(cm::require_range(-1e-9, 0, 1, "noise"), InputError);
  EXPECT_EQ(cm::require_count(5, 10, "n"), 5u);
  EXPECT_NE(message_of([] {
              cm::require_count(1e9, 2000000, "--n", 1, "use less");
            }).find("--n is 1e+09, above the limit of 2000000 (use less)"),
            std::string::npos);
  EXPECT_THROW(cm::require_count(kNaN, 10, "n"), InputError);
  EXPECT_THROW(cm::require_count(0, 10, "n", 1), InputError);
  const double c[3] = {0, 2e6, 0};
  EXPECT_NE(
      message_of([&] { cm::require_coordinates(c, 1, 3, cm::limits::kMaxCoordinateMm, "centre"); }).find("centre y"),
      std::string::npos);
}

TEST(Validate, RigidPose) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.topRightCorner<3, 1>() << 10, -20, 300;
  EXPECT_NO_THROW(cm::require_rigid(T, "pose"));
  Eigen::Matrix4d scaled = T;
  scaled.topLeftCorner<3, 3>() *= 1.01;
  EXPECT_NE(message_of([&] { cm::require_rigid(scaled, "pose"); }).find("pose: the rotation part is not a rotation"),
            std::string::npos);
  Eigen::Matrix4d mirrored = T;
  mirrored.col(0) *= -1;  // orthonormal, det -1
  EXPECT_THROW(cm::require_rigid(mirrored, "pose"), InputError);
  Eigen::Matrix4d last = T;
  last(3, 0) = 0.5;
  EXPECT_NE(message_of([&] { cm::require_rigid(last, "T"); }).find("last row must be 0 0 0 1"), std::string::npos);
  Eigen::Matrix4d far = T;
  far(0, 3) = 1e300;
  EXPECT_NE(message_of([&] { cm::require_rigid(far, "T"); }).find("translation x is 1e+300 mm"), std::string::npos);
  Eigen::Matrix4d nan = T;
  nan(1, 1) = kNaN;
  EXPECT_THROW(cm::require_rigid(nan, "T"), InputError);
}

TEST(Validate, CoordinateColumnsNameFileAndLine) {
  cm::CsvTable t;
  t.columns = {"x", "y", "z"};
  t.rows = {{1, 2, 3}, {1, 1e300, 3}};
  t.lines = {2, 3};
  EXPECT_EQ(message_of([&] {
              cm::require_coordinate_columns(t, {0, 1, 2}, "p.csv");
            }),
            "p.csv:3: column y is 1e+300 mm, beyond the limit of +-1e+06 mm");
}

}  // namespace
