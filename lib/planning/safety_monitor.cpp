#include "planning/safety_monitor.h"

#include <cmath>
#include <sstream>

#include "core/enum_names.h"
#include "core/input_error.h"
#include "planning/stop_distance.h"

namespace cm::planning {

void SafetyLimits::validate() const {
  auto finite = [](double x) { return std::isfinite(x); };
  if (!finite(joint_speed_fraction) || !(joint_speed_fraction > 0) || joint_speed_fraction > 1)
    throw InputError("safety: the joint speed fraction must lie in (0, 1]");
  if (!finite(max_coil_speed_mm_s) || !(max_coil_speed_mm_s > 0))
    throw InputError("safety: the maximum coil speed must be > 0 mm/s");
  if (!finite(split_move_mm) || !(split_move_mm > 0)) throw InputError("safety: the move split length must be > 0 mm");
  if (!finite(pause_s) || pause_s < 0) throw InputError("safety: the pause must be >= 0 s");
  if (!finite(max_marker_loss_s) || !(max_marker_loss_s > 0))
    throw InputError("safety: the marker-loss bound must be > 0 s");
  if (!finite(max_head_speed_mm_s) || max_head_speed_mm_s < 0)
    throw InputError("safety: the head speed bound must be >= 0 mm/s (0: off)");
  if (!finite(v_crit_mm_s) || v_crit_mm_s < 0) throw InputError("safety: v_crit must be >= 0 mm/s (0: off)");
  if (velocity_average < 0) throw InputError("safety: the velocity average must be >= 0 readings (0: Eq. 3.33 rule)");
}

const char* safety_event_name(SafetyEventKind k) {
  static const EnumNames<SafetyEventKind> names = {{SafetyEventKind::marker_lost, "marker_lost"},
                                                   {SafetyEventKind::head_too_fast, "head_too_fast"},
                                                   {SafetyEventKind::speed_disagreement, "speed_disagreement"},
                                                   {SafetyEventKind::contact_stop, "contact_stop"},
                                                   {SafetyEventKind::contact_emergency, "contact_emergency"},
                                                   {SafetyEventKind::collision, "collision"},
                                                   {SafetyEventKind::refused, "refused"}};
  return enum_name(names, k);
}

nlohmann::json to_json(const SafetyEvent& e) {
  return {{"t_s", e.t_s},     {"kind", safety_event_name(e.kind)},  {"value", e.value},
          {"bound", e.bound}, {"emergency_stop", e.emergency_stop}, {"detail", e.detail}};
}

SafetyMonitor::SafetyMonitor(const SafetyLimits& limits, double tracker_rate_hz, double tracker_sigma_mm)
    : L_(limits), f_(tracker_rate_hz) {
  limits.validate();
  if (!(f_ > 0) || !std::isfinite(f_)) throw InputError("safety monitor: the tracker rate must be > 0 Hz");
  n_ = limits.velocity_average > 0 ? limits.velocity_average
       : limits.v_crit_mm_s > 0    ? moving_average_length(f_, std::max(0.0, tracker_sigma_mm), limits.v_crit_mm_s)
                                   : 1;
}

std::optional<SafetyEvent> SafetyMonitor::update(double t, const std::optional<Eigen::Vector3d>& head,
                                                 const std::optional<Eigen::Vector3d>& coil,
                                                 const Eigen::Vector3d& coil_commanded) {
  if (head) {
    last_head_t_ = t, seen_head_ = true;
  } else if (seen_head_ && t - last_head_t_ > L_.max_marker_loss_s) {
    std::ostringstream ss;
    ss << "no head-marker reading for " << t - last_head_t_ << " s";
    return SafetyEvent{t, SafetyEventKind::marker_lost, t - last_head_t_, L_.max_marker_loss_s, true, ss.str()};
  }
  if (!head || !coil) {  // the velocity windows need consecutive cycles
    head_.clear(), coil_.clear(), cmd_.clear();
    return std::nullopt;
  }
  head_.push_back(*head), coil_.push_back(*coil), cmd_.push_back(coil_commanded);
  while (static_cast<int>(head_.size()) > n_ + 1) head_.pop_front(), coil_.pop_front(), cmd_.pop_front();
  if (static_cast<int>(head_.size()) < n_ + 1) return std::nullopt;
  // Eq. 3.33: the mean of the last n velocities = f / n (p_i - p_{i-n}).
  const double k = f_ / n_;
  const double v_head = k * (head_.back() - head_.front()).norm();
  if (L_.max_head_speed_mm_s > 0 && v_head > L_.max_head_speed_mm_s) {
    std::ostringstream ss;
    ss << "head marker moves at " << v_head << " mm/s (average of " << n_ << " velocities)";
    return SafetyEvent{t, SafetyEventKind::head_too_fast, v_head, L_.max_head_speed_mm_s, true, ss.str()};
  }
  const Eigen::Vector3d v_coil = k * (coil_.back() - coil_.front()), v_cmd = k * (cmd_.back() - cmd_.front());
  const double dv = (v_coil - v_cmd).norm();
  if (L_.v_crit_mm_s > 0 && dv > L_.v_crit_mm_s) {
    std::ostringstream ss;
    ss << "tracked coil velocity differs from the commanded one by " << dv << " mm/s (average of " << n_
       << " velocities)";
    return SafetyEvent{t, SafetyEventKind::speed_disagreement, dv, L_.v_crit_mm_s, true, ss.str()};
  }
  return std::nullopt;
}

}  // namespace cm::planning
