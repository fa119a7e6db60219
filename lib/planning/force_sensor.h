#pragma once
// The force sensor between flange and coil ([Matthaeus2008] Sec. 3.5.1), simulated, and the final approach of
// the coil to the head with it (the adaptive coil distance of Sec. 3.4.4.2: 1 cm above the target,
// then lowered until the coil touches). The sensor reads, in the coil frame, the weight of the coil
// R^T (0, 0, -m g) plus the contact force k * depth along -z (the head pushes the coil back) plus
// Gaussian noise, at rate_hz. Because the weight term changes with the coil's orientation, contact is
// judged against the baseline reading taken at the start of the linear approach (whose orientation
// does not change): |F - F_0| > weak_contact_N -> stop with the normal deceleration, move back
// back_off_mm along -z, then motion compensation keeps the coil there; > strong_contact_N ->
// emergency stop. Units mm, s, N, kg.
#include <cstdint>
#include <random>
#include <vector>

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include "core/describe.h"
#include "planning/safety_monitor.h"

namespace cm::planning {

struct ForceSensorModel {
  double rate_hz = 100;
  double noise_N = 0.02;                  // per component
  double coil_mass_kg = 1.5;              // passively cooled coils weigh up to 1.5 kg ([Matthaeus2008])
  double contact_stiffness_N_per_mm = 2;  // scalp and hair under the casing
  double weak_contact_N = 0.5, strong_contact_N = 5;
  double back_off_mm = 1;
  void validate() const;
};

class SimulatedForceSensor {
 public:
  SimulatedForceSensor(const ForceSensorModel& model, std::uint64_t seed);
  // world_from_coil: the coil's rotation (world z up); depth: how far the casing is pressed into the head.
  Eigen::Vector3d read(const Eigen::Matrix3d& world_from_coil, double depth_mm);

 private:
  ForceSensorModel m_;
  std::mt19937_64 rng_;
};

enum class ContactLevel { none, weak, strong };
ContactLevel classify_contact(const Eigen::Vector3d& force, const Eigen::Vector3d& baseline, const ForceSensorModel& m);

struct ApproachSettings {
  double start_distance_mm = 10;   // above the planned surface point, along the coil's -z
  double surface_error_mm = 2;     // the true scalp lies this much nearer than planned (> 0: contact before d = 0)
  double speed_mm_s = 5;           // approach speed
  double deceleration_mm_s2 = 50;  // normal stop
  double tilt_deg = 30;            // coil z tilted from straight down (changes the weight seen by the sensor)
  bool use_baseline = true;        // false: compare with the tare of an upright coil (shows why the baseline is needed)
  double duration_s = 5;
  std::uint64_t seed = 1;
};

struct ApproachResult {
  std::vector<SafetyEvent> events;
  double contact_time_s = -1, detect_time_s = -1;
  double max_penetration_mm = 0;
  double penetration_bound_mm = 0;
  double final_distance_mm = 0;
  bool stopped = false, emergency = false, backed_off = false;
  std::vector<double> t_s, distance_mm, force_N;
};
CM_DESCRIBE(ApproachResult, "planning.simulate_contact", (contact_time_s, "first true contact (-1: none)"),
            (detect_time_s, "first detection (-1: none)"), (max_penetration_mm),
            (penetration_bound_mm, "(weak + 4 noise) / k + v / f + v^2 / (2 a)"),
            (final_distance_mm, "from the true scalp at the end (> 0: clear)"), (stopped), (emergency), (backed_off),
            (t_s, "trace at the sensor rate"), (distance_mm, "trace"), (force_N, "trace"))
ApproachResult simulate_contact_approach(const ForceSensorModel& model, const ApproachSettings& settings);
nlohmann::json to_json(const ApproachResult& r);

}  // namespace cm::planning
