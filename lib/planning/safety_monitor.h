#pragma once
// The safety monitor of the robot loop ([Matthaeus2008] Sec. 3.5, 3.5.2; issue 12). Limits:
//  - joint speed: at most joint_speed_fraction of the robot's maximum ([Matthaeus2008]: 3 % near the head);
//  - coil speed relative to the head: at most max_coil_speed_mm_s (default 250 mm/s, the reduced speed
//    of ISO 10218-1 for robots working next to people; [Matthaeus2008] gives no number);
//  - large moves (trajectories) are split into pieces of at most split_move_mm with pause_s between
//    them ([Matthaeus2008] Sec. 3.5: "separated into several smaller moves. After each one a small pause");
// and emergency stops, each fed by the tracker at its rate f:
//  - marker_lost: no head-marker reading for longer than max_marker_loss_s;
//  - head_too_fast: the head marker's averaged velocity (Eq. 3.33, n readings) above max_head_speed_mm_s;
//  - speed_disagreement: the tracked coil velocity and the commanded coil velocity, both averaged over
//    the same n readings (Eq. 3.33), differ by more than v_crit_mm_s. For a robot that runs away at
//    v_max from rest this is [Matthaeus2008]'s monitor, detected within (n v_crit + 2 v_max) / f (Eq. 3.34,
//    stop_distance.h); n = ceil(3 sqrt(2) f sigma 10 / v_crit) when velocity_average = 0 (Sec. 3.5.2.2).
// Contact (force sensor, Sec. 3.5.1) is in force_sensor.h. Units mm, s, deg.
#include <deque>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include "core/option_table.h"

namespace cm::planning {

struct SafetyLimits {
  double joint_speed_fraction = 0.03;  // of the robot's maximum joint speeds
  double max_coil_speed_mm_s = 250;
  double split_move_mm = 20, pause_s = 0.2;
  double max_marker_loss_s = 0.25;
  double max_head_speed_mm_s = 300;  // 0: not monitored
  double v_crit_mm_s = 100;          // speed disagreement; 0: not monitored
  int velocity_average = 0;          // n of Eq. 3.33; 0: from Sec. 3.5.2.2's rule
  void validate() const;             // InputError for limits <= 0 (or < 0 where 0 switches off)
};
inline auto options(const SafetyLimits*) {
  using L = SafetyLimits;
  return option_table<L>(
      "SafetyLimits",
      option("max_joint_speed_fraction", &L::joint_speed_fraction,
             "safety cap on the joint speed fraction ([Matthaeus2008]: 0.03 near the head)"),
      option("max_coil_speed", &L::max_coil_speed_mm_s, "safety: coil speed limit (mm/s)"),
      option("max_marker_loss", &L::max_marker_loss_s, "safety: e-stop after this loss (s)"),
      option("max_head_speed", &L::max_head_speed_mm_s, "safety: e-stop above (mm/s; 0 off)"),
      option("v_crit", &L::v_crit_mm_s,
             "safety: e-stop when tracked and commanded coil velocities differ by more (mm/s; 0 off)"),
      option("velocity_average", &L::velocity_average, "n of Eq. 3.33 (0: Sec. 3.5.2.2 rule)"));
}

enum class SafetyEventKind {
  marker_lost,
  head_too_fast,
  speed_disagreement,
  contact_stop,
  contact_emergency,
  collision,
  refused
};
const char* safety_event_name(SafetyEventKind k);

struct SafetyEvent {
  double t_s = 0;
  SafetyEventKind kind = SafetyEventKind::marker_lost;
  double value = 0, bound = 0;  // the measured quantity and its limit
  bool emergency_stop = true;   // false: informative (a refused compensation step, a normal contact stop)
  std::string detail;
};
nlohmann::json to_json(const SafetyEvent& e);

class SafetyMonitor {
 public:
  // tracker_rate_hz and tracker_sigma_mm set n when limits.velocity_average = 0.
  SafetyMonitor(const SafetyLimits& limits, double tracker_rate_hz, double tracker_sigma_mm);
  int velocity_average() const { return n_; }
  // One tracker cycle at time t: the head marker position (nullopt: not visible), the tracked coil
  // position (nullopt: not visible) and where the robot was commanded to have the coil at t (tracker
  // frame). Returns the first emergency event, if any.
  std::optional<SafetyEvent> update(double t_s, const std::optional<Eigen::Vector3d>& head,
                                    const std::optional<Eigen::Vector3d>& coil_tracked,
                                    const Eigen::Vector3d& coil_commanded);

 private:
  SafetyLimits L_;
  double f_;
  int n_;
  double last_head_t_ = 0;
  bool seen_head_ = false;
  std::deque<Eigen::Vector3d> head_, coil_, cmd_;  // the last n + 1 readings (cycles with both)
};

}  // namespace cm::planning
