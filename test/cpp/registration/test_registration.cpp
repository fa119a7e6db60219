// Registration tests: closest points vs brute force, Horn vs Eigen::umeyama, ICP and the 3 x RMS
// outlier deletion, and the acceptance benchmark ([Matthaeus2008] §6.1.1.2) on a synthetic head (always) and
// on the fsaverage head (when meshes/ was generated).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/horn_absolute_orientation.h"
#include "core/input_error.h"
#include "io/read_mesh.h"
#include "registration/icp_registration.h"
#include "registration/landmark_file.h"
#include "registration/simulate_digitization.h"
#include "registration/synthetic_head.h"

namespace cm::registration {
namespace {

// Closest point on triangle abc by enumerating the interior projection, the three edges and the
// three vertices (independent of CGAL).
Eigen::Vector3d brute_closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c) {
  std::vector<Eigen::Vector3d> cand = {a, b, c};
  auto seg = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    const double s = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
    cand.push_back(u + s * (v - u));
  };
  seg(a, b), seg(b, c), seg(c, a);
  Eigen::Matrix<double, 3, 2> E;
  E << b - a, c - a;
  const Eigen::Vector2d st = (E.transpose() * E).ldlt().solve(E.transpose() * (p - a));
  if (st.x() >= 0 && st.y() >= 0 && st.sum() <= 1) cand.push_back(a + E * st);
  Eigen::Vector3d best = a;
  for (const auto& q : cand)
    if ((q - p).norm() < (best - p).norm()) best = q;
  return best;
}

Eigen::Matrix4d random_rigid(std::mt19937_64& rng, double max_t, double max_deg) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(std::abs(u(rng)) * max_deg * M_PI / 180, Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
          .toRotationMatrix();
  T.topRightCorner<3, 1>() = max_t * Eigen::Vector3d(u(rng), u(rng), u(rng)) / std::sqrt(3.0);
  return T;
}

class SurfaceClosestPointBackends : public ::testing::TestWithParam<ClosestPointBackend> {};

TEST_P(SurfaceClosestPointBackends, EqualsBruteForceOverAllTriangles) {
  const TriangleMesh m = test::synthetic_head(2);
  SurfaceClosestPoint s(m, GetParam());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-130, 130);
  PointMatrix q(400, 3);
  for (int i = 0; i < q.rows(); ++i) q.row(i) << u(rng), u(rng), u(rng);
  PointMatrix c;
  Eigen::VectorXd d;
  s.closest(q, c, d);
  for (int i = 0; i < q.rows(); ++i) {
    double best = 1e300;
    for (int f = 0; f < m.faces.rows(); ++f) {
      const Eigen::Vector3d p = brute_closest_on_triangle(
          q.row(i).transpose(), m.vertices.row(m.faces(f, 0)).transpose(), m.vertices.row(m.faces(f, 1)).transpose(),
          m.vertices.row(m.faces(f, 2)).transpose());
      best = std::min(best, (p - q.row(i).transpose()).norm());
    }
    EXPECT_NEAR(d(i), best, 1e-9) << "query " << i;
    EXPECT_NEAR((c.row(i) - q.row(i)).norm(), d(i), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Both, SurfaceClosestPointBackends,
                         ::testing::Values(ClosestPointBackend::embree, ClosestPointBackend::cgal_aabb));

TEST(Horn, EqualsEigenUmeyamaWithoutScaling) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0, 50);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix3Xd P(3, 30);
    for (int i = 0; i < P.cols(); ++i) P.col(i) << g(rng), g(rng), g(rng);
    const Eigen::Matrix4d T = random_rigid(rng, 100, 180);
    Eigen::Matrix3Xd Q = (T.topLeftCorner<3, 3>() * P).colwise() + T.topRightCorner<3, 1>();
    for (int i = 0; i < Q.cols(); ++i) Q.col(i) += Eigen::Vector3d(g(rng), g(rng), g(rng)) / 25;  // 2 mm noise
    const Eigen::Matrix4d H = horn_absolute_orientation(P, Q);
    const Eigen::Matrix4d U = Eigen::umeyama(P, Q, false);
    EXPECT_LT((H - U).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;
  }
}

