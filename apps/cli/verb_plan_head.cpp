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
#include "io/read_mesh.h"
#include "planning/plan_trajectory.h"
#include "planning/planning_json.h"
#include "robot/forward_kinematics.h"
#include "robot/inverse_kinematics.h"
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
  const planning::TargetFrame f;
  auto text = [](const Eigen::Vector3d& v) { return numbers_text({v.x(), v.y(), v.z()}); };
  o.add_options()("head", po::value<std::string>()->required(), "closed head surface mesh (image coordinates, mm)")(
      "anterior", po::value<std::string>()->default_value(text(f.anterior)),
      "coronal-plane normal N in image coordinates")(
      "superior", po::value<std::string>()->default_value(text(f.superior)), "used where N is normal to the surface")(
      "normal-radius", po::value<double>()->default_value(f.normal_radius_mm),
      "neighbourhood radius of the surface normal (mm)")("out", po::value<std::string>(),
                                                         "write the JSON here (default: stdout)");
}

void add_target_options(po::options_description& o, const std::string& prefix) {
  const planning::TargetSpec d;
  o.add_options()((prefix + "point").c_str(), po::value<std::string>(), "marked point x,y,z (image, mm)")(
      "distance", po::value<double>()->default_value(d.distance_mm), "coil distance d_C from the scalp (mm)")(
      "yaw", po::value<double>()->default_value(d.yaw_deg),
      "yaw gamma (deg; 0: handle along the projected anterior direction)")(
      "shift-x", po::value<double>()->default_value(d.shift_x_mm), "shift along the coil x axis (mm)")(
      "shift-y", po::value<double>()->default_value(d.shift_y_mm), "shift along the coil y axis (mm)");
}

void add_robot_options(po::options_description& o) {
  o.add_options()("robot", po::value<std::string>(), "also solve the joints: shipped robot name or robot JSON file")(
      "image-to-robot", po::value<std::string>(), "^R T_I, image to robot base (4x4 file; default identity)")(
      "tool", po::value<std::string>(), "^E T_C, the coil in the flange frame (4x4 file; default identity)");
}

planning::TargetFrame frame_option(const po::variables_map& vm) {
  planning::TargetFrame f;
  f.anterior = vec3(vm, "anterior");
  f.superior = vec3(vm, "superior");
  f.normal_radius_mm = vm["normal-radius"].as<double>();
  if (f.anterior.norm() == 0 || f.superior.norm() == 0) throw InputError("--anterior/--superior: zero vector");
  return f;
}

planning::TargetSpec spec_option(const po::variables_map& vm, const std::string& point_option) {
  if (!vm.count(point_option)) throw InputError("give the marked point: --" + point_option + " x,y,z");
  return {vec3(vm, point_option), vm["distance"].as<double>(), vm["yaw"].as<double>(), vm["shift-x"].as<double>(),
          vm["shift-y"].as<double>()};
}

std::unique_ptr<headsurface::HeadSurface> load_head(const po::variables_map& vm) {
  const std::string path = vm["head"].as<std::string>();
  return std::make_unique<headsurface::HeadSurface>(io::read_mesh(path), path);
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
  const planning::GridSpec gd;
  o.add_options()("spacing", po::value<std::string>()->default_value(numbers_text({gd.spacing_x_mm, gd.spacing_y_mm})),
                  "grid spacing s_x,s_y (mm)")(
      "extent",
      po::value<std::string>()->default_value(
          numbers_text({double(gd.x_plus), double(gd.x_minus), double(gd.y_plus), double(gd.y_minus)})),
      "numbers of columns/rows x+,x-,y+,y-")(
      "projection", po::value<std::string>()->default_value(planning::grid_projection_name(gd.projection)),
      "ray (along the base z axis) or closest");
  po::variables_map vm;
  if (parse_options(args, "corticomap plan grid --head MESH --point x,y,z [--spacing sx,sy] [--extent x+,x-,y+,y-]", o,
                    vm))
    return 0;
  OutputFiles outputs(plan_inputs(vm), option_paths(vm, {"out"}, true));
  const auto head = load_head(vm);
  const auto robot = robot_option(vm);
  planning::GridSpec g;
  const auto s = option_numbers(vm, "spacing", 2), e = option_numbers(vm, "extent", 4);
  g.spacing_x_mm = s[0];
  g.spacing_y_mm = s[1];
  for (double v : e)
    if (v != std::floor(v) || v < 0) throw InputError("--extent: expected four whole numbers >= 0");
  g.x_plus = static_cast<int>(e[0]), g.x_minus = static_cast<int>(e[1]), g.y_plus = static_cast<int>(e[2]),
  g.y_minus = static_cast<int>(e[3]);
  const std::string proj = vm["projection"].as<std::string>();
  g.projection = planning::parse_grid_projection(proj);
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
              {"spacing_mm", s},
              {"extent", e},
              {"projection", proj}};
  if (robot) out["robot"] = robot->robot.name, out["unreachable_count"] = unreachable;
  emit_plan(out, vm, outputs);
  return unreachable ? 3 : 0;
}

