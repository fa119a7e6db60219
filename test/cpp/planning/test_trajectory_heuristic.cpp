// The trajectory heuristic (Sec. 3.4.2) and the casing collision check on a sphere head with its
// centre at the origin: start and end exact, the lift moves radially by d, lift/arc poses at least d
// from the head (signed distance, within the mesh's deviation), coil z towards the centre on the
// arc (1e-12), yaw linear in t (1e-9 deg), lowering along the target z with the target rotation,
// d/n_a/n_t by their rules; collisions of a pose pushed into the head found with the right depth.
#include <gtest/gtest.h>

#include "core/input_error.h"
#include "head_fixtures.h"
#include "planning/coil_collision.h"
#include "planning/coil_target.h"
#include "planning/trajectory_heuristic.h"

namespace cm::planning {
namespace {

constexpr double R = 90;

struct Fixture {
  TriangleMesh mesh = test::icosphere(5, R);
  headsurface::HeadSurface head{mesh};
  double dev = test::sphere_mesh_deviation(mesh, R);
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

TEST(TrajectoryHeuristic, LiftArcLowerOnSphere) {
  const auto& F = fixture();
  const Pose start = coil_target(F.head, {Eigen::Vector3d(-70, 10, 60), 0, 30, 0, 0}).pose;
  const Pose target = coil_target(F.head, {Eigen::Vector3d(70, 20, 50), 2, -60, 0, 0}).pose;
  const TrajectoryHeuristic P;
  const auto tr = heuristic_trajectory(F.head, start, target, Eigen::Vector3d::Zero(), P);
  const Eigen::Vector3d s = start.block<3, 1>(0, 3), e = target.block<3, 1>(0, 3), ze = target.block<3, 1>(0, 2);
  // d from the angle between s and e, phi between s and e - d z_e (the centre is the origin).
  const double d = std::min(P.lift_max_mm, P.lift_min_mm + P.lift_per_deg * test::angle_deg(s, e));
  const double phi = test::angle_deg(s, e - d * ze);
  EXPECT_NEAR(tr.lift_mm, d, 1e-9);
  EXPECT_NEAR(tr.arc_deg, phi, 1e-9);
  EXPECT_EQ(tr.n_a, std::min(20, static_cast<int>(std::ceil(phi / 7.5))));
  EXPECT_EQ(tr.n_t, std::min(5, 1 + static_cast<int>(phi / 30)));
  ASSERT_EQ(tr.poses.size(), static_cast<size_t>(2 + tr.n_a + tr.n_t));
  EXPECT_EQ(tr.poses.front(), start);
  EXPECT_EQ(tr.poses.back(), target);
  EXPECT_FALSE(tr.lift_skipped);
  EXPECT_LT((tr.poses[1].block<3, 1>(0, 3) - s * (1 + d / s.norm())).norm(), 1e-12);
  EXPECT_TRUE((tr.poses[1].topLeftCorner<3, 3>() == start.topLeftCorner<3, 3>()));
  const double gs = tr.start_yaw_deg, ge = tr.end_yaw_deg;
  EXPECT_LE(std::abs(ge - gs), 180);
  int lower = 0;
  for (size_t i = 1; i < tr.poses.size(); ++i) {
    const Pose& T = tr.poses[i];
    const Eigen::Vector3d c = T.block<3, 1>(0, 3);
    EXPECT_LT(orthonormality_error(T.topLeftCorner<3, 3>()), 1e-12);
    if (tr.segments[i] == TrajectorySegment::lift || tr.segments[i] == TrajectorySegment::arc) {
      EXPECT_GE(F.head.signed_distance(c), d - F.dev) << i;
    }
    if (tr.segments[i] == TrajectorySegment::arc) {
      EXPECT_LT((T.block<3, 1>(0, 2) + c.normalized()).norm(), 1e-12) << i;
      const double t = tr.arc_t[i];
      EXPECT_NEAR(std::remainder(arc_yaw_deg(T, tr.head_centre, tr.arc_axis) - ((1 - t) * gs + t * ge), 360), 0, 1e-9)
          << i;
      EXPECT_NEAR(tr.yaw_deg[i], (1 - t) * gs + t * ge, 1e-12);
      EXPECT_LT(std::abs(c.normalized().dot(tr.arc_axis)), 1e-12);  // in the arc plane
    }
    if (tr.segments[i] == TrajectorySegment::lower) {
      ++lower;
      EXPECT_TRUE((T.topLeftCorner<3, 3>() == target.topLeftCorner<3, 3>()));
      EXPECT_LT((c - (e - (1 - double(lower) / tr.n_t) * d * ze)).norm(), 1e-12);
    }
  }
  EXPECT_EQ(lower, tr.n_t);
  // The turn into the lowering: the arc's last rotation vs the target's (a sphere: the normal's error).
  const Eigen::Matrix3d turn = tr.poses[1 + tr.n_a].topLeftCorner<3, 3>().transpose() * target.topLeftCorner<3, 3>();
  EXPECT_NEAR(tr.lower_turn_deg, std::acos(std::clamp((turn.trace() - 1) / 2, -1.0, 1.0)) * 180 / M_PI, 1e-6);
  EXPECT_LT(tr.lower_turn_deg, 0.5);
  // The arc ends d above the target; gamma_e is the target x's angle there.
  EXPECT_LT((tr.poses[1 + tr.n_a].block<3, 1>(0, 3) - (e - d * ze)).norm(), 1e-9);
  // The casing stays clear of the head along the whole trajectory.
  const auto col = check_path_collision(F.head, tr.poses);
  EXPECT_EQ(col.first_colliding_pose, -1);
  EXPECT_EQ(col.clearance_mm.size(), tr.poses.size());
  EXPECT_GT(col.clearance_mm[2], d - 20 - F.dev);  // casing 20 mm thick, the arc at d
}

TEST(TrajectoryHeuristic, LiftSkippedFarFromTheHeadAndOppositeSidesRefused) {
  const auto& F = fixture();
  Pose start = coil_target(F.head, {Eigen::Vector3d(0, 0, 100), 150, 0, 0, 0}).pose;
  const Pose target = coil_target(F.head, {Eigen::Vector3d(50, 0, 70), 0, 0, 0, 0}).pose;
  const auto tr = heuristic_trajectory(F.head, start, target, Eigen::Vector3d::Zero());
  EXPECT_TRUE(tr.lift_skipped);
  EXPECT_EQ(tr.segments[1], TrajectorySegment::arc);
  EXPECT_EQ(tr.poses.size(), static_cast<size_t>(1 + tr.n_a + tr.n_t));
  const Pose opposite = coil_target(F.head, {Eigen::Vector3d(0, 0, -100), 0, 0, 0, 0}).pose;
  start = coil_target(F.head, {Eigen::Vector3d(0, 0, 100), 0, 0, 0, 0}).pose;
  try {
    heuristic_trajectory(F.head, start, opposite, Eigen::Vector3d::Zero());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("opposite sides"), std::string::npos) << e.what();
  }
  Pose bad = target;
  bad(0, 0) = 2;
  EXPECT_THROW(heuristic_trajectory(F.head, start, bad, Eigen::Vector3d::Zero()), InputError);
}

TEST(CoilCollision, PoseInsideTheHeadIsFound) {
  const auto& F = fixture();
  const Pose at = coil_target(F.head, {Eigen::Vector3d(20, 30, 80), 0, 45, 0, 0}).pose;
  const auto ok = casing_clearance(F.head, at, {});
  EXPECT_FALSE(ok.collides);
  EXPECT_LT(ok.penetration_mm, 0.05);
  // Pushed 10 mm into the head along its +z: the deepest sample is the origin's, 10 mm deep.
  Pose pushed = at;
  pushed.block<3, 1>(0, 3) += 10 * at.block<3, 1>(0, 2);
  const auto bad = casing_clearance(F.head, pushed, {});
  EXPECT_TRUE(bad.collides);
  EXPECT_NEAR(bad.penetration_mm, 10, F.dev + 0.05);
  const Pose lifted = coil_target(F.head, {Eigen::Vector3d(20, 30, 80), 30, 45, 0, 0}).pose;
  const auto path = check_path_collision(F.head, {lifted, at, pushed, at});
  EXPECT_EQ(path.first_colliding_pose, 2);
  EXPECT_NEAR(path.penetration_mm, 10, F.dev + 0.05);
  // Samples: a 160 x 90 x 20 box at 5 mm: the 33 x 19 x 5 lattice less its interior; the handle
  // (40 x 160 x 30 mm) adds its 9 x 33 x 7 lattice less the interior.
  CoilCasing no_handle;
  no_handle.handle_length_mm = 0;
  EXPECT_EQ(casing_samples(no_handle).rows(), 33 * 19 * 5 - 31 * 17 * 3);
  EXPECT_EQ(casing_samples({}).rows(), 33 * 19 * 5 - 31 * 17 * 3 + 9 * 33 * 7 - 7 * 31 * 5);
  CoilCasing bad_box;
  bad_box.x_max = -100;
  EXPECT_THROW(casing_samples(bad_box), InputError);
}

}  // namespace
}  // namespace cm::planning
