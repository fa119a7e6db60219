// Parametric coils against closed forms: ring radii and layers, spiral arc length, wing
// separation and current sense, the inclination of angled wings measured from the output.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "coil/coil_info.h"
#include "coil/generators.h"
#include "coil_test_util.h"

namespace cm::coil {
namespace {

// Current direction of a ring at point p on it (counter-clockwise about the normal for weight > 0).
Eigen::Vector3d ring_current(const Ring& r, const Eigen::Vector3d& p) {
  return r.weight * r.normal.cross(p - r.centre).normalized();
}

// Twice the signed area of the segments projected on z = 0 (> 0: counter-clockwise about +z).
double signed_area2(const std::vector<Segment>& s) {
  double a = 0;
  for (const auto& e : s) a += e.weight * (e.a.x() * e.b.y() - e.b.x() * e.a.y());
  return a;
}

TEST(Generators, ConcentricLayersRadiiAndWireLength) {
  ConcentricParams p;
  p.layers = 3;
  p.turns = 7;
  p.inner_radius = 5;
  p.outer_radius = 32.5;
  p.layer_spacing = 6;
  Coil c = concentric_coil(p);
  ASSERT_EQ(c.rings.size(), 21u);
  std::set<double> z;
  for (size_t i = 0; i < c.rings.size(); ++i) {
    const Ring& r = c.rings[i];
    EXPECT_NEAR(r.radius, 5 + 27.5 * (i % 7) / 6.0, 1e-12);
    EXPECT_EQ(r.normal, Eigen::Vector3d(0, 0, 1));
    EXPECT_EQ(r.weight, 1.0);
    EXPECT_EQ(r.centre.head<2>(), Eigen::Vector2d(0, 0));
    z.insert(r.centre.z());
  }
  EXPECT_EQ(z, (std::set<double>{-12, -6, 0}));
  // 2 pi sum(r) per layer, sum(r) = turns * (inner + outer) / 2.
  EXPECT_NEAR(coil_info(c).wire_length, 3 * 2 * M_PI * 7 * (5 + 32.5) / 2, 1e-9);
}

// Arc length of r = a + b t from r0 to r1: integral of sqrt(r^2 + b^2) dr / b.
double archimedean_length(double r0, double r1, double turns) {
  double b = (r1 - r0) / (2 * M_PI * turns);
  auto F = [b](double r) {
    double s = std::sqrt(r * r + b * b);
    return 0.5 * (r * s + b * b * std::log(r + s));
  };
  return (F(r1) - F(r0)) / b;
}

TEST(Generators, SpiralMatchesTheArchimedeanArcLength) {
  SpiralParams p;
  p.turns = 10;
  p.inner_radius = 5;
  p.outer_radius = 25;
  const double exact = archimedean_length(5, 25, 10);
  for (int n : {64, 1024}) {
    p.points_per_turn = n;
    Coil c = spiral_coil(p);
    ASSERT_EQ(c.segments.size(), static_cast<size_t>(10 * n));
    EXPECT_NEAR(c.segments.front().a.norm(), 5, 1e-12);
    EXPECT_LT((c.segments.back().b - Eigen::Vector3d(25, 0, 0)).norm(), 1e-9);  // 10 whole turns end on +x
    for (size_t i = 1; i < c.segments.size(); ++i) ASSERT_EQ(c.segments[i].a, c.segments[i - 1].b);
    // Chords are shorter than the arc by about (2 pi / n)^2 / 24 relative.
    double rel = (exact - coil_info(c).wire_length) / exact;
    double bound = std::pow(2 * M_PI / n, 2) / 24;
    EXPECT_GT(rel, 0.5 * bound) << n;
    EXPECT_LT(rel, 1.1 * bound) << n;
    EXPECT_GT(signed_area2(c.segments), 0);  // counter-clockwise about +z
  }
}

TEST(Generators, Figure8WingsAreSeparatedAndCurrentsAddAtTheCentre) {
  Figure8Params p;
  p.turns = 9;
  p.inner_radius = 26;
  p.outer_radius = 44;
  p.separation = 90;
  Coil c = figure8_coil(p);
  ASSERT_EQ(c.rings.size(), 18u);
  int left = 0, right = 0;
  for (const Ring& r : c.rings) {
    ASSERT_NEAR(std::abs(r.centre.x()), 45, 1e-12);
    double side = r.centre.x() > 0 ? 1 : -1;
    (side > 0 ? right : left)++;
    // Point of the ring nearest the coil centre: the current there runs along -y in both wings.
    Eigen::Vector3d inner = r.centre - side * Eigen::Vector3d(r.radius, 0, 0);
    EXPECT_LT((ring_current(r, inner) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
  }
  EXPECT_EQ(left, 9);
  EXPECT_EQ(right, 9);
  EXPECT_NEAR(coil_info(c).wire_length, 2 * 2 * M_PI * 9 * (26 + 44) / 2, 1e-9);

  // Spiral wings: mirror images, opposite sense.
  p.wing = "spiral";
  Coil s = figure8_coil(p);
  size_t half = s.segments.size() / 2;
  std::vector<Segment> l(s.segments.begin(), s.segments.begin() + half), r(s.segments.begin() + half, s.segments.end());
  EXPECT_LT(signed_area2(l), 0);
  EXPECT_GT(signed_area2(r), 0);
  for (size_t i = 0; i < half; ++i) {
    EXPECT_EQ(l[i].a, Eigen::Vector3d(-r[i].a.x(), r[i].a.y(), r[i].a.z()));
    EXPECT_GT(r[i].a.x(), 45 - 44 - 1e-9);
  }
}

TEST(Generators, AngledFigure8InclinationMeasuredFromThePoints) {
  AngledFigure8Params p;
  p.turns = 10;
  p.inner_radius = 5;
  p.outer_radius = 25;
  p.separation = 50;
  p.inclination = 14.5;
  p.points_per_turn = 64;
  Coil c = angled_figure8_coil(p);
  const double a = 14.5 * M_PI / 180;
  size_t outer = 0, on_fold = 0;
  double min_z = 0, max_x = 0;
  for (const Segment& s : c.segments) {
    for (const Eigen::Vector3d& q : {s.a, s.b}) {
      double d = std::abs(q.x()) - 25;
      min_z = std::min(min_z, q.z());
      max_x = std::max(max_x, q.x());
      if (std::abs(d) < 1e-12) ++on_fold;
      if (d > 1e-9) {
        ++outer;
        ASSERT_NEAR(std::atan2(-q.z(), d), a, 1e-12) << q.transpose();
      } else {
        ASSERT_EQ(q.z(), 0.0) << q.transpose();
      }
    }
    // No segment crosses the fold line.
    ASSERT_FALSE((std::abs(s.a.x()) - 25) * (std::abs(s.b.x()) - 25) < -1e-18);
  }
  EXPECT_GT(outer, 500u);
  EXPECT_GT(on_fold, 0u);
  EXPECT_NEAR(min_z, -25 * std::sin(a), 1e-12);  // the outermost point of the largest winding
  EXPECT_NEAR(max_x, 25 + 25 * std::cos(a), 1e-12);
  // The fold is an isometry: total length = 2 wings x sum over windings of the 64-gon perimeter.
  double expected = 0;
  for (int i = 0; i < 10; ++i) expected += 2 * 64 * (5 + 20.0 * i / 9) * std::sin(M_PI / 64);
  EXPECT_NEAR(coil_info(c).wire_length, 2 * expected, 1e-9);
  // Closed windings: every segment end is some segment's start.
  EXPECT_NEAR(std::abs(signed_area2(c.segments)), 0, 1e-6);  // the two wings cancel
}

TEST(Generators, BadParametersAreInputErrors) {
  ConcentricParams c;
  c.turns = 0;
  test::expect_input_error([&] { concentric_coil(c); }, {"turns"});
  SpiralParams s;
  s.inner_radius = 30;
  test::expect_input_error([&] { spiral_coil(s); }, {"inner_radius <= outer_radius"});
  Figure8Params f;
  f.wing = "hexagon";
  test::expect_input_error([&] { figure8_coil(f); }, {"wing", "hexagon"});
  f.wing = "rings";
  f.turns = 2.5;
  test::expect_input_error([&] { figure8_coil(f); }, {"whole number"});
  AngledFigure8Params a;
  a.inclination = 95;
  test::expect_input_error([&] { angled_figure8_coil(a); }, {"inclination"});
}

TEST(Generators, LabelsAreOverriddenWhereGiven) {
  const Coil c = concentric_coil({});
  const Coil same = labelled(c, std::nullopt, std::nullopt, std::nullopt);
  EXPECT_EQ(same.name, c.name);
  EXPECT_EQ(same.source, c.source);
  EXPECT_FALSE(same.didt_max);
  const Coil named = labelled(c, "mine", "data sheet", 1.5e8);
  EXPECT_EQ(named.name, "mine");
  EXPECT_EQ(named.source, "data sheet");
  EXPECT_EQ(named.didt_max, 1.5e8);
  EXPECT_EQ(named.rings.size(), c.rings.size());
  test::expect_input_error([&] { labelled(c, std::nullopt, std::nullopt, 0.0, "--didt-max"); },
                           {"--didt-max must be a positive dI/dt in A/s"});
  test::expect_input_error([&] { labelled(c, std::nullopt, std::nullopt, std::nan("")); }, {"didt_max"});
}

TEST(Generators, MirrorReversesTheCirculation) {
  Coil c;
  c.rings.push_back({{3, 1, 2}, Eigen::Vector3d(0.6, 0.0, 0.8), 2.0, 1.0});
  Coil m = mirrored_x(c);
  EXPECT_EQ(m.rings[0].centre, Eigen::Vector3d(-3, 1, 2));
  // Mirror a point of the ring and its current; the mirrored ring's current there must match.
  Eigen::Vector3d u = Eigen::Vector3d(0.8, 0, -0.6) * 2.0;  // in the ring plane
  Eigen::Vector3d p = c.rings[0].centre + u, j = ring_current(c.rings[0], p);
  Eigen::Vector3d pm(-p.x(), p.y(), p.z()), jm(-j.x(), j.y(), j.z());
  EXPECT_LT((ring_current(m.rings[0], pm) - jm).norm(), 1e-12);
}

}  // namespace
}  // namespace cm::coil
