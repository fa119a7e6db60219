// corticomap.planning: joint-solution choice along trajectories ([Matthaeus2008] Sec. 3.4.3), motion
// compensation (Sec. 3.4.4) and speed-monitor stop distances (Sec. 3.5.2). Degrees and mm.
#include <variant>

#include "bench/plan_benchmark.h"
#include "convert.h"
#include "core/validate.h"
#include "planning/arc_trajectory.h"
#include "planning/layered_path.h"
#include "planning/orientation_change.h"
#include "planning/planning_json.h"
#include "planning/pose_average.h"
#include "planning/stop_distance.h"

namespace cm::py_bindings {
namespace {
using namespace cm::planning;
using robot::Joints;
using robot::Robot;
using OptJoints = std::optional<Joints>;

// The path planners: robot, start joints, coil poses (n, 4, 4) ^R T_C, the tool ^E T_C and the
// PathRequest/PitchRelaxation keyword options.
PathRequest path_request(const Joints& start, const std::vector<Pose>& poses, const std::optional<Pose>& tool,
                         const py::kwargs& kw) {
  PathRequest r;
  r.start_deg = start, r.coil_poses = poses, r.flange_to_coil = tool.value_or(Pose::Identity());
  set_options(kw, r, r.relaxation);
  return r;
}
auto planner(std::optional<PathSolver> fixed_solver) {
  return [fixed_solver](const Robot& robot, const Joints& start, const std::vector<Pose>& poses,
                        const std::optional<Pose>& tool, const py::kwargs& kw) {
    PathRequest r = path_request(start, poses, tool, kw);
    if (fixed_solver) r.solver = *fixed_solver;
    py::gil_scoped_release release;
    return plan_robot_path(robot, r);
  };
}
#define CM_PATH_ARGS py::arg("robot"), py::arg("start"), py::arg("coil_poses"), py::arg("tool") = py::none()
}  // namespace

void bind_planning(py::module_& m) {
  auto p = m.def_submodule("planning", "trajectory optimisation, motion compensation, speed monitors");
  using PP = PlannedPath;
  auto per_pose = [](auto f) { return [f](const PP& x) { return column(x.poses, f); }; };
  CM_MEMBERS(
      result_class<PP>(p, "PlannedPath",
                       "joint solutions along coil poses (Sec. 3.4.3): joints_deg (n, 6), configurations and "
                       "pitch_deg (Eq. 3.26) per pose (the start excluded), value (the objective, deg), rjm_deg, "
                       "coc_deg, layer_sizes (layer 0 = start), edges_evaluated, relaxed"),
      def_readonly, PP, value, rjm_deg, coc_deg, layer_sizes, edges_evaluated, relaxed)
      .def_property_readonly("joints_deg", per_pose([](const PathPose& v) { return v.q_deg; }))
      .def_property_readonly("configurations", per_pose([](const PathPose& v) { return v.configuration; }))
      .def_property_readonly("pitch_deg", per_pose([](const PathPose& v) { return v.pitch_deg; }));
  CM_MEMBERS(
      result_class<RobotPath>(p, "RobotPath",
                              "CLI `plan path`: robot, objective, solver, start_joints_deg, the path and per pose "
                              "flange_poses ^R T_E and coil_poses ^R T_C (n, 4, 4)"),
      def_readonly, RobotPath, robot, start_joints_deg, path, flange_poses, coil_poses)
      .def_property_readonly("objective", [](const RobotPath& x) { return objective_name(x.objective); })
      .def_property_readonly("solver", [](const RobotPath& x) { return solver_name(x.solver); });
  using CS = CompensationStep;
  fields(CM_MEMBERS(
             result_class<CS>(p, "CompensationStep",
                              "one motion-compensation command (Sec. 3.4.4): moved (False: refused, joints_deg = the "
                              "current joints), joints_deg, refusal (why not moved)"),
             def_readonly, CS, moved, refusal),
         "joints_deg", &CS::q_deg);
  using CR = CompensationRun;
  fields(CM_MEMBERS(result_class<CR>(
                        p, "CompensationRun",
                        "closed-loop motion compensation on a simulated head motion: final coil error vs the target "
                        "(mm, deg), updates, moved, refused, configuration_changed, max_joint_step_deg, "
                        "final_joints_deg, the head motion (head_shift_mm, head_rotation_deg)"),
                    def_readonly, CR, final_error_mm, final_error_deg, updates, moved, refused, configuration_changed,
                    max_joint_step_deg, head_shift_mm, head_rotation_deg),
         "final_joints_deg", &CR::final_q_deg);
  using FR = ForwardReport;
  CM_MEMBERS(
      result_class<FR>(p, "ForwardReport",
                       "CLI `plan fk`: joints_deg, within_limits, configuration, flange_pose ^R T_E, coil_pose ^R T_C"),
      def_readonly, FR, robot, joints_deg, within_limits, configuration, flange_pose, coil_pose);
  using IR = InverseReport;
  CM_MEMBERS(result_class<IR>(p, "InverseReport",
                              "CLI `plan ik`: target_pose, flange_pose, solutions (joints_deg, configuration), nearest "
                              "(-1 without a start) and nearest_distance_deg, unreachable ('' when reachable)"),
             def_readonly, IR, robot, target_pose, flange_pose, nearest, nearest_distance_deg, unreachable)
      .def_property_readonly("solutions", [](const IR& r) { return nlohmann::json(r.solutions); });
  p.def(
      "fk",
      [](const Robot& r, const Joints& q, const std::optional<Pose>& tool) {
        return forward_report(r, q, tool.value_or(Pose::Identity()));
      },
      py::arg("robot"), py::arg("q"), py::arg("tool") = py::none(),
      "Forward kinematics with the coil (CLI `plan fk`).");
  p.def(
      "ik",
      [](const Robot& r, const Pose& T, const std::optional<Pose>& tool, const OptJoints& start,
         const OptJoints& alpha) {
        return inverse_report(r, T, tool.value_or(Pose::Identity()), start, alpha.value_or(Joints::Ones()));
      },
      py::arg("robot"), py::arg("T"), py::arg("tool") = py::none(), py::arg("start") = py::none(),
      py::arg("alpha") = py::none(), "All joint solutions for the coil pose T, the nearest to start (CLI `plan ik`).");
  p.def(
      "joint_distance",
      [](const Joints& a, const Joints& b, const OptJoints& alpha) {
        return joint_distance(a, b, alpha.value_or(Joints::Ones()));
      },
      py::arg("a"), py::arg("b"), py::arg("alpha") = py::none(), "Eq. (3.6), degrees.");
  p.def(
      "nearest_solution",
      [](const Joints& start, const std::vector<Joints>& candidates, const OptJoints& alpha) {
        return nearest_solution(start, candidates, alpha.value_or(Joints::Ones()));
      },
      py::arg("start"), py::arg("candidates"), py::arg("alpha") = py::none(),
      "Sec. 3.2.3: index of the candidate (k, 6) (e.g. Robot.inverse(T)) nearest to start by Eq. (3.6); -1 if none.");
  p.def(
      "orientation_change",
      [](const Robot& r, const Joints& a, const Joints& b, const std::optional<Pose>& tool, int intervals) {
        return orientation_change_deg(r, tool.value_or(Pose::Identity()).topLeftCorner<3, 3>(), a, b, intervals);
      },
      py::arg("robot"), py::arg("a"), py::arg("b"), py::arg("tool") = py::none(),
      py::arg("intervals") = PathRequest{}.coc_intervals,
      "S of Eq. (3.17) for the joint-interpolated move a -> b, degrees.");
  using PR = PathRequest;
  Options<PR>(p, "PathRequest",
              "path options: objective 'coc' (Eq. 3.18) or 'rjm' (Eq. 3.10), solver, relax (pitch relaxation, Eq. "
              "3.26), head_distance (mm per pose, for the relaxation range), configurations (allowed indices 0..7), "
              "alpha (joint weights of Eq. 3.6), intervals (of the coc integral)")
      .choice("objective", &PR::objective, parse_objective, objective_name)
      .choice("solver", &PR::solver, parse_solver, solver_name)
      .rw("relax", &PR::relax, "head_distance", &PR::head_distance_mm)
      .prop(
          "configurations",
          [](const PR& r) {
            std::vector<int> c;
            for (int i = 0; i < 8; ++i)
              if (r.configuration_mask >> i & 1u) c.push_back(i);
            return c;
          },
          [](PR& r, const std::vector<int>& c) {
            r.configuration_mask = 0;
            for (int i : c) {
              if (i < 0 || i > 7) throw py::value_error("configurations must be indices 0..7");
              r.configuration_mask |= 1u << i;
            }
          })
      .rw("alpha", &PR::alpha, "intervals", &PR::coc_intervals);
  Options<PitchRelaxation>(p, "PitchRelaxation",
                           "pitch range (deg) and the head distance (mm) from which the full range is used")
      .rw("pitch_min", &PitchRelaxation::min_deg, "pitch_max", &PitchRelaxation::max_deg, "pitch_step",
          &PitchRelaxation::step_deg, "full_range_distance", &PitchRelaxation::full_range_distance_mm);
  p.def("optimal_path", planner(std::nullopt), CM_PATH_ARGS,
        options_doc<PR, PitchRelaxation>("Joint solutions along coil poses (n, 4, 4) ^R T_C minimising coc or rjm: "
                                         "a RobotPath (the CLI's `plan path`).")
            .c_str());
  p.def("greedy_path", planner(PathSolver::greedy), CM_PATH_ARGS,
        "Eqs. (3.19)/(3.20): always the cheapest next edge (same arguments as optimal_path; solver is ignored).");
  p.def(
      "two_step_path",
      [](const Robot& robot, const Joints& start, const std::vector<Pose>& poses, double max_value_deg,
         const std::optional<Pose>& tool,
         const py::kwargs& kw) { return plan_robot_path(robot, path_request(start, poses, tool, kw), max_value_deg); },
      py::arg("robot"), py::arg("start"), py::arg("coil_poses"), py::arg("max_value_deg"), py::arg("tool") = py::none(),
      "Sec. 3.4.3.6: tangential first, relaxed by pitch only if infeasible or above max_value_deg (options as "
      "optimal_path).");
  p.def(
      "layered_minmax_path",
      [](const std::vector<Eigen::MatrixXd>& weights, const std::string& solver) {
        std::vector<int> sizes = {1};
        for (size_t i = 0; i < weights.size(); ++i) {
          const std::string name = "weights[" + std::to_string(i) + "]";
          require_finite(weights[i], name);
          if (weights[i].rows() != sizes.back())
            throw py::value_error(name + " must have shape (K_i, K_{i+1}), K_0 = 1");
          sizes.push_back(int(weights[i].cols()));
        }
        const EdgeWeight w = [&](int i, int a, int b) { return weights[size_t(i)](a, b); };
        const PathSolver s = parse_solver(solver);
        const LayeredPath r = s == PathSolver::graph    ? graph_algorithm_path(sizes, w)
                              : s == PathSolver::dp     ? minmax_dp_path(sizes, w)
                              : s == PathSolver::greedy ? greedy_path(sizes, w)
                                                        : minmax_path_lazy(sizes, w, w);
        return std::make_pair(r.value, r.vertex);
      },
      py::arg("weights"), py::arg("solver") = solver_name(PathRequest{}.solver),
      "Min-max path through explicit layer-to-layer weight matrices; (value, vertex per layer).");
  p.def(
      "thesis_like_example",
      [](const Robot& viper) {
        const PathRequest r = thesis_like_request(viper);
        using Value = std::variant<Joints, std::vector<Pose>, Pose, std::vector<double>, std::vector<int>>;
        return std::map<std::string, Value>{{"start", r.start_deg},
                                            {"coil_poses", r.coil_poses},
                                            {"tool", r.flange_to_coil},
                                            {"head_distance", r.head_distance_mm},
                                            {"configurations", std::vector<int>{0, 4}}};
      },
      py::arg("viper"),
      "The left-to-right temporal example (Sec. 3.4.3.5) on the Viper s850, as keyword arguments of optimal_path.");
  // motion compensation
  p.def(
      "compensation_flange_pose",
      [](const Pose& RT, const Pose& TH, const Pose& HC, const Pose& CE) {
        return compensation_flange_pose({RT, HC, CE}, TH);
      },
      py::arg("robot_from_tracker"), py::arg("tracker_from_head"), py::arg("head_from_coil"),
      py::arg("coil_from_flange"), "Eq. (3.29): ^R T_E = ^R T_T ^T T_H ^H T_C ^C T_E.");
  p.def("adjust_coil_target", &adjust_coil_target, py::arg("head_from_coil"), py::arg("dz_mm") = 0.0,
        py::arg("rotate_z_deg") = 0.0);
  p.def(
      "compensation_step",
      [](const Robot& r, const Joints& q, const Pose& flange_pose, const Joints& max_step, const OptJoints& alpha) {
        return compensation_step(r, q, flange_pose, max_step, alpha.value_or(Joints::Ones()));
      },
      py::arg("robot"), py::arg("q"), py::arg("flange_pose"), py::arg("max_step_deg"), py::arg("alpha") = py::none());
  p.def(
      "average_rotation", [](const std::vector<Eigen::Matrix3d>& R) { return Eigen::Matrix3d(average_rotation(R)); },
      py::arg("rotations"), "Markley et al. 2007 (k, 3, 3): eigenvector of sum q q^T.");
  p.def(
      "average_pose", [](const std::vector<Pose>& poses) { return Pose(average_pose(poses, "poses")); },
      py::arg("poses"), "Mean translation and Markley rotation average of (k, 4, 4) poses.");
  p.def(
      "simulate_compensation",
      [](const Robot& viper, double rate_hz, double jitter_mm, double jitter_deg, size_t window, double duration_s,
         double max_step_deg, unsigned seed) {
        const auto sc = example_compensation_scenario(viper);
        SimulatedTracker tracker(rate_hz, jitter_mm, jitter_deg, seed);
        return simulate_compensation(viper, sc.frames, sc.start_deg, sc.head, tracker, std::max<size_t>(1, window),
                                     duration_s, Joints::Constant(max_step_deg), Joints::Ones());
      },
      py::arg("viper"), py::arg("rate_hz") = 60.0, py::arg("jitter_mm") = 0.1, py::arg("jitter_deg") = 0.1,
      py::arg("window") = 5, py::arg("duration_s") = 3.0, py::arg("max_step_deg") = 5.0, py::arg("seed") = 1,
      "Closed-loop motion compensation on the example head motion (10 mm, 5 deg), ideal robot.");
  // speed monitors
  p.def("simple_stop_distance", &simple_stop_distance_mm, py::arg("f_hz"), py::arg("s_j_mm"), py::arg("v_crit"),
        py::arg("v_max"), "Eq. (3.32), mm.");
  p.def("required_accuracy", &required_accuracy_mm, py::arg("d_max_mm"), py::arg("v_crit"), py::arg("v_max"),
        "Eq. (3.30), mm.");
  p.def("required_frequency", &required_frequency_hz, py::arg("d_max_mm"), py::arg("v_max"), "Eq. (3.31), Hz.");
  p.def("moving_average_length", &moving_average_length, py::arg("f_hz"), py::arg("sigma_mm"), py::arg("v_crit"));
  p.def("moving_average_stop_distance", &moving_average_stop_distance_mm, py::arg("n"), py::arg("f_hz"),
        py::arg("v_crit"), py::arg("v_max"), "Eq. (3.34), mm.");
  using PB = bench::PlanBenchmark;
  CM_MEMBERS(
      result_class<PB>(p, "PlanBenchmark",
                       "path-optimisation timings (bench/plan_benchmark.h; ms, median of the repeats) for n poses, "
                       "A pitches, M configurations; to_dict() adds [Matthaeus2008]'s figures"),
      def_readonly, PB, n, A, M, mean_layer_size, edges, coc_optimal_path_ms, rjm_optimal_path_ms, greedy_path_ms,
      coc_dp_eager_ms, coc_graph_algorithm_ms, coc_edges_evaluated, coc_value_deg, rjm_value_deg, greedy_rjm_value_deg,
      ik_solves_per_s, compensation_updates_per_s);
  p.def("bench_plan", &bench::run_plan_benchmark, py::arg("repeats") = 5, py::arg("include_eager") = true,
        py::call_guard<py::gil_scoped_release>(), "Timings of bench/plan_benchmark.h (ms) as a PlanBenchmark.");
}

}  // namespace cm::py_bindings
