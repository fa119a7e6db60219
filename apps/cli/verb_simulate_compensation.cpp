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
#include "struct_options.h"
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
  po::options_description o("options");
  o.add_options()("robot", po::value<std::string>()->default_value("adept-viper-s850"),
                  "robot (needs max_joint_speed_deg_s / max_joint_acceleration_deg_s2 in its JSON)")(
      "direction", po::value<std::string>(), "motion direction x,y,z (tracker frame; default: away from the coil)")(
      "dropout-window", po::value<std::vector<std::string>>()->composing(),
      "t0,t1: no readings in [t0, t1) (repeatable)")("no-samples", "omit the time series from the JSON")(
      "out", po::value<std::string>(), "write the JSON here (default: stdout)");
  add_struct_options<planning::HeadMotionScript>(o);
  add_struct_options<planning::LoopSettings>(o);  // its seed is the head motion's too
  po::variables_map vm;
  if (parse_options(args,
                    "corticomap simulate compensation [--motion step --amplitude 100 --speed 10 --average 5] [options]",
                    o, vm))
    return 0;
  const robot::Robot robot = robot::Robot::load(vm["robot"].as<std::string>());
  planning::HeadMotionScript head;
  read_struct_options(vm, head);
  std::optional<Eigen::Vector3d> direction;  // default: away from the coil, as in [Matthaeus2008]'s experiment
  if (vm.count("direction")) {
    const auto d = option_numbers(vm, "direction", 3);
    direction = Eigen::Vector3d(d[0], d[1], d[2]);
  }
  planning::LoopSettings S;
  read_struct_options(vm, S);
  if (vm.count("dropout-window"))
    for (std::string w : vm["dropout-window"].as<std::vector<std::string>>()) {
      std::replace(w.begin(), w.end(), ',', ' ');
      std::istringstream in(w);
      double a, b;
      if (!(in >> a >> b)) throw InputError("--dropout-window: expected t0,t1");
      S.dropouts.push_back({a, b});
    }
  const auto r = planning::simulate_example_loop(robot, head, direction, S);
  nlohmann::json out = planning::to_json(r, !vm.count("no-samples"));
  out["motion"] = planning::head_motion_kind_name(head.kind);
  out["robot"] = robot.name;
  emit(out, vm);
  return 0;
}

int run_simulate_contact(const std::vector<std::string>& args) {
  po::options_description o("options");
  add_struct_options<planning::ApproachSettings>(o);
  add_struct_options<planning::ForceSensorModel>(o);
  o.add_options()("out", po::value<std::string>(), "write the JSON here (default: stdout)");
  po::variables_map vm;
  if (parse_options(args, "corticomap simulate contact [--surface-error 2 --approach-speed 5 --tilt 30] [options]", o,
                    vm))
    return 0;
  planning::ForceSensorModel m;
  planning::ApproachSettings a;
  read_struct_options(vm, m);
  read_struct_options(vm, a);
  emit(planning::to_json(planning::simulate_contact_approach(m, a)), vm);
  return 0;
}

}  // namespace cm::cli
