// HeadSurface against independent references: ray hits vs the closed-form ray-sphere intersection on
// an icosphere (tolerance: the mesh's largest deviation from the sphere over the cosine of incidence)
// and vs the hit triangle's plane; closest points vs brute force over all triangles with an
// independent triangle routine (projection + edge clamping) at 1e-9 mm; normals and signed distance
// vs the sphere.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/input_error.h"
#include "headsurface/head_surface.h"
#include "io/io_fixtures.h"
#include "io/write_mesh.h"
#include "meshquery/triangle_closest_point.h"
#include "support/temp_files.h"

namespace cm::headsurface {
namespace {

// Independent reference: closest point of a triangle as the plane projection when inside, else the
// nearest of the three edge-segment projections.
Eigen::Vector3d reference_triangle_point(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                         const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d q = p - n.dot(p - a) * n;
  const bool in =
      n.dot((b - a).cross(q - a)) >= 0 && n.dot((c - b).cross(q - b)) >= 0 && n.dot((a - c).cross(q - c)) >= 0;
  if (in) return q;
  auto seg = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    const double t = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
    return Eigen::Vector3d(u + t * (v - u));
  };
  Eigen::Vector3d best = seg(a, b);
  for (const auto& s : {seg(b, c), seg(c, a)})
    if ((s - p).norm() < (best - p).norm()) best = s;
  return best;
}

Eigen::Vector3d V(const TriangleMesh& m, int f, int k) { return m.vertices.row(m.faces(f, k)).transpose(); }

// Largest distance between the icosphere mesh and its sphere: R minus the smallest face-plane distance.
double mesh_deviation(const TriangleMesh& m, double R) {
  double dmin = R;
  for (long f = 0; f < m.faces.rows(); ++f) {
    const Eigen::Vector3d a = V(m, f, 0), n = (V(m, f, 1) - a).cross(V(m, f, 2) - a).normalized();
    dmin = std::min(dmin, std::abs(n.dot(a)));
  }
  return R - dmin;
}

TEST(HeadSurface, RayHitsMatchClosedFormSphere) {
  const double R = 90;
  const TriangleMesh mesh = test::icosphere(5, R);
  const HeadSurface s(mesh);
  const double dev = mesh_deviation(mesh, R);
  EXPECT_LT(dev, 0.1);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  PointMatrix O(64, 3), D(64, 3);
  for (int i = 0; i < 64; ++i) {
    Eigen::Vector3d o(u(rng), u(rng), u(rng));
    o = o.normalized() * 250;
    const Eigen::Vector3d aim = 0.5 * R * Eigen::Vector3d(u(rng), u(rng), u(rng)) / std::sqrt(3.0);
    O.row(i) = o.transpose();
    D.row(i) = (aim - o).normalized().transpose();
  }
  const auto batch = s.ray_cast(O, D).hits;
  for (int i = 0; i < 64; ++i) {
    const Eigen::Vector3d o = O.row(i).transpose(), d = D.row(i).transpose();
    // |o + t d|^2 = R^2, nearer root.
    const double b = o.dot(d), c = o.squaredNorm() - R * R;
    const double t = -b - std::sqrt(b * b - c);
    const Eigen::Vector3d x = o + t * d;
    const double cos_inc = std::abs(d.dot(x.normalized()));
    const RayHit h = s.ray_cast(o, d);
    ASSERT_TRUE(h.hit);
    EXPECT_NEAR(h.distance_mm, t, dev / cos_inc + 1e-9) << i;
    EXPECT_GE(h.distance_mm, t - 1e-9);  // the mesh lies inside the sphere
    // Exact on the hit triangle's plane, and the hit lies in that triangle (float search tolerance).
    const Eigen::Vector3d a = V(mesh, h.face, 0),
                          n = (V(mesh, h.face, 1) - a).cross(V(mesh, h.face, 2) - a).normalized();
    EXPECT_NEAR(n.dot(h.point - a), 0, 1e-9);
    EXPECT_LT((reference_triangle_point(h.point, a, V(mesh, h.face, 1), V(mesh, h.face, 2)) - h.point).norm(), 1e-3);
    // The batch (rtcIntersect16) path gives the same hits.
    ASSERT_TRUE(batch[i].hit);
    EXPECT_EQ(batch[i].face, h.face);
    EXPECT_NEAR(batch[i].distance_mm, h.distance_mm, 1e-12);
  }
  EXPECT_FALSE(s.ray_cast(Eigen::Vector3d(0, 0, 200), Eigen::Vector3d(1, 0, 0)).hit);
  EXPECT_FALSE(s.ray_cast(Eigen::Vector3d(0, 0, 200), Eigen::Vector3d(0, 0, 1)).hit);
}

TEST(HeadSurface, RaysThroughVerticesAndEdgesDoNotSlipThrough) {
  // Watertightness: rays aimed exactly at vertices and edge midpoints from outside along the radial
  // direction hit the near side (the closed form: distance 200 - |target|).
  const TriangleMesh mesh = test::icosphere(5, 90);
  const HeadSurface s(mesh);
  for (long f = 0; f < mesh.faces.rows(); f += 7) {
    for (const Eigen::Vector3d& x :
         {Eigen::Vector3d(V(mesh, f, 0)), Eigen::Vector3d((V(mesh, f, 0) + V(mesh, f, 1)) / 2)}) {
      const Eigen::Vector3d d = -x.normalized(), o = x - 200 * d;
      const RayHit h = s.ray_cast(o, d);
      ASSERT_TRUE(h.hit) << f;
      EXPECT_NEAR(h.distance_mm, 200, 1e-9) << f;
    }
  }
}

TEST(HeadSurface, ClosestPointsMatchBruteForce) {
  TriangleMesh mesh = test::icosphere(3, 80);
  for (long i = 0; i < mesh.vertices.rows(); ++i) mesh.vertices(i, 2) *= 1.3;  // ellipsoid
  const HeadSurface s(mesh);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-160, 160);
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    double best = 1e300;
    Eigen::Vector3d bp = Eigen::Vector3d::Zero();  // set by the first face (best starts at 1e300)
    for (long f = 0; f < mesh.faces.rows(); ++f) {
      const Eigen::Vector3d q = reference_triangle_point(p, V(mesh, f, 0), V(mesh, f, 1), V(mesh, f, 2));
      if ((q - p).norm() < best) best = (q - p).norm(), bp = q;
    }
    const ClosestPoint c = s.closest_point(p);
    EXPECT_NEAR(c.distance_mm, best, 1e-9) << k;
    EXPECT_LT((c.point - bp).norm(), 1e-9) << k;
  }
}

