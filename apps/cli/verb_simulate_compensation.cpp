// corticomap simulate compensation | contact: the motion-compensation loop against scripted head
// motion (planning/compensation_simulation.h: robot speed/acceleration limits and command latency,
// tracker rate/noise/dropouts, ring-buffer average or Kalman prediction, the safety monitor) and the
// force-sensor approach to the head (planning/force_sensor.h). JSON out (stdout or --out).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/input_error.h"
#include "core/output_files.h"
#include "planning/compensation_simulation.h"
#include "planning/force_sensor.h"
#include "verbs.h"

namespace cm::cli {

namespace {
namespace po = boost::program_options;

void emit(const nlohmann::json& j, const po::variables_map& vm) {
  const std::string text = j.dump(2) + "\n";
  if (vm.count("out"))
    write_output_text(vm["out"].as<std::string>(), text);
  else
    std::cout << text;
}
}  // namespace

int run_simulate_compensation(const std::vector<std::string>& args) {
  const planning::LoopSettings D;
  const planning::HeadMotionScript H;
  const planning::SafetyLimits& L = D.safety;
  po::options_description o("options");
  o.add_options()("robot", po::value<std::string>()->default_value("adept-viper-s850"),
                  "robot (needs max_joint_speed_deg_s / max_joint_acceleration_deg_s2 in its JSON)")(
      "motion", po::value<std::string>()->default_value(planning::head_motion_kind_name(H.kind)),
      "head motion: still, drift, step, oscillation or wiggle")("amplitude",
                                                                po::value<double>()->default_value(H.amplitude_mm),
                                                                "step length / oscillation or wiggle amplitude (mm)")(
      "head-speed", po::value<double>()->default_value(H.speed_mm_s), "step and drift speed of the head marker (mm/s)")(
      "period", po::value<double>()->default_value(H.period_s), "oscillation / wiggle period (s)")(
      "rotation", po::value<double>()->default_value(H.rotation_deg), "rotation with the motion (deg; drift: deg/s)")(
      "direction", po::value<std::string>(), "motion direction x,y,z (tracker frame; default: away from the coil)")(
      "t0", po::value<double>()->default_value(H.t0_s), "motion start (s)")(
      "duration", po::value<double>()->default_value(D.duration_s), "simulated time (s)")(
      "rate", po::value<double>()->default_value(D.tracker_rate_hz), "tracker rate (Hz)")(
      "jitter", po::value<std::string>()->default_value(numbers_text({D.tracker_jitter_mm, D.tracker_jitter_deg})),
      "tracker jitter sigma mm,deg")("tracker-latency", po::value<double>()->default_value(D.tracker_latency_s),
                                     "tracker latency (s)")(
      "dropout", po::value<double>()->default_value(D.dropout_probability), "probability that a reading is lost")(
      "dropout-window", po::value<std::vector<std::string>>()->composing(),
      "t0,t1: no readings in [t0, t1) (repeatable)")("average", po::value<int>()->default_value(D.average),
                                                     "ring-buffer pose average (readings)")(
      "predict", "use the constant-velocity Kalman predictor instead of the ring-buffer mean")(
      "horizon", po::value<double>()->default_value(D.prediction_horizon_s),
      "prediction horizon (s; < 0: the reading's age + command latency + the last move's duration)")(
      "predictor-acceleration",
      po::value<std::string>()->default_value(
          numbers_text({D.predictor.accel_sigma_mm_s2, D.predictor.accel_sigma_deg_s2})),
      "Kalman white-acceleration sigmas of the head: mm/s^2,deg/s^2")(
      "speed", po::value<double>()->default_value(100 * D.speed_fraction), "robot speed (% of maximum)")(
      "acceleration", po::value<double>()->default_value(100 * D.acceleration_fraction),
      "robot acceleration (% of maximum)")("command-latency", po::value<double>()->default_value(D.command_latency_s),
                                           "command to motion start (s)")(
      "max-step", po::value<double>()->default_value(D.max_step_deg[0]), "per-update joint limit (deg)")(
      "max-joint-speed-fraction", po::value<double>()->default_value(L.joint_speed_fraction),
      "safety cap on the joint speed fraction ([Matthaeus2008]: 0.03 near the head)")(
      "max-coil-speed", po::value<double>()->default_value(L.max_coil_speed_mm_s), "safety: coil speed limit (mm/s)")(
      "max-marker-loss", po::value<double>()->default_value(L.max_marker_loss_s), "safety: e-stop after this loss (s)")(
      "max-head-speed", po::value<double>()->default_value(L.max_head_speed_mm_s),
      "safety: e-stop above (mm/s; 0 off)")(
      "v-crit", po::value<double>()->default_value(L.v_crit_mm_s),
      "safety: e-stop when tracked and commanded coil velocities differ by more (mm/s; 0 off)")(
      "velocity-average", po::value<int>()->default_value(L.velocity_average), "n of Eq. 3.33 (0: Sec. 3.5.2.2 rule)")(
      "fault", po::value<std::string>(), "t,speed: the coil runs away at speed mm/s from time t (s)")(
      "sample-rate", po::value<double>()->default_value(D.sample_rate_hz), "output time series rate (Hz)")(
      "no-samples", "omit the time series from the JSON")(
      "seed", po::value<unsigned long long>()->default_value(D.seed), "random seed")(
      "out", po::value<std::string>(), "write the JSON here (default: stdout)");
  po::variables_map vm;
  if (parse_options(args,
                    "corticomap simulate compensation [--motion step --amplitude 100 --speed 10 --average 5] [options]",
                    o, vm))
    return 0;
  const robot::Robot robot = robot::Robot::load(vm["robot"].as<std::string>());
  planning::HeadMotionScript head;
  head.kind = planning::parse_head_motion_kind(vm["motion"].as<std::string>());
  head.amplitude_mm = vm["amplitude"].as<double>();
  head.speed_mm_s = vm["head-speed"].as<double>();
  head.period_s = vm["period"].as<double>();
  head.rotation_deg = vm["rotation"].as<double>();
  head.t0_s = vm["t0"].as<double>();
  head.seed = vm["seed"].as<unsigned long long>();
  std::optional<Eigen::Vector3d> direction;  // default: away from the coil, as in [Matthaeus2008]'s experiment
  if (vm.count("direction")) {
    const auto d = option_numbers(vm, "direction", 3);
    direction = Eigen::Vector3d(d[0], d[1], d[2]);
  }
  planning::LoopSettings S;
  S.duration_s = vm["duration"].as<double>();
  S.tracker_rate_hz = vm["rate"].as<double>();
  const auto j = option_numbers(vm, "jitter", 2);
  S.tracker_jitter_mm = j[0], S.tracker_jitter_deg = j[1];
  S.tracker_latency_s = vm["tracker-latency"].as<double>();
  S.dropout_probability = vm["dropout"].as<double>();
  if (vm.count("dropout-window"))
    for (std::string w : vm["dropout-window"].as<std::vector<std::string>>()) {
      std::replace(w.begin(), w.end(), ',', ' ');
      std::istringstream in(w);
      double a, b;
      if (!(in >> a >> b)) throw InputError("--dropout-window: expected t0,t1");
      S.dropouts.push_back({a, b});
    }
  S.average = vm["average"].as<int>();
  S.predict = vm.count("predict") > 0;
  S.prediction_horizon_s = vm["horizon"].as<double>();
  const auto pa = option_numbers(vm, "predictor-acceleration", 2);
  S.predictor.accel_sigma_mm_s2 = pa[0], S.predictor.accel_sigma_deg_s2 = pa[1];
  S.speed_fraction = vm["speed"].as<double>() / 100;
  S.acceleration_fraction = vm["acceleration"].as<double>() / 100;
  S.command_latency_s = vm["command-latency"].as<double>();
  S.max_step_deg = robot::Joints::Constant(vm["max-step"].as<double>());
  S.safety.joint_speed_fraction = vm["max-joint-speed-fraction"].as<double>();
  S.safety.max_coil_speed_mm_s = vm["max-coil-speed"].as<double>();
  S.safety.max_marker_loss_s = vm["max-marker-loss"].as<double>();
  S.safety.max_head_speed_mm_s = vm["max-head-speed"].as<double>();
  S.safety.v_crit_mm_s = vm["v-crit"].as<double>();
  S.safety.velocity_average = vm["velocity-average"].as<int>();
  if (vm.count("fault")) {
    const auto fv = option_numbers(vm, "fault", 2);
    S.fault_t_s = fv[0];
    S.fault_speed_mm_s = fv[1];
  }
  S.sample_rate_hz = vm["sample-rate"].as<double>();
  S.seed = vm["seed"].as<unsigned long long>();
  const auto r = planning::simulate_example_loop(robot, head, direction, S);
  nlohmann::json out = planning::to_json(r, !vm.count("no-samples"));
  out["motion"] = planning::head_motion_kind_name(head.kind);
  out["robot"] = robot.name;
  emit(out, vm);
  return 0;
}

int run_simulate_contact(const std::vector<std::string>& args) {
  const planning::ForceSensorModel M;
  const planning::ApproachSettings A;
  po::options_description o("options");
  o.add_options()("start-distance", po::value<double>()->default_value(A.start_distance_mm),
                  "start above the planned point (mm)")("surface-error",
                                                        po::value<double>()->default_value(A.surface_error_mm),
                                                        "true scalp nearer than planned by (mm)")(
      "approach-speed", po::value<double>()->default_value(A.speed_mm_s), "approach speed (mm/s)")(
      "deceleration", po::value<double>()->default_value(A.deceleration_mm_s2), "normal stop deceleration (mm/s^2)")(
      "tilt", po::value<double>()->default_value(A.tilt_deg), "coil tilt from straight down (deg)")(
      "no-baseline", "judge contact against an upright tare instead of the approach's start reading")(
      "rate", po::value<double>()->default_value(M.rate_hz), "force sensor rate (Hz)")(
      "noise", po::value<double>()->default_value(M.noise_N), "force noise per component (N)")(
      "mass", po::value<double>()->default_value(M.coil_mass_kg), "coil mass (kg)")(
      "stiffness", po::value<double>()->default_value(M.contact_stiffness_N_per_mm), "contact stiffness (N/mm)")(
      "weak", po::value<double>()->default_value(M.weak_contact_N), "normal-stop threshold (N)")(
      "strong", po::value<double>()->default_value(M.strong_contact_N), "emergency-stop threshold (N)")(
      "back-off", po::value<double>()->default_value(M.back_off_mm), "distance moved back after a stop (mm)")(
      "duration", po::value<double>()->default_value(A.duration_s), "simulated time (s)")(
      "seed", po::value<unsigned long long>()->default_value(A.seed), "random seed")(
      "out", po::value<std::string>(), "write the JSON here (default: stdout)");
  po::variables_map vm;
  if (parse_options(args, "corticomap simulate contact [--surface-error 2 --approach-speed 5 --tilt 30] [options]", o,
                    vm))
    return 0;
  planning::ForceSensorModel m;
  m.rate_hz = vm["rate"].as<double>(), m.noise_N = vm["noise"].as<double>(), m.coil_mass_kg = vm["mass"].as<double>();
  m.contact_stiffness_N_per_mm = vm["stiffness"].as<double>();
  m.weak_contact_N = vm["weak"].as<double>(), m.strong_contact_N = vm["strong"].as<double>();
  m.back_off_mm = vm["back-off"].as<double>();
  planning::ApproachSettings a;
  a.start_distance_mm = vm["start-distance"].as<double>(), a.surface_error_mm = vm["surface-error"].as<double>();
  a.speed_mm_s = vm["approach-speed"].as<double>(), a.deceleration_mm_s2 = vm["deceleration"].as<double>();
  a.tilt_deg = vm["tilt"].as<double>(), a.use_baseline = !vm.count("no-baseline");
  a.duration_s = vm["duration"].as<double>(), a.seed = vm["seed"].as<unsigned long long>();
  emit(planning::to_json(planning::simulate_contact_approach(m, a)), vm);
  return 0;
}

}  // namespace cm::cli
