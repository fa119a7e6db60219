// Coil targets (Sec. 3.4.1) on a sphere head against closed forms: the pose is a rotation, +z is the
// inward sphere normal (0.5 deg: the mesh's neighbourhood normal, see test_head_surface), gamma = 0
// puts the handle (+y) along the projected POSTERIOR direction ([Matthaeus2008] Sec. 3.4.1), yaw, distance and
// shifts exact (1e-12) given the normal; the forehead and occiput fall back to the superior direction.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <random>

#include "core/input_error.h"
#include "head_fixtures.h"
#include "planning/coil_target.h"

namespace cm::planning {
namespace {

constexpr double R = 90;

TEST(CoilTarget, ClosedFormOnExactSphereNormal) {
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d n = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    if (std::abs(n.y()) > 0.99) continue;
    const Eigen::Vector3d p = R * n;
    const TargetSpec spec{p, 7.5, -180 + 360.0 * (k % 37) / 37, 3, -4};
    const CoilTarget t = tangential_pose(p, n, spec);
    const Eigen::Matrix3d Rm = t.pose.topLeftCorner<3, 3>();
    EXPECT_LT((Rm.transpose() * Rm - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(Rm.determinant(), 1, 1e-12);
    EXPECT_LT((Rm.col(2) + n).norm(), 1e-12);
    // Handle at gamma = 0: minus the anterior direction projected on the tangent plane; yaw about +z.
    const Eigen::Vector3d Npar = (Eigen::Vector3d::UnitY() - n.y() * n).normalized();
    const Eigen::Vector3d y_expected = Eigen::AngleAxisd(spec.yaw_deg * M_PI / 180, -n) * -Npar;
    EXPECT_LT((Rm.col(1) - y_expected).norm(), 1e-12);
    EXPECT_LT((t.pose.block<3, 1>(0, 3) - (p + 7.5 * n + 3 * Rm.col(0) - 4 * Rm.col(1))).norm(), 1e-12);
    EXPECT_NEAR(std::remainder(yaw_of(t.pose, n) - spec.yaw_deg, 360), 0, 1e-9);
    EXPECT_DOUBLE_EQ(t.pose(3, 3), 1);
  }
}

TEST(CoilTarget, YawZeroHandleBackwardsAndFallbackAtForeheadAndOcciput) {
  // On top of the head the handle points posterior: z = -z_RAS, y = -y_RAS, x = y x z = +x_RAS
  // (the right rim on the subject's right).
  const CoilTarget top = tangential_pose({0, 0, R}, {0, 0, 1}, {{0, 0, R}, 0, 0, 0, 0});
  EXPECT_LT((top.pose.block<3, 1>(0, 1) + Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((top.pose.block<3, 1>(0, 0) - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  // gamma = +45 at the vertex: handle backwards and to the left (seen from above: clockwise).
  const CoilTarget g45 = tangential_pose({0, 0, R}, {0, 0, 1}, {{0, 0, R}, 0, 45, 0, 0});
  EXPECT_LT((g45.pose.block<3, 1>(0, 1) - Eigen::Vector3d(-1, -1, 0).normalized()).norm(), 1e-15);
  // Forehead: N is normal to the surface; the handle continues "backwards" from just above: up.
  const CoilTarget front = tangential_pose({0, R, 0}, {0, 1, 0}, {{0, R, 0}, 0, 0, 0, 0});
  EXPECT_LT((front.pose.block<3, 1>(0, 1) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  const Eigen::Vector3d n_above = Eigen::Vector3d(0, 1, 0.01).normalized();
  const CoilTarget above = tangential_pose(R * n_above, n_above, {R * n_above, 0, 0, 0, 0});
  EXPECT_LT(test::angle_deg(above.pose.block<3, 1>(0, 1), front.pose.block<3, 1>(0, 1)), 1.0);
  // Occiput: the handle points down, as just above it.
  const CoilTarget back = tangential_pose({0, -R, 0}, {0, -1, 0}, {{0, -R, 0}, 0, 0, 0, 0});
  EXPECT_LT((back.pose.block<3, 1>(0, 1) + Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_THROW(tangential_pose({0, 0, R}, {0, 0, 1}, {{0, 0, R}, std::nan(""), 0, 0, 0}), InputError);
}

TEST(CoilTarget, FromMarkedPointsOnTheMeshHead) {
  const TriangleMesh mesh = test::icosphere(5, R);
  const headsurface::HeadSurface head(mesh);
  const double dev = test::sphere_mesh_deviation(mesh, R);
  // Closest points lie along a face's normal, not the radius: off the radial direction by at most
  // the largest angle between a face normal and its vertices' directions, scaled by the depth.
  double face_angle = 0;
  for (long f = 0; f < mesh.faces.rows(); ++f)
    for (int v = 0; v < 3; ++v)
      face_angle =
          std::max(face_angle, test::angle_deg(head.face_normal(f), mesh.vertices.row(mesh.faces(f, v)).transpose()));
  std::mt19937 rng(2);
  std::normal_distribution<double> g;
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector3d dir = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    if (std::abs(dir.y()) > 0.95) continue;
    // Marked outside, on, or deep inside the head (anatomy): the closest head point is radial.
    const double depth = std::array<double, 3>{20, 0, -45}[k % 3];
    const TargetSpec spec{(R + depth) * dir, 4, 45, 0, 0};
    const CoilTarget t = coil_target(head, spec);
    const double off_radial = (std::abs(depth) + dev) / R * face_angle + 1e-6;
    EXPECT_LT(test::angle_deg(t.surface_point, dir), off_radial) << k;
    EXPECT_NEAR(t.surface_point.norm(), R, dev + 1e-9);
    EXPECT_LT(test::angle_deg(t.pose.block<3, 1>(0, 2), -t.surface_point), 0.5) << k;
    EXPECT_LT((t.pose.block<3, 1>(0, 3) - t.surface_point - 4 * t.normal).norm(), 1e-12);
    EXPECT_NEAR(yaw_of(t.pose, t.normal), 45, 1e-9);
    // Handle at gamma = 0 along the sphere's projected posterior direction, rotated by 45 deg.
    const Eigen::Vector3d u = t.surface_point.normalized();
    const Eigen::Vector3d Npar = (Eigen::Vector3d::UnitY() - u.y() * u).normalized();
    EXPECT_LT(test::angle_deg(t.pose.block<3, 1>(0, 1), Eigen::AngleAxisd(M_PI / 4, -u) * -Npar), 1.0) << k;
  }
}

}  // namespace
}  // namespace cm::planning
