#include "planning/force_sensor.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "core/input_error.h"
#include "core/json_members.h"

namespace cm::planning {

namespace {
constexpr double kG = 9.81;
}

void ForceSensorModel::validate() const {
  if (!(rate_hz > 0) || !(noise_N >= 0) || !(coil_mass_kg >= 0) || !(contact_stiffness_N_per_mm > 0) ||
      !(weak_contact_N > 0) || !(strong_contact_N > weak_contact_N) || !(back_off_mm >= 0) || !std::isfinite(rate_hz) ||
      !std::isfinite(noise_N) || !std::isfinite(coil_mass_kg) || !std::isfinite(contact_stiffness_N_per_mm) ||
      !std::isfinite(strong_contact_N) || !std::isfinite(back_off_mm))
    throw InputError(
        "force sensor: expected rate > 0, noise >= 0, mass >= 0, stiffness > 0, 0 < weak < strong, "
        "back-off >= 0 (finite)");
}

SimulatedForceSensor::SimulatedForceSensor(const ForceSensorModel& m, std::uint64_t seed) : m_(m), rng_(seed) {
  m.validate();
}

Eigen::Vector3d SimulatedForceSensor::read(const Eigen::Matrix3d& world_from_coil, double depth_mm) {
  std::normal_distribution<double> n(0, 1);
  const Eigen::Vector3d weight = world_from_coil.transpose() * Eigen::Vector3d(0, 0, -m_.coil_mass_kg * kG);
  const Eigen::Vector3d contact(0, 0, -m_.contact_stiffness_N_per_mm * std::max(0.0, depth_mm));
  return weight + contact + m_.noise_N * Eigen::Vector3d(n(rng_), n(rng_), n(rng_));
}

ContactLevel classify_contact(const Eigen::Vector3d& force, const Eigen::Vector3d& baseline,
                              const ForceSensorModel& m) {
  const double d = (force - baseline).norm();
  return d > m.strong_contact_N ? ContactLevel::strong : d > m.weak_contact_N ? ContactLevel::weak : ContactLevel::none;
}

ApproachResult simulate_contact_approach(const ForceSensorModel& model, const ApproachSettings& settings) {
  model.validate();
  if (!(settings.start_distance_mm > 0) || !(settings.speed_mm_s > 0) || !(settings.deceleration_mm_s2 > 0) ||
      !(settings.duration_s > 0) || !std::isfinite(settings.surface_error_mm) || !std::isfinite(settings.tilt_deg) ||
      !std::isfinite(settings.start_distance_mm) || !std::isfinite(settings.speed_mm_s) ||
      !std::isfinite(settings.deceleration_mm_s2) || !std::isfinite(settings.duration_s))
    throw InputError("contact approach: expected start distance, speed, deceleration and duration > 0 (finite)");
  ApproachResult r;
  SimulatedForceSensor sensor(model, settings.seed);
  // Coil +z (into the head) points down, tilted about the world x axis.
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(settings.tilt_deg * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix() *
      Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d upright = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const double dt = 1 / model.rate_hz;
  // x: travel along the approach (mm); the true scalp is at x = start + surface_error... i.e. the coil's
  // distance to the true scalp is start_distance - surface_error - x.
  const double gap0 = settings.start_distance_mm - settings.surface_error_mm;
  double x = 0, v = settings.speed_mm_s;
  enum { approaching, braking, backing, holding, halted } state = approaching;
  const Eigen::Vector3d baseline =
      settings.use_baseline ? sensor.read(R, 0) : upright.transpose() * Eigen::Vector3d(0, 0, -model.coil_mass_kg * kG);
  double back_target = 0;
  for (int k = 1; k * dt <= settings.duration_s + 1e-12; ++k) {
    const double t = k * dt;
    // kinematics over one sensor period
    if (state == approaching) {
      x += v * dt;
      if (x >= settings.start_distance_mm)
        x = settings.start_distance_mm, state = holding;  // reached d = 0 without contact
    } else if (state == braking) {
      const double dv = settings.deceleration_mm_s2 * dt;
      if (v <= dv) {
        x += v * v / (2 * settings.deceleration_mm_s2);
        v = 0;
        back_target = x - model.back_off_mm;
        state = backing;
      } else {
        x += (v - dv / 2) * dt;
        v -= dv;
      }
    } else if (state == backing) {
      x = std::max(back_target, x - settings.speed_mm_s * dt);
      if (x <= back_target + 1e-12) state = holding, r.backed_off = true;
    }
    const double gap = gap0 - x, depth = std::max(0.0, -gap);
    if (depth > 0 && r.contact_time_s < 0) r.contact_time_s = t;
    r.max_penetration_mm = std::max(r.max_penetration_mm, depth);
    const Eigen::Vector3d F = sensor.read(R, depth);
    r.t_s.push_back(t), r.distance_mm.push_back(gap), r.force_N.push_back((F - baseline).norm());
    if (state == halted) continue;
    const ContactLevel c = classify_contact(F, baseline, model);
    if (c == ContactLevel::none || (c == ContactLevel::weak && state != approaching && state != holding) ||
        (state == holding && r.backed_off && c != ContactLevel::strong))
      continue;
    if (r.detect_time_s < 0) r.detect_time_s = t;
    std::ostringstream ss;
    ss << "force change " << (F - baseline).norm() << " N at " << depth << " mm contact depth";
    if (c == ContactLevel::strong) {
      r.events.push_back(
          {t, SafetyEventKind::contact_emergency, (F - baseline).norm(), model.strong_contact_N, true, ss.str()});
      r.emergency = r.stopped = true;
      state = halted;
    } else {
      r.events.push_back({t, SafetyEventKind::contact_stop, (F - baseline).norm(), model.weak_contact_N, false,
                          ss.str() + "; normal stop, back off " + std::to_string(model.back_off_mm) + " mm"});
      r.stopped = true;
      state = braking;
    }
  }
  const double v0 = settings.speed_mm_s;
  r.penetration_bound_mm = (model.weak_contact_N + 4 * model.noise_N) / model.contact_stiffness_N_per_mm +
                           v0 / model.rate_hz + v0 * v0 / (2 * settings.deceleration_mm_s2);
  r.final_distance_mm = gap0 - x;
  return r;
}

nlohmann::json to_json(const ApproachResult& r) {
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : r.events) ev.push_back(to_json(e));
  nlohmann::json j = {{"events", ev}};
  describe_json(j, r);
  return j;
}

}  // namespace cm::planning
