// coil_info: wire length and the bounding box of tilted rings against brute-force sampling.
#include <gtest/gtest.h>

#include <cmath>

#include "coil/coil_info.h"

namespace cm::coil {
namespace {

TEST(CoilInfo, LengthsAndBoundingBoxAgainstSampling) {
  Coil c;
  c.segments.push_back({{0, 0, 0}, {3, 4, 0}, -2.0});
  Eigen::Vector3d n = Eigen::Vector3d(1, 2, 2).normalized();
  c.rings.push_back({{10, -5, 2}, n, 7.0, 3.0});
  c.dipoles.push_back({{-20, 0, 1}, {0, 0, 1e-3}});
  c.dipoles.push_back({{0, 0, -9}, {1e-3, 0, 0}});
  CoilInfo info = coil_info(c);
  EXPECT_EQ(info.segments, 1u);
  EXPECT_EQ(info.rings, 1u);
  EXPECT_EQ(info.dipoles, 2u);
  EXPECT_NEAR(info.wire_length, 5 + 2 * M_PI * 7, 1e-12);
  EXPECT_NEAR(info.ampere_turn_length, 2 * 5 + 3 * 2 * M_PI * 7, 1e-12);
  EXPECT_EQ(info.dipole_moment_sum, Eigen::Vector3d(1e-3, 0, 1e-3));
  // Brute force: sample the ring densely.
  Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  Eigen::Vector3d lo(-20, -5, -9), hi(3, 4, 1);
  for (int k = 0; k < 200000; ++k) {
    double t = 2 * M_PI * k / 200000;
    Eigen::Vector3d p = c.rings[0].centre + 7.0 * (std::cos(t) * u + std::sin(t) * v);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_LT((info.bbox_min - lo).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((info.bbox_max - hi).cwiseAbs().maxCoeff(), 1e-8);
  std::string text = coil_info_text(info);
  EXPECT_NE(text.find("1 segments, 1 rings, 2 dipoles"), std::string::npos) << text;
  EXPECT_NE(nlohmann::json(info).dump(2).find("\"didt_max\": null"), std::string::npos);
}

}  // namespace
}  // namespace cm::coil
