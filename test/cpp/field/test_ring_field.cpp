// Circular loop closed forms vs polygons of exact segments, the on-axis formula, and the
// dipole limit.
#include <gtest/gtest.h>

#include <random>

#include "cm_vec_eigen.h"

#include "dipole_field.h"
#include "ring_field.h"
#include "segment_field.h"

namespace {

using namespace test_field;

// Field of an N-gon inscribed in the loop (centre 0, normal z, radius a).
std::pair<Vec, Vec> polygon_fields(const Vec& r, double a, int N) {
  Vec A = Vec::Zero(), B = Vec::Zero();
  for (int i = 0; i < N; ++i) {
    double t0 = 2 * M_PI * i / N, t1 = 2 * M_PI * (i + 1) / N;
    Vec p0(a * std::cos(t0), a * std::sin(t0), 0), p1(a * std::cos(t1), a * std::sin(t1), 0);
    A += to_eigen(cm_segment_A(to_cm(r), to_cm(p0), to_cm(p1), 1.0));
    B += to_eigen(cm_segment_B(to_cm(r), to_cm(p0), to_cm(p1), 1.0));
  }
  return {A, B};
}

std::pair<Vec, Vec> ring_fields(const Vec& r, double a) {
  cm_vec3 c = cm_v(0, 0, 0), n = cm_v(0, 0, 1);
  return {to_eigen(cm_ring_A(to_cm(r), c, n, a, 1.0)), to_eigen(cm_ring_B(to_cm(r), c, n, a, 1.0))};
}

double distance_to_circle(const Vec& r, double a) {
  double rho = std::hypot(r.x(), r.y());
  return std::hypot(rho - a, r.z());
}

}  // namespace

// A 4096-gon differs from the circle by O((pi/N)^2) ~ 6e-7 relative, and next to the wire by
// its sagitta a (1 - cos(pi/N)) over the distance. Richardson extrapolation of the 4096- and
// 8192-gon removes the 1/N^2 term; the plain 4096-gon is checked where its own error allows.
TEST(RingField, MatchesPolygonOfExactSegments) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-60, 60);
  const double radii[] = {2.5, 16.0, 44.0};
  int checked = 0;
  for (double a : radii) {
    for (int trial = 0; trial < 40; ++trial) {
      Vec r(U(rng), U(rng), U(rng) * 0.5);
      if (trial < 8) r = Vec(a + 1.0 + trial * 0.3, 0.1 * trial, (trial % 2 ? 1.0 : -0.5));  // near the wire
      double d = distance_to_circle(r, a);
      if (d < 1.0) continue;
      auto [A4, B4] = polygon_fields(r, a, 4096);
      auto [A8, B8] = polygon_fields(r, a, 8192);
      Vec Ax = (4 * A8 - A4) / 3, Bx = (4 * B8 - B4) / 3;
      auto [A, B] = ring_fields(r, a);
      EXPECT_LE((A - Ax).norm(), 1e-9 * Ax.norm()) << "a=" << a << " r=" << r.transpose();
      EXPECT_LE((B - Bx).norm(), 1e-9 * Bx.norm()) << "a=" << a << " r=" << r.transpose();
      // The plain 4096-gon, within the relative error its sagitta and 1/N^2 term allow.
      double polygon_error = 2.0 * (1 - std::cos(M_PI / 4096)) * a / d + 1e-6;
      EXPECT_LE((A - A4).norm(), polygon_error * A4.norm());
      EXPECT_LE((B - B4).norm(), polygon_error * B4.norm());
      if (a == 2.5) {
        EXPECT_LE((A - A4).norm(), 1e-6 * A4.norm());
        EXPECT_LE((B - B4).norm(), 1e-6 * B4.norm());
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(RingField, OnAxisFluxDensityIsTheTextbookFormula) {
  for (double a : {5.0, 30.0}) {
    for (double z : {-80.0, -3.0, 0.0, 0.5, 12.0, 250.0}) {
      auto [A, B] = ring_fields(Vec(0, 0, z), a);
      // mu0 I a^2 / (2 (a^2 + z^2)^(3/2)), lengths in mm -> factor 1e3.
      double expected = 4e-7 * M_PI * a * a / (2 * std::pow(a * a + z * z, 1.5)) * 1e3;
      EXPECT_NEAR(B.z(), expected, 1e-13 * expected);
      EXPECT_EQ(B.x(), 0.0);
      EXPECT_EQ(B.y(), 0.0);
      EXPECT_EQ(A.norm(), 0.0);
    }
  }
}

TEST(RingField, NearAxisHasNoCancellation) {
  // 1e-9 mm off the axis A is linear in rho: A_phi = mu0 I a^2 rho / (4 (a^2 + z^2)^(3/2)).
  double a = 20, z = 7, rho = 1e-9;
  auto [A, B] = ring_fields(Vec(rho, 0, z), a);
  double expected = 4e-7 * M_PI * a * a * rho / (4 * std::pow(a * a + z * z, 1.5));
  EXPECT_NEAR(A.y(), expected, 1e-12 * expected);
}

TEST(RingField, FarFieldIsTheDipoleOfTheSameMoment) {
  // m = I pi a^2 n (A*m^2 with a in m). At 200 radii the loop is a dipole to ~(a/r)^2 = 2.5e-5.
  double a = 1.0;
  Vec m(0, 0, M_PI * (a * 1e-3) * (a * 1e-3));
  std::mt19937_64 rng(5);
  std::normal_distribution<double> N(0, 1);
  for (int i = 0; i < 50; ++i) {
    Vec dir(N(rng), N(rng), N(rng));
    Vec r = 200.0 * a * dir.normalized();
    auto [A, B] = ring_fields(r, a);
    Vec Ad = to_eigen(cm_dipole_A(to_cm(r), cm_v(0, 0, 0), to_cm(m)));
    Vec Bd = to_eigen(cm_dipole_B(to_cm(r), cm_v(0, 0, 0), to_cm(m)));
    EXPECT_LE((A - Ad).norm(), 1e-4 * Ad.norm());
    EXPECT_LE((B - Bd).norm(), 1e-4 * Bd.norm());
  }
}

TEST(RingField, OnTheWireIsFiniteZero) {
  auto [A, B] = ring_fields(Vec(10, 0, 0), 10.0);
  EXPECT_EQ(A.norm(), 0.0);
  EXPECT_EQ(B.norm(), 0.0);
  auto [A2, B2] = ring_fields(Vec(10 + 1e-5, 0, 0), 10.0);
  EXPECT_TRUE(A2.allFinite() && B2.allFinite());
}

TEST(DipoleField, FactorIsATenthOfTheInverseCubeAndZeroAtTheDipole) {
  // cm_dipole_A_factor(|d|^2) = 0.1 / |d|^3 (1/mm^3), exactly 0 closer than CM_WIRE_EPS_MM.
  for (double d : {1e-5, 0.3, 2.0, 75.0})
    EXPECT_NEAR(cm_dipole_A_factor(d * d), 0.1 / (d * d * d), 1e-15 / (d * d * d));
  EXPECT_EQ(cm_dipole_A_factor(0.0), 0.0);
  EXPECT_EQ(cm_dipole_A_factor(0.5e-12), 0.0);
}