TEST(HeadSurface, BatchedClosestPointsAndSignedDistancesAreThePerPointQueries) {
  const HeadSurface s(test::icosphere(3, 80));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-160, 160);
  PointMatrix P(40, 3);
  for (long i = 0; i < P.rows(); ++i) P.row(i) = Eigen::RowVector3d(u(rng), u(rng), u(rng));
  const ClosestPoints c = s.closest_points(P);
  const Eigen::VectorXd d = s.signed_distances(P);
  ASSERT_EQ(c.points.size(), size_t(P.rows()));
  ASSERT_EQ(d.size(), P.rows());
  for (long i = 0; i < P.rows(); ++i) {
    const Eigen::Vector3d p = P.row(i).transpose();
    const ClosestPoint one = s.closest_point(p);
    EXPECT_EQ(c.points[size_t(i)].face, one.face) << i;
    EXPECT_EQ(c.points[size_t(i)].point, one.point) << i;
    EXPECT_EQ(c.points[size_t(i)].distance_mm, one.distance_mm) << i;
    EXPECT_EQ(d(i), s.signed_distance(p)) << i;
    EXPECT_NEAR(std::abs(d(i)), one.distance_mm, 1e-12) << i;
  }
}

TEST(HeadSurface, LoadReadsTheMeshAndNamesAMissingFile) {
  const TriangleMesh mesh = test::icosphere(2, 80);
  const std::string path = test::temp_dir() + "/head.stl";
  io::write_mesh(path, mesh);
  const auto s = HeadSurface::load(path);
  ASSERT_EQ(s->mesh().faces.rows(), mesh.faces.rows());
  EXPECT_NEAR(s->signed_distance(Eigen::Vector3d::Zero()), HeadSurface(mesh).signed_distance(Eigen::Vector3d::Zero()),
              1e-4);  // STL stores float vertices
  try {
    HeadSurface::load(path + ".missing.stl");
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("head.stl.missing.stl"), std::string::npos) << e.what();
  }
}

