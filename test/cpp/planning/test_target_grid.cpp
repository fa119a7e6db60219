// Target grids (Sec. 5.1.1 method 3, Fig. 5.2) on a sphere head: the grid lies in the base coil's
// x-y plane (1e-12 mm), every projected point is the closed-form line-sphere intersection along the
// base z axis (within the mesh's deviation from the sphere over the cosine of incidence), and every
// target has the base distance (1e-12 mm) and yaw (1e-9 deg).
#include <gtest/gtest.h>

#include "core/input_error.h"
#include "head_fixtures.h"
#include "planning/target_grid.h"

namespace cm::planning {
namespace {

constexpr double R = 90;

TEST(TargetGrid, Figure52GridProjectsOntoTheSphere) {
  const TriangleMesh mesh = test::icosphere(5, R);
  const headsurface::HeadSurface head(mesh);
  const double dev = test::sphere_mesh_deviation(mesh, R);
  const TargetSpec base{Eigen::Vector3d(-30, 10, 95), 5, 45, 0, 0};
  GridSpec spec;
  spec.spacing_x_mm = 20;
  spec.spacing_y_mm = 10;
  spec.x_plus = 1, spec.x_minus = 2, spec.y_plus = 2, spec.y_minus = 3;
  const TargetGrid grid = target_grid(head, base, spec);
  ASSERT_EQ(grid.targets.size(), 4u * 6u);
  const Pose& B = grid.base.pose;
  const Eigen::Vector3d z = B.block<3, 1>(0, 2);
  for (const auto& g : grid.targets) {
    const Eigen::Vector3d local = (rigid_inverse(B) * g.grid_point.homogeneous()).head<3>();
    EXPECT_LT((local - Eigen::Vector3d(20.0 * g.i, 10.0 * g.j, 0)).norm(), 1e-12);
    const double t = test::ray_sphere(g.grid_point, z, R);
    ASSERT_TRUE(std::isfinite(t));
    const Eigen::Vector3d h = g.grid_point + t * z;
    const double cos_inc = std::abs(z.dot(h.normalized()));
    EXPECT_LT((g.target.surface_point - h).norm(), dev / cos_inc + 1e-9) << g.i << "," << g.j;
    // On the base pose's z line through g.
    const Eigen::Vector3d off = g.target.surface_point - g.grid_point;
    EXPECT_LT((off - off.dot(z) * z).norm(), 1e-9);
    EXPECT_LT((g.target.pose.block<3, 1>(0, 3) - g.target.surface_point - 5 * g.target.normal).norm(), 1e-12);
    EXPECT_NEAR(yaw_of(g.target.pose, g.target.normal), 45, 1e-9);
    EXPECT_LT(test::angle_deg(g.target.normal, h), 0.5);
    if (g.i == 0 && g.j == 0) {
      EXPECT_LT((g.target.pose - B).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
  // Closest-point projection ([Matthaeus2008]'s text) agrees to the sphere's closed form: radial.
  spec.projection = GridProjection::closest;
  for (const auto& g : target_grid(head, base, spec).targets)
    EXPECT_LT(test::angle_deg(g.target.surface_point, g.grid_point), 0.2);
}

TEST(TargetGrid, RayMissingTheHeadNamesTheGridPoint) {
  const headsurface::HeadSurface head(test::icosphere(3, R));
  GridSpec spec;
  spec.spacing_x_mm = 25;  // grid point 3 at 75 mm still hits the 90 mm sphere, point 4 at 100 mm misses
  spec.x_plus = 4, spec.x_minus = spec.y_plus = spec.y_minus = 0;  // one row: x = 0..4
  try {
    target_grid(head, {Eigen::Vector3d(0, 0, 100), 0, 0, 0, 0}, spec);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grid point (4, 0)"), std::string::npos) << e.what();
  }
  spec.spacing_x_mm = -1;
  EXPECT_THROW(target_grid(head, {Eigen::Vector3d(0, 0, 100), 0, 0, 0, 0}, spec), InputError);
}

}  // namespace
}  // namespace cm::planning
