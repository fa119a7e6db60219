// Exact segment integrals vs adaptive Gauss-Kronrod quadrature of the Biot-Savart integrals.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <random>

#include "cm_vec_eigen.h"

#include "field/internal/packed_coil.h"
#include "segment_field.h"

namespace {

using namespace test_field;

// A = 1e-7 w \int_0^L u / |r - (a + s u)| ds  [T*m], B = 1e-4 w \int u x (r - l) / |r - l|^3 ds [T]
// (lengths in mm); integrated component-wise, split at the foot of the perpendicular.
std::pair<Vec, Vec> quadrature_fields(const Vec& r, const Vec& a, const Vec& b, double w) {
  using boost::math::quadrature::gauss_kronrod;
  const double L = (b - a).norm();
  const Vec u = (b - a) / L;
  double foot = std::clamp((r - a).dot(u), 0.0, L);
  Vec A = Vec::Zero(), B = Vec::Zero();
  for (int k = 0; k < 3; ++k) {
    auto fa = [&](double s) { return u[k] / (r - (a + s * u)).norm(); };
    auto fb = [&](double s) {
      Vec d = r - (a + s * u);
      return u.cross(d)[k] / std::pow(d.norm(), 3);
    };
    for (auto [lo, hi] : {std::pair{0.0, foot}, std::pair{foot, L}}) {
      if (hi - lo <= 0) continue;
      A[k] += gauss_kronrod<double, 61>::integrate(fa, lo, hi, 12, 1e-13);
      B[k] += gauss_kronrod<double, 61>::integrate(fb, lo, hi, 12, 1e-13);
    }
  }
  return {1e-7 * w * A, 1e-4 * w * B};
}

}  // namespace

TEST(SegmentField, MatchesAdaptiveQuadratureTo1e9) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-40, 40);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Vec a(U(rng), U(rng), U(rng)), b(U(rng), U(rng), U(rng)), r(U(rng), U(rng), U(rng));
    // Distance from the segment >= 0.5 mm so quadrature itself is reliable.
    const double L = (b - a).norm();
    const Vec u = (b - a) / L;
    Vec foot = a + std::clamp((r - a).dot(u), 0.0, L) * u;
    if ((r - foot).norm() < 0.5) continue;
    double w = 0.5 + trial % 3;
    auto [Aq, Bq] = quadrature_fields(r, a, b, w);
    Vec A = to_eigen(cm_segment_A(to_cm(r), to_cm(a), to_cm(b), w));
    Vec B = to_eigen(cm_segment_B(to_cm(r), to_cm(a), to_cm(b), w));
    EXPECT_LE((A - Aq).norm(), 1e-9 * Aq.norm()) << "trial " << trial;
    EXPECT_LE((B - Bq).norm(), 1e-9 * Bq.norm()) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 250);
}

TEST(SegmentField, InfiniteWireLimitAndRightHandRule) {
  // 2 km wire along x, point 10 mm above it on +y: B = mu0 I / (2 pi rho) along +z.
  Vec a(-1e6, 0, 0), b(1e6, 0, 0), r(0, 10, 0);
  Vec B = to_eigen(cm_segment_B(to_cm(r), to_cm(a), to_cm(b), 1.0));
  double expected = 2e-7 / 0.010;
  EXPECT_NEAR(B.z(), expected, 1e-9 * expected);
  EXPECT_NEAR(B.x(), 0.0, 1e-15);
  EXPECT_NEAR(B.y(), 0.0, 1e-15);
}

TEST(SegmentField, StaysAccurateNextToALongWire) {
  // 1 um from the middle of a 200 mm wire: A = 1e-7 * 2 asinh(L / (2 rho)), no cancellation.
  Vec a(-100, 0, 0), b(100, 0, 0), r(0, 1e-3, 0);
  Vec A = to_eigen(cm_segment_A(to_cm(r), to_cm(a), to_cm(b), 1.0));
  double expected = 1e-7 * 2.0 * std::asinh(100.0 / 1e-3);
  EXPECT_NEAR(A.x(), expected, 1e-13 * expected);
}

TEST(SegmentField, OnTheWireIsFiniteZero) {
  Vec a(0, 0, 0), b(10, 0, 0);
  for (Vec r : {Vec(5, 0, 0), Vec(0, 0, 0), Vec(10, 0, 0), Vec(5, 1e-8, 0)}) {
    Vec A = to_eigen(cm_segment_A(to_cm(r), to_cm(a), to_cm(b), 1.0));
    Vec B = to_eigen(cm_segment_B(to_cm(r), to_cm(a), to_cm(b), 1.0));
    EXPECT_TRUE(A.allFinite() && B.allFinite());
    EXPECT_EQ(A.norm(), 0.0);
    EXPECT_EQ(B.norm(), 0.0);
  }
  // On the axis beyond the end the field is regular: B = 0 exactly, A finite.
  Vec r(20, 0, 0);
  Vec B = to_eigen(cm_segment_B(to_cm(r), to_cm(a), to_cm(b), 1.0));
  Vec A = to_eigen(cm_segment_A(to_cm(r), to_cm(a), to_cm(b), 1.0));
  EXPECT_EQ(B.norm(), 0.0);
  EXPECT_NEAR(A.x(), 1e-7 * std::log(20.0 / 10.0), 1e-20);
}

