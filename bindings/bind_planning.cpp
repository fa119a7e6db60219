// corticomap.planning: joint-solution choice along trajectories ([Matthaeus2008] Sec. 3.4.3), motion
// compensation (Sec. 3.4.4) and speed-monitor stop distances (Sec. 3.5.2). Degrees and mm.
#include "bench/plan_benchmark.h"
#include "convert.h"
#include "planning/arc_trajectory.h"
#include "planning/orientation_change.h"
#include "planning/planning_json.h"
#include "planning/pose_average.h"
#include "planning/stop_distance.h"
#include "planning/weight_matrix_path.h"

namespace cm::py_bindings {
namespace {
using namespace cm::planning;
using robot::Joints;
using robot::Robot;

// The path planners: robot, start joints, coil poses (n, 4, 4) ^R T_C, the tool ^E T_C and the
// PathRequest keyword options (PitchRelaxation's nested); solver fixed where given.
auto planner(std::optional<PathSolver> fixed_solver) {
  return [fixed_solver](const Robot& robot, const Joints& start, const std::vector<Pose>& poses, const Pose& tool,
                        PathRequest r) {
    r.start_deg = start, r.coil_poses = poses, r.flange_to_coil = tool;
    if (fixed_solver) r.solver = *fixed_solver;
    return plan_robot_path(robot, r);
  };
}
#define CM_PATH_ARGS "robot"_a, "start"_a, "coil_poses"_a, "tool"_a = Pose(Pose::Identity())
}  // namespace

void bind_planning(py::module_& m) {
  auto p = m.def_submodule("planning", "trajectory optimisation, motion compensation, speed monitors");
  bind_results<PlannedPath, RobotPath, CompensationStep, CompensationRun, ForwardReport, bench::PlanBenchmark>(p);
  bind_result<InverseReport>(p).def_property_readonly(  // a list of {joints_deg, configuration}
      "solutions", [](const InverseReport& r) { return nlohmann::json(r.solutions); });
  const auto tool_arg = "tool"_a = Pose(Pose::Identity()), alpha = "alpha"_a = Joints(Joints::Ones());
  p.def("fk", &forward_report, "robot"_a, "q"_a, tool_arg, "Forward kinematics with the coil (CLI `plan fk`).");
  p.def("ik", &inverse_report, "robot"_a, "T"_a, tool_arg, "start"_a = py::none(), alpha,
        "All joint solutions for the coil pose T, the nearest to start (CLI `plan ik`).");
  p.def("joint_distance", &joint_distance, "a"_a, "b"_a, alpha, "Eq. (3.6), degrees.");
  p.def("nearest_solution", &nearest_solution, "start"_a, "candidates"_a, alpha,
        "Sec. 3.2.3: index of the candidate (k, 6) (e.g. Robot.inverse(T)) nearest to start by Eq. (3.6); -1 if none.");
  p.def(
      "orientation_change",
      [](const Robot& r, const Joints& a, const Joints& b, const Pose& tool, int intervals) {
        return orientation_change_deg(r, tool.topLeftCorner<3, 3>(), a, b, intervals);
      },
      "robot"_a, "a"_a, "b"_a, tool_arg, "intervals"_a = PathRequest{}.coc_intervals,
      "S of Eq. (3.17) for the joint-interpolated move a -> b, degrees.");
  using PR = PathRequest;
  def_options<PR>(p, "optimal_path", planner(std::nullopt),
                  "Joint solutions along coil poses (n, 4, 4) ^R T_C minimising coc or rjm: a RobotPath (the CLI's "
                  "`plan path`).",
                  CM_PATH_ARGS);
  def_options<PR>(p, "greedy_path", planner(PathSolver::greedy),
                  "Eqs. (3.19)/(3.20): always the cheapest next edge (solver is ignored).", CM_PATH_ARGS);
  def_options<PR>(
      p, "two_step_path",
      [](const Robot& robot, const Joints& start, const std::vector<Pose>& poses, double max_value_deg,
         const Pose& tool, PathRequest r) {
        r.start_deg = start, r.coil_poses = poses, r.flange_to_coil = tool;
        return plan_robot_path(robot, r, max_value_deg);
      },
      "Sec. 3.4.3.6: tangential first, relaxed by pitch only if infeasible or above max_value_deg.", "robot"_a,
      "start"_a, "coil_poses"_a, "max_value_deg"_a, tool_arg);
  p.def(
      "layered_minmax_path",
      [](const std::vector<Eigen::MatrixXd>& weights, const std::string& solver) {
        const LayeredPath r = weight_matrix_path(weights, parse_solver(solver));
        return std::make_pair(r.value, r.vertex);
      },
      "weights"_a, "solver"_a = solver_name(PathRequest{}.solver),
      "Min-max path through explicit layer-to-layer weight matrices (K_i, K_{i+1}), K_0 = 1 "
      "(planning/weight_matrix_path.h); (value, vertex per layer).");
  p.def(
      "thesis_like_example",
      [](const Robot& viper) {
        const PathRequest r = thesis_like_request(viper);
        return py::dict("start"_a = r.start_deg, "coil_poses"_a = r.coil_poses, "tool"_a = r.flange_to_coil,
                        "head_distance"_a = r.head_distance_mm,
                        "configurations"_a = py::cast(r).attr("configurations"));  // from configuration_mask
      },
      "viper"_a,
      "The left-to-right temporal example (Sec. 3.4.3.5) on the Viper s850, as keyword arguments of optimal_path.");
  // motion compensation
  p.def(
      "compensation_flange_pose",
      [](const Pose& RT, const Pose& TH, const Pose& HC, const Pose& CE) {
        return compensation_flange_pose({RT, HC, CE}, TH);
      },
      "robot_from_tracker"_a, "tracker_from_head"_a, "head_from_coil"_a, "coil_from_flange"_a,
      "Eq. (3.29): ^R T_E = ^R T_T ^T T_H ^H T_C ^C T_E.");
  p.def("adjust_coil_target", &adjust_coil_target, "head_from_coil"_a, "dz_mm"_a = 0.0, "rotate_z_deg"_a = 0.0);
  p.def("compensation_step", &compensation_step, "robot"_a, "q"_a, "flange_pose"_a, "max_step_deg"_a, alpha);
  p.def("average_rotation", &average_rotation, "rotations"_a,
        "Markley et al. 2007 (k, 3, 3): eigenvector of sum q q^T.");
  p.def(
      "average_pose", [](const std::vector<Pose>& poses) { return average_pose(poses); }, "poses"_a,
      "Mean translation and Markley rotation average of (k, 4, 4) poses.");
  p.def(
      "simulate_compensation",
      [](const Robot& viper, double rate_hz, double jitter_mm, double jitter_deg, size_t window, double duration_s,
         double max_step_deg, unsigned seed) {
        const auto sc = example_compensation_scenario(viper);
        SimulatedTracker tracker(rate_hz, jitter_mm, jitter_deg, seed);
        return simulate_compensation(viper, sc.frames, sc.start_deg, sc.head, tracker, std::max<size_t>(1, window),
                                     duration_s, Joints::Constant(max_step_deg), Joints::Ones());
      },
      "viper"_a, "rate_hz"_a = 60.0, "jitter_mm"_a = 0.1, "jitter_deg"_a = 0.1, "window"_a = 5, "duration_s"_a = 3.0,
      "max_step_deg"_a = 5.0, "seed"_a = 1,
      "Closed-loop motion compensation on the example head motion (10 mm, 5 deg), ideal robot.");
  // speed monitors
  p.def("simple_stop_distance", &simple_stop_distance_mm, "f_hz"_a, "s_j_mm"_a, "v_crit"_a, "v_max"_a,
        "Eq. (3.32), mm.");
  p.def("required_accuracy", &required_accuracy_mm, "d_max_mm"_a, "v_crit"_a, "v_max"_a, "Eq. (3.30), mm.");
  p.def("required_frequency", &required_frequency_hz, "d_max_mm"_a, "v_max"_a, "Eq. (3.31), Hz.");
  p.def("moving_average_length", &moving_average_length, "f_hz"_a, "sigma_mm"_a, "v_crit"_a);
  p.def("moving_average_stop_distance", &moving_average_stop_distance_mm, "n"_a, "f_hz"_a, "v_crit"_a, "v_max"_a,
        "Eq. (3.34), mm.");
  p.def("bench_plan", &bench::run_plan_benchmark, "repeats"_a = 5, "include_eager"_a = true,
        py::call_guard<py::gil_scoped_release>(), "Timings of bench/plan_benchmark.h (ms) as a PlanBenchmark.");
}

}  // namespace cm::py_bindings
