// The far field of coaxial ring groups (kernels/ring_multipole.h) against the closed form of each ring
// (ring_field.h, itself checked against polygons of exact segments in test_ring_field.cpp), in double:
// at and beyond the far threshold (1.5 x the largest radius), on the axis, in the plane, with mixed
// weights and a tilted axis; nearer points take the closed forms unchanged.
#include <gtest/gtest.h>

#include <random>

#include "cm_vec_eigen.h"
#include "field/internal/packed_coil.h"
#include "ring_multipole.h"

namespace {

using namespace test_field;
using namespace cm;

// Group 0: nine windings (radii 26..44 mm, as the MagStim-70 wing); group 1: a tilted axis with mixed
// weights; group 2: a single ring. Rings of groups 0 and 1 are interleaved in the coil.
coil::Coil three_groups() {
  coil::Coil c;
  const Vec tilted = Vec(0.3, 0.2, 0.93).normalized();
  for (int t = 0; t < 9; ++t) {
    c.rings.push_back({{-45, 0, 0}, {0, 0, 1}, 26 + 2.25 * t, 1.0});
    if (t < 4) c.rings.push_back({{45, 10, -3}, tilted, 12.0 + 5 * t, t % 2 ? -0.5 : 2.0});
  }
  c.rings.push_back({{0, 0, 20}, {1, 0, 0}, 7.0, 3.0});
  return c;
}

struct Group {
  Vec c, n;
  double amax;
  std::vector<std::pair<double, double>> rings;  // radius, weight
};

Group group(const field::PackedRingGroups<double>& p, int g) {
  const double* r = &p.groups[CM_GROUP_STRIDE * g];
  Group out{{r[0], r[1], r[2]}, {r[3], r[4], r[5]}, r[CM_GROUP_AMAX], {}};
  for (int k = 0; k < static_cast<int>(r[CM_GROUP_COUNT]); ++k) {
    const double* e = &p.rings[CM_ELEMENT_STRIDE * (static_cast<int>(r[CM_GROUP_FIRST]) + k)];
    out.rings.push_back({e[CM_RING_RADIUS], e[CM_RING_W]});
  }
  return out;
}

// The closed forms of the group's rings, and the sum of their magnitudes (the scale of the comparison).
std::pair<Vec, double> direct(const Group& g, const Vec& r) {
  Vec A = Vec::Zero();
  double scale = 0;
  for (auto [a, w] : g.rings) {
    Vec Ak = to_eigen(cm_ring_A(to_cm(r), to_cm(g.c), to_cm(g.n), a, w));
    A += Ak;
    scale += Ak.norm();
  }
  return {A, scale};
}

Vec far_sum(const field::PackedRingGroups<double>& p, int g, const Vec& r) {
  const Group G = group(p, g);
  const Vec d = r - G.c;
  return to_eigen(
      cm_ring_group_far_A(&p.groups[CM_GROUP_STRIDE * g], to_cm(d), to_cm(G.n), d.dot(G.n), d.squaredNorm()));
}

}  // namespace

TEST(RingMultipole, GroupsCoaxialRings) {
  const coil::Coil c = three_groups();
  const auto p = field::pack_ring_groups<double>(c);
  ASSERT_EQ(p.n_groups, 3);
  const Group g0 = group(p, 0), g1 = group(p, 1), g2 = group(p, 2);
  EXPECT_EQ(g0.rings.size(), 9u);
  EXPECT_EQ(g1.rings.size(), 4u);
  EXPECT_EQ(g2.rings.size(), 1u);
  EXPECT_EQ(g0.amax, 44.0);
  EXPECT_EQ(g1.amax, 27.0);
  EXPECT_EQ(g1.rings[1], std::make_pair(17.0, -0.5));  // coil order within the group
  EXPECT_NEAR(g1.n.norm(), 1.0, 1e-15);
}

TEST(RingMultipole, EqualsTheClosedFormsBeyondThreshold) {
  const auto p = field::pack_ring_groups<double>(three_groups());
  std::mt19937_64 rng(17);
  std::normal_distribution<double> N(0, 1);
  std::uniform_real_distribution<double> U(0, 1);
  double worst = 0;
  int checked = 0;
  for (int g = 0; g < p.n_groups; ++g) {
    const Group G = group(p, g);
    for (int i = 0; i < 400; ++i) {
      Vec dir(N(rng), N(rng), N(rng));
      if (i % 8 == 0) dir = (i % 16 ? 1.0 : -1.0) * G.n;             // on the axis: rho = 0
      if (i % 8 == 1) dir = G.n.cross(Vec(N(rng), N(rng), N(rng)));  // in the loop plane
      dir.normalize();
      // From just beyond the threshold (the slowest convergence) to 10 x a_max.
      const double dist = G.amax * (i % 4 == 2 ? CM_RING_FAR_RATIO * (1 + 1e-12) : CM_RING_FAR_RATIO + 8.5 * U(rng));
      const Vec r = G.c + dist * dir;
      auto [A, scale] = direct(G, r);
      const Vec Af = far_sum(p, g, r);
      if (scale == 0) {  // on the axis A vanishes: the multipole sum must give exactly zero too
        EXPECT_EQ(Af.norm(), 0.0);
        continue;
      }
      worst = std::max(worst, (Af - A).norm() / scale);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  // The closed forms' own double error reaches ~4e-14 at m ~ 0.3 (their AGM form, G and F1 by
  // differences); a 50-digit evaluation of two such points put the multipole sums within 2e-16.
  EXPECT_LE(worst, 1e-13);
}

TEST(RingMultipole, CoilSumUsesClosedFormsInsideThreshold) {
  // Inside 1.5 a_max the grouped sum is the closed forms in group order (bitwise: the same expressions);
  // beyond it, the multipole sums agree with the closed forms to working precision.
  const coil::Coil c = three_groups();
  const auto p = field::pack_ring_groups<double>(c);
  const auto all = field::pack_coil<double>(c);
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> U(-200, 200);
  int near = 0, far = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec r(U(rng), U(rng), U(rng));
    const Vec grouped =
        to_eigen(cm_coil_A_far_field(to_cm(r), all.segments.data(), 0, all.rings.data(), all.n_rings,
                                     all.dipoles.data(), 0, p.rings.data(), p.groups.data(), p.n_groups, 1));
    const Vec plain =
        to_eigen(cm_coil_A_far_field(to_cm(r), all.segments.data(), 0, all.rings.data(), all.n_rings,
                                     all.dipoles.data(), 0, p.rings.data(), p.groups.data(), p.n_groups, 0));
    Vec expected = Vec::Zero();
    double scale = 0;
    bool all_far = true, any_far = false;
    for (int g = 0; g < p.n_groups; ++g) {
      const Group G = group(p, g);
      for (auto [a, w] : G.rings) {  // one running sum in group order, as the kernel adds them
        const Vec Ak = to_eigen(cm_ring_A(to_cm(r), to_cm(G.c), to_cm(G.n), a, w));
        expected += Ak;
        scale += Ak.norm();
      }
      const bool is_far = (r - G.c).norm() >= CM_RING_FAR_RATIO * G.amax;
      all_far &= is_far;
      any_far |= is_far;
    }
    EXPECT_LE((plain - expected).norm(), 1e-15 * scale);
    if (!any_far) {
      EXPECT_EQ(grouped, expected);
      ++near;
    } else {
      EXPECT_LE((grouped - expected).norm(), 1e-13 * scale);
      far += all_far;
    }
  }
  EXPECT_GT(far, 50);
}