TEST(SegmentField, FarSeriesIsTheLogarithmToItsTruncationBound) {
  // cm_segment_far_log_ratio_per_length vs ln((R1 + R2 + L) / (R1 + R2 - L)) / L as a log1p in
  // double: below s^8 / 9 relative (< 5e-8 for s < 0.16), and that bound is attained (the
  // omitted s^9 term is what is measured, so a wrong coefficient would show).
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> U(-1, 1), S(1e-3, 0.16);
  int near_bound = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec a(U(rng), U(rng), U(rng)), b = a + 3.0 * Vec(U(rng), U(rng), U(rng));
    const double L = (b - a).norm(), s_target = S(rng);
    // A point on the ellipsoid R1 + R2 = L / s_target about a random direction from the midpoint.
    const Vec mid = 0.5 * (a + b), dir = Vec(U(rng), U(rng), U(rng)).normalized();
    double lo = 0, hi = 1e4;
    for (int it = 0; it < 200; ++it) {
      const double m = 0.5 * (lo + hi), sum = (mid + m * dir - a).norm() + (mid + m * dir - b).norm();
      (sum * s_target < L ? lo : hi) = m;
    }
    const Vec r = mid + lo * dir;
    const double R1 = (r - a).norm(), R2 = (r - b).norm(), s = L / (R1 + R2);
    const double expected = std::log1p(2 * L / (R1 + R2 - L)) / L;
    const cm_segment_far_log got = cm_segment_far_log_ratio_per_length(R1, R2, L);
    ASSERT_TRUE(got.far) << "s = " << s;
    const double rel = std::abs(got.per_length - expected) / expected, bound = std::pow(s, 8) / 9;
    EXPECT_LE(rel, 1.05 * bound + 1e-15) << "s = " << s;
    EXPECT_LE(rel, 5e-8);
    if (s > 0.15) {
      EXPECT_GE(rel, 0.95 * bound) << "s = " << s;
      ++near_bound;
    }
  }
  EXPECT_GT(near_bound, 50);
  // Not far: s >= 0.16, on the wire (R1 + R2 = L), and NaN (a degenerate segment at the point).
  EXPECT_FALSE(cm_segment_far_log_ratio_per_length(3.0, 3.25, 1.0).far);  // s = 0.16
  EXPECT_TRUE(cm_segment_far_log_ratio_per_length(3.0, 3.3, 1.0).far);    // s = 0.1587
  EXPECT_FALSE(cm_segment_far_log_ratio_per_length(0.4, 0.6, 1.0).far);
  EXPECT_FALSE(cm_segment_far_log_ratio_per_length(0.0, 0.0, 0.0).far);
}

TEST(SegmentField, FarFormTimesThePackedFactorIsTheSegmentsPotential) {
  // A = f * ln(...) / L with f = 1e-7 w (b - a) (CM_SEG_FX, as pack_coil packs it): the device's far
  // form of cm_segment_A, checked in double at points with s < 0.16.
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> U(-2, 2), Far(30, 60);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec a(U(rng), U(rng), U(rng)), b(U(rng), U(rng), U(rng));
    const Vec r = Vec(U(rng), U(rng), U(rng)).normalized() * Far(rng);
    const double w = 0.5 + trial % 3, L = (b - a).norm();
    const double R1 = (r - a).norm(), R2 = (r - b).norm();
    const cm_segment_far_log t = cm_segment_far_log_ratio_per_length(R1, R2, L);
    ASSERT_TRUE(t.far);
    const Vec A = to_eigen(cm_segment_A(to_cm(r), to_cm(a), to_cm(b), w));
    EXPECT_LE((1e-7 * w * (b - a) * t.per_length - A).norm(), 5e-8 * A.norm()) << "trial " << trial;
  }
}

TEST(SegmentField, PackedSegmentsCarryTheirFactorAndPolylineRuns) {
  // Two closed polygons of 4 and 3 segments, then a lone segment: runs count the segments from each one
  // to the end of its polyline; f = 1e-7 w (b - a).
  cm::coil::Coil c;
  const std::vector<Vec> square{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, triangle{{5, 0, 0}, {6, 0, 0}, {5, 1, 0}};
  for (const auto* poly : {&square, &triangle})
    for (size_t i = 0; i < poly->size(); ++i) c.segments.push_back({(*poly)[i], (*poly)[(i + 1) % poly->size()], 2.0});
  c.segments.push_back({{9, 0, 0}, {9, 0, 4}, 0.5});
  const auto p = cm::field::pack_coil<double>(c);
  ASSERT_EQ(p.n_segments, 8);
  const std::vector<double> runs{4, 3, 2, 1, 3, 2, 1, 1};
  for (int i = 0; i < p.n_segments; ++i) {
    const double* e = &p.segments[CM_SEG_STRIDE * i];
    EXPECT_EQ(e[CM_SEG_RUN], runs[i]) << "segment " << i;
    const Vec f = 1e-7 * c.segments[i].weight * (c.segments[i].b - c.segments[i].a);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(e[CM_SEG_FX + k], f[k]) << "segment " << i;
    EXPECT_EQ(e[CM_SEG_L], (c.segments[i].b - c.segments[i].a).norm());
  }
}
