// Head-model tests: Otsu vs brute force on raw values, the MRI path on a synthetic NIfTI head
// (ellipsoid + noise + a small separate blob), the points path on a synthetic head surface, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <set>
#include <tuple>

#include "core/input_error.h"
#include "headmodel/head_from_mri.h"
#include "headmodel/head_from_points.h"
#include "headmodel/otsu_threshold.h"
#include "headmodel/surface_cleanup.h"
#include "io/nifti_file.h"
#include "io/per_vertex_normals.h"
#include "registration/simulate_digitization.h"
#include "registration/surface_closest_point.h"
#include "registration/synthetic_head.h"
#include "support/meshes.h"

namespace cm::headmodel {
namespace {

std::string temp(const std::string& name) { return ::testing::TempDir() + "/cm_headmodel_" + name; }

// Between-class variance from the raw values (no histogram), maximised over the same bin edges.
double brute_force_otsu(const std::vector<double>& v, int bins) {
  const double lo = *std::min_element(v.begin(), v.end()), hi = *std::max_element(v.begin(), v.end());
  double best = -1, best_t = lo;
  for (int b = 1; b < bins; ++b) {
    const double t = lo + b * (hi - lo) / bins;
    double n0 = 0, n1 = 0, s0 = 0, s1 = 0;
    for (double x : v) (x < t ? (n0 += 1, s0 += x) : (n1 += 1, s1 += x));
    if (n0 == 0 || n1 == 0) continue;
    const double d = s0 / n0 - s1 / n1, between = n0 * n1 * d * d;
    if (between > best) best = between, best_t = t;
  }
  return best_t;
}

TEST(Otsu, MatchesBruteForceWithinOneBin) {
  std::mt19937_64 rng(1);
  for (auto [m0, s0, m1, s1] : {std::array<double, 4>{20, 5, 100, 15}, {0, 1, 3, 1}, {-50, 20, 80, 5}}) {
    std::vector<double> v;
    std::normal_distribution<double> a(m0, s0), b(m1, s1);
    for (int i = 0; i < 2000; ++i) v.push_back(a(rng));
    for (int i = 0; i < 3000; ++i) v.push_back(b(rng));
    const double width = (*std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end())) / 256;
    EXPECT_NEAR(otsu_threshold(v, 256), brute_force_otsu(v, 256), 1.0001 * width);
  }
  const double t = otsu_threshold({0, 0, 0, 10, 10});
  EXPECT_GT(t, 0);
  EXPECT_LE(t, 10);
  EXPECT_THROW(otsu_threshold({3, 3, 3}), InputError);
}

// Ellipsoid semi-axes a (mm) about c; signed distance to first order: (F - 1) / |grad F|.
const Eigen::Vector3d kAxes(60, 75, 70), kCentre(5, -10, 20);
double ellipsoid_distance(const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = (p - kCentre).cwiseQuotient(kAxes);
  const double F = q.norm();
  const Eigen::Vector3d grad = q.cwiseQuotient(kAxes) / F;
  return (F - 1) / grad.norm();
}

std::string write_synthetic_mri(const std::string& name, double spacing) {
  const Eigen::Vector3d lo = kCentre - Eigen::Vector3d(70, 85, 80), hi = kCentre + Eigen::Vector3d(100, 85, 80);
  const std::array<int, 3> dims = {int((hi - lo).x() / spacing) + 1, int((hi - lo).y() / spacing) + 1,
                                   int((hi - lo).z() / spacing) + 1};
  const Eigen::Vector3d blob = kCentre + Eigen::Vector3d(85, 0, 0);  // radius 6 mm, 19 mm off the head
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0, 12);
  std::vector<double> v(size_t(dims[0]) * dims[1] * dims[2]);
  size_t n = 0;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const Eigen::Vector3d p = lo + spacing * Eigen::Vector3d(i, j, k);
        const bool tissue = ellipsoid_distance(p) < 0 || (p - blob).norm() < 6;
        v[n++] = (tissue ? 100 : 10) + noise(rng);
      }
  const std::string path = temp(name);
  io::write_nifti(path, v, {lo.x(), lo.y(), lo.z()}, {spacing, spacing, spacing}, dims);
  return path;
}