TEST(LandmarkTransform, RejectsTooFewCollinearAndMismatchedLandmarks) {
  PointMatrix two(2, 3), line(4, 3), tri(3, 3);
  two << 0, 0, 0, 1, 0, 0;
  line << 0, 0, 0, 1, 1, 1, 2, 2, 2, 5, 5, 5;
  tri << 0, 0, 0, 10, 0, 0, 0, 10, 0;
  EXPECT_THROW(landmark_transform(two, two), InputError);
  EXPECT_THROW(landmark_transform(line, line), InputError);
  EXPECT_THROW(landmark_transform(tri, two), InputError);
  const LandmarkTransform r = landmark_transform(tri, tri);
  EXPECT_LT((r.T - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(r.fre_rms, 1e-12);
}

TEST(Icp, RejectsEmptyPointSets) {
  SurfaceClosestPoint s(test::synthetic_head(1));
  EXPECT_THROW(icp(s, PointMatrix(0, 3), Eigen::Matrix4d::Identity()), InputError);
  EXPECT_THROW(SurfaceClosestPoint(TriangleMesh{}), InputError);
}

// Noise-free points on the surface: ICP from a 5 mm / 5 degree start returns the true transform.
TEST(Icp, RecoversExactTransformFromNoiseFreeSurfacePoints) {
  const TriangleMesh m = test::synthetic_head();
  SurfaceClosestPoint s(m);
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::Matrix4d T_hi = random_rigid(rng, 20, 20);  // ^H T_I
    PointMatrix p(m.vertices.rows() / 4, 3);
    for (int i = 0; i < p.rows(); ++i)
      p.row(i) =
          (T_hi.topLeftCorner<3, 3>() * m.vertices.row(4 * i).transpose() + T_hi.topRightCorner<3, 1>()).transpose();
    const Eigen::Matrix4d truth = T_hi.inverse();
    const Eigen::Matrix4d start = random_rigid(rng, 5, 5) * truth;
    IcpOptions o;
    o.tolerance = 1e-8;
    o.max_iterations = 5000;
    const IcpResult r = icp(s, p, start, o);
    const Eigen::Matrix4d dT = r.T - truth;
    EXPECT_LT(dT.col(3).norm(), 1e-4) << "trial " << trial;
    EXPECT_LT(dT.cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_LT(r.rms, 1e-4);
  }
}

struct Trials {
  double mean_tre = 0, max_tre = 0, mean_rms = 0, mean_fre = 0;
  int outliers = 0, missed_outliers = 0, rounds = 0;
};

Trials run_trials(const TriangleMesh& m, const Fiducials& fid, int n_trials, double outlier_fraction) {
  SurfaceClosestPoint s(m);
  Trials t;
  int n_tre = 0;
  for (int k = 0; k < n_trials; ++k) {
    DigitizationOptions o;
    o.seed = 1000 + k;
    o.outlier_fraction = outlier_fraction;
    const Digitization d = simulate_digitization(m, fid, o);
    const HeadRegistration r = register_head(s, d.points, d.landmarks.head, d.landmarks.image);
    const Eigen::VectorXd tre = target_errors(r.icp.T, d.targets.head, d.targets.image);
    EXPECT_EQ(tre.size(), 3);
    t.mean_tre += tre.sum();
    n_tre += int(tre.size());
    t.max_tre = std::max(t.max_tre, tre.maxCoeff());
    t.mean_rms += r.icp.rms / n_trials;
    t.mean_fre += r.landmarks.fre_rms / n_trials;
    t.outliers += r.icp.outliers;
    t.rounds += r.icp.rounds;
    for (size_t i = 0; i < d.outlier.size(); ++i) t.missed_outliers += d.outlier[i] && r.icp.inlier[i];
  }
  t.mean_tre /= n_tre;
  return t;
}

// Acceptance (issue 6): 10 trials, misplacement up to 20 mm / 20 degrees, 500 points sigma 0.5 mm,
// landmarks sigma 3 mm: mean target error at C3, C4, Cz <= 1 mm, inlier RMS ~ the point noise.
void expect_acceptance(const TriangleMesh& m, const Fiducials& fid) {
  const Trials t = run_trials(m, fid, 10, 0.0);
  std::cout << "mean TRE " << t.mean_tre << " mm, max " << t.max_tre << " mm, inlier RMS " << t.mean_rms
            << " mm, landmark FRE " << t.mean_fre << " mm, outliers " << t.outliers / 10.0 << " per trial\n";
  EXPECT_LE(t.mean_tre, 1.0);
  EXPECT_NEAR(t.mean_rms, 0.5, 0.1);
  EXPECT_GT(t.mean_fre, 1.0);  // the landmark start alone is far off: ICP does the work
}

TEST(Acceptance, SyntheticHeadTargetErrorBelowOneMillimetre) {
  expect_acceptance(test::synthetic_head(), test::synthetic_head_fiducials());
}

TEST(Acceptance, FsaverageHeadTargetErrorBelowOneMillimetre) {
  const char* src = std::getenv("CORTICOMAP_SOURCE_DIR");
  const std::string dir = std::string(src ? src : ".") + "/meshes/";
  if (!std::filesystem::exists(dir + "fsaverage_head.vtp") ||
      !std::filesystem::exists(dir + "fsaverage_fiducials.json"))
    GTEST_SKIP() << "meshes/fsaverage_head.vtp or fsaverage_fiducials.json missing (run scripts/setup-anatomy.py); "
                    "the synthetic-head acceptance test covers the same logic";
  expect_acceptance(io::read_mesh(dir + "fsaverage_head.vtp"), read_fiducials(dir + "fsaverage_fiducials.json"));
}

TEST(OutlierDeletion, FivePercentGrossOutliersAreAllRemoved) {
  const Trials t = run_trials(test::synthetic_head(), test::synthetic_head_fiducials(), 5, 0.05);
  EXPECT_EQ(t.missed_outliers, 0);
  EXPECT_GE(t.outliers, 5 * 25);
  EXPECT_LE(t.outliers, 5 * 25 + 5 * 15);  // at most ~3 % of the true points deleted as well
  EXPECT_LE(t.mean_tre, 1.0);
}

TEST(LandmarkFile, RoundTripAndErrorsNameTheLine) {
  const std::string path = ::testing::TempDir() + "/cm_lm.csv";
  NamedPointPairs p;
  p.names = {"nasion", "lpa", "rpa"};
  p.image = PointMatrix::Random(3, 3) * 100;
  p.head = PointMatrix::Random(3, 3) * 100;
  write_named_point_pairs(path, p);
  const NamedPointPairs q = read_named_point_pairs(path);
  EXPECT_EQ(q.names, p.names);
  EXPECT_LT((q.image - p.image).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((q.head - p.head).cwiseAbs().maxCoeff(), 1e-6);
  std::ofstream(path) << "name,image_x,image_y,image_z,head_x,head_y,head_z\nnasion,1,2,3,4,5,6\nlpa,1,2,x,4,5,6\n";
  try {
    read_named_point_pairs(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "name,image_x,image_y,head_x,head_y,head_z\nnasion,1,2,4,5,6\n";
  EXPECT_THROW(read_named_point_pairs(path), InputError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace cm::registration
