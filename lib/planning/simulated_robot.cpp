#include "planning/simulated_robot.h"

#include <algorithm>
#include <cmath>

#include "core/input_error.h"

namespace cm::planning {

RobotDynamics robot_dynamics(const robot::Robot& r, double speed_fraction, double acceleration_fraction,
                             double command_latency_s) {
  if (!(r.max_speed_deg_s.minCoeff() > 0) || !(r.max_acceleration_deg_s2.minCoeff() > 0))
    throw InputError("robot '" + r.name +
                     "' has no joint speed/acceleration limits (max_joint_speed_deg_s, "
                     "max_joint_acceleration_deg_s2 in its JSON)");
  if (!(speed_fraction > 0) || !(speed_fraction <= 1) || !(acceleration_fraction > 0) || !(acceleration_fraction <= 1))
    throw InputError("robot speed and acceleration fractions must lie in (0, 1]");
  if (!(command_latency_s >= 0) || !std::isfinite(command_latency_s))
    throw InputError("the robot command latency must be a finite number >= 0 s");
  RobotDynamics d;
  d.max_speed_deg_s = r.max_speed_deg_s;
  d.max_acceleration_deg_s2 = r.max_acceleration_deg_s2;
  d.speed_fraction = speed_fraction;
  d.acceleration_fraction = acceleration_fraction;
  d.command_latency_s = command_latency_s;
  return d;
}

double JointMove::s_at(double t) const {
  const double u = t - t_start;
  if (u <= 0 || duration <= 0) return u <= 0 ? 0.0 : 1.0;
  if (u >= duration) return 1.0;
  if (a_s < 0) return std::min(1.0, v_s * u + 0.5 * a_s * u * u);  // decelerate-only (stop_move)
  const double ta = std::min(v_s / a_s, duration / 2);             // acceleration phase
  const double vp = a_s * ta;                                      // peak rate
  if (u < ta) return 0.5 * a_s * u * u;
  if (u < duration - ta) return 0.5 * a_s * ta * ta + vp * (u - ta);
  const double r = duration - u;
  return 1.0 - 0.5 * a_s * r * r;
}

double JointMove::sdot_at(double t) const {
  const double u = t - t_start;
  if (u <= 0 || u >= duration || duration <= 0) return 0.0;
  if (a_s < 0) return std::max(0.0, v_s + a_s * u);
  const double ta = std::min(v_s / a_s, duration / 2), vp = a_s * ta;
  if (u < ta) return a_s * u;
  if (u < duration - ta) return vp;
  return a_s * (duration - u);
}

JointMove plan_joint_move(const RobotDynamics& d, const robot::Joints& a, const robot::Joints& b, double t_start,
                          double extra_speed_cap_s) {
  JointMove m;
  m.from = a, m.to = b, m.t_start = t_start;
  const robot::Joints dq = (b - a).cwiseAbs();
  double v = INFINITY, acc = INFINITY;
  for (int j = 0; j < 6; ++j)
    if (dq[j] > 1e-12) {
      v = std::min(v, d.speed_fraction * d.max_speed_deg_s[j] / dq[j]);
      acc = std::min(acc, d.acceleration_fraction * d.max_acceleration_deg_s2[j] / dq[j]);
    }
  if (!std::isfinite(v)) return m;  // no motion: duration 0
  if (extra_speed_cap_s > 0) v = std::min(v, extra_speed_cap_s);
  m.v_s = v, m.a_s = acc;
  m.duration = v * v / acc >= 1 ? 2 * std::sqrt(1 / acc) : 1 / v + v / acc;
  return m;
}

JointMove stop_move(const RobotDynamics& d, const JointMove& m, double t) {
  JointMove out = m;
  if (t >= m.t_start + m.duration || m.duration <= 0) return out;
  const double s0 = m.s_at(t), v0 = m.sdot_at(t);
  const robot::Joints dq = (m.to - m.from).cwiseAbs();
  double a = INFINITY;
  for (int j = 0; j < 6; ++j)
    if (dq[j] > 1e-12) a = std::min(a, d.max_acceleration_deg_s2[j] / dq[j]);
  const double ds = v0 * v0 / (2 * a);  // braking distance in s
  const double s1 = std::min(1.0, s0 + ds);
  // Represent the braking as a new "move" from q(s0) to q(s1) with a pure deceleration: a triangular
  // profile would accelerate first, so keep the exact kinematics in a dedicated form.
  out.from = m.from + s0 * (m.to - m.from);
  out.to = m.from + s1 * (m.to - m.from);
  out.t_start = t;
  const double span = s1 - s0;
  if (span <= 1e-15 || v0 <= 0) {
    out.duration = 0;
    out.to = out.from;
    return out;
  }
  // In the new parameter u = (s - s0) / span: starts at rate v0 / span, decelerates at a / span.
  // s_at of a trapezoid cannot express this; encode as v_s = rate, a_s = decel and duration = v0 / a,
  // and mark with a negative a_s (decelerate-only profile).
  out.v_s = v0 / span;
  out.a_s = -(a / span);
  out.duration = v0 / a;
  return out;
}

}  // namespace cm::planning
