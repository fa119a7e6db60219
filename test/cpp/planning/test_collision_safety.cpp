// Collision safety of the planner (issue 12): the casing/handle sign conventions on a sphere, the
// checker against brute force, and the planted collision: a left-to-right trajectory whose tangential
// poses are clear, where the unchecked search returns a path that touches the head (shown by an
// independent dense check: points on casing and handle along the FK-sampled joint motion against the
// sphere's closed-form signed distance) and the checked search does not.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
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
    for (const auto& p : pts)
      best = std::min(best, (T.topLeftCorner<3, 3>() * p + T.topRightCorner<3, 1>() - centre).norm() - R);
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
  const double h0 = head.signed_distance((T * handle_end).head<3>()),
               h1 = head.signed_distance((P * handle_end).head<3>());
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
    T.topLeftCorner<3, 3>() =
        Eigen::AngleAxisd(M_PI * U(rng), Eigen::Vector3d(U(rng), U(rng), U(rng)).normalized()).toRotationMatrix();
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

// The planted collisions' set-up: the thesis-like left-to-right arc (Sec. 3.4.3.5) over a sphere head of
// radius 126 mm about the arc centre, so every tangential pose is 4 mm clear; poses 4..8 around the hand
// flip (keeps the tests short), started where the unchecked full path is at pose 3. worst_pose and
// worst_move: the independent dense check of a path's poses alone and of its moves (end points included).
struct PlantedArc {
  static constexpr double R = 126;
  robot::Robot viper = robot::Robot::load("adept-viper-s850");
  CoilCasing C;
  Eigen::Vector3d centre = ArcTrajectory{}.centre;
  headsurface::HeadSurface head{test::icosphere(5, R)};
  double dev = test::sphere_mesh_deviation(head.mesh(), R);
  Pose image_from_robot = Pose::Identity();
  PathRequest full = thesis_like_request(viper), req;
  PlantedArc() {
    image_from_robot.topRightCorner<3, 1>() = -centre;  // the head mesh is centred at the image origin
    req = full;
    req.start_deg = plan_path(viper, full).poses[2].q_deg;
    req.coil_poses.assign(full.coil_poses.begin() + 3, full.coil_poses.begin() + 8);
    req.head_distance_mm.assign(full.head_distance_mm.begin() + 3, full.head_distance_mm.begin() + 8);
  }
  double worst_pose(const PlannedPath& p) const {
    double worst = 1e300;
    for (const auto& v : p.poses)
      worst = std::min(worst, dense_clearance(viper, v.q_deg, v.q_deg, req.flange_to_coil, C, centre, R));
    return worst;
  }
  double worst_move(const PlannedPath& p) const {
    double worst = 1e300;
    robot::Joints prev = req.start_deg;
    for (const auto& v : p.poses) {
      worst = std::min(worst, dense_clearance(viper, prev, v.q_deg, req.flange_to_coil, C, centre, R));
      prev = v.q_deg;
    }
    return worst;
  }
};

// The planted collision in the joint motion: the unchecked optimal search (the old behaviour) makes the
// hand flip between poses 5 and 6 and that joint-interpolated move sweeps the casing 4 mm into the head;
// the checked search returns a path whose every move is clear by the independent dense check.
TEST(CollisionSafety, PlantedCollisionOldPathTouchesNewPathDoesNot) {
  PlantedArc P;
  PathRequest& req = P.req;
  const double tol = P.C.contact_tolerance_mm;
  for (const auto& T : req.coil_poses) {  // the tangential poses are clear
    EXPECT_GT(casing_clearance(P.head, P.image_from_robot * T, P.C).clearance_mm, 3);
    const Pose Ti = P.image_from_robot * T;
    EXPECT_NEAR(Ti.col(3).head<3>().norm() - P.R, 4, 1e-9);
  }
  const PlannedPath old = plan_path(P.viper, req);  // unchecked: what the old CLI commanded
  EXPECT_GT(P.worst_pose(old), -tol + P.dev);       // its poses are clear ...
  EXPECT_LT(P.worst_move(old), -tol - P.dev - 1) << "the unchecked path should touch the head";  // its moves not
  const CollisionChecker chk(P.head, {}, &P.viper, P.image_from_robot, req.flange_to_coil);
  req.collision = &chk;
  const PlannedPath safe = plan_path(P.viper, req);
  EXPECT_GE(P.worst_move(safe), -tol + P.dev) << "the checked path touches the head";
  EXPECT_GT(safe.rejected_moves, 0);
  EXPECT_GT(safe.searches, 1);
  EXPECT_GE(safe.value, old.value - 1e-9);  // optimal among fewer (the safe) paths
}

