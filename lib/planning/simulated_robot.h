#pragma once
// A simulated position-controlled robot for the motion-compensation loop ([Matthaeus2008] Sec. 3.4.4.3,
// 6.1.2): every command is a point-to-point joint move that starts command_latency_s after it is
// issued and follows a synchronised trapezoidal profile along the straight joint-space line
// q(s) = q_a + s (q_b - q_a) (joint-interpolated motion, Sec. 3.4.3.1): |dq_j/dt| <= v_j and
// |d2q_j/dt2| <= a_j for every joint, all joints start and stop together, the move starts and ends at
// rest ([Matthaeus2008]'s controllers do not allow a safe modification of a running move, so the loop
// waits for the end). Limits are speed_fraction / acceleration_fraction of the robot's maxima
// (Robot::max_speed_deg_s, max_acceleration_deg_s2; [Matthaeus2008]'s "speed 10 %" etc.).
// A stop decelerates along the current move at the full acceleration limit.
// Units: degrees, seconds.
#include <vector>

#include "robot/robot_model.h"

namespace cm::planning {

struct RobotDynamics {
  robot::Joints max_speed_deg_s = robot::Joints::Constant(180);
  robot::Joints max_acceleration_deg_s2 = robot::Joints::Constant(900);
  double speed_fraction = 0.1, acceleration_fraction = 0.1;  // of the maxima ([Matthaeus2008] standard: 10 %)
  double command_latency_s = 0.016;                          // from issuing a command to the start of motion
};

// The dynamics of a shipped robot (its JSON maxima), throws InputError when the robot has none.
RobotDynamics robot_dynamics(const robot::Robot& robot, double speed_fraction, double acceleration_fraction,
                             double command_latency_s);

// One synchronised trapezoidal move; times relative to its start.
struct JointMove {
  robot::Joints from = robot::Joints::Zero(), to = robot::Joints::Zero();
  double t_start = 0;              // absolute time the motion starts (after the command latency)
  double v_s = 0, a_s = 0;         // limits of the path parameter s in [0, 1] (1/s, 1/s^2); a_s < 0: a
                                   // decelerate-only move from rate v_s (a stop, see stop_move)
  double duration = 0;             // s
  double s_at(double t) const;     // path parameter at absolute time t (clamped)
  double sdot_at(double t) const;  // its rate
  robot::Joints q_at(double t) const { return from + s_at(t) * (to - from); }
};

// The move from a to b under the limits (v_s = min_j v_j / |dq_j|, a_s likewise; triangular when short).
// extra_speed_cap_s: an additional cap on ds/dt (<= 0: none), used to limit the coil speed.
JointMove plan_joint_move(const RobotDynamics& d, const robot::Joints& a, const robot::Joints& b, double t_start,
                          double extra_speed_cap_s = 0);

// A move stopped at t_stop: decelerates at the full (fraction-independent) acceleration limit along the
// same line; returns the move that ends at rest where the stop completes.
JointMove stop_move(const RobotDynamics& d, const JointMove& m, double t_stop);

}  // namespace cm::planning