TEST(HeadSurface, TriangleRoutineMatchesReferenceInAllRegions) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const Eigen::Vector3d p(3 * u(rng), 3 * u(rng), 3 * u(rng));
    const auto t = meshquery::closest_point_on_triangle(p, a, b, c);
    EXPECT_LT((t.point - reference_triangle_point(p, a, b, c)).norm(), 1e-9);
    EXPECT_LT((t.barycentric[0] * a + t.barycentric[1] * b + t.barycentric[2] * c - t.point).norm(), 1e-9);
  }
}

TEST(HeadSurface, FacesWithinRadiusMatchBruteForce) {
  const TriangleMesh mesh = test::icosphere(4, 85);
  const HeadSurface s(mesh);
  const Eigen::Vector3d p = Eigen::Vector3d(0.3, -0.5, 0.8).normalized() * 87;
  std::vector<int> ref;
  for (long f = 0; f < mesh.faces.rows(); ++f)
    if ((reference_triangle_point(p, V(mesh, f, 0), V(mesh, f, 1), V(mesh, f, 2)) - p).norm() <= 10) ref.push_back(f);
  EXPECT_EQ(s.faces_within(p, 10), ref);
  EXPECT_GT(ref.size(), 20u);
}

TEST(HeadSurface, NormalAndSignedDistanceOnSphere) {
  const double R = 90;
  const TriangleMesh mesh = test::icosphere(5, R);
  const HeadSurface s(mesh);
  const double dev = mesh_deviation(mesh, R);
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d dir = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d p = s.closest_point(R * dir).point;
    // Radial within 0.5 deg (measured: up to 0.45): the 10 mm neighbourhood of an icosphere with
    // 3 mm faces of unequal areas on a 90 mm sphere.
    EXPECT_GT(s.normal(p, 10).dot(p.normalized()), std::cos(0.5 * M_PI / 180)) << k;
    for (double h : {-30.0, -5.0, 5.0, 40.0}) {
      const double sd = s.signed_distance((R + h) * dir);
      EXPECT_NEAR(sd, h, dev + 1e-9) << k << " " << h;
    }
  }
  // Both sign paths: closest points at vertices (parity) and inside faces (face normal) agree with
  // the sphere and with parity.
  // Outside a convex mesh, radially above a vertex, the vertex is the closest point (distance h).
  for (long v = 0; v < mesh.vertices.rows(); v += 97) {
    const Eigen::Vector3d x = (1 + 15 / R) * mesh.vertices.row(v).transpose();
    EXPECT_FALSE(s.closest_point(x).in_face_interior);
    EXPECT_NEAR(s.signed_distance(x), 15, 1e-9);
    EXPECT_NEAR(s.signed_distance((1 - 20 / R) * mesh.vertices.row(v).transpose()), -20, dev + 1e-9);
  }
  std::uniform_real_distribution<double> u(-150, 150);
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    EXPECT_EQ(s.signed_distance(x) < 0, s.inside(x)) << k;
  }
  EXPECT_NEAR(s.centroid().norm(), 0, 1e-9);
  EXPECT_TRUE(s.inside(Eigen::Vector3d::Zero()));
}

TEST(HeadSurface, BadMeshIsAnInputError) {
  TriangleMesh m = test::icosphere(1, 10);
  m.faces(3, 1) = 10000;
  EXPECT_THROW({ const HeadSurface s(m, "bad.vtp"); }, cm::InputError);
}

}  // namespace
}  // namespace cm::headsurface
