// Safety monitor ([Matthaeus2008] Sec. 3.5), force sensor (Sec. 3.5.1) and the realistic compensation loop
// (Sec. 3.4.4.3, 6.1.2): events fire at the documented bounds, a runaway robot is stopped within the
// distance of Eq. (3.34), a contact stops the approach within its bound and backs off 1 mm, the loop
// reproduces the trends of Tables 6.5/6.6, the Kalman predictor reduces the residual error, and a
// running trajectory follows the head and re-checks its moves (Sec. 3.4.4.1).
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "head_fixtures.h"
#include "planning/compensation_simulation.h"
#include "planning/force_sensor.h"
#include "planning/stop_distance.h"
#include "robot/forward_kinematics.h"

namespace cm::planning {
namespace {

struct LoopSetup {
  robot::Robot viper = robot::Robot::load("adept-viper-s850");
  CompensationScenario sc = thesis_step_scenario(viper);
  HeadMotionScript step(double amplitude, double speed) const {
    HeadMotionScript h;
    h.kind = HeadMotionKind::step;
    h.start = sc.head.start;
    const Pose coil = rigid_inverse(sc.frames.robot_from_tracker) * robot::forward_kinematics(viper, sc.start_deg) *
                      rigid_inverse(sc.frames.coil_from_flange);
    h.direction = h.start.topRightCorner<3, 1>() - coil.topRightCorner<3, 1>();
    h.amplitude_mm = amplitude, h.speed_mm_s = speed, h.t0_s = 0.5;
    return h;
  }
  LoopResult run(const HeadMotionScript& h, LoopSettings s) const {
    return simulate_compensation_loop(viper, sc.frames, sc.start_deg, h, s);
  }
};

bool has(const LoopResult& r, SafetyEventKind k) {
  for (const auto& e : r.events)
    if (e.kind == k) return true;
  return false;
}
const SafetyEvent* first(const LoopResult& r, SafetyEventKind k) {
  for (const auto& e : r.events)
    if (e.kind == k) return &e;
  return nullptr;
}

TEST(SafetyMonitor, RunawayIsStoppedWithinTheEq334Distance) {
  const LoopSetup S;
  HeadMotionScript still = S.step(0, 1);
  still.kind = HeadMotionKind::still;
  for (double v_max : {500.0, 1000.0, 3000.0})
    for (unsigned seed : {1u, 2u, 3u}) {
      LoopSettings s;
      s.duration_s = 2;
      s.fault_t_s = 1.0 + 0.37 / 60;  // between two readings
      s.fault_speed_mm_s = v_max;
      s.seed = seed;
      const LoopResult r = S.run(still, s);
      const SafetyEvent* e = first(r, SafetyEventKind::speed_disagreement);
      ASSERT_NE(e, nullptr) << v_max;
      EXPECT_GT(e->t_s, *s.fault_t_s);  // no false alarm before the fault
      EXPECT_EQ(r.velocity_average, moving_average_length(60, 0.1, 100));
      // Eq. (3.34): (n v_crit + 2 v_max) / f, plus what the tracker latency adds
      const double bound = moving_average_stop_distance_mm(r.velocity_average, 60, 100, v_max) + v_max * 0.01;
      EXPECT_NEAR(r.fault_bound_mm, bound, 1e-9);
      EXPECT_LE(r.fault_detection_distance_mm, bound) << v_max << " " << seed;
      EXPECT_GT(r.fault_detection_distance_mm, 0);
      EXPECT_TRUE(r.stopped);
    }
}

TEST(SafetyMonitor, MarkerLossFiresAfterTheBoundOnly) {
  const LoopSetup S;
  HeadMotionScript still = S.step(0, 1);
  still.kind = HeadMotionKind::still;
  LoopSettings s;
  s.duration_s = 2;
  s.dropouts = {{1.0, 1.2}};  // 0.2 s < 0.25 s: tolerated
  EXPECT_FALSE(S.run(still, s).stopped);
  s.dropouts = {{1.0, 1.6}};
  const LoopResult r = S.run(still, s);
  const SafetyEvent* e = first(r, SafetyEventKind::marker_lost);
  ASSERT_NE(e, nullptr);
  // the last reading before the loss is at <= 1.0 s (delivered 10 ms later); the event comes at the
  // first cycle more than 0.25 s after it
  EXPECT_GT(e->t_s - (1.0 - 1.0 / 60 + 0.01), 0.25);
  EXPECT_LE(e->t_s - (1.0 - 1.0 / 60 + 0.01), 0.25 + 1.0 / 60 + 1e-9);
  EXPECT_TRUE(r.stopped);
}

TEST(SafetyMonitor, HeadFasterThanTheBoundStops) {
  const LoopSetup S;
  LoopSettings s;
  s.duration_s = 2;
  s.safety.joint_speed_fraction = 1;
  EXPECT_FALSE(has(S.run(S.step(20, 150), s), SafetyEventKind::head_too_fast));  // 150 < 300 mm/s
  const LoopResult r = S.run(S.step(50, 600), s);
  const SafetyEvent* e = first(r, SafetyEventKind::head_too_fast);
  ASSERT_NE(e, nullptr);
  EXPECT_GT(e->value, 300);
  // detected while the head moves: the n-reading average reaches the bound within n + 1 cycles
  EXPECT_LE(e->t_s, 0.5 + (r.velocity_average + 1) / 60.0 + 0.01 + 1e-9);
}

TEST(ForceSensor, ContactStopsWithinTheBoundAndBacksOff) {
  const ForceSensorModel m;
  ApproachSettings a;  // 10 mm above, the scalp 2 mm nearer than planned, 5 mm/s, tilted 30 deg
  const ApproachResult r = simulate_contact_approach(m, a);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, SafetyEventKind::contact_stop);
  EXPECT_GT(r.detect_time_s, r.contact_time_s);
  EXPECT_LE(r.max_penetration_mm, r.penetration_bound_mm);
  EXPECT_TRUE(r.backed_off);
  // backed off 1 mm from where it stopped: clear of the scalp again by 1 mm - the stop depth
  EXPECT_NEAR(r.final_distance_mm, m.back_off_mm - r.max_penetration_mm, 1e-9);
  EXPECT_GT(r.final_distance_mm, 0);
  // fast approach into a stiff contact: emergency stop
  ForceSensorModel stiff = m;
  stiff.contact_stiffness_N_per_mm = 20;
  a.speed_mm_s = 100;
  const ApproachResult e = simulate_contact_approach(stiff, a);
  ASSERT_FALSE(e.events.empty());
  EXPECT_EQ(e.events[0].kind, SafetyEventKind::contact_emergency);
  // the weight baseline: without it, a tilted 1.5 kg coil looks like a contact before it touches
  ApproachSettings nb;
  nb.use_baseline = false;
  const ApproachResult f = simulate_contact_approach(m, nb);
  ASSERT_FALSE(f.events.empty());
  EXPECT_TRUE(f.contact_time_s < 0 || f.detect_time_s < f.contact_time_s);
  EXPECT_THROW(simulate_contact_approach(m, ApproachSettings{0, 2, 5}), InputError);
}

TEST(CompensationLoop, TrendsOfTables65And66) {
  const LoopSetup S;
  const HeadMotionScript h = S.step(100, 1000);
  auto run = [&](double speed, int av) {
    LoopSettings s;
    s.duration_s = speed < 0.05 ? 12 : 5;
    s.speed_fraction = s.acceleration_fraction = speed;
    s.safety.joint_speed_fraction = 1;
    s.safety.max_coil_speed_mm_s = 1e5;
    s.safety.max_head_speed_mm_s = 0;
    s.average = av;
    return S.run(h, s);
  };
  const LoopResult slow = run(0.03, 1), fast = run(1.0, 1);
  ASSERT_GT(slow.latency_s, 0);
  ASSERT_GT(fast.latency_s, 0);
  EXPECT_GT(slow.latency_s, fast.latency_s);                      // Table 6.5: latency falls as the speed rises
  EXPECT_GT(slow.compensation_time_s, fast.compensation_time_s);  // Table 6.6 rows
  const LoopResult f1 = run(1.0, 1), f30 = run(1.0, 30);
  EXPECT_GT(f30.compensation_time_s, f1.compensation_time_s);  // averaging costs time at high speed ...
  const LoopResult m1 = run(0.1, 1), m10 = run(0.1, 10);
  // ... and little at 10 % (Table 6.6: 1934 vs 2139 ms)
  EXPECT_LT(std::abs(m10.compensation_time_s - m1.compensation_time_s), 0.5 * m1.compensation_time_s);
  EXPECT_GT(fast.loop_rate_hz, 5);
}

TEST(CompensationLoop, KalmanPredictionCutsTheResidualOfAnOscillation) {
  const LoopSetup S;
  HeadMotionScript h = S.step(5, 1);
  h.kind = HeadMotionKind::oscillation;
  h.period_s = 2;
  LoopSettings s;
  s.duration_s = 6;
  s.speed_fraction = s.acceleration_fraction = 0.5;
  s.safety.joint_speed_fraction = 1;
  s.average = 3;
  const LoopResult plain = S.run(h, s);
  s.predict = true;
  const LoopResult pred = S.run(h, s);
  EXPECT_LT(pred.rms_error_mm, 0.8 * plain.rms_error_mm);
}

// Sec. 3.4.4.1: the interpolation poses are defined in the head frame, so a trajectory run while the
// head steps 20 mm still ends on the target relative to the head; every move is re-checked where the
// head is, and a pose inside the head stops the robot before it moves there.
TEST(CompensationLoop, RetargetingFollowsTheHeadAndRechecksEveryMove) {
  const LoopSetup S;
  const Eigen::Vector3d axis(0.3, 1, 0.2);
  std::vector<Pose> traj;
  for (int k = 1; k <= 4; ++k) {
    Pose R = Pose::Identity();
    R.topLeftCorner<3, 3>() = Eigen::AngleAxisd(k * 4 * M_PI / 180, axis.normalized()).toRotationMatrix();
    traj.push_back(R * S.sc.frames.head_from_coil);  // about the head-marker origin (the head centre)
  }
  const headsurface::HeadSurface head(test::icosphere(4, 100));  // head frame = image frame
  const CollisionChecker checker(head, {}, &S.viper, Pose::Identity(), rigid_inverse(S.sc.frames.coil_from_flange));
  LoopSettings s;
  s.duration_s = 6;
  s.speed_fraction = s.acceleration_fraction = 0.25;
  s.safety.joint_speed_fraction = 1;
  s.head_trajectory = traj;
  s.collision = &checker;
  const LoopResult r = S.run(S.step(20, 20), s);
  EXPECT_FALSE(r.stopped);
  EXPECT_EQ(r.trajectory_poses_reached, 4);
  EXPECT_LT(r.final_error_mm, 0.5);  // on the last pose, relative to the moved head
  // a pose 40 mm nearer the head centre (inside the 100 mm head): refused before moving there
  traj[2].topRightCorner<3, 1>() *= 90.0 / 130.0;
  s.head_trajectory = traj;
  const LoopResult c = S.run(S.step(20, 20), s);
  const SafetyEvent* e = first(c, SafetyEventKind::collision);
  ASSERT_NE(e, nullptr);
  EXPECT_NE(e->detail.find("trajectory pose 3"), std::string::npos) << e->detail;
  EXPECT_EQ(c.trajectory_poses_reached, 2);
}

TEST(CompensationLoop, BadInputIsRefused) {
  const LoopSetup S;
  LoopSettings s;
  s.speed_fraction = 0;
  EXPECT_THROW(S.run(S.step(10, 100), s), InputError);
  s = {};
  s.tracker_rate_hz = -1;
  EXPECT_THROW(S.run(S.step(10, 100), s), InputError);
  s = {};
  HeadMotionScript h = S.step(10, 100);
  h.start(0, 3) = std::nan("");
  EXPECT_THROW(S.run(h, s), InputError);
  s.safety.max_marker_loss_s = 0;
  EXPECT_THROW(S.run(S.step(10, 100), s), InputError);
}

}  // namespace
}  // namespace cm::planning
