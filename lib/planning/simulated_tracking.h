#pragma once
// A simulated tracking camera and head motion for tests and benchmarks of motion compensation
// ([Matthaeus2008] Sec. 3.4.4.3): readings at a fixed rate with Gaussian jitter in translation (mm) and
// orientation (deg, about a random axis), deterministic for a given seed.
#include <cstdint>
#include <random>
#include <string>

#include "core/option_table.h"
#include "core/rigid_transform.h"

namespace cm::planning {

// ^T T_H(t): the head at rest at `start`, then from t0_s to t0_s + duration_s a linear shift by
// shift_mm (tracker frame) and a rotation by rotation_deg about axis (head frame), then at rest.
struct HeadMotion {
  Pose start = Pose::Identity();
  Eigen::Vector3d shift_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double rotation_deg = 0;
  double t0_s = 0, duration_s = 1;
  Pose at(double t_s) const;
};

// Head motion scripts for the loop simulation (issue 12), ^T T_H(t) = the start pose moved by an
// offset along `direction` (tracker frame, mm) and turned by an angle about `axis` (head frame):
//  - still: no motion;
//  - drift: from t0_s on at speed_mm_s (and rotation_deg per second), without end;
//  - step: from t0_s a linear move of amplitude_mm at speed_mm_s (rotation_deg spread over it):
//    [Matthaeus2008]'s 10 mm / 100 mm head-marker steps (Sec. 6.1.2);
//  - oscillation: from t0_s amplitude_mm * sin(2 pi (t - t0) / period_s) (breathing-like, default
//    period 4 s), rotation_deg * the same sine;
//  - wiggle: small fast wiggles, from t0_s a sum of three sines (periods period_s, period_s / 2.3,
//    period_s / 3.7, phases from seed) scaled to amplitude_mm, on all three axes.
enum class HeadMotionKind { still, drift, step, oscillation, wiggle };
const char* head_motion_kind_name(HeadMotionKind k);
HeadMotionKind parse_head_motion_kind(const std::string& name);  // InputError naming the choices

struct HeadMotionScript {
  HeadMotionKind kind = HeadMotionKind::step;
  Pose start = Pose::Identity();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double amplitude_mm = 10, speed_mm_s = 200, rotation_deg = 0;
  double t0_s = 0.5, period_s = 4;
  std::uint64_t seed = 1;
  Pose at(double t_s) const;
  // When the head comes to rest (step: t0 + amplitude / speed); +inf for the periodic and drift kinds,
  // t0 for still.
  double motion_end_s() const;
  void validate() const;  // InputError for non-finite values, speeds/periods <= 0, a zero direction
};
// Its options but the start pose, direction and axis.
inline auto options(const HeadMotionScript*) {
  using H = HeadMotionScript;
  return option_table<H>("HeadMotionScript",
                         choice("motion", &H::kind, parse_head_motion_kind, head_motion_kind_name,
                                "head motion: still, drift, step, oscillation or wiggle"),
                         option("amplitude", &H::amplitude_mm, "step length / oscillation or wiggle amplitude (mm)"),
                         option("head_speed", &H::speed_mm_s, "step and drift speed of the head marker (mm/s)"),
                         option("period", &H::period_s, "oscillation / wiggle period (s)"),
                         option("rotation", &H::rotation_deg, "rotation with the motion (deg; drift: deg/s)"),
                         option("t0", &H::t0_s, "motion start (s)"), option("seed", &H::seed, "random seed"));
}

class SimulatedTracker {
 public:
  SimulatedTracker(double rate_hz, double jitter_mm, double jitter_deg, std::uint64_t seed = 1);
  double period_s() const { return 1.0 / rate_hz_; }
  // A noisy reading of the true pose.
  Pose read(const Pose& truth);

 private:
  double rate_hz_, jitter_mm_, jitter_deg_;
  std::mt19937_64 rng_;
};

}  // namespace cm::planning
