// corticomap plan <what> ...: robot kinematics and trajectory optimisation ([Matthaeus2008] Sec. 3.2.3, 3.4.3).
// Each <what> is one function in the table below; JSON out (poses as 4x4 row-major, joints in deg).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/input_error.h"
#include "core/json_eigen.h"
#include "core/output_files.h"
#include "core/validate.h"
#include "planning/coil_pose_csv.h"
#include "planning/planning_json.h"
#include "struct_options.h"
#include "verbs.h"

namespace cm::cli {

// Head-surface sub-verbs, in verb_plan_head.cpp.
int run_plan_target(const std::vector<std::string>& args);
int run_plan_grid(const std::vector<std::string>& args);
int run_plan_trajectory(const std::vector<std::string>& args);

namespace po = boost::program_options;

// The run's files: every path option of the plan sub-verbs that is given (a shipped robot name is
// no file and is skipped); --out ("-" or absent: stdout).
std::vector<NamedPath> plan_inputs(const po::variables_map& vm) {
  return option_paths(vm, {"robot", "tool", "pose", "poses", "head", "image-to-robot", "target-pose", "start-pose"});
}

void emit_plan(const nlohmann::json& j, const po::variables_map& vm, OutputFiles& outputs) {
  const std::string text = j.dump(2) + "\n";
  if (vm.count("out"))
    write_output_text(vm["out"].as<std::string>(), text);
  else
    std::cout << text;
  outputs.commit();
}

namespace {
using nlohmann::json;

robot::Joints joints_option(const po::variables_map& vm, const std::string& name) {
  const auto v = option_numbers(vm, name, 6);
  robot::Joints q;
  for (int i = 0; i < 6; ++i) q[i] = v[i];
  return q;
}

Pose pose_option(const po::variables_map& vm) {
  if (vm.count("pose")) return read_pose_file(vm["pose"].as<std::string>());
  if (!vm.count("pose-values")) throw InputError("give the pose: --pose FILE or --pose-values '16 numbers'");
  const auto v = option_numbers(vm, "pose-values", 16);
  Pose T;
  for (int i = 0; i < 16; ++i) T(i / 4, i % 4) = v[i];
  require_rigid(T, "--pose-values");
  return T;
}

Pose tool_option(const po::variables_map& vm) {
  return vm.count("tool") ? read_pose_file(vm["tool"].as<std::string>()) : Pose::Identity();
}

void add_common(po::options_description& o) {
  o.add_options()("robot", po::value<std::string>()->default_value("adept-viper-s850"),
                  "shipped robot name (robots/*.json) or a robot JSON file")(
      "tool", po::value<std::string>(), "^E T_C, the coil in the flange frame (4x4 file); default identity")(
      "out", po::value<std::string>(), "write the JSON here (default: stdout)");
}

int plan_fk(const std::vector<std::string>& args) {
  po::options_description o("options");
  add_common(o);
  o.add_options()("joints", po::value<std::string>()->required(), "six joint values in degrees, comma separated");
  po::variables_map vm;
  if (parse_options(args, "corticomap plan fk --robot NAME --joints q1,...,q6 [--tool FILE]", o, vm)) return 0;
  OutputFiles outputs(plan_inputs(vm), option_paths(vm, {"out"}, true));
  const auto robot = robot::Robot::load(vm["robot"].as<std::string>());
  emit_plan(planning::forward_report(robot, joints_option(vm, "joints"), tool_option(vm)), vm, outputs);
  return 0;
}

int plan_ik(const std::vector<std::string>& args) {
  po::options_description o("options");
  add_common(o);
  o.add_options()("pose", po::value<std::string>(), "target pose file (4x4); the coil pose when --tool is given")(
      "pose-values", po::value<std::string>(), "the 16 numbers of the pose, row-major")(
      "start", po::value<std::string>(), "current joints q1,...,q6: report the nearest solution (Eq. 3.6, Sec. 3.2.3)")(
      "alpha", po::value<std::string>()->default_value("1,1,1,1,1,1"), "joint weights of Eq. 3.6");
  po::variables_map vm;
  if (parse_options(
          args, "corticomap plan ik --robot NAME (--pose FILE | --pose-values '...') [--tool FILE] [--start q]", o, vm))
    return 0;
  OutputFiles outputs(plan_inputs(vm), option_paths(vm, {"out"}, true));
  const auto robot = robot::Robot::load(vm["robot"].as<std::string>());
  std::optional<robot::Joints> start;
  if (vm.count("start")) start = joints_option(vm, "start");
  const planning::InverseReport r =
      planning::inverse_report(robot, pose_option(vm), tool_option(vm), start, joints_option(vm, "alpha"));
  emit_plan(r, vm, outputs);
  if (r.solutions.empty()) std::cerr << "corticomap plan ik: unreachable: " << r.unreachable << "\n";
  return r.solutions.empty() ? 3 : 0;
}

int plan_path(const std::vector<std::string>& args) {
  po::options_description o("options");
  add_common(o);
  o.add_options()("poses", po::value<std::string>()->required(),
                  "CSV of coil poses ^R T_C: columns m00..m03, m10..m13, m20..m23 (mm), optional head_distance")(
      "start", po::value<std::string>()->required(), "start joints q1,...,q6 (deg)")(
      "two-step", po::value<double>(), "tangential first, relax only if infeasible or value > this (deg)")(
      "configurations", po::value<std::string>(), "allowed configuration indices 0..7, comma separated (default all)");
  add_struct_options<planning::PathRequest>(o);
  po::variables_map vm;
  if (parse_options(args, "corticomap plan path --robot NAME --poses FILE.csv --start q1,...,q6 [options]", o, vm))
    return 0;
  OutputFiles outputs(plan_inputs(vm), option_paths(vm, {"out"}, true));
  const auto robot = robot::Robot::load(vm["robot"].as<std::string>());
  planning::PathRequest req;
  req.start_deg = joints_option(vm, "start");
  req.flange_to_coil = tool_option(vm);
  const planning::CoilPoseRows rows = planning::read_coil_pose_csv(vm["poses"].as<std::string>());
  req.coil_poses = rows.poses;
  req.head_distance_mm = rows.head_distance_mm;
  read_struct_options(vm, req);
  if (vm.count("configurations")) {
    req.configuration_mask = 0;
    std::string s = vm["configurations"].as<std::string>();
    for (char& c : s)
      if (c == ',') c = ' ';
    std::istringstream in(s);
    int c;
    while (in >> c) {
      if (c < 0 || c > 7) throw InputError("--configurations: indices must be 0..7");
      req.configuration_mask |= 1u << c;
    }
    if (!in.eof() || req.configuration_mask == 0) throw InputError("--configurations: expected indices 0..7");
  }
  std::optional<double> two_step;
  if (vm.count("two-step")) two_step = vm["two-step"].as<double>();
  emit_plan(planning::plan_robot_path(robot, req, two_step), vm, outputs);
  return 0;
}

const std::vector<Verb>& plan_verbs() {
  static const std::vector<Verb> table = {
      {"fk", plan_fk, "forward kinematics: flange and coil pose of joint values"},
      {"ik", plan_ik, "all joint solutions within limits for a pose (or why none exists)"},
      {"path", plan_path, "optimal joint solutions along coil poses (rjm/coc, greedy, pitch relaxation)"},
      {"target", run_plan_target, "tangential coil pose at a head point (yaw, distance, shifts; --robot: joints)"},
      {"grid", run_plan_grid, "grid of coil targets projected from a base pose's x-y plane onto the head"},
      {"trajectory", run_plan_trajectory,
       "lift-arc-lower coil trajectory, casing collision check (--robot: joint path)"},
  };
  return table;
}
}  // namespace

int run_plan(const std::vector<std::string>& args) { return run_sub_verb("plan", plan_verbs(), args); }

}  // namespace cm::cli
