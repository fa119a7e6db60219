#pragma once
// A closed-loop run of motion compensation ([Matthaeus2008] Sec. 3.4.4.3) against simulated head motion: at
// every tracker reading the ring-buffer average of ^T T_H goes through Eq. (3.29) and one
// compensation_step; the robot is ideal (reaches each commanded joint vector before the next reading).
// Reports the coil's final deviation from ^H T_C relative to the TRUE head, and what was commanded.
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/describe.h"
#include "planning/collision_check.h"
#include "planning/motion_compensation.h"
#include "planning/pose_predictor.h"
#include "planning/safety_monitor.h"
#include "planning/simulated_robot.h"
#include "planning/simulated_tracking.h"

namespace cm::planning {

struct CompensationRun {
  double final_error_mm = 0, final_error_deg = 0;
  int updates = 0, moved = 0, refused = 0;
  bool configuration_changed = false;
  double max_joint_step_deg = 0;
  robot::Joints final_q_deg;
  double head_shift_mm = 0, head_rotation_deg = 0;
};
CM_DESCRIBE(CompensationRun, "closed-loop motion compensation on a simulated head motion",
            (final_error_mm, "coil vs target, relative to the true head"), (final_error_deg), (updates), (moved),
            (refused), (configuration_changed, "a commanded joint vector left the start configuration"),
            (max_joint_step_deg), (final_joints_deg, &CompensationRun::final_q_deg, ""),
            (head_shift_mm, "the simulated head motion"), (head_rotation_deg, "the simulated head motion"))

CompensationRun simulate_compensation(const robot::Robot& robot, const CompensationFrames& frames,
                                      const robot::Joints& start_deg, const HeadMotion& head, SimulatedTracker& tracker,
                                      size_t average_window, double duration_s, const robot::Joints& max_step_deg,
                                      const robot::Joints& alpha);

// The example used by tests and `bench plan`: Viper s850, coil 100 mm in front of the flange above the
// head of arc_trajectory.h (arc angle 60 deg), the head marker at the head centre (130 mm from the
// coil), a tracker 1.2 m away; the head shifts 10 mm and turns 5 deg between t = 0.5 s and 1.5 s.
struct CompensationScenario {
  CompensationFrames frames;
  robot::Joints start_deg;
  HeadMotion head;
};
CompensationScenario example_compensation_scenario(const robot::Robot& viper);

// ---------------------------------------------------------------------------------------------------
// The realistic loop (issue 12; [Matthaeus2008] Sec. 3.4.4.3, 6.1.2): `corticomap simulate compensation`.
//  - tracker: readings at tracker_rate_hz of the head marker and of a coil marker (Gaussian jitter
//    tracker_jitter_mm / _deg, delivered tracker_latency_s later), lost with dropout_probability per
//    reading and during the dropout windows [t0, t1);
//  - every delivered head reading enters the ring buffer (PoseAverage, `average` readings);
//  - the controller works in strict order as [Matthaeus2008]'s (head tracking, then one robot move): when
//    the robot is at rest it takes the latest estimate of ^T T_H (the ring-buffer mean, or with
//    `predict` the constant-velocity Kalman filter extrapolated by the prediction horizon), computes
//    Eq. (3.29), the nearest solution (compensation_step: configuration flips and joint steps above
//    max_step_deg are refused) and commands a move (simulated_robot.h) that starts command_latency_s
//    later; joint speeds are capped at min(speed_fraction, safety.joint_speed_fraction) of the maxima,
//    the coil speed at safety.max_coil_speed_mm_s; the next command follows the move's end;
//  - the safety monitor (safety_monitor.h) sees every tracker cycle; an emergency event brakes the
//    robot (full deceleration) and ends the compensation;
//  - an optional runaway fault: from fault_t_s the coil drifts from where it was commanded at
//    fault_speed_mm_s along fault_direction (the robot does not do what it is told);
//  - trajectory (re-targeting, Sec. 3.4.4.1): instead of holding ^H T_C, the coil visits the poses
//    head_trajectory (^H T_C^i, defined in the head frame) one move each; before each move the pose is
//    mapped with the current head estimate, the nearest solution in the path's configuration taken,
//    and the joint-interpolated move re-checked for collision (with `collision` set: the head model in
//    the head frame); a colliding move stops the robot with a `collision` event.
// Reported: residual coil-to-target error (relative to the TRUE head) over time, latency (head
// motion start -> the coil moved by more than max(move_threshold_mm, 3 x the RMS of its jitter-driven
// motion at rest), [Matthaeus2008]'s criterion), compensation time (head motion end -> the error stays below
// max(settle_mm, 3 x its RMS at rest)), loop rate, and every safety event. Deterministic for a seed.
struct LoopSettings {
  double duration_s = 4;
  double tracker_rate_hz = 60, tracker_jitter_mm = 0.1, tracker_jitter_deg = 0.1, tracker_latency_s = 0.01;
  double dropout_probability = 0;
  std::vector<std::pair<double, double>> dropouts;
  int average = 5;
  bool predict = false;
  PredictorSettings predictor;
  double prediction_horizon_s = -1;  // < 0: the reading's age + command latency + the last move's duration
  double speed_fraction = 0.1, acceleration_fraction = 0.1, command_latency_s = 0.02;
  robot::Joints max_step_deg = robot::Joints::Constant(45);
  SafetyLimits safety;
  double sample_rate_hz = 200;
  double move_threshold_mm = 0.3, settle_mm = 0.5;
  std::optional<double> fault_t_s;
  double fault_speed_mm_s = 1000;
  Eigen::Vector3d fault_direction = Eigen::Vector3d::UnitX();
  std::vector<Pose> head_trajectory;            // ^H T_C^i for the re-targeting mode (empty: hold head_from_coil)
  const CollisionChecker* collision = nullptr;  // image = head frame, robot base = robot frame
  std::uint64_t seed = 1;
  void validate() const;
};

struct LoopSample {
  double t_s = 0, error_mm = 0, error_deg = 0, head_offset_mm = 0, coil_offset_mm = 0;
};

struct LoopResult {
  std::vector<LoopSample> samples;
  std::vector<SafetyEvent> events;
  double latency_s = -1, compensation_time_s = -1;
  double loop_rate_hz = 0;
  int loops = 0, moves = 0, refused = 0;
  double rms_error_mm = 0, max_error_mm = 0, final_error_mm = 0, rms_error_deg = 0;
  bool stopped = false;
  double stop_t_s = -1;
  int velocity_average = 0;
  double fault_detection_distance_mm = -1, fault_bound_mm = -1, fault_total_distance_mm = -1;
  int trajectory_poses_reached = 0;
};
CM_DESCRIBE(LoopResult, "planning.simulate_compensation_loop", (latency_s, "-1: not reached"),
            (compensation_time_s, "-1: not reached"), (loop_rate_hz), (loops), (moves), (refused), (rms_error_mm),
            (max_error_mm), (final_error_mm), (rms_error_deg), (stopped, "a safety monitor stopped the robot"),
            (stop_t_s), (velocity_average, "n of the speed monitor"),
            (fault_detection_distance_mm, "runaway fault: distance beyond the commanded position until detection"),
            (fault_bound_mm, "Eq. 3.34's bound"), (fault_total_distance_mm, "after braking"),
            (trajectory_poses_reached))

// The compensation loop for frames/start joints (as in the scenario above) against a head script.
LoopResult simulate_compensation_loop(const robot::Robot& robot, const CompensationFrames& frames,
                                      const robot::Joints& start_deg, const HeadMotionScript& head,
                                      const LoopSettings& settings);
nlohmann::json to_json(const LoopResult& r, bool with_samples = true);

// The scenario of [Matthaeus2008]'s Sec. 6.1.2 experiment on the example set-up: the head marker (at the
// head centre, 130 mm from the coil) steps by amplitude_mm away from the coil at speed_mm_s.
CompensationScenario thesis_step_scenario(const robot::Robot& viper);

// `corticomap simulate compensation` and Python's simulate_compensation_loop: the loop on that example
// set-up, the head script starting at its head pose and moving along `direction` (tracker frame; default:
// away from the coil, as in the experiment). InputError when the robot cannot reach the set-up.
LoopResult simulate_example_loop(const robot::Robot& robot, HeadMotionScript head,
                                 const std::optional<Eigen::Vector3d>& direction, const LoopSettings& settings);

}  // namespace cm::planning
