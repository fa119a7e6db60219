// Artificial zero sites ([Matthaeus2008] §4.5.3.1-2) for a session whose coils sit on a known sphere:
// the head sphere is recovered exactly, the ring lies at the asked geodesic distance, the coil axes
// are a right-handed frame with +z to the centre, and the responses are 0 / the no-response value.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "mapping/artificial_zeros.h"

namespace {

using namespace cm::mapping;

StimulationRecords sphere_session(const Eigen::Vector3d& c, double r) {
  StimulationRecords s;
  s.muscles = {"APB", "ADM"};
  const int n = 12;
  s.responses.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const double th = 0.15 + 0.02 * (i % 4), ph = 0.5 * i;
    const Eigen::Vector3d d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    // the coil frame rotated so that its +z points at the centre
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), -d).toRotationMatrix();
    T.topRightCorner<3, 1>() = c + r * d;
    s.poses.push_back(T);
    s.didt.push_back(1e6 * (1 + 0.1 * i));
    s.responses.row(i) << 0.1 * i, 0.2 * i;
    s.lines.push_back(i + 2);
  }
  return s;
}

TEST(ArtificialZeros, RingOnTheHeadSphereAtTheGeodesicRadius) {
  const Eigen::Vector3d c(1, 2, 3);
  const StimulationRecords s = sphere_session(c, 90);
  ArtificialZeroOptions o;
  o.count = 17;
  o.radius_mm = 70;
  const ArtificialZeros z = artificial_zeros(s, o);
  ASSERT_EQ(z.poses.size(), 17u);
  EXPECT_NEAR((z.sphere_centre - c).norm(), 0.0, 1e-9);
  EXPECT_NEAR(z.sphere_radius, 90.0, 1e-9);
  EXPECT_EQ(z.value, 0.0);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& T : s.poses) mean += T.topRightCorner<3, 1>();
  const Eigen::Vector3d u = (mean / 12 - c).normalized();
  for (size_t k = 0; k < z.poses.size(); ++k) {
    const Eigen::Matrix4d& T = z.poses[k];
    const Eigen::Vector3d p = T.topRightCorner<3, 1>() - c;
    EXPECT_NEAR(p.norm(), 90.0, 1e-9);
    EXPECT_NEAR(std::acos(p.normalized().dot(u)) * 90.0, 70.0, 1e-9);  // geodesic distance
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_NEAR((R.col(2) + p.normalized()).norm(), 0.0, 1e-12);  // +z into the head, at the centre
    // neighbours are 360/17 degrees apart around u
    const Eigen::Vector3d q = z.poses[(k + 1) % 17].topRightCorner<3, 1>() - c;
    const Eigen::Vector3d a = p - p.dot(u) * u, b = q - q.dot(u) * u;
    EXPECT_NEAR(std::acos(a.normalized().dot(b.normalized())), 2 * M_PI / 17, 1e-9);
  }
  const StimulationRecords w = with_artificial_zeros(s, z);
  ASSERT_EQ(w.poses.size(), 29u);
  ASSERT_EQ(w.responses.rows(), 29);
  EXPECT_EQ(w.responses.bottomRows(17).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(w.responses.topRows(12), s.responses);
  EXPECT_DOUBLE_EQ(w.didt.back(), 1e6 * 1.6);  // median of 1.0 ... 2.1 (upper middle of 12)
}

TEST(ArtificialZeros, ThresholdDataGetTheNoResponseValueAndBadOptionsThrow) {
  const StimulationRecords s = sphere_session(Eigen::Vector3d::Zero(), 80);
  ArtificialZeroOptions o;
  o.count = 19;
  o.kind = cm::stats::ResponseKind::Threshold;
  const ArtificialZeros z = artificial_zeros(s, o);
  EXPECT_EQ(z.value, 111.0);
  EXPECT_EQ(with_artificial_zeros(s, z).responses.bottomRows(19).minCoeff(), 111.0);
  o.no_response_value = 100;
  EXPECT_EQ(artificial_zeros(s, o).value, 100.0);
  EXPECT_TRUE(artificial_zeros(s, ArtificialZeroOptions{}).poses.empty());
  o.count = -1;
  EXPECT_THROW(artificial_zeros(s, o), cm::InputError);
  o.count = 3;
  o.radius_mm = 0;
  EXPECT_THROW(artificial_zeros(s, o), cm::InputError);
  o.radius_mm = 80 * M_PI + 1;  // past the far pole
  EXPECT_THROW(artificial_zeros(s, o), cm::InputError);
}

}  // namespace