TEST(HeadFromMri, RecoversEllipsoidWithinOneVoxelAndDropsTheBlob) {
  const double spacing = 2.0;
  const std::string path = write_synthetic_mri("head.nii.gz", spacing);
  const MriHead h = head_from_mri(path);
  EXPECT_EQ(h.frame, "sform");
  EXPECT_GT(h.threshold, 30);
  EXPECT_LT(h.threshold, 80);
  EXPECT_GE(h.regions, 2);  // head and blob (noise specks are removed by the median filter)
  double sum = 0, mx = 0;
  int outward = 0;
  for (Eigen::Index i = 0; i < h.mesh.vertices.rows(); ++i) {
    const Eigen::Vector3d p = h.mesh.vertices.row(i).transpose();
    const double d = std::abs(ellipsoid_distance(p));
    sum += d, mx = std::max(mx, d);
    outward += h.mesh.normals.row(i).dot((p - kCentre).transpose()) > 0;
  }
  EXPECT_LT(mx, spacing) << "a vertex lies more than one voxel from the ellipsoid (or the blob was kept)";
  EXPECT_LT(sum / h.mesh.vertices.rows(), 0.25 * spacing);
  EXPECT_EQ(outward, h.mesh.vertices.rows());
  const double volume = 4.0 / 3 * M_PI * kAxes.prod();
  EXPECT_NEAR(io::enclosed_volume(h.mesh.vertices, h.mesh.faces) / volume, 1.0, 0.02);
  const EdgeCounts e = count_edges(h.mesh);
  EXPECT_EQ(e.boundary, 0);
  EXPECT_EQ(e.non_manifold, 0);

  // Smoothing and decimation keep the surface within a voxel as well.
  MriHeadOptions o;
  o.threshold = 55;
  o.smooth_iterations = 20;
  o.decimate = 0.5;
  const MriHead s = head_from_mri(path, o);
  EXPECT_NEAR(double(s.mesh.faces.rows()) / h.mesh.faces.rows(), 0.5, 0.05);
  for (Eigen::Index i = 0; i < s.mesh.vertices.rows(); ++i)
    ASSERT_LT(std::abs(ellipsoid_distance(s.mesh.vertices.row(i).transpose())), spacing);
  std::filesystem::remove(path);
}

TEST(HeadFromMri, BadInputIsAnInputError) {
  const std::string text = temp("not.nii");
  std::ofstream(text) << "this is not a NIfTI file\n";
  EXPECT_THROW(head_from_mri(text), InputError);
  EXPECT_THROW(head_from_mri(temp("missing.nii")), InputError);
  EXPECT_THROW(head_from_mri(temp("head.vtp")), InputError);
  const std::string path = write_synthetic_mri("small.nii", 4.0);
  MriHeadOptions o;
  o.threshold = 1e6;
  EXPECT_THROW(head_from_mri(path, o), InputError);
  o.threshold.reset();
  o.median_kernel = 2;
  EXPECT_THROW(head_from_mri(path, o), InputError);
  std::filesystem::remove(path);
  std::filesystem::remove(text);
}

// n points over the synthetic head in random directions, with Gaussian noise of sigma 0.3 mm.
PointMatrix noisy_head_points(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 1);
  PointMatrix p(n, 3);
  for (int i = 0; i < p.rows(); ++i) {
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    p.row(i) = (test::synthetic_head_point(d) + 0.3 * Eigen::Vector3d(g(rng), g(rng), g(rng))).transpose();
  }
  return p;
}

// 1500 points (sigma 0.3 mm) over the synthetic head: every reconstruction stays close to it.
TEST(HeadFromPoints, ReconstructionsLieOnTheSampledSurface) {
  const TriangleMesh truth = test::synthetic_head(5);
  registration::SurfaceClosestPoint surface(truth);
  const PointMatrix p = noisy_head_points(1500, 2);
  for (auto method : {Reconstruction::advancing_front, Reconstruction::scale_space, Reconstruction::poisson}) {
    PointsHeadOptions o;
    o.method = method;
    const TriangleMesh m = head_from_points(p, o);
    PointMatrix c;
    Eigen::VectorXd d;
    surface.closest(m.vertices, c, d);
    const bool interpolating = method != Reconstruction::poisson;
    EXPECT_LT(d.mean(), interpolating ? 0.3 : 0.8) << int(method);
    EXPECT_LT(d.maxCoeff(), interpolating ? 3.5 : 4.0) << int(method);
    int outward = 0;
    for (Eigen::Index i = 0; i < m.vertices.rows(); ++i) outward += m.normals.row(i).dot(m.vertices.row(i)) > 0;
    EXPECT_GT(outward, 0.98 * m.vertices.rows()) << int(method);
    if (method == Reconstruction::poisson) {
      EXPECT_EQ(count_edges(m).boundary, 0);
    }
  }
  EXPECT_THROW(head_from_points(PointMatrix(5, 3)), InputError);
  EXPECT_THROW(parse_reconstruction("powercrust"), InputError);
}

