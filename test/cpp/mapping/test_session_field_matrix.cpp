// mapping/session_field_matrix.h: the session's field matrix against the field module pose by pose (exact),
// the grid path against the exact one, the default dI/dt and the size checks.
#include <gtest/gtest.h>

#include "field/coil_field.h"
#include "mapping/session_field_matrix.h"
#include "mapping_fixtures.h"
#include "support/input_error.h"

namespace cm::mapping {
namespace {

struct Fixture {
  TriangleMesh cortex = test_mapping::icosphere(70, 2);
  coil::Coil coil = test_mapping::figure8_rings();
  std::vector<Eigen::Matrix4d> poses;
  Fixture() {
    for (double x : {-10.0, 0.0, 15.0}) {
      Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
      T.topLeftCorner<3, 3>() = Eigen::Vector3d(1, -1, -1).asDiagonal();  // +z of the coil towards the centre
      T.topRightCorner<3, 1>() = Eigen::Vector3d(x, 5, 80);
      poses.push_back(T);
    }
  }
};

TEST(SessionFieldMatrix, ExactEntriesAreTheFieldMagnitudesOfEachPose) {
  const Fixture f;
  MapOptions o;
  o.field = FieldMode::Exact;
  const Eigen::MatrixXd X =
      session_field_matrix(f.cortex.vertices, f.cortex.normals, f.poses, {2e6, 1e6, 5e5}, f.coil, o);
  ASSERT_EQ(X.rows(), f.cortex.vertices.rows());
  ASSERT_EQ(X.cols(), 3);
  for (int i = 0; i < 3; ++i) {
    field::FieldRequest r;
    r.didt = i == 0 ? 2e6 : i == 1 ? 1e6 : 5e5;
    r.device = field::Device::Cpu;
    const PointMatrix E = field::coil_field_cpu(f.coil, f.cortex.vertices, f.poses[size_t(i)], r);
    for (Eigen::Index v = 0; v < X.rows(); ++v) EXPECT_NEAR(X(v, i), E.row(v).norm(), 1e-12 * E.row(v).norm()) << v;
  }
  // No dI/dt: 1e6 A/s (1 A/us) for every pulse.
  const Eigen::MatrixXd unit = session_field_matrix(f.cortex.vertices, f.cortex.normals, f.poses, {}, f.coil, o);
  EXPECT_LE((unit.col(0) - X.col(0) / 2).cwiseAbs().maxCoeff(), 1e-12 * X.col(0).maxCoeff());
  EXPECT_EQ(unit.col(1), X.col(1));
}

TEST(SessionFieldMatrix, GridAgreesWithExactAndSizesAreChecked) {
  const Fixture f;
  MapOptions o;
  const Eigen::MatrixXd grid = session_field_matrix(f.cortex.vertices, f.cortex.normals, f.poses, {}, f.coil, o);
  o.field = FieldMode::Exact;
  const Eigen::MatrixXd exact = session_field_matrix(f.cortex.vertices, f.cortex.normals, f.poses, {}, f.coil, o);
  EXPECT_LE((grid - exact).cwiseAbs().maxCoeff(), 0.01 * exact.maxCoeff());  // trilinear in a 1.5 mm grid
  EXPECT_GT((grid - exact).cwiseAbs().maxCoeff(), 0.0);                      // the grid was used
  test::expect_input_error(
      [&] { session_field_matrix(f.cortex.vertices, f.cortex.normals.topRows(3), f.poses, {}, f.coil, o); },
      {"normals", "vertices"});
  test::expect_input_error(
      [&] { session_field_matrix(f.cortex.vertices, f.cortex.normals, f.poses, {1e6}, f.coil, o); },
      {"didt", "one value per pose"});
}

}  // namespace
}  // namespace cm::mapping