// The planted collision through the relaxation: the same arc with pitch relaxation over the full range
// (-60 ... 30 deg at every pose) and the rjm objective, whose relaxed optimum pitches by 20-30 deg here
// (coc's by 10). A pitch alpha brings the casing's bottom to 130 cos(alpha) mm from the centre, 3.8 mm
// into the sphere at 20 deg: the unchecked relaxed optimum commands such poses; the checked search
// removes them from the graph (rejected_candidates > 0) and every pose and move it returns is clear.
TEST(CollisionSafety, PlantedCollisionRelaxedCandidatesAreRemoved) {
  PlantedArc P;
  PathRequest& req = P.req;
  req.relax = true;
  req.objective = PathObjective::rjm;
  req.head_distance_mm.assign(5, 50.0);
  const double tol = P.C.contact_tolerance_mm;
  const PlannedPath old = plan_path(P.viper, req);
  ASSERT_TRUE(old.relaxed);
  bool pitched = false;
  for (const auto& v : old.poses) pitched = pitched || v.pitch_deg != 0;
  EXPECT_TRUE(pitched) << "the unchecked relaxed optimum should use pitched candidates";
  EXPECT_LT(P.worst_pose(old), -tol - P.dev - 1) << "an unchecked relaxed pose should touch the head";
  const CollisionChecker chk(P.head, {}, &P.viper, P.image_from_robot, req.flange_to_coil);
  req.collision = &chk;
  const PlannedPath safe = plan_path(P.viper, req);
  EXPECT_GT(safe.rejected_candidates, 0);
  EXPECT_GE(P.worst_pose(safe), -tol + P.dev) << "a checked pose touches the head";
  EXPECT_GE(P.worst_move(safe), -tol + P.dev) << "a checked move touches the head";
  EXPECT_GE(safe.value, old.value - 1e-9);
}

// The motion check skips samples that a checked neighbour's slack proves clear: its verdict equals
// checking every sample of the sampling (random moves around the planted arc, many of them colliding).
TEST(CollisionSafety, MotionCheckWithSkippingEqualsEverySample) {
  PlantedArc P;
  const PlannedPath old = plan_path(P.viper, P.req);
  const CollisionChecker chk(P.head, {}, &P.viper, P.image_from_robot, P.req.flange_to_coil);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-8, 8);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(old.poses.size()) - 1);
  int hits = 0, clear = 0;
  for (int k = 0; k < 16; ++k) {
    robot::Joints a = old.poses[pick(rng)].q_deg, b = old.poses[pick(rng)].q_deg;
    for (int j = 0; j < 6; ++j) a[j] += U(rng), b[j] += U(rng);
    const Contact c = chk.motion(a, b);
    bool any = false;
    for (double s : chk.motion_samples(a, b)) any = any || chk.joints(a + s * (b - a)).collides;
    EXPECT_EQ(c.collides, any) << k;
    if (c.collides) {
      EXPECT_TRUE(chk.joints(a + c.s * (b - a)).collides) << k;
    }
    (c.collides ? hits : clear)++;
  }
  EXPECT_GT(hits, 2);
  EXPECT_GT(clear, 2);
}

}  // namespace
}  // namespace cm::planning