// CGAL emits the faces in an order that follows memory addresses and breaks exact priority ties
// (the facets of a sliver) by them: the advancing front and scale space must still give the same
// mesh on every call in one process (Poisson does not yet: docs/registration.md).
TEST(HeadFromPoints, InterpolatingReconstructionsAreTheSameOnEveryCall) {
  const PointMatrix p = noisy_head_points(1200, 4);
  for (auto method : {Reconstruction::advancing_front, Reconstruction::scale_space}) {
    PointsHeadOptions o;
    o.method = method;
    const TriangleMesh first = head_from_points(p, o);
    for (int call = 1; call < 4; ++call) {
      const TriangleMesh again = head_from_points(p, o);
      EXPECT_EQ(again.vertices, first.vertices) << int(method) << " call " << call;
      EXPECT_EQ(again.faces, first.faces) << int(method) << " call " << call;
      EXPECT_EQ(again.normals, first.normals) << int(method) << " call " << call;
    }
  }
}

// sort_faces keeps every face's cyclic order (orientation) and the set of faces, sorts the rows,
// and gives the same result for any order and rotation of the input faces.
TEST(SortFaces, CanonicalForAnyFaceOrderAndRotation) {
  TriangleMesh m = test::icosphere(1);
  std::mt19937 rng(7);
  TriangleMesh shuffled = m;
  std::vector<Eigen::Index> order(size_t(m.faces.rows()));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
    const int r = int(rng() % 3);  // a cyclic rotation keeps the orientation
    for (int k = 0; k < 3; ++k) shuffled.faces(f, k) = m.faces(order[size_t(f)], (k + r) % 3);
  }
  sort_faces(m);
  sort_faces(shuffled);
  EXPECT_EQ(shuffled.faces, m.faces);
  std::set<std::array<int, 3>> oriented;  // each face as its rotation starting at the smallest index
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
    const int a = m.faces(f, 0), b = m.faces(f, 1), c = m.faces(f, 2);
    EXPECT_LT(a, b);
    EXPECT_LT(a, c);
    if (f > 0) {
      EXPECT_LT(std::tie(m.faces(f - 1, 0), m.faces(f - 1, 1)), std::tie(a, b));
    }
    oriented.insert({a, b, c});
  }
  TriangleMesh original = test::icosphere(1);
  for (Eigen::Index f = 0; f < original.faces.rows(); ++f) {
    std::array<int, 3> t{original.faces(f, 0), original.faces(f, 1), original.faces(f, 2)};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    EXPECT_EQ(oriented.count(t), 1u);
  }
  EXPECT_EQ(long(oriented.size()), long(original.faces.rows()));
  EXPECT_EQ(m.normals.rows(), m.vertices.rows());
}

// decimate removes that fraction of the triangles after the smoothing (VTK's quadric decimation: its
// target reduction) and is checked before any work.
TEST(HeadFromPoints, DecimationRemovesTheFractionAndIsChecked) {
  const PointMatrix p = noisy_head_points(800, 3);
  for (auto method : {Reconstruction::advancing_front, Reconstruction::scale_space, Reconstruction::poisson}) {
    PointsHeadOptions o;
    o.method = method;
    const TriangleMesh a = head_from_points(p, o);
    o.decimate = 0.5;
    const TriangleMesh d = head_from_points(p, o);
    EXPECT_NEAR(double(d.faces.rows()) / double(a.faces.rows()), 0.5, 0.05) << int(method);
  }
  PointsHeadOptions bad;
  for (double f : {1.0, -0.1, std::nan("")}) {
    bad.decimate = f;
    EXPECT_THROW(head_from_points(p, bad), InputError) << f;
  }
}

// Hat + face points leave a gap (eyes, temples): the edge bound keeps the advancing front from
// bridging it, so every triangle, not only every vertex, lies on the skin.
TEST(HeadFromPoints, NoTrianglesBridgeTheGapBetweenFaceAndScalp) {
  const TriangleMesh truth = test::synthetic_head(5);
  registration::SurfaceClosestPoint surface(truth);
  registration::DigitizationOptions d;
  d.n = 1000;
  d.noise = 0.3;
  d.max_translation = d.max_rotation = 0;
  const PointMatrix p = registration::simulate_digitization(truth, test::synthetic_head_fiducials(), d).points;
  for (auto method : {Reconstruction::advancing_front, Reconstruction::scale_space}) {
    PointsHeadOptions o;
    o.method = method;
    const TriangleMesh m = head_from_points(p, o);
    PointMatrix centroids(m.faces.rows(), 3), c;
    for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
      centroids.row(f) =
          (m.vertices.row(m.faces(f, 0)) + m.vertices.row(m.faces(f, 1)) + m.vertices.row(m.faces(f, 2))) / 3;
    Eigen::VectorXd dist;
    surface.closest(centroids, c, dist);
    EXPECT_LT(dist.maxCoeff(), 3.0) << int(method);
    EXPECT_LT(dist.mean(), 0.5) << int(method);
  }
}

}  // namespace
}  // namespace cm::headmodel