int run_plan_trajectory(const std::vector<std::string>& args) {
  const planning::TrajectoryRequest D;  // defaults
  const planning::CoilCasing& C = D.collision.casing;
  po::options_description o("options");
  add_head_options(o);
  add_target_options(o, "target-");
  add_robot_options(o);
  o.add_options()("target-pose", po::value<std::string>(),
                  "target coil pose ^I T_C^e (4x4 file) instead of --target-point")(
      "start-pose", po::value<std::string>(), "start coil pose ^I T_C^s (4x4 file); without --robot")(
      "start-joints", po::value<std::string>(), "start joints q1..q6 (deg); with --robot (start pose by FK)")(
      "centre", po::value<std::string>(), "head centre m (image, mm; default the surface's area centroid)")(
      "lift",
      po::value<std::string>()->default_value(
          numbers_text({D.heuristic.lift_min_mm, D.heuristic.lift_per_deg, D.heuristic.lift_max_mm})),
      "d = min(max, min + per_deg * phi): min,per_deg,max")(
      "arc-poses",
      po::value<std::string>()->default_value(
          numbers_text({D.heuristic.arc_deg_per_pose, double(D.heuristic.arc_poses_max)})),
      "n_a = clamp(ceil(phi / deg), 1, max): deg,max")(
      "lower-poses",
      po::value<std::string>()->default_value(
          numbers_text({D.heuristic.lower_deg_per_pose, double(D.heuristic.lower_poses_max)})),
      "n_t = clamp(1 + floor(phi / deg), 1, max): deg,max")(
      "skip-lift-beyond", po::value<double>()->default_value(D.heuristic.skip_lift_beyond_mm),
      "no lift when the start is farther from the head (mm)")(
      "casing",
      po::value<std::string>()->default_value(numbers_text({C.x_min, C.x_max, C.y_min, C.y_max, C.z_min, C.z_max})),
      "coil casing box x_min,x_max,y_min,y_max,z_min,z_max (coil frame, mm)")(
      "handle",
      po::value<std::string>()->default_value(
          numbers_text({C.handle_length_mm, C.handle_x_min, C.handle_x_max, C.handle_z_min, C.handle_z_max})),
      "coil handle box behind y_max: length,x_min,x_max,z_min,z_max (coil frame, mm; length 0: no handle)")(
      "casing-spacing", po::value<double>()->default_value(C.sample_spacing_mm), "casing sample spacing (mm)")(
      "contact-tolerance", po::value<double>()->default_value(C.contact_tolerance_mm),
      "casing depth inside the head still counted as contact (mm)")(
      "max-step",
      po::value<std::string>()->default_value(numbers_text({D.collision.max_step_mm, D.collision.max_step_deg})),
      "with --robot: motion sampling, most mm / deg any coil point moves between checked samples")(
      "no-link-check", "with --robot: do not check the robot links (capsules of robots/*.json link_radii_mm)")(
      "no-collision-check", "skip every collision check (casing, handle, links, moves)")(
      "objective", po::value<std::string>()->default_value(planning::objective_name(D.objective)),
      "with --robot: coc or rjm")("solver", po::value<std::string>()->default_value(planning::solver_name(D.solver)),
                                  "with --robot: optimal, dp, graph or greedy")(
      "relax", "with --robot: relax by pitch (Eq. 3.26, about the axis across the handle) in one step")(
      "two-step", po::value<double>(), "with --robot: relax by pitch only if infeasible or value > this (deg)");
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
  if (robot) {
    if (!vm.count("start-joints") || vm.count("start-pose"))
      throw InputError(
          "with --robot give --start-joints (the start pose follows by forward kinematics), not --start-pose");
    const auto q = option_numbers(vm, "start-joints", 6);
    for (int i = 0; i < 6; ++i) req.start_joints[i] = q[i];
  } else {
    if (!vm.count("start-pose"))
      throw InputError("give the start: --start-pose FILE (or --robot NAME --start-joints q)");
    req.start = read_pose_file(vm["start-pose"].as<std::string>());
  }
  planning::TrajectoryHeuristic& P = req.heuristic;
  const auto lift = option_numbers(vm, "lift", 3), arc = option_numbers(vm, "arc-poses", 2),
             lower = option_numbers(vm, "lower-poses", 2);
  P.lift_min_mm = lift[0], P.lift_per_deg = lift[1], P.lift_max_mm = lift[2];
  P.arc_deg_per_pose = arc[0], P.arc_poses_max = static_cast<int>(arc[1]);
  P.lower_deg_per_pose = lower[0], P.lower_poses_max = static_cast<int>(lower[1]);
  P.skip_lift_beyond_mm = vm["skip-lift-beyond"].as<double>();
  if (vm.count("centre")) req.centre = vec3(vm, "centre");
  req.check_collisions = !vm.count("no-collision-check");
  const auto c = option_numbers(vm, "casing", 6), h = option_numbers(vm, "handle", 5),
             step = option_numbers(vm, "max-step", 2);
  planning::CoilCasing& casing = req.collision.casing;
  casing.x_min = c[0], casing.x_max = c[1], casing.y_min = c[2], casing.y_max = c[3], casing.z_min = c[4],
  casing.z_max = c[5];
  casing.handle_length_mm = h[0], casing.handle_x_min = h[1], casing.handle_x_max = h[2], casing.handle_z_min = h[3],
  casing.handle_z_max = h[4];
  casing.sample_spacing_mm = vm["casing-spacing"].as<double>();
  casing.contact_tolerance_mm = vm["contact-tolerance"].as<double>();
  req.collision.max_step_mm = step[0], req.collision.max_step_deg = step[1];
  req.collision.check_links = !vm.count("no-link-check");
  if (req.check_collisions) planning::casing_samples(casing);  // validates the boxes before any work
  req.objective = planning::parse_objective(vm["objective"].as<std::string>());
  req.solver = planning::parse_solver(vm["solver"].as<std::string>());
  req.relax = vm.count("relax") > 0;
  if (vm.count("two-step")) req.two_step_deg = vm["two-step"].as<double>();
  const auto plan = planning::plan_trajectory(*head, req, robot ? &*robot : nullptr);
  json out = planning::to_json(plan);
  out["head"] = vm["head"].as<std::string>();
  emit_plan(out, vm, outputs);
  return 0;
}

}  // namespace cm::cli
