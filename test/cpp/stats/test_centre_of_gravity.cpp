// Centre of gravity (Eq. 4.15; threshold weights Eq. 4.18) against a brute-force computation.
#include <gtest/gtest.h>

#include <random>

#include "core/input_error.h"
#include "stats/centre_of_gravity.h"

namespace {

using namespace cm::stats;

TEST(CentreOfGravity, MatchesBruteForce) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-50, 50), Y(0, 3);
  cm::PointMatrix verts(200, 3), coils(30, 3);
  for (int i = 0; i < verts.rows(); ++i) verts.row(i) << U(rng), U(rng), U(rng);
  for (int i = 0; i < coils.rows(); ++i) coils.row(i) << U(rng), U(rng), 80 + U(rng) / 10;
  std::vector<double> y(coils.rows());
  for (double& v : y) v = Y(rng);
  for (ResponseKind kind : {ResponseKind::Amplitude, ResponseKind::Threshold}) {
    const CentreOfGravity c = centre_of_gravity(verts, coils, y, kind);
    const double ymax = *std::max_element(y.begin(), y.end());
    double p[3] = {0, 0, 0}, w = 0;
    for (int i = 0; i < coils.rows(); ++i) {
      const double wi = kind == ResponseKind::Amplitude ? y[i] : ymax - y[i];
      for (int d = 0; d < 3; ++d) p[d] += wi * coils(i, d);
      w += wi;
    }
    std::vector<double> dist;
    for (int v = 0; v < verts.rows(); ++v)
      dist.push_back(std::sqrt(std::pow(verts(v, 0) - p[0] / w, 2) + std::pow(verts(v, 1) - p[1] / w, 2) +
                               std::pow(verts(v, 2) - p[2] / w, 2)));
    const double lo = *std::min_element(dist.begin(), dist.end()), hi = *std::max_element(dist.begin(), dist.end());
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(c.point[d], p[d] / w, 1e-12);
    for (int v = 0; v < verts.rows(); ++v) EXPECT_NEAR(c.map[v], (dist[v] - lo) / (hi - lo), 1e-12);
    EXPECT_EQ(*std::min_element(c.map.begin(), c.map.end()), 0.0);
    EXPECT_EQ(*std::max_element(c.map.begin(), c.map.end()), 1.0);
    EXPECT_FALSE(c.constant_responses);
  }
}

TEST(CentreOfGravity, ConstantResponsesAndBadInput) {
  cm::PointMatrix verts(4, 3), coils(3, 3);
  verts.setRandom();
  coils.setRandom();
  const CentreOfGravity c = centre_of_gravity(verts, coils, {1, 1, 1});
  EXPECT_TRUE(c.constant_responses);
  for (double v : c.map) EXPECT_EQ(v, 0.0);
  EXPECT_THROW(centre_of_gravity(verts, coils, {1, 2}), cm::InputError);
  EXPECT_THROW(centre_of_gravity(verts, coils, {1, -2, 3}), cm::InputError);
  EXPECT_NO_THROW(centre_of_gravity(verts, coils, {1, -2, 3}, ResponseKind::Threshold));
}

// Eq. 4.18 by hand: responders 50, 60, 70 % at (0,0,0), (10,0,0), (0,20,0); two non-responders
// coded 111 and 120 far away. y_max = 70 (largest responder threshold), weights 20, 10, 0:
// p = (20 (0,0,0) + 10 (10,0,0)) / 30 = (10/3, 0, 0). (With y_max taken over all sites, 120, the
// non-responder at 111 would pull the centre towards (100, 100, 0).)
TEST(CentreOfGravity, ThresholdEq418SumsOnlyOverResponders) {
  cm::PointMatrix coils(5, 3);
  coils << 0, 0, 0, 10, 0, 0, 0, 20, 0, 100, 100, 0, -50, 0, 0;
  cm::PointMatrix verts(2, 3);
  verts << 10.0 / 3, 0, 0, 50, 50, 50;
  const CentreOfGravity c = centre_of_gravity(verts, coils, {50, 60, 70, 111, 120}, ResponseKind::Threshold);
  EXPECT_NEAR(c.point.x(), 10.0 / 3, 1e-12);
  EXPECT_NEAR(c.point.y(), 0.0, 1e-12);
  EXPECT_NEAR(c.point.z(), 0.0, 1e-12);
  EXPECT_EQ(c.n_responders, 3);
  EXPECT_EQ(c.map[0], 0.0);
  // A lower no-response code makes the 70 % site a non-responder: y_max = 60, weights 10, 0.
  const CentreOfGravity d = centre_of_gravity(verts, coils, {50, 60, 70, 111, 120}, ResponseKind::Threshold, 65);
  EXPECT_NEAR(d.point.norm(), 0.0, 1e-12);
  EXPECT_EQ(d.n_responders, 2);
  // One responder only: every weight of Eq. 4.18 vanishes.
  EXPECT_TRUE(centre_of_gravity(verts, coils, {50, 111, 111, 111, 120}, ResponseKind::Threshold).constant_responses);
}

}  // namespace
