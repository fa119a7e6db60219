// Collision safety of the planner (issue 12): the casing/handle sign conventions on a sphere, the
// checker against brute force, and the planted collision: a left-to-right trajectory whose tangential
// poses are clear, where the unchecked search returns a path that touches the head (shown by an
// independent dense check: points on casing and handle along the FK-sampled joint motion against the
// sphere's closed-form signed distance) and the checked search does not.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <random>

#include "core/input_error.h"
#include "head_fixtures.h"
#include "planning/arc_trajectory.h"
#include "planning/collision_check.h"
#include "planning/path_planning.h"
#include "planning/pitch_relaxation.h"
#include "robot/forward_kinematics.h"
#include "robot/link_geometry.h"

namespace cm::planning {
namespace {

// Independent check: dense points (2 mm lattice on every box face) of casing and handle, along the
// joint-interpolated move sampled at 400 steps, against |x - c| - R. Returns the smallest signed distance.
double dense_clearance(const robot::Robot& r, const robot::Joints& a, const robot::Joints& b, const Pose& tool,
                       const CoilCasing& C, const Eigen::Vector3d& centre, double R) {
  std::vector<Eigen::Vector3d> pts;
  auto box = [&](double x0, double x1, double y0, double y1, double z0, double z1) {
    for (double x = x0; x <= x1 + 1e-9; x += 2)
      for (double y = y0; y <= y1 + 1e-9; y += 2)
        for (double z : {z0, z1}) pts.emplace_back(x, y, z);
    for (double x = x0; x <= x1 + 1e-9; x += 2)
      for (double z = z0; z <= z1 + 1e-9; z += 2)
        for (double y : {y0, y1}) pts.emplace_back(x, y, z);
    for (double y = y0; y <= y1 + 1e-9; y += 2)
      for (double z = z0; z <= z1 + 1e-9; z += 2)
        for (double x : {x0, x1}) pts.emplace_back(x, y, z);
  };
  box(C.x_min, C.x_max, C.y_min, C.y_max, C.z_min, C.z_max);
  box(C.handle_x_min, C.handle_x_max, C.y_max, C.y_max + C.handle_length_mm, C.handle_z_min, C.handle_z_max);
  double best = 1e300;
  for (int k = 0; k <= 400; ++k) {
    const Pose T = robot::forward_kinematics(r, a + (b - a) * (k / 400.0)) * tool;
    for (const auto& p : pts) best = std::min(best, (T.topLeftCorner<3, 3>() * p + T.topRightCorner<3, 1>() - centre).norm() - R);
  }
  return best;
}

TEST(CollisionSafety, PitchPlusTwentyLowersTheHandleEndAndRaisesTheFrontRim) {
  constexpr double R = 90;
  const headsurface::HeadSurface head(test::icosphere(5, R));
  const double dev = test::sphere_mesh_deviation(head.mesh(), R);
  // A tangential pose 5 mm above the top of the sphere, handle backwards.
  Pose T = Pose::Identity();
  T.topLeftCorner<3, 3>() << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // x right, y back (handle), z down
  T(2, 3) = R + 5;
  const CoilCasing C;
  const Eigen::Vector4d handle_end(0, C.y_max + C.handle_length_mm, C.handle_z_max, 1), front(0, C.y_min, 0, 1);
  const Pose P = relax_pitch(T, 20);
  const double h0 = head.signed_distance((T * handle_end).head<3>()), h1 = head.signed_distance((P * handle_end).head<3>());
  const double f0 = head.signed_distance((T * front).head<3>()), f1 = head.signed_distance((P * front).head<3>());
  EXPECT_LT(h1, h0 - 30);  // the handle end comes down by ~ 205 sin 20 = 70 mm (less on the curved head)
  EXPECT_GT(f1, f0 + 10);  // the front rim rises by ~ 45 sin 20 = 15 mm
  // against the closed-form sphere
  EXPECT_NEAR(h1, (P * handle_end).head<3>().norm() - R, dev + 1e-9);
  // the checker names the handle when the pitch pushes it into the head
  const CollisionChecker chk(head, {});
  const Contact c = chk.coil_pose(relax_pitch(T, 60));
  EXPECT_TRUE(c.collides);
  EXPECT_EQ(c.part, "handle");
  EXPECT_FALSE(chk.coil_pose(T).collides);
  const Contact rim = chk.coil_pose(relax_pitch(T, -60));
  EXPECT_TRUE(rim.collides);
  EXPECT_EQ(rim.part, "casing");
}

TEST(CollisionSafety, CellCheckEqualsAllSamples) {
  constexpr double R = 90;
  const headsurface::HeadSurface head(test::icosphere(4, R));
  const CollisionChecker chk(head, {});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  int hits = 0;
  for (int k = 0; k < 200; ++k) {
    Pose T = Pose::Identity();
    T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(M_PI * U(rng), Eigen::Vector3d(U(rng), U(rng), U(rng)).normalized())
                                  .toRotationMatrix();
    T.topRightCorner<3, 1>() = Eigen::Vector3d(U(rng), U(rng), U(rng)).normalized() * (R + 40 * U(rng) + 20);
    const PoseClearance all = casing_clearance(head, T, CoilCasing{});
    const Contact c = chk.coil_pose(T);
    EXPECT_EQ(c.collides, all.collides) << k;
    if (c.collides) {
      EXPECT_NEAR(c.depth_mm, all.penetration_mm, 1e-9);
      ++hits;
    }
  }
  EXPECT_GT(hits, 20);
}

// The planted collision: the thesis-like left-to-right arc (Sec. 3.4.3.5) over a sphere head of radius
// 126 mm about the arc centre, so every tangential pose is 4 mm clear. The unchecked optimal search
// (the old behaviour) makes the hand flip between poses 5 and 6 and that joint-interpolated move
// sweeps the casing 4 mm into the head; the checked search returns a path whose every move is clear by
// the independent dense check, or (equally safe) refuses, naming the move and the part.
TEST(CollisionSafety, PlantedCollisionOldPathTouchesNewPathDoesNot) {
  constexpr double R = 126;
  const robot::Robot viper = robot::Robot::load("adept-viper-s850");
  const CoilCasing C;
  const Eigen::Vector3d centre = ArcTrajectory{}.centre;
  const headsurface::HeadSurface head(test::icosphere(5, R));
  const double dev = test::sphere_mesh_deviation(head.mesh(), R);
  Pose image_from_robot = Pose::Identity();
  image_from_robot.topRightCorner<3, 1>() = -centre;  // the head mesh is centred at the image origin
  PathRequest full = thesis_like_request(viper);
  const PlannedPath full_old = plan_path(viper, full);
  // Poses 4..8 around the flip (keeps the test short), started where the old path is at pose 3.
  PathRequest req = full;
  req.start_deg = full_old.poses[2].q_deg;
  req.coil_poses.assign(full.coil_poses.begin() + 3, full.coil_poses.begin() + 8);
  req.head_distance_mm.assign(full.head_distance_mm.begin() + 3, full.head_distance_mm.begin() + 8);
  for (const auto& T : req.coil_poses) {  // the tangential poses are clear
    EXPECT_GT(casing_clearance(head, image_from_robot * T, C).clearance_mm, 3);
    Pose Ti = image_from_robot * T;
    EXPECT_NEAR((Ti.topRightCorner<3, 1>()).norm() - R, 4, 1e-9);
  }
  auto worst_move = [&](const PlannedPath& p) {
    double worst = 1e300;
    robot::Joints prev = req.start_deg;
    for (const auto& v : p.poses) {
      worst = std::min(worst, dense_clearance(viper, prev, v.q_deg, req.flange_to_coil, C, centre, R));
      prev = v.q_deg;
    }
    return worst;
  };
  const PlannedPath old = plan_path(viper, req);  // unchecked: what the old CLI commanded
  const double old_worst = worst_move(old);
  EXPECT_LT(old_worst, -C.contact_tolerance_mm - dev - 1) << "the unchecked path should touch the head";
  const CollisionChecker chk(head, {}, &viper, image_from_robot, req.flange_to_coil);
  req.collision = &chk;
  try {
    const PlannedPath safe = plan_path(viper, req);
    EXPECT_GE(worst_move(safe), -C.contact_tolerance_mm + dev) << "the checked path touches the head";
    EXPECT_GT(safe.rejected_moves, 0);
    EXPECT_GT(safe.searches, 1);
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no collision-free path"), std::string::npos) << m;
    EXPECT_TRUE(m.find("casing") != std::string::npos || m.find("handle") != std::string::npos ||
                m.find("link") != std::string::npos)
        << m;
  }
}

}  // namespace
}  // namespace cm::planning
