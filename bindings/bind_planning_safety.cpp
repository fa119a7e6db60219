// corticomap.planning: pitch relaxation (Eq. 3.26 about the axis across the handle), the
// motion-compensation loop simulation (planning/compensation_simulation.h) and the force-sensor
// approach (planning/force_sensor.h). The collision-checked plan_trajectory workflow is in
// bind_planning_head.cpp. Results are classes with read-only attributes and to_dict() from the
// library's one to_json.
#include "convert.h"
#include "planning/compensation_simulation.h"
#include "planning/force_sensor.h"
#include "planning/pitch_relaxation.h"

namespace cm::py_bindings {
namespace {
using namespace cm::planning;
using Window = std::pair<double, double>;
}  // namespace

void bind_planning_safety(py::module_& m) {
  auto pl = m.def_submodule("planning");
  pl.def(
      "relax_pitch", [](const Pose& pose, double deg) { return Pose(relax_pitch(pose, deg)); }, "pose"_a, "deg"_a,
      "Eq. (3.26): the coil pose (4x4) turned about its own x axis, the axis across the handle ([Matthaeus2008]'s "
      "y axis, footnote 10), by deg; deg > 0 brings the handle end towards the head and raises the front rim.");

  bind_result<LoopResult>(pl).def(
      "to_dict", [](const LoopResult& r, bool samples) { return to_json(r, samples); }, "samples"_a = true,
      "the JSON of `corticomap simulate compensation` (without its motion and robot keys)");
  using HM = HeadMotionScript;
  Options<HM>(pl, "HeadMotionScript",
              "the head motion: motion (still, drift, step, oscillation, wiggle), amplitude (mm), head_speed (mm/s), "
              "period (s), rotation (deg; drift: deg/s), t0 (s), seed")
      .choice("motion", &HM::kind, parse_head_motion_kind, head_motion_kind_name)
      .rw("amplitude", &HM::amplitude_mm, "head_speed", &HM::speed_mm_s, "period", &HM::period_s, "rotation",
          &HM::rotation_deg, "t0", &HM::t0_s, "seed", &HM::seed);
  using LS = LoopSettings;
  Options<LS>(pl, "LoopSettings",
              "the loop: duration (s), tracker rate (Hz), jitter (mm, deg), tracker_latency (s), dropout "
              "probability, dropout_windows [(t0, t1)], average (readings), predict (Kalman), horizon (s), speed and "
              "acceleration (% of the robot's maxima), command_latency (s), max_step (deg per update), fault (t s, "
              "speed mm/s), sample_rate (Hz), seed")
      .rw("duration", &LS::duration_s, "rate", &LS::tracker_rate_hz)
      .tuple("jitter", &LS::tracker_jitter_mm, &LS::tracker_jitter_deg)
      .rw("tracker_latency", &LS::tracker_latency_s, "dropout", &LS::dropout_probability, "dropout_windows",
          &LS::dropouts, "average", &LS::average, "predict", &LS::predict, "horizon", &LS::prediction_horizon_s)
      .scaled("speed", &LS::speed_fraction, 100.0)
      .scaled("acceleration", &LS::acceleration_fraction, 100.0)
      .rw("command_latency", &LS::command_latency_s)
      .prop(
          "max_step", [](const LS& s) { return s.max_step_deg[0]; },
          [](LS& s, double deg) { s.max_step_deg = robot::Joints::Constant(deg); })
      .prop(
          "fault",
          [](const LS& s) {
            return s.fault_t_s ? std::optional(Window(*s.fault_t_s, s.fault_speed_mm_s)) : std::nullopt;
          },
          [](LS& s, const std::optional<Window>& f) {
            s.fault_t_s = f ? std::optional(f->first) : std::nullopt;
            if (f) s.fault_speed_mm_s = f->second;
          })
      .rw("sample_rate", &LS::sample_rate_hz, "seed", &LS::seed)
      .nest(&LS::predictor)
      .nest(&LS::safety);
  Options<PredictorSettings>(pl, "PredictorSettings",
                             "predictor_acceleration: Kalman white-acceleration sigmas of "
                             "the head (mm/s^2, deg/s^2)")
      .tuple("predictor_acceleration", &PredictorSettings::accel_sigma_mm_s2, &PredictorSettings::accel_sigma_deg_s2);
  using SL = SafetyLimits;
  Options<SL>(pl, "SafetyLimits",
              "the safety monitor: max_joint_speed_fraction, max_coil_speed (mm/s), max_marker_loss (s), "
              "max_head_speed (mm/s; 0 off), v_crit (mm/s; 0 off), velocity_average (n of Eq. 3.33)")
      .rw("max_joint_speed_fraction", &SL::joint_speed_fraction, "max_coil_speed", &SL::max_coil_speed_mm_s,
          "max_marker_loss", &SL::max_marker_loss_s, "max_head_speed", &SL::max_head_speed_mm_s, "v_crit",
          &SL::v_crit_mm_s, "velocity_average", &SL::velocity_average);
  def_options<HM, LS>(
      pl, "simulate_compensation_loop",
      [](const std::optional<Eigen::Vector3d>& direction, const HM& h, const LS& s) {
        return simulate_example_loop(robot::Robot::load("adept-viper-s850"), h, direction, s);
      },
      "`corticomap simulate compensation`: the motion-compensation loop of the example set-up (Viper s850, head "
      "marker 130 mm from the coil) against a head motion script (direction default: from the coil to the head "
      "marker); same options and JSON keys as the CLI.",
      "direction"_a = py::none());

  bind_result<ApproachResult>(pl);
  using FS = ForceSensorModel;
  Options<FS>(pl, "ForceSensorModel",
              "the sensor: rate (Hz), noise (N per component), coil mass (kg), contact stiffness (N/mm), weak "
              "(normal stop) and strong (emergency stop) thresholds (N), back_off (mm)")
      .rw("rate", &FS::rate_hz, "noise", &FS::noise_N, "mass", &FS::coil_mass_kg, "stiffness",
          &FS::contact_stiffness_N_per_mm, "weak", &FS::weak_contact_N, "strong", &FS::strong_contact_N, "back_off",
          &FS::back_off_mm);
  using AS = ApproachSettings;
  Options<AS>(pl, "ApproachSettings",
              "the approach: start_distance above the planned point (mm), surface_error (true scalp nearer by, mm), "
              "approach_speed (mm/s), deceleration (mm/s^2), tilt (deg), baseline (judge against the approach's "
              "start reading), duration (s), seed")
      .rw("start_distance", &AS::start_distance_mm, "surface_error", &AS::surface_error_mm, "approach_speed",
          &AS::speed_mm_s, "deceleration", &AS::deceleration_mm_s2, "tilt", &AS::tilt_deg, "baseline",
          &AS::use_baseline, "duration", &AS::duration_s, "seed", &AS::seed);
  def_options<FS, AS>(pl, "simulate_contact", &simulate_contact_approach,
                      "`corticomap simulate contact`: the force-sensor approach ([Matthaeus2008] Sec. 3.5.1): contact "
                      "-> normal stop and back off, strong force -> emergency stop; judged against the approach's "
                      "baseline reading (the coil weight).");
}

}  // namespace cm::py_bindings
