// Path planning on the robot: the thesis-like left-to-right example (Sec. 3.4.3.5), solver agreement
// on real IK layers, pitch relaxation ranges, the two-step strategy, and unreachable-pose messages.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "planning/arc_trajectory.h"
#include "planning/orientation_change.h"
#include "planning/path_planning.h"
#include "robot/forward_kinematics.h"

using namespace cm::planning;
using cm::robot::Robot;

namespace {
// Largest per-step coil orientation change S (deg) and the |joint 5| at the step with a hand flip.
struct StepStats {
  double max_S = 0;
  double flip_j5 = -1;  // |j5| before the configuration change, -1 when none
};
StepStats step_stats(const Robot& r, const PathRequest& req, const PlannedPath& p) {
  StepStats st;
  cm::robot::Joints prev = req.start_deg;
  int prev_cfg = cm::robot::configuration_of(r, prev);
  for (const auto& v : p.poses) {
    st.max_S =
        std::max(st.max_S, orientation_change_deg(r, req.flange_to_coil.topLeftCorner<3, 3>(), prev, v.q_deg, 256));
    if (v.configuration != prev_cfg) st.flip_j5 = std::abs(prev[4]);
    prev = v.q_deg;
    prev_cfg = v.configuration;
  }
  return st;
}
}  // namespace

// Acceptance: the greedy path shows the large wrist flip (driven into the joint-6 limit, then a
// hand flip at |j5| ~ 30 deg with ~90 deg of coil rotation); the optimal coc path flips near the
// hand singularity and keeps every step small.
TEST(PathPlanning, ThesisLikeGreedyFlipsOptimalDoesNot) {
  const Robot r = Robot::load("adept-viper-s850");
  PathRequest req = thesis_like_request(r);
  req.objective = PathObjective::rjm;
  req.solver = PathSolver::greedy;
  const PlannedPath greedy = plan_path(r, req);
  req.objective = PathObjective::coc;
  req.solver = PathSolver::optimal;
  const PlannedPath optimal = plan_path(r, req);
  const auto g = step_stats(r, req, greedy), o = step_stats(r, req, optimal);
  EXPECT_GT(g.max_S, 80);
  EXPECT_GT(g.flip_j5, 25);
  EXPECT_LT(o.max_S, 35);
  EXPECT_GE(o.flip_j5, 0);   // it still changes the hand state ...
  EXPECT_LT(o.flip_j5, 20);  // ... but near the singularity
  EXPECT_EQ(greedy.poses.back().configuration, optimal.poses.back().configuration);
  // relaxation (ranges from the head distances) can only improve, and the end pose stays tangential
  req.relax = true;
  const PlannedPath relaxed = plan_path(r, req);
  EXPECT_LE(relaxed.value, optimal.value + 1e-9);
  EXPECT_EQ(relaxed.poses.back().pitch_deg, 0);
}

TEST(PathPlanning, SolversAgreeOnRealLayers) {
  const Robot r = Robot::load("adept-viper-s850");
  PathRequest req = thesis_like_request(r);
  req.relax = true;
  req.configuration_mask = 0xFF;
  for (auto objective : {PathObjective::rjm, PathObjective::coc}) {
    req.objective = objective;
    req.solver = PathSolver::dp;
    const double dp = plan_path(r, req).value;
    req.solver = PathSolver::graph;
    EXPECT_EQ(plan_path(r, req).value, dp);
    req.solver = PathSolver::optimal;
    const PlannedPath lazy = plan_path(r, req);
    EXPECT_EQ(lazy.value, dp);
    req.solver = PathSolver::greedy;
    EXPECT_GE(plan_path(r, req).value, dp);
    EXPECT_GT(lazy.layer_sizes[1], 1);
  }
}

TEST(PitchRelaxation, RangeShrinksToZeroAtTheHead) {
  PitchRelaxation rel;  // -60..30 step 10, full range from 50 mm
  EXPECT_EQ(pitch_candidates(rel, 0), std::vector<double>{0});
  EXPECT_EQ(pitch_candidates(rel, 1000).size(), 10u);                                 // A = 10
  EXPECT_EQ(pitch_candidates(rel, 25), (std::vector<double>{0, -30, -20, -10, 10}));  // [-30, 15]
  // About the axis across the handle (package x = [Matthaeus2008] y, footnote 10): Rot_x(90) takes y to z.
  const cm::Pose T = relax_pitch(cm::Pose::Identity(), 90);
  EXPECT_NEAR(T(2, 1), 1, 1e-12);
  EXPECT_NEAR(T(0, 0), 1, 1e-12);
  // alpha > 0: the handle end (+y) moves into the head (+z), the front rim (-y) away from it.
  const cm::Pose P = relax_pitch(cm::Pose::Identity(), 20);
  EXPECT_NEAR((P * Eigen::Vector4d(0, 100, 0, 1)).z(), 100 * std::sin(20 * M_PI / 180), 1e-12);
  EXPECT_NEAR((P * Eigen::Vector4d(0, -45, 0, 1)).z(), -45 * std::sin(20 * M_PI / 180), 1e-12);
}

TEST(PathPlanning, TwoStepRelaxesOnlyWhenNeeded) {
  const Robot r = Robot::load("adept-viper-s850");
  PathRequest req = thesis_like_request(r);
  req.objective = PathObjective::coc;
  const PlannedPath easy = plan_path_two_step(r, req, 90);
  EXPECT_FALSE(easy.relaxed);
  const PlannedPath hard = plan_path_two_step(r, req, 25);
  EXPECT_TRUE(hard.relaxed);
  EXPECT_LE(hard.value, 25);
  try {
    plan_path_two_step(r, req, 1);
    FAIL();
  } catch (const cm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("infeasible trajectory"), std::string::npos) << e.what();
  }
}

TEST(PathPlanning, UnreachablePoseIsNamedWithItsReason) {
  const Robot r = Robot::load("adept-viper-s850");
  PathRequest req = thesis_like_request(r);
  req.coil_poses[2](0, 3) += 2000;  // far outside the workspace
  try {
    plan_path(r, req);
    FAIL();
  } catch (const cm::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("pose 3 of 10"), std::string::npos) << m;
    EXPECT_NE(m.find("workspace"), std::string::npos) << m;
  }
  req = thesis_like_request(r);
  Robot narrow = r;
  narrow.upper_deg[4] = narrow.lower_deg[4] = 0;  // joint 5 locked: pose 1 needs |j5| > 0
  narrow.lower_deg[4] = -1e-3;
  narrow.upper_deg[4] = 1e-3;
  req.start_deg[4] = 0;
  try {
    plan_path(narrow, req);
    FAIL();
  } catch (const cm::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("pose 1 of 10"), std::string::npos) << m;
    EXPECT_NE(m.find("joint limit"), std::string::npos) << m;
  }
}
