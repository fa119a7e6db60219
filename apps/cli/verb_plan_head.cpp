// corticomap plan target|grid|trajectory: coil targets on a head surface ([Matthaeus2008] Sec. 3.4.1), target
// grids (Sec. 5.1.1 method 3), the lift-arc-lower trajectory heuristic (Sec. 3.4.2) with a casing
// collision check, and with --robot the joint solutions (IK, Sec. 3.2.3) or the optimal joint path
// (Sec. 3.4.3). Registered in verb_plan.cpp's sub-verb table. JSON out: poses as 4x4 row-major (mm),
// image coordinates (the head mesh's frame) and, with --robot, robot coordinates
// ^R T_C = ^R T_I ^I T_C (Eq. 3.8). Exit codes: 2 bad input or an infeasible trajectory (nothing
// written), 3 a target or grid point the robot cannot reach (JSON written, reasons listed).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/input_error.h"
#include "core/json_eigen.h"
#include "core/output_files.h"
#include "headsurface/head_surface.h"
#include "planning/plan_trajectory.h"
#include "planning/planning_json.h"
#include "robot/forward_kinematics.h"
#include "robot/inverse_kinematics.h"
#include "struct_options.h"
#include "verbs.h"

namespace cm::cli {

// verb_plan.cpp: the files of a plan sub-verb's run, and its JSON out (--out or stdout).
std::vector<NamedPath> plan_inputs(const boost::program_options::variables_map& vm);
void emit_plan(const nlohmann::json& j, const boost::program_options::variables_map& vm, OutputFiles& outputs);

namespace {
namespace po = boost::program_options;
using nlohmann::json;

Eigen::Vector3d vec3(const po::variables_map& vm, const std::string& option) {
  const auto v = option_numbers(vm, option, 3);
  return {v[0], v[1], v[2]};
}

void add_head_options(po::options_description& o) {
  o.add_options()("head", po::value<std::string>()->required(), "closed head surface mesh (image coordinates, mm)");
  add_struct_options<planning::TargetFrame>(o);
  o.add_options()("out", po::value<std::string>(), "write the JSON here (default: stdout)");
}

void add_target_options(po::options_description& o, const std::string& prefix) {
  o.add_options()((prefix + "point").c_str(), po::value<std::string>(), "marked point x,y,z (image, mm)");
  add_struct_options<planning::TargetSpec>(o);
}

void add_robot_options(po::options_description& o) {
  o.add_options()("robot", po::value<std::string>(), "also solve the joints: shipped robot name or robot JSON file")(
      "image-to-robot", po::value<std::string>(), "^R T_I, image to robot base (4x4 file; default identity)")(
      "tool", po::value<std::string>(), "^E T_C, the coil in the flange frame (4x4 file; default identity)");
}

planning::TargetFrame frame_option(const po::variables_map& vm) {
  planning::TargetFrame f;
  read_struct_options(vm, f);
  return f;
}

planning::TargetSpec spec_option(const po::variables_map& vm, const std::string& point_option) {
  if (!vm.count(point_option)) throw InputError("give the marked point: --" + point_option + " x,y,z");
  planning::TargetSpec s;
  read_struct_options(vm, s);
  s.point = vec3(vm, point_option);
  return s;
}

std::unique_ptr<headsurface::HeadSurface> load_head(const po::variables_map& vm) {
  return headsurface::HeadSurface::load(vm["head"].as<std::string>());
}

using RobotSetup = planning::RobotPlacement;

std::optional<RobotSetup> robot_option(const po::variables_map& vm) {
  if (!vm.count("robot")) return std::nullopt;
  RobotSetup r{robot::Robot::load(vm["robot"].as<std::string>()), Pose::Identity(), Pose::Identity()};
  if (vm.count("image-to-robot")) r.image_to_robot = read_pose_file(vm["image-to-robot"].as<std::string>());
  if (vm.count("tool")) r.tool = read_pose_file(vm["tool"].as<std::string>());
  return r;
}

// IK of one coil pose: the solutions, or why there are none (joint limit, workspace).
json solve_target(const RobotSetup& r, const Pose& image_pose, std::string* unreachable) {
  const Pose coil = r.image_to_robot * image_pose, flange = coil * rigid_inverse(r.tool);
  const json sols = robot::inverse_kinematics(r.robot, flange);
  json j = {{"robot_coil_pose", coil}, {"flange_pose", flange}, {"solutions", sols}};
  if (sols.empty()) {
    *unreachable = robot::unreachable_reason(r.robot, flange);
    j["unreachable"] = *unreachable;
  }
  return j;
}

}  // namespace

int run_plan_target(const std::vector<std::string>& args) {
  po::options_description o("options");
  add_head_options(o);
  add_target_options(o, "");
  add_robot_options(o);
  po::variables_map vm;
  if (parse_options(args, "corticomap plan target --head MESH --point x,y,z [--distance mm] [--yaw deg] [--robot NAME]",
                    o, vm))
    return 0;
  OutputFiles outputs(plan_inputs(vm), option_paths(vm, {"out"}, true));
  const auto head = load_head(vm);
  const auto robot = robot_option(vm);
  const planning::TargetSpec spec = spec_option(vm, "point");
  const planning::CoilTarget t = planning::coil_target(*head, spec, frame_option(vm));
  json j = t;
  j["head"] = vm["head"].as<std::string>();
  j["point"] = spec.point;
  j["distance_mm"] = spec.distance_mm;
  j["yaw_deg"] = spec.yaw_deg;
  std::string why;
  if (robot) {
    j["robot"] = robot->robot.name;
    j.update(solve_target(*robot, t.pose, &why));
  }
  emit_plan(j, vm, outputs);
  if (!why.empty()) std::cerr << "corticomap plan target: unreachable: " << why << "\n";
  return why.empty() ? 0 : 3;
}

int run_plan_grid(const std::vector<std::string>& args) {
  po::options_description o("options");
  add_head_options(o);
  add_target_options(o, "");
  add_robot_options(o);
  add_struct_options<planning::GridSpec>(o);
  po::variables_map vm;
  if (parse_options(args, "corticomap plan grid --head MESH --point x,y,z [--spacing sx,sy] [--extent x+,x-,y+,y-]", o,
                    vm))
    return 0;
  OutputFiles outputs(plan_inputs(vm), option_paths(vm, {"out"}, true));
  const auto head = load_head(vm);
  const auto robot = robot_option(vm);
  planning::GridSpec g;
  read_struct_options(vm, g);
  const auto grid = planning::target_grid(*head, spec_option(vm, "point"), g, frame_option(vm));
  json targets = json::array();
  int unreachable = 0;
  for (const auto& t : grid.targets) {
    json j = t;
    std::string why;
    if (robot) j.update(solve_target(*robot, t.target.pose, &why));
    if (!why.empty()) {
      ++unreachable;
      std::cerr << "corticomap plan grid: grid point (" << t.i << ", " << t.j << ") unreachable: " << why << "\n";
    }
    targets.push_back(j);
  }
  json out = {{"head", vm["head"].as<std::string>()},
              {"base", grid.base},
              {"targets", targets},
              {"spacing_mm", {g.spacing_x_mm, g.spacing_y_mm}},
              {"extent", {double(g.x_plus), double(g.x_minus), double(g.y_plus), double(g.y_minus)}},
              {"projection", planning::grid_projection_name(g.projection)}};
  if (robot) out["robot"] = robot->robot.name, out["unreachable_count"] = unreachable;
  emit_plan(out, vm, outputs);
  return unreachable ? 3 : 0;
}

int run_plan_trajectory(const std::vector<std::string>& args) {
  po::options_description o("options");
  add_head_options(o);
  add_target_options(o, "target-");
  add_robot_options(o);
  o.add_options()("target-pose", po::value<std::string>(),
                  "target coil pose ^I T_C^e (4x4 file) instead of --target-point")(
      "start-pose", po::value<std::string>(), "start coil pose ^I T_C^s (4x4 file); without --robot")(
      "start-joints", po::value<std::string>(), "start joints q1..q6 (deg); with --robot (start pose by FK)");
  add_struct_options<planning::TrajectoryRequest>(o);
  po::variables_map vm;
  if (parse_options(args,
                    "corticomap plan trajectory --head MESH (--start-pose FILE | --robot NAME --start-joints q) "
                    "(--target-point x,y,z | --target-pose FILE) [options]",
                    o, vm))
    return 0;
  OutputFiles outputs(plan_inputs(vm), option_paths(vm, {"out"}, true));
  const auto head = load_head(vm);
  const auto robot = robot_option(vm);
  const planning::TargetFrame frame = frame_option(vm);
  planning::TrajectoryRequest req;
  if (vm.count("target-pose") && vm.count("target-point"))
    throw InputError("give --target-point or --target-pose, not both");
  if (vm.count("target-pose"))
    req.target = read_pose_file(vm["target-pose"].as<std::string>());
  else
    req.target = planning::coil_target(*head, spec_option(vm, "target-point"), frame).pose;
  if (vm.count("start-joints")) {
    const auto q = option_numbers(vm, "start-joints", 6);
    req.start_joints = robot::Joints(Eigen::Map<const robot::Joints>(q.data()));
  }
  if (vm.count("start-pose")) req.start = read_pose_file(vm["start-pose"].as<std::string>());
  read_struct_options(vm, req);
  const auto plan = planning::plan_trajectory(*head, req, robot);
  json out = planning::to_json(plan);
  out["head"] = vm["head"].as<std::string>();
  emit_plan(out, vm, outputs);
  return 0;
}

}  // namespace cm::cli
