#include "planning/compensation_simulation.h"

#include "planning/arc_trajectory.h"
#include "planning/pose_average.h"
#include "robot/inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/input_error.h"
#include "core/json_members.h"
#include "planning/stop_distance.h"
#include "robot/forward_kinematics.h"

namespace cm::planning {

CompensationRun simulate_compensation(const robot::Robot& robot, const CompensationFrames& f,
                                      const robot::Joints& start, const HeadMotion& head, SimulatedTracker& tracker,
                                      size_t window, double duration_s, const robot::Joints& max_step,
                                      const robot::Joints& alpha) {
  CompensationRun run;
  run.head_shift_mm = head.shift_mm.norm();
  run.head_rotation_deg = head.rotation_deg;
  robot::Joints q = start;
  const int config = robot::configuration_of(robot, q);
  PoseAverage average(window);
  const int steps = static_cast<int>(duration_s / tracker.period_s());
  for (int k = 0; k <= steps; ++k) {
    average.add(tracker.read(head.at(k * tracker.period_s())));
    const auto step = compensation_step(robot, q, compensation_flange_pose(f, average.mean()), max_step, alpha);
    ++run.updates;
    if (step.moved) {
      run.max_joint_step_deg = std::max(run.max_joint_step_deg, (step.q_deg - q).cwiseAbs().maxCoeff());
      q = step.q_deg;
      ++run.moved;
    } else {
      ++run.refused;
    }
    if (robot::configuration_of(robot, q) != config) run.configuration_changed = true;
  }
  const Pose coil = robot::forward_kinematics(robot, q) * rigid_inverse(f.coil_from_flange);
  const Pose rel = rigid_inverse(f.robot_from_tracker * head.at(steps * tracker.period_s())) * coil;
  run.final_error_mm = (rel.topRightCorner<3, 1>() - f.head_from_coil.topRightCorner<3, 1>()).norm();
  run.final_error_deg =
      Eigen::AngleAxisd(Eigen::Matrix3d(rel.topLeftCorner<3, 3>().transpose() * f.head_from_coil.topLeftCorner<3, 3>()))
          .angle() *
      180.0 / M_PI;
  run.final_q_deg = q;
  return run;
}

namespace {
Pose make_pose(double rx_deg, double rz_deg, const Eigen::Vector3d& t) {
  Pose T = Pose::Identity();
  T.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(rz_deg * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(rx_deg * M_PI / 180, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  T.topRightCorner<3, 1>() = t;
  return T;
}
}  // namespace

CompensationScenario example_compensation_scenario(const robot::Robot& viper) {
  CompensationScenario s;
  s.frames.robot_from_tracker = make_pose(0, 30, {1200, -300, 400});
  Pose flange_to_coil = Pose::Identity();
  flange_to_coil(2, 3) = 100;
  s.frames.coil_from_flange = rigid_inverse(flange_to_coil);
  const Pose coil_in_robot = arc_coil_pose(ArcTrajectory{}, 60);
  // the head marker at the head centre, so the lever from marker to coil is the arc radius (130 mm),
  // like the ~10 cm of [Matthaeus2008] (Sec. 3.4.4.3)
  s.head.start = rigid_inverse(s.frames.robot_from_tracker) * make_pose(-20, 170, ArcTrajectory{}.centre);
  s.head.shift_mm = Eigen::Vector3d(6, -5, 5.916).normalized() * 10;
  s.head.axis = Eigen::Vector3d(0.3, 1, 0.2);
  s.head.rotation_deg = 5;
  s.head.t0_s = 0.5;
  s.head.duration_s = 1.0;
  s.frames.head_from_coil = rigid_inverse(s.frames.robot_from_tracker * s.head.start) * coil_in_robot;
  for (const auto& sol : robot::inverse_kinematics(viper, coil_in_robot * s.frames.coil_from_flange))
    if (sol.configuration == 0) {
      s.start_deg = sol.q_deg;
      return s;
    }
  throw std::logic_error("example_compensation_scenario: start pose unreachable (not the Viper s850?)");
}

}  // namespace cm::planning

// ---------------------------------------------------------------------------------------------------
namespace cm::planning {

namespace {
constexpr double kFaultBrakeMmS2 = 20000;  // a runaway's Cartesian braking once stopped (2 g)

double rotation_angle_deg(const Eigen::Matrix3d& R) {
  return std::acos(std::clamp((R.trace() - 1) / 2, -1.0, 1.0)) * 180 / M_PI;
}
}  // namespace

void LoopSettings::validate() const {
  auto pos = [](double x) { return std::isfinite(x) && x > 0; };
  auto nonneg = [](double x) { return std::isfinite(x) && x >= 0; };
  if (!pos(duration_s) || !pos(tracker_rate_hz) || !pos(sample_rate_hz))
    throw InputError("loop simulation: duration, tracker rate and sample rate must be > 0");
  if (!nonneg(tracker_jitter_mm) || !nonneg(tracker_jitter_deg) || !nonneg(tracker_latency_s) ||
      !nonneg(command_latency_s))
    throw InputError("loop simulation: jitters and latencies must be finite numbers >= 0");
  if (!(dropout_probability >= 0 && dropout_probability < 1))
    throw InputError("loop simulation: the dropout probability must lie in [0, 1)");
  for (const auto& [a, b] : dropouts)
    if (!std::isfinite(a) || !std::isfinite(b) || !(b > a))
      throw InputError("loop simulation: a dropout window needs t0 < t1");
  if (average < 1) throw InputError("loop simulation: the pose average needs at least 1 reading");
  if (!(speed_fraction > 0 && speed_fraction <= 1) || !(acceleration_fraction > 0 && acceleration_fraction <= 1))
    throw InputError("loop simulation: speed and acceleration fractions must lie in (0, 1]");
  if (!(max_step_deg.minCoeff() > 0) || !max_step_deg.allFinite())
    throw InputError("loop simulation: per-update joint limits must be > 0");
  if (!pos(move_threshold_mm) || !pos(settle_mm)) throw InputError("loop simulation: thresholds must be > 0 mm");
  if (fault_t_s && (!std::isfinite(*fault_t_s) || !pos(fault_speed_mm_s) || fault_direction.norm() == 0 ||
                    !fault_direction.allFinite()))
    throw InputError("loop simulation: the fault needs a finite time, a speed > 0 and a direction");
  if (!std::isfinite(prediction_horizon_s)) throw InputError("loop simulation: the prediction horizon must be finite");
  for (const auto& T : head_trajectory)
    if (!T.allFinite()) throw InputError("loop simulation: a trajectory pose is not finite");
  safety.validate();
}

CompensationScenario thesis_step_scenario(const robot::Robot& viper) { return example_compensation_scenario(viper); }

LoopResult simulate_example_loop(const robot::Robot& robot, HeadMotionScript head,
                                 const std::optional<Eigen::Vector3d>& direction, const LoopSettings& settings) {
  CompensationScenario sc;
  try {
    sc = thesis_step_scenario(robot);
  } catch (const std::logic_error&) {
    throw InputError("robot " + robot.name +
                     ": the example set-up (thesis_step_scenario) is only reachable by "
                     "adept-viper-s850");
  }
  head.start = sc.head.start;
  const Pose coil = rigid_inverse(sc.frames.robot_from_tracker) * robot::forward_kinematics(robot, sc.start_deg) *
                    rigid_inverse(sc.frames.coil_from_flange);
  head.direction = direction.value_or(head.start.topRightCorner<3, 1>() - coil.topRightCorner<3, 1>());
  return simulate_compensation_loop(robot, sc.frames, sc.start_deg, head, settings);
}

LoopResult simulate_compensation_loop(const robot::Robot& robot, const CompensationFrames& f,
                                      const robot::Joints& start, const HeadMotionScript& head, const LoopSettings& S) {
  S.validate();
  head.validate();
  if (!start.allFinite() || !robot::within_limits(robot, start, 1e-6))
    throw InputError("loop simulation: the start joints are not finite or outside the joint limits");
  const RobotDynamics dyn = robot_dynamics(robot, std::min(S.speed_fraction, S.safety.joint_speed_fraction),
                                           S.acceleration_fraction, S.command_latency_s);
  RobotDynamics full = dyn;
  full.speed_fraction = full.acceleration_fraction = 1;
  SafetyMonitor monitor(S.safety, S.tracker_rate_hz, S.tracker_jitter_mm);
  SimulatedTracker head_tracker(S.tracker_rate_hz, S.tracker_jitter_mm, S.tracker_jitter_deg, S.seed);
  SimulatedTracker coil_tracker(S.tracker_rate_hz, S.tracker_jitter_mm, 0, S.seed + 1);
  std::mt19937_64 drop_rng(S.seed + 2);
  std::uniform_real_distribution<double> U(0, 1);
  PoseAverage average(static_cast<size_t>(S.average));
  PredictorSettings ps = S.predictor;
  ps.measurement_sigma_mm = std::max(1e-3, S.tracker_jitter_mm);
  ps.measurement_sigma_deg = std::max(1e-3, S.tracker_jitter_deg);
  PosePredictor predictor(ps);
  const Pose T_RT = f.robot_from_tracker, T_TR = rigid_inverse(T_RT), E_T_C = rigid_inverse(f.coil_from_flange);
  const bool trajectory = !S.head_trajectory.empty();

  LoopResult r;
  r.velocity_average = monitor.velocity_average();
  JointMove move = plan_joint_move(dyn, start, start, 0);
  double ready_t = 0, fault_stop_t = -1;
  bool estopped = false;
  size_t pose_index = 0;
  bool advance_pending = false, split_piece = false, final_reached = false;
  double last_move_s = 0;
  Pose target = trajectory ? S.head_trajectory[0] : f.head_from_coil;
  std::string last_refusal;

  auto fault_offset = [&](double t) -> Eigen::Vector3d {
    if (!S.fault_t_s || t <= *S.fault_t_s) return Eigen::Vector3d::Zero();
    const double v = S.fault_speed_mm_s;
    double d;
    if (fault_stop_t < 0 || t <= fault_stop_t)
      d = v * (t - *S.fault_t_s);
    else {
      const double u = std::min(t - fault_stop_t, v / kFaultBrakeMmS2);
      d = v * (fault_stop_t - *S.fault_t_s) + v * u - 0.5 * kFaultBrakeMmS2 * u * u;
    }
    return d * S.fault_direction.normalized();
  };
  auto coil_commanded = [&](double t) { return Pose(T_TR * robot::forward_kinematics(robot, move.q_at(t)) * E_T_C); };
  auto coil_true = [&](double t) {
    Pose c = coil_commanded(t);
    c.topRightCorner<3, 1>() += fault_offset(t);
    return c;
  };
  const Pose head0 = head.at(0), coil0 = coil_true(0);
  const double period = 1 / S.tracker_rate_hz, dts = 1 / S.sample_rate_hz;
  int next_sample = 0;
  auto emit_samples_until = [&](double t_end) {
    for (; next_sample * dts < t_end && next_sample * dts <= S.duration_s + 1e-12; ++next_sample) {
      const double t = next_sample * dts;
      const Pose H = head.at(t), C = coil_true(t);
      const Pose rel = rigid_inverse(H) * C;
      LoopSample s;
      s.t_s = t;
      s.error_mm = (rel.topRightCorner<3, 1>() - target.topRightCorner<3, 1>()).norm();
      s.error_deg = rotation_angle_deg(target.topLeftCorner<3, 3>().transpose() * rel.topLeftCorner<3, 3>());
      s.head_offset_mm = (H.topRightCorner<3, 1>() - head0.topRightCorner<3, 1>()).norm();
      s.coil_offset_mm = (C.topRightCorner<3, 1>() - coil0.topRightCorner<3, 1>()).norm();
      r.samples.push_back(s);
    }
  };
  auto emergency = [&](const SafetyEvent& e) {
    r.events.push_back(e);
    move = stop_move(full, move, e.t_s);
    estopped = r.stopped = true;
    r.stop_t_s = e.t_s;
    if (S.fault_t_s && e.t_s > *S.fault_t_s) {
      fault_stop_t = e.t_s;
      r.fault_detection_distance_mm = S.fault_speed_mm_s * (e.t_s - *S.fault_t_s);
      r.fault_total_distance_mm =
          r.fault_detection_distance_mm + S.fault_speed_mm_s * S.fault_speed_mm_s / (2 * kFaultBrakeMmS2);
    }
  };

  for (int k = 1; k * period + S.tracker_latency_s <= S.duration_s + 1e-12; ++k) {
    const double tk = k * period, td = tk + S.tracker_latency_s;
    emit_samples_until(td);
    bool visible = U(drop_rng) >= S.dropout_probability;
    for (const auto& [a, b] : S.dropouts)
      if (tk >= a && tk < b) visible = false;
    std::optional<Pose> head_reading;
    std::optional<Eigen::Vector3d> head_pos, coil_pos;
    if (visible) {
      head_reading = head_tracker.read(head.at(tk));
      head_pos = head_reading->topRightCorner<3, 1>().eval();
      coil_pos = coil_tracker.read(coil_true(tk)).topRightCorner<3, 1>().eval();
    }
    if (!estopped) {
      const Eigen::Vector3d cmd = coil_commanded(tk).topRightCorner<3, 1>();
      if (auto e = monitor.update(td, head_pos, coil_pos, cmd)) emergency(*e);
    }
    if (head_reading) {
      average.add(*head_reading);
      predictor.update(tk, *head_reading);
    }
    if (estopped || td < ready_t - 1e-12 || average.size() == 0) continue;
    // The robot is at rest: one loop iteration (head estimate -> command).
    ++r.loops;
    if (trajectory && advance_pending) {
      advance_pending = false;
      if (pose_index + 1 < S.head_trajectory.size()) {
        ++r.trajectory_poses_reached;
        target = S.head_trajectory[++pose_index];
      } else if (!final_reached) {
        final_reached = true;
        ++r.trajectory_poses_reached;
      }
    }
    // The prediction horizon: from the reading to when the robot will be there (the reading's age, the
    // command latency and the duration of the last move).
    const double h =
        S.prediction_horizon_s >= 0 ? S.prediction_horizon_s : (td - tk) + S.command_latency_s + last_move_s;
    const Pose est = S.predict ? predictor.predict(tk + h) : average.mean();
    CompensationFrames cf = f;
    cf.head_from_coil = target;
    const Pose flange = compensation_flange_pose(cf, est);
    const robot::Joints q_now = move.q_at(td);
    const CompensationStep step = compensation_step(robot, q_now, flange, S.max_step_deg, robot::Joints::Ones());
    if (!step.moved) {
      ++r.refused;
      if (step.refusal != last_refusal) r.events.push_back({td, SafetyEventKind::refused, 0, 0, false, step.refusal});
      last_refusal = step.refusal;
      ready_t = td + S.command_latency_s;
      continue;
    }
    last_refusal.clear();
    robot::Joints q_to = step.q_deg;
    const Pose c_now = robot::forward_kinematics(robot, q_now) * E_T_C,
               c_to = robot::forward_kinematics(robot, q_to) * E_T_C;
    double chord = (c_now.topRightCorner<3, 1>() - c_to.topRightCorner<3, 1>()).norm();
    if ((q_to - q_now).cwiseAbs().maxCoeff() < 1e-9) {
      ready_t = td + S.command_latency_s;
      if (trajectory && !split_piece) advance_pending = true;
      continue;
    }
    split_piece = false;
    if (trajectory && chord > S.safety.split_move_mm) {  // large moves in pieces with pauses
      q_to = q_now + (S.safety.split_move_mm / chord) * (q_to - q_now);
      chord = S.safety.split_move_mm;
      split_piece = true;
    }
    if (trajectory && S.collision) {  // re-check the move where the head is now (head frame = image)
      CollisionChecker checker = *S.collision;
      checker.set_image_from_robot(rigid_inverse(T_RT * est));
      const Contact c = checker.motion(q_now, q_to);
      if (c.collides) {
        emergency(
            {td, SafetyEventKind::collision, c.depth_mm, 0, true,
             "re-targeted move to trajectory pose " + std::to_string(pose_index + 1) + " collides: " + c.describe()});
        continue;
      }
    }
    const double cap = chord > 1e-9 ? S.safety.max_coil_speed_mm_s / chord : 0;
    move = plan_joint_move(dyn, q_now, q_to, td + S.command_latency_s, cap);
    last_move_s = move.duration;
    ++r.moves;
    ready_t = move.t_start + move.duration + (trajectory ? S.safety.pause_s : 0);
    if (trajectory && !split_piece) advance_pending = true;
  }
  emit_samples_until(S.duration_s + dts);
  if (trajectory && advance_pending && !final_reached && pose_index + 1 == S.head_trajectory.size() &&
      move.t_start + move.duration <= S.duration_s)
    ++r.trajectory_poses_reached;

  // Summary: latency, compensation time, errors.
  r.loop_rate_hz = r.loops / S.duration_s;
  double sum2 = 0, sum2d = 0, rest2 = 0, rest_e2 = 0;
  int rest_n = 0;
  for (const auto& s : r.samples) {
    sum2 += s.error_mm * s.error_mm, sum2d += s.error_deg * s.error_deg;
    r.max_error_mm = std::max(r.max_error_mm, s.error_mm);
    if (s.t_s < head.t0_s) rest2 += s.coil_offset_mm * s.coil_offset_mm, rest_e2 += s.error_mm * s.error_mm, ++rest_n;
  }
  if (!r.samples.empty()) {
    r.rms_error_mm = std::sqrt(sum2 / r.samples.size());
    r.rms_error_deg = std::sqrt(sum2d / r.samples.size());
    r.final_error_mm = r.samples.back().error_mm;
  }
  if (head.kind != HeadMotionKind::still) {
    const double threshold = std::max(S.move_threshold_mm, rest_n ? 3 * std::sqrt(rest2 / rest_n) : 0.0);
    for (const auto& s : r.samples)
      if (s.t_s >= head.t0_s && s.coil_offset_mm > threshold) {
        r.latency_s = s.t_s - head.t0_s;
        break;
      }
    // Settled: the error stays below settle_mm or 3 x its RMS at rest (the jitter-driven motion).
    const double settle = std::max(S.settle_mm, rest_n ? 3 * std::sqrt(rest_e2 / rest_n) : 0.0);
    const double t_end = head.motion_end_s();
    if (std::isfinite(t_end) && !r.samples.empty() && r.samples.back().error_mm <= settle) {
      double last_bad = -1;
      for (const auto& s : r.samples)
        if (s.error_mm > settle) last_bad = s.t_s;
      r.compensation_time_s = std::max(0.0, last_bad + dts - t_end);
    }
  }
  if (S.fault_t_s) {
    const double fm = S.tracker_rate_hz;
    r.fault_bound_mm =
        moving_average_stop_distance_mm(r.velocity_average, fm, S.safety.v_crit_mm_s, S.fault_speed_mm_s) +
        S.fault_speed_mm_s * S.tracker_latency_s;
  }
  return r;
}

nlohmann::json to_json(const LoopResult& r, bool with_samples) {
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : r.events) ev.push_back(to_json(e));
  nlohmann::json j = {{"events", ev}};
  describe_json(j, r);
  if (with_samples) {
    std::vector<double> t, e, d, h, c;
    for (const auto& s : r.samples)
      t.push_back(s.t_s), e.push_back(s.error_mm), d.push_back(s.error_deg), h.push_back(s.head_offset_mm),
          c.push_back(s.coil_offset_mm);
    j["samples"] = {{"t_s", t}, {"error_mm", e}, {"error_deg", d}, {"head_offset_mm", h}, {"coil_offset_mm", c}};
  }
  return j;
}

}  // namespace cm::planning
